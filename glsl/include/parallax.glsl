// The parallax family, as the thesis wrote them (after LearnOpenGL's "Parallax Mapping"), on the
// one surface (docs/architecture.md, section 5): depth(uv) = height_scale * (1 - h(uv)) below the
// polygon, and a view ray that travels uv(d) = uv0 - d * V.xy / V.z. Depths here are in layer
// units, depth / height_scale in [0, 1]. Requires material.glsl and cost.glsl (every depth_at
// counts one sample).
//
// The searches sample with implicit LOD exactly as the thesis did; the height map has a single mip
// level, so this is the same bilinear field the oracle intersects and is well-defined in loops.
//
// Precision: at a tiling of 1000 a float texture coordinate keeps about 1/16000 of a unit, an
// eighth of a texel of a 2048 map, and a search that adds a small step to it many times loses that
// much at every step. So the searches run in the frame of the tile: the integer part of the
// coordinate is taken out before (exactly: subtracting floor(uv) rounds nothing) and put back
// after (one rounding, the least a float result can lose). The repeat wrap makes the tile-local
// coordinate read the same texel; only the height map, a single mip level, is read in that frame,
// so the jump of the local coordinate at a tile's edge never reaches a derivative that matters.

#include "lod_fade.glsl"

// Tangent-space V.z below this is treated as this: a grazing (or back-facing interpolated) view would
// otherwise divide by zero. The offset stays finite; the picture at such angles is wrong either way.
const float MIN_VIEW_Z = 1e-3;

// Loop caps, whatever the uniforms say (the scene reader already rejects more than 1024 layers
// and 32 binary steps): the reference's 2048 layers plus the rounding guard, and 32 halvings,
// past which a float step does not move the uv.
const int MAX_LAYER_STEPS = 2049;
const int MAX_BINARY_STEPS = 32;

float depth_at(vec2 uv) {
    height_samples += 1u;
    // The map by permutation, not by a test per read (permutation.rs, `mip_lod`); the LOD was
    // picked per pixel by begin_search (lod_fade.glsl).
#ifdef MIP_LOD
    float h = textureLod(height_mips, uv, search_lod).r;
#else
    float h = texture(height_map, uv).r;
#endif
    return 1.0 - h;
}

// Parallax mapping: one height sample. Offset limiting drops the division by V.z (Welsh 2004).
// `ray_depth` is how deep below the polygon (uv units) the view ray is at the returned uv: the
// point the offset stands for, whose depth `depth_offset` writes.
vec2 parallax_uv(vec2 uv, vec3 v, out float ray_depth) {
    // The fade scales the whole offset, bias included (lod_fade.glsl).
    float depth = (depth_at(uv) * material.height_scale + material.height_bias) * search_fade;
    bool limited = material_flag(FLAG_OFFSET_LIMITING);
    vec2 offset = limited ? v.xy * depth : v.xy / max(v.z, MIN_VIEW_Z) * depth;
    ray_depth = limited ? depth * v.z : depth;
    float len = length(offset);
    if (material.effect_clamp > 0.0 && len > material.effect_clamp) {
        offset *= material.effect_clamp / len;
        ray_depth *= material.effect_clamp / len;
    }
    return uv - offset;
}

// Result of a layered search: the first layer below the surface and the one before it.
struct LayerHit {
    vec2 tile;        // the integer part taken out of the starting uv; hit_uv adds it back
    vec2 uv;          // tile-local texture coordinate at the first layer at or below the surface
    float layer;      // that layer's depth (layer units)
    float surface;    // the surface's depth there
    float above;      // the surface's depth at the layer before (the bracket's upper end), as the
                      // search read it; 0 before the first step (see pom_refine)
    vec2 step_uv;     // uv step per layer
    float step_depth; // depth step per layer
};

// The texture coordinate a search found, in the surface's own frame again.
vec2 hit_uv(LayerHit hit) {
    return hit.tile + hit.uv;
}

// The layer count. The thesis' rule: more layers at grazing angles, from the view angle alone.
// With `layer_texels` > 0: one layer per that many texels the ray crosses between the
// polygon and the field's bottom (the cells a segment crosses: its texel extent in u plus in v),
// so a larger map or a deeper field gets more layers and a steep view few; whole, clamped to
// min_layers..max_layers. The texels are those of the level the search reads (mip_lod), and the
// distance fade scales either rule's count (at least 1).
float layer_count(vec3 v) {
    float texels_per_layer = material.layer_texels;
    float n;
    if (texels_per_layer > 0.0) {
        vec2 travel = abs(v.xy) / max(v.z, MIN_VIEW_Z) * material.height_scale
            * vec2(textureSize(height_map, 0)) * exp2(-max(search_lod, 0.0));
        n = ceil((travel.x + travel.y) / texels_per_layer);
        n = clamp(n, max(material.min_layers, 1.0), max(material.max_layers, 1.0));
    } else {
        n = max(mix(material.max_layers, material.min_layers, abs(v.z)), 1.0);
    }
    return search_fade < 1.0 ? max(ceil(n * search_fade), 1.0) : n;
}

// A layered search's start: `lift` layers above the polygon (0: at it), in the frame of the tile,
// with the steps of `n` layers down to the field's bottom and the surface's depth there read.
LayerHit search_start(vec2 uv0, vec3 v, float n, float lift) {
    LayerHit hit;
    hit.step_depth = 1.0 / n;
    hit.step_uv = v.xy / max(v.z, MIN_VIEW_Z) * search_height_scale / n;
    hit.tile = floor(uv0);
    hit.uv = uv0 - hit.tile + lift * hit.step_uv;
    hit.layer = -lift * hit.step_depth;
    hit.surface = depth_at(hit.uv);
    hit.above = 0.0;
    return hit;
}

// Interleaved gradient noise (Jimenez 2014) of the pixel: a fraction in [0, 1) that differs
// between neighbours and repeats no pattern a layer band could line up with.
float pixel_noise() {
    return fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
}

// Steep parallax: march layer by layer until the ray is below the surface. With `jitter` the
// march starts a fraction j of a layer above the polygon (depth -j), where the ray cannot be
// below the surface, so every layer moves up by j * step and each bracket keeps one step's length.
LayerHit steep_search(vec2 uv0, vec3 v, float n, bool jitter) {
    LayerHit hit = search_start(uv0, v, n, jitter ? pixel_noise() : 0.0);
    // The ray reaches depth 1 (the field's bottom) after n layers; the cap only guards rounding.
    int max_steps = min(int(ceil(n)) + 1, MAX_LAYER_STEPS);
    for (int i = 0; i < max_steps && hit.layer < hit.surface; i++) {
        hit.above = hit.surface;
        hit.uv -= hit.step_uv;
        hit.surface = depth_at(hit.uv);
        hit.layer += hit.step_depth;
    }
    loop_caps += hit.layer < hit.surface ? 1u : 0u;
    return hit;
}

// Relief mapping: binary search between the last two layers, starting at their midpoint as the
// thesis' Algorithm 2 does. Each of the `steps` rounds halves the step, moves toward the surface
// (back toward the eye while below it, on while above) and samples there; a last halving and move
// after the last sample uses it too. So `steps` fetches give steps + 1 halvings: the linear
// search's last layer is never sampled twice.
LayerHit relief_refine(LayerHit hit, int steps) {
    vec2 step_uv = hit.step_uv;
    float step_depth = hit.step_depth;
    steps = min(steps, MAX_BINARY_STEPS);
    for (int i = 0; i <= steps; i++) {
        step_uv *= 0.5;
        step_depth *= 0.5;
        if (hit.layer > hit.surface) {
            hit.uv += step_uv;      // below the surface: back toward the eye
            hit.layer -= step_depth;
        } else {
            hit.uv -= step_uv;
            hit.layer += step_depth;
        }
        if (i < steps) {
            hit.surface = depth_at(hit.uv);
        }
    }
    return hit;
}

// Parallax occlusion mapping: intersect the segment between the last two layers with the surface,
// taken as linear between its two samples. With `secant_steps` > 0 the crossing is refined by that
// many secant (false-position) steps: sample the surface at the crossing, keep the half of the
// bracket where the ray passes from above the surface to below it, and intersect again. 0 is the
// thesis' POM exactly, with its second read of the upper layer (LearnOpenGL's `beforeDepth`). The
// secant steps start from the depth the search read there instead (hit.above): on the plane the
// same point up to a rounding of its uv, so the same answer with one read fewer, and in the
// silhouette search the depth as that search scaled it, so the bracket's two ends agree. A hit at
// the first layer has the surface at depth 0 there and takes weight 0 whatever is above it, so
// hit.above's 0 before any step changes nothing.
LayerHit pom_refine(LayerHit hit, int secant_steps) {
    vec2 above_uv = hit.uv + hit.step_uv;
    float above_layer = hit.layer - hit.step_depth;
    float above_surface = secant_steps > 0 ? hit.above : depth_at(above_uv);
    float above = above_surface - above_layer;                // >= 0: the ray above the surface
    vec2 below_uv = hit.uv;
    float below_layer = hit.layer;
    float below = hit.surface - hit.layer;                    // <= 0: at or below it
    // Bounded by the cap as well as by the break below: llvmpipe ran an unbounded loop here up to
    // its own iteration guard when the search before it had diverged (the silhouette search).
    secant_steps = min(secant_steps, MAX_BINARY_STEPS);
    for (int i = 0; i <= secant_steps; i++) {
        float denom = below - above;
        // Both samples on the surface (a flat field hit at the first layer): keep the layer below.
        // Within the bracket: mathematically so in the thesis' search (above >= 0 >= below); the
        // silhouette search's curved bracket can break that, and far outside it the uv explodes.
        float weight = abs(denom) > 1e-7 ? clamp(below / denom, 0.0, 1.0) : 0.0;
        hit.uv = mix(below_uv, above_uv, weight);
        hit.layer = mix(below_layer, above_layer, weight);
        if (i >= secant_steps) {
            break;
        }
        float f = depth_at(hit.uv) - hit.layer;
        if (f > 0.0) {
            above_uv = hit.uv;
            above_layer = hit.layer;
            above = f;
        } else {
            below_uv = hit.uv;
            below_layer = hit.layer;
            below = f;
        }
    }
    return hit;
}

// Self-shadow: march from the hit toward the light; 1 = lit, 0 = fully shadowed. The soft variant
// weighs each occluding sample by how deep the ray is under the surface and how close to the hit
// it is (Dykhta's "parallax soft shadow multiplier"); it never exceeds 1, so it never brightens.
float self_shadow(vec2 uv, float depth, vec3 l) {
    if (l.z <= 0.0 || depth <= 0.0) {
        return 1.0;
    }
    float n = max(mix(material.max_layers, material.min_layers, abs(l.z)), 1.0);
    float step_depth = depth / n;
    vec2 step_uv = l.xy / max(l.z, MIN_VIEW_Z) * search_height_scale * step_depth;
    float occlusion = 0.0;
    float layer = depth - step_depth;
    vec2 p = (uv - floor(uv)) + step_uv;  // tile-local, as the searches (see the top)
    int max_steps = min(int(ceil(n)), MAX_LAYER_STEPS);
    for (int i = 1; i <= max_steps && layer > 0.0; i++) {
        float surface = depth_at(p);
        if (surface < layer) {
            occlusion = max(occlusion, (layer - surface) * (1.0 - float(i) / n));
        }
        layer -= step_depth;
        p += step_uv;
    }
    float lit = 1.0 - clamp(occlusion, 0.0, 1.0);
    return mix(1.0, lit, clamp(material.shadow_strength, 0.0, 1.0));
}

// The benchmark's reference: a search fine enough that the layer spacing is far below a texel at
// the benchmark's views, refined until the float precision of the uv is the limit.
const float REFERENCE_LAYERS = 2048.0;
const int REFERENCE_BINARY_STEPS = 24;
