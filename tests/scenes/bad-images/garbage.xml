<!-- expect: images/garbage.jpg; material `m`; ao -->
<scene>
  <material name="m" technique="normal" ao="images/garbage.jpg"/>
  <model shape="plane"/>
</scene>
