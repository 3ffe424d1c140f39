<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis' "normal map" preset: the texture-map scene with normal mapping. A low point light
     from the side makes the bricks' bevels catch light on one side and shade on the other. -->
<scene description="thesis preset: normal mapping on a plane under a low point light">
  <camera eye="0,1.4,1.6" target="0,0,0"/>
  <light kind="point" position="-1.2,0.5,0.3"/>
  <material name="bricks" technique="normal" textures="bricks" shininess="48"/>
  <model shape="plane" material="bricks" tiling="2"/>
</scene>
