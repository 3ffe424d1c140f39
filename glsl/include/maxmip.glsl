// Maximum-mipmap (quadtree) tracing: a walk over the max-height hierarchy of the height map
// (src/surface/maxmip.rs) that can never step over the bilinear surface (docs/architecture.md,
// section 5), with the exact ray/bilinear-patch hit at the finest level (Tevs, Ihrke and Seidel,
// I3D 2008). Requires maxmip_walk.glsl (the walk), material.glsl, cost.glsl and parallax.glsl;
// `maxmip_uv` adds a trace's reads and cap to cost.glsl's counts.
//
// Each visit reads one texel of the hierarchy and counts 1 sample (at level 0 the texel holds the
// cell's four corners, as a bilinear read elsewhere counts 1 for its four).

// A walk from `uv` along `dp`, at the level of the ray's travel (maxmip_travel_level) rather than
// at the top: the nodes above would only be descended through, a read each.
MaxMipWalk maxmip_start(vec2 uv, vec2 dp) {
#ifdef CELL_WALK
    // maxmip_levels is 1: level 0 only, constant, so none of the level choice is in the shader.
    return maxmip_walk_from(uv, dp, 0, 0);
#else
    // material.maxmip_levels: the levels the walk may use, from level 0 up.
    int top = clamp(int(material.maxmip_levels) - 1, 0, textureQueryLevels(height_bounds) - 1);
    return maxmip_walk_from(uv, dp, top, maxmip_travel_level(dp));
#endif
}

// A node's least depth, 1 - its highest point: the largest channel of its texel (a bilinear patch
// peaks at a corner).
float maxmip_texel_bound(vec4 texel) {
    return 1.0 - max(max(texel.r, texel.g), max(texel.b, texel.a));
}

// The current node's texel: at level 0 the cell's four corner texels (r: (i, j), g: (i + 1, j),
// b: (i, j + 1), a: (i + 1, j + 1), repeat wrap included; src/surface/maxmip.rs), above it the
// node's bound in every channel. One read per visit at any level, unfiltered: exactly the stored
// texels (the GPU's 8-bit filter weights never enter).
vec4 maxmip_texel(MaxMipWalk w) {
    return texelFetch(height_bounds, w.node, w.level);
}

// The cell walk (maxmip_levels = 1): no hierarchy, the ray steps from cell to cell in the order
// it crosses them (grid tracing: Musgrave, "Grid tracing: fast ray tracing for height fields",
// 1988) and meets each cell's patch exactly, one read per cell. The same answer as the
// hierarchy's walk when neither is capped; it cannot skip open space, but its loop is shorter (no
// bound test, descent or climb), so where the hit is a few cells away (views near the normal,
// fields with features everywhere such as white noise) it is the cheaper of the two. A loop of its
// own, not maxmip_trace's with the top at level 0, which is the slower of the two on the bench
// scene. The crossings are stepped incrementally (Amanatides and Woo, "A fast voxel traversal
// algorithm", 1987): the next crossing on the axis just crossed is one cell's t further, an add
// where maxmip_exits divides.
MaxMipHit maxmip_cells(MaxMipHit hit, vec2 uv0, vec2 duv, MaxMipWalk w) {
    float t = 0.0;
    MaxMipCell c = MaxMipCell(vec3(0.0), 1.0, false);
    vec2 exits = maxmip_exits(w);
    vec2 cell_t = maxmip_cell_t(w.dp);
    for (int i = 0; i < int(material.maxmip_iterations); i++) {
        float t_exit = min(exits.x, exits.y);
        hit.samples += 1u;
        c = maxmip_meet(w, maxmip_texel(w), t, t_exit);
        if (c.reached || t_exit >= 1.0) {
            hit.capped = false;
            break;
        }
        t = t_exit;
        // Into the next cell through the line crossed first (x on a tie), across the tile's edge
        // into the next repeat. Not maxmip_leave: its climb and general wrap would slow this
        // loop down for nothing.
        ivec2 axis = exits.x <= exits.y ? ivec2(1, 0) : ivec2(0, 1);
        exits += vec2(axis) * cell_t;
        ivec2 node = w.node + axis * w.dir;
        ivec2 over = ivec2(greaterThanEqual(node, w.size));
        ivec2 under = ivec2(lessThan(node, ivec2(0)));
        w.node = node + w.size * (under - over);
        w.origin += w.size * (over - under);
    }
    return maxmip_hit(hit, uv0, duv, t, c);
}

MaxMipHit maxmip_trace(vec2 uv0, vec3 v) {
    MaxMipHit hit;
    hit.samples = 0u;
    hit.capped = true;
    vec2 duv = -v.xy / max(v.z, MIN_VIEW_Z) * search_height_scale;
    MaxMipWalk w = maxmip_start(uv0, duv * vec2(textureSize(height_map, 0)));
#ifdef CELL_WALK
    // By permutation (maxmip_levels 1), not by a test: llvmpipe ran the hierarchy's loop too.
    return maxmip_cells(hit, uv0, duv, w);
#else
    float t = 0.0;
    MaxMipCell c = MaxMipCell(vec3(0.0), 1.0, false);
    for (int i = 0; i < int(material.maxmip_iterations); i++) {
        vec2 exits = maxmip_exits(w);
        float t_exit = min(exits.x, exits.y);
        // One read: the node's bound, and at level 0 the cell's patch too.
        vec4 g = maxmip_texel(w);
        float bound = maxmip_texel_bound(g);
        hit.samples += 1u;
        // The ray leaves the node before it gets as deep as the node's bound: skip it.
        bool skip = bound >= t_exit;
        if (!skip) {
            t = max(t, bound);
            if (w.level > 0) {
                maxmip_descend(w, t);
                continue;
            }
            c = maxmip_meet(w, g, t, t_exit);
            if (c.reached || t_exit >= 1.0) {
                hit.capped = false;
                break;
            }
        }
        t = t_exit;
        maxmip_leave(w, exits, skip);
    }
    return maxmip_hit(hit, uv0, duv, t, c);
#endif
}

// Depth (layer units) by which the surface must rise above a shadow ray to occlude it: the ray
// starts on the surface, which must not shadow itself through rounding.
const float MAXMIP_SHADOW_EPSILON = 1e-4;

// Self-shadow with the same walk: 1 = lit, 0 = occluded. From the hit (`uv`, depth `t0` in layer
// units) toward the light `l` (tangent space) the ray rises, depth(s) = t0 - s for s in [0, t0],
// so its deepest point in a node is where it enters: a node whose highest point is not above the
// ray there is skipped; otherwise it descends, and at level 0 the patch is tested exactly (the
// largest of g = h - (1 - depth) at both ends and at the quadratic's vertex). Hard: the first
// patch that rises above the ray shadows the point. Soft (FLAG_SOFT_SHADOW): the walk goes on to
// the top and the occlusion is the largest rise above the ray times the nearness of where it
// rises (1 - s / t0), the layered searches' multiplier (parallax.glsl, self_shadow) on the exact
// patches: a point lit by the hard test is lit by the soft one, and no point gets brighter.
float maxmip_shadow(vec2 uv, float t0, vec3 l, inout uint samples) {
    if (l.z <= 0.0 || t0 <= 0.0) {
        return 1.0;
    }
    vec2 duv = l.xy / max(l.z, MIN_VIEW_Z) * search_height_scale;
    MaxMipWalk w = maxmip_start(uv, duv * vec2(textureSize(height_map, 0)));
    bool soft = material_flag(FLAG_SOFT_SHADOW);
    float occlusion = 0.0;
    float s = 0.0;
    for (int i = 0; i < int(material.maxmip_iterations) && s < t0; i++) {
        vec2 exits = maxmip_exits(w);
        float s_exit = min(exits.x, exits.y);
        samples += 1u;
        vec4 g = maxmip_texel(w);
        float bound = maxmip_texel_bound(g);
        bool skip = bound >= t0 - s - MAXMIP_SHADOW_EPSILON;
        if (!skip) {
            if (w.level > 0) {
                maxmip_descend(w, s);
                continue;
            }
            vec4 k = maxmip_patch_coefficients(g);
            float len = min(s_exit, t0) - s;
            vec2 local = maxmip_local(w, s);
            vec2 d = w.dp * len;
            // g(sigma) = h - 1 + t0 - s - len * sigma: the surface's height above the ray.
            float qc = k.x + k.y * local.x + (k.z + k.w * local.x) * local.y - 1.0 + t0 - s;
            float qb = k.y * d.x + k.z * d.y + k.w * (local.x * d.y + local.y * d.x) - len;
            float qa = k.w * d.x * d.y;
            float highest = max(qc, qa + qb + qc);
            float vertex = qa < 0.0 ? -qb / (2.0 * qa) : -1.0;
            if (vertex > 0.0 && vertex < 1.0) {
                highest = max(highest, (qa * vertex + qb) * vertex + qc);
            }
            if (highest > MAXMIP_SHADOW_EPSILON) {
                if (!soft) {
                    return 0.0;
                }
                // Where in the cell it rises most is not tracked: its entry is the nearest point,
                // so the weight is never too small for the cell.
                occlusion = max(occlusion, highest * (1.0 - s / t0));
            }
        }
        s = s_exit;
        maxmip_leave(w, exits, skip);
    }
    return 1.0 - clamp(occlusion, 0.0, 1.0);
}

// The fragment's traced texture coordinate, its depth (layer units) in `layer`; the trace's reads
// and its cap counted in cost.glsl.
vec2 maxmip_uv(vec2 uv0, vec3 v, out float layer) {
    return maxmip_take(maxmip_trace(uv0, v), layer);
}
