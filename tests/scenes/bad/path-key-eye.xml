<!-- expect: line 4; <key> needs an eye -->
<scene>
  <path name="strafe">
    <key target="0,0,0"/>
  </path>
  <material name="stones" technique="pom"/>
  <model shape="plane" material="stones"/>
</scene>
