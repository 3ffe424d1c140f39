// Per-frame data (set 0) and per-draw push constants, shared by every surface stage.
// Layouts mirror `FrameUniforms` and `DrawPush` in src/render/uniforms.rs (std140, all vec4-aligned).

const int MAX_LIGHTS = 8;
const float LIGHT_DIRECTIONAL = 0.0;
const float LIGHT_POINT = 1.0;
const float LIGHT_SPOT = 2.0;

struct Light {
    vec4 position_type;   // xyz world position (point, spot), w light type
    vec4 direction;       // xyz direction the light travels (directional, spot)
    vec4 colour_enabled;  // rgb colour, a = 1 when enabled
    vec4 terms;           // ambient, diffuse, specular factors
    vec4 attenuation;     // constant, linear, quadratic
    vec4 cutoff;          // cos(inner), cos(outer) of a spot light
};

layout(std140, set = 0, binding = 0) uniform FrameBlock {
    mat4 view;
    mat4 proj;
    mat4 view_proj;
    vec4 eye;            // xyz world position of the camera
    vec4 term_switches;  // ambient, diffuse, specular on (1) or off (0); w = light count
    vec4 limits;         // x = device's max tessellation level, y = the triangle budget's scale
                         // of every tessellation factor (1 = within budget), z = viewport height, px,
                         // w = added to every surface colour: 0, NaN for a test's fault (Renderer::inject_nan)
    Light lights[MAX_LIGHTS];
} frame;

layout(push_constant) uniform DrawBlock {
    mat4 model;
    mat4 normal_matrix;  // inverse transpose of the model matrix (upper 3x3 used); column 3's x
                         // is the draw's material index (DrawPush::new)
} draw;
