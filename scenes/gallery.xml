<?xml version="1.0" encoding="UTF-8"?>
<!-- Uses the repository's assets/ (every set there, see assets/README.md for sources and
     licences). Each set with the conventions the
     README gives it: which way its normal map's green points (gl/dx) and whether its grey map is a
     height or a depth map. The files are used as they are: 2:1 sets, a colour map of another size
     than its normal map, grey stored as RGB, packed normal+height maps. Back row: ambientCG
     Bricks102 with its GL normal map, the same with its DX normal map (the two must look alike),
     ambientCG Ground054, Bevy's parallax cube; front row: Godot's bricks and cheese (with their AO
     maps), OGRE's rock wall (height in the normal map's alpha), the monster frog (likewise). -->
<scene description="every real texture set in assets/ with its conventions, parallax occlusion mapped">
  <settings tone_map="aces" exposure="0.9"/>
  <camera eye="0,4.2,9.6" target="0,-0.2,0.2" fov_y="42"/>
  <light kind="directional" direction="-0.3,-0.9,-0.5" specular="0.3"/>
  <light kind="point" position="0,2,3" linear="0.05" quadratic="0.01" ambient="0"/>

  <material name="bricks102-gl" technique="pom" height_scale="0.05"
            colour="../assets/ambientcg-bricks102/Bricks102_1K-JPG_Color.jpg"
            normal="../assets/ambientcg-bricks102/Bricks102_1K-JPG_NormalGL.jpg"
            normal_y="gl"
            height="../assets/ambientcg-bricks102/Bricks102_1K-JPG_Displacement.jpg"
            height_kind="height"
            ao="../assets/ambientcg-bricks102/Bricks102_1K-JPG_AmbientOcclusion.jpg"/>
  <material name="bricks102-dx" technique="pom" height_scale="0.05"
            colour="../assets/ambientcg-bricks102/Bricks102_1K-JPG_Color.jpg"
            normal="../assets/ambientcg-bricks102/Bricks102_1K-JPG_NormalDX.jpg"
            normal_y="dx"
            height="../assets/ambientcg-bricks102/Bricks102_1K-JPG_Displacement.jpg"
            height_kind="height"
            ao="../assets/ambientcg-bricks102/Bricks102_1K-JPG_AmbientOcclusion.jpg"/>
  <material name="ground054" technique="pom" height_scale="0.04"
            colour="../assets/ambientcg-ground054/Ground054_1K-JPG_Color.jpg"
            normal="../assets/ambientcg-ground054/Ground054_1K-JPG_NormalGL.jpg"
            normal_y="gl"
            height="../assets/ambientcg-ground054/Ground054_1K-JPG_Displacement.jpg"
            height_kind="height"
            ao="../assets/ambientcg-ground054/Ground054_1K-JPG_AmbientOcclusion.jpg"/>
  <material name="bevy-cube" technique="pom" height_scale="0.08"
            colour="../assets/bevy-parallax-cube/cube_color.png"
            normal="../assets/bevy-parallax-cube/cube_normal.png" normal_y="gl"
            height="../assets/bevy-parallax-cube/cube_depth.png" height_kind="depth"/>
  <material name="godot-bricks" technique="pom" height_scale="0.05" self_shadow="true"
            colour="../assets/godot-bricks/texture_bricks.jpg"
            normal="../assets/godot-bricks/texture_bricks_normal.jpg" normal_y="gl"
            height="../assets/godot-bricks/texture_bricks_depth.jpg"
            height_kind="depth" ao="../assets/godot-bricks/texture_bricks_ao.jpg"/>
  <material name="godot-cheese" technique="pom" height_scale="0.05"
            colour="../assets/godot-cheese/texture_cheese_albedo.png"
            normal="../assets/godot-cheese/texture_cheese_normal.png" normal_y="gl"
            height="../assets/godot-cheese/texture_cheese_depth.png"
            height_kind="depth" ao="../assets/godot-cheese/texture_cheese_ao.png"/>
  <material name="ogre-rockwall" technique="relief" height_scale="0.06"
            colour="../assets/ogre-rockwall/rockwall.tga"
            normal="../assets/ogre-rockwall/rockwall_NH.tga" normal_y="gl"
            height_kind="normal-alpha"/>
  <material name="frog" technique="relief" height_scale="0.01" base_colour="0.5,0.65,0.35"
            normal="../assets/monsterfrog/monsterfrog_normal_height.png"
            normal_y="gl" height_kind="normal-alpha"/>

  <model shape="plane" material="bricks102-gl" position="-3.6,0.3,-1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9"/>
  <model shape="plane" material="bricks102-dx" position="-1.2,0.3,-1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9"/>
  <model shape="plane" material="ground054" position="1.2,0.3,-1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9"/>
  <model shape="cube" material="bevy-cube" position="3.6,0.3,-1.4" rotation="20,30,0"
         scale="0.65,0.65,0.65"/>
  <model shape="plane" material="godot-bricks" position="-3.6,-0.3,1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9"/>
  <model shape="plane" material="godot-cheese" position="-1.2,-0.3,1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9"/>
  <model shape="plane" material="ogre-rockwall" position="1.2,-0.3,1.4" rotation="55,0,0"
         scale="0.9,0.9,0.9" tiling="2"/>
  <model obj="../assets/monsterfrog/monsterfrog_mapped_00.obj" material="frog"
         position="3.6,-0.3,1.4" rotation="0,-30,0" scale="0.025,0.025,0.025"/>
</scene>
