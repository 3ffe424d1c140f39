//! The packed bounds of a height map, read by the `packed-maxmip` technique
//! (`glsl/include/packed_maxmip.glsl`): the max-height hierarchy of `surface::maxmip`, each node's
//! bound rounded up to 8 bits and 16 nodes to a texel, so that one read answers a 4 x 4 block of
//! one level's nodes.
//!
//! Texel `(a, b)` of level `k` holds the bounds of the level-`k` nodes `(4a + x, 4b + y)`,
//! `x, y` in `0..4`: component `y` is a row, byte `x` of it (bits `8x..8x + 8`) the node's
//! highest height `h` (16-bit) as `ceil(h * 255 / 65535)`, never below it. Nodes beyond the
//! level's size hold 0 (the walk never enters them: it clips at the tile's edge). Level `k` is
//! `max(1, ceil(P >> k / 4))` per axis for the padded size `P`, which is a Vulkan mip chain of
//! `ceil(P / 4)`; it stops where one texel holds the whole level (the two levels above, of 2 x 2
//! and one node, would add nothing a read of it does not say). Stored as `Rgba32UintChain`: one
//! byte per cell at level 0, a third more for the levels above. The cells' corners are not here:
//! the technique gathers them from the height map.

use super::maxmip::{bound_levels, level_size};
use crate::model::texture::{TexelFormat, TextureData};

/// The bounds of a hierarchy packed 16 to a texel, per level.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PackedBounds {
    /// Level 0's size in texels: the padded cell grid over 4, rounded up.
    pub base: [u32; 2],
    /// Per level, row-major, `level_size(k)` texels of four rows of four 8-bit bounds.
    pub levels: Vec<Vec<[u32; 4]>>,
}

/// A 16-bit height rounded up to 8 bits: the least byte `b` with `b / 255 >= h / 65535`.
pub fn bound_byte(h: u16) -> u8 {
    ((u32::from(h) * 255).div_ceil(65535)) as u8
}

impl PackedBounds {
    /// The packed bounds of a `width` x `height` map of raw `u16` heights, without the cells'
    /// corners a whole `MaxMip` holds (what the technique never reads).
    pub fn of_heights(width: u32, height: u32, texels: &[u16]) -> PackedBounds {
        let (padded, levels) = bound_levels(width, height, texels);
        PackedBounds::from_levels(padded, &levels)
    }

    /// The packed form of the hierarchy's `node_levels` over the `padded` cell grid.
    fn from_levels(padded: [u32; 2], node_levels: &[Vec<u16>]) -> PackedBounds {
        let base = [padded[0].div_ceil(4), padded[1].div_ceil(4)];
        let count = 32 - base[0].max(base[1]).leading_zeros();
        let levels = (0..count)
            .map(|k| {
                let [nw, nh] = level_size(padded, k);
                let [tw, th] = level_size(base, k);
                let nodes = &node_levels[k as usize];
                let byte = |i: u32, j: u32| -> u32 {
                    if i < nw && j < nh {
                        u32::from(bound_byte(nodes[(j * nw + i) as usize]))
                    } else {
                        0
                    }
                };
                let mut texels = Vec::with_capacity((tw * th) as usize);
                for b in 0..th {
                    for a in 0..tw {
                        texels.push(std::array::from_fn(|y| {
                            (0..4).fold(0, |row, x| {
                                row | byte(4 * a + x as u32, 4 * b + y as u32) << (8 * x)
                            })
                        }));
                    }
                }
                texels
            })
            .collect();
        PackedBounds { base, levels }
    }

    /// The bound of node `(i, j)` of level `k` as stored, a height in [0, 1].
    pub fn bound(&self, k: u32, i: u32, j: u32) -> f64 {
        let [w, _] = level_size(self.base, k);
        let texel = self.levels[k as usize][((j / 4) * w + i / 4) as usize];
        f64::from((texel[(j % 4) as usize] >> (8 * (i % 4))) & 255) / 255.0
    }

    /// As an `Rgba32UintChain` texture (every level, level 0 first), for upload.
    pub fn to_texture(&self, label: impl Into<String>) -> TextureData {
        TextureData {
            width: self.base[0],
            height: self.base[1],
            format: TexelFormat::Rgba32UintChain {
                levels: self.levels.len() as u32,
            },
            data: self
                .levels
                .iter()
                .flatten()
                .flatten()
                .flat_map(|c| c.to_le_bytes())
                .collect(),
            label: label.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::maxmip::tests::{assert_footprints_bounded, random_texels};
    use crate::surface::maxmip::MaxMip;
    use crate::surface::texgen;

    /// The packed bounds of a whole hierarchy, to compare with what it holds.
    fn of(mip: &MaxMip) -> PackedBounds {
        PackedBounds::from_levels(mip.padded, &mip.levels)
    }

    /// Every stored bound, packed and the hierarchy's it comes from, is at least the bilinear field
    /// over its node's whole footprint: at the corners of every cell in it (where a bilinear patch
    /// peaks) and at 8 x 8 samples per cell between them, wrap-around cells included. A violation
    /// anywhere fails.
    fn assert_conservative(width: u32, height: u32, texels: &[u16]) {
        let mip = MaxMip::build(width, height, texels);
        assert_holds(&of(&mip), &mip, texels);
    }

    fn assert_holds(packed: &PackedBounds, mip: &MaxMip, texels: &[u16]) {
        let [width, height] = mip.field;
        let at = |i: u32, j: u32| f64::from(texels[((j % height) * width + i % width) as usize]);
        let levels = packed.levels.len() as u32;
        for k in 0..levels {
            let [lw, lh] = mip.level_size(k);
            for (a, b) in (0..lh).flat_map(|b| (0..lw).map(move |a| (a, b))) {
                let (x0, y0) = (a << k, b << k);
                if x0 >= width || y0 >= height {
                    continue; // padding only: the traversal never enters it
                }
                let (packed, exact) = (packed.bound(k, a, b), mip.bound(k, a, b));
                assert!(
                    packed >= exact - 1e-12, // two divisions of one value
                    "{width}x{height} level {k} node ({a}, {b}): packed {packed} below the hierarchy's {exact}"
                );
                let (x1, y1) = (((a + 1) << k).min(width), ((b + 1) << k).min(height));
                for (i, j) in (y0..=y1).flat_map(|j| (x0..=x1).map(move |i| (i, j))) {
                    assert!(
                        exact * 65535.0 >= at(i, j) - 1e-6,
                        "{width}x{height} level {k} node ({a}, {b}): the hierarchy's bound below texel ({i}, {j})"
                    );
                }
            }
        }
        assert_footprints_bounded(mip, texels, levels, |k, a, b| packed.bound(k, a, b));
    }

    fn generated(name: &str, size: u32) -> Vec<u16> {
        texgen::by_name(name, size)
            .unwrap()
            .height
            .heights_u16()
            .unwrap()
    }

    #[test]
    fn packed_and_hierarchy_bounds_hold_on_the_stiff_fields_and_noise() {
        for name in ["spikes", "terraces", "noise", "bricks"] {
            assert_conservative(64, 64, &generated(name, 64));
        }
    }

    #[test]
    fn bounds_hold_on_random_and_non_power_of_two_fields() {
        assert_conservative(16, 16, &random_texels(1, 256));
        assert_conservative(32, 8, &random_texels(2, 256));
        assert_conservative(12, 10, &random_texels(3, 120));
        assert_conservative(7, 5, &random_texels(4, 35));
        assert_conservative(1, 3, &random_texels(5, 3));
    }

    #[test]
    fn built_from_the_heights_they_are_the_hierarchys_packed() {
        for (w, h, seed) in [(48, 48, 6), (12, 10, 7), (1, 3, 8)] {
            let texels = random_texels(seed, (w * h) as usize);
            let whole = of(&MaxMip::build(w, h, &texels));
            assert_eq!(PackedBounds::of_heights(w, h, &texels), whole, "{w}x{h}");
        }
    }

    #[test]
    #[should_panic(expected = "below the hierarchy's")]
    fn a_bound_one_step_too_low_fails_the_check() {
        let texels = generated("spikes", 32);
        let mip = MaxMip::build(32, 32, &texels);
        let mut packed = of(&mip);
        // The highest cell of the first block, one 8-bit step lower.
        let texel = &mut packed.levels[0][0];
        let (row, byte) = (0..16)
            .map(|n| (n / 4, n % 4))
            .max_by_key(|&(y, x)| (texel[y] >> (8 * x)) & 255)
            .unwrap();
        texel[row] -= 1 << (8 * byte);
        assert_holds(&packed, &mip, &texels);
    }

    #[test]
    fn a_byte_is_the_least_that_is_not_below_its_height() {
        for h in 0..=u16::MAX {
            let b = bound_byte(h);
            assert!(u32::from(b) * 65535 >= u32::from(h) * 255, "{h} -> {b}");
            assert!(
                b == 0 || (u32::from(b) - 1) * 65535 < u32::from(h) * 255,
                "{h} -> {b}"
            );
        }
        assert_eq!(bound_byte(0), 0);
        assert_eq!(bound_byte(65535), 255);
        assert_eq!(bound_byte(257), 1);
        assert_eq!(bound_byte(258), 2);
    }

    #[test]
    fn a_texel_holds_a_four_by_four_block_row_by_row() {
        // 8 x 8 cells, each texel its own height: level 0 is 2 x 2 texels of 4 x 4 cells.
        let texels: Vec<u16> = (0..64).map(|k| 257 * k as u16).collect();
        let mip = MaxMip::build(8, 8, &texels);
        let packed = of(&mip);
        assert_eq!(packed.base, [2, 2]);
        // Levels of 2 x 2, then 1 x 1 texels; the chain stops where one texel holds a level.
        assert_eq!(packed.levels.len(), 2);
        for j in 0..8 {
            for i in 0..8 {
                assert_eq!(packed.bound(0, i, j), mip.bound(0, i, j), "cell ({i}, {j})");
            }
        }
        // Texel (1, 0), row 2, byte 3: cell (7, 2).
        let texel = packed.levels[0][1];
        assert_eq!(
            (texel[2] >> 24) & 255,
            u32::from(bound_byte(mip.levels[0][2 * 8 + 7]))
        );
        // Level 1 (4 x 4 nodes) fits one texel whole.
        for j in 0..4 {
            for i in 0..4 {
                assert_eq!(packed.bound(1, i, j), mip.bound(1, i, j), "node ({i}, {j})");
            }
        }
        let t = packed.to_texture("test");
        assert_eq!(t.data.len(), 16 * (4 + 1));
    }
}
