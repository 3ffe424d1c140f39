<!-- expect: line 6; not well-formed XML -->
<scene>
  <camera eye="0,1,2"/>
  <material name="bricks" technique="normal"/>
  <model shape="plane" material="bricks">
</scene>
