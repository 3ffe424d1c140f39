use super::encode::encode;
use super::write::{dds_bytes, ktx2_bytes};
use super::*;
use crate::model::block::decode_bc4_channel;
use crate::model::texture::{TexelFormat, TextureData};
use crate::test_dir::TempDir;

/// A smooth height field with a cliff, `w` x `h`, in [0, 1].
fn heights(w: u32, h: u32) -> TextureData {
    let values: Vec<f32> = (0..h)
        .flat_map(|j| {
            (0..w).map(move |i| {
                let (x, y) = (i as f32 / w as f32, j as f32 / h as f32);
                let base = 0.5 + 0.4 * (7.0 * x).sin() * (5.0 * y).cos();
                if i > w / 2 {
                    base * 0.3
                } else {
                    base
                }
            })
        })
        .collect();
    TextureData::from_heights(w, h, &values, "field")
}

fn rgba(w: u32, h: u32) -> TextureData {
    let data = (0..w * h)
        .flat_map(|t| [(t * 7) as u8, (t * 13) as u8, 200, 255])
        .collect();
    TextureData::rgba8(w, h, data, true, "colour")
}

#[test]
fn bc4_heights_stay_within_a_block_s_range_over_14_plus_rounding() {
    // 37 x 21: partial blocks at both edges.
    let map = heights(37, 21);
    let image = encode(&map, BlockCodec::Bc4, false).unwrap();
    let decoded = decode_bc4_channel(BlockCodec::Bc4, 37, 21, &image.data).unwrap();
    let source = map.heights().unwrap();
    let (w, h) = (37usize, 21usize);
    for by in 0..h.div_ceil(4) {
        for bx in 0..w.div_ceil(4) {
            let texels: Vec<usize> = (by * 4..(by * 4 + 4).min(h))
                .flat_map(|j| (bx * 4..(bx * 4 + 4).min(w)).map(move |i| j * w + i))
                .collect();
            let (lo, hi) = texels.iter().fold((1f32, 0f32), |(lo, hi), &t| {
                (lo.min(source[t]), hi.max(source[t]))
            });
            // The 8-bit input (half a step), the 8-bit endpoints (half a step each) and the
            // interpolation's half interval.
            let bound = (hi - lo) / 14.0 + 1.5 / 255.0;
            for &t in &texels {
                let e = (decoded[t] - source[t]).abs();
                assert!(
                    e <= bound,
                    "texel {t}: error {e} over {bound} (range {lo}..{hi})"
                );
            }
        }
    }
}

#[test]
fn encoded_chains_round_trip_through_ktx2_and_dds() {
    let dir = TempDir::new("block", "round_trip");
    for codec in BlockCodec::ALL {
        let map = match codec {
            BlockCodec::Bc4 => heights(20, 12),
            _ => rgba(20, 12),
        };
        let image = encode(&map, codec, true).unwrap();
        // 20x12, 10x6, 5x3, 2x1, 1x1.
        assert_eq!(image.levels, 5);
        for (name, bytes) in [
            ("ktx2", ktx2_bytes(&image, false)),
            ("dds", dds_bytes(&image, false)),
        ] {
            let back = parse(&bytes).unwrap_or_else(|e| panic!("{codec:?} {name}: {e}"));
            assert_eq!(back, image, "{codec:?} {name}");
            assert_eq!(dimensions(&bytes), Some((20, 12)));
            let path = dir.0.join(format!("{}.{name}", codec.name()));
            std::fs::write(&path, &bytes).unwrap();
            let kind = match codec {
                BlockCodec::Bc4 => MapKind::Height,
                BlockCodec::Bc5 => MapKind::Normal,
                _ => MapKind::Colour,
            };
            let t = crate::formats::image::load_map(&path, kind, 4096).unwrap();
            assert_eq!((t.width, t.height), (20, 12));
            assert_eq!(crate::formats::image::dimensions(&path), Some((20, 12)));
        }
    }
}

#[test]
fn a_bc4_height_map_s_heights_are_its_decoded_level_0() {
    let map = heights(16, 8);
    let image = encode(&map, BlockCodec::Bc4, true).unwrap();
    let dir = TempDir::new("block", "heights");
    let path = dir.0.join("h.ktx2");
    std::fs::write(&path, ktx2_bytes(&image, false)).unwrap();
    let t = crate::formats::image::load_map(&path, MapKind::Height, 4096).unwrap();
    assert_eq!(t.format.levels(), 1, "the height map keeps one level");
    let decoded = decode_bc4_channel(BlockCodec::Bc4, 16, 8, &image.data).unwrap();
    assert_eq!(t.heights().unwrap(), decoded);
    let rounded: Vec<u16> = decoded
        .iter()
        .map(|&h| (f64::from(h) * 65535.0).round() as u16)
        .collect();
    assert_eq!(t.heights_u16().unwrap(), rounded);
}

#[test]
fn bad_files_are_errors_that_say_why() {
    let image = encode(&rgba(8, 8), BlockCodec::Bc7, true).unwrap();
    let ktx2 = ktx2_bytes(&image, true);
    let dds = dds_bytes(&image, true);
    let reason = |bytes: &[u8]| parse(bytes).unwrap_err();
    // Truncated anywhere: the header, the index, the data.
    for cut in [10, 60, 100, ktx2.len() - 1] {
        assert!(parse(&ktx2[..cut]).is_err(), "ktx2 cut at {cut}");
    }
    for cut in [3, 50, 140, dds.len() - 1] {
        assert!(parse(&dds[..cut]).is_err(), "dds cut at {cut}");
    }
    // A header that lies about the level count: 5 levels for an 8x8 image (at most 4).
    let mut lying = dds.clone();
    lying[28..32].copy_from_slice(&5u32.to_le_bytes());
    assert!(
        reason(&lying).contains("does not fit"),
        "{}",
        reason(&lying)
    );
    // A header that lies about the size: the data does not match it.
    let mut wide = dds.clone();
    wide[16..20].copy_from_slice(&16u32.to_le_bytes());
    assert!(
        reason(&wide).contains("bytes of texel data"),
        "{}",
        reason(&wide)
    );
    // An unsupported format: BC2 under DXT3.
    let mut bc2 = dds.clone();
    bc2[84..88].copy_from_slice(b"DXT3");
    assert!(reason(&bc2).contains("DXT3"), "{}", reason(&bc2));
    // A malformed data format descriptor (a texel block dimension of 255, which the ktx2
    // crate's parser cannot hold) does not matter: the header's format is what is read.
    let mut dfd = ktx2.clone();
    let at = u32::from_le_bytes(dfd[48..52].try_into().unwrap()) as usize + 16;
    dfd[at] = 255;
    assert_eq!(parse(&dfd).unwrap(), image);
    // KTX2 of an uncompressed format (R8G8B8A8_UNORM = 37).
    let mut plain = ktx2.clone();
    plain[12..16].copy_from_slice(&37u32.to_le_bytes());
    assert!(parse(&plain).is_err());
    // A codec that does not suit the role names the file, the codec and what the role takes.
    let dir = TempDir::new("block", "bad");
    let path = dir.0.join("colour.ktx2");
    std::fs::write(&path, &ktx2).unwrap();
    let e = crate::formats::image::load_map(&path, MapKind::Height, 4096)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("colour.ktx2") && e.contains("BC7") && e.contains("BC4"),
        "{e}"
    );
    let e = crate::formats::image::load_map(&path, MapKind::Colour, 4)
        .unwrap_err()
        .to_string();
    assert!(e.contains("device limit"), "{e}");
}

#[test]
fn a_map_is_encoded_once_then_read_from_the_cache_and_a_bad_file_is_encoded_again() {
    use super::cache::{compressed_in, Origin};
    let dir = TempDir::new("block", "cache");
    let cache = dir.0.join("bc");
    let map = rgba(24, 16);
    let (first, origin) = compressed_in(Some(&cache), map.clone(), MapKind::Colour).unwrap();
    assert_eq!(origin, Origin::Encoded);
    assert_eq!(
        first.format,
        TexelFormat::Block {
            codec: BlockCodec::Bc7,
            srgb: true,
            levels: 5
        }
    );
    let (again, origin) = compressed_in(Some(&cache), map.clone(), MapKind::Colour).unwrap();
    assert_eq!((origin, &again.data), (Origin::Cached, &first.data));
    // Another role of the same texels is another file: a normal map is BC5.
    let (normal, origin) = compressed_in(Some(&cache), map.clone(), MapKind::Normal).unwrap();
    assert_eq!(origin, Origin::Encoded);
    assert!(matches!(
        normal.format,
        TexelFormat::Block {
            codec: BlockCodec::Bc5,
            ..
        }
    ));
    // A damaged file is encoded again, and replaced.
    let files: Vec<_> = std::fs::read_dir(&cache)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    assert_eq!(files.len(), 2);
    for f in &files {
        std::fs::write(f, b"DDS damaged").unwrap();
    }
    let (_, origin) = compressed_in(Some(&cache), map.clone(), MapKind::Colour).unwrap();
    assert_eq!(origin, Origin::Encoded);
    let (_, origin) = compressed_in(Some(&cache), map, MapKind::Colour).unwrap();
    assert_eq!(origin, Origin::Cached);
    // A file already block-compressed is kept as it is.
    let (kept, origin) = compressed_in(Some(&cache), first.clone(), MapKind::Colour).unwrap();
    assert_eq!((origin, kept), (Origin::AsIs, first));
}

#[test]
fn a_bad_file_s_error_names_it() {
    let image = encode(&rgba(8, 8), BlockCodec::Bc3, true).unwrap();
    let dir = TempDir::new("block", "named");
    let cases = [
        ("truncated.ktx2", ktx2_bytes(&image, false)[..90].to_vec()),
        ("truncated.dds", dds_bytes(&image, false)[..150].to_vec()),
        ("lying.dds", {
            let mut d = dds_bytes(&image, false);
            d[12..16].copy_from_slice(&64u32.to_le_bytes());
            d
        }),
    ];
    for (name, bytes) in cases {
        let path = dir.0.join(name);
        std::fs::write(&path, bytes).unwrap();
        let e = crate::formats::image::load_map(&path, MapKind::Colour, 4096)
            .unwrap_err()
            .to_string();
        assert!(e.contains(name) && e.contains("block-compressed"), "{e}");
    }
    // A packed height and a mask come from BC3's alpha; BC7's alpha is not BC4-coded.
    let path = dir.0.join("packed.dds");
    std::fs::write(&path, dds_bytes(&image, false)).unwrap();
    let h = crate::formats::image::load_height_from_alpha(&path, 4096).unwrap();
    assert_eq!(
        h.heights_u16().unwrap(),
        vec![65535; 64],
        "opaque alpha is the top"
    );
    let mask = crate::formats::image::load_mask(&path, 4096).unwrap();
    assert_eq!(mask.values, vec![255; 64]);
    let bc7 = encode(&rgba(8, 8), BlockCodec::Bc7, true).unwrap();
    std::fs::write(&path, dds_bytes(&bc7, false)).unwrap();
    let e = crate::formats::image::load_height_from_alpha(&path, 4096).unwrap_err();
    assert!(e.to_string().contains("BC3"), "{e}");
}

#[test]
fn compressed_normal_and_height_maps_show_the_conventions_their_sources_show() {
    use crate::formats::convention::{agreement, Probe};
    let set = crate::surface::texgen::by_name("bricks", 64).unwrap();
    let as_block = |map: &TextureData, codec| {
        let image = encode(map, codec, false).unwrap();
        TextureData {
            format: TexelFormat::Block {
                codec,
                srgb: false,
                levels: 1,
            },
            data: image.data,
            ..map.clone()
        }
    };
    let plain = agreement(
        &Probe::of(&set.normal, true).unwrap(),
        &Probe::of(&set.height, false).unwrap(),
    )
    .unwrap();
    let compressed = agreement(
        &Probe::of(&as_block(&set.normal, BlockCodec::Bc5), true).unwrap(),
        &Probe::of(&as_block(&set.height, BlockCodec::Bc4), false).unwrap(),
    )
    .unwrap();
    assert!(plain.detected().is_some());
    assert_eq!(compressed.detected(), plain.detected());
    // A BC7 normal map has no decoder here: no probe, no verdict.
    assert!(Probe::of(&as_block(&set.normal, BlockCodec::Bc7), true).is_none());
}
