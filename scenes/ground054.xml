<?xml version="1.0" encoding="UTF-8"?>
<!-- ambientCG's Ground054 (1024 x 1024, OpenGL normals, a height map) on a plane with POM: the
     benchmark's real texture set beside the generated ones, e.g.
       tmtechs bench - -textures bricks,scenes/ground054.xml -->
<scene description="ambientCG Ground054 on a plane, POM (a real set for bench --textures)">
  <camera eye="0,0.8,1.6" target="0,0,0"/>
  <light kind="directional" direction="-0.4,-1,-0.3"/>
  <material name="ground054" technique="pom" height_scale="0.08"
            colour="../assets/ambientcg-ground054/Ground054_1K-JPG_Color.jpg"
            normal="../assets/ambientcg-ground054/Ground054_1K-JPG_NormalGL.jpg"
            normal_y="gl"
            height="../assets/ambientcg-ground054/Ground054_1K-JPG_Displacement.jpg"
            height_kind="height"
            ao="../assets/ambientcg-ground054/Ground054_1K-JPG_AmbientOcclusion.jpg"/>
  <model shape="plane" material="ground054"/>
</scene>
