//! Block-compressed texels (BC1, BC3, BC4, BC5, BC7): their block sizes, a chain's layout, and the
//! one decode the CPU needs, BC4's (a height map's, and BC3's alpha), made as the Khronos Data
//! Format Specification defines it (section "BC4"), in real arithmetic: an interpolated value
//! `((8 - i) r0 + (i - 1) r1) / 7` stays that fraction of 255, not an 8-bit rounding of it.

/// The block codecs tmtechs loads and writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BlockCodec {
    /// RGB with a 1-bit alpha, 8 bytes a block.
    Bc1,
    /// BC1's colour with a BC4-coded alpha, 16 bytes.
    Bc3,
    /// One channel, two 8-bit endpoints and 3-bit indices, 8 bytes.
    Bc4,
    /// Two BC4 channels (red, green), 16 bytes: a tangent-space normal's x and y.
    Bc5,
    /// RGBA in one of eight modes, 16 bytes.
    Bc7,
}

impl BlockCodec {
    pub const ALL: [BlockCodec; 5] = [
        BlockCodec::Bc1,
        BlockCodec::Bc3,
        BlockCodec::Bc4,
        BlockCodec::Bc5,
        BlockCodec::Bc7,
    ];

    /// Bytes of one 4x4 block.
    pub fn block_bytes(self) -> usize {
        match self {
            BlockCodec::Bc1 | BlockCodec::Bc4 => 8,
            BlockCodec::Bc3 | BlockCodec::Bc5 | BlockCodec::Bc7 => 16,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            BlockCodec::Bc1 => "BC1",
            BlockCodec::Bc3 => "BC3",
            BlockCodec::Bc4 => "BC4",
            BlockCodec::Bc5 => "BC5",
            BlockCodec::Bc7 => "BC7",
        }
    }

    /// Bytes of a `width` x `height` level: whole blocks, a partial block at the edges counting whole.
    pub fn level_bytes(self, width: u32, height: u32) -> usize {
        width.div_ceil(4) as usize * height.div_ceil(4) as usize * self.block_bytes()
    }

    /// Bytes of the first `levels` levels of a chain from `width` x `height`, each level
    /// `max(1, side >> k)` a side.
    pub fn chain_bytes(self, width: u32, height: u32, levels: u32) -> usize {
        (0..levels)
            .map(|k| self.level_bytes((width >> k).max(1), (height >> k).max(1)))
            .sum()
    }
}

/// The number of levels of a full chain from `width` x `height` down to 1 x 1.
pub fn full_chain_levels(width: u32, height: u32) -> u32 {
    32 - width.max(height).max(1).leading_zeros()
}

/// The 16 values of a BC4 block (8 bytes: red_0, red_1, then 16 3-bit indices, texel (x, y) of
/// the block at bit `3 (4 y + x)`), texel `4 y + x` at index `4 y + x`, in [0, 1].
pub fn decode_bc4_block(block: &[u8]) -> [f32; 16] {
    let (r0, r1) = (f64::from(block[0]), f64::from(block[1]));
    let bits = block[2..8]
        .iter()
        .rev()
        .fold(0u64, |acc, &b| (acc << 8) | u64::from(b));
    let value = |code: u64| -> f64 {
        let i = code as f64;
        match code {
            0 => r0,
            1 => r1,
            _ if r0 > r1 => ((8.0 - i) * r0 + (i - 1.0) * r1) / 7.0,
            2..=5 => ((6.0 - i) * r0 + (i - 1.0) * r1) / 5.0,
            6 => 0.0,
            _ => 255.0,
        }
    };
    std::array::from_fn(|t| (value((bits >> (3 * t)) & 7) / 255.0) as f32)
}

/// One channel of level 0 of a chain of `codec` blocks, decoded: BC4's red, or BC3's alpha (its
/// first 8 bytes a block, coded as BC4); row 0 first. `None` for a codec whose channel is not
/// BC4-coded.
pub fn decode_bc4_channel(
    codec: BlockCodec,
    width: u32,
    height: u32,
    data: &[u8],
) -> Option<Vec<f32>> {
    if !matches!(codec, BlockCodec::Bc4 | BlockCodec::Bc3) {
        return None;
    }
    decode_bc4_blocks(codec, 0, width, height, data)
}

/// The red and green channels of level 0 of a BC5 chain (each a BC4 block: red's first), decoded.
pub fn decode_bc5(width: u32, height: u32, data: &[u8]) -> Option<[Vec<f32>; 2]> {
    let red = decode_bc4_blocks(BlockCodec::Bc5, 0, width, height, data)?;
    let green = decode_bc4_blocks(BlockCodec::Bc5, 8, width, height, data)?;
    Some([red, green])
}

/// The BC4-coded channel at byte `offset` of each of level 0's blocks of `codec`.
fn decode_bc4_blocks(
    codec: BlockCodec,
    offset: usize,
    width: u32,
    height: u32,
    data: &[u8],
) -> Option<Vec<f32>> {
    let (w, h) = (width as usize, height as usize);
    let blocks_x = w.div_ceil(4);
    let stride = codec.block_bytes();
    if data.len() < codec.level_bytes(width, height) {
        return None;
    }
    let mut out = vec![0.0; w * h];
    for by in 0..h.div_ceil(4) {
        for bx in 0..blocks_x {
            let at = (by * blocks_x + bx) * stride + offset;
            let values = decode_bc4_block(&data[at..at + 8]);
            for y in 0..4 {
                for x in 0..4 {
                    let (i, j) = (bx * 4 + x, by * 4 + y);
                    if i < w && j < h {
                        out[j * w + i] = values[y * 4 + x];
                    }
                }
            }
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn block(r0: u8, r1: u8, codes: [u8; 16]) -> [u8; 8] {
        let bits = codes
            .iter()
            .enumerate()
            .fold(0u64, |acc, (t, &c)| acc | (u64::from(c) << (3 * t)));
        let mut b = [r0, r1, 0, 0, 0, 0, 0, 0];
        b[2..].copy_from_slice(&bits.to_le_bytes()[..6]);
        b
    }

    #[test]
    fn bc4_interpolates_in_sevenths_or_fifths_with_the_ends() {
        let codes: [u8; 16] = std::array::from_fn(|t| (t % 8) as u8);
        let six = decode_bc4_block(&block(200, 60, codes));
        let expect = |v: f64| (v / 255.0) as f32;
        assert_eq!(six[0], expect(200.0));
        assert_eq!(six[1], expect(60.0));
        assert_eq!(six[2], expect((6.0 * 200.0 + 60.0) / 7.0));
        assert_eq!(six[7], expect((200.0 + 6.0 * 60.0) / 7.0));
        let four = decode_bc4_block(&block(60, 200, codes));
        assert_eq!(four[2], expect((4.0 * 60.0 + 200.0) / 5.0));
        assert_eq!(four[5], expect((60.0 + 4.0 * 200.0) / 5.0));
        assert_eq!((four[6], four[7]), (0.0, 1.0));
        // Not an 8-bit rounding: (6 * 200 + 60) / 7 = 180 exactly, (5 * 200 + 2 * 60) / 7 = 160,
        // but (6 * 201 + 60) / 7 = 180.857...
        let odd = decode_bc4_block(&block(201, 60, codes));
        assert_eq!(odd[2], expect((6.0 * 201.0 + 60.0) / 7.0));
        assert!((odd[2] * 255.0 - 180.857).abs() < 1e-3);
    }

    #[test]
    fn a_channel_is_read_block_by_block_and_cut_at_the_edges() {
        // 6 x 5 texels: 2 x 2 blocks; block (bx, by) holds the constant 10 (bx + 2 by).
        let blocks: Vec<u8> = (0..4)
            .flat_map(|k| block(10 * k as u8, 0, [0; 16]))
            .collect();
        let v = decode_bc4_channel(BlockCodec::Bc4, 6, 5, &blocks).unwrap();
        assert_eq!(v.len(), 30);
        let at = |i: usize, j: usize| (v[j * 6 + i] * 255.0).round() as u32;
        assert_eq!([at(0, 0), at(5, 0), at(0, 4), at(5, 4)], [0, 10, 20, 30]);
        assert_eq!(
            decode_bc4_channel(BlockCodec::Bc4, 6, 5, &blocks[..31]),
            None
        );
        assert_eq!(decode_bc4_channel(BlockCodec::Bc7, 4, 4, &[0; 16]), None);
    }

    #[test]
    fn chains_count_whole_blocks_per_level() {
        assert_eq!(BlockCodec::Bc4.level_bytes(5, 3), 2 * 8);
        assert_eq!(BlockCodec::Bc7.level_bytes(1, 1), 16);
        // 8x4: 2 blocks, 4x2: 1, 2x1: 1, 1x1: 1.
        assert_eq!(full_chain_levels(8, 4), 4);
        assert_eq!(BlockCodec::Bc1.chain_bytes(8, 4, 4), 5 * 8);
    }
}
