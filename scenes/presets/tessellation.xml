<?xml version="1.0" encoding="UTF-8"?>
<!-- The default plane as a coarse grid (16 x 16 quads): tessellation multiplies it, up to factor 16 where an edge is long on screen (a vertex every 1/128 unit of the 2-unit plane). -->
<scene description="the default plane, screen-adaptive tessellation of a 16 x 16 grid">
  <camera eye="0,1.2,1.5" target="0,0,0.1"/>
  <!-- From above and slightly in front, so the centre of the plane faces the light most. -->
  <light kind="directional" direction="-0.3,-1,-0.4"/>
  <material name="bricks" technique="tessellation" textures="bricks" height_scale="0.05"/>
  <model shape="grid" material="bricks" tiling="2" subdivisions="16"/>
</scene>
