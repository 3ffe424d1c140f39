//! The exact texture coordinate of every pixel: each pixel's camera ray (docs/architecture.md,
//! section 5) meets the plane model's polygon, and from there the exact oracle intersects the
//! bilinear height field. Multithreaded over rows; f64 throughout.

use crate::bench::truth::oracle::{self, HeightField};
use crate::formats::block::compress::uncompressed_bytes;
use crate::formats::image::MapKind;
use crate::model::camera::Camera;
use crate::model::material_params::TextureCompression;
use crate::model::shape::{plane_tangent_space, plane_uv, Shape};
use crate::model::texture::{TexelFormat, TextureData};
use crate::model::Model;
use crate::surface::texgen::TextureSet;
use glam::DVec3;

/// What the oracle needs to know about the measured surface.
pub struct PlaneSurface<'a> {
    pub model: &'a Model,
    pub heights: &'a HeightField,
    /// Depth of the field in texture-coordinate units.
    pub height_scale: f64,
    /// Discard hits outside the model's uv range (the material's `edge_discard`).
    pub edge_discard: bool,
}

impl PlaneSurface<'_> {
    /// Checks that the model is one the oracle can measure: a plane or grid, uniformly scaled.
    pub fn check(model: &Model) -> Result<(), String> {
        let Some(shape) = model.shape() else {
            return Err(
                "the error of an OBJ model cannot be measured: the oracle knows the plane and grid shapes"
                    .into(),
            );
        };
        if !matches!(shape.shape, Shape::Plane | Shape::Grid) {
            return Err(format!(
                "the error of a {} cannot be measured: the oracle knows the plane and grid shapes",
                shape.shape.name()
            ));
        }
        let s = model.scale;
        if (s.x - s.y).abs() > 1e-6 * s.x.abs() || (s.x - s.z).abs() > 1e-6 * s.x.abs() {
            return Err("the measured plane must be scaled uniformly".into());
        }
        Ok(())
    }
}

/// Exact uv per pixel of a `width` x `height` image, row 0 at the top; `None` where the ray misses.
pub fn exact_uvs(
    camera: &Camera,
    surface: &PlaneSurface<'_>,
    width: u32,
    height: u32,
) -> Vec<Option<[f64; 2]>> {
    exact_uvs_from(camera, surface, width, height, None)
}

/// As [`exact_uvs`], but where `starts` is given each pixel's ray enters the field at
/// `starts[pixel]` (e.g. the rasterizer's interpolated texture coordinate, as texture mapping
/// measures it) instead of where the exact ray meets the polygon; `None` where that start is not
/// finite or the exact ray misses. The exact search from the renderer's own start separates what a
/// search loses from what its start point already lost (docs/techniques.md, "Precision at large
/// tilings").
pub fn exact_uvs_from(
    camera: &Camera,
    surface: &PlaneSurface<'_>,
    width: u32,
    height: u32,
    starts: Option<&[[f32; 2]]>,
) -> Vec<Option<[f64; 2]>> {
    if let Some(s) = starts {
        assert_eq!(s.len(), (width * height) as usize, "one start per pixel");
    }
    let to_object = surface.model.transform().as_dmat4().inverse();
    let eye = to_object.transform_point3(camera.eye.as_dvec3());
    let k = surface.model.shape().map_or(1.0, |s| s.tiling) as f64;
    let bounds = surface.edge_discard.then_some([0.0, 0.0, k, k]);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let rows_per_chunk = (height as usize).div_ceil(threads).max(1);
    let mut result = vec![None; (width * height) as usize];
    std::thread::scope(|scope| {
        for (chunk_index, chunk) in result
            .chunks_mut(rows_per_chunk * width as usize)
            .enumerate()
        {
            let first_row = chunk_index * rows_per_chunk;
            scope.spawn(move || {
                for (i, out) in chunk.iter_mut().enumerate() {
                    let x = (i % width as usize) as u32;
                    let y = (first_row + i / width as usize) as u32;
                    let dir = to_object.transform_vector3(camera.pixel_ray(x, y, width, height));
                    let start = starts.map(|s| s[first_row * width as usize + i]);
                    *out = pixel(surface, eye, dir, k, bounds, start);
                }
            });
        }
    });
    result
}

fn pixel(
    surface: &PlaneSurface<'_>,
    eye: DVec3,
    dir: DVec3,
    k: f64,
    bounds: Option<[f64; 4]>,
    start: Option<[f32; 2]>,
) -> Option<[f64; 2]> {
    // The polygon is y = 0 in object space, |x|, |z| <= 1, seen from above (its back is culled).
    if dir.y >= 0.0 || eye.y <= 0.0 {
        return None;
    }
    let t = -eye.y / dir.y;
    let p = eye + dir * t;
    if p.x.abs() > 1.0 || p.z.abs() > 1.0 {
        return None;
    }
    let uv0 = match start {
        None => plane_uv(p.x, p.z).map(|c| k * c),
        Some(s) if s[0].is_finite() && s[1].is_finite() => [s[0] as f64, s[1] as f64],
        Some(_) => return None,
    };
    // V points to the eye.
    let view_ts = plane_tangent_space((-dir).normalize().to_array());
    oracle::intersect(surface.heights, surface.height_scale, uv0, view_ts, bounds).map(|h| h.uv)
}

/// The measured plane of a scene, with its height field loaded: what `exact_uvs` needs, owned.
pub struct MeasuredPlane {
    pub model: Model,
    pub field: HeightField,
    /// The height map's size, the unit of the texel error.
    pub texture_size: [u32; 2],
    pub texture_label: String,
    pub height_scale: f64,
    pub edge_discard: bool,
    /// The GPU memory the material's maps take as it draws them (`texture_compression`).
    pub texture_bytes: u64,
}

impl MeasuredPlane {
    /// The scene's one plane model and its material's height field. `max_size` is the device's
    /// largest image side.
    pub fn of_scene(scene: &crate::model::Scene, max_size: u32) -> Result<Self, String> {
        if scene.models.len() != 1 {
            return Err(format!(
                "{}: error measurement needs a scene of one plane model; it has {}",
                scene.source,
                scene.models.len()
            ));
        }
        let model = scene.models[0].clone();
        PlaneSurface::check(&model)?;
        let material = &scene.materials[model.material];
        let compressed = material.params.texture_compression == TextureCompression::Bc;
        let set = crate::formats::texture_set::load_as(&material.textures, compressed, max_size)?;
        let heights = set
            .height
            .heights()
            .ok_or("the texture set's height map is neither 16-bit nor BC4")?;
        Ok(MeasuredPlane {
            field: HeightField::new(
                set.height.width as usize,
                set.height.height as usize,
                heights,
            ),
            texture_size: [set.height.width, set.height.height],
            texture_label: set.height.label.clone(),
            height_scale: material.params.height_scale as f64,
            edge_discard: material.params.edge_discard,
            texture_bytes: set_bytes(&set),
            model,
        })
    }

    /// The measured plane of `scene` drawn uncompressed, for a scene whose material is drawn
    /// block-compressed (what compression adds is measured against it); `None` otherwise.
    pub fn uncompressed_of(
        scene: &crate::model::Scene,
        max_size: u32,
    ) -> Result<Option<Self>, String> {
        let Some(material) = scene.materials.first() else {
            return Ok(None);
        };
        if material.params.texture_compression != TextureCompression::Bc {
            return Ok(None);
        }
        let mut plain = scene.clone();
        for m in &mut plain.materials {
            m.params.texture_compression = TextureCompression::None;
        }
        Self::of_scene(&plain, max_size).map(Some)
    }

    fn surface(&self) -> PlaneSurface<'_> {
        PlaneSurface {
            model: &self.model,
            heights: &self.field,
            height_scale: self.height_scale,
            edge_discard: self.edge_discard,
        }
    }

    /// Exact uv per pixel for `camera`.
    pub fn exact(&self, camera: &Camera, width: u32, height: u32) -> Vec<Option<[f64; 2]>> {
        exact_uvs(camera, &self.surface(), width, height)
    }

    /// Exact uv per pixel for `camera` from the given start of each ray ([`exact_uvs_from`]).
    pub fn exact_from(
        &self,
        camera: &Camera,
        width: u32,
        height: u32,
        starts: &[[f32; 2]],
    ) -> Vec<Option<[f64; 2]>> {
        exact_uvs_from(camera, &self.surface(), width, height, Some(starts))
    }
}

/// The GPU memory of a set's maps as drawn: a block-compressed map's blocks, an uncompressed one's
/// upload (`uncompressed_bytes`).
fn set_bytes(set: &TextureSet) -> u64 {
    let bytes = |map: &TextureData, kind| match map.format {
        TexelFormat::Block { .. } => map.byte_len() as u64,
        _ => uncompressed_bytes(kind, map.width, map.height),
    };
    let grey = set.specular.iter().chain(&set.ao);
    bytes(&set.colour, MapKind::Colour)
        + bytes(&set.normal, MapKind::Normal)
        + bytes(&set.height, MapKind::Height)
        + grey.map(|m| bytes(m, MapKind::Linear)).sum::<u64>()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::shape::ShapeDesc;
    use glam::Vec3;

    fn plane(tiling: f32) -> Model {
        Model::new(ShapeDesc {
            shape: Shape::Plane,
            tiling,
            subdivisions: 0,
        })
    }

    #[test]
    fn straight_down_hits_below_each_pixel_centre() {
        let model = plane(2.0);
        let heights = HeightField::from_fn(4, 4, |_, _| 0.5);
        let surface = PlaneSurface {
            model: &model,
            heights: &heights,
            height_scale: 0.1,
            edge_discard: false,
        };
        let mut camera = Camera {
            eye: Vec3::new(0.0, 1.5, 0.0),
            target: Vec3::ZERO,
            ..Camera::default()
        };
        let uvs = exact_uvs(&camera, &surface, 33, 33);
        // The centre pixel looks straight down at (0, 0, 0): uv (1, 1) with tiling 2, whatever the depth.
        let centre = uvs[16 * 33 + 16].unwrap();
        assert!((centre[0] - 1.0).abs() < 1e-9 && (centre[1] - 1.0).abs() < 1e-9);
        // With -Z as up (looking down +Y's opposite), the top row sees -Z: v = k (z + 1) / 2 < 1.
        let top = uvs[16].unwrap();
        assert!(top[1] < 1.0, "{top:?}");
        assert!(uvs[0].is_some());
        // From 3 units up, fov 60 sees 1.73 units each side: the corners look past the plane.
        camera.eye.y = 3.0;
        let uvs = exact_uvs(&camera, &surface, 33, 33);
        assert!(uvs[0].is_none() && uvs[16 * 33 + 16].is_some());
    }

    #[test]
    fn oblique_rays_travel_away_from_the_eye() {
        let model = plane(1.0);
        let heights = HeightField::from_fn(8, 8, |_, _| 0.0);
        let surface = PlaneSurface {
            model: &model,
            heights: &heights,
            height_scale: 0.1,
            edge_discard: false,
        };
        let camera = Camera {
            eye: Vec3::new(0.0, 1.0, 1.0),
            target: Vec3::ZERO,
            ..Camera::default()
        };
        let uvs = exact_uvs(&camera, &surface, 9, 9);
        // The centre ray comes from +Z at 45 degrees and sinks 0.1 uv: it moves 0.1 toward -Z, -v.
        let c = uvs[4 * 9 + 4].unwrap();
        assert!((c[0] - 0.5).abs() < 1e-9);
        assert!((c[1] - 0.4).abs() < 1e-6, "{c:?}");
    }

    #[test]
    fn a_given_start_replaces_where_the_ray_meets_the_polygon() {
        let model = plane(3.0);
        let heights = HeightField::from_fn(8, 8, |x, y| ((x * 3 + y * 5) % 7) as f32 / 7.0);
        let camera = Camera {
            eye: Vec3::new(0.2, 1.0, 1.2),
            target: Vec3::ZERO,
            ..Camera::default()
        };
        let flat = PlaneSurface {
            model: &model,
            heights: &heights,
            height_scale: 0.0,
            edge_discard: false,
        };
        let deep = PlaneSurface {
            height_scale: 0.2,
            ..flat
        };
        // At height 0 the exact uv is the polygon's: as starts, they give the exact search back.
        let starts: Vec<[f32; 2]> = exact_uvs(&camera, &flat, 9, 9)
            .iter()
            .map(|e| e.map_or([f32::NAN; 2], |e| [e[0] as f32, e[1] as f32]))
            .collect();
        let from = exact_uvs_from(&camera, &deep, 9, 9, Some(&starts));
        let exact = exact_uvs(&camera, &deep, 9, 9);
        assert!(exact.iter().any(Option::is_some));
        for (a, b) in from.iter().zip(&exact) {
            match (a, b) {
                (Some(a), Some(b)) => assert!((a[0] - b[0]).abs() + (a[1] - b[1]).abs() < 1e-5),
                (a, b) => assert_eq!(a.is_some(), b.is_some()),
            }
        }
    }
}
