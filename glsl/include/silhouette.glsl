// Silhouettes on curved meshes (`silhouette`), after Oliveira and Policarpo, "An
// efficient representation for surface details" (2005): near a point the base surface bends away
// from its tangent plane, S the shape operator. A straight view ray that enters the polygon sinks
// below the tangent plane, but the curved surface falls away from the plane too: the ray's depth
// under the *surface* is its depth under the plane less the surface's fall. Where that goes
// negative before the ray meets the relief, the ray has left the object: the fragment is
// discarded, and the relief gets a silhouette inside the mesh's outline. Requires parallax.glsl.
//
// The surface is the tessellated reference's: each point of the mesh moved along its normal by
// height_scale * (1 - h) * uv_length at its own uv. Everything about the mesh comes from screen
// derivatives (mesh_frame), so no per-vertex data is needed; it is per triangle, exact on a sphere
// up to the mesh's faceting. The paper's per-vertex quadric coefficients would be smoother across
// triangles.

// The base surface around the pixel, in the tangent frame with offsets in uv_length units (the
// units the searches step in). Exact per triangle for what is affine on it (position, uv,
// uv_length); the normal's turn is the smooth vertex normals' over the triangle.
struct MeshFrame {
    // How much the (unit) normal turns per offset: the curvature, positive where convex.
    mat2 shape;
    // The mesh's uv per offset. The parallax family takes one uv unit to be as long along v as
    // along u (uv_length); on a sphere a v unit is 1/sin(latitude) times longer, on the torus up
    // to 1.5 times, so without this the search reads the relief at the wrong v.
    mat2 uv_map;
    // How uv_length changes per offset, relative to the pixel's: the displaced surface scales each
    // point's depth by its own (on a sphere as sin(latitude)), and the same change bends the
    // mesh's u lines (below).
    vec2 uv_length_slope;
};

// Call in uniform control flow (derivatives).
MeshFrame mesh_frame(vec3 world_pos, vec3 normal, mat3 tbn, vec2 uv, float uv_length) {
    MeshFrame m;
    m.shape = mat2(0.0);
    m.uv_map = mat2(1.0);
    m.uv_length_slope = vec2(0.0);
    float unit = max(uv_length, 1e-20);
    vec3 dpx = dFdx(world_pos), dpy = dFdy(world_pos);
    vec3 dnx = dFdx(normal), dny = dFdy(normal);
    mat2 p = mat2(vec2(dot(dpx, tbn[0]), dot(dpx, tbn[1])),
                  vec2(dot(dpy, tbn[0]), dot(dpy, tbn[1]))) / unit;
    vec2 dux = dFdx(uv), duy = dFdy(uv);
    vec2 dl = vec2(dFdx(uv_length), dFdy(uv_length)) / unit;
    if (abs(determinant(p)) < 1e-20) {
        return m;
    }
    mat2 inv = inverse(p);
    mat2 s = mat2(vec2(dot(dnx, tbn[0]), dot(dnx, tbn[1])),
                  vec2(dot(dny, tbn[0]), dot(dny, tbn[1]))) * inv;
    // Symmetric in theory; averaging the off-diagonal halves the noise of the estimate.
    float off = 0.5 * (s[0][1] + s[1][0]);
    m.shape = mat2(s[0][0], off, off, s[1][1]);
    m.uv_map = mat2(dux, duy) * inv;
    m.uv_length_slope = transpose(inv) * dl;
    return m;
}

// Steep search against the curved surface. With t the ray's depth under the tangent plane (layer
// units), the ray is at the offset t * dir. Along dir the surface is taken as the circle of its
// normal curvature k, so the ray's depth under it, and the surface point it is over, are exact on
// a sphere: the quadric z = k w^2 / 2 falls short by about k^3 w^4 / 8, a few tenths of a pixel
// (estimated) where a ray grazing the deepest relief leaves in the test's views. The layers split the part of the path that can meet the relief, up to where the ray
// leaves the object or reaches the field's bottom, into n steps: with the plane's spacing a ray
// near the outline, under the surface for a short stretch, left it within one or two layers.
// `left` is set when the ray rises above the surface before it meets the relief (the fragment is
// past the silhouette).
LayerHit silhouette_search(vec2 uv0, vec3 v, float n, MeshFrame mesh, out bool left) {
    LayerHit hit = search_start(uv0, v, n, 0.0);
    left = false;
    float scale = max(search_height_scale, 1e-20);
    vec2 dir = v.xy / max(v.z, MIN_VIEW_Z) * search_height_scale;
    float len = length(dir);
    float k = len > 0.0 ? dot(dir, mesh.shape * dir) / (len * len) : 0.0;
    // The ray leaves the circle at t = 1 / q; near t = 0 its depth is t - q t^2. That depth peaks
    // at 1 / (4 q): below 1 the ray leaves, else it reaches the bottom near the smaller root of
    // t - q t^2 = 1 (written so that q <= 0, a saddle or a hollow, needs no case of its own).
    float q = 0.5 * k * (search_height_scale * search_height_scale + len * len) / scale;
    float t_end = q > 0.25 ? 1.0 / q : 2.0 / (1.0 + sqrt(max(1.0 - 4.0 * q, 0.0)));
    float dt = t_end / n;
    vec2 start = hit.uv;
    // The mesh's u lines are not straight: where uv_length changes along v (a sphere's latitudes)
    // a ray heading along u drifts in v, as a great circle leaves a latitude. With the rates of
    // change of the metric (uv_length along v; the v length taken as constant, as on the built-in
    // surfaces of revolution) the uv along the ray gets its second-order (geodesic) terms.
    mat2 to_offset = abs(determinant(mesh.uv_map)) > 1e-20 ? inverse(mesh.uv_map) : mat2(1.0);
    float slope_v = dot(mesh.uv_length_slope, to_offset[1]);  // d(ln uv_length) / dv
    float v_length2 = max(dot(to_offset[1], to_offset[1]), 1e-20);  // (|dP/dv| / uv_length)^2
    // Past t_end the steps go on at the same spacing: beyond the exit the depth turns negative
    // within a step, and beyond the bottom the field can still be deeper than 1 where uv_length
    // grows along the ray (the depth scaling below). Up to twice the path.
    int max_steps = min(2 * int(ceil(n)) + 1, MAX_LAYER_STEPS);
    for (int i = 1; i <= max_steps && hit.layer < hit.surface; i++) {
        float t = float(i) * dt;
        float plane = t * search_height_scale;  // depth under the tangent plane, uv units
        float w = t * len;
        float root = sqrt(k * w * k * w + (1.0 - k * plane) * (1.0 - k * plane));
        float layer = (2.0 * plane - k * (plane * plane + w * w)) / (1.0 + root) / scale;
        if (layer < 0.0) {
            left = true;
            break;
        }
        // The surface point the ray is over: the displaced surface moves each point along its own
        // normal and the normals fan out with the curvature, so a point deep under the surface
        // lies over a point further on than its offset (13% at the sphere's full depth).
        float kw = abs(k) * w;
        vec2 foot = t * dir * (kw > 1e-6 ? atan(kw, 1.0 - k * plane) / kw : 1.0);
        vec2 d = -(mesh.uv_map * foot);
        d += vec2(-slope_v * d.x * d.y, 0.5 * slope_v / v_length2 * d.x * d.x);
        // The refinements take the layer before as `layer - step_depth` at `uv + step_uv`, its
        // depth (for POM's secant steps) as `above`.
        hit.above = hit.surface;
        hit.step_uv = hit.uv - (start + d);
        hit.step_depth = layer - hit.layer;
        hit.uv = start + d;
        hit.layer = layer;
        hit.surface = depth_at(hit.uv) * max(1.0 + dot(mesh.uv_length_slope, foot), 0.0);
    }
    loop_caps += (!left && hit.layer < hit.surface) ? 1u : 0u;
    left = left || hit.layer < hit.surface;
    return hit;
}
