<!-- expect: line 4; <key>: eye must be finite and differ from target -->
<scene>
  <path name="still">
    <key eye="0,0,0" target="0,0,0"/>
  </path>
  <material name="stones" technique="pom"/>
  <model shape="plane" material="stones"/>
</scene>
