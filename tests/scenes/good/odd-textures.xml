<?xml version="1.0" encoding="UTF-8"?>
<!-- Real-file oddities in one material: a palette colour map (5x3), a 16-bit grey height map
     (7x5), a 1-channel AO map (3x3) and a normal map (4x4): only the last a power of two, no two of one
     size. -->
<scene description="palette, 16-bit, 1-channel and non-power-of-two maps of different sizes">
  <camera eye="0,1,1.5" target="0,0,0"/>
  <light kind="point" position="0.4,1,0.4"/>
  <material name="odd" technique="pom" self_shadow="true" colour="palette-colour.png"
            height="ramp16-height.png" height_kind="height" ao="grey-ao.png"
            normal="flat-normal.png" normal_y="dx" height_scale="0.05"/>
  <model shape="plane" material="odd" tiling="2"/>
</scene>
