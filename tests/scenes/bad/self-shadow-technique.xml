<!-- expect: line 4; self_shadow needs steep-parallax, relief, pom or maxmip -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="bricks" technique="normal" self_shadow="true"/>
  <model shape="plane" material="bricks"/>
</scene>
