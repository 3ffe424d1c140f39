<!-- expect: images/zero.png; height map; Invalid image dimensions -->
<scene>
  <material name="m" technique="pom" height="images/zero.png" height_kind="height"/>
  <model shape="plane"/>
</scene>
