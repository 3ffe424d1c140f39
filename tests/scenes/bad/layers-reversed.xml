<!-- expect: line 4; min_layers = 64 is larger than max_layers = 32 -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="bricks" technique="pom" min_layers="64"/>
  <model shape="plane" material="bricks"/>
</scene>
