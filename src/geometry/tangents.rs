//! Per-vertex tangent frames and normals computed from a mesh's positions and texture coordinates.
//!
//! Every surface-detail technique reads its texture in tangent space, so every mesh the renderer
//! draws (procedural shapes and loaded models alike) must carry the frame of docs/architecture.md,
//! section 5: `T` = unit `dP/du` orthogonalised against `N`, `tangent.w` the handedness so that
//! `B = w * cross(N, T)` points toward increasing `v`, and `uv_length = |dP/du|` for the displacement
//! techniques. This module owns deriving that frame, and the normals of models that lack them, in
//! one place so that all meshes agree on it.
//!
//! Both functions are total: degenerate input (zero-area triangles, collapsed UVs, zero or NaN normals,
//! unreferenced vertices) yields a finite orthonormal frame, never NaN, because a single NaN vertex
//! poisons a whole draw on the GPU.

use crate::model::mesh::Mesh;
use glam::{Vec2, Vec3};

/// A triangle's UVs count as degenerate when their parallelogram area is below this fraction of the
/// squared length of their longest edge (a UV-space sliver, or all three UVs equal): the UV gradient
/// of such a triangle is dominated by rounding and would blow up to huge, meaningless vectors.
const UV_SLIVER: f32 = 1e-6;

/// After Gram-Schmidt, a tangent shorter than this fraction of its unprojected length was (nearly)
/// parallel to the normal and carries no usable direction.
const PARALLEL: f32 = 1e-4;

/// Recomputes every vertex normal as the area-weighted average of the normals of the triangles that
/// use it (weighting by area falls out of summing unnormalised edge cross products).
///
/// Meant for models that ship without normals. A vertex touched only by zero-area triangles, or by
/// none, gets `+Y` so that the result is always a unit vector.
///
/// # Panics
/// If an index is out of range for `mesh.vertices`.
pub fn generate_normals(mesh: &mut Mesh) {
    let mut sum = vec![Vec3::ZERO; mesh.vertices.len()];
    for tri in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
        let p = |i: usize| Vec3::from(mesh.vertices[i].position);
        // |cross| is twice the triangle's area, which is exactly the weight we want.
        let face = (p(b) - p(a)).cross(p(c) - p(a));
        if face.is_finite() {
            for i in [a, b, c] {
                sum[i] += face;
            }
        }
    }
    for (v, n) in mesh.vertices.iter_mut().zip(sum) {
        v.normal = n.normalize_or(Vec3::Y).into();
    }
}

/// Fills `tangent` and `uv_length` of every vertex from positions, UVs and normals, and renormalises
/// the normals so that the frame is orthonormal.
///
/// Per triangle, `dP/du` and `dP/dv` are solved from its edges and UV deltas; they are summed into
/// each of the triangle's vertices weighted by the triangle's area (so zero-area triangles drop out on
/// their own, and small slivers cannot dominate). At each vertex, `T` is the sum made orthogonal to `N`
/// (Gram-Schmidt), `w = sign(dot(cross(N, T), sum of dP/dv))` (+1 or -1, never 0), which is what makes
/// mirrored UVs come out with `w = -1`, and `uv_length` the area-weighted mean of `|dP/du|`.
///
/// Fallbacks, none of which can produce NaN:
/// - a zero or non-finite normal is replaced by the area-weighted face normal, or `+Y` if there is none;
/// - a vertex with no usable `dP/du` (all its triangles have degenerate UVs or geometry) takes `T` from
///   `dP/dv` if that exists, else any unit vector perpendicular to `N`, with `w = +1`;
/// - its `uv_length` is then the mesh-wide mean of `|dP/du|` (the best scale available), else `1.0`.
///
/// # Panics
/// If an index is out of range for `mesh.vertices`.
pub fn generate_tangents(mesh: &mut Mesh) {
    let count = mesh.vertices.len();
    let mut sum_t = vec![Vec3::ZERO; count];
    let mut sum_b = vec![Vec3::ZERO; count];
    let mut sum_face = vec![Vec3::ZERO; count];
    // Per vertex: (sum of area * |dP/du|, sum of area) over triangles with usable UVs.
    let mut sum_len = vec![(0.0f32, 0.0f32); count];
    let mut mesh_len = (0.0f32, 0.0f32);

    for tri in mesh.indices.chunks_exact(3) {
        let ids = [tri[0] as usize, tri[1] as usize, tri[2] as usize];
        let [v0, v1, v2] = ids.map(|i| mesh.vertices[i]);
        let p0 = Vec3::from(v0.position);
        let (e1, e2) = (Vec3::from(v1.position) - p0, Vec3::from(v2.position) - p0);
        let face = e1.cross(e2);
        let area = face.length();
        if !area.is_finite() || area == 0.0 {
            continue;
        }
        for &i in &ids {
            sum_face[i] += face;
        }

        let uv0 = Vec2::from(v0.uv);
        let (d1, d2) = (Vec2::from(v1.uv) - uv0, Vec2::from(v2.uv) - uv0);
        let det = d1.perp_dot(d2);
        if !det.is_finite() || det.abs() <= UV_SLIVER * d1.length_squared().max(d2.length_squared())
        {
            continue;
        }
        // Solve [e1 e2] = [dP/du dP/dv] * [[d1.x d2.x], [d1.y d2.y]] for the two gradients.
        let dpdu = (e1 * d2.y - e2 * d1.y) / det;
        let dpdv = (e2 * d1.x - e1 * d2.x) / det;
        let len = dpdu.length();
        if !(dpdu.is_finite() && dpdv.is_finite() && len.is_finite()) {
            continue;
        }
        for &i in &ids {
            sum_t[i] += dpdu * area;
            sum_b[i] += dpdv * area;
            sum_len[i].0 += len * area;
            sum_len[i].1 += area;
        }
        mesh_len.0 += len * area;
        mesh_len.1 += area;
    }

    let fallback_len = positive(mesh_len.0 / mesh_len.1).unwrap_or(1.0);
    for (i, v) in mesh.vertices.iter_mut().enumerate() {
        let n = Vec3::from(v.normal)
            .try_normalize()
            .or_else(|| sum_face[i].try_normalize())
            .unwrap_or(Vec3::Y);
        let (t_raw, b_raw) = (sum_t[i], sum_b[i]);
        let t = orthogonal_part(t_raw, n)
            // No dP/du but a dP/dv: pick T so that cross(N, T) is that dP/dv, i.e. w = +1 below.
            .or_else(|| orthogonal_part(b_raw, n).map(|b| b.cross(n)))
            .unwrap_or_else(|| n.any_orthonormal_vector());
        let w = if n.cross(t).dot(b_raw) < 0.0 {
            -1.0
        } else {
            1.0
        };
        v.normal = n.into();
        v.tangent = [t.x, t.y, t.z, w];
        v.uv_length = positive(sum_len[i].0 / sum_len[i].1).unwrap_or(fallback_len);
    }
}

/// The unit part of `v` perpendicular to the unit vector `n`, if it is long enough to trust.
fn orthogonal_part(v: Vec3, n: Vec3) -> Option<Vec3> {
    let projected = v - n * n.dot(v);
    if projected.length() > PARALLEL * v.length() {
        projected.try_normalize()
    } else {
        None
    }
}

/// `x` if it is a finite positive number (rejects the NaN of 0 / 0).
fn positive(x: f32) -> Option<f32> {
    (x.is_finite() && x > 0.0).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::mesh::Vertex;

    fn vertex(position: [f32; 3], uv: [f32; 2]) -> Vertex {
        Vertex {
            position,
            normal: [0.0, 1.0, 0.0],
            uv,
            ..Default::default()
        }
    }

    /// The 2 x 2 quad of the plane shape (normal +Y, counter-clockwise from above) with UVs from `uv`.
    fn quad(uv: impl Fn(f32, f32) -> [f32; 2]) -> Mesh {
        let corners = [[-1.0, 1.0], [1.0, 1.0], [1.0, -1.0], [-1.0, -1.0]];
        Mesh {
            vertices: corners
                .iter()
                .map(|&[x, z]| vertex([x, 0.0, z], uv(x, z)))
                .collect(),
            indices: vec![0, 1, 2, 0, 2, 3],
        }
    }

    fn assert_frame_ok(v: &Vertex) {
        let n = Vec3::from(v.normal);
        let t = Vec3::from_slice(&v.tangent[..3]);
        let all = v.position.iter().chain(&v.normal).chain(&v.tangent);
        assert!(all.chain([&v.uv_length]).all(|x| x.is_finite()), "{v:?}");
        assert!((n.length() - 1.0).abs() < 1e-5, "{v:?}");
        assert!((t.length() - 1.0).abs() < 1e-5, "{v:?}");
        assert!(n.dot(t).abs() < 1e-4, "{v:?}");
        assert!(v.tangent[3] == 1.0 || v.tangent[3] == -1.0, "{v:?}");
        assert!(v.uv_length > 0.0, "{v:?}");
    }

    fn bitangent(v: &Vertex) -> Vec3 {
        let t = Vec3::from_slice(&v.tangent[..3]);
        v.tangent[3] * Vec3::from(v.normal).cross(t)
    }

    #[test]
    fn plane_quad_gets_plus_x_and_right_handedness() {
        let mut mesh = quad(|x, z| [3.0 * (x + 1.0) / 2.0, 3.0 * (1.0 - z) / 2.0]);
        generate_tangents(&mut mesh);
        for v in &mesh.vertices {
            assert_frame_ok(v);
            assert!(Vec3::from_slice(&v.tangent[..3]).abs_diff_eq(Vec3::X, 1e-6));
            assert_eq!(v.tangent[3], 1.0);
            assert!(bitangent(v).abs_diff_eq(Vec3::NEG_Z, 1e-6));
            assert!((v.uv_length - 2.0 / 3.0).abs() < 1e-6);
        }
    }

    #[test]
    fn mirrored_uvs_get_negative_handedness() {
        // u decreases with x: dP/du = -X, dP/dv = -Z, and cross(N, T) = cross(Y, -X) = +Z = -dP/dv.
        let mut mesh = quad(|x, z| [(1.0 - x) / 2.0, (1.0 - z) / 2.0]);
        generate_tangents(&mut mesh);
        for v in &mesh.vertices {
            assert_frame_ok(v);
            assert!(Vec3::from_slice(&v.tangent[..3]).abs_diff_eq(Vec3::NEG_X, 1e-6));
            assert_eq!(v.tangent[3], -1.0);
            assert!(bitangent(v).abs_diff_eq(Vec3::NEG_Z, 1e-6));
            assert!((v.uv_length - 2.0).abs() < 1e-6);
        }
    }

    #[test]
    fn tilted_normal_is_orthogonalised_against() {
        // Smooth-shading normals are not the face normal; T must still be perpendicular to them.
        let mut mesh = quad(|x, z| [(x + 1.0) / 2.0, (1.0 - z) / 2.0]);
        for v in &mut mesh.vertices {
            v.normal = [0.3, 1.0, -0.2];
        }
        generate_tangents(&mut mesh);
        for v in &mesh.vertices {
            assert_frame_ok(v);
            assert!(Vec3::from_slice(&v.tangent[..3]).dot(Vec3::X) > 0.9);
            assert!(bitangent(v).dot(Vec3::NEG_Z) > 0.9);
        }
    }

    #[test]
    fn equal_uvs_give_finite_orthonormal_frame() {
        let mut mesh = Mesh {
            vertices: vec![
                vertex([0.0, 0.0, 0.0], [0.5, 0.5]),
                vertex([1.0, 0.0, 0.0], [0.5, 0.5]),
                vertex([0.0, 0.0, -1.0], [0.5, 0.5]),
            ],
            indices: vec![0, 1, 2],
        };
        generate_tangents(&mut mesh);
        for v in &mesh.vertices {
            assert_frame_ok(v);
            assert_eq!(v.tangent[3], 1.0);
            assert_eq!(v.uv_length, 1.0);
        }
    }

    #[test]
    fn zero_area_triangle_and_zero_normal_give_no_nan() {
        let mut mesh = quad(|x, z| [(x + 1.0) / 2.0, (1.0 - z) / 2.0]);
        // A collinear triangle with distinct UVs, and a vertex with a zero normal.
        let base = mesh.vertices.len() as u32;
        mesh.vertices.push(vertex([0.0, 0.0, 0.0], [0.0, 0.0]));
        mesh.vertices.push(vertex([1.0, 0.0, 0.0], [1.0, 0.0]));
        mesh.vertices.push(vertex([2.0, 0.0, 0.0], [0.0, 1.0]));
        mesh.vertices[base as usize].normal = [0.0; 3];
        mesh.vertices[0].normal = [0.0; 3];
        mesh.indices.extend([base, base + 1, base + 2]);
        generate_tangents(&mut mesh);
        for v in &mesh.vertices {
            assert_frame_ok(v);
        }
        // The quad vertex's zero normal is rebuilt from its faces; the collinear triangle's vertices
        // borrow the mesh-wide uv_length of the quad.
        assert!(Vec3::from(mesh.vertices[0].normal).abs_diff_eq(Vec3::Y, 1e-6));
        assert!((mesh.vertices[base as usize].uv_length - 2.0).abs() < 1e-6);
    }

    #[test]
    fn unreferenced_and_nan_vertices_stay_finite() {
        let mut mesh = quad(|x, z| [(x + 1.0) / 2.0, (1.0 - z) / 2.0]);
        mesh.vertices.push(vertex([5.0, 5.0, 5.0], [0.0, 0.0]));
        mesh.vertices[0].uv = [f32::NAN, 0.0];
        generate_tangents(&mut mesh);
        for v in &mesh.vertices {
            assert_frame_ok(v);
        }
    }

    #[test]
    fn normals_are_area_weighted_face_normals() {
        // Vertex 0 is shared by a big triangle facing +Y and a small one facing +Z.
        let mut mesh = Mesh {
            vertices: [
                [0.0, 0.0, 0.0],
                [4.0, 0.0, 0.0],
                [0.0, 0.0, -4.0],
                [0.0, 1.0, 0.0],
                [1.0, 0.0, 0.0],
            ]
            .iter()
            .map(|&p| vertex(p, [0.0, 0.0]))
            .collect(),
            indices: vec![0, 1, 2, 0, 4, 3],
        };
        mesh.vertices.iter_mut().for_each(|v| v.normal = [0.0; 3]);
        generate_normals(&mut mesh);
        let n0 = Vec3::from(mesh.vertices[0].normal);
        // Face normals (cross products) are 16 * Y and 1 * Z.
        assert!(n0.abs_diff_eq(Vec3::new(0.0, 16.0, 1.0).normalize(), 1e-6));
        assert!(Vec3::from(mesh.vertices[1].normal).abs_diff_eq(Vec3::Y, 1e-6));
        assert!(Vec3::from(mesh.vertices[3].normal).abs_diff_eq(Vec3::Z, 1e-6));
    }

    #[test]
    fn normals_of_degenerate_mesh_fall_back_to_up() {
        let mut mesh = Mesh {
            vertices: vec![vertex([1.0, 2.0, 3.0], [0.0; 2]); 3],
            indices: vec![0, 1, 2],
        };
        mesh.vertices.push(vertex([0.0; 3], [0.0; 2]));
        generate_normals(&mut mesh);
        assert!(mesh.vertices.iter().all(|v| v.normal == [0.0, 1.0, 0.0]));
    }
}
