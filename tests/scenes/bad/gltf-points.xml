<!-- expect: line 3; gltf="models/points.gltf"; mode Points is not supported -->
<scene>
  <model gltf="models/points.gltf"/>
</scene>
