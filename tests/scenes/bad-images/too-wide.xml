<!-- expect: images/too-wide.png; colour map; is 65537x1, above the device limit -->
<scene>
  <material name="m" technique="texture" colour="images/too-wide.png"/>
  <model shape="plane"/>
</scene>
