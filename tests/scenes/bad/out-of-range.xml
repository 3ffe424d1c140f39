<!-- expect: line 6; height_scale = 2 is outside [0, 1]; bricks -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="bricks"
            technique="relief"
            height_scale="2"/>
  <model shape="plane" material="bricks"/>
</scene>
