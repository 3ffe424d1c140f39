<!-- expect: line 6; view name `low` is used twice -->
<scene>
  <material name="bricks"/>
  <model shape="plane"/>
  <view name="low" eye="0,1,2"/>
  <view name="low" eye="0,2,2"/>
</scene>
