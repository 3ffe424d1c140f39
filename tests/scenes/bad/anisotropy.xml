<!-- expect: line 3; anisotropy = 32 is outside [1, 16] -->
<scene>
  <settings anisotropy="32"/>
  <light kind="directional" direction="0,-1,0"/>
  <material name="stones" technique="pom"/>
  <model shape="plane" material="stones"/>
</scene>
