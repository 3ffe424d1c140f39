#version 450
// Greyscale post pass (the thesis' effect): Rec. 709 luminance of the linear colour.
layout(set = 0, binding = 0) uniform sampler2D image;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_colour;

void main() {
    vec3 c = texture(image, v_uv).rgb;
    float y = dot(c, vec3(0.2126, 0.7152, 0.0722));
    out_colour = vec4(vec3(y), 1.0);
}
