<!-- expect: line 4; height_scale; `deep` is not a finite number -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="bricks" technique="relief" height_scale="deep"/>
  <model shape="plane" material="bricks"/>
</scene>
