<!-- expect: line 3; gltf="models/missing-buffer.gltf"; buffers[0]: uri "nothere.bin" -->
<scene>
  <model gltf="models/missing-buffer.gltf"/>
</scene>
