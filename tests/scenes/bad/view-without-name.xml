<!-- expect: line 5; a <view> needs a name -->
<scene>
  <material name="bricks"/>
  <model shape="plane"/>
  <view eye="0,1,2" target="0,0,0"/>
</scene>
