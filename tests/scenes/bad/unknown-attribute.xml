<!-- expect: line 4; heigth_scale; did you mean `height_scale`? -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="bricks" technique="pom" heigth_scale="0.1"/>
  <model shape="plane" material="bricks"/>
</scene>
