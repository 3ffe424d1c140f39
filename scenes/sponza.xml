<?xml version="1.0" encoding="UTF-8"?>
<!-- Uses the Crytek Sponza (CC BY 3.0), which stays outside the repository: found in a
     git-ignored assets/sponza/, else in ../shared/sponza/ beside the repository, or through
     $TMTECHS_SHARED_DIR (assets/README.md says where to get it). The thesis' showcase: the
     atrium seen from its west end, parallax occlusion and relief mapping on the five materials that have height maps,
     normal mapping where the MTL gives a normal map, texture mapping elsewhere, the plants and
     chains alpha-masked, under a sun and three warm point lights along the arcade. -->
<scene description="Crytek Sponza: POM and relief where it has height maps, masked plants, a sun and three lights">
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

  <model obj="../assets/sponza/sponza.obj"/>

  <!-- Every material first (the MTL's Ns is a converted roughness, too broad for Phong). -->
  <material name="sponza.obj/*" shininess="24"/>
  <!-- The height maps are McGuire's, white = high; the MTL does not name them. -->
  <material name="sponza.obj/Bricks" technique="pom" height_scale="0.03" min_layers="8"
            max_layers="24" height="../assets/sponza/textures/spnza_bricks_a_bump.png"
            height_kind="height"/>
  <material name="sponza.obj/Arches" technique="pom" height_scale="0.02" min_layers="8"
            max_layers="24" height="../assets/sponza/textures/sponza_arch_bump.png"
            height_kind="height"/>
  <material name="sponza.obj/ColumnA" technique="relief" height_scale="0.02" min_layers="8"
            max_layers="24" binary_steps="5"
            height="../assets/sponza/textures/sponza_column_a_bump.png" height_kind="height"/>
  <material name="sponza.obj/Lion" technique="relief" height_scale="0.03" min_layers="8"
            max_layers="24" binary_steps="5" height="../assets/sponza/textures/lion_bump.png"
            height_kind="height"/>
  <material name="sponza.obj/VaseRound" technique="relief" height_scale="0.02" min_layers="8"
            max_layers="24" binary_steps="5"
            height="../assets/sponza/textures/vase_round_bump.png" height_kind="height"/>
</scene>
