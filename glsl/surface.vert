#version 450
#extension GL_GOOGLE_include_directive : require
// Surface pass, vertex stage. Variants: VERT_STANDARD, VERT_DISPLACED (moves the vertex along -N by
// the height field), VERT_TESSELLATED (hands world-space control points to surface.tesc).
#include "frame.glsl"
#include "material.glsl"
#include "tangent_space.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;
layout(location = 4) in float in_uv_length;

layout(location = 0) out vec3 v_world_pos;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_tangent;
layout(location = 3) out vec2 v_uv;
layout(location = 4) out float v_uv_length;

void main() {
    vec3 world = (draw.model * vec4(in_position, 1.0)).xyz;
    vec3 n = normalize_or(mat3(draw.normal_matrix) * in_normal, vec3(0.0, 1.0, 0.0));
    vec3 t = mat3(draw.model) * in_tangent.xyz;
    // World length of one texture-coordinate unit: the object-space length times the model's stretch.
    float uv_length = in_uv_length * length(t);
#ifdef VERT_DISPLACED
    float h = textureLod(height_map, in_uv, 0.0).r;
    world -= n * (material.height_scale * (1.0 - h) + material.displacement_offset) * uv_length;
#endif
    v_world_pos = world;
    v_normal = n;
    v_tangent = vec4(normalize_or(t, perpendicular(n)), in_tangent.w);
    v_uv = in_uv;
    v_uv_length = uv_length;
    gl_Position = frame.view_proj * vec4(world, 1.0);
}
