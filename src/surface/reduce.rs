//! A map at a coarser level of its mip chain: each texel the mean of a `factor x factor` block of
//! the map (the blocks at the right and bottom edge hold what is left where a side is not a
//! multiple of `factor`), colour averaged in linear light as the GPU's sRGB mip blits average it.
//! For the plain formats the decoders make (RGBA8, R8, R16).

use crate::model::texture::{TexelFormat, TextureData};

/// `map` reduced by `factor` (1 gives a copy); `None` for a format the decoders do not make.
pub fn reduced(map: &TextureData, factor: u32) -> Option<TextureData> {
    let (channels, bytes) = match map.format {
        TexelFormat::Rgba8Srgb | TexelFormat::Rgba8Unorm => (4, 1),
        TexelFormat::R8Unorm => (1, 1),
        TexelFormat::R16Unorm => (1, 2),
        _ => return None,
    };
    let srgb = map.format == TexelFormat::Rgba8Srgb;
    let factor = factor.max(1);
    let (w, h) = (map.width, map.height);
    let (rw, rh) = (w.div_ceil(factor), h.div_ceil(factor));
    let read = |texel: usize, c: usize| -> f64 {
        let at = (texel * channels + c) * bytes;
        match bytes {
            2 => f64::from(u16::from_le_bytes([map.data[at], map.data[at + 1]])) / 65535.0,
            _ if srgb && c < 3 => SRGB_TO_LINEAR[map.data[at] as usize],
            _ => f64::from(map.data[at]) / 255.0,
        }
    };
    let mut data = Vec::with_capacity((rw * rh) as usize * channels * bytes);
    let mut sums = vec![0.0f64; rw as usize * channels];
    for by in 0..rh {
        sums.fill(0.0);
        let rows = by * factor..((by + 1) * factor).min(h);
        let count_y = rows.len() as f64;
        for y in rows {
            for x in 0..w {
                let texel = (y * w + x) as usize;
                let out = (x / factor) as usize * channels;
                for c in 0..channels {
                    sums[out + c] += read(texel, c);
                }
            }
        }
        for bx in 0..rw {
            let count_x = (((bx + 1) * factor).min(w) - bx * factor) as f64;
            for c in 0..channels {
                let mean = sums[bx as usize * channels + c] / (count_x * count_y);
                match bytes {
                    2 => data.extend(((mean * 65535.0).round() as u16).to_le_bytes()),
                    _ if srgb && c < 3 => data.push((linear_to_srgb(mean) * 255.0).round() as u8),
                    _ => data.push((mean * 255.0).round() as u8),
                }
            }
        }
    }
    Some(TextureData {
        width: rw,
        height: rh,
        format: map.format,
        data,
        label: map.label.clone(),
    })
}

/// The sRGB transfer function's inverse per 8-bit code.
static SRGB_TO_LINEAR: std::sync::LazyLock<[f64; 256]> = std::sync::LazyLock::new(|| {
    std::array::from_fn(|i| {
        let c = i as f64 / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    })
});

fn linear_to_srgb(l: f64) -> f64 {
    if l <= 0.0031308 {
        12.92 * l
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_average_and_edges_keep_what_is_left() {
        // 5 x 3 heights reduced by 2: blocks of 2 x 2, 1 x 2 at the right, 2 x 1 and 1 x 1 below.
        let heights: Vec<u16> = (0..15).map(|i| i * 1000).collect();
        let map = TextureData::from_u16(5, 3, heights.into_iter(), "h".into());
        let r = reduced(&map, 2).unwrap();
        assert_eq!((r.width, r.height), (3, 2));
        let mean = |v: &[u16]| {
            (v.iter().map(|&x| f64::from(x)).sum::<f64>() / v.len() as f64).round() as u16
        };
        let expected = [
            mean(&[0, 1000, 5000, 6000]),
            mean(&[2000, 3000, 7000, 8000]),
            mean(&[4000, 9000]),
            mean(&[10000, 11000]),
            mean(&[12000, 13000]),
            14000,
        ];
        assert_eq!(r.heights_u16().unwrap(), expected);
        assert_eq!(reduced(&map, 1).unwrap(), map);
    }

    #[test]
    fn colour_averages_in_linear_light_and_alpha_as_it_is() {
        // Black and white sRGB average to linear 0.5, which sRGB encodes as 188; alpha 0 and 255 to 128.
        let texels = vec![0, 0, 0, 0, 255, 255, 255, 255];
        let colour = TextureData::rgba8(2, 1, texels.clone(), true, "c");
        assert_eq!(reduced(&colour, 2).unwrap().data, [188, 188, 188, 128]);
        let linear = TextureData::rgba8(2, 1, texels, false, "n");
        assert_eq!(reduced(&linear, 2).unwrap().data, [128, 128, 128, 128]);
        let grey = TextureData::grey8(2, 2, vec![10, 20, 30, 40], "g");
        assert_eq!(reduced(&grey, 4).unwrap().data, [25]);
    }
}
