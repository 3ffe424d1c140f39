//! The maps of a plane run at the level its views resolve. The GPU samples colour and normal maps
//! at the mip level of each pixel's footprint, never finer, so a map far larger than the pixels it
//! is drawn on costs every renderer of the run its decode, upload and precomputations for texels
//! no pixel reads. Before anything else, a plane run reduces each map of its set that the views
//! need at most an eighth of ([`MIN_FACTOR`]) to the coarsest power-of-two level that keeps at
//! least [`MIN_TEXELS_PER_PIXEL`] texels across the smallest axis of every pixel's footprint in
//! every view (`surface::reduce`: box means, colour in linear light), writes those maps into
//! `OUT/maps/SET/` and measures them: the surface drawn, the oracle's field and the texel unit of
//! the errors are those of the reduced height map, and the report says what was reduced.
//! `bench --full-maps` measures the maps as they are.

use crate::formats::texture_set::{keys, load_keys, TextureKey};
use crate::model::camera::Camera;
use crate::model::maps::{MapNeeds, MapRole};
use crate::model::material::{HeightKind, TextureFiles, TextureSource};
use crate::model::shape::plane_uv;
use crate::model::texture::{TexelFormat, TextureData};
use crate::model::Scene;
use crate::surface::reduce::reduced;
use glam::{DMat4, DVec2, DVec3};
use std::path::{Path, PathBuf};

/// The fewest texels a reduced map keeps across the smallest axis of any pixel's footprint: two,
/// so that where a view magnifies most the height map read at level 0 still has detail finer than
/// a pixel.
pub const MIN_TEXELS_PER_PIXEL: f64 = 2.0;

/// The smallest reduction made: a map the views need more than an eighth of (along either axis)
/// is measured as it is. Below that the run's work on the map is within 64 times what the views
/// need and the saving small (a 1K set at `bench --quick`), while the surface measured would no
/// longer be the one given.
pub const MIN_FACTOR: u32 = 8;

/// A map the run measured reduced: its role, its file, its size and the size measured.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ReducedMap {
    pub role: String,
    pub file: String,
    pub size: [u32; 2],
    pub measured: [u32; 2],
}

/// Per pixel of every camera whose neighbours to the right and below see the plane too: how far
/// the texture coordinates move for a step of one pixel right and one down.
pub fn footprints(scene: &Scene, cameras: &[Camera], width: u32, height: u32) -> Vec<[DVec2; 2]> {
    let Some(model) = scene.models.first() else {
        return Vec::new();
    };
    let k = model.shape().map_or(1.0, |s| f64::from(s.tiling));
    let to_object = model.transform().as_dmat4().inverse();
    let mut out = Vec::new();
    for camera in cameras {
        let uv = |x: u32, y: u32| polygon_uv(camera, &to_object, k, x, y, width, height);
        for y in 0..height.saturating_sub(1) {
            for x in 0..width.saturating_sub(1) {
                if let (Some(c), Some(r), Some(d)) = (uv(x, y), uv(x + 1, y), uv(x, y + 1)) {
                    out.push([r - c, d - c]);
                }
            }
        }
    }
    out
}

/// Where the ray of pixel (x, y) meets the plane model's polygon (y = 0 in object space, |x|,
/// |z| <= 1, seen from above), as texture coordinates with tiling `k`.
fn polygon_uv(
    camera: &Camera,
    to_object: &DMat4,
    k: f64,
    x: u32,
    y: u32,
    width: u32,
    height: u32,
) -> Option<DVec2> {
    let eye = to_object.transform_point3(camera.eye.as_dvec3());
    let dir: DVec3 = to_object.transform_vector3(camera.pixel_ray(x, y, width, height));
    if dir.y >= 0.0 || eye.y <= 0.0 {
        return None;
    }
    let p = eye + dir * (-eye.y / dir.y);
    (p.x.abs() <= 1.0 && p.z.abs() <= 1.0).then(|| DVec2::from(plane_uv(p.x, p.z)) * k)
}

/// The largest power of two a `size` map can be divided by and keep [`MIN_TEXELS_PER_PIXEL`]
/// texels across every footprint; 1 where that is less than [`MIN_FACTOR`], or where no pixel
/// sees the plane.
pub fn reduction(size: [u32; 2], footprints: &[[DVec2; 2]]) -> u32 {
    if footprints.is_empty() {
        return 1;
    }
    let scale = DVec2::new(f64::from(size[0]), f64::from(size[1]));
    let narrowest = footprints
        .iter()
        .map(|[right, down]| smallest_axis(*right * scale, *down * scale))
        .fold(f64::INFINITY, f64::min);
    let mut factor = 1;
    while f64::from(factor * 2) * MIN_TEXELS_PER_PIXEL <= narrowest
        && factor * 2 <= size[0].min(size[1])
    {
        factor *= 2;
    }
    if factor < MIN_FACTOR {
        1
    } else {
        factor
    }
}

/// The smaller singular value of the 2 x 2 matrix with columns `a` and `b`: the length of the
/// smallest axis of the footprint ellipse they span.
fn smallest_axis(a: DVec2, b: DVec2) -> f64 {
    let (p, q, r) = (a.length_squared(), a.dot(b), b.length_squared());
    let mean = (p + r) / 2.0;
    let spread = (((p - r) / 2.0).powi(2) + q * q).sqrt();
    (mean - spread).max(0.0).sqrt()
}

/// With `--full-maps`: what the run's maps will cost, said before it starts where the textures of
/// `renderers` renderers alive at once pass 1 GiB (each holds its own copy: the maps with their
/// mips, the height map with its max-height hierarchy).
pub fn full_size_cost(scene: &Scene, renderers: usize) -> Option<String> {
    let mut bytes = 0.0;
    let mut largest = [0, 0];
    for material in &scene.materials {
        if !matches!(material.textures, TextureSource::Files(_)) {
            continue;
        }
        for (role, key) in keys(&material.textures, &MapNeeds::ALL) {
            let Some((w, h)) = key.and_then(|k| crate::formats::image::dimensions(&key_file(&k)))
            else {
                continue;
            };
            let texels = f64::from(w) * f64::from(h);
            bytes += texels
                * match role {
                    MapRole::Colour
                    | MapRole::Normal
                    | MapRole::MetalRoughness
                    | MapRole::Emissive => 4.0 * 4.0 / 3.0,
                    MapRole::Height => 2.0 + 8.0 * 4.0 / 3.0,
                    _ => 4.0 / 3.0,
                };
            if u64::from(w) * u64::from(h) > u64::from(largest[0]) * u64::from(largest[1]) {
                largest = [w, h];
            }
        }
    }
    let total = bytes * renderers as f64;
    (total > f64::from(1u32 << 30)).then(|| {
        format!(
            "--full-maps: the maps (up to {}x{}) take about {:.0} MiB per renderer, and {renderers} \
             renderers are alive at once while timing: about {:.1} GiB",
            largest[0],
            largest[1],
            bytes / 1048576.0,
            total / f64::from(1u32 << 30)
        )
    })
}

/// `scene` with the file maps of its materials at the level the `cameras` at `width x height`
/// resolve ([`reduce_maps`] into `dir`), and what was reduced.
pub fn at_view_level(
    scene: &Scene,
    cameras: &[Camera],
    size: [u32; 2],
    dir: &Path,
    max_size: u32,
) -> Result<(Scene, Vec<ReducedMap>), String> {
    let mut scene = scene.clone();
    let footprints = footprints(&scene, cameras, size[0], size[1]);
    let reduced = reduce_maps(&mut scene, &footprints, dir, max_size)?;
    Ok((scene, reduced))
}

/// Reduces the file maps of every material of `scene` to the level `footprints` need, writes them
/// into `dir/SET/` (SET the set's folder name, so rows keep naming the set) and points the
/// materials at them. Returns what was reduced; generated sets and maps already at their level
/// are left as they are.
pub fn reduce_maps(
    scene: &mut Scene,
    footprints: &[[DVec2; 2]],
    dir: &Path,
    max_size: u32,
) -> Result<Vec<ReducedMap>, String> {
    let mut done: Vec<(TextureFiles, TextureFiles)> = Vec::new();
    let mut record = Vec::new();
    for material in &mut scene.materials {
        let TextureSource::Files(files) = &material.textures else {
            continue;
        };
        let reduced_files = match done.iter().find(|(from, _)| from == files) {
            Some((_, to)) => to.clone(),
            None => {
                let (to, maps) = reduce_files(files, footprints, dir, max_size)?;
                record.extend(maps);
                done.push((files.clone(), to.clone()));
                to
            }
        };
        material.textures = TextureSource::Files(reduced_files);
    }
    Ok(record)
}

/// A reduced map's file and size, or why it could not be made.
type Written = Result<(PathBuf, [u32; 2]), String>;

/// One set's maps reduced where their size allows, in parallel, a progress bar over them.
fn reduce_files(
    files: &TextureFiles,
    footprints: &[[DVec2; 2]],
    dir: &Path,
    max_size: u32,
) -> Result<(TextureFiles, Vec<ReducedMap>), String> {
    let source = TextureSource::Files(files.clone());
    let set = crate::formats::texture_set::source_name(&source);
    let dir = dir.join(&set);
    let mut jobs = Vec::new();
    for (role, key) in keys(&source, &MapNeeds::ALL) {
        let Some(key) = key else { continue };
        let file = key_file(&key);
        let size =
            image::image_dimensions(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        let factor = reduction([size.0, size.1], footprints);
        if factor > 1 {
            jobs.push((role, key, file, [size.0, size.1], factor));
        }
    }
    if jobs.is_empty() {
        return Ok((files.clone(), Vec::new()));
    }
    std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let message = format!("maps of {set} reduced to the level the views resolve");
    let progress = crate::progress::bar(jobs.len(), message);
    let written: Vec<Option<Written>> = std::thread::scope(|scope| {
        let handles: Vec<_> = jobs
            .iter()
            .map(|(role, key, _, _, factor)| {
                let (dir, progress) = (&dir, &progress);
                scope.spawn(move || {
                    let result = reduce_one(*role, key, *factor, dir, max_size);
                    progress.inc(1);
                    result
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().ok()).collect()
    });
    progress.finish_and_clear();
    let mut to = files.clone();
    let mut record = Vec::new();
    for ((role, _, file, size, _), result) in jobs.iter().zip(written) {
        let panicked = || Err(format!("{}: its reduction panicked", file.display()));
        let (path, measured) = result.unwrap_or_else(panicked)?;
        point_at(&mut to, *role, path);
        record.push(ReducedMap {
            role: role.name().to_string(),
            file: file.display().to_string(),
            size: *size,
            measured,
        });
    }
    Ok((to, record))
}

/// The file a map key reads its size from.
fn key_file(key: &TextureKey) -> PathBuf {
    match key {
        TextureKey::File { path, .. } | TextureKey::PackedHeight { path } => path.clone(),
        TextureKey::MaskedColour { colour, mask } => colour.clone().unwrap_or_else(|| mask.clone()),
        other => PathBuf::from(other.describe()),
    }
}

/// Decodes `key` as the renderer would, reduces it by `factor` and writes it as a PNG into `dir`.
fn reduce_one(
    role: MapRole,
    key: &TextureKey,
    factor: u32,
    dir: &Path,
    max_size: u32,
) -> Result<(PathBuf, [u32; 2]), String> {
    let map = load_keys(std::slice::from_ref(key), max_size)
        .pop()
        .unwrap_or_else(|| Err("no map".into()))?;
    let small = reduced(&map, factor)
        .ok_or_else(|| format!("{}: not a map that can be reduced", map.label))?;
    drop(map);
    let path = dir.join(format!(
        "{}-{}x{}.png",
        role.name(),
        small.width,
        small.height
    ));
    write_png(&small, &path)?;
    Ok((path, [small.width, small.height]))
}

fn write_png(map: &TextureData, path: &Path) -> Result<(), String> {
    let (w, h) = (map.width, map.height);
    let saved = match map.format {
        TexelFormat::Rgba8Srgb | TexelFormat::Rgba8Unorm => {
            image::RgbaImage::from_raw(w, h, map.data.clone()).map(|i| i.save(path))
        }
        TexelFormat::R8Unorm => {
            image::GrayImage::from_raw(w, h, map.data.clone()).map(|i| i.save(path))
        }
        TexelFormat::R16Unorm => map
            .heights_u16()
            .and_then(|t| image::ImageBuffer::<image::Luma<u16>, _>::from_raw(w, h, t))
            .map(|i| i.save(path)),
        _ => None,
    };
    match saved {
        Some(Ok(())) => Ok(()),
        Some(Err(e)) => Err(format!("cannot write {}: {e}", path.display())),
        None => Err(format!("{}: not a map that can be written", map.label)),
    }
}

/// Points `files`' map of `role` at the reduced file `path`: a reduced colour map holds its alpha
/// (a mask's included), a reduced height map is a height map whatever the original was.
fn point_at(files: &mut TextureFiles, role: MapRole, path: PathBuf) {
    match role {
        MapRole::Colour => {
            files.colour = Some(path);
            files.alpha = None;
        }
        MapRole::Normal => files.normal = Some(path),
        MapRole::Height => {
            files.height = Some(path);
            files.height_kind = HeightKind::Height;
        }
        MapRole::Specular => files.specular = Some(path),
        MapRole::Ao => files.ao = Some(path),
        MapRole::MetalRoughness => files.metal_roughness = Some(path),
        MapRole::Emissive => files.emissive = Some(path),
        MapRole::HeightBounds | MapRole::HeightMips | MapRole::PackedBounds => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::presets;

    #[test]
    fn the_footprint_axis_is_the_smaller_singular_value() {
        let axis = smallest_axis(DVec2::new(3.0, 0.0), DVec2::new(0.0, 0.5));
        assert!((axis - 0.5).abs() < 1e-12);
        let turned = smallest_axis(DVec2::new(1.0, 1.0), DVec2::new(-2.0, 2.0));
        assert!((turned - 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn a_map_is_reduced_while_every_footprint_keeps_two_texels() {
        let scene = presets::by_name("default").unwrap();
        // The plane benchmark's cameras at 0 and 70 degrees, 2 units from the centre.
        let cameras: Vec<Camera> = [0f32, 70.0]
            .map(|d| Camera {
                eye: glam::Vec3::new(0.0, 2.0 * d.to_radians().cos(), 2.0 * d.to_radians().sin()),
                ..scene.camera
            })
            .to_vec();
        let fp = footprints(&scene, &cameras, 128, 96);
        assert!(fp.len() > 128 * 96 / 2, "{}", fp.len());
        // Texels across the narrowest footprint of a `size` map divided by `f`.
        let texels = |size: [u32; 2], f: u32| {
            let scale = DVec2::new(f64::from(size[0]), f64::from(size[1])) / f64::from(f);
            fp.iter()
                .map(|[a, b]| smallest_axis(*a * scale, *b * scale))
                .fold(f64::INFINITY, f64::min)
        };
        // The factor leaves at least two texels, and halving once more would not.
        for size in [[8192, 4096], [4096, 4096], [16384, 2048]] {
            let f = reduction(size, &fp);
            assert!(f >= MIN_FACTOR && f.is_power_of_two(), "{size:?}: {f}");
            assert!(texels(size, f) >= MIN_TEXELS_PER_PIXEL, "{size:?}");
            assert!(texels(size, 2 * f) < MIN_TEXELS_PER_PIXEL, "{size:?}: {f}");
        }
        // A map the views need more than an eighth of stays as it is.
        for size in [[1024, 1024], [1024, 512], [64, 64]] {
            assert!(texels(size, MIN_FACTOR) < MIN_TEXELS_PER_PIXEL, "{size:?}");
            assert_eq!(reduction(size, &fp), 1, "{size:?}");
        }
        assert_eq!(reduction([8192, 4096], &[]), 1);
    }
}
