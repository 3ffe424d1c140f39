<!-- expect: line 5; <view name="low">; tagret; did you mean `target`? -->
<scene>
  <material name="bricks"/>
  <model shape="plane"/>
  <view name="low" eye="0,1,2" tagret="0,0,0"/>
</scene>
