<?xml version="1.0" encoding="UTF-8"?>
<!-- The thesis' "disp. tess." preset: displacement by tessellation of a coarse grid, seen at a low
     angle so that the displaced silhouette and the distance-adaptive factors show (near tiles get
     factor 16, those beyond 4 units fewer). -->
<scene description="thesis preset: tessellation displacement of a grid at a low view angle">
  <camera eye="0,0.6,1.8" target="0,0,-0.2"/>
  <light kind="directional" direction="-0.5,-1,-0.5"/>
  <material name="bricks" technique="tessellation" textures="bricks" height_scale="0.08"
            tess_mode="distance" tess_factor="16" tess_dist_min="1" tess_dist_max="4"/>
  <model shape="grid" material="bricks" tiling="2" subdivisions="16"/>
</scene>
