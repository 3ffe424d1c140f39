//! The texture-convention check: does a normal map agree with its height map under the conventions
//! a material declares (`normal_y` = gl | dx, `height_kind` = height | depth)? The most common
//! texture mistake, a GL normal map declared DX or a depth map read as a height map, is otherwise
//! silent: the picture just looks subtly wrong.
//!
//! The test is a correlation. A normal map's x (red) points down the height slope along +u in every
//! convention, so it correlates positively with `-dh/du` unless the height is inverted; its y
//! (green, times the declared sign, so +v) correlates positively with `-dh/dv` unless the green
//! convention is the other one. Both maps are first reduced to one small [`Probe`] grid of
//! [`PROBE_SIZE`] cells (block averages, or the nearest texel where a map is smaller), so maps of
//! different sizes line up, and so the renderer can keep the probe of every texture it uploads
//! (a few tens of KiB) and check a material whichever of its maps was loaded first.

use crate::model::block::{decode_bc5, BlockCodec};
use crate::model::material::{HeightKind, NormalY};
use crate::model::texture::{TexelFormat, TextureData};

/// Cells per side of a probe grid. 128 keeps the slopes of brick- and stone-sized features (the
/// sets in `assets/` agree as declared at this size with correlations of 0.4 and more) while a
/// probe of a 1024x1024 map costs 64 KiB.
pub const PROBE_SIZE: usize = 128;

/// A correlation past this (in the wrong direction) is a verdict; nearer zero says nothing. The
/// sets in `assets/` declared correctly sit above +0.3, declared wrong below -0.3.
pub const THRESHOLD: f64 = 0.15;

/// One map reduced to the probe grid, row 0 at v = 0.
#[derive(Clone, Debug, PartialEq)]
pub enum Probe {
    /// A normal map's raw x and y in [-1, 1] (y as stored, before any convention).
    Normal { x: Vec<f32>, y: Vec<f32> },
    /// A height map as the shaders read it (white = high; a depth map already inverted).
    Height { h: Vec<f32> },
}

impl Probe {
    /// The probe of a normal map (RGBA8 or BC5) or height map (R16 or BC4); `None` for other
    /// formats.
    pub fn of(texture: &TextureData, normal: bool) -> Option<Probe> {
        let (w, h) = (texture.width as usize, texture.height as usize);
        if w == 0 || h == 0 {
            return None;
        }
        match (normal, texture.format) {
            (true, TexelFormat::Rgba8Unorm | TexelFormat::Rgba8Srgb) => {
                let channel = |c: usize| {
                    reduce(w, h, |i, j| {
                        f32::from(texture.data[(j * w + i) * 4 + c]) / 127.5 - 1.0
                    })
                };
                Some(Probe::Normal {
                    x: channel(0),
                    y: channel(1),
                })
            }
            // A BC5 normal map: its decoded x and y.
            (
                true,
                TexelFormat::Block {
                    codec: BlockCodec::Bc5,
                    ..
                },
            ) => {
                let [x, y] = decode_bc5(texture.width, texture.height, &texture.data)?;
                let channel = |c: &[f32]| reduce(w, h, |i, j| c[j * w + i] * 2.0 - 1.0);
                Some(Probe::Normal {
                    x: channel(&x),
                    y: channel(&y),
                })
            }
            (
                false,
                TexelFormat::R16Unorm
                | TexelFormat::Block {
                    codec: BlockCodec::Bc4,
                    ..
                },
            ) => {
                let heights = texture.heights()?;
                Some(Probe::Height {
                    h: reduce(w, h, |i, j| heights[j * w + i]),
                })
            }
            _ => None,
        }
    }
}

/// Averages `texel(i, j)` over each cell's block of a `w` x `h` map (the nearest texel where the
/// map has fewer texels than cells).
fn reduce(w: usize, h: usize, texel: impl Fn(usize, usize) -> f32) -> Vec<f32> {
    let span = |cell: usize, n: usize| {
        let (a, b) = (cell * n / PROBE_SIZE, (cell + 1) * n / PROBE_SIZE);
        if b > a {
            a..b
        } else {
            let nearest = ((2 * cell + 1) * n / (2 * PROBE_SIZE)).min(n - 1);
            nearest..nearest + 1
        }
    };
    let mut out = Vec::with_capacity(PROBE_SIZE * PROBE_SIZE);
    for cj in 0..PROBE_SIZE {
        for ci in 0..PROBE_SIZE {
            let (mut sum, mut count) = (0.0f64, 0usize);
            for j in span(cj, h) {
                for i in span(ci, w) {
                    sum += f64::from(texel(i, j));
                    count += 1;
                }
            }
            out.push((sum / count as f64) as f32);
        }
    }
    out
}

/// The correlations of a normal map with a height map: `x` of the normal's x with `-dh/du`, `y`
/// of its y read as DX (+v) with `-dh/dv` (central differences with wrap on the probe grid).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Agreement {
    pub x: f64,
    pub y_dx: f64,
}

/// The agreement of a normal probe with a height probe; `None` unless one is each.
pub fn agreement(normal: &Probe, height: &Probe) -> Option<Agreement> {
    let (Probe::Normal { x, y }, Probe::Height { h }) = (normal, height) else {
        return None;
    };
    let n = PROBE_SIZE;
    let at = |i: usize, j: usize| f64::from(h[(j % n) * n + (i % n)]);
    let (mut du, mut dv) = (Vec::with_capacity(n * n), Vec::with_capacity(n * n));
    for j in 0..n {
        for i in 0..n {
            du.push(-(at(i + 1, j) - at(i + n - 1, j)));
            dv.push(-(at(i, j + 1) - at(i, j + n - 1)));
        }
    }
    let widen = |v: &[f32]| v.iter().map(|&t| f64::from(t)).collect::<Vec<f64>>();
    Some(Agreement {
        x: correlation(&widen(x), &du),
        y_dx: correlation(&widen(y), &dv),
    })
}

/// Pearson correlation of two equally long series (0 where either is constant).
pub fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += (x - ma) * (y - mb);
        aa += (x - ma) * (x - ma);
        bb += (y - mb) * (y - mb);
    }
    if aa <= 1e-30 || bb <= 1e-30 {
        0.0
    } else {
        ab / (aa * bb).sqrt()
    }
}

impl Agreement {
    /// The y correlation under `normal_y`.
    pub fn y(&self, normal_y: NormalY) -> f64 {
        match normal_y {
            NormalY::Dx => self.y_dx,
            NormalY::Gl => -self.y_dx,
        }
    }

    /// What the maps themselves say, when they say it clearly: whether the grey map is a height
    /// or a depth map (relative to how it was read) and which green convention the normal map
    /// has. `None` where either correlation is too weak to tell.
    pub fn detected(&self) -> Option<(bool, NormalY)> {
        if self.x.abs() < THRESHOLD || self.y_dx.abs() < THRESHOLD {
            return None;
        }
        let inverted = self.x < 0.0;
        // Reading the grey map inverted flips both slopes, so the green's true sign is y * sign(x).
        let y = if inverted { -self.y_dx } else { self.y_dx };
        Some((inverted, if y > 0.0 { NormalY::Dx } else { NormalY::Gl }))
    }

    /// The problems with a declaration: `None` when the maps agree with it (or say nothing
    /// clearly), else a message such as `normal map looks GL (y correlation -0.82) but is declared
    /// dx; height map looks like a depth map (x correlation -0.64)`. `kind` is the declared grey
    /// map kind (a packed alpha height counts as a height map).
    pub fn problem(&self, normal_y: NormalY, kind: HeightKind) -> Option<String> {
        let (x, y) = (self.x, self.y(normal_y));
        let mut problems = Vec::new();
        let inverted = x < -THRESHOLD;
        // With the grey map inverted both slopes flip: the green is judged (and reported) by the
        // correlation it has once the grey map is read the right way up.
        let y = if inverted { -y } else { y };
        if y < -THRESHOLD {
            let other = match normal_y {
                NormalY::Dx => "GL",
                NormalY::Gl => "DX",
            };
            problems.push(format!(
                "normal map looks {other} (y correlation {y:.2}) but is declared {}",
                normal_y.name()
            ));
        }
        if inverted {
            let looks = match kind {
                HeightKind::Depth => "a height map",
                HeightKind::Height | HeightKind::NormalAlpha => "a depth map",
            };
            problems.push(format!(
                "{} map looks like {looks} (x correlation {x:.2})",
                match kind {
                    HeightKind::Depth => "depth",
                    _ => "height",
                }
            ));
        }
        (!problems.is_empty()).then(|| problems.join("; "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 64x48 height field of bumps and its exact DX normal map (so the sizes differ from the
    /// probe's and from each other's when `normal_scale` is 2).
    fn maps(normal_scale: usize) -> (TextureData, TextureData) {
        let (w, h) = (64usize, 48usize);
        let f = |u: f64, v: f64| {
            0.5 + 0.25
                * (u * std::f64::consts::TAU * 3.0).sin()
                * (v * std::f64::consts::TAU * 2.0).cos()
        };
        let mut heights = Vec::new();
        for j in 0..h {
            for i in 0..w {
                heights.push(f(i as f64 / w as f64, j as f64 / h as f64) as f32);
            }
        }
        let height = TextureData::from_heights(w as u32, h as u32, &heights, "bumps");
        let (nw, nh) = (w * normal_scale, h * normal_scale);
        let mut rgba = Vec::new();
        for j in 0..nh {
            for i in 0..nw {
                let (u, v, e) = (i as f64 / nw as f64, j as f64 / nh as f64, 1e-4);
                // Slopes per texture unit; the normal is (-dh/du, -dh/dv, 1) up to scale (DX: +v).
                let du = (f(u + e, v) - f(u - e, v)) / (2.0 * e) * 0.05;
                let dv = (f(u, v + e) - f(u, v - e)) / (2.0 * e) * 0.05;
                let len = (du * du + dv * dv + 1.0).sqrt();
                let byte = |c: f64| ((c / len + 1.0) * 127.5).round() as u8;
                rgba.extend([byte(-du), byte(-dv), byte(1.0), 255]);
            }
        }
        let normal = TextureData::rgba8(nw as u32, nh as u32, rgba, false, "bumps normal");
        (normal, height)
    }

    fn agree(normal_scale: usize) -> Agreement {
        let (normal, height) = maps(normal_scale);
        agreement(
            &Probe::of(&normal, true).unwrap(),
            &Probe::of(&height, false).unwrap(),
        )
        .unwrap()
    }

    #[test]
    fn a_dx_map_declared_dx_agrees_and_declared_gl_warns() {
        for scale in [1, 2] {
            let a = agree(scale);
            assert!(a.x > 0.8 && a.y_dx > 0.8, "{a:?}");
            assert_eq!(a.problem(NormalY::Dx, HeightKind::Height), None);
            let wrong = a.problem(NormalY::Gl, HeightKind::Height).unwrap();
            assert!(wrong.starts_with("normal map looks DX"), "{wrong}");
            assert_eq!(a.detected(), Some((false, NormalY::Dx)));
        }
    }

    #[test]
    fn an_inverted_height_map_is_named_a_depth_map() {
        let (normal, height) = maps(1);
        let inverted: Vec<f32> = height
            .heights()
            .unwrap()
            .into_iter()
            .map(|t| 1.0 - t)
            .collect();
        let depth = TextureData::from_heights(height.width, height.height, &inverted, "inv");
        let a = agreement(
            &Probe::of(&normal, true).unwrap(),
            &Probe::of(&depth, false).unwrap(),
        )
        .unwrap();
        let problem = a.problem(NormalY::Dx, HeightKind::Height).unwrap();
        assert_eq!(
            problem,
            format!(
                "height map looks like a depth map (x correlation {:.2})",
                a.x
            )
        );
        assert_eq!(a.detected(), Some((true, NormalY::Dx)));
    }

    #[test]
    fn a_flat_normal_map_says_nothing() {
        let (_, height) = maps(1);
        let flat = TextureData::rgba8(8, 8, [128, 128, 255, 255].repeat(64), false, "flat");
        let a = agreement(
            &Probe::of(&flat, true).unwrap(),
            &Probe::of(&height, false).unwrap(),
        )
        .unwrap();
        assert_eq!((a.x, a.y_dx), (0.0, 0.0));
        assert_eq!(a.problem(NormalY::Gl, HeightKind::Depth), None);
        assert_eq!(a.detected(), None);
    }

    #[test]
    fn probes_of_other_formats_are_none() {
        let (normal, height) = maps(1);
        assert!(Probe::of(&normal, false).is_none());
        assert!(Probe::of(&height, true).is_none());
    }
}
