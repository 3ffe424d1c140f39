<!-- expect: line 3; shape="cube"; not both -->
<scene>
  <model obj="../good/quad.obj" shape="cube"/>
</scene>
