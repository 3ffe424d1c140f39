<!-- expect: line 5; <view name="low">; eye="0,1"; three numbers -->
<scene>
  <material name="bricks"/>
  <model shape="plane"/>
  <view name="low" eye="0,1" target="0,0,0"/>
</scene>
