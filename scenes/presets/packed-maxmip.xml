<?xml version="1.0" encoding="UTF-8"?>
<!-- The default plane drawn with packed-maxmip: the same surface, camera and light as default.xml. -->
<scene description="the default plane, maximum-mipmap tracing over packed bounds (exact hit)">
  <camera eye="0,1.2,1.5" target="0,0,0.1"/>
  <!-- From above and slightly in front, so the centre of the plane faces the light most. -->
  <light kind="directional" direction="-0.3,-1,-0.4"/>
  <material name="bricks" technique="packed-maxmip" textures="bricks" height_scale="0.05"/>
  <model shape="plane" material="bricks" tiling="2"/>
</scene>
