//! DDS files (the `ddsfile` crate parses them): a BC1, BC3, BC4, BC5 or BC7 image and its levels,
//! under a DX10 header's DXGI format or a legacy four-character code (DXT1, DXT5, ATI1/BC4U,
//! ATI2/BC5U).

use super::{checked, BlockImage};
use crate::model::block::BlockCodec;
use ddsfile::{Dds, DxgiFormat, FourCC};

pub fn is_dds(bytes: &[u8]) -> bool {
    bytes.starts_with(b"DDS ")
}

/// The DXGI formats read and written, with their codec and whether they are sRGB.
const FORMATS: [(BlockCodec, bool, DxgiFormat); 8] = [
    (BlockCodec::Bc1, false, DxgiFormat::BC1_UNorm),
    (BlockCodec::Bc1, true, DxgiFormat::BC1_UNorm_sRGB),
    (BlockCodec::Bc3, false, DxgiFormat::BC3_UNorm),
    (BlockCodec::Bc3, true, DxgiFormat::BC3_UNorm_sRGB),
    (BlockCodec::Bc4, false, DxgiFormat::BC4_UNorm),
    (BlockCodec::Bc5, false, DxgiFormat::BC5_UNorm),
    (BlockCodec::Bc7, false, DxgiFormat::BC7_UNorm),
    (BlockCodec::Bc7, true, DxgiFormat::BC7_UNorm_sRGB),
];

/// The codec of a DXGI format, and whether it is an sRGB one.
pub fn codec_of(format: DxgiFormat) -> Option<(BlockCodec, bool)> {
    super::codec_in(&FORMATS, &format)
}

/// The DXGI format a codec is written as.
pub fn format_of(codec: BlockCodec, srgb: bool) -> DxgiFormat {
    super::format_in(&FORMATS, codec, srgb)
}

/// The codec of a legacy four-character code.
fn codec_of_fourcc(code: u32) -> Option<BlockCodec> {
    Some(match code {
        FourCC::DXT1 => BlockCodec::Bc1,
        FourCC::DXT5 => BlockCodec::Bc3,
        FourCC::ATI1 | FourCC::BC4_UNORM => BlockCodec::Bc4,
        FourCC::ATI2 => BlockCodec::Bc5,
        _ => return None,
    })
}

fn fourcc_text(code: u32) -> String {
    code.to_le_bytes()
        .iter()
        .map(|&b| if b.is_ascii_graphic() { b as char } else { '?' })
        .collect()
}

pub fn dimensions(bytes: &[u8]) -> Option<(u32, u32)> {
    let dds = Dds::read(bytes).ok()?;
    Some((dds.get_width(), dds.get_height()))
}

pub fn parse(bytes: &[u8]) -> Result<BlockImage, String> {
    let dds = Dds::read(bytes).map_err(|e| format!("not a valid DDS file: {e}"))?;
    let codec = match (&dds.header10, &dds.header.spf.fourcc) {
        (Some(h10), _) => {
            if h10.array_size > 1 {
                return Err(format!("it is an array of {} images", h10.array_size));
            }
            codec_of(h10.dxgi_format)
                .ok_or_else(|| {
                    format!(
                        "its format {:?} is not BC1, BC3, BC4, BC5 or BC7",
                        h10.dxgi_format
                    )
                })?
                .0
        }
        (None, Some(FourCC(code))) => codec_of_fourcc(*code).ok_or_else(|| {
            format!(
                "its format `{}` is not DXT1, DXT5, ATI1, BC4U or ATI2 (BC1, BC3, BC4, BC5; BC7 \
                 needs a DX10 header)",
                fourcc_text(*code)
            )
        })?,
        (None, None) => {
            return Err("it is not block-compressed (no four-character code)".into());
        }
    };
    if dds.get_depth() > 1 {
        return Err(format!("it is a volume of depth {}", dds.get_depth()));
    }
    let cubemap = dds.header.caps2.contains(ddsfile::Caps2::CUBEMAP);
    if cubemap {
        return Err("it is a cube map".into());
    }
    let levels = dds.get_num_mipmap_levels().max(1);
    checked(dds.get_width(), dds.get_height(), codec, levels, dds.data)
}
