#version 450
#extension GL_GOOGLE_include_directive : require
// Tessellation control: adaptive factors, in screen mode (the edge's length on screen over the
// target edge length) or distance mode (the thesis': the eye's distance to the edge's midpoint).
// Each outer factor depends only on its own edge's end points, so two patches sharing an edge agree
// on it and no cracks open. The renderer's triangle budget scales every factor (frame.limits.y);
// factors are capped at tess_factor and the device's limit. src/render/tess_budget.rs mirrors
// edge_factor on the CPU to estimate a frame's triangles: change both together.
#include "frame.glsl"
#include "material.glsl"

layout(vertices = 3) out;

layout(location = 0) in vec3 v_world_pos[];
layout(location = 1) in vec3 v_normal[];
layout(location = 2) in vec4 v_tangent[];
layout(location = 3) in vec2 v_uv[];
layout(location = 4) in float v_uv_length[];
layout(location = 5) in vec3 v_weld_dir[];
layout(location = 6) in vec2 v_weld_uv[];
layout(location = 7) in float v_seam[];
layout(location = 8) in vec4 v_colour[];

layout(location = 0) out vec3 c_world_pos[];
layout(location = 1) out vec3 c_normal[];
layout(location = 2) out vec4 c_tangent[];
layout(location = 3) out vec2 c_uv[];
layout(location = 4) out float c_uv_length[];
layout(location = 5) out vec3 c_weld_dir[];
layout(location = 6) out vec2 c_weld_uv[];
layout(location = 7) out float c_seam[];
layout(location = 8) out vec4 c_colour[];

// Near-zero distances (the eye on an edge) stay finite; the cap below bounds the factor anyway.
const float MIN_EDGE_DISTANCE = 1e-6;

float edge_factor(vec3 a, vec3 b) {
    float dist = max(distance(frame.eye.xyz, 0.5 * (a + b)), MIN_EDGE_DISTANCE);
    float factor;
    if (material.tess_mode == TESS_MODE_SCREEN) {
        // The edge's length as a sphere's diameter at its midpoint, projected: independent of the
        // edge's orientation and finite behind the eye. proj[1][1] = 1 / tan(fov_y / 2).
        float pixels = distance(a, b) / dist * abs(frame.proj[1][1]) * 0.5 * frame.limits.z;
        factor = min(pixels / material.tess_edge_px, material.tess_factor);
    } else {
        float range = max(material.tess_dist_max - material.tess_dist_min, 1e-4);
        float t = clamp((dist - material.tess_dist_min) / range, 0.0, 1.0);
        factor = mix(material.tess_factor, 1.0, t);
    }
    return clamp(factor * frame.limits.y, 1.0, frame.limits.x);
}

void main() {
    c_world_pos[gl_InvocationID] = v_world_pos[gl_InvocationID];
    c_normal[gl_InvocationID] = v_normal[gl_InvocationID];
    c_tangent[gl_InvocationID] = v_tangent[gl_InvocationID];
    c_uv[gl_InvocationID] = v_uv[gl_InvocationID];
    c_colour[gl_InvocationID] = v_colour[gl_InvocationID];
    c_uv_length[gl_InvocationID] = v_uv_length[gl_InvocationID];
    c_weld_dir[gl_InvocationID] = v_weld_dir[gl_InvocationID];
    c_weld_uv[gl_InvocationID] = v_weld_uv[gl_InvocationID];
    c_seam[gl_InvocationID] = v_seam[gl_InvocationID];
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
