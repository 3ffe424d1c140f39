<!-- expect: line 6; maxmip_levels = 0 is outside [1, 16]; bricks -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="bricks"
            technique="maxmip"
            maxmip_levels="0"/>
  <model shape="plane" material="bricks"/>
</scene>
