//! Loading a material's maps from its `TextureSource`: the project's generated sets, or image files
//! with the conventions the material states (docs/architecture.md, section 5; `assets/README.md`).
//!
//! The renderer loads only what a material's technique reads (docs/architecture.md, section 4): the
//! plan says which maps that is ([`MapNeeds`]), [`keys`] turns a source and its needs into one
//! [`TextureKey`] per map, and [`load_keys`] decodes or generates each distinct key once, in
//! parallel. Equal keys are one texture, so materials that name the same file share it. A map the
//! source lacks has no key: the renderer binds a 1x1 neutral stand-in (white, flat, height 1 = the
//! polygon), so a missing map changes nothing rather than needing a special case in the shaders.
//!
//! [`load`] builds a whole [`TextureSet`] (every map, neutral where missing), for the benchmark's
//! oracle and the tests. Also here: [`real_sets_dir`], the one place that finds the real
//! texture sets in the repository's `assets/`, for tests and scenes that use them.

use crate::formats::block;
use crate::formats::image::{load_height_from_alpha, load_map, load_mask, MapKind};
use crate::model::generated_sets;
use crate::model::maps::MapNeeds;
use crate::model::maps::MapRole;
use crate::model::material::{HeightKind, TextureFiles, TextureSource};
use crate::model::texture::{TexelFormat, TextureData};
use crate::surface::cone_cache;
use crate::surface::maxmip::MaxMip;
use crate::surface::packed_maxmip::PackedBounds;
use crate::surface::texgen::{self, TextureSet};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// What one texture is made from. Two materials whose maps have equal keys share one texture.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum TextureKey {
    /// An image file converted for `kind`.
    File { path: PathBuf, kind: MapKind },
    /// A colour map (white where `None`) whose alpha comes from the mask file `mask`.
    MaskedColour {
        colour: Option<PathBuf>,
        mask: PathBuf,
    },
    /// The height in the alpha channel of a packed normal+height file.
    PackedHeight { path: PathBuf },
    /// One map of a generated set.
    Generated {
        set: String,
        size: u32,
        role: MapRole,
    },
    /// The max-height hierarchy built from the height map `height` (shared like it).
    HeightBounds { height: Box<TextureKey> },
    /// The packed bounds of the hierarchy of the height map `height` (shared like it).
    PackedBounds { height: Box<TextureKey> },
    /// The relaxed cone map built from the height map `height` (shared like it).
    ConeMap { height: Box<TextureKey> },
    /// The averaged mip chain built from the height map `height` (shared like it).
    HeightMips { height: Box<TextureKey> },
    /// The map `source` block-compressed by its role (`formats::block::cache`).
    Compressed { source: Box<TextureKey> },
}

impl TextureKey {
    /// What the texture is, for messages and reports: a file path or `bricks 256 normal`.
    pub fn describe(&self) -> String {
        match self {
            TextureKey::File { path, .. } => path.display().to_string(),
            TextureKey::MaskedColour {
                colour: Some(colour),
                mask,
            } => format!("{} with alpha from {}", colour.display(), mask.display()),
            TextureKey::MaskedColour { colour: None, mask } => {
                format!("white with alpha from {}", mask.display())
            }
            TextureKey::PackedHeight { path } => format!("{} (alpha)", path.display()),
            TextureKey::Generated { set, size, role } => {
                format!("generated {set} {size}x{size} {}", role.name())
            }
            TextureKey::HeightBounds { height } => {
                format!("max-height mips of {}", height.describe())
            }
            TextureKey::PackedBounds { height } => {
                format!("packed bounds of {}", height.describe())
            }
            TextureKey::ConeMap { height } => format!("cone map of {}", height.describe()),
            TextureKey::HeightMips { height } => {
                format!("averaged mips of {}", height.describe())
            }
            TextureKey::Compressed { source } => {
                let kind = source.kind().unwrap_or(MapKind::Colour);
                let codec = block::cache::codec_for(kind).0;
                format!("{} as {}", source.describe(), codec.name())
            }
        }
    }

    /// What the texture is read as; `None` for the derived maps.
    pub fn kind(&self) -> Option<MapKind> {
        match self {
            TextureKey::File { kind, .. } => Some(*kind),
            TextureKey::MaskedColour { .. } => Some(MapKind::Colour),
            TextureKey::PackedHeight { .. } => Some(MapKind::Height),
            TextureKey::Generated { role, .. } => match role {
                MapRole::Colour | MapRole::Emissive => Some(MapKind::Colour),
                MapRole::Normal => Some(MapKind::Normal),
                MapRole::Height => Some(MapKind::Height),
                MapRole::Specular | MapRole::Ao => Some(MapKind::Linear),
                MapRole::MetalRoughness => Some(MapKind::Data),
                MapRole::HeightBounds | MapRole::HeightMips | MapRole::PackedBounds => None,
            },
            TextureKey::Compressed { source } => source.kind(),
            TextureKey::HeightBounds { .. }
            | TextureKey::PackedBounds { .. }
            | TextureKey::ConeMap { .. }
            | TextureKey::HeightMips { .. } => None,
        }
    }

    /// This key drawn block-compressed: a map wrapped, a derived map built from its compressed
    /// height map.
    fn compressed(self) -> TextureKey {
        let wrap = |height: Box<TextureKey>| Box::new(height.compressed());
        match self {
            TextureKey::HeightBounds { height } => TextureKey::HeightBounds {
                height: wrap(height),
            },
            TextureKey::PackedBounds { height } => TextureKey::PackedBounds {
                height: wrap(height),
            },
            TextureKey::ConeMap { height } => TextureKey::ConeMap {
                height: wrap(height),
            },
            TextureKey::HeightMips { height } => TextureKey::HeightMips {
                height: wrap(height),
            },
            TextureKey::Compressed { .. } => self,
            source => TextureKey::Compressed {
                source: Box::new(source),
            },
        }
    }
}

/// Per role, the key of the map `source` has for it among those `needs` asks for; `None` where the
/// source has no such map or it is not needed (the renderer binds the neutral stand-in).
pub fn keys(
    source: &TextureSource,
    needs: &MapNeeds,
) -> [(MapRole, Option<TextureKey>); MapRole::ALL.len()] {
    MapRole::ALL.map(|role| {
        let key = if needs.reads(role) {
            let key = key_of(source, role);
            let key = match key {
                // A split view of maxmip and cone binds the hierarchy (maxmip's answer is exact).
                Some(TextureKey::HeightBounds { height }) if !needs.height_bounds => {
                    Some(TextureKey::ConeMap { height })
                }
                key => key,
            };
            key.map(|k| if needs.compressed { k.compressed() } else { k })
        } else {
            None
        };
        (role, key)
    })
}

/// The maps `source` has that `needs` does not ask for: what the plan leaves unloaded (the derived
/// height bounds are not a map a source has, so never listed).
pub fn unread(source: &TextureSource, needs: &MapNeeds) -> Vec<(MapRole, TextureKey)> {
    MapRole::ALL
        .into_iter()
        .filter(|role| !needs.reads(*role) && !role.is_derived())
        .filter_map(|role| key_of(source, role).map(|key| (role, key)))
        .collect()
}

fn key_of(source: &TextureSource, role: MapRole) -> Option<TextureKey> {
    if role.is_derived() {
        return key_of(source, MapRole::Height).map(|height| {
            let height = Box::new(height);
            match role {
                MapRole::HeightBounds => TextureKey::HeightBounds { height },
                MapRole::PackedBounds => TextureKey::PackedBounds { height },
                _ => TextureKey::HeightMips { height },
            }
        });
    }
    let files = match source {
        TextureSource::Generated { name, size } => {
            if matches!(role, MapRole::MetalRoughness | MapRole::Emissive) {
                return None;
            }
            let optional = matches!(role, MapRole::Specular | MapRole::Ao);
            return (!optional || generated_sets::has_ao_specular(name)).then(|| {
                TextureKey::Generated {
                    set: name.clone(),
                    size: *size,
                    role,
                }
            });
        }
        TextureSource::Files(files) => files,
    };
    let file =
        |path: &Option<PathBuf>, kind| path.clone().map(|path| TextureKey::File { path, kind });
    match role {
        MapRole::Colour => match &files.alpha {
            Some(mask) => Some(TextureKey::MaskedColour {
                colour: files.colour.clone(),
                mask: mask.clone(),
            }),
            None => file(&files.colour, MapKind::Colour),
        },
        MapRole::Normal => file(&files.normal, MapKind::Normal),
        MapRole::Height => match files.height_kind {
            HeightKind::Height => file(&files.height, MapKind::Height),
            HeightKind::Depth => file(&files.height, MapKind::Depth),
            HeightKind::NormalAlpha => files
                .normal
                .clone()
                .map(|path| TextureKey::PackedHeight { path }),
        },
        MapRole::Specular => file(&files.specular, MapKind::Linear),
        MapRole::Ao => file(&files.ao, MapKind::Linear),
        MapRole::MetalRoughness => file(&files.metal_roughness, MapKind::Data),
        MapRole::Emissive => file(&files.emissive, MapKind::Colour),
        MapRole::HeightBounds | MapRole::HeightMips | MapRole::PackedBounds => {
            unreachable!("derived above")
        }
    }
}

/// What building the cone maps of one [`load_keys_counted`] took.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConeStats {
    /// Building them or reading them from the cache (wall time).
    pub seconds: f64,
    pub built: u32,
    pub cached: u32,
}

/// Loads every key: each file decoded once, each generated set generated once, on all cores.
/// `max_size` is the device's largest image side. Results are in the order of `keys`; an error
/// names the file (the caller knows which material and map asked for it).
pub fn load_keys(keys: &[TextureKey], max_size: u32) -> Vec<Result<TextureData, String>> {
    load_keys_counted(keys, max_size).0
}

/// [`load_keys`], and what its cone maps took.
pub fn load_keys_counted(
    keys: &[TextureKey],
    max_size: u32,
) -> (Vec<Result<TextureData, String>>, ConeStats) {
    // Generated sets make all their maps at once: one job per set, the files one job each.
    let mut sets: BTreeMap<(&str, u32), Vec<usize>> = BTreeMap::new();
    let mut files = Vec::new();
    let mut bounds = Vec::new();
    let mut compressed = Vec::new();
    for (i, key) in keys.iter().enumerate() {
        match key {
            TextureKey::Generated { set, size, .. } => {
                sets.entry((set, *size)).or_default().push(i)
            }
            TextureKey::HeightBounds { .. }
            | TextureKey::PackedBounds { .. }
            | TextureKey::ConeMap { .. }
            | TextureKey::HeightMips { .. } => bounds.push(i),
            TextureKey::Compressed { .. } => compressed.push(i),
            _ => files.push(i),
        }
    }
    let mut results: Vec<Option<Result<TextureData, String>>> = keys.iter().map(|_| None).collect();
    for ((name, size), users) in sets {
        match generate(name, size, max_size) {
            Ok(mut set) => {
                for i in users {
                    let TextureKey::Generated { role, .. } = &keys[i] else {
                        unreachable!("grouped as generated")
                    };
                    results[i] = Some(take_map(&mut set, *role, name));
                }
            }
            Err(e) => users
                .into_iter()
                .for_each(|i| results[i] = Some(Err(e.clone()))),
        }
    }
    for (i, result) in on_all_cores(&files, |i| load_file_key(&keys[i], max_size)) {
        results[i] = Some(result);
    }
    let mut cones = ConeStats::default();
    if !compressed.is_empty() {
        let sources: Vec<TextureKey> = compressed
            .iter()
            .map(|&i| match &keys[i] {
                TextureKey::Compressed { source } => source.as_ref().clone(),
                _ => unreachable!("grouped as compressed"),
            })
            .collect();
        let (maps, source_cones) = load_keys_counted(&sources, max_size);
        cones.seconds += source_cones.seconds;
        // Each source map is taken once, by the job that encodes it.
        let maps: Vec<_> = maps
            .into_iter()
            .map(|m| std::sync::Mutex::new(Some(m)))
            .collect();
        let encode = |k: usize| {
            let map = maps[k].lock().expect("no encoder panics").take();
            let map = map.expect("each source is encoded once");
            let kind = sources[k].kind().unwrap_or(MapKind::Colour);
            map.and_then(|m| block::cache::compressed(m, kind).map(|(t, _)| t))
        };
        let order: Vec<usize> = (0..compressed.len()).collect();
        for (k, result) in on_all_cores(&order, encode) {
            results[compressed[k]] = Some(result);
        }
    }
    for i in bounds {
        results[i] = Some(load_derived(keys, &results, i, max_size, &mut cones));
    }
    let results = results
        .into_iter()
        .map(|r| r.expect("every key was loaded"))
        .collect();
    (results, cones)
}

/// `work` of every item, on all cores; the results in the order they were done.
fn on_all_cores<T: Send>(items: &[usize], work: impl Fn(usize) -> T + Sync) -> Vec<(usize, T)> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..threads.min(items.len()) {
            scope.spawn(|| loop {
                let n = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(&i) = items.get(n) else { break };
                let result = work(i);
                done.lock().expect("no loader panics").push((i, result));
            });
        }
    });
    done.into_inner().expect("no loader panics")
}

fn generate(name: &str, size: u32, max_size: u32) -> Result<TextureSet, String> {
    if size == 0 || size > max_size {
        return Err(format!(
            "texture_size {size} of generated set `{name}` is outside [1, {max_size}] (this device's limit)"
        ));
    }
    texgen::by_name(name, size).ok_or_else(|| {
        format!(
            "unknown generated texture set `{name}` (have: {})",
            generated_sets::NAMES.join(", ")
        )
    })
}

/// The texture of `keys[i]`, a derived key (the hierarchy, the cone map or the averaged mips),
/// from its height map: the one loaded beside it when `keys` has it, else loaded now.
fn load_derived(
    keys: &[TextureKey],
    loaded: &[Option<Result<TextureData, String>>],
    i: usize,
    max_size: u32,
    cones: &mut ConeStats,
) -> Result<TextureData, String> {
    let (TextureKey::HeightBounds { height }
    | TextureKey::PackedBounds { height }
    | TextureKey::ConeMap { height }
    | TextureKey::HeightMips { height }) = &keys[i]
    else {
        unreachable!("grouped as derived")
    };
    let beside = keys.iter().position(|k| k == height.as_ref());
    let own;
    let map = match beside.and_then(|at| loaded[at].as_ref()) {
        Some(map) => map.as_ref().map_err(String::clone)?,
        None => {
            own = load_keys(std::slice::from_ref(height.as_ref()), max_size)
                .pop()
                .expect("one result per key")?;
            &own
        }
    };
    if let TextureKey::ConeMap { .. } = &keys[i] {
        let texels = map.heights_u16().ok_or("the height map is not 16-bit")?;
        let start = std::time::Instant::now();
        let (cone, origin) = cone_cache::cone_map(map.width, map.height, &texels);
        cones.seconds += start.elapsed().as_secs_f64();
        match origin {
            cone_cache::Origin::Built => cones.built += 1,
            cone_cache::Origin::Cached => cones.cached += 1,
        }
        return Ok(cone.to_texture(&texels, format!("{} cone map", map.label)));
    }
    if let TextureKey::HeightMips { .. } = &keys[i] {
        return crate::surface::height_mips::averaged(map)
            .ok_or_else(|| "the height map is not 16-bit".into());
    }
    // The build takes a second or more on a CPU from 4096 x 2048 texels, where it shows a bar over
    // its three steps (corners, levels, texels).
    let large = u64::from(map.width) * u64::from(map.height) >= 1 << 23;
    let progress = large.then(|| {
        let message = format!("max-height hierarchy of {}", map.label);
        crate::progress::bar(3, message)
    });
    let step = || progress.iter().for_each(|p| p.inc(1));
    let texels = map.heights_u16().ok_or("the height map is not 16-bit")?;
    step();
    // Packed bounds need no cells' corners: built from the heights without them.
    let (texture, what) = if let TextureKey::PackedBounds { .. } = &keys[i] {
        let packed = PackedBounds::of_heights(map.width, map.height, &texels);
        step();
        let label = format!("{} packed bounds", map.label);
        (packed.to_texture(label), "packed bounds are")
    } else {
        let mip = MaxMip::build(map.width, map.height, &texels);
        step();
        let label = format!("{} max-height mips", map.label);
        (mip.to_texture(label), "max-height hierarchy is padded to")
    };
    drop(texels);
    if texture.width.max(texture.height) > max_size {
        return Err(format!(
            "{}: its {what} {}x{}, beyond this device's limit {max_size}",
            map.label, texture.width, texture.height
        ));
    }
    step();
    progress.iter().for_each(|p| p.finish_and_clear());
    Ok(texture)
}

/// Takes map `role` out of a generated set (each role is taken at most once: keys are distinct).
fn take_map(set: &mut TextureSet, role: MapRole, name: &str) -> Result<TextureData, String> {
    let placeholder = || neutral(role);
    let map = match role {
        MapRole::Colour => Some(std::mem::replace(&mut set.colour, placeholder())),
        MapRole::Normal => Some(std::mem::replace(&mut set.normal, placeholder())),
        MapRole::Height => Some(std::mem::replace(&mut set.height, placeholder())),
        MapRole::Specular => set.specular.take(),
        MapRole::Ao => set.ao.take(),
        MapRole::HeightBounds
        | MapRole::HeightMips
        | MapRole::PackedBounds
        | MapRole::MetalRoughness
        | MapRole::Emissive => None,
    };
    map.ok_or_else(|| format!("generated set `{name}` has no {} map", role.name()))
}

/// Decodes a file key; the message names the file (and, for a combined texture, which part).
fn load_file_key(key: &TextureKey, max_size: u32) -> Result<TextureData, String> {
    let text = |e: crate::formats::image::TextureError| e.to_string();
    match key {
        TextureKey::File { path, kind } => load_map(path, *kind, max_size).map_err(text),
        TextureKey::MaskedColour { colour, mask } => {
            let alpha = load_mask(mask, max_size).map_err(|e| format!("alpha mask: {e}"))?;
            let mut texture = match colour {
                Some(path) => load_map(path, MapKind::Colour, max_size).map_err(text)?,
                None => TextureData::rgba8(
                    alpha.width,
                    alpha.height,
                    vec![255; alpha.values.len() * 4],
                    true,
                    mask.display().to_string(),
                ),
            };
            if matches!(texture.format, TexelFormat::Block { .. }) {
                return Err(format!(
                    "{}: a colour map given an alpha mask must be uncompressed (its alpha is \
                     replaced)",
                    texture.label
                ));
            }
            texture.set_alpha(&alpha);
            Ok(texture)
        }
        TextureKey::PackedHeight { path } => load_height_from_alpha(path, max_size)
            .map_err(|e| format!("the normal map's alpha: {e}")),
        TextureKey::Generated { .. }
        | TextureKey::HeightBounds { .. }
        | TextureKey::PackedBounds { .. }
        | TextureKey::ConeMap { .. }
        | TextureKey::HeightMips { .. }
        | TextureKey::Compressed { .. } => {
            unreachable!("generated, derived and compressed keys are not files")
        }
    }
}

/// The CPU maps of `source`, every one of them (neutral where the source has none).
/// `max_size` is the device's largest image side.
pub fn load(source: &TextureSource, max_size: u32) -> Result<TextureSet, String> {
    load_as(source, false, max_size)
}

/// [`load`], block-compressed by role where `compressed` (`texture_compression="bc"`): the set as
/// such a material draws it.
pub fn load_as(
    source: &TextureSource,
    compressed: bool,
    max_size: u32,
) -> Result<TextureSet, String> {
    if let TextureSource::Files(files) = source {
        files.check().map_err(|e| e.to_string())?;
    }
    let needs = MapNeeds {
        compressed,
        ..MapNeeds::ALL
    };
    let roles = keys(source, &needs);
    let wanted: Vec<TextureKey> = roles.iter().filter_map(|(_, k)| k.clone()).collect();
    let mut loaded = load_keys(&wanted, max_size).into_iter();
    let mut maps: BTreeMap<MapRole, TextureData> = BTreeMap::new();
    for (role, key) in roles {
        if key.is_some() {
            let map = loaded
                .next()
                .expect("one result per key")
                .map_err(|e| format!("{} map: {e}", role.name()))?;
            maps.insert(role, map);
        }
    }
    let mut take = |role| maps.remove(&role);
    Ok(TextureSet {
        name: source_name(source),
        colour: take(MapRole::Colour).unwrap_or_else(neutral_colour),
        normal: take(MapRole::Normal).unwrap_or_else(neutral_normal),
        height: take(MapRole::Height).unwrap_or_else(neutral_height),
        specular: take(MapRole::Specular),
        ao: take(MapRole::Ao),
    })
}

/// The neutral stand-in of `role`: what a missing map means.
pub fn neutral(role: MapRole) -> TextureData {
    match role {
        MapRole::Colour => neutral_colour(),
        MapRole::Normal => neutral_normal(),
        MapRole::Height => neutral_height(),
        // One channel like the maps it stands in for; `.r` = 1 (full specular, unoccluded).
        MapRole::Specular | MapRole::Ao => TextureData::grey8(1, 1, vec![255], "neutral data"),
        // The hierarchy of the neutral height map: one level, at the top.
        MapRole::HeightBounds => MaxMip::of_texture(&neutral_height())
            .expect("the neutral height map is 16-bit")
            .to_texture("neutral height bounds"),
        MapRole::PackedBounds => {
            let height = neutral_height();
            let texels = height
                .heights_u16()
                .expect("the neutral height map is 16-bit");
            PackedBounds::of_heights(height.width, height.height, &texels)
                .to_texture("neutral packed bounds")
        }
        MapRole::HeightMips => crate::surface::height_mips::averaged(&neutral_height())
            .expect("the neutral height map is 16-bit"),
        // Roughness and metalness as their factors give them.
        MapRole::MetalRoughness => {
            TextureData::rgba8(1, 1, vec![255; 4], false, "neutral metal-roughness")
        }
        // The emissive colour as it is.
        MapRole::Emissive => neutral_colour(),
    }
}

/// A neutral colour map: white, so the base colour and lighting show as they are.
pub fn neutral_colour() -> TextureData {
    TextureData::solid_rgba8([255, 255, 255, 255], true, "neutral colour")
}

/// A neutral normal map: (0, 0, 1) in either green convention.
pub fn neutral_normal() -> TextureData {
    TextureData::solid_rgba8([128, 128, 255, 255], false, "neutral normal")
}

/// A neutral height map: 1 everywhere, the surface at the polygon (no depth at any height scale).
pub fn neutral_height() -> TextureData {
    TextureData::from_heights(1, 1, &[1.0], "neutral height")
}

/// A short name for messages: the generated set's name, or the folder of the first map file, e.g.
/// `godot-bricks`.
pub fn source_name(source: &TextureSource) -> String {
    match source {
        TextureSource::Generated { name, .. } => name.clone(),
        TextureSource::Files(files) => files_name(files),
    }
}

fn files_name(files: &TextureFiles) -> String {
    files
        .maps()
        .into_iter()
        .find_map(|(_, path)| path)
        .and_then(|p| p.parent())
        .and_then(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "files".into())
}

/// The real texture sets: the repository's `assets/` (see `assets/README.md`).
pub fn real_sets_dir() -> PathBuf {
    crate::formats::shared_data::assets_dir()
}

#[cfg(test)]
#[path = "texture_set_tests.rs"]
mod tests;
