#version 450
#extension GL_GOOGLE_include_directive : require
// Surface pass, vertex stage. Variants: VERT_STANDARD, VERT_DISPLACED (moves the vertex along -N by
// the height field), VERT_TESSELLATED (hands world-space control points to surface.tesc).
#include "frame.glsl"
#include "material.glsl"
#include "tangent_space.glsl"
#include "displacement.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;
layout(location = 4) in float in_uv_length;
layout(location = 5) in vec3 in_weld_normal;
layout(location = 6) in vec2 in_weld_uv;
layout(location = 7) in vec2 in_weld;  // x = the weld's uv_length, y = 1 on a seam
layout(location = 8) in vec4 in_colour; // the vertex colour (glTF's COLOR_0), white where none

layout(location = 0) out vec3 v_world_pos;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_tangent;
layout(location = 3) out vec2 v_uv;
layout(location = 4) out float v_uv_length;
#ifdef VERT_TESSELLATED
layout(location = 5) out vec3 v_weld_dir;  // world displacement per unit of depth, welded
layout(location = 6) out vec2 v_weld_uv;
layout(location = 7) out float v_seam;
#endif
layout(location = 8) out vec4 v_colour;

// World displacement per unit of depth: along the normal times the world length of a uv unit.
// Off seams the vertex's own frame (as before welding); on a seam the position's welded one, in
// object space through the model matrix, so that every copy gets the same vector.
vec3 displacement_dir(vec3 n, float uv_length) {
    return in_weld.y > 0.5 ? mat3(draw.model) * (in_weld_normal * in_weld.x) : n * uv_length;
}

void main() {
    vec3 world = (draw.model * vec4(in_position, 1.0)).xyz;
    vec3 n = normalize_or(mat3(draw.normal_matrix) * in_normal, vec3(0.0, 1.0, 0.0));
    vec3 t = mat3(draw.model) * in_tangent.xyz;
    // World length of one texture-coordinate unit: the object-space length times the model's stretch.
    float uv_length = in_uv_length * length(t);
#ifdef VERT_DISPLACED
    world -= displacement_dir(n, uv_length) * depth_below(in_weld_uv);
#endif
#ifdef VERT_TESSELLATED
    v_weld_dir = displacement_dir(n, uv_length);
    v_weld_uv = in_weld_uv;
    v_seam = in_weld.y;
#endif
    v_world_pos = world;
    v_normal = n;
    v_tangent = vec4(normalize_or(t, perpendicular(n)), in_tangent.w);
    v_uv = in_uv;
    v_colour = in_colour;
    v_uv_length = uv_length;
    gl_Position = frame.view_proj * vec4(world, 1.0);
}
