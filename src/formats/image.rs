//! Decoded CPU textures, and loading them from image files (or from images embedded in a model,
//! held in memory by `formats::embedded_images`).
//!
//! This module owns the one in-memory texture type the renderer uploads ([`TextureData`]) and the
//! conversion of whatever a file holds (PNG, JPEG, TGA or BMP; 8 or 16 bits; grey, grey+alpha, RGB,
//! RGBA or a palette) into the few texel formats the shaders sample. Doing every conversion here, once,
//! keeps the GPU side simple: colour maps are always `Rgba8Srgb`, normal maps `Rgba8Unorm`, heights
//! `R16Unorm`, and the other grey data maps (AO, specular) `R8Unorm`: one channel is all the shaders
//! read of them, so storing four would quadruple their memory for nothing.
//!
//! Heights are 16-bit because the parallax searches on the GPU and the exact CPU oracle must see the same
//! quantised field: both read `u16 / 65535`, and a 16-bit source keeps its full precision.
//!
//! Loading never panics on a bad file; every failure is a [`TextureError`] that names the file.

use super::{block, embedded_images};
use crate::model::texture::Mask;
use crate::model::texture::TextureData;
use std::io::Cursor;
use std::path::Path;

use image::{DynamicImage, ImageError, ImageFormat, ImageReader};

pub use super::map_kind::{MapKind, TextureError};

/// Loads an image file and converts it for `kind`.
///
/// `max_size` is the device's largest 2D image dimension; a larger file is an error rather than being
/// shrunk, so that what is measured is what the file holds.
///
/// Heights from a colour file use Rec. 709 luma (the `image` crate's integer weights 0.2126, 0.7152,
/// 0.0722 on 16-bit channels, truncated), which is exact for grey stored as RGB and reasonable for a
/// tinted height map. Grey sources are taken as they are; an alpha channel is ignored. 8-bit values `v`
/// become `v * 257`, 16-bit values are kept exactly. Colour and normal maps are `Rgba8`, linear grey
/// maps `R8`; a 16-bit source is rounded to 8 bits (AO and specular only scale lighting terms, where
/// 1/255 steps do not show, so they do not earn 16 bits).
///
/// A KTX2 or DDS file keeps its blocks (`formats::block::load_map` says which codec suits which
/// role).
pub fn load_map(path: &Path, kind: MapKind, max_size: u32) -> Result<TextureData, TextureError> {
    let bytes = read_bytes(path)?;
    if block::is_block_file(&bytes) {
        return block::load_map(path, &bytes, kind, max_size);
    }
    let image = decode_read(path, &bytes, max_size)?;
    let (width, height) = (image.width(), image.height());
    let label = path.display().to_string();
    Ok(match kind {
        MapKind::Colour => {
            TextureData::rgba8(width, height, image.into_rgba8().into_raw(), true, label)
        }
        MapKind::Normal | MapKind::Data => {
            TextureData::rgba8(width, height, image.into_rgba8().into_raw(), false, label)
        }
        MapKind::Linear => {
            let red = match image {
                DynamicImage::ImageLuma8(grey) => grey.into_raw(),
                other => other.into_rgba8().pixels().map(|p| p.0[0]).collect(),
            };
            TextureData::grey8(width, height, red, label)
        }
        MapKind::Height => {
            let luma = image.into_luma16().into_raw();
            TextureData::from_u16(width, height, luma.into_iter(), label)
        }
        MapKind::Depth => {
            let luma = image.into_luma16().into_raw();
            TextureData::from_u16(width, height, luma.into_iter().map(|d| u16::MAX - d), label)
        }
    })
}

/// Loads the height of a packed normal+height RGBA map from its alpha channel (white = high), as
/// `R16Unorm` (8-bit alpha `a` becomes `a * 257`, 16-bit alpha is kept).
pub fn load_height_from_alpha(path: &Path, max_size: u32) -> Result<TextureData, TextureError> {
    let bytes = read_bytes(path)?;
    if block::is_block_file(&bytes) {
        return block::load_height_from_alpha(path, &bytes, max_size);
    }
    let image = decode_read(path, &bytes, max_size)?;
    if !image.color().has_alpha() {
        return Err(TextureError::NoAlpha { path: path.into() });
    }
    let (width, height) = (image.width(), image.height());
    let rgba = image.into_rgba16().into_raw();
    let alpha = rgba.chunks_exact(4).map(|t| t[3]);
    Ok(TextureData::from_u16(
        width,
        height,
        alpha,
        path.display().to_string(),
    ))
}

/// Loads an alpha mask (MTL `map_d`): the file's alpha channel if it has one, else its grey level
/// (Rec. 709 luma), one byte per texel.
pub fn load_mask(path: &Path, max_size: u32) -> Result<Mask, TextureError> {
    let bytes = read_bytes(path)?;
    if block::is_block_file(&bytes) {
        return block::load_mask(path, &bytes, max_size);
    }
    let image = decode_read(path, &bytes, max_size)?;
    let (width, height) = (image.width(), image.height());
    let values = if image.color().has_alpha() {
        image.into_rgba8().pixels().map(|p| p.0[3]).collect()
    } else {
        image.into_luma8().into_raw()
    };
    Ok(Mask {
        width,
        height,
        values,
    })
}

/// An image file's size from its header alone (no pixels decoded), for estimates made before
/// loading; `None` where the header cannot be read (the decoder reports why when it loads).
pub fn dimensions(path: &Path) -> Option<(u32, u32)> {
    if is_block_path(path) {
        return block::dimensions(&std::fs::read(path).ok()?);
    }
    if let Some(bytes) = embedded_images::bytes(path) {
        let reader = ImageReader::new(Cursor::new(&bytes[..]));
        return reader.with_guessed_format().ok()?.into_dimensions().ok();
    }
    let mut reader = ImageReader::open(path).ok()?;
    if let Ok(format) = ImageFormat::from_path(path) {
        reader.set_format(format);
    }
    reader.with_guessed_format().ok()?.into_dimensions().ok()
}

/// Whether `path` names a KTX2 or DDS file by its extension (for the header-only size and the
/// memory estimate).
pub fn is_block_path(path: &Path) -> bool {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    ext.eq_ignore_ascii_case("ktx2") || ext.eq_ignore_ascii_case("dds")
}

/// A map's bytes: an image held in memory (`formats::embedded_images`) under `path`, else the
/// file's; an empty file is an error.
fn read_bytes(path: &Path) -> Result<std::sync::Arc<[u8]>, TextureError> {
    let bytes: std::sync::Arc<[u8]> = match embedded_images::bytes(path) {
        Some(bytes) => bytes,
        None => std::fs::read(path)
            .map_err(|source| TextureError::Io {
                path: path.into(),
                source,
            })?
            .into(),
    };
    if bytes.is_empty() {
        return Err(TextureError::EmptyFile { path: path.into() });
    }
    Ok(bytes)
}

/// Decodes a map's bytes. The decoders are meant never to panic, but a file is untrusted input and
/// a texture is not worth the whole program: a panic inside one becomes an error naming the file.
fn decode_read(path: &Path, bytes: &[u8], max_size: u32) -> Result<DynamicImage, TextureError> {
    std::panic::catch_unwind(|| decode_bytes(path, bytes, max_size))
        .unwrap_or_else(|_| Err(TextureError::DecoderPanic { path: path.into() }))
}

/// Decodes a file's bytes, checking the size against `max_size` before decoding the pixels.
fn decode_bytes(path: &Path, bytes: &[u8], max_size: u32) -> Result<DynamicImage, TextureError> {
    let image_error = |source: ImageError| match source {
        ImageError::Unsupported(_) => TextureError::Unsupported {
            path: path.into(),
            source,
        },
        _ => TextureError::Decode {
            path: path.into(),
            source,
        },
    };
    // Content decides the format (a mislabelled file still loads); the extension is the fallback for
    // formats without a signature, such as TGA.
    let reader = || {
        let mut reader = ImageReader::new(Cursor::new(bytes));
        if let Ok(format) = ImageFormat::from_path(path) {
            reader.set_format(format);
        }
        reader
            .with_guessed_format()
            .map_err(|source| TextureError::Io {
                path: path.into(),
                source,
            })
    };
    // Only the header is read here, so a huge file is refused before its pixels are allocated.
    let (width, height) = reader()?.into_dimensions().map_err(image_error)?;
    if width == 0 || height == 0 {
        return Err(TextureError::ZeroSize {
            path: path.into(),
            width,
            height,
        });
    }
    if width > max_size || height > max_size {
        return Err(TextureError::TooLarge {
            path: path.into(),
            width,
            height,
            max_size,
        });
    }
    reader()?.decode().map_err(image_error)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::texture::TexelFormat;
    use crate::test_dir::TempDir;
    use image::{ExtendedColorType, ImageBuffer, Luma, LumaA, Rgb, Rgba};

    /// A folder of its own for each test.
    fn temp_dir(test: &str) -> TempDir {
        TempDir::new("texture", test)
    }

    const MAX: u32 = 16384;

    fn load(path: &Path, kind: MapKind) -> TextureData {
        load_map(path, kind, MAX).unwrap_or_else(|e| panic!("{e}"))
    }

    fn rgba(t: &TextureData, i: usize) -> [u8; 4] {
        t.data[i * 4..i * 4 + 4].try_into().unwrap()
    }

    /// The error `result` must be, with the file's path in its message.
    fn expect_err(result: Result<TextureData, TextureError>, path: &Path) -> TextureError {
        let err = result.expect_err("a bad file must not load");
        let message = err.to_string();
        assert!(
            message.contains(&path.display().to_string()),
            "{message:?} does not name {}",
            path.display()
        );
        err
    }

    #[test]
    fn png_8_bit_grey_grey_alpha_rgb_rgba() {
        let dir = temp_dir("png8");
        let l = dir.0.join("l.png");
        ImageBuffer::<Luma<u8>, _>::from_raw(2, 1, vec![100, 7])
            .unwrap()
            .save(&l)
            .unwrap();
        let la = dir.0.join("la.png");
        ImageBuffer::<LumaA<u8>, _>::from_raw(1, 1, vec![100, 50])
            .unwrap()
            .save(&la)
            .unwrap();
        let rgb = dir.0.join("rgb.png");
        ImageBuffer::<Rgb<u8>, _>::from_raw(2, 1, vec![10, 20, 30, 77, 77, 77])
            .unwrap()
            .save(&rgb)
            .unwrap();
        let rgba8 = dir.0.join("rgba.png");
        ImageBuffer::<Rgba<u8>, _>::from_raw(1, 1, vec![1, 2, 3, 4])
            .unwrap()
            .save(&rgba8)
            .unwrap();

        let t = load(&l, MapKind::Colour);
        assert_eq!(
            (t.width, t.height, t.format),
            (2, 1, TexelFormat::Rgba8Srgb)
        );
        assert_eq!(
            (rgba(&t, 0), rgba(&t, 1)),
            ([100, 100, 100, 255], [7, 7, 7, 255])
        );
        assert_eq!(t.byte_len(), 8);
        assert_eq!(t.label, l.display().to_string());
        // Grey data maps are one channel: the grey level, or red of a colour file (the channel the
        // shaders read of an RGBA map), alpha dropped.
        let t = load(&l, MapKind::Linear);
        assert_eq!(
            (t.format, t.data.as_slice()),
            (TexelFormat::R8Unorm, [100u8, 7].as_slice())
        );
        assert_eq!(load(&la, MapKind::Linear).data, vec![100]);
        assert_eq!(load(&rgb, MapKind::Linear).data, vec![10, 77]);
        assert_eq!(load(&rgba8, MapKind::Linear).data, vec![1]);
        let t = load(&l, MapKind::Height);
        assert_eq!(t.format, TexelFormat::R16Unorm);
        assert_eq!(t.heights_u16().unwrap(), vec![100 * 257, 7 * 257]);
        assert_eq!(t.heights().unwrap()[0], 100.0 / 255.0);

        assert_eq!(rgba(&load(&la, MapKind::Colour), 0), [100, 100, 100, 50]);
        // The alpha of a grey+alpha height is not part of the height.
        assert_eq!(
            load(&la, MapKind::Height).heights_u16().unwrap(),
            vec![100 * 257]
        );

        let t = load(&rgb, MapKind::Colour);
        assert_eq!(
            (rgba(&t, 0), rgba(&t, 1)),
            ([10, 20, 30, 255], [77, 77, 77, 255])
        );
        // Grey stored as RGB reads exactly; a coloured texel reads as its luma.
        let h = load(&rgb, MapKind::Height).heights_u16().unwrap();
        assert_eq!(h[1], 77 * 257);
        assert_eq!(
            u32::from(h[0]),
            (2126 * 10 + 7152 * 20 + 722 * 30) * 257 / 10000
        );

        assert_eq!(rgba(&load(&rgba8, MapKind::Colour), 0), [1, 2, 3, 4]);
    }

    #[test]
    fn png_16_bit_keeps_full_precision_for_heights() {
        let dir = temp_dir("png16");
        let l16 = dir.0.join("l16.png");
        ImageBuffer::<Luma<u16>, _>::from_raw(4, 1, vec![0, 1234, 40000, 65535])
            .unwrap()
            .save(&l16)
            .unwrap();
        let t = load(&l16, MapKind::Height);
        assert_eq!(t.heights_u16().unwrap(), vec![0, 1234, 40000, 65535]);
        assert_eq!(t.heights().unwrap()[1], 1234.0 / 65535.0);
        let t = load(&l16, MapKind::Depth);
        assert_eq!(
            t.heights_u16().unwrap(),
            vec![65535, 65535 - 1234, 25535, 0]
        );

        let rgb16 = dir.0.join("rgb16.png");
        ImageBuffer::<Rgb<u16>, _>::from_raw(1, 1, vec![1234, 1234, 1234])
            .unwrap()
            .save(&rgb16)
            .unwrap();
        assert_eq!(
            load(&rgb16, MapKind::Height).heights_u16().unwrap(),
            vec![1234]
        );
        // A 16-bit grey data map is rounded to 8 bits, as an RGBA8 upload rounds it.
        let t = load(&l16, MapKind::Linear);
        assert_eq!(
            (t.format, t.data),
            (TexelFormat::R8Unorm, vec![0, 5, 156, 255])
        );

        let rgba16 = dir.0.join("rgba16.png");
        ImageBuffer::<Rgba<u16>, _>::from_raw(1, 1, vec![0, 32768, 65535, 1234])
            .unwrap()
            .save(&rgba16)
            .unwrap();
        let h = load_height_from_alpha(&rgba16, MAX).unwrap();
        assert_eq!(h.heights_u16().unwrap(), vec![1234]);
        // A 16-bit normal map is rounded to 8 bits, alpha included.
        assert_eq!(rgba(&load(&rgba16, MapKind::Normal), 0), [0, 128, 255, 5]);
    }

    #[test]
    fn depth_maps_invert_into_heights() {
        let dir = temp_dir("depth");
        let path = dir.0.join("depth.png");
        ImageBuffer::<Luma<u8>, _>::from_raw(3, 1, vec![0, 255, 51])
            .unwrap()
            .save(&path)
            .unwrap();
        let t = load(&path, MapKind::Depth);
        assert_eq!(t.format, TexelFormat::R16Unorm);
        assert_eq!(t.heights_u16().unwrap(), vec![65535, 0, 65535 - 51 * 257]);
    }

    #[test]
    fn normal_maps_keep_their_channels() {
        let dir = temp_dir("normal");
        let rgb = dir.0.join("n.png");
        ImageBuffer::<Rgb<u8>, _>::from_raw(2, 1, vec![10, 200, 240, 128, 128, 255])
            .unwrap()
            .save(&rgb)
            .unwrap();
        let t = load(&rgb, MapKind::Normal);
        assert_eq!(t.format, TexelFormat::Rgba8Unorm);
        assert_eq!(
            (rgba(&t, 0), rgba(&t, 1)),
            ([10, 200, 240, 255], [128, 128, 255, 255])
        );
        // A packed normal+height map: the normal keeps the height in alpha, and the height loads from it.
        let packed = dir.0.join("packed.tga");
        ImageBuffer::<Rgba<u8>, _>::from_raw(1, 1, vec![10, 200, 240, 99])
            .unwrap()
            .save(&packed)
            .unwrap();
        assert_eq!(rgba(&load(&packed, MapKind::Normal), 0), [10, 200, 240, 99]);
        let h = load_height_from_alpha(&packed, MAX).unwrap();
        assert_eq!(
            (h.format, h.heights_u16().unwrap()),
            (TexelFormat::R16Unorm, vec![99 * 257])
        );
    }

    #[test]
    fn jpeg_tga_and_bmp_decode() {
        let dir = temp_dir("formats");
        let texels: Vec<u8> = (0..8 * 8).flat_map(|_| [200u8, 100, 50]).collect();
        let jpeg = dir.0.join("c.jpg");
        ImageBuffer::<Rgb<u8>, _>::from_raw(8, 8, texels.clone())
            .unwrap()
            .save(&jpeg)
            .unwrap();
        let t = load(&jpeg, MapKind::Colour);
        assert_eq!((t.width, t.height), (8, 8));
        let [r, g, b, a] = rgba(&t, 27);
        // Lossy: a flat colour comes back within a few steps.
        for (got, want) in [(r, 200), (g, 100), (b, 50)] {
            assert!((i32::from(got) - want).abs() <= 4, "{:?}", (r, g, b));
        }
        assert_eq!(a, 255);
        let grey_jpeg = dir.0.join("g.jpeg");
        ImageBuffer::<Luma<u8>, _>::from_raw(8, 8, vec![128; 64])
            .unwrap()
            .save(&grey_jpeg)
            .unwrap();
        let h = load(&grey_jpeg, MapKind::Height).heights().unwrap();
        assert!((h[9] - 128.0 / 255.0).abs() < 3.0 / 255.0);

        for name in ["c.tga", "c.bmp"] {
            let path = dir.0.join(name);
            ImageBuffer::<Rgba<u8>, _>::from_raw(
                2,
                2,
                vec![9, 8, 7, 6, 1, 2, 3, 4, 5, 6, 7, 8, 0, 0, 0, 255],
            )
            .unwrap()
            .save(&path)
            .unwrap();
            let t = load(&path, MapKind::Colour);
            assert_eq!((t.width, t.height), (2, 2), "{name}");
            // Row 0 is the top of the image, even though both formats may store it bottom-up.
            assert_eq!(
                (rgba(&t, 0), rgba(&t, 3)),
                ([9, 8, 7, 6], [0, 0, 0, 255]),
                "{name}"
            );
        }
        let rgb_bmp = dir.0.join("rgb.bmp");
        ImageBuffer::<Rgb<u8>, _>::from_raw(1, 1, vec![3, 2, 1])
            .unwrap()
            .save(&rgb_bmp)
            .unwrap();
        assert_eq!(rgba(&load(&rgb_bmp, MapKind::Colour), 0), [3, 2, 1, 255]);
    }

    #[test]
    fn webp_decodes_lossless_and_as_written_by_other_tools() {
        let dir = temp_dir("webp");
        let path = dir.0.join("c.webp");
        let texels = vec![9, 8, 7, 255, 1, 2, 3, 255, 5, 6, 7, 255, 0, 0, 0, 255];
        ImageBuffer::<Rgba<u8>, _>::from_raw(2, 2, texels.clone())
            .unwrap()
            .save(&path)
            .unwrap();
        let t = load(&path, MapKind::Colour);
        assert_eq!((t.width, t.height, t.data.clone()), (2, 2, texels));
        // A lossless file from another encoder (libwebp): 6 x 4, red 40 x, green 60 y, blue a
        // checkerboard of 200 and 30.
        let other =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes/good/webp-colour.webp");
        let t = load(&other, MapKind::Colour);
        assert_eq!((t.width, t.height), (6, 4));
        for (i, texel) in t.data.chunks_exact(4).enumerate() {
            let (x, y) = (i as u8 % 6, i as u8 / 6);
            let blue = if (x + y) % 2 == 1 { 200 } else { 30 };
            assert_eq!(texel, [40 * x, 60 * y, blue, 255], "texel {x}, {y}");
        }
    }

    #[test]
    fn content_decides_the_format_before_the_extension() {
        let dir = temp_dir("mislabelled");
        let path = dir.0.join("really-a-png.tga");
        ImageBuffer::<Luma<u8>, _>::from_raw(1, 1, vec![42])
            .unwrap()
            .write_to(&mut std::fs::File::create(&path).unwrap(), ImageFormat::Png)
            .unwrap();
        assert_eq!(
            load(&path, MapKind::Height).heights_u16().unwrap(),
            vec![42 * 257]
        );
    }

    /// A minimal indexed PNG, written by hand (stored deflate blocks), since the crate only writes
    /// true-colour PNGs.
    fn indexed_png(
        w: u32,
        h: u32,
        depth: u8,
        palette: &[[u8; 3]],
        alpha: &[u8],
        idx: &[u8],
    ) -> Vec<u8> {
        fn crc32(bytes: &[u8]) -> u32 {
            let mut crc = !0u32;
            for &b in bytes {
                crc ^= u32::from(b);
                for _ in 0..8 {
                    crc = if crc & 1 != 0 {
                        (crc >> 1) ^ 0xedb8_8320
                    } else {
                        crc >> 1
                    };
                }
            }
            !crc
        }
        fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
            out.extend((data.len() as u32).to_be_bytes());
            let body: Vec<u8> = kind.iter().chain(data).copied().collect();
            out.extend(&body);
            out.extend(crc32(&body).to_be_bytes());
        }
        let per_byte = 8 / depth as usize;
        let mut raw = Vec::new();
        for row in idx.chunks(w as usize) {
            raw.push(0); // filter: none
            for packed in row.chunks(per_byte) {
                let mut byte = 0u8;
                for (k, &i) in packed.iter().enumerate() {
                    byte |= i << (8 - depth as usize * (k + 1));
                }
                raw.push(byte);
            }
        }
        let (mut a, mut b) = (1u32, 0u32);
        for &x in &raw {
            a = (a + u32::from(x)) % 65521;
            b = (b + a) % 65521;
        }
        let mut zlib = vec![0x78, 0x01, 0x01];
        zlib.extend((raw.len() as u16).to_le_bytes());
        zlib.extend((!(raw.len() as u16)).to_le_bytes());
        zlib.extend(&raw);
        zlib.extend(((b << 16) | a).to_be_bytes());

        let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
        let mut ihdr = Vec::new();
        ihdr.extend(w.to_be_bytes());
        ihdr.extend(h.to_be_bytes());
        ihdr.extend([depth, 3, 0, 0, 0]);
        chunk(&mut png, b"IHDR", &ihdr);
        chunk(&mut png, b"PLTE", palette.concat().as_slice());
        if !alpha.is_empty() {
            chunk(&mut png, b"tRNS", alpha);
        }
        chunk(&mut png, b"IDAT", &zlib);
        chunk(&mut png, b"IEND", &[]);
        png
    }

    #[test]
    fn palette_images_expand() {
        let dir = temp_dir("palette");
        let palette = [[255, 0, 0], [60, 60, 60], [0, 0, 255]];
        let png = dir.file(
            "p.png",
            indexed_png(3, 2, 8, &palette, &[], &[0, 1, 2, 2, 1, 0]),
        );
        let t = load(&png, MapKind::Colour);
        assert_eq!((t.width, t.height), (3, 2));
        assert_eq!(
            [rgba(&t, 0), rgba(&t, 1), rgba(&t, 3)],
            [[255, 0, 0, 255], [60, 60, 60, 255], [0, 0, 255, 255]]
        );
        assert_eq!(
            load(&png, MapKind::Height).heights_u16().unwrap()[1],
            60 * 257
        );
        assert!(matches!(
            load_height_from_alpha(&png, MAX),
            Err(TextureError::NoAlpha { .. })
        ));

        // 4-bit indices with a transparency table: alpha comes from tRNS.
        let png4 = dir.file(
            "p4.png",
            indexed_png(3, 1, 4, &palette, &[255, 10], &[1, 0, 2]),
        );
        let t = load(&png4, MapKind::Colour);
        assert_eq!(
            [rgba(&t, 0), rgba(&t, 1), rgba(&t, 2)],
            [[60, 60, 60, 10], [255, 0, 0, 255], [0, 0, 255, 255]]
        );
        assert_eq!(
            load_height_from_alpha(&png4, MAX)
                .unwrap()
                .heights_u16()
                .unwrap(),
            vec![10 * 257, 65535, 65535]
        );

        // An 8-bit BMP with a colour table, through the crate's encoder.
        let bmp = dir.0.join("p.bmp");
        let mut bytes = Vec::new();
        image::codecs::bmp::BmpEncoder::new(&mut bytes)
            .encode_with_palette(&[2, 0, 1, 1], 2, 2, ExtendedColorType::L8, Some(&palette))
            .unwrap();
        std::fs::write(&bmp, bytes).unwrap();
        let t = load(&bmp, MapKind::Colour);
        assert_eq!(
            [rgba(&t, 0), rgba(&t, 1), rgba(&t, 2)],
            [[0, 0, 255, 255], [255, 0, 0, 255], [60, 60, 60, 255]]
        );
    }

    #[test]
    fn missing_empty_and_directory_paths_are_errors() {
        let dir = temp_dir("missing");
        let missing = dir.0.join("nope.png");
        let err = expect_err(load_map(&missing, MapKind::Colour, MAX), &missing);
        assert!(matches!(err, TextureError::Io { .. }), "{err}");
        for name in ["empty.png", "empty.tga"] {
            let empty = dir.file(name, []);
            let err = expect_err(load_map(&empty, MapKind::Height, MAX), &empty);
            assert!(matches!(err, TextureError::EmptyFile { .. }), "{err}");
        }
        expect_err(load_map(&dir.0, MapKind::Colour, MAX), &dir.0);
        expect_err(load_height_from_alpha(&missing, MAX), &missing);
    }

    #[test]
    fn truncated_and_garbage_files_are_errors() {
        let dir = temp_dir("corrupt");
        let mut png = Vec::new();
        ImageBuffer::<Rgb<u8>, _>::from_fn(16, 16, |x, y| Rgb([x as u8 * 16, y as u8 * 16, 7]))
            .write_to(&mut Cursor::new(&mut png), ImageFormat::Png)
            .unwrap();
        let half = dir.file("half.png", &png[..png.len() / 2]);
        let err = expect_err(load_map(&half, MapKind::Colour, MAX), &half);
        assert!(matches!(err, TextureError::Decode { .. }), "{err}");

        let garbage: Vec<u8> = (0..997u32)
            .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
            .collect();
        for name in [
            "garbage.png",
            "garbage.jpg",
            "garbage.bmp",
            "garbage.tga",
            "garbage.dat",
            "garbage",
        ] {
            let path = dir.file(name, &garbage);
            expect_err(load_map(&path, MapKind::Colour, MAX), &path);
        }
        let unknown = dir.file("garbage.xyz", &garbage);
        let err = expect_err(load_map(&unknown, MapKind::Colour, MAX), &unknown);
        assert!(matches!(err, TextureError::Unsupported { .. }), "{err}");
    }

    /// Every prefix and many single-byte corruptions of small valid files, in every format: any result
    /// is acceptable except a panic, and an error must name the file.
    #[test]
    fn damaged_files_never_panic() {
        let dir = temp_dir("fuzz");
        let image = ImageBuffer::<Rgba<u8>, _>::from_fn(5, 3, |x, y| {
            Rgba([x as u8 * 50, y as u8 * 80, 9, 200])
        });
        for (ext, format) in [
            ("png", ImageFormat::Png),
            ("jpg", ImageFormat::Jpeg),
            ("tga", ImageFormat::Tga),
            ("bmp", ImageFormat::Bmp),
        ] {
            let mut valid = Vec::new();
            let source = if format == ImageFormat::Jpeg {
                DynamicImage::ImageRgb8(DynamicImage::ImageRgba8(image.clone()).to_rgb8())
            } else {
                DynamicImage::ImageRgba8(image.clone())
            };
            source
                .write_to(&mut Cursor::new(&mut valid), format)
                .unwrap();
            let path = dir.0.join(format!("damaged.{ext}"));
            let try_bytes = |bytes: &[u8]| {
                std::fs::write(&path, bytes).unwrap();
                for kind in [MapKind::Colour, MapKind::Height] {
                    if let Err(e) = load_map(&path, kind, MAX) {
                        assert!(e.to_string().contains(&path.display().to_string()), "{e}");
                    }
                }
            };
            for len in 0..valid.len() {
                try_bytes(&valid[..len]);
            }
            for pos in 0..valid.len().min(160) {
                let mut bytes = valid.clone();
                bytes[pos] ^= 0xa5;
                try_bytes(&bytes);
            }
        }
    }

    #[test]
    fn sizes_above_the_limit_and_zero_sizes_are_errors() {
        let dir = temp_dir("size");
        let wide = dir.0.join("wide.png");
        ImageBuffer::<Luma<u8>, _>::from_raw(8, 4, vec![0; 32])
            .unwrap()
            .save(&wide)
            .unwrap();
        let err = expect_err(load_map(&wide, MapKind::Height, 4), &wide);
        assert!(
            matches!(
                err,
                TextureError::TooLarge {
                    width: 8,
                    height: 4,
                    max_size: 4,
                    ..
                }
            ),
            "{err}"
        );
        assert!(
            err.to_string().contains("8x4") && err.to_string().contains("limit of 4 "),
            "{err}"
        );
        assert!(load_map(&wide, MapKind::Height, 8).is_ok());
        expect_err(load_height_from_alpha(&wide, 4), &wide);

        // A TGA header (no signature to reject it early) that declares a 0 x 4 image.
        let mut tga = vec![0u8, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 8, 0];
        tga.extend([0; 4]);
        let zero = dir.file("zero.tga", &tga);
        expect_err(load_map(&zero, MapKind::Height, MAX), &zero);
    }

    #[test]
    fn packed_height_needs_an_alpha_channel() {
        let dir = temp_dir("noalpha");
        let path = dir.0.join("rgb.png");
        ImageBuffer::<Rgb<u8>, _>::from_raw(1, 1, vec![1, 2, 3])
            .unwrap()
            .save(&path)
            .unwrap();
        let err = expect_err(load_height_from_alpha(&path, MAX), &path);
        assert!(matches!(err, TextureError::NoAlpha { .. }), "{err}");
        let la = dir.0.join("la.png");
        ImageBuffer::<LumaA<u8>, _>::from_raw(1, 1, vec![1, 77])
            .unwrap()
            .save(&la)
            .unwrap();
        assert_eq!(
            load_height_from_alpha(&la, MAX)
                .unwrap()
                .heights_u16()
                .unwrap(),
            vec![77 * 257]
        );
    }

    #[test]
    fn constructors() {
        let t = TextureData::solid_rgba8([1, 2, 3, 4], true, "one");
        assert_eq!(
            (t.width, t.height, t.format, t.byte_len()),
            (1, 1, TexelFormat::Rgba8Srgb, 4)
        );
        let h = TextureData::from_heights(2, 2, &[0.0, 1.0, 1234.0 / 65535.0, 2.0], "h");
        assert_eq!(h.byte_len(), 8);
        assert_eq!(h.heights_u16().unwrap(), vec![0, 65535, 1234, 65535]);
        assert_eq!(h.heights().unwrap()[2], 1234.0 / 65535.0);
        assert_eq!(&h.data[4..6], &1234u16.to_le_bytes());
        assert_eq!(t.heights(), None);
        assert_eq!(TexelFormat::R16Unorm.level_bytes(3, 2), 12);
        assert_eq!(TexelFormat::Rgba8Unorm.level_bytes(3, 2), 24);
        let g = TextureData::grey8(3, 1, vec![0, 128, 255], "g");
        assert_eq!((g.format, g.byte_len()), (TexelFormat::R8Unorm, 3));
        assert_eq!(g.heights(), None);
        assert!(!format!("{h:?}").contains("data"));
    }
}
