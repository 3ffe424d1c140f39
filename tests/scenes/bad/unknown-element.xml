<!-- expect: line 3; lihgt; did you mean `light`? -->
<scene>
  <lihgt kind="directional" direction="0,-1,0"/>
  <material name="bricks"/>
  <model shape="plane" material="bricks"/>
</scene>
