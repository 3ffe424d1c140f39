<?xml version="1.0" encoding="UTF-8"?>
<!-- Pixel depth offset: a sphere and a cube partly sunk into a POM floor of the
     project's bricks. With depth_offset the floor's depth is the relief's: the bricks, level with
     the polygon, hide the parts of the sphere and cube below it, and the mortar grooves, up to
     0.15 units deep, show them. Without it (`- -set material0.depth_offset=false`) the floor is
     flat to the depth test: everything below the polygon is hidden.
     The reference is the same floor drawn as geometry, by tessellation displacement:
       tmtechs render - -scene scenes/depth-offset.xml - -set material0.technique=tessellation \
         - -set model0.shape=grid - -set material0.tess_edge_px=1 - -set material0.tess_factor=64 -->
<scene description="a sphere and a cube sunk into a POM floor that writes its depth (depth_offset)">
  <settings background="0.02,0.02,0.03"/>
  <camera eye="0,0.9,1.6" target="0,0,0.1" fov_y="45"/>
  <light kind="directional" direction="-0.5,-1,-0.4" ambient="0.15" diffuse="0.9" specular="0.2"/>

  <material name="floor" technique="pom" textures="bricks" height_scale="0.1" depth_offset="true"
            min_layers="16" max_layers="64" secant_steps="2"/>
  <material name="ball" technique="normal" textures="flat" base_colour="0.3,0.85,0.35"/>
  <material name="box" technique="normal" textures="flat" base_colour="0.25,0.5,0.9"/>

  <model shape="plane" material="floor" scale="1.5,1,1.5" tiling="2"/>
  <model shape="sphere" material="ball" position="-0.35,0.17,0.1" scale="0.3,0.3,0.3"/>
  <model shape="cube" material="box" position="0.45,0.09,0.2" rotation="0,25,0"
         scale="0.2,0.2,0.2"/>
</scene>
