<!-- expect: line 3; gltf="models/buffer-length.gltf"; buffers[0]: byteLength 3000000000 is above the limit -->
<scene>
  <model gltf="models/buffer-length.gltf"/>
</scene>
