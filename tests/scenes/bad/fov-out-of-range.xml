<!-- expect: line 3; fov_y = 200 is outside [1, 179] -->
<scene>
  <camera eye="0,1,2" fov_y="200"/>
</scene>
