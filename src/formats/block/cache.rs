//! The on-disk cache of block-compressed maps (`texture_compression="bc"`), so that a map is
//! encoded once: each a KTX2 file named by a hash of its decoded texels, their format and size, the
//! codec and [`ENCODING_VERSION`], in [`dir`]: `$TMTECHS_BC_CACHE` if set (empty: no cache), else
//! `$XDG_CACHE_HOME/tmtechs/bc-maps`, else `$HOME/.cache/tmtechs/bc-maps`, owner-only as every
//! tmtechs cache (`surface::disk_cache`). `tmtechs compress` fills it ahead of a run; a file that
//! cannot be read or does not match is encoded again.

use super::encode::encode;
use super::write::ktx2_bytes;
use crate::formats::map_kind::MapKind;
use crate::model::block::BlockCodec;
use crate::model::texture::{TexelFormat, TextureData};
use crate::surface::disk_cache;
use std::path::PathBuf;

/// The environment variable that overrides the cache's folder (an empty value turns it off).
pub const ENV: &str = "TMTECHS_BC_CACHE";

/// Changes whenever the blocks a map encodes to would (the encoder's settings, the chain's filter).
pub const ENCODING_VERSION: u32 = 1;

/// How a compressed map was had.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Origin {
    Encoded,
    Cached,
    /// The file was block-compressed already and is drawn as it is.
    AsIs,
}

/// The cache's folder; `None` when it is turned off or no home is known.
pub fn dir() -> Option<PathBuf> {
    disk_cache::dir(ENV, "bc-maps")
}

/// The codec a map of `kind` is encoded as, and whether it keeps a mip chain: colour and
/// metal-roughness BC7 (the metal-roughness map needs green and blue), normals BC5 (x and y),
/// heights BC4 at one level (the height map has one), grey maps BC4.
pub fn codec_for(kind: MapKind) -> (BlockCodec, bool) {
    match kind {
        MapKind::Colour | MapKind::Data => (BlockCodec::Bc7, true),
        MapKind::Normal => (BlockCodec::Bc5, true),
        MapKind::Height | MapKind::Depth => (BlockCodec::Bc4, false),
        MapKind::Linear => (BlockCodec::Bc4, true),
    }
}

/// The cache key of `map` encoded as `codec`.
pub fn key(map: &TextureData, codec: BlockCodec, mips: bool) -> u64 {
    let mut hash = disk_cache::FNV_START;
    let mut eat = |bytes: &[u8]| hash = disk_cache::fnv1a(hash, bytes);
    eat(&ENCODING_VERSION.to_le_bytes());
    eat(codec.name().as_bytes());
    eat(&[u8::from(mips)]);
    eat(format!("{:?}", map.format).as_bytes());
    eat(&map.width.to_le_bytes());
    eat(&map.height.to_le_bytes());
    disk_cache::fnv1a_words(hash, &map.data)
}

/// `map` (decoded for `kind`) block-compressed: from the cache when it has it, else encoded (and
/// stored). A map that is block-compressed already is returned as it is.
pub fn compressed(map: TextureData, kind: MapKind) -> Result<(TextureData, Origin), String> {
    compressed_in(dir().as_deref(), map, kind)
}

/// [`compressed`] with the cache in `dir` (`None`: no cache).
pub fn compressed_in(
    dir: Option<&std::path::Path>,
    map: TextureData,
    kind: MapKind,
) -> Result<(TextureData, Origin), String> {
    if matches!(map.format, TexelFormat::Block { .. }) {
        return Ok((map, Origin::AsIs));
    }
    let (codec, mips) = codec_for(kind);
    let key = key(&map, codec, mips);
    let path = dir.map(|d| d.join(format!("{key:016x}.ktx2")));
    let srgb = kind == MapKind::Colour;
    let texture = |image: super::BlockImage| TextureData {
        width: image.width,
        height: image.height,
        format: TexelFormat::Block {
            codec,
            srgb,
            levels: image.levels,
        },
        data: image.data,
        label: format!("{} ({})", map.label, codec.name()),
    };
    if let Some(image) = path.as_ref().and_then(|p| read(p, &map, codec)) {
        return Ok((texture(image), Origin::Cached));
    }
    let image = encode(&map, codec, mips)?;
    if let Some(path) = path {
        // Best effort: a read-only or full disk only means encoding again next time.
        let _ = disk_cache::write(&path, &ktx2_bytes(&image, srgb));
    }
    Ok((texture(image), Origin::Encoded))
}

fn read(path: &std::path::Path, map: &TextureData, codec: BlockCodec) -> Option<super::BlockImage> {
    let image = super::parse(&std::fs::read(path).ok()?).ok()?;
    ((image.width, image.height, image.codec) == (map.width, map.height, codec)).then_some(image)
}
