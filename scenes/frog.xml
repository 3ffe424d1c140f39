<?xml version="1.0" encoding="UTF-8"?>
<!-- Uses assets/monsterfrog (walbourn/directx-sdk-samples Media/SubD10, MIT; model by
     Bay Raitt). The OBJ is in centimetres, all quads, and names an MTL file that is not there: a warning, and the model's
     own material instead. Its packed map holds the normal (GL) in RGB and the height in alpha,
     which tessellation displacement reads. -->
<scene description="the monster frog, tessellated and displaced by its packed normal+height map">
  <settings tone_map="aces" exposure="1.2"/>
  <camera eye="0.55,0.25,0.45" target="0,0.02,0" fov_y="50" near="0.01" far="20"/>
  <light kind="directional" direction="-0.4,-0.6,-0.7" specular="0.3"/>
  <light kind="point" position="0.4,0.4,0.3" colour="1,0.9,0.8" ambient="0"/>
  <material name="frog" technique="tessellation" base_colour="0.45,0.6,0.3" shininess="40"
            normal="../assets/monsterfrog/monsterfrog_normal_height.png"
            normal_y="gl" height_kind="normal-alpha" height_scale="0.015"
            tess_factor="16" tess_dist_min="0.3" tess_dist_max="3"/>
  <model obj="../assets/monsterfrog/monsterfrog_mapped_00.obj" material="frog"
         scale="0.01,0.01,0.01"/>
</scene>
