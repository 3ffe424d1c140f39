<!-- expect: line 3; kind; `laser` is not directional, point or spot -->
<scene>
  <light kind="laser"/>
</scene>
