// The tuner's choice (`auto`, docs/tuning.md): the view angle's band picks, per pixel, which
// search runs and with what settings, from the material's `auto_bands` (src/model/tuning.rs
// writes them). A band holds the configuration the tuner measured cheapest within the material's
// error budget at those angles: normal mapping (no search), parallax, a layered search (steep, relief or POM with its layer
// counts and refinement steps) or maxmip. The bands change slowly across a surface, so neighbouring
// pixels almost always take the same branch. Requires parallax.glsl and maxmip.glsl.

// What a band's x holds (src/model/tuning.rs, `AutoKind`).
const int AUTO_PARALLAX = 0;
const int AUTO_STEEP = 1;
const int AUTO_RELIEF = 2;
const int AUTO_POM = 3;
const int AUTO_MAXMIP = 4;
const int AUTO_NORMAL = 5;

// The band of the view `v` (tangent space): equal bands of material.auto_band_deg degrees from
// the normal, the last one open to 90. x: kind, y: min_layers, z: max_layers, w: refinement steps.
vec4 auto_band(vec3 v) {
    float angle = degrees(acos(clamp(v.z, 0.0, 1.0)));
    int last = max(int(material.auto_band_count) - 1, 0);
    int band = clamp(int(angle / max(material.auto_band_deg, 1e-3)), 0, last);
    return material.auto_bands[band];
}

// The layer count of a band's layered search: the thesis' rule between its two counts.
float auto_layer_count(vec4 band, vec3 v) {
    return max(mix(band.z, band.y, abs(v.z)), 1.0);
}
