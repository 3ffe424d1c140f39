#version 450
// Post pass: tone-maps the HDR scene colour into the output image. The output image has an sRGB
// format, so the hardware encodes; this shader writes linear values.
layout(set = 0, binding = 0) uniform sampler2D hdr_colour;

layout(push_constant) uniform PostBlock {
    float exposure;
    uint tone_map;   // 0 = clamp, 1 = ACES (Narkowicz's fit)
} post;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_colour;

vec3 aces(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

void main() {
    vec3 c = texture(hdr_colour, v_uv).rgb * post.exposure;
    c = post.tone_map == 1u ? aces(c) : clamp(c, 0.0, 1.0);
    out_colour = vec4(c, 1.0);
}
