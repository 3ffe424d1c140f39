// Relaxed cone step mapping (Policarpo and Oliveira, "Relaxed cone stepping for relief mapping",
// GPU Gems 3 ch. 18) on the surface of DESIGN section 5, then relief's binary search. Requires
// material.glsl, cost.glsl and parallax.glsl (depth_at, LayerHit, relief_refine).
//
// The cone map (src/scene/cone.rs, bound as height_bounds) holds per texel the ratio (radius over
// height, texels per layer unit, over CONE_MAX_RATIO) of the widest cone standing on the texel's
// surface point inside which a ray from the top may enter the solid but not leave it. From a point
// above the surface the ray travels until it meets the side of the cone under it: with a gap `g`
// (layer units) between the ray and the surface, `rho` texels of travel per layer and the cone's
// ratio `c`, that is `c * g / (rho + c)` layers on. The first step that ends at or below the
// surface brackets the hit, and `binary_steps` halvings of that step (relief_refine) find it. Each
// step reads the depth and the cone ratio (2 samples); a march that uses all `cone_steps` without
// reaching the surface is counted as a cap hit and ends where it is.

// Must match scene::cone::MAX_RATIO.
const float CONE_MAX_RATIO = 128.0;
// Must match scene::material::MAX_CONE_STEPS.
const int CONE_MAX_STEPS = 256;

struct ConeHit {
    LayerHit hit;  // the bracket's end below the surface and its length, for relief_refine
    bool reached;  // a step ended at or below the surface
};

ConeHit cone_march(vec2 uv0, vec3 v) {
    ConeHit c;
    vec2 duv = -v.xy / max(v.z, MIN_VIEW_Z) * material.height_scale;  // uv per layer unit
    float rho = length(duv * vec2(textureSize(height_map, 0)));       // texels per layer unit
    c.hit.tile = floor(uv0);
    vec2 uv = uv0 - c.hit.tile;  // tile-local, as the layered searches (parallax.glsl)
    float t = 0.0;
    float step_t = 0.0;
    float surface = depth_at(uv);
    int steps = min(int(material.cone_steps), CONE_MAX_STEPS);
    c.reached = surface <= t;
    for (int i = 0; i < steps && !c.reached; i++) {
        height_samples += 1u;
        float ratio = texture(height_bounds, uv + duv * t).r * CONE_MAX_RATIO;
        step_t = ratio * (surface - t) / (rho + ratio);
        t += step_t;
        surface = depth_at(uv + duv * t);
        c.reached = surface <= t;
    }
    loop_caps += c.reached ? 0u : 1u;
    c.hit.uv = uv + duv * t;
    c.hit.layer = t;
    c.hit.surface = surface;
    c.hit.step_depth = step_t;
    c.hit.step_uv = -duv * step_t;
    return c;
}

// The march, then the binary search within its last step (when that step found the surface).
LayerHit cone_trace(vec2 uv0, vec3 v) {
    ConeHit c = cone_march(uv0, v);
    return c.reached && c.hit.step_depth > 0.0
        ? relief_refine(c.hit, int(material.binary_steps))
        : c.hit;
}
