<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis' "tess. sphere" preset: a coarse sphere tessellated and displaced, so its silhouette
     shows the relief that the parallax family cannot draw. -->
<scene description="thesis preset: tessellated, displaced sphere">
  <camera eye="0,0.8,2.8" target="0,0,0"/>
  <light kind="directional" direction="-0.4,-0.7,-0.6"/>
  <material name="bricks" technique="tessellation" textures="bricks" height_scale="0.05"
            tess_factor="12"/>
  <model shape="sphere" material="bricks" tiling="3" subdivisions="24"/>
</scene>
