//! The temporal measures of a technique along a camera path against its supersampled reference
//! (docs/bench-format.md, "Shimmer"): per frame the picture's RMSE and FLIP against the
//! reference's, and per pixel the temporal residual
//! `D_t = (O_t - O_{t-1}) - (R_t - R_{t-1})` in display luma (the technique's frame-to-frame
//! change less the reference's), summarised over every pixel of every frame after the first.
//! A technique that changes between frames exactly as the reference does has a residual of zero,
//! whatever its error in a still frame; one that shimmers (bands that slide, noise that flickers)
//! changes where the reference does not. Only pixels that show the surface count (in the
//! technique's picture or any of the reference's samples): the background around a plane seen at
//! a grazing angle would otherwise dilute every measure.

use crate::bench::metrics::flip::{flip_map, mean_where};
use crate::bench::metrics::image_rmse_where;

/// A residual over this (in display luma, 0 to 1) counts as visible: 5 of 255 code values, a step
/// plainly seen between two frames of a still surface.
pub const VISIBLE_RESIDUAL: f64 = 5.0 / 255.0;

/// Display luma (Rec. 709 weights on the sRGB-encoded values, 0 to 1) of each RGBA8 pixel.
pub fn luma(picture: &[u8]) -> Vec<f32> {
    picture
        .chunks_exact(4)
        .map(|p| (0.2126 * p[0] as f32 + 0.7152 * p[1] as f32 + 0.0722 * p[2] as f32) / 255.0)
        .collect()
}

/// A technique's measures along a path, summarised.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct TemporalMeasures {
    /// Frames measured.
    pub frames: u32,
    /// Mean over the frames of the picture's RMSE against the reference's (0 to 1).
    pub rmse: f64,
    /// Mean over the frames of the picture's mean FLIP against the reference's; `None` for a
    /// frame under 2 x 2 pixels.
    pub flip: Option<f64>,
    /// Mean |D_t| over every pixel of every frame after the first (0 for a single frame).
    pub residual_mean: f64,
    /// The 99th percentile of |D_t| over the same pixels.
    pub residual_p99: f64,
    /// The share of those pixels with |D_t| over `VISIBLE_RESIDUAL`.
    pub residual_visible: f64,
}

/// Gathers a technique's frames and its reference's, in path order.
pub struct TemporalAccumulator {
    width: u32,
    height: u32,
    /// The previous frame's luma, the reference's, and its covered pixels.
    previous: Option<(Vec<f32>, Vec<f32>, Vec<bool>)>,
    residuals: Vec<f32>,
    rmse_sum: f64,
    flip_sum: f64,
    flip_frames: u32,
    frames: u32,
}

impl TemporalAccumulator {
    pub fn new(width: u32, height: u32) -> TemporalAccumulator {
        TemporalAccumulator {
            width,
            height,
            previous: None,
            residuals: Vec::new(),
            rmse_sum: 0.0,
            flip_sum: 0.0,
            flip_frames: 0,
            frames: 0,
        }
    }

    /// Adds the next frame: the technique's picture and the reference's (RGBA8, the same size),
    /// and which pixels show a surface in either. The frame's errors are over its covered pixels,
    /// the residual over the pixels covered in this frame or the one before. Returns the frame's
    /// |D_t| per pixel (zero for the first frame and outside the surface).
    pub fn add(&mut self, picture: &[u8], reference: &[u8], covered: &[bool]) -> Vec<f32> {
        assert_eq!(picture.len(), reference.len());
        assert_eq!(picture.len(), 4 * covered.len());
        self.frames += 1;
        self.rmse_sum += image_rmse_where(reference, picture, |i| covered[i]);
        if self.width >= 2 && self.height >= 2 && covered.contains(&true) {
            let map = flip_map(reference, picture, self.width, self.height);
            self.flip_sum += mean_where(&map, |i| covered[i]);
            self.flip_frames += 1;
        }
        let (o, r) = (luma(picture), luma(reference));
        let residual: Vec<f32> = match &self.previous {
            Some((o0, r0, covered0)) => (0..o.len())
                .map(|i| match covered[i] || covered0[i] {
                    true => ((o[i] - o0[i]) - (r[i] - r0[i])).abs(),
                    false => 0.0,
                })
                .collect(),
            None => vec![0.0; o.len()],
        };
        if let Some((_, _, covered0)) = &self.previous {
            let seen = (0..o.len()).filter(|i| covered[*i] || covered0[*i]);
            self.residuals.extend(seen.map(|i| residual[i]));
        }
        self.previous = Some((o, r, covered.to_vec()));
        residual
    }

    pub fn measures(mut self) -> TemporalMeasures {
        let n = self.residuals.len();
        let (mean, p99, visible) = if n == 0 {
            (0.0, 0.0, 0.0)
        } else {
            let sum: f64 = self.residuals.iter().map(|d| *d as f64).sum();
            let over = self
                .residuals
                .iter()
                .filter(|d| **d as f64 > VISIBLE_RESIDUAL);
            let visible = over.count() as f64 / n as f64;
            let rank = ((0.99 * n as f64).ceil() as usize).clamp(1, n) - 1;
            let (_, p99, _) = self.residuals.select_nth_unstable_by(rank, f32::total_cmp);
            (sum / n as f64, *p99 as f64, visible)
        };
        TemporalMeasures {
            frames: self.frames,
            rmse: self.rmse_sum / self.frames.max(1) as f64,
            flip: (self.flip_frames > 0).then(|| self.flip_sum / self.flip_frames as f64),
            residual_mean: mean,
            residual_p99: p99,
            residual_visible: visible,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grey(values: &[u8]) -> Vec<u8> {
        values.iter().flat_map(|v| [*v, *v, *v, 255]).collect()
    }

    #[test]
    fn a_still_sequence_has_no_residual_whatever_its_error() {
        let mut acc = TemporalAccumulator::new(2, 2);
        for _ in 0..5 {
            acc.add(
                &grey(&[10, 200, 30, 90]),
                &grey(&[50, 50, 50, 50]),
                &[true; 4],
            );
        }
        let m = acc.measures();
        assert_eq!(m.frames, 5);
        assert_eq!(
            (m.residual_mean, m.residual_p99, m.residual_visible),
            (0.0, 0.0, 0.0)
        );
        assert!(m.rmse > 0.1 && m.flip.unwrap() > 0.0);
    }

    #[test]
    fn changing_as_the_reference_does_is_no_residual_and_flicker_is() {
        // The technique follows the reference's change with a constant error: no residual.
        let mut acc = TemporalAccumulator::new(2, 1);
        acc.add(&grey(&[100, 100]), &grey(&[110, 110]), &[true; 2]);
        acc.add(&grey(&[150, 100]), &grey(&[160, 110]), &[true; 2]);
        assert_eq!(acc.measures().residual_mean, 0.0);
        // A pixel that flickers by 51 codes while the reference stays: |D| = 0.2 on half the
        // pixels of the frames after the first.
        let mut acc = TemporalAccumulator::new(2, 1);
        for t in 0..5 {
            let v = if t % 2 == 0 { 100 } else { 151 };
            acc.add(&grey(&[v, 100]), &grey(&[100, 100]), &[true; 2]);
        }
        let m = acc.measures();
        assert!((m.residual_mean - 0.1).abs() < 1e-6, "{m:?}");
        assert!((m.residual_p99 - 0.2).abs() < 1e-6);
        assert_eq!(m.residual_visible, 0.5);
        // The same flicker where no frame shows a surface counts for nothing; over one covered
        // pixel of two, the flickering one, it is all there is.
        let mut outside = TemporalAccumulator::new(2, 1);
        let mut inside = TemporalAccumulator::new(2, 1);
        for t in 0..5 {
            let v = if t % 2 == 0 { 100 } else { 151 };
            outside.add(&grey(&[v, 100]), &grey(&[100, 100]), &[false, true]);
            inside.add(&grey(&[v, 100]), &grey(&[100, 100]), &[true, false]);
        }
        assert_eq!(outside.measures().residual_mean, 0.0);
        assert!((inside.measures().residual_mean - 0.2).abs() < 1e-6);
    }
}
