//! An imported model as the loaders (OBJ/MTL, glTF) hand it over: meshes grouped by material, the
//! materials as the file authored them, and what loading found.

use crate::model::material::HeightKind;
use crate::model::material::MaterialParams;
use crate::model::material::NormalY;
use crate::model::material::TextureFiles;
use crate::model::material::TextureSource;
use crate::model::material_params::Shading;
use crate::model::mesh::Mesh;
use crate::model::Material;
use crate::permutation::Technique;
use std::path::PathBuf;
/// A material from an MTL file, with its texture maps resolved to files that exist.
///
/// Which MTL key fills which map is documented in `obj/mtl.rs`. A map whose file is missing is
/// `None` (and a warning in [`ObjScene::warnings`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ObjMaterial {
    /// The `newmtl` name.
    pub name: String,
    /// `map_Kd` (sRGB).
    pub colour_map: Option<PathBuf>,
    /// `norm`, `map_Bump`, `bump`: a tangent-space normal map (linear).
    pub normal_map: Option<PathBuf>,
    /// `disp`, `map_Disp`: a height map (linear, white = high).
    pub height_map: Option<PathBuf>,
    /// `map_Ks` (linear).
    pub specular_map: Option<PathBuf>,
    /// `map_d`: the alpha mask (linear); the colour map itself where its own alpha is the mask.
    pub alpha_map: Option<PathBuf>,
    /// Ambient occlusion (glTF's occlusion texture; MTL has none), linear, read from its red channel.
    pub ao_map: Option<PathBuf>,
    /// How much the AO map darkens (glTF's occlusion `strength`); default 1.
    pub ao_strength: f32,
    /// The normal map's x/y scale (glTF's `normalTexture.scale`); default 1.
    pub normal_scale: f32,
    /// Discard where the colour alpha is below `alpha_cutoff` (MTL: a `map_d` mask; glTF: MASK).
    pub alpha_test: bool,
    /// Blend by the colour map's alpha (glTF: BLEND).
    pub alpha_blend: bool,
    /// The UV set the maps are read with (glTF's `TEXCOORD_n`; MTL: 0).
    pub uv_set: u32,
    /// The alpha test's cut: 0.5 for MTL masks, glTF's `alphaCutoff` (0.5 unless given).
    pub alpha_cutoff: f32,
    /// Draw back faces too (MTL: with a `map_d` mask; glTF: `doubleSided`).
    pub double_sided: bool,
    /// `Kd`, linear RGB; default 1 (the colour map shows unchanged).
    pub diffuse: [f32; 3],
    /// Multiplies the colour map's alpha (glTF's `baseColorFactor` alpha; MTL: 1).
    pub alpha: f32,
    /// `Ks`, linear RGB; default 0 (no highlight unless the file asks for one).
    pub specular: [f32; 3],
    /// `Ns`, the Phong exponent; default 32 (as `MaterialParams`).
    pub shininess: f32,
    /// A glTF `KHR_texture_transform`, already baked into the UVs of the meshes that use it
    /// (kept for reports); `None` for MTL.
    pub uv_transform: Option<crate::model::uv_transform::UvTransform>,
    /// glTF's metallic-roughness material, drawn with metallic-roughness shading; `None` for MTL
    /// (Phong).
    pub metallic_roughness: Option<MetallicRoughness>,
}

/// A glTF material's metallic-roughness terms; the defaults are glTF's.
#[derive(Clone, Debug, PartialEq)]
pub struct MetallicRoughness {
    /// `metallicFactor`, default 1.
    pub metallic: f32,
    /// `roughnessFactor`, default 1.
    pub roughness: f32,
    /// `metallicRoughnessTexture` (roughness in green, metalness in blue), linear.
    pub map: Option<PathBuf>,
    /// `emissiveFactor`, linear RGB, default black.
    pub emissive: [f32; 3],
    /// `KHR_materials_emissive_strength`'s `emissiveStrength`, default 1.
    pub emissive_strength: f32,
    /// `emissiveTexture`, sRGB.
    pub emissive_map: Option<PathBuf>,
}

impl Default for MetallicRoughness {
    fn default() -> Self {
        MetallicRoughness {
            metallic: 1.0,
            roughness: 1.0,
            map: None,
            emissive: [0.0; 3],
            emissive_strength: 1.0,
            emissive_map: None,
        }
    }
}

impl Default for ObjMaterial {
    /// The neutral values used for whatever an MTL file leaves out.
    fn default() -> Self {
        ObjMaterial {
            name: String::new(),
            colour_map: None,
            normal_map: None,
            height_map: None,
            specular_map: None,
            alpha_map: None,
            ao_map: None,
            ao_strength: 1.0,
            normal_scale: 1.0,
            alpha_test: false,
            alpha_blend: false,
            uv_set: 0,
            alpha_cutoff: 0.5,
            double_sided: false,
            diffuse: [1.0; 3],
            alpha: 1.0,
            specular: [0.0; 3],
            shininess: 32.0,
            uv_transform: None,
            metallic_roughness: None,
        }
    }
}

impl ObjMaterial {
    /// The scene material that draws it, called `name`: its maps as a file set, `Kd` as the base
    /// colour, `Ns` as the shininess (within the scene format's range). Normal mapping where it
    /// has a normal map, texture mapping otherwise; a scene file picks other techniques by name.
    /// Normal maps are taken as GL convention (green toward the top of the image: what OBJ/MTL
    /// and glTF tools write), height maps as white = high. `alpha_test` and `double_sided` as
    /// given (the MTL reader sets both for a `map_d` mask: masked MTL materials are foliage and
    /// chains); a mask that is the colour map itself is read from the colour map's alpha. `Ks` is
    /// not used: the lights' specular factors and a `map_Ks` map make the highlight.
    pub fn to_material(&self, name: String) -> Material {
        let technique = if self.normal_map.is_some() {
            Technique::Normal
        } else {
            Technique::Texture
        };
        let mut material = Material::generated(&name, technique, "flat");
        material.textures = TextureSource::Files(TextureFiles {
            colour: self.colour_map.clone(),
            normal: self.normal_map.clone(),
            height: self.height_map.clone(),
            height_kind: HeightKind::Height,
            specular: self.specular_map.clone(),
            ao: self.ao_map.clone(),
            alpha: self
                .alpha_map
                .clone()
                .filter(|a| Some(a) != self.colour_map.as_ref()),
            metal_roughness: self.metallic_roughness.as_ref().and_then(|m| m.map.clone()),
            emissive: self
                .metallic_roughness
                .as_ref()
                .and_then(|m| m.emissive_map.clone()),
        });
        material.normal_y = NormalY::Gl;
        material.base_colour = self.diffuse.map(|c| c.max(0.0));
        material.base_alpha = if self.alpha.is_finite() {
            self.alpha.clamp(0.0, 1.0)
        } else {
            1.0
        };
        material.params.shininess = if self.shininess.is_finite() {
            self.shininess.clamp(0.0, 10000.0)
        } else {
            MaterialParams::default().shininess
        };
        material.params.alpha_test = self.alpha_test;
        material.params.alpha_blend = self.alpha_blend;
        material.params.alpha_cutoff = if self.alpha_cutoff.is_finite() {
            self.alpha_cutoff.clamp(0.0, 1.0)
        } else {
            0.5
        };
        material.params.double_sided = self.double_sided;
        material.params.ao_strength = self.ao_strength.clamp(0.0, 1.0);
        if let Some(m) = &self.metallic_roughness {
            let unit = |x: f32, default: f32| {
                if x.is_finite() {
                    x.clamp(0.0, 1.0)
                } else {
                    default
                }
            };
            material.params.shading = Shading::MetallicRoughness;
            material.params.metallic = unit(m.metallic, 1.0);
            material.params.roughness = unit(m.roughness, 1.0);
            material.params.emissive_strength = if m.emissive_strength.is_finite() {
                m.emissive_strength.clamp(0.0, 1e4)
            } else {
                1.0
            };
            material.emissive_colour = m
                .emissive
                .map(|c| if c.is_finite() { c.max(0.0) } else { 0.0 });
        }
        material.params.normal_scale = if self.normal_scale.is_finite() {
            self.normal_scale.clamp(0.0, 10.0)
        } else {
            1.0
        };
        material
    }
}

/// The triangles of one (object, material) group.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjMesh {
    /// With normals (from the file, or generated where it has none) and tangent frames.
    pub mesh: Mesh,
    /// Index into [`ObjScene::materials`]; `None` where the face has no `usemtl`, or names a
    /// material that no loaded MTL file defines: draw it with a neutral material.
    pub material: Option<usize>,
    /// The `o` / `g` name it came from; empty where the file names none.
    pub name: String,
}

/// Where the loading time went.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LoadStats {
    /// Reading and checking the text, tobj's parse, MTL files, building vertices.
    pub parse_seconds: f64,
    /// Generating missing normals and every tangent frame.
    pub tangent_seconds: f64,
    pub triangles: usize,
    pub vertices: usize,
}

/// An OBJ file's meshes and materials, ready for the renderer.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjScene {
    /// In the order their groups first appear in the file.
    pub meshes: Vec<ObjMesh>,
    pub materials: Vec<ObjMaterial>,
    /// What was missing or odd but did not stop the load (missing MTL or texture files, objects
    /// without texture coordinates, undefined materials), each naming the file; no duplicates.
    pub warnings: Vec<String>,
    /// Axis-aligned bounds of every vertex, (min, max), in the file's units.
    pub bounds: ([f32; 3], [f32; 3]),
    pub stats: LoadStats,
}
