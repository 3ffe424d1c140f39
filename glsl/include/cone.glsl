// Relaxed cone step mapping (Policarpo and Oliveira, "Relaxed cone stepping for relief mapping",
// GPU Gems 3 ch. 18) on the surface of DESIGN section 5, then relief's binary search. Requires
// material.glsl, cost.glsl and parallax.glsl (depth_at, LayerHit, relief_refine).
//
// The cone map (src/scene/cone.rs, bound as height_bounds) holds per texel the height (r, the
// height map's own texel) and the ratio (g: radius over height, texels per layer unit, over
// CONE_MAX_RATIO) of the widest cone standing on the texel's surface point inside which a ray from
// the top may enter the solid but not leave it. From a point above the surface the ray travels
// until it meets the side of the cone under it: with a gap `g` (layer units) between the ray and
// the surface, `rho` texels of travel per layer and the cone's ratio `c`, that is
// `c * g / (rho + c)` layers on. The first step that ends at or below the surface brackets the hit,
// and `binary_steps` halvings of that step (relief_refine) find it. Each step reads the depth and
// the cone ratio in one sample (both channels); a march that uses all `cone_steps` without
// reaching the surface is counted as a cap hit and ends where it is.

// Must match scene::cone::MAX_RATIO.
const float CONE_MAX_RATIO = 128.0;
// Must match scene::material::MAX_CONE_STEPS.
const int CONE_MAX_STEPS = 256;

struct ConeHit {
    LayerHit hit;  // the bracket's end below the surface and its length, for relief_refine
    bool reached;  // a step ended at or below the surface
};

// The surface's depth (layer units) and the cone's ratio (texels per layer unit) at `uv`: one
// bilinear read of the cone map, whose r is the height map's texel, so the depth is depth_at's.
vec2 cone_at(vec2 uv) {
    height_samples += 1u;
    // `texture`, not `textureLod(.., 0.0)`: the same texels (the map has one level), but llvmpipe's
    // explicit-LOD path made cone 14 to 24% slower (session 5, alternating bench runs).
    vec2 hr = texture(height_bounds, uv).rg;
    return vec2(1.0 - hr.r, hr.g * CONE_MAX_RATIO);
}

ConeHit cone_march(vec2 uv0, vec3 v) {
    ConeHit c;
    vec2 duv = -v.xy / max(v.z, MIN_VIEW_Z) * material.height_scale;  // uv per layer unit
    float rho = length(duv * vec2(textureSize(height_map, 0)));       // texels per layer unit
    c.hit.tile = floor(uv0);
    vec2 uv = uv0 - c.hit.tile;  // tile-local, as the layered searches (parallax.glsl)
    float t = 0.0;
    float step_t = 0.0;
    vec2 here = cone_at(uv);  // the surface's depth and the cone's ratio under the ray
    int steps = min(int(material.cone_steps), CONE_MAX_STEPS);
    c.reached = here.x <= t;
    for (int i = 0; i < steps && !c.reached; i++) {
        step_t = here.y * (here.x - t) / (rho + here.y);
        t += step_t;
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

// The march, then a search within its last step (when that step found the surface): POM's secant
// steps when `secant_steps` > 0 (the step's two ends bracket the hit as two layers do), relief's
// binary search otherwise.
LayerHit cone_trace(vec2 uv0, vec3 v) {
    ConeHit c = cone_march(uv0, v);
    if (!c.reached || c.hit.step_depth <= 0.0) {
        return c.hit;
    }
    return material.secant_steps > 0.0
        ? pom_refine(c.hit, int(material.secant_steps))
        : relief_refine(c.hit, int(material.binary_steps));
}
