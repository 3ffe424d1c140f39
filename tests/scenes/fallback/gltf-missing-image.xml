<!-- warns: missing-image.gltf: images[0]; nothere.png` not found -->
<scene>
  <model gltf="../bad/models/missing-image.gltf"/>
</scene>
