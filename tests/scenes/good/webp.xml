<?xml version="1.0" encoding="UTF-8"?>
<!-- A WebP colour map (lossless, 6x4). -->
<scene description="a WebP colour map">
  <camera eye="0,1,1.5" target="0,0,0"/>
  <material name="webp" technique="normal" colour="webp-colour.webp"/>
  <model shape="plane" material="webp"/>
</scene>
