// Silhouettes on curved meshes (issue 13, `silhouette`), after Oliveira and Policarpo, "An
// efficient representation for surface details" (2005): near a point the base surface is the
// quadric z = -1/2 (x, y) S (x, y)^T below its tangent plane, S the shape operator. A straight view
// ray that enters the polygon sinks below the tangent plane, but the curved surface falls away
// from the plane too: the ray's depth under the *surface* is its depth under the plane minus the
// quadric's. Where that goes negative before the ray meets the relief, the ray has left the
// object: the fragment is discarded, and the relief gets a silhouette inside the mesh's outline.
// Requires parallax.glsl.
//
// S comes from the screen derivatives of the interpolated normal and position (dN = S dP over a
// triangle whose vertex normals are smooth), so no per-vertex data is needed; it is per triangle,
// exact on a sphere up to the mesh's faceting. The paper's per-vertex quadric coefficients would be
// smoother across triangles.

// The shape operator in the tangent frame, per uv unit: S * duv is how much the (unit) normal
// turns when the point moves by duv. Call in uniform control flow (derivatives).
mat2 shape_operator(vec3 world_pos, vec3 normal, mat3 tbn, float uv_length) {
    vec3 dpx = dFdx(world_pos), dpy = dFdy(world_pos);
    vec3 dnx = dFdx(normal), dny = dFdy(normal);
    vec2 px = vec2(dot(dpx, tbn[0]), dot(dpx, tbn[1])) / max(uv_length, 1e-20);
    vec2 py = vec2(dot(dpy, tbn[0]), dot(dpy, tbn[1])) / max(uv_length, 1e-20);
    vec2 nx = vec2(dot(dnx, tbn[0]), dot(dnx, tbn[1]));
    vec2 ny = vec2(dot(dny, tbn[0]), dot(dny, tbn[1]));
    mat2 p = mat2(px, py);
    float det = determinant(p);
    if (abs(det) < 1e-20) {
        return mat2(0.0);
    }
    mat2 s = mat2(nx, ny) * inverse(p);
    // Symmetric in theory; averaging the off-diagonal halves the noise of the estimate.
    float off = 0.5 * (s[0][1] + s[1][0]);
    return mat2(s[0][0], off, off, s[1][1]);
}

// Steep search against the curved surface: as steep_search, with the ray's depth (layer units)
// measured under the quadric instead of the tangent plane. `left` is set when the ray rises
// above the surface before it meets the relief (the fragment is past the silhouette).
LayerHit silhouette_search(vec2 uv0, vec3 v, float n, mat2 s, out bool left) {
    LayerHit hit = search_start(uv0, v, n);
    left = false;
    float fall = 0.5 * dot(hit.step_uv, s * hit.step_uv) / max(search_height_scale, 1e-20);
    // The curved surface can hold the ray longer than the plane's n layers: up to 4n steps.
    int max_steps = min(4 * int(ceil(n)) + 4, MAX_LAYER_STEPS);
    for (int i = 1; i <= max_steps && hit.layer < hit.surface; i++) {
        hit.uv -= hit.step_uv;
        float k = float(i);
        float layer = k / n - fall * k * k;
        // The refinements take the layer before as `layer - step_depth`: keep that true.
        hit.step_depth = layer - hit.layer;
        hit.layer = layer;
        if (hit.layer < 0.0 || hit.layer > 1.0 + 1.0 / n) {
            // Above the surface again, or past the field's bottom without meeting it (the relief
            // never holds a ray that deep): no hit.
            left = true;
            break;
        }
        hit.surface = depth_at(hit.uv);
    }
    loop_caps += (!left && hit.layer < hit.surface) ? 1u : 0u;
    left = left || hit.layer < hit.surface;
    return hit;
}
