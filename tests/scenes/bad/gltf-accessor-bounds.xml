<!-- expect: line 3; gltf="models/accessor-bounds.gltf"; accessors[0]; 30 elements of 12 bytes; do not fit bufferViews[0] (36 bytes) -->
<scene>
  <model gltf="models/accessor-bounds.gltf"/>
</scene>
