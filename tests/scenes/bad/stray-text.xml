<!-- expect: line 3; text inside <scene> -->
<scene>
  camera eye="0,1,2"
</scene>
