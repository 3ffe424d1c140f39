<!-- expect: line 6; material; stone; did you mean `stones`? -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="bricks"/>
  <material name="stones"/>
  <model shape="plane" material="stone"/>
</scene>
