<!-- expect: line 3; frames = 0 is outside [1, 10000] -->
<scene>
  <path name="dolly" frames="0">
    <key eye="0,1,2"/>
  </path>
  <material name="stones" technique="pom"/>
  <model shape="plane" material="stones"/>
</scene>
