//! `tmtechs compress`: every map a scene's materials have, block-compressed by role into the cache
//! (`cache`) that `texture_compression="bc"` reads, and optionally written out as KTX2 or DDS
//! files; what each took before and after on the GPU.

use super::BlockImage;
use crate::formats::map_kind::MapKind;
use crate::formats::texture_set::{keys, load_keys, TextureKey};
use crate::model::block::full_chain_levels;
use crate::model::maps::{MapNeeds, MapRole};
use crate::model::texture::{TexelFormat, TextureData};
use crate::model::Scene;
use std::path::Path;

/// One compressed map.
#[derive(Clone, Debug)]
pub struct Compressed {
    /// What it was made from (`TextureKey::describe`).
    pub source: String,
    /// The role it is read as (the first, where several materials read it).
    pub role: MapRole,
    pub kind: MapKind,
    pub width: u32,
    pub height: u32,
    pub format: TexelFormat,
    /// GPU bytes as it is drawn uncompressed (with the chain the renderer gives it), and now.
    pub bytes_before: u64,
    pub bytes_after: u64,
    /// The file written for it (`--out`).
    pub written: Option<std::path::PathBuf>,
}

/// The distinct compressed keys of every used material's maps (all a set has, whatever the
/// technique reads), each with the first role it is read as, in a stable order.
pub fn scene_keys(scene: &Scene) -> Vec<(MapRole, TextureKey)> {
    let needs = MapNeeds {
        compressed: true,
        ..MapNeeds::ALL
    };
    let mut all: std::collections::BTreeMap<TextureKey, MapRole> = Default::default();
    for m in scene.used_materials() {
        let source = &scene.materials[m].textures;
        for (role, key) in keys(source, &needs) {
            if let Some(key) = key {
                all.entry(key).or_insert(role);
            }
        }
    }
    all.into_iter().map(|(key, role)| (role, key)).collect()
}

/// Compresses (or reads from the cache) every key, `batch` at a time (each batch on all cores),
/// calling `done` after each; writes the maps into `out` as KTX2 (or DDS with `dds`) when given.
pub fn compress(
    keys: &[(MapRole, TextureKey)],
    max_size: u32,
    out: Option<&Path>,
    dds: bool,
    mut done: impl FnMut(usize),
) -> Result<Vec<Compressed>, String> {
    if let Some(dir) = out {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let batch = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut rows = Vec::new();
    for chunk in keys.chunks(batch) {
        let only_keys: Vec<TextureKey> = chunk.iter().map(|(_, k)| k.clone()).collect();
        for ((role, key), texture) in chunk.iter().zip(load_keys(&only_keys, max_size)) {
            let texture = texture.map_err(|e| format!("{}: {e}", key.describe()))?;
            let kind = key.kind().unwrap_or(MapKind::Colour);
            let written = match out {
                Some(dir) => Some(write_out(dir, key, *role, &texture, dds)?),
                None => None,
            };
            rows.push(Compressed {
                source: key.describe(),
                role: *role,
                kind,
                width: texture.width,
                height: texture.height,
                format: texture.format,
                bytes_before: uncompressed_bytes(kind, texture.width, texture.height),
                bytes_after: texture.byte_len() as u64,
                written,
            });
        }
        done(chunk.len());
    }
    Ok(rows)
}

/// What a map of `kind` takes uncompressed on the GPU: RGBA8 with a chain for colour, normal and
/// metal-roughness maps, R8 with a chain for grey maps, R16 at one level for heights.
pub fn uncompressed_bytes(kind: MapKind, width: u32, height: u32) -> u64 {
    let (texel, chain) = match kind {
        MapKind::Colour | MapKind::Normal | MapKind::Data => (TexelFormat::Rgba8Unorm, true),
        MapKind::Linear => (TexelFormat::R8Unorm, true),
        MapKind::Height | MapKind::Depth => (TexelFormat::R16Unorm, false),
    };
    let levels = if chain {
        full_chain_levels(width, height)
    } else {
        1
    };
    (0..levels)
        .map(|k| texel.level_bytes((width >> k).max(1), (height >> k).max(1)) as u64)
        .sum()
}

/// Writes one map as `DIR/STEM-ROLE.ktx2` (or `.dds`), STEM its source file's (or the generated
/// set's name and size), ROLE the map's (`colour`, `ao`, `metal-roughness`, ...).
fn write_out(
    dir: &Path,
    key: &TextureKey,
    role: MapRole,
    texture: &TextureData,
    dds: bool,
) -> Result<std::path::PathBuf, String> {
    let TexelFormat::Block {
        codec,
        srgb,
        levels,
    } = texture.format
    else {
        return Err(format!("{}: not block-compressed", texture.label));
    };
    let image = BlockImage {
        width: texture.width,
        height: texture.height,
        codec,
        levels,
        data: texture.data.clone(),
    };
    let stem = stem(key);
    let role = role.name();
    let ext = if dds { "dds" } else { "ktx2" };
    let path = dir.join(format!("{stem}-{role}.{ext}"));
    let bytes = if dds {
        super::write::dds_bytes(&image, srgb)
    } else {
        super::write::ktx2_bytes(&image, srgb)
    };
    std::fs::write(&path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(path)
}

fn stem(key: &TextureKey) -> String {
    let of_file = |path: &Path| {
        path.file_stem()
            .map_or("map".into(), |s| s.to_string_lossy().into_owned())
    };
    match key {
        TextureKey::Compressed { source } => stem(source),
        TextureKey::File { path, .. }
        | TextureKey::PackedHeight { path }
        | TextureKey::MaskedColour {
            colour: Some(path), ..
        }
        | TextureKey::MaskedColour {
            colour: None,
            mask: path,
        } => of_file(path),
        TextureKey::Generated { set, size, .. } => format!("{set}-{size}"),
        _ => "map".into(),
    }
}
