<!-- expect: line 4; <stress> needs kind="grid" or "mesh" -->
<scene>
  <material name="m"/>
  <stress kind="cloud" count="4,4"/>
</scene>
