//! Error metrics of one measured frame against the exact oracle and against the reference image.

pub mod cost;
pub mod flip;

use crate::bench::timing::stats::percentile_sorted;
use serde::Serialize;

/// Texel error `|uv - uv_exact| * texture size` over the pixels where both hit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct TexelError {
    pub mean: f64,
    pub p95: f64,
    pub max: f64,
}

/// All the errors of one technique at one view.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct UvErrors {
    pub texels: TexelError,
    /// Share of the compared pixels more than one texel off (the visible artifacts).
    pub over_1_texel: f64,
    /// Share of the pixels covered by either the technique or the exact surface that only one of
    /// them covers.
    pub coverage_mismatch: f64,
    /// Pixels where both hit (the sample the texel statistics are over).
    pub compared: usize,
}

/// Per-pixel texel error (NaN where not compared) and the summary.
pub fn uv_errors(
    measured: &[[f32; 2]],
    exact: &[Option<[f64; 2]>],
    texture_size: [u32; 2],
) -> (Vec<f64>, UvErrors) {
    assert_eq!(measured.len(), exact.len());
    let (tw, th) = (texture_size[0] as f64, texture_size[1] as f64);
    let mut per_pixel = vec![f64::NAN; measured.len()];
    let mut errors = Vec::new();
    let (mut either, mut only_one) = (0usize, 0usize);
    for (i, (m, e)) in measured.iter().zip(exact).enumerate() {
        let hit = m[0].is_finite() && m[1].is_finite();
        match (hit, e) {
            (true, Some(e)) => {
                let du = (m[0] as f64 - e[0]) * tw;
                let dv = (m[1] as f64 - e[1]) * th;
                let err = (du * du + dv * dv).sqrt();
                per_pixel[i] = err;
                errors.push(err);
                either += 1;
            }
            (false, None) => {}
            _ => {
                either += 1;
                only_one += 1;
            }
        }
    }
    let compared = errors.len();
    errors.sort_by(f64::total_cmp);
    let texels = if compared == 0 {
        TexelError::default()
    } else {
        TexelError {
            mean: errors.iter().sum::<f64>() / compared as f64,
            p95: percentile_sorted(&errors, 0.95),
            max: errors[compared - 1],
        }
    };
    let over = errors.iter().filter(|e| **e > 1.0).count();
    let summary = UvErrors {
        texels,
        over_1_texel: if compared > 0 {
            over as f64 / compared as f64
        } else {
            0.0
        },
        coverage_mismatch: if either > 0 {
            only_one as f64 / either as f64
        } else {
            0.0
        },
        compared,
    };
    (per_pixel, summary)
}

/// RMSE of two RGBA8 images' RGB, in [0, 1] units of the encoded values.
pub fn image_rmse(a: &[u8], b: &[u8]) -> f64 {
    image_rmse_where(a, b, |_| true)
}

/// `image_rmse` over the pixels (indices) `keep` accepts; 0 without any.
pub fn image_rmse_where(a: &[u8], b: &[u8], keep: impl Fn(usize) -> bool) -> f64 {
    assert_eq!(a.len(), b.len());
    let mut sum = 0.0;
    let mut n = 0usize;
    let pixels = a.chunks_exact(4).zip(b.chunks_exact(4)).enumerate();
    for (_, (pa, pb)) in pixels.filter(|(i, _)| keep(*i)) {
        for c in 0..3 {
            let d = (pa[c] as f64 - pb[c] as f64) / 255.0;
            sum += d * d;
            n += 1;
        }
    }
    if n == 0 {
        0.0
    } else {
        (sum / n as f64).sqrt()
    }
}

/// Mean FLIP error (NVIDIA's perceptual metric, 0 = identical, 1 = maximal) of two RGBA8 sRGB
/// images at the default viewing conditions (67 pixels per degree).
pub fn image_flip(reference: &[u8], test: &[u8], width: u32, height: u32) -> f64 {
    crate::bench::metrics::flip::mean_where(
        &crate::bench::metrics::flip::flip_map(reference, test, width, height),
        |_| true,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_count_texels_and_coverage() {
        let nan = [f32::NAN, f32::NAN];
        let measured = [[0.5, 0.5], [0.25, 0.5], nan, [0.0, 0.0], nan];
        let exact = [
            Some([0.5, 0.5]),
            Some([0.5, 0.5]),
            Some([0.1, 0.1]),
            None,
            None,
        ];
        let (per_pixel, e) = uv_errors(&measured, &exact, [8, 8]);
        assert_eq!(e.compared, 2);
        assert!((e.texels.max - 2.0).abs() < 1e-9);
        assert!((e.texels.mean - 1.0).abs() < 1e-9);
        assert_eq!(e.over_1_texel, 0.5);
        // Four pixels are covered by either; two by only one of them.
        assert_eq!(e.coverage_mismatch, 0.5);
        assert!(per_pixel[2].is_nan() && per_pixel[0] == 0.0);
    }

    #[test]
    fn flip_of_images() {
        let a: Vec<u8> = (0..16 * 16)
            .flat_map(|i| [(i % 256) as u8, 90, 30, 255])
            .collect();
        assert!(image_flip(&a, &a, 16, 16) < 1e-6);
        let b: Vec<u8> = a.iter().map(|v| 255 - v).collect();
        assert!(image_flip(&a, &b, 16, 16) > 0.3);
    }

    #[test]
    fn rmse_of_images() {
        assert_eq!(image_rmse(&[10, 20, 30, 255], &[10, 20, 30, 0]), 0.0);
        let e = image_rmse(&[255, 0, 0, 255], &[0, 0, 0, 255]);
        assert!((e - (1.0f64 / 3.0).sqrt()).abs() < 1e-12);
    }
}
