<!-- expect: images/truncated.png; colour map; cannot decode texture; corrupt or truncated -->
<scene>
  <material name="m" technique="texture" colour="images/truncated.png"/>
  <model shape="plane"/>
</scene>
