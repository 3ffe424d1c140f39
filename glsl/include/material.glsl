// Per-material data (set 1): the technique's parameter block and its texture maps.
// Layout mirrors `MaterialUniforms` in src/render/uniforms.rs. Unused maps are bound to 1x1 neutral
// textures, so every permutation shares one descriptor set layout.

const uint FLAG_OFFSET_LIMITING = 1u;
const uint FLAG_EDGE_DISCARD = 2u;
const uint FLAG_SHOW_SHADOW_ONLY = 4u;
const uint FLAG_USE_COLOUR_MAP = 8u;
const uint FLAG_USE_SPECULAR_MAP = 16u;
const uint FLAG_USE_AO_MAP = 32u;
const uint FLAG_SHOW_COST = 64u;
// 128: free (mip_lod is the MIP_LOD permutation, src/permutation.rs).
// 256: free (silhouette is the SILHOUETTE permutation, src/permutation.rs).
const uint FLAG_SOFT_SHADOW = 512u;

const float TESS_MODE_SCREEN = 0.0;
const float TESS_MODE_DISTANCE = 1.0;

layout(std140, set = 1, binding = 0) uniform MaterialBlock {
    float height_scale;        // depth of the field in texture-coordinate units
    float height_bias;         // the thesis' height sample bias (parallax only)
    float effect_clamp;        // the thesis' effect clamp: max parallax offset in uv units, 0 = off
    float shininess;
    float min_layers;
    float max_layers;
    float binary_steps;
    float shadow_strength;
    float tess_factor;
    float tess_dist_min;
    float tess_dist_max;
    float displacement_offset; // the thesis' position modifier, in uv units along -N
    float ao_strength;
    float normal_y_sign;       // +1 for DX normal maps (green = +B), -1 for GL maps
    float normal_scale;        // scales the normal map's x and y (glTF's normalTexture.scale)
    float secant_steps;        // POM's secant refinement steps, 0 = the thesis' POM
    float tess_mode;           // TESS_MODE_SCREEN or TESS_MODE_DISTANCE
    float tess_edge_px;        // screen mode: the edge length on screen to aim for, pixels
    float cone_steps;          // the cone technique's cone steps before its binary search
    float maxmip_iterations;   // the cap of maxmip's loops (node visits)
    vec4 uv_bounds;            // umin, vmin, umax, vmax of the model, for edge discard
    vec4 base_colour;          // multiplies the colour map (the colour when the map is off)
    uvec4 flags;               // x: FLAG_* bits
    vec4 sizing;               // x: layer_texels (texels per layer, 0 = the view-angle rule),
                               // y: fade_start, z: fade_end (world distances)
    vec4 bounds;               // x: maxmip_levels (hierarchy levels maxmip's walk uses, from
                               // level 0; 1 = the cell walk), y: cone's shortest step, layer
                               // units (1 / cone_layers; 0 = no floor), zw unused
} material;

layout(set = 1, binding = 1) uniform sampler2D colour_map;
layout(set = 1, binding = 2) uniform sampler2D normal_map;
// One mip level only, bilinear, repeat: `texture` and `textureLod(.., 0)` read the same field, the
// one the CPU oracle intersects exactly (docs/architecture.md, section 5).
layout(set = 1, binding = 3) uniform sampler2D height_map;
layout(set = 1, binding = 4) uniform sampler2D specular_map;
layout(set = 1, binding = 5) uniform sampler2D ao_map;
// The max-height hierarchy of the height map (src/surface/maxmip.rs), read with texelFetch only, for
// maxmip; the relaxed cone map (src/surface/cone.rs), read bilinearly, for cone; a 1x1 stand-in for
// techniques that read neither.
layout(set = 1, binding = 6) uniform sampler2D height_bounds;
// The averaged mip chain of the height map (src/surface/height_mips.rs), read with textureLod by
// materials with mip_lod only; a 1x1 stand-in otherwise. The oracle's field stays height_map.
layout(set = 1, binding = 7) uniform sampler2D height_mips;

bool material_flag(uint bit) {
    return (material.flags.x & bit) != 0u;
}
