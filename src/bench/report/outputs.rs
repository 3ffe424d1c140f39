//! Per-pixel outputs: the measured texture coordinates as a two-channel float EXR, and the texel
//! error and the cost (height-map reads) as heat map PNGs with a colour bar.

use crate::bench::report::font::register_font;
use plotters::prelude::*;
use std::path::Path;

/// Writes `uv` (NaN where no surface) as an RG32F OpenEXR file.
pub fn write_uv_exr(path: &Path, uv: &[[f32; 2]], width: u32, height: u32) -> Result<(), String> {
    use exr::prelude::*;
    let w = width as usize;
    let channels = SpecificChannels::build()
        .with_channel("R")
        .with_channel("G")
        .with_pixel_fn(|p: Vec2<usize>| {
            let v = uv[p.y() * w + p.x()];
            (v[0], v[1])
        });
    Image::from_channels((w, height as usize), channels)
        .write()
        .to_file(path)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The texel error above which the heat map saturates.
pub const HEAT_MAP_MAX_TEXELS: f64 = 4.0;

/// A colour for an error of `t` in [0, 1] of the scale: dark blue, cyan, green, yellow, red.
fn heat(t: f64) -> [u8; 3] {
    let stops: [(f64, [f64; 3]); 5] = [
        (0.0, [0.05, 0.05, 0.35]),
        (0.25, [0.0, 0.7, 0.9]),
        (0.5, [0.2, 0.8, 0.2]),
        (0.75, [1.0, 0.85, 0.0]),
        (1.0, [0.9, 0.1, 0.05]),
    ];
    let t = t.clamp(0.0, 1.0);
    for pair in stops.windows(2) {
        let ((t0, c0), (t1, c1)) = (pair[0], pair[1]);
        if t <= t1 {
            let f = (t - t0) / (t1 - t0);
            return [0, 1, 2].map(|i| ((c0[i] + (c1[i] - c0[i]) * f) * 255.0).round() as u8);
        }
    }
    [230, 25, 13]
}

/// Where the technique and the exact surface disagree about coverage.
const MISMATCH: [u8; 3] = [255, 0, 255];

/// Writes the heat map of `per_pixel` texel errors (NaN = not compared; `mismatch[i]` = only one of
/// technique and oracle covers pixel i) with a labelled colour bar to its right.
pub fn write_error_map(
    path: &Path,
    per_pixel: &[f64],
    mismatch: &[bool],
    width: u32,
    height: u32,
) -> Result<(), String> {
    let scale = HeatScale {
        max: HEAT_MAP_MAX_TEXELS,
        unit: "texels",
        mismatch: Some(mismatch),
    };
    write_heat_map(path, per_pixel, &scale, width, height)
}

/// What a heat map shows: values from 0 to `max` (saturating), their unit for the bar's label, and
/// optionally the pixels to draw in magenta (only one of technique and oracle covers them).
pub struct HeatScale<'a> {
    pub max: f64,
    pub unit: &'static str,
    pub mismatch: Option<&'a [bool]>,
}

/// Writes a heat map of `per_pixel` (NaN = black) with a labelled colour bar to its right.
pub fn write_heat_map(
    path: &Path,
    per_pixel: &[f64],
    scale: &HeatScale<'_>,
    width: u32,
    height: u32,
) -> Result<(), String> {
    register_font();
    let bar = 100u32;
    let (w, h) = (width + bar, height.max(96));
    let mut buffer = vec![0u8; (w * h * 3) as usize];
    for y in 0..height {
        for x in 0..width {
            let i = (y * width + x) as usize;
            let c = if scale.mismatch.is_some_and(|m| m[i]) {
                MISMATCH
            } else if per_pixel[i].is_nan() {
                [0, 0, 0]
            } else {
                heat(per_pixel[i] / scale.max)
            };
            let o = ((y * w + x) * 3) as usize;
            buffer[o..o + 3].copy_from_slice(&c);
        }
    }
    // The bar fills the upper part; the legend for coverage mismatches sits below it.
    let (x0, y0, y1) = (width + 8, 8u32, h - 40);
    for y in y0..y1 {
        let t = 1.0 - (y - y0) as f64 / (y1 - y0 - 1) as f64;
        let c = heat(t);
        for x in x0..x0 + 16 {
            let o = ((y * w + x) * 3) as usize;
            buffer[o..o + 3].copy_from_slice(&c);
        }
    }
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (w, h)).into_drawing_area();
        let style = TextStyle::from(("sans-serif", 12).into_font()).color(&WHITE);
        let label = |text: String, y: i32| {
            root.draw(&Text::new(text, ((x0 + 20) as i32, y), style.clone()))
                .map_err(|e| e.to_string())
        };
        label(format!("{}+ {}", scale.max, scale.unit), y0 as i32)?;
        label(format!("{}", scale.max / 2.0), ((y0 + y1) / 2) as i32 - 6)?;
        label("0".into(), y1 as i32 - 12)?;
        if scale.mismatch.is_some() {
            let legend =
                TextStyle::from(("sans-serif", 11).into_font()).color(&RGBColor(255, 0, 255));
            for (i, text) in ["magenta: only one", "covers the pixel"].iter().enumerate() {
                root.draw(&Text::new(
                    *text,
                    ((width + 4) as i32, (h - 34 + 13 * i as u32) as i32),
                    legend.clone(),
                ))
                .map_err(|e| e.to_string())?;
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    image::save_buffer(path, &buffer, w, h, image::ColorType::Rgb8)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heat_scale_runs_blue_to_red() {
        let low = heat(0.0);
        let high = heat(1.0);
        assert!(low[2] > low[0] && high[0] > high[2]);
        assert_eq!(heat(2.0), high);
    }
}
