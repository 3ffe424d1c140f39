//! Triangle meshes as the renderer consumes them: one interleaved vertex layout for every shape and model.
//!
//! The layout is shared by the vertex shader (`glsl/surface.vert`) and the pipeline's vertex input
//! description, so it is `#[repr(C)]` and plain `f32`s.

/// One vertex of the surface pass.
///
/// The tangent frame follows docs/architecture.md, section 5: `tangent.xyz` is the unit `T = dP/du`
/// (orthogonalised against `normal`), `tangent.w` the handedness so that `B = w * cross(N, T)`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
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
    /// Linear RGBA multiplied into the material's base colour and alpha (glTF's `COLOR_0`);
    /// [`WHITE`] where the model has none.
    pub colour: [f32; 4],
}

/// The vertex colour of a model without vertex colours: the material's colour as it is.
pub const WHITE: [f32; 4] = [1.0; 4];

impl Default for Vertex {
    fn default() -> Self {
        Vertex {
            position: [0.0; 3],
            normal: [0.0; 3],
            uv: [0.0; 2],
            tangent: [0.0; 4],
            uv_length: 0.0,
            colour: WHITE,
        }
    }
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

    /// The smallest and largest corner of its vertices' bounding box (infinite and negative
    /// infinite, so that folding boxes works, for a mesh without vertices).
    pub fn bounds(&self) -> (glam::Vec3, glam::Vec3) {
        self.vertices
            .iter()
            .map(|v| glam::Vec3::from(v.position))
            .fold(
                (glam::Vec3::INFINITY, glam::Vec3::NEG_INFINITY),
                |(low, high), p| (low.min(p), high.max(p)),
            )
    }
}

impl Vertex {
    /// What breaks the frame contract (docs/architecture.md, section 5) at this vertex, if
    /// anything: a non-finite number, a normal or tangent not of unit length, a tangent not
    /// perpendicular to the normal, a handedness other than +1 or -1, or a `uv_length` that is not
    /// positive. For tests and checks of loaded models; the tolerance (1e-4) is far above f32
    /// rounding and far below a visible error.
    pub fn frame_problem(&self) -> Option<&'static str> {
        let n = glam::Vec3::from(self.normal);
        let t = glam::Vec3::from_slice(&self.tangent[..3]);
        let numbers = self.position.iter().chain(&self.normal).chain(&self.uv);
        if !numbers
            .chain(&self.tangent)
            .chain([&self.uv_length])
            .all(|x| x.is_finite())
        {
            Some("a number is not finite")
        } else if (n.length() - 1.0).abs() > 1e-4 {
            Some("the normal is not of unit length")
        } else if (t.length() - 1.0).abs() > 1e-4 {
            Some("the tangent is not of unit length")
        } else if n.dot(t).abs() > 1e-4 {
            Some("the tangent is not perpendicular to the normal")
        } else if self.tangent[3].abs() != 1.0 {
            Some("the handedness is not +1 or -1")
        } else if self.uv_length <= 0.0 {
            Some("uv_length is not positive")
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_problems_are_named() {
        let good = Vertex {
            normal: [0.0, 1.0, 0.0],
            tangent: [1.0, 0.0, 0.0, -1.0],
            uv_length: 0.5,
            ..Vertex::default()
        };
        assert_eq!(good.frame_problem(), None);
        let with = |change: fn(&mut Vertex)| {
            let mut v = good;
            change(&mut v);
            v.frame_problem()
        };
        assert_eq!(with(|v| v.uv[0] = f32::NAN), Some("a number is not finite"));
        assert_eq!(
            with(|v| v.normal = [0.0; 3]),
            Some("the normal is not of unit length")
        );
        assert_eq!(
            with(|v| v.tangent[0] = 2.0),
            Some("the tangent is not of unit length")
        );
        assert_eq!(
            with(|v| v.tangent = [0.0, 1.0, 0.0, 1.0]),
            Some("the tangent is not perpendicular to the normal")
        );
        assert_eq!(
            with(|v| v.tangent[3] = 0.0),
            Some("the handedness is not +1 or -1")
        );
        assert_eq!(
            with(|v| v.uv_length = 0.0),
            Some("uv_length is not positive")
        );
    }
}
