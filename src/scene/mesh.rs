//! Triangle meshes as the renderer consumes them: one interleaved vertex layout for every shape and model.
//!
//! The layout is shared by the vertex shader (`glsl/surface.vert`) and the pipeline's vertex input
//! description, so it is `#[repr(C)]` and plain `f32`s.

/// One vertex of the surface pass.
///
/// The tangent frame follows DESIGN section 5: `tangent.xyz` is the unit `T = dP/du` (orthogonalised
/// against `normal`), `tangent.w` the handedness so that `B = w * cross(N, T)`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vertex {
    /// Object-space position.
    pub position: [f32; 3],
    /// Unit object-space normal.
    pub normal: [f32; 3],
    /// Texture coordinates, Vulkan convention (v = 0 at the top row of the image).
    pub uv: [f32; 2],
    /// Unit tangent `T` in xyz, handedness (+1 or -1) in w.
    pub tangent: [f32; 4],
    /// World length of one texture-coordinate unit at this vertex (the length of the unnormalised
    /// `dP/du`), in object space units. Displacement techniques move vertices by
    /// `height_scale * (1 - h) * uv_length` so that they build the same surface as the parallax family.
    pub uv_length: f32,
}

/// An indexed triangle list.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<Vertex>,
    /// Three indices per triangle, counter-clockwise when seen from outside (the side the normal points to).
    pub indices: Vec<u32>,
}

impl Mesh {
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }
}
