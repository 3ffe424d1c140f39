<!-- warns: material library `not-there.mtl` not found; usemtl `Undefined` -->
<scene>
  <camera eye="0,1.5,1.5"/>
  <model obj="models/no-mtl.obj"/>
</scene>
