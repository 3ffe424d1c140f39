<!-- expect: line 2; <world>; expected <scene> -->
<world>
</world>
