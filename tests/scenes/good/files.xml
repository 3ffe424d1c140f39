<?xml version="1.0" encoding="UTF-8"?>
<!-- A scene whose material reads map files next to it (relative paths are relative to this file). -->
<scene description="a plane with tiny map files">
  <settings background="0.1,0.1,0.1" exposure="1.2" tone_map="aces"/>
  <camera eye="0,1,1.5" target="0,0,0" fov_y="50"/>
  <light kind="point" position="0,1,0" linear="0.1"/>
  <material name="ramp" technique="pom" colour="grey-colour.png" normal="flat-normal.png"
            normal_y="gl" height="ramp-height.png" height_kind="depth" height_scale="0.04"/>
  <model shape="plane" material="ramp" tiling="3"/>
</scene>
