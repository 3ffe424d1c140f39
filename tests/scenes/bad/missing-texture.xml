<!-- expect: line 6; colour; no-such-file.png -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="stone" technique="normal"
            normal_y="gl"
            colour="no-such-file.png"/>
  <model shape="plane" material="stone"/>
</scene>
