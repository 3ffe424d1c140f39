<!-- warns: colour map `no-such-colour.png` not found; normal map `no-such-normal.png` not found -->
<scene>
  <camera eye="0,1.5,1.5"/>
  <model obj="models/missing-map.obj"/>
  <material name="missing-map.obj/Stone" technique="pom"/>
</scene>
