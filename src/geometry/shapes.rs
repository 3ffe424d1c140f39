//! Procedural test shapes: the meshes every technique is compared on when no model is loaded.
//!
//! Each shape is built as positions, unit normals and texture coordinates, with the UVs scaled by the
//! tiling factor; the tangent frame and `uv_length` then come from [`generate_tangents`], so built-in
//! shapes and loaded models get their frames from the same code.
//!
//! Conventions (docs/architecture.md, section 5; docs/scene-format.md, "Texture coordinates"):
//! right-handed, +Y up, Vulkan UVs (v = 0 on the top image row), triangles counter-clockwise seen
//! from outside, `B = w * cross(N, T)` toward increasing v. Every shape shows an image the right
//! way round seen from outside with +Y up: u runs to the viewer's right and v downward (on the
//! plane and the top faces, seen from +Z, v runs toward the viewer). The plane fixes the mapping,
//! [`plane_uv`]: `T = +X`, `B = +Z`, `w = -1`. Every shape here has that handedness (`dP/du x
//! dP/dv` against the outward normal), so shaders see `w = -1` on all built-in shapes, as on an
//! OBJ or glTF model that shows its image the right way round: each cube face is the plane rigidly
//! rotated, and the curved surfaces are parametrised the same way round.
//!
//! On the curved shapes u covers a whole number of repeats chosen so that texels are roughly square
//! (sphere: on the equator, cylinder: everywhere on the side, torus: along the middle of the tube),
//! because displacement scales by `|dP/du|` alone while parallax follows both directions: the two only
//! agree where the scales are close.
//!
//! Closed shapes are watertight bit for bit (shared edges have identical vertex positions), so
//! rasterisation leaves no pixel cracks along seams and cube or icosahedron edges.

use crate::geometry::tangents::generate_tangents;
use crate::model::mesh::{Mesh, Vertex};
use crate::model::shape::Shape;
use crate::model::shape::ShapeDesc;
use crate::model::shape::MAX_SUBDIVISIONS;
use crate::model::shape::TORUS_MAJOR_RADIUS;
use crate::model::shape::TORUS_MINOR_RADIUS;
use glam::{Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// Builds the mesh for `desc`, with unit normals, tiled UVs, tangent frames and `uv_length` filled.
pub fn build(desc: &ShapeDesc) -> Mesh {
    let n = subdivisions(desc);
    let round = n.max(3);
    let mut mesh = match desc.shape {
        Shape::Plane => square(1, Vec3::ZERO, Vec3::X, Vec3::Y),
        Shape::Grid => square(n, Vec3::ZERO, Vec3::X, Vec3::Y),
        Shape::Cube => cube(n),
        Shape::Sphere => sphere(round),
        Shape::Icosahedron => icosahedron(n),
        Shape::Cylinder => cylinder(round),
        Shape::Disk => disk(round, (round / 4).max(1), 0.0, 1.0),
        // Fewer segments round a torus leave triangles so skewed that no smooth frame can match them.
        Shape::Torus => torus(n.max(6)),
    };
    for v in &mut mesh.vertices {
        v.uv = (Vec2::from(v.uv) * desc.tiling).into();
    }
    generate_tangents(&mut mesh);
    mesh
}

/// `desc.subdivisions` with 0 replaced by the shape's default and clamped to [`MAX_SUBDIVISIONS`].
pub fn subdivisions(desc: &ShapeDesc) -> u32 {
    match desc.subdivisions {
        0 => desc.shape.default_subdivisions(),
        n => n.min(MAX_SUBDIVISIONS),
    }
}

/// Samples `f(s, t) -> (position, normal, uv)` on a lattice of `columns x rows` quads over the unit
/// square and triangulates it as `(a, b, c), (a, c, d)` with `a = (s, t)`, `b = (s + ds, t)`,
/// `c = (s + ds, t + dt)`. Those are counter-clockwise from outside when `dP/ds x dP/dt` points along
/// the outward normal, which every caller's parametrisation guarantees.
///
/// A `pinched` end (`[t = 0, t = 1]`) is a row that collapses to one point, like a sphere pole. It gets
/// one vertex per column, sampled at the column's middle, so that each fan triangle has its own UV
/// there, and the zero-area half of each quad next to it is left out.
fn surface(
    columns: u32,
    rows: u32,
    pinched: [bool; 2],
    f: impl Fn(f32, f32) -> (Vec3, Vec3, Vec2),
) -> Mesh {
    let is_pinched = |row: u32| (row == 0 && pinched[0]) || (row == rows && pinched[1]);
    let mut mesh = Mesh::default();
    let mut row_start = Vec::with_capacity(rows as usize + 1);
    for row in 0..=rows {
        row_start.push(mesh.vertices.len() as u32);
        let t = row as f32 / rows as f32;
        let (count, offset) = if is_pinched(row) {
            (columns, 0.5)
        } else {
            (columns + 1, 0.0)
        };
        for column in 0..count {
            let (position, normal, uv) = f((column as f32 + offset) / columns as f32, t);
            mesh.vertices.push(Vertex {
                position: position.into(),
                normal: normal.into(),
                uv: uv.into(),
                ..Default::default()
            });
        }
    }
    for row in 0..rows {
        for quad in 0..columns {
            // In a pinched row both corners of the quad are the column's single vertex.
            let at = |column: u32, row: u32| {
                row_start[row as usize] + if is_pinched(row) { quad } else { column }
            };
            let [a, b, c, d] = [
                at(quad, row),
                at(quad + 1, row),
                at(quad + 1, row + 1),
                at(quad, row + 1),
            ];
            if !is_pinched(row) {
                mesh.indices.extend([a, b, c]);
            }
            if !is_pinched(row + 1) {
                mesh.indices.extend([a, c, d]);
            }
        }
    }
    mesh
}

/// The plane's mapping in the frame `(tangent, normal.cross(tangent), normal)` around `centre`:
/// a 2 x 2 square of `n x n` quads with u 0..1 along the tangent and v 1..0 along
/// `normal.cross(tangent)`, so v runs down the image as the square is seen from outside.
fn square(n: u32, centre: Vec3, tangent: Vec3, normal: Vec3) -> Mesh {
    let bitangent = normal.cross(tangent);
    // -1..1 from the integer lattice index as (2 i - n) / n, which is odd-symmetric in i, so that an
    // edge the cube's faces share (walked in opposite directions) gets bit-identical points: watertight.
    let signed = |s: f32| (2.0 * (s * n as f32).round() - n as f32) / n as f32;
    surface(n, n, [false; 2], |s, t| {
        let position = centre + signed(s) * tangent + signed(t) * bitangent;
        (position, normal, Vec2::new(s, 1.0 - t))
    })
}

/// A unit disk at height `y` facing `facing` (+1 up, -1 down), `segments` round and `rings` from the
/// centre out, with the plane's UVs when facing up and the plane turned over about X when facing
/// down (as the cube's bottom face: v = 0 along +Z). Both run round the Y axis the same way as the cylinder's side, so a cap's rim is bit-identical
/// to the side's edge.
fn disk(segments: u32, rings: u32, y: f32, facing: f32) -> Mesh {
    let mut mesh = surface(segments, rings, [true, false], |s, r| {
        let (sin, cos) = turn(s);
        let (x, z) = (r * cos, r * sin);
        let uv = Vec2::new((x + 1.0) / 2.0, (1.0 + facing * z) / 2.0);
        (Vec3::new(x, y, z), Vec3::new(0.0, facing, 0.0), uv)
    });
    if facing < 0.0 {
        // The lattice is counter-clockwise seen from +Y.
        for tri in mesh.indices.chunks_exact_mut(3) {
            tri.swap(1, 2);
        }
    }
    mesh
}

fn cube(n: u32) -> Mesh {
    // (outward normal, tangent): the top is the plane itself, the bottom the plane turned over about
    // X; the four sides have v running down (-Y) and tangents that run round the Y axis, to the
    // viewer's right on each, so that integer tilings wrap seamlessly.
    const FACES: [(Vec3, Vec3); 6] = [
        (Vec3::Y, Vec3::X),
        (Vec3::NEG_Y, Vec3::X),
        (Vec3::X, Vec3::NEG_Z),
        (Vec3::Z, Vec3::X),
        (Vec3::NEG_X, Vec3::Z),
        (Vec3::NEG_Z, Vec3::NEG_X),
    ];
    FACES
        .iter()
        .fold(Mesh::default(), |mesh, &(normal, tangent)| {
            append(mesh, square(n, normal, tangent, normal))
        })
}

/// `segments` round, half as many rings from the north pole (v = 0) to the south pole; u runs
/// eastward (to the right seen from outside), two repeats round, so that a square image's texels
/// are square on the equator.
fn sphere(segments: u32) -> Mesh {
    surface(segments, (segments / 2).max(2), [true; 2], |s, t| {
        let (sin_phi, cos_phi) = turn(s);
        // Measured from the nearer pole, so both poles lie exactly on the axis (sin(PI) isn't 0 in f32).
        let (sin_theta, cos_theta) = if t > 0.5 {
            let (sin, cos) = (PI * (1.0 - t)).sin_cos();
            (sin, -cos)
        } else {
            (PI * t).sin_cos()
        };
        let normal = Vec3::new(sin_theta * cos_phi, cos_theta, sin_theta * sin_phi);
        (normal, normal, Vec2::new(2.0 * (1.0 - s), t))
    })
}

/// Side of `segments` round and about `segments / pi` rows (square quads), plus two disk caps.
fn cylinder(segments: u32) -> Mesh {
    let rows = ((segments as f32 / PI).round() as u32).max(1);
    let side = surface(segments, rows, [false; 2], |s, t| {
        let (sin, cos) = turn(s);
        let normal = Vec3::new(cos, 0.0, sin);
        (
            normal + Vec3::Y * (1.0 - 2.0 * t),
            normal,
            Vec2::new(3.0 * (1.0 - s), t),
        )
    });
    let rings = (segments / 4).max(1);
    let top = disk(segments, rings, 1.0, 1.0);
    let bottom = disk(segments, rings, -1.0, -1.0);
    append(append(side, top), bottom)
}

/// `segments` (at least 6) round the Y axis, half as many round the tube; u runs to the right seen
/// from outside, and v once round the tube from the inner equator up over the top, so that the
/// middle of the image lies on the outer equator and reads upright there.
fn torus(segments: u32) -> Mesh {
    surface(segments, segments / 2, [false; 2], |s, t| {
        let (sin_phi, cos_phi) = turn(s);
        let (sin_psi, cos_psi) = turn(t + 0.5);
        let normal = Vec3::new(cos_psi * cos_phi, -sin_psi, cos_psi * sin_phi);
        let tube_centre = TORUS_MAJOR_RADIUS * Vec3::new(cos_phi, 0.0, sin_phi);
        let position = tube_centre + TORUS_MINOR_RADIUS * normal;
        (position, normal, Vec2::new(3.0 * (1.0 - s), t))
    })
}

/// 20 flat faces, each split into `n * n` coplanar triangles (so vertex displacement has something to
/// move) that share the face's vertices and normal but nothing with other faces. Each face shows an
/// equilateral triangle of the image, its apex at the top middle of the image on the face's highest
/// corner, the right way round seen from outside.
fn icosahedron(n: u32) -> Mesh {
    const G: f32 = 1.618_034; // golden ratio: the corners are the cyclic permutations of (0, +-1, +-G)
    const CORNERS: [[f32; 3]; 12] = [
        [-1.0, G, 0.0],
        [1.0, G, 0.0],
        [-1.0, -G, 0.0],
        [1.0, -G, 0.0],
        [0.0, -1.0, G],
        [0.0, 1.0, G],
        [0.0, -1.0, -G],
        [0.0, 1.0, -G],
        [G, 0.0, -1.0],
        [G, 0.0, 1.0],
        [-G, 0.0, -1.0],
        [-G, 0.0, 1.0],
    ];
    // Counter-clockwise from outside.
    const FACES: [[usize; 3]; 20] = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    // Base left, base right, apex: counter-clockwise as the image is seen (v down), as the corners
    // are from outside, which is what makes the image read the right way round (w = -1).
    let uvs = [
        Vec2::new(0.0, 3f32.sqrt() / 2.0),
        Vec2::new(1.0, 3f32.sqrt() / 2.0),
        Vec2::new(0.5, 0.0),
    ];
    let mut mesh = Mesh::default();
    for face in FACES {
        let [p0, p1, p2] = apex_last(face.map(|i| Vec3::from(CORNERS[i]).normalize()));
        let normal = (p1 - p0).cross(p2 - p0).normalize();
        let base = mesh.vertices.len() as u32;
        // Triangular lattice of barycentric weights ((n - i - j), i, j) / n, stored row by row (j),
        // row j holding n + 1 - j points. Weights from integers make a shared edge's points
        // bit-identical from both faces (one weight is exactly 0 and the other two sum commutatively).
        let index = |i: u32, j: u32| base + j * (2 * n + 3 - j) / 2 + i;
        for j in 0..=n {
            for i in 0..=n - j {
                let [w0, w1, w2] = [n - i - j, i, j].map(|w| w as f32 / n as f32);
                mesh.vertices.push(Vertex {
                    position: (w0 * p0 + w1 * p1 + w2 * p2).into(),
                    normal: normal.into(),
                    uv: (w0 * uvs[0] + w1 * uvs[1] + w2 * uvs[2]).into(),
                    ..Default::default()
                });
            }
        }
        for j in 0..n {
            for i in 0..n - j {
                mesh.indices
                    .extend([index(i, j), index(i + 1, j), index(i, j + 1)]);
                if i + j + 1 < n {
                    let far = index(i + 1, j + 1);
                    mesh.indices.extend([index(i + 1, j), far, index(i, j + 1)]);
                }
            }
        }
    }
    mesh
}

/// A triangle's corners turned (keeping their order round it) so that the highest (+Y) comes last.
fn apex_last(corners: [Vec3; 3]) -> [Vec3; 3] {
    let top = (1..3).fold(0, |best, k| {
        if corners[k].y > corners[best].y {
            k
        } else {
            best
        }
    });
    [corners[(top + 1) % 3], corners[(top + 2) % 3], corners[top]]
}

/// `sin_cos` of a fraction `s` of a full turn, with `s = 1` giving exactly the values of `s = 0`, so
/// that the seam vertices of the closed shapes are bit-identical and the mesh stays watertight.
fn turn(s: f32) -> (f32, f32) {
    (TAU * s.fract()).sin_cos()
}

/// `a` followed by `b`, with `b`'s indices moved past `a`'s vertices.
fn append(mut a: Mesh, b: Mesh) -> Mesh {
    let base = a.vertices.len() as u32;
    a.vertices.extend(b.vertices);
    a.indices.extend(b.indices.iter().map(|i| i + base));
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::shape::plane_uv;

    fn desc(shape: Shape, tiling: f32, subdivisions: u32) -> ShapeDesc {
        ShapeDesc {
            shape,
            tiling,
            subdivisions,
        }
    }

    fn tangent(v: &Vertex) -> Vec3 {
        Vec3::from_slice(&v.tangent[..3])
    }

    fn bitangent(v: &Vertex) -> Vec3 {
        v.tangent[3] * Vec3::from(v.normal).cross(tangent(v))
    }

    /// Every per-vertex and per-triangle property the renderer relies on; see the module doc.
    fn check(mesh: &Mesh, what: &str) {
        assert!(
            !mesh.indices.is_empty() && mesh.indices.len().is_multiple_of(3),
            "{what}"
        );
        let mut used = vec![false; mesh.vertices.len()];
        for &i in &mesh.indices {
            assert!((i as usize) < mesh.vertices.len(), "{what}: index {i}");
            used[i as usize] = true;
        }
        assert!(used.iter().all(|&u| u), "{what}: unreferenced vertex");
        for v in &mesh.vertices {
            let all = v
                .position
                .iter()
                .chain(&v.normal)
                .chain(&v.uv)
                .chain(&v.tangent);
            assert!(
                all.chain([&v.uv_length]).all(|x| x.is_finite()),
                "{what}: {v:?}"
            );
            let n = Vec3::from(v.normal);
            assert!((n.length() - 1.0).abs() < 1e-5, "{what}: normal {v:?}");
            assert!(
                (tangent(v).length() - 1.0).abs() < 1e-5,
                "{what}: tangent {v:?}"
            );
            assert!(
                n.dot(tangent(v)).abs() < 1e-4,
                "{what}: not orthogonal {v:?}"
            );
            // Built-in shapes all show their image the right way round: T x B = -N (module doc).
            assert_eq!(v.tangent[3], -1.0, "{what}: handedness {v:?}");
            assert!(v.uv_length > 0.0, "{what}: {v:?}");
        }
        for tri in mesh.indices.chunks_exact(3) {
            let vs = [0, 1, 2].map(|k| mesh.vertices[tri[k] as usize]);
            let p = vs.map(|v| Vec3::from(v.position));
            let face = (p[1] - p[0]).cross(p[2] - p[0]);
            assert!(face.length() > 1e-9, "{what}: degenerate triangle {tri:?}");
            for v in &vs {
                assert!(
                    face.dot(Vec3::from(v.normal)) > 0.0,
                    "{what}: winding {tri:?}"
                );
            }
            let uv = vs.map(|v| Vec2::from(v.uv));
            let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
            let det = d1.perp_dot(d2);
            assert!(det.abs() > 1e-9, "{what}: degenerate uvs {tri:?}");
            let dpdu = ((p[1] - p[0]) * d2.y - (p[2] - p[0]) * d1.y) / det;
            let dpdv = ((p[2] - p[0]) * d1.x - (p[1] - p[0]) * d2.x) / det;
            for v in &vs {
                let n = Vec3::from(v.normal);
                let flat = |d: Vec3| d - n * n.dot(d);
                assert!(
                    flat(dpdu).dot(tangent(v)) > 0.0,
                    "{what}: T vs dP/du {tri:?}"
                );
                assert!(
                    flat(dpdv).dot(bitangent(v)) > 0.0,
                    "{what}: B vs dP/dv {tri:?}"
                );
            }
        }
    }

    #[test]
    fn every_shape_satisfies_the_conventions() {
        for shape in Shape::ALL {
            for tiling in [1.0, 2.5] {
                // 0: the defaults; 1 to 5: the clamps and pinched ends at their smallest.
                for subdivisions in [0, 1, 2, 3, 4, 5, 17] {
                    let mesh = build(&desc(shape, tiling, subdivisions));
                    let what = format!("{} k={tiling} n={subdivisions}", shape.name());
                    check(&mesh, &what);
                }
            }
        }
    }

    #[test]
    fn plane_is_the_reference_mapping() {
        for k in [1.0, 3.0] {
            let mesh = build(&desc(Shape::Plane, k, 0));
            assert_eq!((mesh.vertices.len(), mesh.triangle_count()), (4, 2));
            let mut corners: Vec<_> = mesh.vertices.iter().map(|v| v.position).collect();
            corners.sort_by(|a, b| a.partial_cmp(b).unwrap());
            let expected = [
                [-1.0, 0.0, -1.0],
                [-1.0, 0.0, 1.0],
                [1.0, 0.0, -1.0],
                [1.0, 0.0, 1.0],
            ];
            assert_eq!(corners, expected);
            for v in &mesh.vertices {
                let [x, _, z] = v.position;
                let expected = plane_uv(x as f64, z as f64).map(|c| k * c as f32);
                assert_eq!(v.uv, expected);
                assert_eq!(v.normal, [0.0, 1.0, 0.0]);
                assert!(Vec3::from_slice(&v.tangent[..3]).abs_diff_eq(Vec3::X, 1e-6));
                assert_eq!(v.tangent[3], -1.0);
                assert!(bitangent(v).abs_diff_eq(Vec3::Z, 1e-6));
                assert!((v.uv_length - 2.0 / k).abs() < 1e-6, "{v:?}");
            }
        }
    }

    #[test]
    fn grid_and_disk_share_the_plane_mapping() {
        let k = 3.0;
        let grid = build(&desc(Shape::Grid, k, 4));
        assert_eq!((grid.vertices.len(), grid.triangle_count()), (25, 32));
        let default_grid = build(&desc(Shape::Grid, 1.0, 0));
        assert_eq!(default_grid.vertices.len(), 129 * 129);
        let disk = build(&desc(Shape::Disk, k, 0));
        for v in grid.vertices.iter().chain(&disk.vertices) {
            let [x, y, z] = v.position;
            assert!(y == 0.0 && x.abs() <= 1.0 && z.abs() <= 1.0, "{v:?}");
            let expected = Vec2::from(plane_uv(x as f64, z as f64).map(|c| k * c as f32));
            assert!(Vec2::from(v.uv).abs_diff_eq(expected, 1e-5), "{v:?}");
            // 1e-4: rounding in the disk's small central triangles.
            assert!(tangent(v).abs_diff_eq(Vec3::X, 1e-4), "{v:?}");
            assert!((v.uv_length - 2.0 / k).abs() < 1e-4, "{v:?}");
        }
        let rim = disk
            .vertices
            .iter()
            .map(|v| Vec3::from(v.position).length());
        assert!((rim.fold(0.0, f32::max) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn shapes_have_the_documented_dimensions() {
        let sphere = build(&desc(Shape::Sphere, 1.0, 0));
        assert!(sphere
            .vertices
            .iter()
            .all(|v| (Vec3::from(v.position).length() - 1.0).abs() < 1e-6));
        let cube = build(&desc(Shape::Cube, 1.0, 3));
        let on_cube = |p: Vec3| (p.abs().max_element() - 1.0).abs() < 1e-6;
        assert!(cube
            .vertices
            .iter()
            .all(|v| on_cube(Vec3::from(v.position))));
        for v in &build(&desc(Shape::Torus, 1.0, 0)).vertices {
            let p = Vec3::from(v.position);
            let ring = TORUS_MAJOR_RADIUS * Vec3::new(p.x, 0.0, p.z).normalize();
            assert!(
                ((p - ring).length() - TORUS_MINOR_RADIUS).abs() < 1e-6,
                "{v:?}"
            );
        }
        for v in &build(&desc(Shape::Cylinder, 1.0, 0)).vertices {
            let p = Vec3::from(v.position);
            let radius = Vec2::new(p.x, p.z).length();
            let side = v.normal[1] == 0.0;
            assert!(p.y.abs() <= 1.0 && radius <= 1.0 + 1e-6, "{v:?}");
            assert!(!side || (radius - 1.0).abs() < 1e-6, "{v:?}");
            assert!(side || p.y.abs() == 1.0, "{v:?}");
        }
        let ico = build(&desc(Shape::Icosahedron, 1.0, 0));
        assert_eq!((ico.vertices.len(), ico.triangle_count()), (60, 20));
    }

    #[test]
    fn closed_shapes_enclose_their_volume() {
        // Sum of signed tetrahedra to the origin: positive only if every triangle faces outward.
        let volume = |mesh: &Mesh| -> f32 {
            let p = |i: u32| Vec3::from(mesh.vertices[i as usize].position);
            let tets = mesh.indices.chunks_exact(3);
            tets.map(|t| p(t[0]).dot(p(t[1]).cross(p(t[2]))) / 6.0)
                .sum()
        };
        let edge = 4.0 / (10.0 + 2.0 * 5f32.sqrt()).sqrt();
        let torus = 2.0 * PI * PI * TORUS_MAJOR_RADIUS * TORUS_MINOR_RADIUS.powi(2);
        let icosahedron = 5.0 / 12.0 * (3.0 + 5f32.sqrt()) * edge.powi(3);
        // (shape, exact volume, tolerance at the default and at 16 subdivisions); flat shapes are exact.
        let cases: [(Shape, f32, f32, f32); 5] = [
            (Shape::Cube, 8.0, 1e-5, 1e-4),
            (Shape::Sphere, 4.0 / 3.0 * PI, 1e-2, 0.2),
            (Shape::Cylinder, 2.0 * PI, 1e-2, 0.2),
            (Shape::Torus, torus, 1e-2, 0.2),
            (Shape::Icosahedron, icosahedron, 1e-4, 1e-4),
        ];
        for (shape, expected, default, coarse) in cases {
            for (subdivisions, tolerance) in [(0, default), (16, coarse)] {
                let v = volume(&build(&desc(shape, 1.0, subdivisions)));
                let error = (v - expected).abs() / expected;
                let name = shape.name();
                assert!(error < tolerance, "{name}: volume {v}, expected {expected}");
            }
        }
    }

    #[test]
    fn closed_shapes_are_watertight() {
        // Every directed edge a -> b must be matched by a triangle with b -> a, comparing positions
        // bit for bit (+0 and -0 merged): no cracks, no T-junctions, consistent winding.
        let key = |p: [f32; 3]| p.map(|x| (x + 0.0).to_bits());
        for shape in [
            Shape::Cube,
            Shape::Sphere,
            Shape::Icosahedron,
            Shape::Cylinder,
            Shape::Torus,
        ] {
            for subdivisions in [0, 3, 7] {
                let mesh = build(&desc(shape, 1.0, subdivisions));
                let mut edges = std::collections::HashMap::new();
                for tri in mesh.indices.chunks_exact(3) {
                    for k in 0..3 {
                        let a = key(mesh.vertices[tri[k] as usize].position);
                        let b = key(mesh.vertices[tri[(k + 1) % 3] as usize].position);
                        *edges.entry((a, b)).or_insert(0i32) += 1;
                    }
                }
                for (&(a, b), &count) in &edges {
                    let back = edges.get(&(b, a)).copied().unwrap_or(0);
                    assert_eq!(count, back, "{} n={subdivisions}: open edge", shape.name());
                }
            }
        }
    }

    #[test]
    fn uv_length_follows_the_surface_scale() {
        // Nearly square texels where the documented repeat counts aim for them.
        let k = 2.0;
        let near = |a: f32, b: f32| (a - b).abs() < 0.01 * b;
        for v in &build(&desc(Shape::Sphere, k, 0)).vertices {
            if v.position[1].abs() < 0.05 {
                assert!(near(v.uv_length, TAU / (2.0 * k)), "{v:?}");
            }
        }
        for v in &build(&desc(Shape::Cylinder, k, 0)).vertices {
            if v.normal[1] == 0.0 {
                assert!(near(v.uv_length, TAU / (3.0 * k)), "{v:?}");
            }
        }
        let outer = TORUS_MAJOR_RADIUS + TORUS_MINOR_RADIUS;
        for v in &build(&desc(Shape::Torus, k, 0)).vertices {
            if (Vec2::new(v.position[0], v.position[2]).length() - outer).abs() < 1e-6 {
                assert!(near(v.uv_length, TAU * outer / (3.0 * k)), "{v:?}");
            }
        }
    }

    #[test]
    fn names_round_trip() {
        for shape in Shape::ALL {
            assert_eq!(Shape::from_name(shape.name()), Some(shape));
        }
        assert_eq!(Shape::from_name("Sphere"), None);
        assert_eq!(Shape::from_name(""), None);
        let mut names: Vec<_> = Shape::ALL.iter().map(|s| s.name()).collect();
        names.dedup();
        assert_eq!(names.len(), 8);
    }

    #[test]
    fn degenerate_tiling_gives_fallback_frames_not_nan() {
        // k = 0 collapses every UV, k = NaN poisons them; the frames must still be finite.
        for shape in Shape::ALL {
            for tiling in [0.0, -1.0, f32::NAN] {
                for v in &build(&desc(shape, tiling, 3)).vertices {
                    let frame = v.normal.iter().chain(&v.tangent).chain([&v.uv_length]);
                    assert!(
                        frame.clone().all(|x| x.is_finite()),
                        "{} k={tiling}",
                        shape.name()
                    );
                }
            }
        }
    }

    #[test]
    fn subdivisions_default_and_clamp() {
        assert_eq!(subdivisions(&desc(Shape::Grid, 1.0, 0)), 128);
        assert_eq!(subdivisions(&desc(Shape::Sphere, 1.0, 0)), 64);
        assert_eq!(subdivisions(&desc(Shape::Cube, 1.0, 7)), 7);
        let huge = desc(Shape::Grid, 1.0, u32::MAX);
        assert_eq!(subdivisions(&huge), MAX_SUBDIVISIONS);
        assert_eq!(ShapeDesc::default(), desc(Shape::Plane, 1.0, 0));
    }
}
