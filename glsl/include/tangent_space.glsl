// Tangent frames, guarded: a zero vector never reaches normalize().

vec3 normalize_or(vec3 v, vec3 fallback) {
    float len2 = dot(v, v);
    return len2 > 1e-20 ? v * inversesqrt(len2) : fallback;
}

// Any unit vector perpendicular to the unit vector n.
vec3 perpendicular(vec3 n) {
    vec3 a = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
    return normalize(cross(n, a));
}

// Columns T, B, N: tangent space to world space. Orthonormal, so its transpose is its inverse.
mat3 tangent_frame(vec3 normal, vec4 tangent) {
    vec3 n = normalize_or(normal, vec3(0.0, 0.0, 1.0));
    vec3 t = tangent.xyz - n * dot(n, tangent.xyz);
    t = normalize_or(t, perpendicular(n));
    float handedness = tangent.w < 0.0 ? -1.0 : 1.0;
    vec3 b = handedness * cross(n, t);
    return mat3(t, b, n);
}
