<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis' GeometryPack: every shape side by side, each drawn with another technique on the
     project's generated textures, under one sun and one point light. Back row, left to right:
     plane (texture), cube (normal), sphere (parallax), icosahedron (steep parallax); front row:
     cylinder (relief with self-shadows), disk (parallax occlusion), torus (displacement), grid
     (tessellation). -->
<scene description="every shape, techniques side by side (the thesis' GeometryPack)">
  <settings tone_map="aces"/>
  <camera eye="0,4.2,10" target="0,-0.2,0.2" fov_y="42"/>
  <!-- A slow pass along the front row: tmtechs bench with this scene and the path pass. -->
  <path name="pass" frames="60">
    <key eye="-3,3,9"/>
    <key eye="0,2.6,8.5"/>
    <key eye="3,3,9"/>
  </path>
  <light kind="directional" direction="-0.4,-0.8,-0.6"/>
  <light kind="point" position="0,2.5,3" linear="0.05" quadratic="0.01" ambient="0"/>

  <material name="texture" technique="texture" textures="tiles"/>
  <material name="normal" technique="normal" textures="bricks"/>
  <material name="parallax" technique="parallax" textures="bricks" height_scale="0.04"/>
  <material name="steep" technique="steep-parallax" textures="tiles" height_scale="0.05"/>
  <material name="relief" technique="relief" textures="bricks" height_scale="0.05"
            self_shadow="true"/>
  <material name="pom" technique="pom" textures="tiles" height_scale="0.05"/>
  <material name="displacement" technique="displacement" textures="bricks" height_scale="0.04"/>
  <material name="tessellation" technique="tessellation" textures="tiles" height_scale="0.05"
            tess_factor="16" tess_dist_min="2" tess_dist_max="20"/>

  <!-- Two rows of four, 2.4 apart: the back row first. -->
  <model shape="plane" material="texture" position="-3.6,0.3,-1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9"/>
  <model shape="cube" material="normal" position="-1.2,0.3,-1.4" rotation="20,30,0"
         scale="0.7,0.7,0.7"/>
  <model shape="sphere" material="parallax" position="1.2,0.3,-1.4" scale="0.9,0.9,0.9"
         tiling="2"/>
  <model shape="icosahedron" material="steep" position="3.6,0.3,-1.4" scale="0.9,0.9,0.9"/>
  <model shape="cylinder" material="relief" position="-3.6,-0.3,1.4" rotation="0,30,0"
         scale="0.8,0.8,0.8" tiling="2"/>
  <model shape="disk" material="pom" position="-1.2,-0.3,1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9"/>
  <model shape="torus" material="displacement" position="1.2,-0.3,1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9" tiling="2" subdivisions="96"/>
  <model shape="grid" material="tessellation" position="3.6,-0.3,1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9" subdivisions="16"/>
</scene>
