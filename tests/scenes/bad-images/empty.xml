<!-- expect: images/empty.png; normal map; empty file (0 bytes) -->
<scene>
  <material name="m" technique="normal" normal="images/empty.png" normal_y="gl"/>
  <model shape="plane"/>
</scene>
