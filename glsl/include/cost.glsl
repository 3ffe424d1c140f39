// Per-pixel cost, device-independent: every technique counts its height-map reads here
// (a bilinear `texture` read or a `texelFetch` each count 1), and how often a loop stopped at its
// iteration cap instead of its own end. The measurement permutation writes both per pixel.
uint height_samples = 0u;
uint loop_caps = 0u;

// The viewer's cost view (material flag FLAG_SHOW_COST): reads per pixel as the benchmark's heat
// map colours (src/bench/report/outputs.rs), dark blue at 0 to red at COST_VIEW_MAX_SAMPLES and more.
const float COST_VIEW_MAX_SAMPLES = 128.0;

vec3 cost_heat(float samples) {
    float t = clamp(samples / COST_VIEW_MAX_SAMPLES, 0.0, 1.0) * 4.0;
    vec3 stops[5] = vec3[5](vec3(0.05, 0.05, 0.35), vec3(0.0, 0.7, 0.9), vec3(0.2, 0.8, 0.2),
                            vec3(1.0, 0.85, 0.0), vec3(0.9, 0.1, 0.05));
    int i = min(int(t), 3);
    vec3 srgb = mix(stops[i], stops[i + 1], t - float(i));
    return pow(srgb, vec3(2.2));  // to linear: the target encodes sRGB
}
