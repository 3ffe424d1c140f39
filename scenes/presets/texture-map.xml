<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis' "texture map" preset: the colour map alone on a plane, lit by the vertex normal. The
     baseline every other technique adds detail to. -->
<scene description="thesis preset: texture mapping on a plane under a point light">
  <camera eye="0,1.4,1.6" target="0,0,0"/>
  <light kind="point" position="0.4,1,0.6"/>
  <material name="bricks" technique="texture" textures="bricks"/>
  <model shape="plane" material="bricks" tiling="2"/>
</scene>
