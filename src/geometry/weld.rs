//! Welding split vertices for displacement, so that a displaced surface has no cracks at UV seams.
//!
//! A mesh splits a vertex wherever its attributes jump: along a UV seam the two sides have one
//! position but two texture coordinates (and often two normals). Displacing each copy by its own
//! height sample along its own normal tears the surface open along the seam (the monster frog's
//! thin cracks). So every vertex also carries the attributes of its *position*: the texture
//! coordinate and `uv_length` of the first vertex at that position, and the mean normal of all of
//! them. The displacement techniques displace by those (`glsl/surface.vert`, `surface.tese`), so the
//! copies move by one amount. A vertex whose position has copies with other attributes is marked
//! as on a seam: tessellation displaces the points it generates along an edge between two seam
//! vertices by interpolating the two corners' displacements instead of sampling the map, because
//! the two patches on either side of a seam would sample two different places of the map there.
//! That edge loses its detail between the corners; it keeps no crack.

use crate::model::mesh::Mesh;
use glam::Vec3;
use std::collections::HashMap;

/// The displacement attributes of one vertex: those of its position.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Weld {
    /// The unit mean normal of every vertex at this position: the direction of the displacement.
    pub normal: [f32; 3],
    /// The texture coordinate the height is read at (that of the position's first vertex).
    pub uv: [f32; 2],
    /// `uv_length` of that vertex.
    pub uv_length: f32,
    /// 1 when other vertices share the position with other attributes (a seam), else 0.
    pub seam: f32,
}

impl Weld {
    /// A vertex's own attributes: what a vertex alone at its position gets.
    pub fn own(v: &crate::model::mesh::Vertex) -> Weld {
        Weld {
            normal: v.normal,
            uv: v.uv,
            uv_length: v.uv_length,
            seam: 0.0,
        }
    }
}

/// The displacement attributes of every vertex of `mesh`, in its vertex order.
pub fn weld(mesh: &Mesh) -> Vec<Weld> {
    let mut first_at: HashMap<[u32; 3], usize> = HashMap::with_capacity(mesh.vertices.len());
    let mut first = Vec::with_capacity(mesh.vertices.len());
    let mut normal_sum: Vec<Vec3> = Vec::new();
    let mut seam: Vec<bool> = Vec::new();
    let mut group_of = Vec::with_capacity(mesh.vertices.len());
    for (i, v) in mesh.vertices.iter().enumerate() {
        let key = v.position.map(f32::to_bits);
        let group = *first_at.entry(key).or_insert_with(|| {
            first.push(i);
            normal_sum.push(Vec3::ZERO);
            seam.push(false);
            first.len() - 1
        });
        let f = &mesh.vertices[first[group]];
        if f.uv != v.uv || f.normal != v.normal || f.uv_length != v.uv_length {
            seam[group] = true;
        }
        normal_sum[group] += Vec3::from(v.normal);
        group_of.push(group);
    }
    group_of
        .iter()
        .map(|&g| {
            let f = &mesh.vertices[first[g]];
            if !seam[g] {
                return Weld::own(f);
            }
            // Opposite normals (a fold) average to zero: fall back to the first vertex's.
            let normal = normal_sum[g]
                .try_normalize()
                .unwrap_or(Vec3::from(f.normal));
            Weld {
                normal: normal.into(),
                seam: 1.0,
                ..Weld::own(f)
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::mesh::Vertex;

    fn vertex(position: [f32; 3], normal: [f32; 3], uv: [f32; 2]) -> Vertex {
        Vertex {
            position,
            normal,
            uv,
            tangent: [1.0, 0.0, 0.0, 1.0],
            uv_length: 1.0,
            ..Vertex::default()
        }
    }

    #[test]
    fn split_copies_of_a_position_displace_alike() {
        let up = [0.0, 1.0, 0.0];
        let side = [1.0, 0.0, 0.0];
        let mesh = Mesh {
            vertices: vec![
                vertex([0.0; 3], up, [0.0, 0.0]),
                vertex([1.0, 0.0, 0.0], up, [1.0, 0.0]),
                // The seam: position 0 again with another uv and normal.
                vertex([0.0; 3], side, [0.5, 0.5]),
            ],
            indices: vec![0, 1, 2],
        };
        let w = weld(&mesh);
        assert_eq!(w[0], w[2]);
        assert_eq!((w[0].uv, w[0].seam), ([0.0, 0.0], 1.0));
        let n = std::f32::consts::FRAC_1_SQRT_2;
        assert!((Vec3::from(w[0].normal) - Vec3::new(n, n, 0.0)).length() < 1e-6);
        // A vertex alone at its position keeps its own attributes.
        assert_eq!(w[1], Weld::own(&mesh.vertices[1]));
    }
}
