<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis' "relief map" preset: relief mapping with self-shadows on deeper tiles, seen at a
     low angle (where parallax matters most) with the light grazing from the side. -->
<scene description="thesis preset: relief mapping with self-shadows at a low view angle">
  <camera eye="0,0.7,1.7" target="0,0,0"/>
  <light kind="directional" direction="-1,-0.6,-0.3"/>
  <material name="tiles" technique="relief" textures="tiles" height_scale="0.08"
            min_layers="16" max_layers="48" binary_steps="6" self_shadow="true"/>
  <model shape="plane" material="tiles" tiling="2"/>
</scene>
