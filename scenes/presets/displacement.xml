<?xml version="1.0" encoding="UTF-8"?>
<!-- The default plane as a dense grid (128 x 128 quads, the grid default), its vertices displaced. -->
<scene description="the default plane, vertex displacement of a 128 x 128 grid">
  <camera eye="0,1.2,1.5" target="0,0,0.1"/>
  <!-- From above and slightly in front, so the centre of the plane faces the light most. -->
  <light kind="directional" direction="-0.3,-1,-0.4"/>
  <material name="bricks" technique="displacement" textures="bricks" height_scale="0.05"/>
  <model shape="grid" material="bricks" tiling="2"/>
</scene>
