// Per-pixel cost, device-independent (issue 9): every technique counts its height-map reads here
// (a bilinear `texture` read or a `texelFetch` each count 1), and how often a loop stopped at its
// iteration cap instead of its own end. The measurement permutation writes both per pixel.
uint height_samples = 0u;
uint loop_caps = 0u;
