// Mip-aware sampling and distance fade (`mip_lod`, `fade_start`/`fade_end`) for the
// searches of parallax.glsl, which include this. Requires frame.glsl and material.glsl.
//
// The thesis' searches read the height map (one level, the oracle's field) with implicit LOD.
// Far away and at grazing views a pixel then covers many texels while the search reads one point
// of each: it aliases, and costs the most where it matters least. With `mip_lod` the LOD is
// picked once per pixel, before the loop (derivatives of the uv, in uniform control flow), and
// every read of the search uses it, from an averaged mip chain beside the height map. The fade
// scales the height effect and the layer count from whole at `fade_start` to nothing at
// `fade_end`; past it the search is skipped and the pixel is normal mapping's.

// What `begin_search` decided for this pixel: the fade (1 = the whole effect), the height scale
// the searches use (the material's times the fade), the LOD of their reads from the mip chain
// (MIP_LOD, the permutation of `mip_lod`; without it they read the height map at mip 0, as the
// thesis, and this stays 0).
float search_fade = 1.0;
float search_height_scale = 0.0;
float search_lod = 0.0;

// Decides the above for the fragment at `uv` (the interpolated one) and `world_pos`. `options`:
// whether this technique takes them (supports_lod_fade in src/permutation.rs); without, the
// searches run as the thesis wrote them. Call it at the top of main: it takes derivatives.
void begin_search(vec2 uv, vec3 world_pos, bool options) {
    vec2 texels = uv * vec2(textureSize(height_map, 0));
    float footprint = min(length(dFdx(texels)), length(dFdy(texels)));
    search_height_scale = material.height_scale;
    if (!options) {
        return;
    }
#ifdef MIP_LOD
    // The level whose texel is as wide as the pixel's footprint's smaller side (`footprint`
    // above); mip 0 where the map is magnified. The larger side, the usual isotropic rule, blurs
    // the field along the view at grazing angles: measured worse in docs/techniques.md.
    search_lod = max(log2(max(footprint, 1e-8)), 0.0);
#endif
    float fade_start = material.fade_start;
    float fade_end = material.fade_end;
    if (fade_end > 0.0) {
        float distance = length(frame.eye.xyz - world_pos);
        search_fade = clamp((fade_end - distance) / max(fade_end - fade_start, 1e-6), 0.0, 1.0);
        search_height_scale *= search_fade;
    }
}
