<?xml version="1.0" encoding="UTF-8"?>
<!-- The same Sponza and the same setting as sponza.xml, drawn from its glTF copy
     (../assets/sponza/sponza.gltf, found where Sponza is; see assets/README.md): node transforms,
     MikkTSpace tangents (the file has none), glTF materials refined by name exactly as the OBJ's
     MTL materials are. tests/gltf.rs checks that the two pictures agree. -->
<scene description="Crytek Sponza from glTF: POM and relief where it has height maps, masked plants, a sun and three lights">
  <settings tone_map="aces" exposure="1.4" background="0.35,0.45,0.6"/>
  <camera eye="-13,6,-0.7" target="10,7.5,-0.7" fov_y="65" near="0.05" far="100"/>
  <!-- The benchmark's views (tmtechs bench with this scene): the height-mapped materials frontal and at
       grazing angles. -->
  <view name="lion-frontal" eye="9,4,-0.7" target="14,4.6,-0.7"/>
  <view name="vases-frontal" eye="-9,3,-0.7" target="-14,3.5,-0.7"/>
  <view name="gallery-grazing" eye="-12,9,-3" target="12,9,-5.5"/>
  <light kind="directional" direction="0.35,-1,0.25" colour="1,0.95,0.85" ambient="0.25"
         diffuse="0.8" specular="0.15"/>
  <light kind="point" position="-8,6,-0.7" colour="1,0.75,0.45" ambient="0" specular="0.2"
         linear="0.09" quadratic="0.032"/>
  <light kind="point" position="0,6,-0.7" colour="1,0.75,0.45" ambient="0" specular="0.2"
         linear="0.09" quadratic="0.032"/>
  <light kind="point" position="8,6,-0.7" colour="1,0.75,0.45" ambient="0" specular="0.2"
         linear="0.09" quadratic="0.032"/>

  <model gltf="../assets/sponza/sponza.gltf"/>

  <!-- Every material first (the MTL's Ns is a converted roughness, too broad for Phong). -->
  <material name="sponza.gltf/*" shininess="24"/>
  <!-- The height maps are McGuire's, white = high; the MTL does not name them. -->
  <material name="sponza.gltf/Bricks" technique="pom" height_scale="0.03" min_layers="8"
            max_layers="24" height="../assets/sponza/textures/spnza_bricks_a_bump.png"
            height_kind="height"/>
  <material name="sponza.gltf/Arches" technique="pom" height_scale="0.02" min_layers="8"
            max_layers="24" height="../assets/sponza/textures/sponza_arch_bump.png"
            height_kind="height"/>
  <material name="sponza.gltf/ColumnA" technique="relief" height_scale="0.02" min_layers="8"
            max_layers="24" binary_steps="5"
            height="../assets/sponza/textures/sponza_column_a_bump.png" height_kind="height"/>
  <material name="sponza.gltf/Lion" technique="relief" height_scale="0.03" min_layers="8"
            max_layers="24" binary_steps="5" height="../assets/sponza/textures/lion_bump.png"
            height_kind="height"/>
  <material name="sponza.gltf/VaseRound" technique="relief" height_scale="0.02" min_layers="8"
            max_layers="24" binary_steps="5"
            height="../assets/sponza/textures/vase_round_bump.png" height_kind="height"/>
</scene>
