<!-- expect: line 4; quad.obj/Gery; did you mean `Grey`? -->
<scene>
  <model obj="../good/quad.obj"/>
  <material name="quad.obj/Gery" technique="normal"/>
</scene>
