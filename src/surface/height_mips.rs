//! The averaged mip chain of a height map (`mip_lod`): what the parallax searches read when a
//! material asks them to sample at one level of detail per pixel. A copy beside the height map,
//! never in place of it: the height map keeps its single level, the field of docs/architecture.md
//! (section 5) that the oracle intersects, and only materials with `mip_lod` load this.
//!
//! Built on the CPU (each level the mean of 2 x 2 texels of the one below, the last row or
//! column repeated where a side is odd) and uploaded as a chain, like the max-height hierarchy
//! (`surface::maxmip`), rather than blitted: the same result on every device.

use crate::model::texture::{TexelFormat, TextureData};

/// The chain of `height` (a 16-bit map), level 0 the map itself, down to 1 x 1; `None` for any
/// other format.
pub fn averaged(height: &TextureData) -> Option<TextureData> {
    if height.format != TexelFormat::R16Unorm {
        return None;
    }
    let (w, h) = (height.width.max(1), height.height.max(1));
    let mut level = height.heights_u16()?;
    let mut size = [w, h];
    let mut chain = level.clone();
    let mut levels = 1;
    while size[0] > 1 || size[1] > 1 {
        let next = [(size[0] >> 1).max(1), (size[1] >> 1).max(1)];
        let at = |x: u32, y: u32| {
            u32::from(level[(y.min(size[1] - 1) * size[0] + x.min(size[0] - 1)) as usize])
        };
        level = (0..next[1])
            .flat_map(|y| (0..next[0]).map(move |x| (x, y)))
            .map(|(x, y)| {
                let sum = at(2 * x, 2 * y)
                    + at(2 * x + 1, 2 * y)
                    + at(2 * x, 2 * y + 1)
                    + at(2 * x + 1, 2 * y + 1);
                ((sum + 2) / 4) as u16
            })
            .collect();
        chain.extend_from_slice(&level);
        size = next;
        levels += 1;
    }
    Some(TextureData {
        width: w,
        height: h,
        format: TexelFormat::R16UnormChain { levels },
        data: chain.iter().flat_map(|t| t.to_le_bytes()).collect(),
        label: format!("{} averaged mips", height.label),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grey16(w: u32, h: u32, texels: &[u16]) -> TextureData {
        TextureData {
            width: w,
            height: h,
            format: TexelFormat::R16Unorm,
            data: texels.iter().flat_map(|t| t.to_le_bytes()).collect(),
            label: "test".into(),
        }
    }

    fn texels(t: &TextureData) -> Vec<u16> {
        t.data
            .chunks_exact(2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]))
            .collect()
    }

    #[test]
    fn each_level_is_the_mean_of_the_one_below() {
        let chain = averaged(&grey16(2, 2, &[0, 100, 200, 300])).unwrap();
        assert_eq!(chain.format, TexelFormat::R16UnormChain { levels: 2 });
        assert_eq!(texels(&chain), vec![0, 100, 200, 300, 150]);
    }

    #[test]
    fn odd_and_unequal_sides_end_at_one_texel() {
        let chain = averaged(&grey16(3, 1, &[10, 20, 40])).unwrap();
        // 3x1 -> 1x1: the first two texels (the third is dropped, as a GPU's box filter would).
        assert_eq!(chain.format, TexelFormat::R16UnormChain { levels: 2 });
        assert_eq!(texels(&chain), vec![10, 20, 40, 15]);
        let big = averaged(&grey16(8, 2, &[7; 16])).unwrap();
        assert_eq!(big.format, TexelFormat::R16UnormChain { levels: 4 });
        assert!(texels(&big).iter().all(|&t| t == 7));
    }

    #[test]
    fn only_16_bit_maps() {
        assert!(averaged(&TextureData::grey8(1, 1, vec![1], "x")).is_none());
    }
}
