#version 450
// FXAA post pass (after Lottes' FXAA 3.11 "quality" preset, simplified): finds luma edges in the
// tone-mapped image and blends across them. The input is an sRGB image read as linear; luma is
// taken in gamma space (sqrt), where FXAA's thresholds were tuned.
layout(set = 0, binding = 0) uniform sampler2D image;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_colour;

const float EDGE_THRESHOLD = 0.125;
const float EDGE_THRESHOLD_MIN = 0.0312;
const float SUBPIXEL = 0.75;
const int SEARCH_STEPS = 8;

float luma(vec3 c) {
    return sqrt(dot(c, vec3(0.299, 0.587, 0.114)));
}

void main() {
    vec2 texel = 1.0 / vec2(textureSize(image, 0));
    vec3 centre = texture(image, v_uv).rgb;
    float lm = luma(centre);
    float ln = luma(texture(image, v_uv + vec2(0.0, -texel.y)).rgb);
    float ls = luma(texture(image, v_uv + vec2(0.0, texel.y)).rgb);
    float le = luma(texture(image, v_uv + vec2(texel.x, 0.0)).rgb);
    float lw = luma(texture(image, v_uv + vec2(-texel.x, 0.0)).rgb);
    float lo = min(lm, min(min(ln, ls), min(le, lw)));
    float hi = max(lm, max(max(ln, ls), max(le, lw)));
    float range = hi - lo;
    if (range < max(EDGE_THRESHOLD_MIN, hi * EDGE_THRESHOLD)) {
        out_colour = vec4(centre, 1.0);
        return;
    }
    float lne = luma(texture(image, v_uv + vec2(texel.x, -texel.y)).rgb);
    float lnw = luma(texture(image, v_uv + vec2(-texel.x, -texel.y)).rgb);
    float lse = luma(texture(image, v_uv + vec2(texel.x, texel.y)).rgb);
    float lsw = luma(texture(image, v_uv + vec2(-texel.x, texel.y)).rgb);

    // Sub-pixel blend from the 3x3 neighbourhood's contrast.
    float average = (2.0 * (ln + ls + le + lw) + lne + lnw + lse + lsw) / 12.0;
    float sub = clamp(abs(average - lm) / range, 0.0, 1.0);
    sub = smoothstep(0.0, 1.0, sub);
    float sub_blend = sub * sub * SUBPIXEL;

    // Is the edge horizontal or vertical?
    float horizontal = abs(lnw + lne - 2.0 * ln) + 2.0 * abs(lw + le - 2.0 * lm) + abs(lsw + lse - 2.0 * ls);
    float vertical = abs(lnw + lsw - 2.0 * lw) + 2.0 * abs(ln + ls - 2.0 * lm) + abs(lne + lse - 2.0 * le);
    bool is_horizontal = horizontal >= vertical;
    float l_pos = is_horizontal ? ls : le;
    float l_neg = is_horizontal ? ln : lw;
    float g_pos = abs(l_pos - lm);
    float g_neg = abs(l_neg - lm);
    float step_len = is_horizontal ? texel.y : texel.x;
    float l_edge;
    float gradient;
    if (g_pos < g_neg) {
        step_len = -step_len;
        l_edge = l_neg;
        gradient = g_neg;
    } else {
        l_edge = l_pos;
        gradient = g_pos;
    }
    vec2 edge_uv = v_uv;
    vec2 along = is_horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
    if (is_horizontal) {
        edge_uv.y += 0.5 * step_len;
    } else {
        edge_uv.x += 0.5 * step_len;
    }
    // Walk along the edge both ways until the luma leaves the edge's.
    float edge_luma = 0.5 * (lm + l_edge);
    float threshold = gradient * 0.25;
    vec2 p = edge_uv + along;
    vec2 n = edge_uv - along;
    float dp = luma(texture(image, p).rgb) - edge_luma;
    float dn = luma(texture(image, n).rgb) - edge_luma;
    bool done_p = abs(dp) >= threshold;
    bool done_n = abs(dn) >= threshold;
    for (int i = 0; i < SEARCH_STEPS && !(done_p && done_n); i++) {
        if (!done_p) {
            p += along;
            dp = luma(texture(image, p).rgb) - edge_luma;
            done_p = abs(dp) >= threshold;
        }
        if (!done_n) {
            n -= along;
            dn = luma(texture(image, n).rgb) - edge_luma;
            done_n = abs(dn) >= threshold;
        }
    }
    float dist_p = is_horizontal ? p.x - v_uv.x : p.y - v_uv.y;
    float dist_n = is_horizontal ? v_uv.x - n.x : v_uv.y - n.y;
    bool nearer_p = dist_p < dist_n;
    float nearest = min(dist_p, dist_n);
    float span = max(dist_p + dist_n, 1e-6);
    // Blend only when the centre's luma is on the other side of the edge's end.
    bool centre_smaller = lm < edge_luma;
    bool correct = ((nearer_p ? dp : dn) < 0.0) != centre_smaller;
    float edge_blend = correct ? 0.5 - nearest / span : 0.0;
    float blend = max(edge_blend, sub_blend);
    vec2 uv = v_uv;
    if (is_horizontal) {
        uv.y += blend * step_len;
    } else {
        uv.x += blend * step_len;
    }
    out_colour = vec4(texture(image, uv).rgb, 1.0);
}
