<?xml version="1.0" encoding="UTF-8"?>
<!-- An OBJ model whose one MTL material is refined: the MTL gives the colour map, the scene adds
     the normal and depth maps and picks relief mapping. -->
<scene description="an OBJ quad with its MTL material refined">
  <camera eye="0,1.2,1.4" target="0,0,0"/>
  <light kind="point" position="0.3,1,0.3"/>
  <model obj="quad.obj" rotation="0,20,0"/>
  <material name="quad.obj/Grey" technique="relief" normal="flat-normal.png" normal_y="gl"
            height="ramp-height.png" height_kind="depth" height_scale="0.04"/>
</scene>
