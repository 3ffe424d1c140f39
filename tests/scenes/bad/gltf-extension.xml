<!-- expect: line 3; gltf="models/extension.gltf"; extensionsRequired[0]; KHR_draco_mesh_compression -->
<scene>
  <model gltf="models/extension.gltf"/>
</scene>
