<!-- expect: line 3; gltf="models/component-type.gltf"; attributes["POSITION"] (accessors[0]); componentType U8 Vec3 is not allowed -->
<scene>
  <model gltf="models/component-type.gltf"/>
</scene>
