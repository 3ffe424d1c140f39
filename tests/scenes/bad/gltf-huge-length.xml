<!-- expect: line 3; gltf="models/huge-length.glb"; GLB header's length is 2147418112 bytes, the file has 588 -->
<scene>
  <model gltf="models/huge-length.glb"/>
</scene>
