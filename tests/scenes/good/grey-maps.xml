<?xml version="1.0" encoding="UTF-8"?>
<!-- Specular and AO maps, generated and from files, lit so that both show: the grey-map test
     (tests/grey_maps.rs) checks they upload as one channel and draw the picture they drew as RGBA.
     Left: the generated tiles (glossy glaze, matt grout, AO in the grooves) with POM; right: Godot's
     cheese with its AO map, and ambientCG's Bricks102 roughness used as a specular map. -->
<scene description="generated and file specular and AO maps side by side">
  <settings background="0.1,0.1,0.1" exposure="1.1" tone_map="aces"/>
  <camera eye="0,2.6,2.4" target="0,0,0.1" fov_y="55"/>
  <light kind="directional" direction="-0.2,-1,-0.6" ambient="0.9" diffuse="0.3" specular="1.5"/>
  <light kind="point" position="0.3,0.8,0.6" ambient="0" specular="2" linear="0.2"/>
  <material name="tiles" technique="pom" textures="tiles" texture_size="128" shininess="24"
            height_scale="0.04"/>
  <material name="cheese" technique="normal" shininess="16"
            colour="../../../assets/godot-cheese/texture_cheese_albedo.png"
            normal="../../../assets/godot-cheese/texture_cheese_normal.png" normal_y="gl"
            ao="../../../assets/godot-cheese/texture_cheese_ao.png"
            specular="../../../assets/ambientcg-bricks102/Bricks102_1K-JPG_Roughness.jpg"/>
  <model shape="plane" material="tiles" position="-1.05,0,0"/>
  <model shape="plane" material="cheese" position="1.05,0,0"/>
</scene>
