#version 450
#extension GL_GOOGLE_include_directive : require
// Tessellation control: distance-adaptive factors. Each outer factor depends only on its own edge
// (the distance from the eye to the edge's midpoint), so two patches sharing an edge agree on it and
// no cracks open. Factors are clamped to the device's limit.
#include "frame.glsl"
#include "material.glsl"

layout(vertices = 3) out;

layout(location = 0) in vec3 v_world_pos[];
layout(location = 1) in vec3 v_normal[];
layout(location = 2) in vec4 v_tangent[];
layout(location = 3) in vec2 v_uv[];
layout(location = 4) in float v_uv_length[];

layout(location = 0) out vec3 c_world_pos[];
layout(location = 1) out vec3 c_normal[];
layout(location = 2) out vec4 c_tangent[];
layout(location = 3) out vec2 c_uv[];
layout(location = 4) out float c_uv_length[];

float edge_factor(vec3 a, vec3 b) {
    float dist = distance(frame.eye.xyz, 0.5 * (a + b));
    float range = max(material.tess_dist_max - material.tess_dist_min, 1e-4);
    float t = clamp((dist - material.tess_dist_min) / range, 0.0, 1.0);
    return clamp(mix(material.tess_factor, 1.0, t), 1.0, frame.limits.x);
}

void main() {
    c_world_pos[gl_InvocationID] = v_world_pos[gl_InvocationID];
    c_normal[gl_InvocationID] = v_normal[gl_InvocationID];
    c_tangent[gl_InvocationID] = v_tangent[gl_InvocationID];
    c_uv[gl_InvocationID] = v_uv[gl_InvocationID];
    c_uv_length[gl_InvocationID] = v_uv_length[gl_InvocationID];
    if (gl_InvocationID == 0) {
        // Outer level i belongs to the edge opposite control point i.
        float e0 = edge_factor(v_world_pos[1], v_world_pos[2]);
        float e1 = edge_factor(v_world_pos[2], v_world_pos[0]);
        float e2 = edge_factor(v_world_pos[0], v_world_pos[1]);
        gl_TessLevelOuter[0] = e0;
        gl_TessLevelOuter[1] = e1;
        gl_TessLevelOuter[2] = e2;
        gl_TessLevelInner[0] = max(e0, max(e1, e2));
    }
}
