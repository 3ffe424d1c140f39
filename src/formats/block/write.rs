//! Writes a [`BlockImage`] as a KTX2 file (header, level index, the data format descriptor the
//! `ktx2` crate builds for the format, a `KTXwriter` entry, the levels smallest first, each aligned
//! to its block size, as the KTX 2.0 specification lays them out) or as a DDS file with a DX10
//! header (`ddsfile`).

use super::BlockImage;
use ktx2::dfd;

/// The KTX2 file of `image`; `srgb` picks the sRGB form of a colour codec.
pub fn ktx2_bytes(image: &BlockImage, srgb: bool) -> Vec<u8> {
    let format = super::ktx2::format_of(image.codec, srgb);
    let (basic, type_size) =
        dfd::Basic::from_format(format).expect("the ktx2 crate describes every BC format");
    let dfd_block = dfd::Block::Basic(basic).to_vec();
    let dfd_length = 4 + dfd_block.len();
    let mut kvd = Vec::new();
    let entry = format!("KTXwriter\0tmtechs {}\0", env!("CARGO_PKG_VERSION"));
    kvd.extend((entry.len() as u32).to_le_bytes());
    kvd.extend(entry.as_bytes());
    while kvd.len() % 4 != 0 {
        kvd.push(0);
    }
    let levels = image.levels as usize;
    let index_end = ktx2::Header::LENGTH + levels * ktx2::LevelIndex::LENGTH;
    let dfd_offset = index_end;
    let kvd_offset = dfd_offset + dfd_length;
    let align = image.codec.block_bytes();
    let mut offset = kvd_offset + kvd.len();
    // Level k's place in `image.data`, and its place in the file: smallest level first.
    let spans = level_spans(image);
    let mut placed = vec![(0usize, 0usize); levels];
    for k in (0..levels).rev() {
        offset = offset.next_multiple_of(align);
        placed[k] = (offset, spans[k].1);
        offset += spans[k].1;
    }
    let header = ktx2::Header {
        format: Some(format),
        type_size,
        pixel_width: image.width,
        pixel_height: image.height,
        pixel_depth: 0,
        layer_count: 0,
        face_count: 1,
        level_count: image.levels,
        supercompression_scheme: None,
        index: ktx2::Index {
            dfd_byte_offset: dfd_offset as u32,
            dfd_byte_length: dfd_length as u32,
            kvd_byte_offset: kvd_offset as u32,
            kvd_byte_length: kvd.len() as u32,
            sgd_byte_offset: 0,
            sgd_byte_length: 0,
        },
    };
    let mut out = Vec::with_capacity(offset);
    out.extend(header.as_bytes());
    for &(at, length) in &placed {
        let entry = ktx2::LevelIndex {
            byte_offset: at as u64,
            byte_length: length as u64,
            uncompressed_byte_length: length as u64,
        };
        out.extend(entry.as_bytes());
    }
    out.extend((dfd_length as u32).to_le_bytes());
    out.extend(dfd_block);
    out.extend(kvd);
    for k in (0..levels).rev() {
        out.resize(placed[k].0, 0);
        let (start, length) = spans[k];
        out.extend_from_slice(&image.data[start..start + length]);
    }
    out
}

/// The DDS file of `image` (a DX10 header with its DXGI format).
pub fn dds_bytes(image: &BlockImage, srgb: bool) -> Vec<u8> {
    use ddsfile::{AlphaMode, D3D10ResourceDimension, Dds, NewDxgiParams};
    let format = super::dds::format_of(image.codec, srgb);
    let mut dds = Dds::new_dxgi(NewDxgiParams {
        height: image.height,
        width: image.width,
        depth: None,
        format,
        mipmap_levels: Some(image.levels),
        array_layers: None,
        caps2: None,
        is_cubemap: false,
        resource_dimension: D3D10ResourceDimension::Texture2D,
        alpha_mode: AlphaMode::Unknown,
    })
    .expect("ddsfile sizes every BC format");
    dds.data = image.data.clone();
    let mut out = Vec::new();
    dds.write(&mut out).expect("writing to memory");
    out
}

/// Each level's (start, length) in `image.data`.
fn level_spans(image: &BlockImage) -> Vec<(usize, usize)> {
    let mut start = 0;
    (0..image.levels)
        .map(|k| {
            let w = (image.width >> k).max(1);
            let h = (image.height >> k).max(1);
            let length = image.codec.level_bytes(w, h);
            let span = (start, length);
            start += length;
            span
        })
        .collect()
}
