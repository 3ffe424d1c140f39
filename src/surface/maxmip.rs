//! The max-height mip hierarchy of a height map, read by the `maxmip` technique
//! (`glsl/include/maxmip.glsl`): built on the CPU when a material whose technique reads it is loaded,
//! shared by every material that reads the same height map (its `TextureKey::HeightBounds`).
//!
//! It is conservative for the bilinear field of docs/architecture.md (section 5), the one the
//! oracle intersects. In grid coordinates `x = u * W - 0.5`, `y = v * H - 0.5`, level 0 node
//! `(i, j)` is the cell between the four texel centres `(i, j)`, `(i + 1, j)`, `(i, j + 1)`,
//! `(i + 1, j + 1)` (indices modulo the size: the last column's cell wraps onto the first), where
//! the field is one bilinear patch and so never above the largest of those four texels. That
//! maximum is its bound. Node `(a, b)` of level `k` covers the cells
//! `[a * 2^k, (a + 1) * 2^k) x [b * 2^k, (b + 1) * 2^k)` and its bound is the maximum of its four
//! children. A non-power-of-two map's cell grid is padded up to the next power of two per axis with
//! the field's lowest height, which never raises a bound; the traversal clips every node at the
//! tile's edge (`x = W`, `y = H`), so it never walks into the padding.
//!
//! Stored as `Rgba16UnormChain` (the bounds are texel values, so exactly representable), a full mip
//! chain of `next_pow2(W) x next_pow2(H)`, level `k` being `max(1, P >> k)` per axis as Vulkan
//! sizes mips. A level-0 texel holds its cell's four corner texels (r: `(i, j)`, g: `(i + 1, j)`,
//! b: `(i, j + 1)`, a: `(i + 1, j + 1)`; their largest is the bound) and a texel above level 0 its
//! bound in every channel, so the shader reads one texel per visit at any level: the bound is the
//! largest channel, and at level 0 the channels are the patch. Four times the memory of one
//! channel, for one read per visit instead of two (the bound, then the cell's texels).

use crate::model::texture::{TexelFormat, TextureData};

/// A max-height hierarchy: `levels[k]` is row-major, `level_size(k)` texels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MaxMip {
    /// The height map's size (the tile, in cells).
    pub field: [u32; 2],
    /// Level 0's size: the field's size padded to powers of two.
    pub padded: [u32; 2],
    /// Bounds as raw `u16` heights, per level.
    pub levels: Vec<Vec<u16>>,
    /// Level 0's cells' corner texels (`(i, j)`, `(i + 1, j)`, `(i, j + 1)`, `(i + 1, j + 1)`,
    /// wrapped), row-major over the padded size; padding cells hold the lowest height.
    pub corners: Vec<[u16; 4]>,
}

impl MaxMip {
    /// Builds the hierarchy of a `width` x `height` map of raw `u16` heights (row-major, row 0 first).
    ///
    /// # Panics
    /// If the size is zero or `texels.len() != width * height`.
    pub fn build(width: u32, height: u32, texels: &[u16]) -> MaxMip {
        let (padded, levels) = bound_levels(width, height, texels);
        let (w, h) = (width as usize, height as usize);
        let pw = padded[0] as usize;
        let lowest = texels.iter().copied().min().unwrap_or(0);
        let at = |i: usize, j: usize| texels[(j % h) * w + i % w];
        let mut corners = vec![[lowest; 4]; pw * padded[1] as usize];
        for j in 0..h {
            for i in 0..w {
                corners[j * pw + i] = [at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)];
            }
        }
        MaxMip {
            field: [width, height],
            padded,
            levels,
            corners,
        }
    }

    /// The hierarchy of an `R16Unorm` height texture; `None` for other formats.
    pub fn of_texture(texture: &TextureData) -> Option<MaxMip> {
        let texels = texture.heights_u16()?;
        Some(MaxMip::build(texture.width, texture.height, &texels))
    }

    /// Texels of level `k`.
    pub fn level_size(&self, k: u32) -> [u32; 2] {
        level_size(self.padded, k)
    }

    /// The bound of node `(a, b)` at level `k`, as a height in [0, 1].
    pub fn bound(&self, k: u32, a: u32, b: u32) -> f64 {
        let [w, _] = self.level_size(k);
        f64::from(self.levels[k as usize][(b * w + a) as usize]) / 65535.0
    }

    /// As an `Rgba16UnormChain` texture (every level, level 0 first: the corners, then the bounds
    /// in every channel), for upload.
    pub fn to_texture(&self, label: impl Into<String>) -> TextureData {
        let above = self.levels[1..].iter().flatten().map(|&b| [b; 4]);
        TextureData {
            width: self.padded[0],
            height: self.padded[1],
            format: TexelFormat::Rgba16UnormChain {
                levels: self.levels.len() as u32,
            },
            data: self
                .corners
                .iter()
                .copied()
                .chain(above)
                .flatten()
                .flat_map(|t| t.to_le_bytes())
                .collect(),
            label: label.into(),
        }
    }
}

/// The bounds alone of the hierarchy of a `width` x `height` map of raw `u16` heights: the padded
/// size and, per level, row-major, each node's highest height (`MaxMip::levels`), without the
/// cells' corners.
///
/// # Panics
/// If the size is zero or `texels.len() != width * height`.
pub fn bound_levels(width: u32, height: u32, texels: &[u16]) -> ([u32; 2], Vec<Vec<u16>>) {
    assert!(width > 0 && height > 0, "empty height map");
    let (w, h) = (width as usize, height as usize);
    assert_eq!(texels.len(), w * h, "texel count");
    let padded = [width.next_power_of_two(), height.next_power_of_two()];
    let (pw, ph) = (padded[0] as usize, padded[1] as usize);
    let lowest = texels.iter().copied().min().unwrap_or(0);
    let at = |i: usize, j: usize| texels[(j % h) * w + i % w];
    let mut level0 = vec![lowest; pw * ph];
    for j in 0..h {
        for i in 0..w {
            level0[j * pw + i] = at(i, j)
                .max(at(i + 1, j))
                .max(at(i, j + 1))
                .max(at(i + 1, j + 1));
        }
    }
    (padded, reduce_levels(padded, level0, lowest, u16::max))
}

pub(crate) fn level_size(padded: [u32; 2], k: u32) -> [u32; 2] {
    [(padded[0] >> k).max(1), (padded[1] >> k).max(1)]
}

/// The full chain of a quadtree over a `padded` (powers of two) level 0: each node of a level
/// combines its four children, with `outside` standing in for children beyond a smaller axis.
pub(crate) fn reduce_levels<T: Copy>(
    padded: [u32; 2],
    level0: Vec<T>,
    outside: T,
    combine: fn(T, T) -> T,
) -> Vec<Vec<T>> {
    let mut levels = vec![level0];
    let count = 32 - padded[0].max(padded[1]).leading_zeros();
    for k in 1..count {
        let [cw, ch] = level_size(padded, k - 1);
        let [nw, nh] = level_size(padded, k);
        let child = &levels[k as usize - 1];
        let get = |i: u32, j: u32| {
            if i < cw && j < ch {
                child[(j * cw + i) as usize]
            } else {
                outside
            }
        };
        let mut next = Vec::with_capacity((nw * nh) as usize);
        for b in 0..nh {
            for a in 0..nw {
                let pair = combine(get(2 * a, 2 * b), get(2 * a + 1, 2 * b));
                let lower = combine(get(2 * a, 2 * b + 1), get(2 * a + 1, 2 * b + 1));
                next.push(combine(pair, lower));
            }
        }
        levels.push(next);
    }
    levels
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::surface::height_field::HeightField;

    /// xorshift64*: deterministic test fields.
    pub(crate) fn random_texels(seed: u64, n: usize) -> Vec<u16> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s ^= s >> 12;
                s ^= s << 25;
                s ^= s >> 27;
                (s.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 48) as u16
            })
            .collect()
    }

    /// Every node's bound is at least the bilinear field at every sample of its footprint (clipped
    /// at the tile), sampled 8 times per cell and on the far edges, wrap-around cells included.
    fn assert_conservative(width: u32, height: u32, seed: u64) {
        let texels = random_texels(seed, (width * height) as usize);
        let mip = MaxMip::build(width, height, &texels);
        let levels = mip.levels.len() as u32;
        assert_footprints_bounded(&mip, &texels, levels, |k, a, b| mip.bound(k, a, b));
    }

    /// `bound(k, a, b)` (a height in [0, 1]) is at least the bilinear field of `texels` at every
    /// sample of node `(a, b)`'s footprint at levels `0..levels` of `mip`'s grid (clipped at the
    /// tile), sampled 8 times per cell and on the far edges, wrap-around cells included.
    pub(crate) fn assert_footprints_bounded(
        mip: &MaxMip,
        texels: &[u16],
        levels: u32,
        bound: impl Fn(u32, u32, u32) -> f64,
    ) {
        let [width, height] = mip.field;
        let field = HeightField::new(
            width as usize,
            height as usize,
            texels.iter().map(|&t| f32::from(t) / 65535.0).collect(),
        );
        let (w, h) = (f64::from(width), f64::from(height));
        let per_cell = 8u32;
        for k in 0..levels {
            let [lw, lh] = mip.level_size(k);
            for b in 0..lh {
                for a in 0..lw {
                    let (x0, y0) = (a << k, b << k);
                    if x0 >= width || y0 >= height {
                        continue; // padding only: the traversal never enters it
                    }
                    let x1 = ((a + 1) << k).min(width);
                    let y1 = ((b + 1) << k).min(height);
                    let bound = bound(k, a, b);
                    for sy in 0..=(y1 - y0) * per_cell {
                        for sx in 0..=(x1 - x0) * per_cell {
                            let x = f64::from(x0) + f64::from(sx) / f64::from(per_cell);
                            let y = f64::from(y0) + f64::from(sy) / f64::from(per_cell);
                            let hf = field.sample((x + 0.5) / w, (y + 0.5) / h);
                            assert!(
                                bound >= hf - 1e-7, // f32 texels against f64 bounds
                                "{width}x{height} level {k} node ({a}, {b}): bound {bound} < field {hf} at ({x}, {y})"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn bounds_hold_over_every_footprint_on_random_fields() {
        assert_conservative(16, 16, 1);
        assert_conservative(32, 8, 2);
    }

    #[test]
    fn bounds_hold_on_non_power_of_two_fields() {
        assert_conservative(12, 10, 3);
        assert_conservative(7, 5, 4);
        assert_conservative(1, 3, 5);
    }

    #[test]
    fn the_wrap_cell_reads_the_first_column_and_row() {
        // Only texel (0, 0) is high: the cells touching it include the last column's and row's.
        let mut texels = vec![0u16; 16];
        texels[0] = 65535;
        let mip = MaxMip::build(4, 4, &texels);
        let high: Vec<(u32, u32)> = (0..4)
            .flat_map(|j| (0..4).map(move |i| (i, j)))
            .filter(|&(i, j)| mip.bound(0, i, j) == 1.0)
            .collect();
        assert_eq!(high, vec![(0, 0), (3, 0), (0, 3), (3, 3)]);
        assert_eq!(mip.bound(2, 0, 0), 1.0);
    }

    #[test]
    fn padding_never_raises_a_bound() {
        let texels: Vec<u16> = (0..6 * 3).map(|k| 1000 + k as u16).collect();
        let mip = MaxMip::build(6, 3, &texels);
        assert_eq!(mip.padded, [8, 4]);
        assert_eq!(mip.levels.len(), 4);
        assert_eq!(mip.level_size(3), [1, 1]);
        // Padded cells hold the lowest height; the top is the highest texel.
        assert_eq!(mip.levels[0][7], 1000);
        assert_eq!(mip.bound(3, 0, 0), f64::from(1000 + 17) / 65535.0);
        let t = mip.to_texture("test");
        assert_eq!(t.data.len(), 8 * (32 + 8 + 2 + 1));
    }

    #[test]
    fn level_zero_holds_each_cells_corners_and_the_levels_above_their_bound() {
        let texels: Vec<u16> = (0..4 * 2).map(|k| 100 * k as u16).collect();
        let mip = MaxMip::build(4, 2, &texels);
        // Cell (3, 1) wraps onto column 0 and row 0.
        assert_eq!(mip.corners[4 + 3], [700, 400, 300, 0]);
        assert_eq!(mip.corners[0], [0, 100, 400, 500]);
        let t = mip.to_texture("test");
        let texel = |k: usize| -> Vec<u16> {
            (0..4)
                .map(|c| u16::from_le_bytes([t.data[8 * k + 2 * c], t.data[8 * k + 2 * c + 1]]))
                .collect()
        };
        assert_eq!(texel(7), vec![700, 400, 300, 0]);
        // Level 1 (2 x 1) starts after level 0's 8 texels: node (0, 0) covers cells 0..2 x 0..2.
        assert_eq!(texel(8), vec![mip.levels[1][0]; 4]);
        assert_eq!(mip.levels[1][0], 600);
    }
}
