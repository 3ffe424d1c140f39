//! The supersampled exact reference of a camera path: the exact technique (`maxmip`, on every
//! height-mapped material) drawn at
//! k x k samples per pixel and resolved with a box filter in linear light before the tone map,
//! shaded as the technique under test is (its lights, settings and material switches), without
//! what only approximates (a distance fade, mip-aware height sampling) and without FXAA.

use crate::model::camera::Camera;
use crate::model::Scene;
use crate::permutation::Technique;
use crate::render::headless::Headless;
use crate::render::RenderError;
use crate::vk::Device;
use std::sync::Arc;

/// The scene whose supersampled pictures are `scene`'s reference.
pub fn reference_scene(scene: &Scene) -> Scene {
    let mut reference = scene.clone();
    reference.settings.fxaa = false;
    // Every height-mapped material (the others are drawn as they are, in the setting too).
    for m in reference
        .materials
        .iter_mut()
        .filter(|m| m.has_height_map())
    {
        m.technique = Technique::MaxMip;
        m.params.alpha_test &= Technique::MaxMip.supports_alpha_test();
        m.params.fade_end = 0.0;
        m.params.mip_lod = false;
    }
    reference
}

/// A reference frame: its picture (RGBA8 sRGB) and which pixels any of its samples shows a
/// surface in.
pub struct ReferenceFrame {
    pub picture: Vec<u8>,
    pub covered: Vec<bool>,
}

/// The reference's frame at each of `cameras`, at `width` x `height`, each from `k * width` x
/// `k * height` samples.
pub fn reference_frames(
    device: &Arc<Device>,
    scene: &Scene,
    cameras: &[Camera],
    (width, height): (u32, u32),
    k: u32,
) -> Result<Vec<ReferenceFrame>, RenderError> {
    let mut scene = reference_scene(scene);
    let mut renderer = Headless::new(device, &scene, k * width, k * height, false)?;
    cameras
        .iter()
        .map(|camera| {
            scene.camera = *camera;
            renderer.render(&scene)?;
            let hdr = renderer.read_hdr()?;
            let depth = renderer.read_depth()?;
            Ok(ReferenceFrame {
                picture: resolve(&hdr, (width, height), k, &scene.settings),
                covered: coverage(&depth, (width, height), k),
            })
        })
        .collect()
}

/// Box-filters `hdr` (RGBA f32 at `k` times the size) to `width` x `height`, then applies the
/// post pass (exposure, tone map) and the sRGB encoding the output image's format does.
pub fn resolve(
    hdr: &[f32],
    (width, height): (u32, u32),
    k: u32,
    settings: &crate::model::Settings,
) -> Vec<u8> {
    let (w, k) = (width as usize, k as usize);
    let row = w * k * 4;
    let mut out = Vec::with_capacity(w * height as usize * 4);
    for y in 0..height as usize {
        for x in 0..w {
            let mut sum = [0.0f32; 3];
            for sy in 0..k {
                let start = (y * k + sy) * row + x * k * 4;
                for px in hdr[start..start + 4 * k].chunks_exact(4) {
                    for c in 0..3 {
                        sum[c] += px[c];
                    }
                }
            }
            for c in sum {
                let linear = tone_map(c / (k * k) as f32 * settings.exposure, settings.aces);
                out.push(encode_srgb(linear));
            }
            out.push(255);
        }
    }
    out
}

/// Whether any of each pixel's `k` x `k` samples has a depth nearer than the far plane (a surface).
pub fn coverage(depth: &[f32], (width, height): (u32, u32), k: u32) -> Vec<bool> {
    let (w, k) = (width as usize, k as usize);
    let row = w * k;
    (0..height as usize * w)
        .map(|i| {
            let (x, y) = (i % w, i / w);
            (0..k).any(|sy| {
                let start = (y * k + sy) * row + x * k;
                depth[start..start + k].iter().any(|d| *d < 1.0)
            })
        })
        .collect()
}

/// The post pass's tone map (`glsl/post.frag`): ACES (Narkowicz's fit) or a clamp.
fn tone_map(x: f32, aces: bool) -> f32 {
    if aces {
        ((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14)).clamp(0.0, 1.0)
    } else {
        x.clamp(0.0, 1.0)
    }
}

/// The sRGB transfer function, to 8 bits rounded to nearest.
fn encode_srgb(linear: f32) -> u8 {
    let v = if linear <= 0.003_130_8 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    };
    (v * 255.0).round().clamp(0.0, 255.0) as u8
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Settings;

    #[test]
    fn the_resolve_averages_in_linear_light_then_encodes() {
        // 2 x 2 samples per pixel, one pixel: half black, half white averages to linear 0.5,
        // which sRGB encodes as 188.
        let hdr = [
            0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, //
            1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0,
        ];
        let settings = Settings {
            aces: false,
            exposure: 1.0,
            ..Settings::default()
        };
        assert_eq!(resolve(&hdr, (1, 1), 2, &settings), [188, 188, 188, 255]);
        assert_eq!(encode_srgb(0.0), 0);
        assert_eq!(encode_srgb(1.0), 255);
        assert_eq!(encode_srgb(0.002), 7);
    }

    #[test]
    fn a_pixel_is_covered_when_any_of_its_samples_shows_a_surface() {
        // 2 x 1 pixels of 2 x 2 samples (4 x 2 samples, rows top to bottom): the first pixel's
        // bottom right sample is nearer than the far plane.
        let depth = [1.0, 1.0, 1.0, 1.0, 1.0, 0.5, 1.0, 1.0];
        assert_eq!(coverage(&depth, (2, 1), 2), [true, false]);
        let depth = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.9];
        assert_eq!(coverage(&depth, (2, 1), 2), [false, true]);
    }
}
