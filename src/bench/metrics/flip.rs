//! FLIP (NVIDIA's perceptual image difference, LDR) per pixel, its mean, and its heat map: the
//! image error of the scene benchmark, whole picture and per material. The metric itself is the
//! `nv-flip` crate (the reference C++ implementation, vendored and compiled by its build script);
//! this module gives it RGBA8 pictures and writes the map with FLIP's own magma colours.

use std::path::Path;

/// FLIP per pixel (0 = identical, 1 = maximal) of two RGBA8 sRGB images of `width` x `height`,
/// at the default viewing conditions (67 pixels per degree), rows top to bottom.
pub fn flip_map(reference: &[u8], test: &[u8], width: u32, height: u32) -> Vec<f32> {
    let rgb = |rgba: &[u8]| -> Vec<u8> {
        rgba.chunks_exact(4)
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect()
    };
    let reference = nv_flip::FlipImageRgb8::with_data(width, height, &rgb(reference));
    let test = nv_flip::FlipImageRgb8::with_data(width, height, &rgb(test));
    nv_flip::flip(reference, test, nv_flip::DEFAULT_PIXELS_PER_DEGREE).to_vec()
}

/// The mean of `map` over the pixels `keep` accepts (0 when none).
pub fn mean_where(map: &[f32], keep: impl Fn(usize) -> bool) -> f64 {
    let (sum, n) = map
        .iter()
        .enumerate()
        .filter(|(i, _)| keep(*i))
        .fold((0.0, 0usize), |(s, n), (_, v)| (s + *v as f64, n + 1));
    if n == 0 {
        0.0
    } else {
        sum / n as f64
    }
}

/// Writes `map` as a PNG in FLIP's magma colours (black = 0, light yellow = 1).
pub fn write_flip_map(path: &Path, map: &[f32], width: u32, height: u32) -> Result<(), String> {
    let values = nv_flip::FlipImageFloat::with_data(width, height, map);
    let rgb = values.apply_color_lut(&nv_flip::magma_lut()).to_vec();
    image::save_buffer(path, &rgb, width, height, image::ColorType::Rgb8)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform(rgb: [u8; 3], n: usize) -> Vec<u8> {
        (0..n).flat_map(|_| [rgb[0], rgb[1], rgb[2], 255]).collect()
    }

    /// CIELAB of linear sRGB `c` (D65 white of linear (1,1,1) = L 100), then FLIP's Hunt
    /// adjustment (a and b scaled by L / 100).
    fn hunt_lab(c: [f64; 3]) -> [f64; 3] {
        // FLIP's linear sRGB to XYZ matrix, rows.
        let m = [
            [
                10135552.0 / 24577794.0,
                8788810.0 / 24577794.0,
                4435075.0 / 24577794.0,
            ],
            [
                2613072.0 / 12288897.0,
                8788810.0 / 12288897.0,
                887015.0 / 12288897.0,
            ],
            [
                1425312.0 / 73733382.0,
                8788810.0 / 73733382.0,
                70074185.0 / 73733382.0,
            ],
        ];
        let xyz = |c: [f64; 3]| m.map(|r| r[0] * c[0] + r[1] * c[1] + r[2] * c[2]);
        let (v, white) = (xyz(c), xyz([1.0; 3]));
        let d: f64 = 6.0 / 29.0;
        let f = |t: f64| match t > d.powi(3) {
            true => t.cbrt(),
            false => t / (3.0 * d * d) + 4.0 / 29.0,
        };
        let [fx, fy, fz] = [0, 1, 2].map(|i| f(v[i] / white[i]));
        let l = 116.0 * fy - 16.0;
        [
            l,
            0.01 * l * 500.0 * (fx - fy),
            0.01 * l * 200.0 * (fy - fz),
        ]
    }

    fn hyab(a: [f64; 3], b: [f64; 3]) -> f64 {
        (a[0] - b[0]).abs() + ((a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    #[test]
    fn identical_images_have_zero_flip() {
        let a: Vec<u8> = (0..32 * 24)
            .flat_map(|i| [(i % 256) as u8, (i / 7 % 256) as u8, 30, 255])
            .collect();
        let map = flip_map(&a, &a, 32, 24);
        assert_eq!(map.len(), 32 * 24);
        assert!(map.iter().all(|v| *v == 0.0));
    }

    /// Black against white, both uniform: the spatial filters keep a uniform image, the feature
    /// term is 0, so FLIP is the colour term alone, known in closed form: the HyAB distance (100)
    /// over the largest one (green to blue), each to the power 0.7, mapped with FLIP's
    /// pc = 0.4, pt = 0.95.
    #[test]
    fn black_against_white_is_the_known_value() {
        let qc = 0.7;
        let cmax = hyab(hunt_lab([0.0, 1.0, 0.0]), hunt_lab([0.0, 0.0, 1.0])).powf(qc);
        let e = hyab(hunt_lab([0.0; 3]), hunt_lab([1.0; 3])).powf(qc);
        let (pc, pt) = (0.4, 0.95);
        let expected = match e < pc * cmax {
            true => e * pt / (pc * cmax),
            false => pt + (e - pc * cmax) / (cmax - pc * cmax) * (1.0 - pt),
        };
        let map = flip_map(&uniform([0; 3], 256), &uniform([255; 3], 256), 16, 16);
        for v in &map {
            assert!(
                (*v as f64 - expected).abs() < 1e-3,
                "{v} against {expected}"
            );
        }
        assert!((mean_where(&map, |_| true) - expected).abs() < 1e-3);
        assert_eq!(mean_where(&map, |_| false), 0.0);
    }
}
