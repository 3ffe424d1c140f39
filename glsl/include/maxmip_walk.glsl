// The walk shared by the exact hierarchy traversals (maxmip.glsl, packed_maxmip.glsl): the ray in
// the height map's cell grid, the nodes of a quadtree over it, the exact ray/bilinear-patch test of
// one cell, and the hit. The traversals differ only in where a node's bound and a cell's corners
// are read from. Requires material.glsl, cost.glsl and parallax.glsl (MIN_VIEW_Z).
//
// The ray is walked in grid coordinates p = uv * size - 0.5, where hierarchy level 0 node (i, j) is
// the bilinear cell between texel centres i..i+1, j..j+1 and a level-k node covers 2^k x 2^k cells,
// clipped at the tile's edge (the tile's edge is a boundary of every level). The ray's parameter t is
// the depth in layer units, depth / height_scale in [0, 1]; a node's bound is its least depth
// 1 - max height. Nodes are tracked as integer indices and stepped explicitly from one to the next
// (a position that lies on a boundary is never floored back into the node just left). Only a
// descent reads the position, clamped into the node: at a midline it may round into either child,
// which costs at most a rounding of t, as the field is continuous across the line (a hit in the
// sliver skipped is met at the next cell's start).
//
// Rule per node: if the ray leaves the node before it gets as deep as the node's bound, skip it, and
// climb one level when the crossed boundary is also the parent's; otherwise advance t to the bound
// and descend (at level 0: solve the patch exactly, and on a miss step to the next cell without
// climbing). What a read is, and so what a visit costs, is each traversal's.

// Iterations one ray may take: material.maxmip_iterations (default 2048); rays that reach the cap
// return where they are and are counted.
const float MAXMIP_NEVER = 1e30;

struct MaxMipHit {
    vec2 uv;       // the hit's texture coordinate (not wrapped)
    float layer;   // its depth in layer units, [0, 1]
    uint samples;  // height-map reads
    bool capped;   // stopped by material.maxmip_iterations
};

// The smallest root in [0, 1] of q(s) = a s^2 + b s + c, given c < 0; -1 if none. Split at the
// vertex so that q is monotone on each piece, as the oracle (src/bench/truth/oracle.rs) does.
float maxmip_first_root(float a, float b, float c) {
    float vertex = a != 0.0 ? -b / (2.0 * a) : -1.0;
    bool split = vertex > 0.0 && vertex < 1.0;
    float lo = 0.0;
    for (int piece = 0; piece < 2; piece++) {
        float hi = (piece == 0 && split) ? vertex : 1.0;
        if ((a * hi + b) * hi + c >= 0.0) {
            float root;
            if (a == 0.0) {
                root = -c / b;  // b > 0: q rises across the bracket
            } else {
                float sq = sqrt(max(b * b - 4.0 * a * c, 0.0));
                float qq = -0.5 * (b + (b >= 0.0 ? sq : -sq));
                float r1 = qq / a;
                float r2 = qq != 0.0 ? c / qq : r1;
                float d1 = max(max(lo - r1, r1 - hi), 0.0);
                float d2 = max(max(lo - r2, r2 - hi), 0.0);
                root = d1 <= d2 ? r1 : r2;
            }
            return clamp(root, lo, hi);
        }
        if (!split) {
            break;
        }
        lo = hi;
        split = false;
    }
    return -1.0;
}

// The patch h = x + y s + z r + w s r from a level-0 texel's corners.
vec4 maxmip_patch_coefficients(vec4 c) {
    float h00 = c.r, h10 = c.g, h01 = c.b, h11 = c.a;
    return vec4(h00, h10 - h00, h01 - h00, h11 - h10 - h01 + h00);
}

// The ray against the bilinear patch `k` of the current cell (h = x + y s + z r + w s r in
// cell-local coordinates (s, r)) over [t0, t1]: q(sigma) = (t - (1 - h)) at t = t0 + sigma (t1 -
// t0), as (a, b, c) of a sigma^2 + b sigma + c; the ray is at or below the surface where q >= 0.
// `local` is the ray's cell-local position at t0, `dp` its grid step per unit t. The cell is
// parametrised from t0 to t1 so the coefficients stay of order one at any speed.
vec3 maxmip_patch_quadratic(vec4 k, vec2 local, vec2 dp, float t0, float t1) {
    float len = t1 - t0;
    float s = local.x;
    float r = local.y;
    vec2 d = dp * len;
    float qc = t0 - 1.0 + (k.x + k.y * s + (k.z + k.w * s) * r);
    float qb = len + k.y * d.x + k.z * d.y + k.w * (s * d.y + r * d.x);
    float qa = k.w * d.x * d.y;
    return vec3(qa, qb, qc);
}

// Whether the ray meets the patch within the cell: exactly when maxmip_patch_hit finds a root
// (the same expressions, so the loop's test and the solve after it never disagree). Only this
// runs per cell; the root is solved once, after the walk.
bool maxmip_patch_reached(vec3 q) {
    if (q.z >= 0.0) {
        return true;
    }
    float vertex = q.x != 0.0 ? -q.y / (2.0 * q.x) : -1.0;
    bool split = vertex > 0.0 && vertex < 1.0;
    return (split && (q.x * vertex + q.y) * vertex + q.z >= 0.0) || (q.x + q.y) + q.z >= 0.0;
}

// The first t in [t0, t1] where q (maxmip_patch_quadratic) reaches 0, given maxmip_patch_reached.
float maxmip_patch_hit(vec3 q, float t0, float t1) {
    if (q.z >= 0.0) {
        return t0;
    }
    return t0 + max(maxmip_first_root(q.x, q.y, q.z), 0.0) * (t1 - t0);
}

// The t at which the ray p0 + t dp crosses the grid line x = line (per axis); MAXMIP_NEVER if it
// runs parallel.
vec2 maxmip_crossing(vec2 line, vec2 p0, vec2 dp) {
    return vec2(dp.x != 0.0 ? (line.x - p0.x) / dp.x : MAXMIP_NEVER,
                dp.y != 0.0 ? (line.y - p0.y) / dp.y : MAXMIP_NEVER);
}

// Where a walk is: the ray p0 + t dp in grid coordinates, and the node it is in.
struct MaxMipWalk {
    vec2 p0;       // the start, in the first tile's cells [0, size)
    vec2 dp;       // grid step per unit of the ray's parameter
    ivec2 dir;     // the sign of dp per axis (+1 where 0)
    ivec2 size;    // the height map's size: the tile, in cells
    int top;       // the highest level the walk uses: the hierarchy's top (one node covering the
                   // tile) unless material.maxmip_levels allows fewer
    ivec2 origin;  // the repeat of the tile the node is in, in cells
    ivec2 node;
    int level;
};

// A walk from `uv` along `dp` (grid units per unit of t) over levels 0..top, starting in the node
// of level `level` the start lies in. The cell left of the first texel centre is the last
// column's (the wrap cell). A start at any level is correct: the walk climbs again as it leaves
// nodes.
MaxMipWalk maxmip_walk_from(vec2 uv, vec2 dp, int top, int level) {
    MaxMipWalk w;
    w.size = textureSize(height_map, 0);
    w.top = top;
    w.dp = dp;
    w.dir = ivec2(dp.x >= 0.0 ? 1 : -1, dp.y >= 0.0 ? 1 : -1);
    w.p0 = fract(uv) * vec2(w.size) - 0.5;
    w.p0 += vec2(lessThan(w.p0, vec2(0.0))) * vec2(w.size);
    w.origin = ivec2(0);
    w.level = clamp(level, 0, top);
    // p0 is a start, not a crossing: flooring it is safe (and within the tile: p0 < size).
    w.node = min(ivec2(w.p0), w.size - 1) >> w.level;
    return w;
}

// The smallest level whose nodes are as wide as the ray's whole travel (|dp| cells over a unit of
// its parameter): a walk started higher would only descend through the nodes above.
int maxmip_travel_level(vec2 dp) {
    float travel = max(max(abs(dp.x), abs(dp.y)), 1.0);
    return int(ceil(log2(travel)));
}

// Per axis, the ray's parameter across one cell (0 where it runs parallel: never stepped), for
// walks that step crossings incrementally (an add where maxmip_exits divides).
vec2 maxmip_cell_t(vec2 dp) {
    return vec2(dp.x != 0.0 ? 1.0 / abs(dp.x) : 0.0, dp.y != 0.0 ? 1.0 / abs(dp.y) : 0.0);
}

// The parameter at which the ray leaves the current node, per axis (clipped at the tile's edge).
vec2 maxmip_exits(MaxMipWalk w) {
    ivec2 lo = w.node << w.level;
    ivec2 hi = min((w.node + 1) << w.level, w.size);
    vec2 far_side = vec2(w.origin) + vec2(w.dir.x > 0 ? hi.x : lo.x, w.dir.y > 0 ? hi.y : lo.y);
    return maxmip_crossing(far_side, w.p0, w.dp);
}

// Into the descendant `step` levels down the ray is in at parameter t: the one holding the level-0
// cell under the ray's position, clamped into the node (the position rounds; the node's range does
// not).
void maxmip_descend_by(inout MaxMipWalk w, float t, int step) {
    ivec2 lo = w.node << w.level;
    ivec2 hi = min((w.node + 1) << w.level, w.size) - 1;
    ivec2 cell = clamp(ivec2(floor(w.p0 + w.dp * t)) - w.origin, lo, hi);
    w.level -= step;
    w.node = cell >> w.level;
}

// Into the child the ray is in at parameter t.
void maxmip_descend(inout MaxMipWalk w, float t) {
    maxmip_descend_by(w, t, 1);
}

// Out of the current node through the boundary crossed first (x on a tie: the node between is empty
// and only evaluated at that corner); after a skipped node, up `step` levels when that boundary is
// also the boundary of the node there (and the walk may climb that high).
void maxmip_leave_by(inout MaxMipWalk w, vec2 exits, bool skipped, int step) {
    bool x_first = exits.x <= exits.y;
    ivec2 axis = x_first ? ivec2(1, 0) : ivec2(0, 1);
    ivec2 node = w.node + axis * w.dir;
    ivec2 last = (w.size - 1) >> w.level;
    ivec2 over = ivec2(greaterThan(node, last));
    ivec2 under = ivec2(lessThan(node, ivec2(0)));
    w.node = node * (1 - over - under) + last * under;
    w.origin += w.size * (over - under);
    int moved = x_first ? w.node.x : w.node.y;
    int dir = x_first ? w.dir.x : w.dir.y;
    int span = (1 << step) - 1;
    bool parent = (over.x + over.y + under.x + under.y) > 0 || (moved & span) == (dir > 0 ? 0 : span);
    if (skipped && parent && w.level + step <= w.top) {
        w.level += step;
        w.node >>= step;
    }
}

// Out of the current node, up a level after a skipped node when the boundary is the parent's.
void maxmip_leave(inout MaxMipWalk w, vec2 exits, bool skipped) {
    maxmip_leave_by(w, exits, skipped, 1);
}

// The ray's position in the current level-0 cell at parameter t.
vec2 maxmip_local(MaxMipWalk w, float t) {
    return w.p0 + w.dp * t - vec2(w.origin + w.node);
}

// The last cell a walk tested: the ray's quadratic against its patch over [t, t_end], and whether
// the ray meets the patch there.
struct MaxMipCell {
    vec3 q;
    float t_end;
    bool reached;
};

// Tests the current level-0 cell (its texel `g`, the four corners) from t to where the ray leaves
// it.
MaxMipCell maxmip_meet(MaxMipWalk w, vec4 g, float t, float t_exit) {
    MaxMipCell c;
    c.t_end = min(t_exit, 1.0);
    c.q = maxmip_patch_quadratic(maxmip_patch_coefficients(g), maxmip_local(w, t), w.dp, t,
                                 c.t_end);
    c.reached = maxmip_patch_reached(c.q);
    return c;
}

// Where a walk that stopped at t in cell `c` hit: the patch's root if it met it, the cell's end if
// the walk ended at the field's bottom, t itself if the cap stopped it.
MaxMipHit maxmip_hit(MaxMipHit hit, vec2 uv0, vec2 duv, float t, MaxMipCell c) {
    t = c.reached ? maxmip_patch_hit(c.q, t, c.t_end) : (hit.capped ? t : c.t_end);
    hit.layer = clamp(t, 0.0, 1.0);
    hit.uv = uv0 + duv * hit.layer;
    return hit;
}

// A trace's hit as the fragment's: its texture coordinate, its depth (layer units) in `layer`, and
// its reads and cap added to cost.glsl's counts.
vec2 maxmip_take(MaxMipHit traced, out float layer) {
    layer = traced.layer;
    height_samples += traced.samples;
    loop_caps += traced.capped ? 1u : 0u;
    return traced.uv;
}
