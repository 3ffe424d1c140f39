<!-- expect: line 5; unknown element `view` in <path>: expected <key> -->
<scene>
  <path name="strafe">
    <key eye="0,1,2"/>
    <view name="x"/>
  </path>
  <material name="stones" technique="pom"/>
  <model shape="plane" material="stones"/>
</scene>
