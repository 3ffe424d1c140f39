<!-- expect: line 4; obj; not supported yet -->
<scene>
  <material name="frog"/>
  <model obj="frog.obj" material="frog"/>
</scene>
