<!-- expect: line 4; camera; only once -->
<scene>
  <camera eye="0,1,2"/>
  <camera eye="0,2,2"/>
</scene>
