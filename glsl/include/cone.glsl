// Relaxed cone step mapping (Policarpo and Oliveira, "Relaxed cone stepping for relief mapping",
// GPU Gems 3 ch. 18) on the surface of docs/architecture.md (section 5), then relief's binary
// search. Requires material.glsl, cost.glsl and parallax.glsl (LayerHit, MAX_BINARY_STEPS).
//
// The cone map (src/surface/cone.rs, bound as height_bounds) holds per texel the height (r, the
// height map's own texel) and the ratio (g: radius over height, texels per layer unit, over
// CONE_MAX_RATIO) of the widest cone standing on the texel's surface point inside which a ray from
// the top may enter the solid but not leave it. From a point above the surface the ray travels
// until it meets the side of the cone under it: with a gap `g` (layer units) between the ray and
// the surface, `rho` texels of travel per layer and the cone's ratio `c`, that is
// `c * g / (rho + c)` layers on. The first step that ends at or below the surface brackets the hit,
// and `binary_steps` halvings of that step (or `secant_steps` secant steps; cone_refine, below)
// find it. Each step reads the depth and the cone ratio in one sample (both channels); a march
// that uses all `cone_steps` without reaching the surface is counted as a cap hit and ends where
// it is.
//
// With `cone_layers` > 0 no step is shorter than 1 / cone_layers of the depth. Near the surface a
// cone's step shrinks with the gap, so a march toward a grazing hit takes step after shorter step
// (the gap falls by a constant share per step) and its SIMD group waits for the slowest pixel's
// crawl; under the floor those last steps are a layered search's, whose bracket the refinement
// then searches. The floor can step over a feature thinner than one layer, as POM's layers do,
// but only where the cone under the ray is narrower than a layer; and the march reaches the
// field's bottom within cone_layers steps.

// Must match surface::cone::MAX_RATIO.
const float CONE_MAX_RATIO = 128.0;
// Must match model::material::MAX_CONE_STEPS.
const int CONE_MAX_STEPS = 256;

struct ConeHit {
    LayerHit hit;  // the bracket's end below the surface, its length and (hit.above) the surface's
                   // depth at its other end, where the last step began
    bool reached;  // a step ended at or below the surface
};

// The surface's depth (layer units) and the cone's ratio (texels per layer unit) at `uv`: one
// bilinear read of the cone map, whose r is the height map's texel, so the depth is depth_at's.
vec2 cone_at(vec2 uv) {
    height_samples += 1u;
    // `texture`, not `textureLod(.., 0.0)`: the same texels (the map has one level), and llvmpipe's
    // explicit-LOD path is the slower one.
    vec2 hr = texture(height_bounds, uv).rg;
    return vec2(1.0 - hr.r, hr.g * CONE_MAX_RATIO);
}

ConeHit cone_march(vec2 uv0, vec3 v) {
    ConeHit c;
    vec2 duv = -v.xy / max(v.z, MIN_VIEW_Z) * search_height_scale;  // uv per layer unit
    float rho = length(duv * vec2(textureSize(height_map, 0)));       // texels per layer unit
    c.hit.tile = floor(uv0);
    vec2 uv = uv0 - c.hit.tile;  // tile-local, as the layered searches (parallax.glsl)
    float t = 0.0;
    float step_t = 0.0;
    vec2 here = cone_at(uv);  // the surface's depth and the cone's ratio under the ray
    int steps = min(int(material.cone_steps), CONE_MAX_STEPS);
    float min_step = material.cone_min_step;  // 1 / cone_layers, 0 without the floor
    c.reached = here.x <= t;
    c.hit.above = here.x;
    for (int i = 0; i < steps && !c.reached; i++) {
        step_t = max(here.y * (here.x - t) / (rho + here.y), min_step);
        t += step_t;
        c.hit.above = here.x;
        here = cone_at(uv + duv * t);
        c.reached = here.x <= t;
    }
    loop_caps += c.reached ? 0u : 1u;
    c.hit.uv = uv + duv * t;
    c.hit.layer = t;
    c.hit.surface = here.x;
    c.hit.step_depth = step_t;
    c.hit.step_uv = -duv * step_t;
    return c;
}

// The search within the march's last step, from its two ends (the ray above the surface where
// the step began, at or below it where it ended): each round reads the surface at one point of
// the bracket and keeps the part the ray enters the solid in. The point is the bracket's midpoint
// (relief's binary search: `binary_steps` reads, then the last bracket's midpoint, as
// relief_refine) or, when `secant_steps` > 0, where the straight line between the ray's heights
// above the surface at the two ends crosses zero (POM's secant steps: `secant_steps` reads, then
// that crossing, as pom_refine, whose read of the upper end the march has already made). One loop
// for both, not relief_refine and pom_refine behind a test: llvmpipe runs a branch's both sides.
// Its reads are of the cone map's r, the height map's texel filtered alike (the same depths as
// depth_at, the same answers): one texture in the whole technique rather than two, which is
// the faster of the two on llvmpipe.
LayerHit cone_refine(ConeHit c) {
    bool secant = material.secant_steps > 0.0;
    int steps = min(int(secant ? material.secant_steps : material.binary_steps), MAX_BINARY_STEPS);
    vec2 below_uv = c.hit.uv;
    float below_layer = c.hit.layer;
    float below = c.hit.surface - c.hit.layer;  // <= 0: at or below the surface
    vec2 above_uv = c.hit.uv + c.hit.step_uv;
    float above_layer = c.hit.layer - c.hit.step_depth;
    float above = c.hit.above - above_layer;    // > 0: above it
    LayerHit hit = c.hit;
    for (int i = 0; i <= steps; i++) {
        float denom = below - above;
        float secant_weight = abs(denom) > 1e-7 ? clamp(below / denom, 0.0, 1.0) : 0.0;
        float weight = secant ? secant_weight : 0.5;  // from the lower end toward the upper
        hit.uv = mix(below_uv, above_uv, weight);
        hit.layer = mix(below_layer, above_layer, weight);
        if (i >= steps) {
            break;
        }
        float f = cone_at(hit.uv).x - hit.layer;  // the depth, as depth_at would read it
        bool is_above = secant ? f > 0.0 : f >= 0.0;
        above_uv = is_above ? hit.uv : above_uv;
        above_layer = is_above ? hit.layer : above_layer;
        above = is_above ? f : above;
        below_uv = is_above ? below_uv : hit.uv;
        below_layer = is_above ? below_layer : hit.layer;
        below = is_above ? below : f;
    }
    return hit;
}

// The march, then a search within its last step (when that step found the surface).
LayerHit cone_trace(vec2 uv0, vec3 v) {
    ConeHit c = cone_march(uv0, v);
    if (!c.reached || c.hit.step_depth <= 0.0) {
        return c.hit;
    }
    return cone_refine(c);
}
