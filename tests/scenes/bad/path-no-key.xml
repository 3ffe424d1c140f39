<!-- expect: line 3; a path needs at least one <key> -->
<scene>
  <path name="orbit" frames="30"/>
  <material name="stones" technique="pom"/>
  <model shape="plane" material="stones"/>
</scene>
