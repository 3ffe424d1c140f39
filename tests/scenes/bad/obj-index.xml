<!-- expect: line 3; obj="models/index.obj"; index.obj:5: vertex index 9 is out of range (3 defined above this line) -->
<scene>
  <model obj="models/index.obj"/>
</scene>
