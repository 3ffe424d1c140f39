<?xml version="1.0" encoding="UTF-8"?>
<!-- A long tiled floor that recedes far: 40 x 40 units of the project's bricks, one
     texture repeat per unit, POM. Far away a pixel covers many texels and the search aliases and
     costs the most where it matters least; mip-aware sampling and the distance fade are for this:
       tmtechs bench - -scene scenes/receding-floor.xml - -techniques normal,pom \
         [- -set material.mip_lod=true - -set material.fade_start=3 - -set material.fade_end=10]
     (the benchmark sets its own cameras, 2 units from the centre; the camera here is the viewer's). -->
<scene description="a long receding POM floor of bricks, one repeat per unit (mip_lod, fade)">
  <camera eye="0,0.6,3" target="0,0,-4" fov_y="50"/>
  <light kind="directional" direction="-0.3,-1,-0.5"/>
  <material name="floor" technique="pom" textures="bricks" height_scale="0.08"/>
  <model shape="plane" material="floor" scale="20,20,20" tiling="40"/>
</scene>
