<!-- expect: line 4; obj="frog.obj"; no such file -->
<scene>
  <material name="frog"/>
  <model obj="frog.obj" material="frog"/>
</scene>
