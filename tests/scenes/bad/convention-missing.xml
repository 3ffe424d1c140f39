<!-- expect: line 4; normal_y -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="rock" technique="normal" normal="../good/flat-normal.png"/>
  <model shape="plane" material="rock"/>
</scene>
