//! Per-pixel cost, device-independent: how many height-map reads each covered pixel took and how
//! often a loop stopped at its cap, from the measurement attachment (glsl/include/cost.glsl).
//! Timings on a software renderer are noisy; this count is exact and the same on every device.

use crate::bench::report::outputs::{write_heat_map, HeatScale};
use crate::bench::timing::stats::percentile_sorted;
use crate::render::headless::Measured;
use serde::Serialize;

/// Height-map reads per covered pixel, and the share of covered pixels that hit a loop cap.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct SampleCost {
    pub mean: f64,
    pub p95: f64,
    pub max: f64,
    pub cap_hits: f64,
    /// The reads each covered pixel waits for when pixels run in lockstep, 8 at a time (a 4x2
    /// block: with 8 lanes llvmpipe shades two 2x2 quads side by side, the top or bottom half of
    /// a 4x4 stamp, lp_state_fs.c's `generate_quad_mask`) and 32 (an 8x4 block, a GPU warp's
    /// worth): the mean over covered pixels of the most reads any covered pixel of its block took.
    /// A loop runs until its last lane is done, so this, more than `mean`, is what a technique's
    /// time follows (docs/techniques.md, "What a read costs"). 0 where the pixels' layout is
    /// unknown (`pixel_cost`: a material's pixels gathered from a scene).
    pub lockstep_8: f64,
    pub lockstep_32: f64,
}

fn is_covered(m: &Measured) -> bool {
    m.uv[0].is_finite() && m.uv[1].is_finite()
}

/// The cost over the pixels that show the surface (finite uv) of an image `width` pixels wide,
/// row by row.
pub fn sample_cost(measured: &[Measured], width: usize) -> SampleCost {
    SampleCost {
        lockstep_8: lockstep_reads(measured, width, [4, 2]),
        lockstep_32: lockstep_reads(measured, width, [8, 4]),
        ..pixel_cost(measured)
    }
}

/// The mean, p95, max and cap hits over the covered pixels of `measured`, in any order.
pub fn pixel_cost(measured: &[Measured]) -> SampleCost {
    let covered: Vec<&Measured> = measured.iter().filter(|m| is_covered(m)).collect();
    if covered.is_empty() {
        return SampleCost::default();
    }
    let mut samples: Vec<f64> = covered.iter().map(|m| f64::from(m.samples)).collect();
    samples.sort_by(f64::total_cmp);
    let n = samples.len() as f64;
    SampleCost {
        mean: samples.iter().sum::<f64>() / n,
        p95: percentile_sorted(&samples, 0.95),
        max: samples[samples.len() - 1],
        cap_hits: covered.iter().filter(|m| m.loop_caps > 0.0).count() as f64 / n,
        lockstep_8: 0.0,
        lockstep_32: 0.0,
    }
}

/// The mean over covered pixels of the most reads taken by a covered pixel in the same `block`
/// (width, height; blocks aligned to the image's corner) of an image `width` pixels wide.
fn lockstep_reads(measured: &[Measured], width: usize, block: [usize; 2]) -> f64 {
    if width == 0 {
        return 0.0;
    }
    let height = measured.len() / width;
    let (mut total, mut covered) = (0.0, 0usize);
    for y0 in (0..height).step_by(block[1]) {
        for x0 in (0..width).step_by(block[0]) {
            let lanes = (y0..(y0 + block[1]).min(height))
                .flat_map(|y| (x0..(x0 + block[0]).min(width)).map(move |x| y * width + x))
                .map(|i| &measured[i])
                .filter(|m| is_covered(m));
            let (most, n) = lanes.fold((0.0f64, 0usize), |(most, n), m| {
                (most.max(f64::from(m.samples)), n + 1)
            });
            total += most * n as f64;
            covered += n;
        }
    }
    if covered == 0 {
        0.0
    } else {
        total / covered as f64
    }
}

/// Reads per pixel at which the cost map saturates.
pub const COST_MAP_MAX_SAMPLES: f64 = 128.0;

/// Writes `images/NAME-cost.png`, the heat map of height-map reads per pixel (black where no
/// surface) in `out_dir`, and returns its path relative to `out_dir`.
pub fn write_cost_map(
    out_dir: &std::path::Path,
    name: &str,
    measured: &[Measured],
    width: u32,
    height: u32,
) -> Result<String, String> {
    let relative = format!("images/{name}-cost.png");
    let samples: Vec<f64> = measured
        .iter()
        .map(|m| {
            if m.uv[0].is_finite() {
                f64::from(m.samples)
            } else {
                f64::NAN
            }
        })
        .collect();
    let scale = HeatScale {
        max: COST_MAP_MAX_SAMPLES,
        unit: "reads",
        mismatch: None,
    };
    write_heat_map(&out_dir.join(&relative), &samples, &scale, width, height)?;
    Ok(relative)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cost_is_over_covered_pixels() {
        let px = |u: f32, samples: f32, caps: f32| Measured {
            uv: [u, 0.5],
            samples,
            loop_caps: caps,
            material: 0,
        };
        let m = [
            px(f32::NAN, 0.0, 0.0),
            px(0.1, 2.0, 0.0),
            px(0.2, 4.0, 1.0),
            px(0.3, 6.0, 0.0),
        ];
        let c = pixel_cost(&m);
        assert_eq!((c.mean, c.max), (4.0, 6.0));
        assert!((c.cap_hits - 1.0 / 3.0).abs() < 1e-12);
        assert_eq!(pixel_cost(&m[..1]), SampleCost::default());
    }

    #[test]
    fn lockstep_reads_are_each_blocks_most_over_its_covered_pixels() {
        let px = |samples: f32| Measured {
            uv: [0.5, 0.5],
            samples,
            loop_caps: 0.0,
            material: 0,
        };
        let empty = Measured {
            uv: [f32::NAN; 2],
            samples: 99.0,
            loop_caps: 0.0,
            material: 0,
        };
        // 8 x 2 pixels: the left 4x2 block has one slow pixel (9 reads), the right one a pixel off
        // the surface whose count must not be waited for.
        let mut m = vec![px(1.0); 16];
        m[2] = px(9.0);
        m[5] = empty;
        let c = sample_cost(&m, 8);
        assert_eq!(c.mean, (15.0 + 8.0) / 15.0);
        // Left block: 8 pixels wait for 9; right: 7 covered pixels wait for 1.
        assert_eq!(c.lockstep_8, (8.0 * 9.0 + 7.0) / 15.0);
        // One 8x4 block (clipped at the image's bottom): every covered pixel waits for 9.
        assert_eq!(c.lockstep_32, 9.0);
        // Pixels with the same count wait for nothing more.
        assert_eq!(sample_cost(&vec![px(3.0); 12], 3).lockstep_8, 3.0);
        assert_eq!(sample_cost(&m, 0).lockstep_8, 0.0);
    }
}
