// Phong lighting with up to MAX_LIGHTS directional, point and spot lights, evaluated in tangent space.
// Requires frame.glsl and tangent_space.glsl.

struct SurfacePoint {
    vec3 albedo;
    vec3 normal_ts;   // unit shading normal, tangent space
    vec3 view_ts;     // unit vector to the eye, tangent space
    vec3 world_pos;
    mat3 tbn;         // tangent space to world
    float specular_mask;
    float ambient_occlusion;
};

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

// One light's contribution; `shadow` in [0, 1] scales the diffuse and specular terms.
vec3 phong_light(Light light, SurfacePoint s, vec3 to_light_ts, float falloff, float shadow) {
    vec3 colour = light.colour_enabled.rgb;
    vec3 n = s.normal_ts;
    float n_dot_l = dot(n, to_light_ts);
    vec3 ambient = light.terms.x * frame.term_switches.x * colour * s.albedo * s.ambient_occlusion;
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
