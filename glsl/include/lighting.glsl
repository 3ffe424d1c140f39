// Lighting with up to MAX_LIGHTS directional, point and spot lights, evaluated in tangent space:
// the thesis' Phong model, or glTF's metallic-roughness model (material.shading).
// Requires frame.glsl and tangent_space.glsl.

struct SurfacePoint {
    vec3 albedo;
    vec3 normal_ts;   // unit shading normal, tangent space
    vec3 view_ts;     // unit vector to the eye, tangent space
    vec3 world_pos;
    mat3 tbn;         // tangent space to world
    float specular_mask;
    float ambient_occlusion;
    float metallic;   // metallic-roughness shading: metalness, 0..1
    float roughness;  // metallic-roughness shading: perceptual roughness, 0..1
};

const float PI = 3.14159265358979;

// Direction to the light (world space, unit) and the light's falloff (attenuation times spot cone).
void light_incidence(Light light, vec3 world_pos, out vec3 to_light, out float falloff) {
    float type = light.position_type.w;
    falloff = 1.0;
    if (type == LIGHT_DIRECTIONAL) {
        to_light = -normalize_or(light.direction.xyz, vec3(0.0, -1.0, 0.0));
        return;
    }
    vec3 d = light.position_type.xyz - world_pos;
    float dist = length(d);
    to_light = dist > 1e-6 ? d / dist : vec3(0.0, 0.0, 1.0);
    // Attenuation never exceeds 1, so all-zero coefficients mean "no falloff", never a division by 0.
    vec3 k = light.attenuation.xyz;
    falloff = 1.0 / max(k.x + k.y * dist + k.z * dist * dist, 1.0);
    if (type == LIGHT_SPOT) {
        float theta = dot(to_light, -normalize_or(light.direction.xyz, vec3(0.0, -1.0, 0.0)));
        float cos_inner = light.cutoff.x;
        float cos_outer = light.cutoff.y;
        // inner >= outer cut-off would divide by <= 0: the cone becomes a hard edge instead.
        float cone = clamp((theta - cos_outer) / max(cos_inner - cos_outer, 1e-4), 0.0, 1.0);
        falloff *= cone;
    }
}

// One light's constant ambient term, the same under both lighting models: ambient times base
// colour times occlusion (no image-based light).
vec3 ambient_light(Light light, SurfacePoint s) {
    return light.terms.x * frame.term_switches.x * light.colour_enabled.rgb * s.albedo
        * s.ambient_occlusion;
}

// One light's contribution; `shadow` in [0, 1] scales the diffuse and specular terms.
vec3 phong_light(Light light, SurfacePoint s, vec3 to_light_ts, float falloff, float shadow) {
    vec3 colour = light.colour_enabled.rgb;
    vec3 n = s.normal_ts;
    float n_dot_l = dot(n, to_light_ts);
    vec3 ambient = ambient_light(light, s);
    vec3 diffuse = light.terms.y * frame.term_switches.y * max(n_dot_l, 0.0) * colour * s.albedo;
    float spec = 0.0;
    if (n_dot_l > 0.0) {
        vec3 r = reflect(-to_light_ts, n);
        float r_dot_v = max(dot(r, s.view_ts), 0.0);
        // pow(0, 0) is undefined: shininess 0 means a constant highlight.
        spec = material.shininess > 0.0 ? pow(r_dot_v, material.shininess) : 1.0;
    }
    vec3 specular = light.terms.z * frame.term_switches.z * spec * s.specular_mask * colour;
    return (ambient + (diffuse + specular) * shadow) * falloff;
}

// One light's contribution under glTF's metallic-roughness model (the glTF 2.0 specification,
// appendix B): GGX distribution D, the separable Smith-GGX visibility V, Schlick's Fresnel F with
// F0 = mix(0.04, base colour, metallic), a Lambert diffuse of mix(base colour, 0, metallic)
// weighted by 1 - F. The BRDF is scaled by pi, so that a white dielectric's diffuse term equals
// Phong's under the same light (the lights keep their meaning across the two models). The ambient
// term is Phong's, constant: ambient times base colour times occlusion (no image-based light).
vec3 metallic_roughness_light(Light light, SurfacePoint s, vec3 to_light_ts, float falloff,
                              float shadow) {
    vec3 colour = light.colour_enabled.rgb;
    vec3 n = s.normal_ts;
    vec3 ambient = ambient_light(light, s);
    float n_dot_l = dot(n, to_light_ts);
    float n_dot_v = dot(n, s.view_ts);
    if (n_dot_l <= 0.0 || n_dot_v <= 0.0) {
        return ambient * falloff;
    }
    vec3 h = normalize_or(to_light_ts + s.view_ts, n);
    float n_dot_h = max(dot(n, h), 0.0);
    float v_dot_h = max(dot(s.view_ts, h), 0.0);
    // alpha = roughness^2, kept above 1e-3 so that a mirror's highlight stays finite.
    float alpha = max(s.roughness * s.roughness, 1e-3);
    float a2 = alpha * alpha;
    float d_denominator = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    float d = a2 / (PI * d_denominator * d_denominator);
    float g_l = 2.0 * n_dot_l / (n_dot_l + sqrt(a2 + (1.0 - a2) * n_dot_l * n_dot_l));
    float g_v = 2.0 * n_dot_v / (n_dot_v + sqrt(a2 + (1.0 - a2) * n_dot_v * n_dot_v));
    float v = g_l * g_v / (4.0 * n_dot_l * n_dot_v);
    vec3 f0 = mix(vec3(0.04), s.albedo, s.metallic);
    vec3 f = f0 + (1.0 - f0) * pow(1.0 - v_dot_h, 5.0);
    vec3 diffuse_colour = mix(s.albedo, vec3(0.0), s.metallic);
    vec3 diffuse = (1.0 - f) * diffuse_colour * light.terms.y * frame.term_switches.y;
    vec3 specular = f * (PI * d * v) * light.terms.z * frame.term_switches.z;
    return (ambient + (diffuse + specular) * colour * n_dot_l * shadow) * falloff;
}
