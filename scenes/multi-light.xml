<?xml version="1.0" encoding="UTF-8"?>
<!-- All three light types at once: a low warm sun, a blue point light that attenuates with
     distance, and a white spot light whose cone (soft between its inner and outer cut-offs) falls
     on a relief-mapped floor of the project's bricks, with a few shapes to catch the light. -->
<scene description="a directional, a point and a spot light on a relief-mapped floor and shapes">
  <settings tone_map="aces" background="0.01,0.01,0.02"/>
  <camera eye="0,3.2,4.6" target="0,0,0" fov_y="55"/>
  <light kind="directional" direction="-1,-0.5,-0.2" colour="1,0.7,0.45" ambient="0.05"
         diffuse="0.25" specular="0.1"/>
  <light kind="point" position="-1.5,0.7,0.8" colour="0.5,0.8,2" ambient="0" linear="0.3"
         quadratic="0.6"/>
  <light kind="spot" position="1.2,2.6,0.8" direction="-0.1,-1,-0.2" colour="1.6,1.6,1.5"
         ambient="0" inner="14" outer="22" linear="0.05" quadratic="0.02"/>

  <material name="floor" technique="relief" textures="bricks" height_scale="0.04"
            self_shadow="true"/>
  <material name="tiles" technique="pom" textures="tiles" height_scale="0.04" shininess="64"/>
  <material name="sine" technique="normal" textures="sine"/>

  <model shape="plane" material="floor" scale="3,1,3" tiling="4"/>
  <model shape="sphere" material="tiles" position="1.2,0.5,0.3" scale="0.5,0.5,0.5"
         tiling="2"/>
  <model shape="torus" material="sine" position="-1.4,0.35,-0.3" rotation="70,0,0"
         scale="0.5,0.5,0.5"/>
  <model shape="cube" material="tiles" position="0,0.35,-1.2" rotation="0,30,0"
         scale="0.35,0.35,0.35"/>
</scene>
