//! Stress scenes: what the frames-per-second test and the GPU timings load when the point is load
//! itself, not a picture. Two kinds, because they stress different things: [`stress_grid`] places
//! thousands of small objects (per-draw cost: descriptor binds, push constants, state changes), and
//! [`dense_mesh`] builds one mesh of a million triangles or more (vertex and tessellation throughput).
//!
//! Both are built from the procedural shapes, so their frames come from the same code as every other
//! mesh, and both are deterministic, so two runs time the same work.

use crate::geometry::shapes;
use crate::model::mesh::Mesh;
use crate::model::shape::{Shape, ShapeDesc, MAX_SUBDIVISIONS};
use crate::model::{Geometry, Model};
use glam::Vec3;

/// Distance between neighbouring objects of [`stress_grid`], in world units: the shapes span at most
/// 2 units, so this leaves a gap of one unit between them.
pub const GRID_SPACING: f32 = 3.0;

/// `count_x * count_z` models on a grid in the XZ plane, centred on the origin, [`GRID_SPACING`]
/// apart, on y = 0.
///
/// The models cycle through the built-in shapes (all but the dense grid, which would make the draw
/// calls' vertex work dominate), each with `subdivisions` (0: the shape's default), and through
/// `materials` material indices (`0..materials`; 0 is taken as 1), and each is turned about Y by
/// its own angle, so that no two neighbours are drawn identically. Row-major: model `i` is at
/// column `i % count_x`, row `i / count_x`.
pub fn stress_grid(count_x: u32, count_z: u32, materials: usize, subdivisions: u32) -> Vec<Model> {
    let shapes: Vec<Shape> = Shape::ALL
        .into_iter()
        .filter(|&s| s != Shape::Grid)
        .collect();
    let centre = |count: u32, i: u32| (i as f32 - (count as f32 - 1.0) / 2.0) * GRID_SPACING;
    (0..count_z)
        .flat_map(|z| (0..count_x).map(move |x| (x, z)))
        .enumerate()
        .map(|(i, (x, z))| Model {
            geometry: Geometry::Shape(ShapeDesc {
                shape: shapes[i % shapes.len()],
                subdivisions,
                ..ShapeDesc::default()
            }),
            material: i % materials.max(1),
            position: Vec3::new(centre(count_x, x), 0.0, centre(count_z, z)),
            // The golden angle spreads the turns evenly whatever the count.
            rotation_deg: Vec3::new(0.0, (i as f32 * 137.507_77) % 360.0, 0.0),
            scale: Vec3::ONE,
        })
        .collect()
}

/// The plane's grid with at least `triangles` triangles (2 per quad, `n x n` quads with the least
/// `n` that reaches the count), up to the grid's limit of 2 x [`MAX_SUBDIVISIONS`]^2 (about 8.4
/// million). `dense_mesh(1_000_000)` has 1,002,528 triangles on 709 x 709 vertices.
pub fn dense_mesh(triangles: usize) -> Mesh {
    shapes::build(&dense_mesh_desc(triangles))
}

/// The shape [`dense_mesh`] builds: the grid with the least subdivisions that reach `triangles`.
pub fn dense_mesh_desc(triangles: usize) -> ShapeDesc {
    ShapeDesc {
        shape: Shape::Grid,
        tiling: 1.0,
        subdivisions: quads_per_side(triangles),
    }
}

/// The least `n` with `2 n^2 >= triangles`, within `1..=MAX_SUBDIVISIONS` (0 would mean the grid's
/// default to `shapes::build`).
fn quads_per_side(triangles: usize) -> u32 {
    let n = (triangles.div_ceil(2) as f64).sqrt().ceil();
    (n.min(MAX_SUBDIVISIONS as f64) as u32).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_places_every_model_apart_and_centred() {
        let models = stress_grid(40, 25, 3, 0);
        assert_eq!(models.len(), 1000);
        let sum: Vec3 = models.iter().map(|m| m.position).sum();
        assert!(sum.abs_diff_eq(Vec3::ZERO, 1e-2), "{sum}");
        // Row-major, GRID_SPACING apart.
        assert_eq!(
            models[1].position - models[0].position,
            Vec3::X * GRID_SPACING
        );
        assert_eq!(
            models[40].position - models[0].position,
            Vec3::Z * GRID_SPACING
        );
        assert!(models.iter().all(|m| m.material < 3));
        assert!(models
            .iter()
            .all(|m| m.shape().unwrap().shape != Shape::Grid));
        assert!(models
            .iter()
            .all(|m| (0.0..360.0).contains(&m.rotation_deg.y)));
        let kinds = models.iter().map(|m| m.shape().unwrap().shape);
        assert_eq!(kinds.collect::<std::collections::HashSet<_>>().len(), 7);
        assert!(stress_grid(0, 5, 1, 0).is_empty());
        assert_eq!(stress_grid(1, 1, 0, 8)[0].material, 0);
        assert_eq!(stress_grid(1, 1, 0, 8)[0].shape().unwrap().subdivisions, 8);
    }

    #[test]
    fn dense_mesh_reaches_the_count_with_finite_frames() {
        let mesh = dense_mesh(1_000_000);
        assert_eq!(mesh.triangle_count(), 1_002_528);
        assert_eq!(mesh.vertices.len(), 709 * 709);
        for v in &mesh.vertices {
            assert_eq!(v.frame_problem(), None, "{v:?}");
        }
        assert_eq!(dense_mesh(0).triangle_count(), 2);
        assert_eq!(dense_mesh(3).triangle_count(), 8);
        // Exact squares are not rounded up by the float square root.
        assert_eq!(quads_per_side(2 * 1000 * 1000), 1000);
        assert_eq!(quads_per_side(2 * 1000 * 1000 + 1), 1001);
        assert_eq!(quads_per_side(usize::MAX), MAX_SUBDIVISIONS);
    }
}
