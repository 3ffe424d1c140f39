<!-- expect: line 3; no-faces.obj: no faces -->
<scene>
  <model obj="models/no-faces.obj"/>
</scene>
