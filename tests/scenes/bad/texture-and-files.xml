<!-- expect: line 4; textures="tiles"; colour; exclude each other -->
<scene>
  <material name="mixed" colour="../good/flat-normal.png"
            textures="tiles"/>
</scene>
