<!-- expect: line 3; gltf="models/index-range.gltf"; meshes[0].primitives[0].indices: index 7 is out of range (3 vertices) -->
<scene>
  <model gltf="models/index-range.gltf"/>
</scene>
