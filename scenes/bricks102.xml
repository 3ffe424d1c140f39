<?xml version="1.0" encoding="UTF-8"?>
<!-- ambientCG's Bricks102 (1024 x 1024, DirectX normals, a height map) on a plane, drawn by the
     tuner's choice within 0.1 texel: a real set for bench - -textures and tmtechs tune, e.g.
       tmtechs tune - -textures scenes/bricks102.xml -->
<scene description="ambientCG Bricks102 on a plane, auto (a real set for bench --textures and tune)">
  <camera eye="0,0.8,1.6" target="0,0,0"/>
  <light kind="directional" direction="-0.4,-1,-0.3"/>
  <material name="bricks102" technique="auto" height_scale="0.08" error_budget="0.1"
            colour="../assets/ambientcg-bricks102/Bricks102_1K-JPG_Color.jpg"
            normal="../assets/ambientcg-bricks102/Bricks102_1K-JPG_NormalDX.jpg"
            normal_y="dx"
            height="../assets/ambientcg-bricks102/Bricks102_1K-JPG_Displacement.jpg"
            height_kind="height"
            ao="../assets/ambientcg-bricks102/Bricks102_1K-JPG_AmbientOcclusion.jpg"/>
  <model shape="plane" material="bricks102"/>
</scene>
