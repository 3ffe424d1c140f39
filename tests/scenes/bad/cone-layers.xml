<!-- expect: line 6; cone_layers = 2000 is outside [0, 1024]; stones -->
<scene>
  <light kind="directional" direction="0,-1,0"/>
  <material name="stones"
            technique="cone"
            cone_layers="2000"/>
  <model shape="plane" material="stones"/>
</scene>
