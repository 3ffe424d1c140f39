// Packed max-mip tracing: maxmip's exact walk (maxmip_walk.glsl) over packed bounds
// (src/surface/packed_maxmip.rs, material.glsl's packed_bounds). A texel of level k of the packed
// chain holds the bounds of a 4 x 4 block of level-k nodes, each the node's highest height rounded
// up to 8 bits, so that one read answers every node of the block. The walk keeps to the even
// levels, where a node's descendants two levels down are exactly one block: a descent reads that
// block and skips a level. It holds the block of its level it read last and, across a descent, the
// one of the level above for the climb back, and reads again only when it steps into a block it
// does not hold; skipped nodes within the held block are stepped in an inner loop with incremental
// crossings (no read, no division). It starts at level 0 and climbs as it skips. A cell's four
// corners are one gather of the height map itself (the field the oracle intersects). Requires
// maxmip_walk.glsl, material.glsl, cost.glsl and parallax.glsl; `packed_maxmip_uv` adds a trace's
// reads and cap to cost.glsl's counts.
//
// A read is one texel fetch (a block of 16 bounds) or one gather (a cell's four corners), so a
// visit costs a read only where it enters a block not held, or tests a cell.

// Taken off every bound so that the 8-bit bound can never lie below the 16-bit surface through
// the float conversions' rounding (a bound is conservative where it is smaller).
const float PACKED_BOUND_MARGIN = 1.0 / 65536.0;

// Node `node`'s bound, its least depth, from the block that holds it: row node.y & 3 is one
// component, column node.x & 3 one byte of it (src/surface/packed_maxmip.rs).
float packed_bound(uvec4 block, ivec2 node) {
    uint row = block[node.y & 3];
    uint highest = (row >> uint(8 * (node.x & 3))) & 255u;
    return 1.0 - float(highest) / 255.0 - PACKED_BOUND_MARGIN;
}

// The current cell's four corners in maxmip's order (r: (i, j), g: (i + 1, j), b: (i, j + 1),
// a: (i + 1, j + 1)): one gather at the point between their centres, whose footprint is those
// four texels (the repeat wrap gives the last column's and row's cells theirs). A gather returns
// (i, j + 1), (i + 1, j + 1), (i + 1, j), (i, j).
vec4 packed_corners(MaxMipWalk w) {
    return textureGather(height_map, (vec2(w.node) + 1.0) / vec2(w.size), 0).wzxy;
}

MaxMipHit packed_maxmip_trace(vec2 uv0, vec3 v) {
    MaxMipHit hit;
    hit.samples = 0u;
    hit.capped = true;
    vec2 duv = -v.xy / max(v.z, MIN_VIEW_Z) * search_height_scale;
    vec2 dp = duv * vec2(textureSize(height_map, 0));
    // The highest even level of the chain: the walk's levels are 0, 2, 4, ...
    int top = (textureQueryLevels(packed_bounds) - 1) & ~1;
    MaxMipWalk w = maxmip_walk_from(uv0, dp, top, 0);
    // The block of the current level last read and the one of the level above (kept from before
    // the descent, for the climb back), with which they are: (block, level), -1 where none.
    // Blocks are the tile's, the same in every repeat.
    uvec4 here = uvec4(0u);
    uvec4 above = uvec4(0u);
    ivec3 here_is = ivec3(-1);
    ivec3 above_is = ivec3(-1);
    vec2 cell_t = maxmip_cell_t(dp);
    float t = 0.0;
    MaxMipCell c = MaxMipCell(vec3(0.0), 1.0, false);
    for (int i = 0; i < int(material.maxmip_iterations); i++) {
        vec2 exits = maxmip_exits(w);
        float t_exit = min(exits.x, exits.y);
        ivec2 block = w.node >> 2;
        ivec3 wanted = ivec3(block, w.level);
        if (above_is == wanted) {
            here = above;
            here_is = wanted;
            above_is = ivec3(-1);
        } else if (here_is != wanted) {
            here = texelFetch(packed_bounds, block, w.level);
            here_is = wanted;
            hit.samples += 1u;
        }
        float bound = packed_bound(here, w.node);
        // The ray leaves the node before it gets as deep as the node's bound: skip it. Skipped
        // nodes are stepped past here while the next one lies in the held block: no read, its
        // crossings one node's t further (an add where maxmip_exits divides).
        bool skip = bound >= t_exit;
        vec2 node_t = cell_t * float(1 << w.level);
        ivec2 last = (w.size - 1) >> w.level;
        while (skip && i < int(material.maxmip_iterations)) {
            ivec2 axis = exits.x <= exits.y ? ivec2(1, 0) : ivec2(0, 1);
            ivec2 next = w.node + axis * w.dir;
            if (next >> 2 != block || any(lessThan(next, ivec2(0))) || any(greaterThan(next, last))) {
                break;
            }
            i++;
            t = t_exit;
            w.node = next;
            exits += vec2(axis) * node_t;
            t_exit = min(exits.x, exits.y);
            bound = packed_bound(here, w.node);
            skip = bound >= t_exit;
        }
        if (!skip) {
            t = max(t, bound);
            if (w.level > 0) {
                above = here;
                above_is = here_is;
                maxmip_descend_by(w, t, 2);
                continue;
            }
            hit.samples += 1u;
            c = maxmip_meet(w, packed_corners(w), t, t_exit);
            if (c.reached || t_exit >= 1.0) {
                hit.capped = false;
                break;
            }
        }
        t = t_exit;
        maxmip_leave_by(w, exits, skip, 2);
    }
    return maxmip_hit(hit, uv0, duv, t, c);
}

// The fragment's traced texture coordinate, its depth (layer units) in `layer`; the trace's reads
// and its cap counted in cost.glsl.
vec2 packed_maxmip_uv(vec2 uv0, vec3 v, out float layer) {
    return maxmip_take(packed_maxmip_trace(uv0, v), layer);
}
