// Per-material data (set 1): the technique's parameter block and its texture maps. Unused maps are
// bound to 1x1 neutral textures, so every permutation shares one descriptor set layout.

// The parameter block: one float per uniform row of src/model/material_params.rs, in its order,
// then uv_bounds, base_colour, flags, normal_y_sign, cone_min_step, auto's bands and the emissive
// colour; the FLAG_* bits and the choices' values (TESS_MODE_*, SHADING_*).
#include "material_block.glsl"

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
// Metallic-roughness shading's maps (material.shading): roughness in green, metalness in blue,
// linear; the emissive colour, sRGB. White stand-ins where a material has none.
layout(set = 1, binding = 8) uniform sampler2D metal_roughness_map;
layout(set = 1, binding = 9) uniform sampler2D emissive_map;
// The hierarchy's bounds packed 16 to a texel (src/surface/packed_maxmip.rs), unsigned integers
// read with texelFetch only, for packed-maxmip; a 1x1 stand-in otherwise.
layout(set = 1, binding = 10) uniform usampler2D packed_bounds;

bool material_flag(uint bit) {
    return (material.flags.x & bit) != 0u;
}
