//! Stiff generated height fields for the benchmark: features thinner than any layer step, where
//! linear searches fail and only conservative or exact methods find the surface.
//!
//! - `spikes`: thin isolated cones (1.5 texels in radius) on a low floor, one per cell of a 16 x 16
//!   grid, at hashed positions kept away from the cell edges;
//! - `terraces`: smooth value noise quantised to 6 levels, so plateaus meet at vertical step edges;
//! - `noise`: white noise, every texel independent: one-texel features everywhere.
//!
//! Like every generated set they are pure functions of the size (fixed-seed hashes), periodic with
//! period 1, and their normal maps come from their own quantised heights. Their size matters: the
//! spikes' radius and the noise are defined per texel, so a set at another size is another field.

use super::{build, hash01, lerp, lerp3, value_noise, Sample, TextureSet};

/// Grid of cells per repeat, one spike each.
const SPIKE_CELLS: f64 = 16.0;
/// Spike radius in texels: the centre texel is the tip, its neighbours a third of the way up.
const SPIKE_RADIUS_TEXELS: f64 = 1.5;
/// Height of the floor between spikes.
const SPIKE_FLOOR: f64 = 0.05;
/// Plateau levels of `terraces`.
const TERRACE_LEVELS: f64 = 6.0;

/// Colour by height: dark blue-grey at 0 to pale sand at 1, so the field's shape shows in the
/// picture without lighting.
fn height_colour(h: f64) -> [f64; 3] {
    lerp3([0.10, 0.14, 0.22], [0.92, 0.86, 0.70], h.clamp(0.0, 1.0))
}

fn sample(height: f64) -> Sample {
    Sample {
        height,
        colour: height_colour(height),
        ao: 1.0,
        specular: 0.0,
    }
}

/// Thin isolated spikes on a low floor (see the module docs).
pub fn spikes(size: u32) -> TextureSet {
    let radius = SPIKE_RADIUS_TEXELS / f64::from(size.max(1));
    build("spikes", size, false, move |u, v| {
        let (x, y) = (
            u.rem_euclid(1.0) * SPIKE_CELLS,
            v.rem_euclid(1.0) * SPIKE_CELLS,
        );
        let (col, row) = (x.floor(), y.floor());
        let (i, j) = (col as u32, row as u32);
        // Centres in the middle half of the cell: no spike touches a cell edge, so none crosses
        // the tile's seam either.
        let cx = (col + 0.25 + 0.5 * hash01(i, j, 31)) / SPIKE_CELLS;
        let cy = (row + 0.25 + 0.5 * hash01(i, j, 32)) / SPIKE_CELLS;
        let peak = 0.5 + 0.5 * hash01(i, j, 33);
        let r = ((u.rem_euclid(1.0) - cx).powi(2) + (v.rem_euclid(1.0) - cy).powi(2)).sqrt();
        let cone = (1.0 - r / radius).max(0.0);
        sample(lerp(SPIKE_FLOOR, peak, cone))
    })
}

/// Plateaus at 6 levels with vertical step edges between them (see the module docs).
pub fn terraces(size: u32) -> TextureSet {
    build("terraces", size, false, |u, v| {
        let n = 0.65 * value_noise(u, v, 4, 41) + 0.35 * value_noise(u, v, 8, 42);
        let level = (n * TERRACE_LEVELS).floor().min(TERRACE_LEVELS - 1.0);
        sample(level / (TERRACE_LEVELS - 1.0))
    })
}

/// White noise: each texel's height an independent hash of its index (see the module docs).
pub fn noise(size: u32) -> TextureSet {
    let n = f64::from(size.max(1));
    build("noise", size, false, move |u, v| {
        let i = (u.rem_euclid(1.0) * n).floor() as u32;
        let j = (v.rem_euclid(1.0) * n).floor() as u32;
        sample(hash01(i, j, 51))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn heights(set: &TextureSet) -> Vec<f32> {
        set.height.heights().unwrap()
    }

    #[test]
    fn spikes_are_thin_and_isolated() {
        let n = 256usize;
        let h = heights(&spikes(n as u32));
        let floor = h
            .iter()
            .filter(|&&x| (f64::from(x) - SPIKE_FLOOR).abs() < 1e-4);
        // 256 spikes of about 9 texels each: almost everything is floor.
        let raised = n * n - floor.count();
        assert!((256..=256 * 13).contains(&raised), "{raised} raised texels");
        // A spike's tip is one to four texels above half its lowest peak.
        let tips = h.iter().filter(|&&x| x > 0.45).count();
        assert!((256..=4 * 256).contains(&tips), "{tips} tips");
    }

    #[test]
    fn terraces_have_six_levels_and_step_edges() {
        let h = heights(&terraces(128));
        let mut levels: Vec<u32> = h.iter().map(|x| (x * 5.0).round() as u32).collect();
        for x in &h {
            assert!(
                (x * 5.0 - (x * 5.0).round()).abs() < 1e-3,
                "{x} is not a level"
            );
        }
        levels.sort_unstable();
        levels.dedup();
        assert!(levels.len() >= 4, "levels {levels:?}");
    }

    #[test]
    fn noise_is_white() {
        let n = 128usize;
        let h: Vec<f64> = heights(&noise(n as u32))
            .into_iter()
            .map(f64::from)
            .collect();
        let mean = h.iter().sum::<f64>() / h.len() as f64;
        assert!((mean - 0.5).abs() < 0.02, "mean {mean}");
        // Neighbours are uncorrelated.
        let (mut ab, mut aa) = (0.0, 0.0);
        for j in 0..n {
            for i in 0..n {
                let (a, b) = (h[j * n + i] - mean, h[j * n + (i + 1) % n] - mean);
                ab += a * b;
                aa += a * a;
            }
        }
        assert!((ab / aa).abs() < 0.05, "neighbour correlation {}", ab / aa);
    }
}
