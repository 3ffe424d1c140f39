<!-- expect: line 5; <view name="top">; eye equals target -->
<scene>
  <material name="bricks"/>
  <model shape="plane"/>
  <view name="top" eye="0,0,0"/>
</scene>
