<!-- expect: line 4; shape; did you mean `sphere`? -->
<scene>
  <material name="bricks"/>
  <model shape="spheer"/>
</scene>
