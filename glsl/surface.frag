#version 450
#extension GL_GOOGLE_include_directive : require
// `demote` leaves a discarded pixel running as a helper, so its quad's derivatives stay defined.
#extension GL_EXT_demote_to_helper_invocation : require
// Surface pass, fragment stage: the uber-shader of every technique. One of TECH_* selects the
// technique (TECH_AUTO: the tuner's, per view band); SELF_SHADOW, SPECULAR_MAP, AO_MAP, ALPHA_TEST, MEASURE, DEPTH_OFFSET, MIP_LOD,
// SILHOUETTE, CELL_WALK and UV_SHADING are options (src/permutation.rs).
#include "frame.glsl"
#include "material.glsl"
#include "tangent_space.glsl"
#include "lighting.glsl"
#include "cost.glsl"
#if defined(TECH_PARALLAX) || defined(TECH_STEEP) || defined(TECH_RELIEF) || defined(TECH_POM) \
    || defined(TECH_REFERENCE) || defined(TECH_MAXMIP) || defined(TECH_PACKED_MAXMIP)         \
    || defined(TECH_CONE) || defined(TECH_AUTO)
#define PARALLAX_FAMILY 1
#include "parallax.glsl"
#endif
#if defined(TECH_MAXMIP) || defined(TECH_PACKED_MAXMIP) || defined(TECH_AUTO)
#include "maxmip_walk.glsl"
#endif
#if defined(TECH_MAXMIP) || defined(TECH_AUTO)
#include "maxmip.glsl"
#endif
#ifdef TECH_PACKED_MAXMIP
#include "packed_maxmip.glsl"
#endif
#ifdef TECH_AUTO
#include "auto.glsl"
#endif
#ifdef TECH_CONE
#include "cone.glsl"
#endif
#if defined(TECH_STEEP) || defined(TECH_RELIEF) || defined(TECH_POM)
#define LAYERED_SEARCH 1
#include "silhouette.glsl"
#endif
// Which techniques take mip_lod and the distance fade (Technique::supports_lod_fade).
#if defined(TECH_PARALLAX) || defined(LAYERED_SEARCH)
#define LOD_FADE_OPTIONS true
#else
#define LOD_FADE_OPTIONS false
#endif
#ifdef DEPTH_OFFSET
#include "depth_offset.glsl"
#endif

layout(location = 0) in vec3 v_world_pos;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 3) in vec2 v_uv;
layout(location = 4) in float v_uv_length;
layout(location = 8) in vec4 v_colour;  // the vertex colour, multiplied into the base colour

layout(location = 0) out vec4 out_colour;
#ifdef MEASURE
// The final texture coordinate (xy), compared with the exact oracle by the benchmark, and the
// pixel's cost: height-map reads (z) and loop-cap hits (w) (cost.glsl).
layout(location = 1) out vec4 out_measure;
// The scene material index of the surface, attributing each pixel's error to its material.
layout(location = 2) out uint out_material;
#endif

// At a grazing view the parallax family's offset reaches tens of texture repeats from the
// polygon's uv (V.z is clamped at MIN_VIEW_Z only), and llvmpipe reads a map at such coordinates
// very slowly. Where the offset is more than a repeat the maps are read in the tile's frame
// instead (the repeat wrap reads the same texels; the implicit LOD sees the jump at the tile's
// seam, as it sees the offset's own jumps). A smaller offset is read as it is, so every picture
// within a repeat is the same either way.
#ifdef PARALLAX_FAMILY
bool map_far = false;
#define SAMPLE_MAP(map, at) texture(map, map_far ? (at) - floor(at) : (at))
#else
#define SAMPLE_MAP(map, at) texture(map, at)
#endif

void main() {
    // Back faces reach this shader only for double-sided materials (culling removes them
    // otherwise): seen from behind, the surface faces the other way.
    vec3 normal = gl_FrontFacing ? v_normal : -v_normal;
    mat3 tbn = tangent_frame(normal, v_tangent);
    vec3 view_ts = normalize_or(transpose(tbn) * (frame.eye.xyz - v_world_pos), vec3(0.0, 0.0, 1.0));
    vec2 uv = v_uv;
    float hit_depth = 0.0;     // layer units, for the self-shadow march
    float hit_depth_uv = 0.0;  // uv units below the polygon, for the depth offset

#ifdef PARALLAX_FAMILY
    begin_search(v_uv, v_world_pos, LOD_FADE_OPTIONS);
#endif
#if defined(TECH_PARALLAX)
    uv = parallax_uv(v_uv, view_ts, hit_depth_uv);
#elif defined(TECH_MAXMIP)
    uv = maxmip_uv(v_uv, view_ts, hit_depth);
#elif defined(TECH_PACKED_MAXMIP)
    uv = packed_maxmip_uv(v_uv, view_ts, hit_depth);
#elif defined(TECH_AUTO)
    vec4 band = auto_band(view_ts);
    int kind = int(band.x);
    if (kind == AUTO_MAXMIP) {
        uv = maxmip_uv(v_uv, view_ts, hit_depth);
    } else if (kind == AUTO_PARALLAX) {
        uv = parallax_uv(v_uv, view_ts, hit_depth_uv);
    } else if (kind != AUTO_NORMAL) {
        LayerHit hit = steep_search(v_uv, view_ts, auto_layer_count(band, view_ts), false);
        if (kind == AUTO_RELIEF) {
            hit = relief_refine(hit, int(band.w));
        } else if (kind == AUTO_POM) {
            hit = pom_refine(hit, int(band.w));
        }
        uv = hit_uv(hit);
        hit_depth = hit.layer;
    }
#elif defined(TECH_CONE)
    LayerHit coned = cone_trace(v_uv, view_ts);
    uv = hit_uv(coned);
    hit_depth = coned.layer;
#elif defined(TECH_REFERENCE)
    LayerHit hit = relief_refine(steep_search(v_uv, view_ts, REFERENCE_LAYERS, false),
                                 REFERENCE_BINARY_STEPS);
    uv = hit_uv(hit);
#elif defined(LAYERED_SEARCH)
#ifdef SILHOUETTE
    // Before the fade's test: mesh_frame takes derivatives, which need uniform control flow.
    MeshFrame mesh = mesh_frame(v_world_pos, normal, tbn, v_uv, v_uv_length);
#endif
    // Past the distance fade's end the pixel is normal mapping's: no search (lod_fade.glsl).
    if (search_fade > 0.0) {
        // The search by permutation, not by a test (permutation.rs, `silhouette`).
#ifdef SILHOUETTE
        bool left;
        LayerHit hit = silhouette_search(v_uv, view_ts, layer_count(view_ts), mesh, left);
        if (left) {
            demote;
        }
#else
        LayerHit hit = steep_search(v_uv, view_ts, layer_count(view_ts),
                                    material_flag(FLAG_LAYER_JITTER));
#endif
#if defined(TECH_RELIEF)
        hit = relief_refine(hit, int(material.binary_steps));
#elif defined(TECH_POM)
        hit = pom_refine(hit, int(material.secant_steps));
#endif
        uv = hit_uv(hit);
        hit_depth = hit.layer;
    }
#endif
#if defined(TECH_MAXMIP) || defined(TECH_PACKED_MAXMIP) || defined(TECH_CONE) || defined(LAYERED_SEARCH)
    hit_depth_uv = hit_depth * search_height_scale;
#elif defined(TECH_AUTO)
    if (kind != AUTO_PARALLAX && kind != AUTO_NORMAL) {
        hit_depth_uv = hit_depth * search_height_scale;
    }
#endif
#ifdef DEPTH_OFFSET
    write_hit_depth(v_world_pos, view_ts, hit_depth_uv, v_uv_length);
#endif

#ifdef PARALLAX_FAMILY
    map_far = any(greaterThan(abs(uv - v_uv), vec2(1.0)));
    vec4 bounds = material.uv_bounds;
    if (material_flag(FLAG_EDGE_DISCARD)
        && (uv.x < bounds.x || uv.y < bounds.y || uv.x > bounds.z || uv.y > bounds.w)) {
        demote;
    }
#endif

#ifdef ALPHA_TEST
    // At the final uv, so a parallax-shifted mask stays on the shifted colour; the alpha glTF
    // defines: the colour map's times the base colour's times the vertex colour's.
    float coverage = SAMPLE_MAP(colour_map, uv).a * material.base_colour.a * v_colour.a;
    if (coverage < material.alpha_cutoff) {
        demote;
    }
#endif

    SurfacePoint s;
    // The surface's opacity, the colour map's alpha: what an alpha_blend pipeline blends by (the
    // others do not blend, so the value is unused there).
    float alpha = 1.0;
#ifdef UV_SHADING
    // settings.map_reads off: the final uv as the colour, the polygon's normal; the search above
    // is the same and its uv is used, so only the maps' reads and their filtering are left out.
    s.albedo = vec3(fract(uv), 0.5);
    s.normal_ts = vec3(0.0, 0.0, 1.0);
#else
    s.albedo = material.base_colour.rgb * v_colour.rgb;
    alpha = material.base_colour.a * v_colour.a;
    if (material_flag(FLAG_USE_COLOUR_MAP)) {
        vec4 base = SAMPLE_MAP(colour_map, uv);
        s.albedo *= base.rgb;
        alpha *= base.a;
    }
#ifdef TECH_TEXTURE
    s.normal_ts = vec3(0.0, 0.0, 1.0);
#else
    vec3 n = SAMPLE_MAP(normal_map, uv).xyz * 2.0 - 1.0;
    if ((material.flags.y & MAP_FLAG_NORMAL_XY) != 0u) {
        n.z = sqrt(max(0.0, 1.0 - dot(n.xy, n.xy)));
    }
    n.xy *= vec2(material.normal_scale, material.normal_y_sign * material.normal_scale);
    s.normal_ts = normalize_or(n, vec3(0.0, 0.0, 1.0));
#endif
#endif
    s.view_ts = view_ts;
    s.world_pos = v_world_pos;
    s.tbn = tbn;
    s.specular_mask = 1.0;
#ifdef SPECULAR_MAP
    if (material_flag(FLAG_USE_SPECULAR_MAP)) {
        s.specular_mask = SAMPLE_MAP(specular_map, uv).r;
    }
#endif
    s.ambient_occlusion = 1.0;
#ifdef AO_MAP
    if (material_flag(FLAG_USE_AO_MAP)) {
        s.ambient_occlusion = mix(1.0, SAMPLE_MAP(ao_map, uv).r, material.ao_strength);
    }
#endif
    bool metallic_roughness = material.shading == SHADING_METALLIC_ROUGHNESS;
    s.metallic = material.metallic;
    s.roughness = material.roughness;
    vec3 emission = vec3(0.0);
    if (metallic_roughness) {
#ifndef UV_SHADING
        vec4 metal_roughness = SAMPLE_MAP(metal_roughness_map, uv);
        s.roughness *= metal_roughness.g;
        s.metallic *= metal_roughness.b;
        emission = SAMPLE_MAP(emissive_map, uv).rgb;
#endif
        emission *= material.emissive.rgb * material.emissive_strength;
    }

    vec3 colour = vec3(0.0);
    float shadow_sum = 0.0;
    int light_count = min(int(frame.term_switches.w), MAX_LIGHTS);
    for (int i = 0; i < light_count; i++) {
        Light light = frame.lights[i];
        if (light.colour_enabled.a == 0.0) {
            continue;
        }
        vec3 to_light;
        float falloff;
        light_incidence(light, v_world_pos, to_light, falloff);
        vec3 to_light_ts = transpose(tbn) * to_light;
        float shadow = 1.0;
#if defined(SELF_SHADOW) && defined(TECH_MAXMIP)
        shadow = mix(1.0, maxmip_shadow(uv, hit_depth, to_light_ts, height_samples),
                     clamp(material.shadow_strength, 0.0, 1.0));
#elif defined(SELF_SHADOW)
        shadow = self_shadow(uv, hit_depth, to_light_ts);
#endif
        shadow_sum += shadow;
        colour += metallic_roughness
            ? metallic_roughness_light(light, s, to_light_ts, falloff, shadow)
            : phong_light(light, s, to_light_ts, falloff, shadow);
    }
    colour += emission;
#ifdef SELF_SHADOW
    if (material_flag(FLAG_SHOW_SHADOW_ONLY)) {
        colour = vec3(light_count > 0 ? shadow_sum / float(light_count) : 1.0);
    }
#endif
    if (material_flag(FLAG_SHOW_COST)) {
        colour = cost_heat(float(height_samples));
    }
    // + 0: the host writes NaN there only to test that the stability suite catches a NaN pixel.
    out_colour = vec4(colour + frame.limits.w, alpha);
#ifdef MEASURE
    out_measure = vec4(uv, float(height_samples), float(loop_caps));
    out_material = uint(draw.normal_matrix[3].x);
#endif
}
