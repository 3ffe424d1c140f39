//! Tests of `texture_set`: file sets with neutral fallbacks and errors that name the file, and the
//! real sets in `assets/` loaded with the conventions their README gives, checked against
//! each other: the height field's slope must agree in sign with the normal map.

use super::*;
use crate::formats::convention::{self, correlation, Probe};
use crate::model::generated_sets;
use crate::model::maps::MapNeeds;
use crate::model::maps::MapRole;
use crate::model::material::NormalY;
use crate::model::texture::TexelFormat;
use crate::permutation::Technique;
use std::path::Path;

const MAX: u32 = 16384;

fn files(dir: &Path, colour: &str, normal: &str, height: &str, kind: HeightKind) -> TextureFiles {
    let path = |name: &str| (!name.is_empty()).then(|| dir.join(name));
    TextureFiles {
        colour: path(colour),
        normal: path(normal),
        height: path(height),
        height_kind: kind,
        ..TextureFiles::default()
    }
}

/// Each set of the README, with its conventions: (folder, colour, normal, height, kind, normal_y).
const ASSET_SETS: &[(&str, &str, &str, &str, HeightKind, NormalY)] = &[
    (
        "ambientcg-bricks102",
        "Bricks102_1K-JPG_Color.jpg",
        "Bricks102_1K-JPG_NormalGL.jpg",
        "Bricks102_1K-JPG_Displacement.jpg",
        HeightKind::Height,
        NormalY::Gl,
    ),
    (
        "ambientcg-bricks102",
        "Bricks102_1K-JPG_Color.jpg",
        "Bricks102_1K-JPG_NormalDX.jpg",
        "Bricks102_1K-JPG_Displacement.jpg",
        HeightKind::Height,
        NormalY::Dx,
    ),
    (
        "ambientcg-ground054",
        "Ground054_1K-JPG_Color.jpg",
        "Ground054_1K-JPG_NormalGL.jpg",
        "Ground054_1K-JPG_Displacement.jpg",
        HeightKind::Height,
        NormalY::Gl,
    ),
    (
        "ambientcg-ground054",
        "Ground054_1K-JPG_Color.jpg",
        "Ground054_1K-JPG_NormalDX.jpg",
        "Ground054_1K-JPG_Displacement.jpg",
        HeightKind::Height,
        NormalY::Dx,
    ),
    (
        "bevy-parallax-cube",
        "cube_color.png",
        "cube_normal.png",
        "cube_depth.png",
        HeightKind::Depth,
        NormalY::Gl,
    ),
    (
        "godot-bricks",
        "texture_bricks.jpg",
        "texture_bricks_normal.jpg",
        "texture_bricks_depth.jpg",
        HeightKind::Depth,
        NormalY::Gl,
    ),
    (
        "godot-cheese",
        "texture_cheese_albedo.png",
        "texture_cheese_normal.png",
        "texture_cheese_depth.png",
        HeightKind::Depth,
        NormalY::Gl,
    ),
    (
        "ogre-rockwall",
        "rockwall.tga",
        "rockwall_NH.tga",
        "",
        HeightKind::NormalAlpha,
        NormalY::Gl,
    ),
    (
        "monsterfrog",
        "",
        "monsterfrog_normal_height.png",
        "",
        HeightKind::NormalAlpha,
        NormalY::Gl,
    ),
];

/// Correlations of the normal map's x with `-dh/du` and of its y (times the convention's sign,
/// so +v) with `-dh/dv`, over every normal texel. The height is read as the GPU reads it (the
/// `R16Unorm` values, a depth map already inverted), by the nearest texel where the sizes differ.
fn slope_agreement(set: &TextureSet, normal_y: NormalY) -> (f64, f64) {
    let heights = set.height.heights().expect("R16 heights");
    let (hw, hh) = (set.height.width as usize, set.height.height as usize);
    let h = |i: usize, j: usize| f64::from(heights[(j % hh) * hw + (i % hw)]);
    let sign = match normal_y {
        NormalY::Dx => 1.0,
        NormalY::Gl => -1.0,
    };
    let (nw, nh) = (set.normal.width as usize, set.normal.height as usize);
    let (mut nx, mut ny, mut du, mut dv) = (vec![], vec![], vec![], vec![]);
    for j in 0..nh {
        for i in 0..nw {
            let t = &set.normal.data[(j * nw + i) * 4..][..4];
            nx.push(f64::from(t[0]) / 127.5 - 1.0);
            ny.push(sign * (f64::from(t[1]) / 127.5 - 1.0));
            // The height texel under this normal texel, and central differences around it.
            let (x, y) = (i * hw / nw + hw, j * hh / nh + hh);
            du.push(-(h(x + 1, y) - h(x - 1, y)));
            dv.push(-(h(x, y + 1) - h(x, y - 1)));
        }
    }
    (correlation(&nx, &du), correlation(&ny, &dv))
}

#[test]
fn asset_sets_follow_their_readme_conventions() {
    let root = real_sets_dir();
    for &(folder, colour, normal, height, kind, normal_y) in ASSET_SETS {
        let source = TextureSource::Files(files(&root.join(folder), colour, normal, height, kind));
        let set = load(&source, MAX).unwrap_or_else(|e| panic!("{folder}: {e}"));
        assert_eq!(set.name, folder);
        assert_eq!(set.height.format, TexelFormat::R16Unorm);
        assert_eq!(set.colour.format, TexelFormat::Rgba8Srgb);
        let (x, y) = slope_agreement(&set, normal_y);
        eprintln!("{folder} {normal} ({normal_y:?}, {kind:?}): corr x {x:.3}, y {y:.3}");
        assert!(
            x > 0.3 && y > 0.3,
            "{folder}/{normal}: the normal map disagrees with the {} map under the README's \
             conventions ({normal_y:?}): correlation x {x:.3}, y {y:.3}",
            kind.name()
        );
    }
}

#[test]
fn the_wrong_convention_is_detected() {
    // The check above can fail: declaring a GL map DX flips the y correlation, and reading a
    // depth map as a height flips both.
    let root = real_sets_dir();
    let dir = root.join("godot-bricks");
    let (normal, depth) = ("texture_bricks_normal.jpg", "texture_bricks_depth.jpg");
    let as_depth = load(
        &TextureSource::Files(files(&dir, "", normal, depth, HeightKind::Depth)),
        MAX,
    )
    .unwrap();
    let (_, y) = slope_agreement(&as_depth, NormalY::Dx);
    assert!(y < -0.1, "y {y}");
    let as_height = load(
        &TextureSource::Files(files(&dir, "", normal, depth, HeightKind::Height)),
        MAX,
    )
    .unwrap();
    let (x, y) = slope_agreement(&as_height, NormalY::Gl);
    assert!(x < -0.1 && y < -0.1, "x {x}, y {y}");
}

/// The loader's check (`formats::convention`, on probe grids) on one set as loaded.
fn convention_problem(set: &TextureSet, normal_y: NormalY, kind: HeightKind) -> Option<String> {
    let normal = Probe::of(&set.normal, true).unwrap();
    let height = Probe::of(&set.height, false).unwrap();
    convention::agreement(&normal, &height)
        .unwrap()
        .problem(normal_y, kind)
}

#[test]
fn the_convention_check_passes_every_asset_set_as_declared_and_warns_when_wrong() {
    let root = real_sets_dir();
    let flipped = |y| match y {
        NormalY::Gl => NormalY::Dx,
        NormalY::Dx => NormalY::Gl,
    };
    for &(folder, colour, normal, height, kind, normal_y) in ASSET_SETS {
        let dir = root.join(folder);
        let set = load(
            &TextureSource::Files(files(&dir, colour, normal, height, kind)),
            MAX,
        )
        .unwrap();
        assert_eq!(
            convention_problem(&set, normal_y, kind),
            None,
            "{folder}/{normal}"
        );
        let wrong = convention_problem(&set, flipped(normal_y), kind)
            .unwrap_or_else(|| panic!("{folder}/{normal}: GL/DX swapped says nothing"));
        assert!(wrong.starts_with("normal map looks"), "{wrong}");
        let other = match kind {
            HeightKind::Height => HeightKind::Depth,
            HeightKind::Depth => HeightKind::Height,
            HeightKind::NormalAlpha => continue,
        };
        let set = load(
            &TextureSource::Files(files(&dir, colour, normal, height, other)),
            MAX,
        )
        .unwrap();
        let wrong = convention_problem(&set, normal_y, other)
            .unwrap_or_else(|| panic!("{folder}/{height}: read as {other:?} says nothing"));
        assert!(wrong.contains("map looks like a"), "{wrong}");
    }
}

#[test]
fn missing_maps_are_neutral() {
    let set = load(&TextureSource::Files(TextureFiles::default()), MAX).unwrap();
    assert_eq!(set.colour, neutral_colour());
    assert_eq!(set.normal, neutral_normal());
    assert_eq!(set.height.heights(), Some(vec![1.0]));
    assert!(set.ao.is_none() && set.specular.is_none());
    assert_eq!(set.name, "files");
    // The renderer's stand-ins for grey maps are one channel like the maps, reading 1 in `.r`.
    for role in [MapRole::Specular, MapRole::Ao] {
        let stand_in = neutral(role);
        assert_eq!(
            (stand_in.format, stand_in.data),
            (TexelFormat::R8Unorm, vec![255])
        );
    }
}

#[test]
fn errors_name_the_map_and_the_file() {
    let dir = std::env::temp_dir().join("tmtechs-no-such-set");
    let source = TextureSource::Files(files(&dir, "", "n.png", "", HeightKind::Height));
    let e = load(&source, MAX).expect_err("missing file");
    assert!(e.contains("normal map") && e.contains("n.png"), "{e}");
    let source = TextureSource::Files(files(&dir, "", "", "", HeightKind::NormalAlpha));
    let e = load(&source, MAX).expect_err("normal-alpha without normal");
    assert!(e.contains("normal-alpha"), "{e}");
}

#[test]
fn generated_sets_offer_what_they_generate() {
    for name in generated_sets::NAMES {
        let set = texgen::by_name(name, 4).unwrap();
        let has = generated_sets::has_ao_specular(name);
        assert_eq!(
            (set.ao.is_some(), set.specular.is_some()),
            (has, has),
            "{name}"
        );
    }
}

#[test]
fn only_the_maps_a_technique_reads_get_keys() {
    let dir = Path::new("/sets/x");
    let source = TextureSource::Files(files(dir, "c.png", "n.png", "h.png", HeightKind::Height));
    let mut material = crate::model::material::Material::generated("m", Technique::Normal, "flat");
    material.textures = source.clone();
    let needs = MapNeeds::of(&material);
    let keyed: Vec<MapRole> = keys(&source, &needs)
        .into_iter()
        .filter_map(|(role, key)| key.map(|_| role))
        .collect();
    assert_eq!(keyed, [MapRole::Colour, MapRole::Normal]);
    let unread_roles: Vec<MapRole> = unread(&source, &needs)
        .into_iter()
        .map(|(r, _)| r)
        .collect();
    assert_eq!(unread_roles, [MapRole::Height]);
    material.technique = Technique::Texture;
    let needs = MapNeeds::of(&material);
    assert!(!needs.normal && !needs.height && needs.colour);
    // The alpha test reads the colour map even when its colour is switched off.
    material.params.use_colour_map = false;
    assert!(!MapNeeds::of(&material).colour);
    material.params.alpha_test = true;
    assert!(MapNeeds::of(&material).colour);
}

#[test]
fn shared_files_are_one_key_and_masks_fill_the_alpha() {
    let dir = std::env::temp_dir().join(format!("tmtechs-mask-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let colour = dir.join("c.png");
    image::RgbImage::from_pixel(4, 2, image::Rgb([200, 100, 50]))
        .save(&colour)
        .unwrap();
    let mask = dir.join("m.png");
    image::GrayImage::from_fn(2, 1, |x, _| image::Luma([if x == 0 { 0 } else { 255 }]))
        .save(&mask)
        .unwrap();
    let files = TextureFiles {
        colour: Some(colour.clone()),
        alpha: Some(mask.clone()),
        ..TextureFiles::default()
    };
    let set = load(&TextureSource::Files(files), MAX).unwrap();
    let alpha: Vec<u8> = set.colour.data.chunks_exact(4).map(|t| t[3]).collect();
    // The 2x1 mask stretched over the 4x2 colour map, nearest texel.
    assert_eq!(alpha, [0, 0, 255, 255, 0, 0, 255, 255]);
    assert_eq!(&set.colour.data[..3], &[200, 100, 50]);
    // Two materials naming one file: one key, loaded once.
    let key = TextureKey::File {
        path: colour,
        kind: MapKind::Colour,
    };
    let a = keys(
        &TextureSource::Files(TextureFiles {
            colour: Some(dir.join("c.png")),
            ..TextureFiles::default()
        }),
        &MapNeeds::ALL,
    );
    assert_eq!(a[0].1.as_ref(), Some(&key));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn generated_size_limits() {
    let source = TextureSource::Generated {
        name: "bricks".into(),
        size: 64,
    };
    let e = load(&source, 32).expect_err("above the device limit");
    assert!(e.contains("texture_size 64"), "{e}");
    assert!(load(&source, 64).is_ok());
}

/// White noise at 48 texels: a size that pads to 64.
fn noise_48() -> TextureSource {
    TextureSource::Generated {
        name: "noise".into(),
        size: 48,
    }
}

#[test]
fn height_bounds_are_derived_from_the_height_map_and_checked_against_the_device_limit() {
    let source = noise_48();
    let needs = MapNeeds {
        height: true,
        height_bounds: true,
        ..MapNeeds::default()
    };
    let keys: Vec<TextureKey> = keys(&source, &needs)
        .into_iter()
        .filter_map(|(_, k)| k)
        .collect();
    assert_eq!(keys.len(), 2, "{keys:?}");
    let loaded = load_keys(&keys, 4096);
    let bounds = loaded[1].as_ref().unwrap();
    // 48 pads to 64: 7 levels, 64x64 down to 1x1.
    assert_eq!((bounds.width, bounds.height), (64, 64));
    assert_eq!(bounds.format, TexelFormat::Rgba16UnormChain { levels: 7 });
    // Alone (its height map not loaded beside it) it loads the map itself; padded past the
    // device's limit it is an error that says so.
    assert!(load_keys(&keys[1..], 4096)[0].is_ok());
    let e = load_keys(&keys[1..], 60)[0].clone().unwrap_err();
    assert!(e.contains("beyond this device's limit"), "{e}");
    // Not a map a set has: never listed as unread.
    assert!(unread(&source, &MapNeeds::default())
        .iter()
        .all(|(role, _)| *role != MapRole::HeightBounds));
}

#[test]
fn packed_bounds_have_a_role_of_their_own_a_quarter_of_the_padded_size() {
    let source = noise_48();
    // A split view of maxmip and packed-maxmip needs both derived maps, each at its own role.
    let needs = MapNeeds {
        height: true,
        height_bounds: true,
        packed_bounds: true,
        ..MapNeeds::default()
    };
    let by_role: BTreeMap<MapRole, TextureKey> = keys(&source, &needs)
        .into_iter()
        .filter_map(|(role, key)| key.map(|k| (role, k)))
        .collect();
    assert!(matches!(
        by_role[&MapRole::HeightBounds],
        TextureKey::HeightBounds { .. }
    ));
    let packed = by_role[&MapRole::PackedBounds].clone();
    assert!(
        matches!(packed, TextureKey::PackedBounds { .. }),
        "{packed:?}"
    );
    let texture = load_keys(&[packed], 4096).pop().unwrap().unwrap();
    // 48 pads to 64 cells: 16 x 16 blocks, then 8, 4, 2 and 1 per side.
    assert_eq!((texture.width, texture.height), (16, 16));
    assert_eq!(texture.format, TexelFormat::Rgba32UintChain { levels: 5 });
    assert_eq!(texture.data.len(), 16 * (256 + 64 + 16 + 4 + 1));
}

#[test]
fn compressed_materials_wrap_their_maps_and_build_the_hierarchy_from_the_compressed_height() {
    let dir = Path::new("/sets/x");
    let source = TextureSource::Files(files(dir, "c.png", "n.png", "h.png", HeightKind::Height));
    let mut material = crate::model::material::Material::generated("m", Technique::MaxMip, "flat");
    material.textures = source.clone();
    material.params.texture_compression = crate::model::material_params::TextureCompression::Bc;
    let needs = MapNeeds::of(&material);
    assert!(needs.compressed);
    let by_role: BTreeMap<MapRole, TextureKey> = keys(&source, &needs)
        .into_iter()
        .filter_map(|(role, key)| key.map(|k| (role, k)))
        .collect();
    let file = |name: &str, kind| TextureKey::File {
        path: dir.join(name),
        kind,
    };
    let wrapped = |key: TextureKey| TextureKey::Compressed {
        source: Box::new(key),
    };
    assert_eq!(
        by_role[&MapRole::Colour],
        wrapped(file("c.png", MapKind::Colour))
    );
    assert_eq!(
        by_role[&MapRole::Height],
        wrapped(file("h.png", MapKind::Height))
    );
    assert_eq!(
        by_role[&MapRole::HeightBounds],
        TextureKey::HeightBounds {
            height: Box::new(wrapped(file("h.png", MapKind::Height)))
        }
    );
    assert_eq!(by_role[&MapRole::Height].kind(), Some(MapKind::Height));
    assert!(by_role[&MapRole::Normal]
        .describe()
        .ends_with("n.png as BC5"));
}
