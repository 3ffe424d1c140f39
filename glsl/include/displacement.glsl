// The surface as geometry (displacement, tessellation): how far below the polygon a vertex moves,
// in uv units along -N. The same field the searches intersect (parallax.glsl): height_scale times
// the depth (1 - h) at mip 0, plus the thesis' position modifier. Requires material.glsl.

float depth_below(vec2 uv) {
    return material.height_scale * (1.0 - textureLod(height_map, uv, 0.0).r)
        + material.displacement_offset;
}
