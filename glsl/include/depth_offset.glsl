// Pixel depth offset (`depth_offset`): the fragment's depth becomes the depth of the hit
// on the relief surface instead of the polygon's, so other geometry standing on or sunk into the
// relief is hidden where the relief is higher and shows where it is deeper, as with displaced
// geometry. Any technique whose search ends at a point of the ray below the polygon calls
// `write_hit_depth` with how deep that point is. Requires frame.glsl.
//
// Writing gl_FragDepth takes early depth testing away from the pipeline (the depth is known only
// after the shader ran), which is why this is a permutation (DEPTH_OFFSET) and not a flag. The hit
// is never nearer than the polygon, so the depth is declared `depth_greater` (conservative depth):
// a device may still reject, before shading, fragments whose polygon is already behind the depth
// buffer.

layout(depth_greater) out float gl_FragDepth;

// Tangent-space V.z below this is treated as this (parallax.glsl's MIN_VIEW_Z, which the searches
// stepped with): the hit then lies where they put it.
const float DEPTH_OFFSET_MIN_VIEW_Z = 1e-3;

// Writes the window depth of the point `depth_uv` texture-coordinate units below the polygon on
// the view ray through `world_pos` (`view_ts`: the tangent-space direction to the eye,
// normalised; `uv_length`: the world length of one uv unit there). Below the polygon by d uv units
// is d * uv_length in world units, reached after d * uv_length / V.z along the ray (the frame is
// orthonormal, so V.z is the cosine between the ray and the normal).
void write_hit_depth(vec3 world_pos, vec3 view_ts, float depth_uv, float uv_length) {
    vec3 to_eye = frame.eye.xyz - world_pos;
    float eye_distance = length(to_eye);
    float travel = max(depth_uv, 0.0) * uv_length / max(view_ts.z, DEPTH_OFFSET_MIN_VIEW_Z);
    vec3 hit = world_pos - to_eye * (travel / max(eye_distance, 1e-30));
    vec4 clip = frame.view_proj * vec4(hit, 1.0);
    // Farther than the polygon, so clip.w > 0; the clamp keeps the depth_greater promise against
    // rounding and the far plane.
    gl_FragDepth = clamp(clip.z / clip.w, gl_FragCoord.z, 1.0);
}
