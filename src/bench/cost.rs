//! Per-pixel cost, device-independent: how many height-map reads each covered pixel took and how
//! often a loop stopped at its cap, from the measurement attachment (glsl/include/cost.glsl).
//! Timings on a software renderer are noisy; this count is exact and the same on every device.

use super::outputs::{write_heat_map, HeatScale};
use super::stats::percentile_sorted;
use crate::render::headless::Measured;
use serde::Serialize;

/// Height-map reads per covered pixel, and the share of covered pixels that hit a loop cap.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct SampleCost {
    pub mean: f64,
    pub p95: f64,
    pub max: f64,
    pub cap_hits: f64,
}

/// The cost over the pixels that show the surface (finite uv).
pub fn sample_cost(measured: &[Measured]) -> SampleCost {
    let covered: Vec<&Measured> = measured
        .iter()
        .filter(|m| m.uv[0].is_finite() && m.uv[1].is_finite())
        .collect();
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
        let c = sample_cost(&m);
        assert_eq!((c.mean, c.max), (4.0, 6.0));
        assert!((c.cap_hits - 1.0 / 3.0).abs() < 1e-12);
        assert_eq!(sample_cost(&m[..1]), SampleCost::default());
    }
}
