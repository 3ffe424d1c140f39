<!-- expect: line 12; <light>; at most 8 lights -->
<scene>
  <light/>
  <light/>
  <light/>
  <light/>
  <light/>
  <light/>
  <light/>
  <light/>
  <material name="bricks"/>
  <light kind="point"/>
  <model shape="plane"/>
</scene>
