<!-- expect: line 3; gltf="models/truncated.glb"; GLB header's length is 588 bytes, the file has 294 -->
<scene>
  <model gltf="models/truncated.glb"/>
</scene>
