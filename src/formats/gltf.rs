//! glTF 2.0 models (`.gltf` with its buffers and images, or `.glb`), loaded with the `gltf` crate
//! into the same [`ObjScene`] an OBJ file becomes, so that scene files place, refine
//! (`FILE/MATERIAL`, `FILE/*`) and draw both alike.
//!
//! What this module adds on top of the crate:
//! - the default scene's node hierarchy flattened: each primitive's vertices are moved into the
//!   model's space by the product of its nodes' transforms (normals by the inverse transpose, and the
//!   winding flipped under a mirroring transform);
//! - every triangle primitive with positions, normals (generated where absent), UV set 0, and
//!   tangents from the file or, where absent, from MikkTSpace (`bevy_mikktspace`), as glTF
//!   requires; indices of every width (`gltf_mesh.rs`);
//! - materials drawn with metallic-roughness shading (the rule is on [`material_of`]);
//! - checks before anything is read: unknown required extensions, buffers that are missing or
//!   shorter than they claim, accessors outside their buffer views, indices out of range. Each error
//!   names the file and the JSON path or accessor; nothing here panics on malformed input (the
//!   crate's readers are only given accessors checked to fit, and a catch-all guards the rest).
//!
//! Conventions: glTF texture coordinates have (0,0) at the top-left of the image, as Vulkan's do,
//! so UVs are kept as they are. glTF defines the bitangent as `cross(N, T) * w` pointing up the
//! image (its normal maps are green-up, GL convention); ours points down (+v, docs/architecture.md,
//! section 5), so a file's tangent `w` is negated. MikkTSpace run on our UVs gives our convention
//! directly.

use super::embedded_images;
use crate::model::imported::{LoadStats, MetallicRoughness, ObjMaterial, ObjMesh, ObjScene};
use crate::model::uv_transform::UvTransform;
use glam::Mat4;
use mesh::primitive_mesh;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The extensions a file may require: the ones this loader reads.
pub const SUPPORTED_EXTENSIONS: [&str; 4] = [
    "KHR_texture_transform",
    "KHR_materials_emissive_strength",
    "EXT_texture_webp",
    "MSFT_texture_dds",
];

/// The texture extensions that name an image in place of the texture's `source`, preferred in
/// this order where a texture has several (each is a format this loader reads).
const IMAGE_EXTENSIONS: [&str; 2] = ["MSFT_texture_dds", "EXT_texture_webp"];

/// The image index a texture's image extensions name, the first of [`IMAGE_EXTENSIONS`] it has.
fn extension_source(texture: &gltf::Texture) -> Option<u64> {
    IMAGE_EXTENSIONS
        .iter()
        .find_map(|name| texture.extension_value(name)?.get("source")?.as_u64())
}

/// The largest buffer a file may name (bytes): a length field beyond it is an error, not an
/// allocation.
pub const MAX_BUFFER_BYTES: u64 = 1 << 31;

/// Why a glTF file could not be loaded. Every message names the file.
#[derive(Debug, thiserror::Error)]
#[error("{}: {message}", path.display())]
pub struct GltfError {
    pub path: PathBuf,
    pub message: String,
}

/// Loads `path` (`.gltf` or `.glb`) with the buffers and images it names (relative to its folder).
pub fn load_gltf(path: &Path) -> Result<ObjScene, GltfError> {
    let fail = |message: String| GltfError {
        path: path.to_path_buf(),
        message,
    };
    let start = Instant::now();
    let bytes = std::fs::read(path).map_err(|e| fail(format!("cannot read: {e}")))?;
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| load_bytes(path, bytes)));
    let (mut scene, mut tangent_seconds) = match caught {
        Ok(result) => result.map_err(fail)?,
        Err(_) => return Err(fail("the glTF reader failed on malformed data".into())),
    };
    let total = start.elapsed().as_secs_f64();
    tangent_seconds = tangent_seconds.min(total);
    scene.stats.parse_seconds = total - tangent_seconds;
    scene.stats.tangent_seconds = tangent_seconds;
    Ok(scene)
}

/// The whole load after reading the file; returns the scene and the seconds spent on tangents.
fn load_bytes(path: &Path, bytes: Vec<u8>) -> Result<(ObjScene, f64), String> {
    let base = path.parent().unwrap_or(Path::new("."));
    check_glb_header(&bytes)?;
    check_primitive_accessors(&bytes)?;
    let gltf = gltf::Gltf::from_slice(&bytes).map_err(|e| describe(&e))?;
    let document = gltf.document;
    check_extensions(&document)?;
    check_buffer_files(&document, base)?;
    let buffers =
        gltf::import_buffers(&document, Some(base), gltf.blob).map_err(|e| describe(&e))?;
    let data: Vec<&[u8]> = buffers.iter().map(|b| &b.0[..]).collect();
    let mut warnings: Vec<String> = unsupported(&document).into_iter().collect();
    let images = ImageFiles::new(&document, path, &data, &mut warnings);
    let mut materials: Vec<ObjMaterial> = document
        .materials()
        .map(|m| material_of(&m, &images, &mut warnings))
        .collect();
    // Primitives without a material use glTF's default material (white, metallic 1, roughness 1).
    let default_material = materials.len();
    materials.push(ObjMaterial {
        name: "default".into(),
        shininess: 1.0,
        metallic_roughness: Some(MetallicRoughness::default()),
        ..ObjMaterial::default()
    });

    let (meshes, tangent_seconds) = scene_meshes(&document, &data, &materials, default_material)?;
    if meshes.iter().all(|m| m.mesh.indices.is_empty()) {
        return Err("no triangles in the default scene".into());
    }
    if !meshes.iter().any(|m| m.material == Some(default_material)) {
        materials.pop();
    }
    let mut seen = std::collections::HashSet::new();
    warnings.retain(|w| seen.insert(w.clone()));
    for w in &mut warnings {
        *w = format!("{}: {w}", path.display());
    }
    let stats = LoadStats {
        parse_seconds: 0.0,
        tangent_seconds: 0.0,
        triangles: meshes.iter().map(|m| m.mesh.triangle_count()).sum(),
        vertices: meshes.iter().map(|m| m.mesh.vertices.len()).sum(),
    };
    Ok((
        ObjScene {
            bounds: crate::formats::obj::bounds(&meshes),
            meshes,
            materials,
            warnings,
            stats,
        },
        tangent_seconds,
    ))
}

/// The extensions the file requires, checked to be among those this loader reads.
fn check_extensions(document: &gltf::Document) -> Result<(), String> {
    let unknown: Vec<&str> = document
        .extensions_required()
        .filter(|e| !SUPPORTED_EXTENSIONS.contains(e))
        .collect();
    if !unknown.is_empty() {
        return Err(format!(
            "extensionsRequired: {} not supported (supported: {})",
            unknown.join(", "),
            SUPPORTED_EXTENSIONS.join(", ")
        ));
    }
    Ok(())
}

/// The meshes of the default scene (else of the first scene, else of every node): each triangle
/// primitive in the model's space under the product of its nodes' transforms, with its material
/// (`default_material` where it names none), named `MESH/PRIMITIVE`, `NODE/PRIMITIVE` or its
/// JSON path; and the seconds their tangents took.
fn scene_meshes(
    document: &gltf::Document,
    data: &[&[u8]],
    materials: &[ObjMaterial],
    default_material: usize,
) -> Result<(Vec<ObjMesh>, f64), String> {
    let mut tangent_seconds = 0.0;
    let mut meshes = Vec::new();
    let roots: Vec<gltf::Node> = match document.default_scene().or(document.scenes().next()) {
        Some(scene) => scene.nodes().collect(),
        None => document.nodes().collect(),
    };
    let mut stack: Vec<(gltf::Node, Mat4, usize)> =
        roots.into_iter().map(|n| (n, Mat4::IDENTITY, 0)).collect();
    while let Some((node, parent, depth)) = stack.pop() {
        if depth > 256 {
            return Err(format!(
                "nodes[{}]: the node hierarchy is deeper than 256 (a cycle?)",
                node.index()
            ));
        }
        let transform = parent * Mat4::from_cols_array_2d(&node.transform().matrix());
        if !transform.is_finite() {
            return Err(format!(
                "nodes[{}]: the transform is not finite",
                node.index()
            ));
        }
        if let Some(mesh) = node.mesh() {
            for primitive in mesh.primitives() {
                let at = format!("meshes[{}].primitives[{}]", mesh.index(), primitive.index());
                let material = primitive.material().index().unwrap_or(default_material);
                let uv_transform = materials.get(material).and_then(|m| m.uv_transform);
                let uv_set = materials.get(material).map_or(0, |m| m.uv_set);
                let (mesh_data, seconds) =
                    primitive_mesh(&primitive, data, transform, uv_transform, uv_set, &at)?;
                tangent_seconds += seconds;
                let name = match (mesh.name(), node.name()) {
                    (Some(m), _) => format!("{m}/{}", primitive.index()),
                    (None, Some(n)) => format!("{n}/{}", primitive.index()),
                    (None, None) => at.clone(),
                };
                meshes.push(ObjMesh {
                    mesh: mesh_data,
                    material: Some(material),
                    name,
                });
            }
        }
        stack.extend(node.children().map(|c| (c, transform, depth + 1)));
    }
    Ok((meshes, tangent_seconds))
}

/// The little-endian 32-bit word at byte `at` of a binary glTF, if the file is that long.
fn le_word(bytes: &[u8], at: usize) -> Option<usize> {
    bytes
        .get(at..at.checked_add(4)?)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
}

/// A binary glTF's 12-byte header, checked against the file so that a truncated file or a wrong
/// length field gets a message that says so (the crate says "could not completely read").
fn check_glb_header(bytes: &[u8]) -> Result<(), String> {
    if !bytes.starts_with(b"glTF") {
        return Ok(());
    }
    let (Some(version), Some(length)) = (le_word(bytes, 4), le_word(bytes, 8)) else {
        return Err(format!(
            "a GLB header needs 12 bytes, the file has {}",
            bytes.len()
        ));
    };
    if version != 2 {
        return Err(format!("GLB version {version} (only 2 is glTF 2.0)"));
    }
    if length != bytes.len() {
        return Err(format!(
            "the GLB header's length is {length} bytes, the file has {} (truncated or corrupt)",
            bytes.len()
        ));
    }
    Ok(())
}

/// Checks that every accessor a primitive names exists, before the crate validates the file: its
/// validation indexes the POSITION accessor without checking (gltf-json 1.4.1, `mesh.rs`), so a
/// file naming a missing one panicked (found by the `gltf` fuzz target). JSON the crate cannot
/// parse is left for its own message.
fn check_primitive_accessors(bytes: &[u8]) -> Result<(), String> {
    let json = if bytes.starts_with(b"glTF") {
        match (le_word(bytes, 12), bytes.get(16..20)) {
            (Some(len), Some(b"JSON")) => bytes.get(20..20usize.saturating_add(len)).unwrap_or(&[]),
            _ => return Ok(()),
        }
    } else {
        bytes
    };
    // Lossy: the crate accepts invalid UTF-8 inside strings (a key it then ignores), so must this.
    let Ok(root) = serde_json::from_str::<serde_json::Value>(&String::from_utf8_lossy(json)) else {
        return Ok(());
    };
    let count = root["accessors"].as_array().map_or(0, Vec::len);
    let meshes = root["meshes"].as_array().map(Vec::as_slice).unwrap_or(&[]);
    for (m, mesh) in meshes.iter().enumerate() {
        let primitives = mesh["primitives"]
            .as_array()
            .map(Vec::as_slice)
            .unwrap_or(&[]);
        for (p, primitive) in primitives.iter().enumerate() {
            let at = format!("meshes[{m}].primitives[{p}]");
            let mut named: Vec<(String, &serde_json::Value)> = Vec::new();
            if let Some(attributes) = primitive["attributes"].as_object() {
                named.extend(
                    attributes
                        .iter()
                        .map(|(k, v)| (format!("attributes[\"{k}\"]"), v)),
                );
            }
            if !primitive["indices"].is_null() {
                named.push(("indices".into(), &primitive["indices"]));
            }
            for (what, index) in named {
                let Some(index) = index.as_u64() else {
                    return Err(format!("{at}.{what}: not an accessor index"));
                };
                if index as usize >= count {
                    return Err(format!(
                        "{at}.{what}: accessor {index} does not exist ({count} accessors)"
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The crate's error, with the JSON paths of validation errors.
fn describe(e: &gltf::Error) -> String {
    match e {
        gltf::Error::Validation(errors) => errors
            .iter()
            .map(|(path, error)| format!("{path}: {error}"))
            .collect::<Vec<_>>()
            .join("; "),
        other => other.to_string(),
    }
}

/// Checks every external buffer file before the crate reads it: it exists, is a plain file, and is
/// as long as the buffer claims, which is below [`MAX_BUFFER_BYTES`].
fn check_buffer_files(document: &gltf::Document, base: &Path) -> Result<(), String> {
    for buffer in document.buffers() {
        let at = format!("buffers[{}]", buffer.index());
        if buffer.length() as u64 > MAX_BUFFER_BYTES {
            return Err(format!(
                "{at}: byteLength {} is above the limit of {MAX_BUFFER_BYTES} bytes",
                buffer.length()
            ));
        }
        if let gltf::buffer::Source::Uri(uri) = buffer.source() {
            if uri.starts_with("data:") {
                continue;
            }
            let file = base.join(decode_uri(uri));
            let meta = std::fs::metadata(&file)
                .map_err(|e| format!("{at}: uri \"{uri}\": {}: {e}", file.display()))?;
            if !meta.is_file() {
                return Err(format!(
                    "{at}: uri \"{uri}\": {} is not a file",
                    file.display()
                ));
            }
            if meta.len() < buffer.length() as u64 {
                return Err(format!(
                    "{at}: uri \"{uri}\" holds {} bytes, byteLength says {}",
                    meta.len(),
                    buffer.length()
                ));
            }
        }
    }
    Ok(())
}

/// A URI's path with `%XX` escapes decoded (glTF URIs are percent-encoded).
fn decode_uri(uri: &str) -> String {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let (Some(h), Some(l)) = (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The path each image of the file is read by: its URI's file, or for an image embedded in a
/// buffer view (as `.glb` files have them) the name it is held in memory under
/// (`formats::embedded_images`), so the texture loader reads every image by path.
struct ImageFiles {
    paths: Vec<Option<PathBuf>>,
}

impl ImageFiles {
    fn new(
        document: &gltf::Document,
        path: &Path,
        buffers: &[&[u8]],
        warnings: &mut Vec<String>,
    ) -> ImageFiles {
        let base = path.parent().unwrap_or(Path::new("."));
        let paths = document
            .images()
            .map(|image| {
                let at = format!("images[{}]", image.index());
                match image.source() {
                    gltf::image::Source::Uri { uri, .. } if uri.starts_with("data:") => {
                        let held = data_uri(uri)
                            .and_then(|(mime, b)| hold_image(path, image.index(), &b, &mime));
                        if held.is_none() {
                            warnings.push(format!(
                                "{at}: the data: URI is not a base64 PNG, JPEG, WebP, DDS or \
                                 KTX2 image; the map is neutral"
                            ));
                        }
                        held
                    }
                    gltf::image::Source::Uri { uri, .. } => {
                        let file = base.join(decode_uri(uri));
                        if file.is_file() {
                            Some(file)
                        } else {
                            warnings.push(format!(
                                "{at}: `{}` not found; the map is neutral",
                                file.display()
                            ));
                            None
                        }
                    }
                    gltf::image::Source::View { view, mime_type } => {
                        let bytes = view_bytes(&view, buffers);
                        let held =
                            bytes.and_then(|b| hold_image(path, image.index(), b, mime_type));
                        match held {
                            Some(file) => Some(file),
                            None => {
                                warnings.push(format!(
                                    "{at}: the embedded image could not be read; the map is neutral"
                                ));
                                None
                            }
                        }
                    }
                }
            })
            .collect();
        for texture in document.textures() {
            let named = extension_source(&texture);
            let in_range = |i: u64| i < document.images().len() as u64;
            if texture.source().is_none() && !named.is_some_and(in_range) {
                warnings.push(format!(
                    "textures[{}]: no image (no `source`, no MSFT_texture_dds or \
                     EXT_texture_webp `source` in range); the map is neutral",
                    texture.index()
                ));
            }
        }
        ImageFiles { paths }
    }

    /// The texture's image file: its `MSFT_texture_dds` or `EXT_texture_webp` source where it
    /// has one that could be found (an extension's image is preferred where its format is
    /// read), else its own source.
    fn of(&self, texture: &gltf::Texture) -> Option<PathBuf> {
        let path = |index: usize| self.paths.get(index).cloned().flatten();
        extension_source(texture)
            .and_then(|i| path(usize::try_from(i).ok()?))
            .or_else(|| path(texture.source()?.index()))
    }
}

/// The bytes of a buffer view, if it lies inside its buffer.
fn view_bytes<'a>(view: &gltf::buffer::View, buffers: &[&'a [u8]]) -> Option<&'a [u8]> {
    let buffer = buffers.get(view.buffer().index())?;
    buffer.get(view.offset()..view.offset().checked_add(view.length())?)
}

/// The MIME type and bytes of a base64 `data:` URI (`data:image/png;base64,...`).
fn data_uri(uri: &str) -> Option<(String, Vec<u8>)> {
    let (header, data) = uri.strip_prefix("data:")?.split_once(',')?;
    let mime = header.strip_suffix(";base64")?;
    Some((mime.to_string(), base64::decode(data).ok()?))
}

/// Holds an embedded image in memory (`formats::embedded_images`) and gives the name a material
/// reads it by; `None` for a MIME type glTF does not allow for images.
fn hold_image(model: &Path, index: usize, bytes: &[u8], mime_type: &str) -> Option<PathBuf> {
    let extension = match mime_type {
        "image/png" => "png",
        "image/jpeg" => "jpg",
        "image/webp" => "webp",
        // MSFT_texture_dds's and KHR_texture_basisu's; a KTX2 file is drawn where it holds BC
        // blocks (formats::block).
        "image/vnd-ms.dds" => "dds",
        "image/ktx2" => "ktx2",
        _ => return None,
    };
    let name = embedded_images::name(model, index, extension);
    embedded_images::hold(name.clone(), bytes);
    Some(name)
}

/// The material that draws a glTF material, with metallic-roughness shading. The rule:
/// - base colour: `baseColorFactor` times the base colour texture (sRGB), its alpha too;
/// - normal: the normal texture (green up: `normal_y = gl`), its `scale` kept as `normal_scale`;
/// - occlusion: the occlusion texture (its red channel) as the AO map, `strength` as `ao_strength`;
/// - metallic-roughness: the factors and the texture as they are; for Phong shading (where a
///   scene asks for it) the exponent comes from the roughness factor `r` by the usual
///   Blinn-Phong/microfacet correspondence `shininess = 2 / a^2 - 2` with `a = r^2` (clamped to
///   [1, 10000]);
/// - emission: `emissiveFactor` times the emissive texture, times
///   `KHR_materials_emissive_strength`'s strength;
/// - alpha: MASK turns on the alpha test at `alphaCutoff`; BLEND turns on `alpha_blend`;
///   double-sided is kept;
/// - `KHR_texture_transform` on the base colour texture is baked into the UVs of the primitives
///   that use the material, so every map of the material shares it (the crate exposes the
///   extension on base colour textures only).
fn material_of(m: &gltf::Material, images: &ImageFiles, warnings: &mut Vec<String>) -> ObjMaterial {
    let name = m
        .name()
        .map(str::to_string)
        .unwrap_or_else(|| format!("material{}", m.index().unwrap_or(0)));
    let pbr = m.pbr_metallic_roughness();
    let [r, g, b, opacity] = pbr.base_color_factor();
    let colour = pbr.base_color_texture();
    let uv_transform = transform_of(colour.as_ref().and_then(|t| t.texture_transform()));
    let normal = m.normal_texture();
    let occlusion = m.occlusion_texture();
    let roughness = pbr.roughness_factor().clamp(0.0, 1.0);
    let a = (roughness * roughness).max(1e-3);
    let shininess = (2.0 / (a * a) - 2.0).clamp(1.0, 10000.0);
    let (alpha_test, alpha_blend, cutoff) = match m.alpha_mode() {
        gltf::material::AlphaMode::Opaque => (false, false, None),
        gltf::material::AlphaMode::Mask => (true, false, m.alpha_cutoff()),
        gltf::material::AlphaMode::Blend => (false, true, None),
    };
    let colour_map = colour.as_ref().and_then(|t| images.of(&t.texture()));
    let uv_set = uv_set_of(m, &name, warnings);
    ObjMaterial {
        name,
        colour_map: colour_map.clone(),
        normal_map: normal.as_ref().and_then(|n| images.of(&n.texture())),
        height_map: None,
        specular_map: None,
        // The colour map's own alpha is the mask (`to_material` reads it from there).
        alpha_map: if alpha_test || alpha_blend {
            colour_map
        } else {
            None
        },
        ao_map: occlusion.as_ref().and_then(|o| images.of(&o.texture())),
        ao_strength: occlusion
            .as_ref()
            .map_or(1.0, |o| o.strength().clamp(0.0, 1.0)),
        normal_scale: normal.as_ref().map_or(1.0, |n| n.scale()),
        double_sided: m.double_sided(),
        alpha_test,
        alpha_blend,
        uv_set,
        alpha_cutoff: cutoff.unwrap_or(0.5),
        diffuse: [r, g, b],
        alpha: opacity,
        specular: [0.0; 3],
        shininess,
        uv_transform,
        metallic_roughness: Some(MetallicRoughness {
            metallic: pbr.metallic_factor(),
            roughness,
            map: pbr
                .metallic_roughness_texture()
                .and_then(|t| images.of(&t.texture())),
            emissive: m.emissive_factor(),
            emissive_strength: m.emissive_strength().unwrap_or(1.0),
            emissive_map: m.emissive_texture().and_then(|t| images.of(&t.texture())),
        }),
    }
}

/// The UV set (`TEXCOORD_n`) a material's maps are read with: the one its textures name (the base
/// colour texture's first, then the normal, occlusion, metal-roughness and emissive textures');
/// where they name different sets, a warning says which are read with it instead of their own.
fn uv_set_of(m: &gltf::Material, name: &str, warnings: &mut Vec<String>) -> u32 {
    let pbr = m.pbr_metallic_roughness();
    let sets = [
        (
            "baseColorTexture",
            pbr.base_color_texture().map(|t| t.tex_coord()),
        ),
        ("normalTexture", m.normal_texture().map(|t| t.tex_coord())),
        (
            "occlusionTexture",
            m.occlusion_texture().map(|t| t.tex_coord()),
        ),
        (
            "metallicRoughnessTexture",
            pbr.metallic_roughness_texture().map(|t| t.tex_coord()),
        ),
        (
            "emissiveTexture",
            m.emissive_texture().map(|t| t.tex_coord()),
        ),
    ];
    let Some(chosen) = sets.iter().find_map(|(_, set)| *set) else {
        return 0;
    };
    let others: Vec<String> = sets
        .iter()
        .filter_map(|(texture, set)| {
            set.filter(|s| *s != chosen)
                .map(|s| format!("{texture} (TEXCOORD_{s})"))
        })
        .collect();
    if !others.is_empty() {
        warnings.push(format!(
            "material {name}: its maps share one UV set, TEXCOORD_{chosen}; {} read with it",
            others.join(", ")
        ));
    }
    chosen
}

/// One warning naming what the file holds that is not drawn: skins, morph targets, animations,
/// cameras and the extensions it uses that are not supported; `None` when it holds none.
fn unsupported(document: &gltf::Document) -> Option<String> {
    let count = |n: usize, what: &str| (n > 0).then(|| format!("{n} {what}"));
    let morphed = document
        .meshes()
        .filter(|m| m.primitives().any(|p| p.morph_targets().next().is_some()))
        .count();
    let extensions: Vec<&str> = document
        .extensions_used()
        .filter(|e| !SUPPORTED_EXTENSIONS.contains(e))
        .collect();
    let parts: Vec<String> = [
        count(document.skins().count(), "skins"),
        count(morphed, "meshes with morph targets"),
        count(document.animations().count(), "animations"),
        count(document.cameras().count(), "cameras"),
        (!extensions.is_empty()).then(|| format!("extensions {}", extensions.join(", "))),
    ]
    .into_iter()
    .flatten()
    .collect();
    (!parts.is_empty()).then(|| {
        format!(
            "not drawn: {} (the meshes are drawn in their rest pose, from the scene camera)",
            parts.join(", ")
        )
    })
}

/// A texture's `KHR_texture_transform`, if it has one.
fn transform_of(t: Option<gltf::texture::TextureTransform>) -> Option<UvTransform> {
    t.map(|t| UvTransform {
        offset: t.offset(),
        rotation: t.rotation(),
        scale: t.scale(),
    })
}

#[path = "gltf_mesh.rs"]
mod mesh;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uris_are_percent_decoded() {
        assert_eq!(decode_uri("my%20textures/a%2Bb.png"), "my textures/a+b.png");
        assert_eq!(decode_uri("100%"), "100%");
        assert_eq!(decode_uri("%zz.png"), "%zz.png");
    }

    #[test]
    fn the_texture_transform_is_scale_then_rotation_then_offset() {
        let t = UvTransform {
            offset: [0.5, 0.25],
            rotation: std::f32::consts::FRAC_PI_2,
            scale: [2.0, 3.0],
        };
        // (1, 0) scaled to (2, 0), rotated a quarter turn to (0, -2), offset to (0.5, -1.75).
        let [u, v] = t.apply([1.0, 0.0]);
        assert!((u - 0.5).abs() < 1e-6 && (v + 1.75).abs() < 1e-6, "{u} {v}");
    }

    #[test]
    fn a_glb_header_must_match_the_file() {
        let mut glb = b"glTF".to_vec();
        glb.extend(2u32.to_le_bytes());
        glb.extend(12u32.to_le_bytes());
        assert_eq!(check_glb_header(&glb), Ok(()));
        assert!(check_glb_header(&glb[..10])
            .unwrap_err()
            .contains("needs 12 bytes"));
        glb[8] = 200;
        assert!(check_glb_header(&glb)
            .unwrap_err()
            .contains("length is 200 bytes"));
        glb[4] = 1;
        assert!(check_glb_header(&glb).unwrap_err().contains("version 1"));
        assert_eq!(check_glb_header(b"{\"asset\": {}}"), Ok(()));
    }
}
