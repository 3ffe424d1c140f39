#version 450
#extension GL_GOOGLE_include_directive : require
// Tessellation evaluation: interpolate the patch and displace along -N by the height field, the
// same surface as the parallax family builds (docs/architecture.md, section 5). Corners displace by
// their position's welded attributes, and points on an edge between two seam vertices by the two
// corners' displacements interpolated, so the patches on either side of a UV seam meet
// (src/geometry/weld.rs).
#include "frame.glsl"
#include "material.glsl"
#include "tangent_space.glsl"
#include "displacement.glsl"

// `cw` here is counter-clockwise on screen: Vulkan's tessellation domain origin is the upper left,
// which mirrors the domain relative to OpenGL's.
layout(triangles, equal_spacing, cw) in;

layout(location = 0) in vec3 c_world_pos[];
layout(location = 1) in vec3 c_normal[];
layout(location = 2) in vec4 c_tangent[];
layout(location = 3) in vec2 c_uv[];
layout(location = 4) in float c_uv_length[];
layout(location = 5) in vec3 c_weld_dir[];
layout(location = 6) in vec2 c_weld_uv[];
layout(location = 7) in float c_seam[];
layout(location = 8) in vec4 c_colour[];

layout(location = 0) out vec3 v_world_pos;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_tangent;
layout(location = 3) out vec2 v_uv;
layout(location = 4) out float v_uv_length;
layout(location = 8) out vec4 v_colour;

// A barycentric coordinate this close to 0 is on the patch's edge (the tessellator makes the third
// coordinate as 1 - u - v, which may miss 0 by a rounding error; interior points are >= 1/64 away).
const float ON_EDGE = 1e-5;


// The welded displacement of corner i.
vec3 corner_displacement(int i) {
    return c_weld_dir[i] * depth_below(c_weld_uv[i]);
}

// Whether the point lies on the edge opposite corner i and that edge joins two seam vertices.
bool on_seam_edge(vec3 w, int i) {
    int j = (i + 1) % 3;
    int k = (i + 2) % 3;
    return w[i] < ON_EDGE && c_seam[j] > 0.5 && c_seam[k] > 0.5;
}

void main() {
    vec3 w = gl_TessCoord;
    vec3 pos = w.x * c_world_pos[0] + w.y * c_world_pos[1] + w.z * c_world_pos[2];
    vec3 n = normalize_or(w.x * c_normal[0] + w.y * c_normal[1] + w.z * c_normal[2], c_normal[0]);
    vec3 t = w.x * c_tangent[0].xyz + w.y * c_tangent[1].xyz + w.z * c_tangent[2].xyz;
    vec2 uv = w.x * c_uv[0] + w.y * c_uv[1] + w.z * c_uv[2];
    float uv_length = w.x * c_uv_length[0] + w.y * c_uv_length[1] + w.z * c_uv_length[2];
    // No derivatives in this stage: explicit LOD 0, the height map's only level.
    vec3 displacement = n * uv_length * depth_below(uv);
    for (int i = 0; i < 3; i++) {
        if (w[i] > 1.0 - ON_EDGE) {
            displacement = corner_displacement(i);
        } else if (on_seam_edge(w, i)) {
            int j = (i + 1) % 3;
            int k = (i + 2) % 3;
            displacement = (w[j] * corner_displacement(j) + w[k] * corner_displacement(k))
                / max(w[j] + w[k], ON_EDGE);
        }
    }
    pos -= displacement;
    v_world_pos = pos;
    v_normal = n;
    v_tangent = vec4(normalize_or(t, perpendicular(n)), c_tangent[0].w);
    v_uv = uv;
    v_colour = w.x * c_colour[0] + w.y * c_colour[1] + w.z * c_colour[2];
    v_uv_length = uv_length;
    gl_Position = frame.view_proj * vec4(pos, 1.0);
}
