//! The scene model: pure data and CPU work, testable without a GPU (docs/architecture.md, section
//! 2). A `Scene` holds what is drawn (models with materials), how it is lit and seen, and global
//! settings; the renderer's plan decides from it what to build.

pub mod block;
pub mod camera;
pub mod camera_path;
pub mod field_error;
pub mod generated_sets;
pub mod imported;
pub mod light;
pub mod maps;
pub mod material;
pub mod material_params;
pub mod mesh;
pub mod shape;
pub mod texture;
pub mod tuning;
pub mod uv_transform;

use crate::permutation::Technique;
use camera::Camera;
use field_error::FieldError;
use glam::{Mat4, Quat, Vec3};
use imported::ObjScene;
use light::Light;
use material::Material;
use shape::ShapeDesc;
use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::Arc;

/// Global settings of a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// Linear RGB clear colour of the HDR target.
    pub background: [f32; 3],
    pub wireframe: bool,
    /// Global Phong term switches.
    pub ambient: bool,
    pub diffuse: bool,
    pub specular: bool,
    /// Multiplies the HDR colour before tone mapping.
    pub exposure: f32,
    /// `true`: ACES fit; `false`: clamp (the thesis' LDR look).
    pub aces: bool,
    /// FXAA after tone mapping (a post pass recorded only when on).
    pub fxaa: bool,
    /// The thesis' greyscale effect (a post pass recorded only when on).
    pub greyscale: bool,
    /// A split view: the right half of the image drawn with this technique, the left half with
    /// the materials' own, each timed on its own.
    pub split: Option<Technique>,
    /// The most triangles tessellation may make in one frame: estimated on the CPU before each
    /// frame, the factors are scaled down to fit (with one warning naming this field). `None`
    /// (`auto`): the device's default, `render::tess_budget::device_default`.
    pub triangle_budget: Option<u32>,
    /// The most anisotropy of the colour, normal, specular and AO maps' sampler (1: none, plain
    /// trilinear). On llvmpipe these reads are most of a frame at grazing views, and 1 leaves the
    /// techniques' own cost to time (docs/techniques.md, "What a frame costs").
    pub anisotropy: u32,
    /// Whether the colour, normal, specular and AO maps are read (the default). Off, each pixel
    /// shows its final uv as its colour (red u, green v, their fractions), lit with the polygon's
    /// normal: the same searches and the same uv, without the maps' filtering, so that a
    /// technique's search can be timed apart from it (the `+uv` permutation; docs/techniques.md,
    /// "What a frame costs"). A masked material's alpha test still reads the colour map's alpha,
    /// so the same pixels are drawn.
    pub map_reads: bool,
}

impl Settings {
    /// Rejects values that make no sense, naming the field.
    pub fn check(&self) -> Result<(), FieldError> {
        if self.background.iter().any(|c| *c < 0.0) {
            return Err(FieldError::new(
                "background",
                format!(
                    "background = {:?} has a negative component",
                    self.background
                ),
            ));
        }
        if !(0.0..=1000.0).contains(&self.exposure) {
            return Err(FieldError::new(
                "exposure",
                format!("exposure = {} is outside [0, 1000]", self.exposure),
            ));
        }
        if !(1..=MAX_ANISOTROPY).contains(&self.anisotropy) {
            return Err(FieldError::new(
                "anisotropy",
                format!(
                    "anisotropy = {} is outside [1, {MAX_ANISOTROPY}]",
                    self.anisotropy
                ),
            ));
        }
        if let Some(budget) = self.triangle_budget.filter(|b| *b < MIN_TRIANGLE_BUDGET) {
            return Err(FieldError::new(
                "triangle_budget",
                format!("triangle_budget = {budget} is below {MIN_TRIANGLE_BUDGET}"),
            ));
        }
        Ok(())
    }
}

/// Vulkan's limit is at least 16 where anisotropy is supported; a device with less clamps to its own.
pub const MAX_ANISOTROPY: u32 = 16;

/// Below this a budget would make factor 1 on the smallest shapes impossible anyway.
pub const MIN_TRIANGLE_BUDGET: u32 = 1000;

impl Default for Settings {
    fn default() -> Self {
        Settings {
            background: [0.02, 0.02, 0.03],
            wireframe: false,
            ambient: true,
            diffuse: true,
            specular: true,
            exposure: 1.0,
            aces: false,
            fxaa: false,
            greyscale: false,
            split: None,
            triangle_budget: None,
            anisotropy: 8,
            map_reads: true,
        }
    }
}

/// What a model is made of.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// A procedural shape, built when the renderer needs it.
    Shape(ShapeDesc),
    /// The meshes of an OBJ file.
    Obj(ObjModel),
}

/// An OBJ file as a scene draws it.
#[derive(Clone, Debug)]
pub struct ObjModel {
    /// The file, as the scene file's folder resolves it.
    pub path: PathBuf,
    /// Its meshes and MTL materials, loaded once and shared by every model that names the file.
    pub data: Arc<ObjScene>,
    /// Per MTL material of `data` (same order), the scene material that draws it.
    pub materials: Vec<usize>,
}

/// Equal when they are the same load of the same file drawn with the same materials (comparing
/// the meshes themselves would cost as much as loading them).
impl PartialEq for ObjModel {
    fn eq(&self, other: &Self) -> bool {
        self.path == other.path
            && Arc::ptr_eq(&self.data, &other.data)
            && self.materials == other.materials
    }
}

impl ObjModel {
    /// The scene material of each of the file's meshes: its MTL material's, or `fallback` where
    /// the faces have none (no `usemtl`, or a material no MTL file defines).
    pub fn mesh_materials(&self, fallback: usize) -> impl Iterator<Item = usize> + '_ {
        self.data
            .meshes
            .iter()
            .map(move |m| m.material.map_or(fallback, |i| self.materials[i]))
    }
}

/// One object: a shape or an OBJ file, with a material, placed in the world.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub geometry: Geometry,
    /// Index into `Scene::materials`: the material of a shape, or of an OBJ file's faces that have
    /// no material of their own.
    pub material: usize,
    pub position: Vec3,
    /// Euler angles in degrees, applied X, then Y, then Z.
    pub rotation_deg: Vec3,
    pub scale: Vec3,
}

impl Model {
    /// The model's shape at the origin: no rotation, unit scale, material 0.
    pub fn new(shape: ShapeDesc) -> Model {
        Model {
            geometry: Geometry::Shape(shape),
            material: 0,
            position: Vec3::ZERO,
            rotation_deg: Vec3::ZERO,
            scale: Vec3::ONE,
        }
    }

    /// Rejects values that make no sense, naming the field (the material index is the scene's to
    /// check).
    pub fn check(&self) -> Result<(), FieldError> {
        if let Some(shape) = self.shape() {
            let tiling = shape.tiling;
            if !(tiling > 0.0 && tiling <= 1000.0) {
                return Err(FieldError::new(
                    "tiling",
                    format!("tiling = {tiling} is outside (0, 1000]"),
                ));
            }
        }
        // A negative scale mirrors the model and turns its triangles inside out for back-face
        // culling; a zero one flattens it and breaks its normals.
        if self.scale.min_element() <= 0.0 {
            return Err(FieldError::new(
                "scale",
                format!("scale = {} must be > 0 on every axis", self.scale),
            ));
        }
        Ok(())
    }

    /// The shape, if the model is one.
    pub fn shape(&self) -> Option<&ShapeDesc> {
        match &self.geometry {
            Geometry::Shape(shape) => Some(shape),
            Geometry::Obj(_) => None,
        }
    }

    /// The shape, if the model is one, to change.
    pub fn shape_mut(&mut self) -> Option<&mut ShapeDesc> {
        match &mut self.geometry {
            Geometry::Shape(shape) => Some(shape),
            Geometry::Obj(_) => None,
        }
    }

    /// Every material the model draws with.
    pub fn materials(&self) -> Vec<usize> {
        match &self.geometry {
            Geometry::Shape(_) => vec![self.material],
            Geometry::Obj(obj) => obj.mesh_materials(self.material).collect(),
        }
    }

    /// World from object space: scale, then rotate (X, then Y, then Z, in degrees), then translate.
    pub fn transform(&self) -> Mat4 {
        let r = self.rotation_deg;
        let rotation = Quat::from_euler(
            glam::EulerRot::ZYX,
            r.z.to_radians(),
            r.y.to_radians(),
            r.x.to_radians(),
        );
        Mat4::from_scale_rotation_translation(self.scale, rotation, self.position)
    }
}

/// Everything one frame shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Where the scene came from (a preset name or a file), for messages and reports.
    pub source: String,
    pub settings: Settings,
    pub camera: Camera,
    /// Further named cameras (`<view>` elements), for the benchmark; drawing uses `camera`.
    pub views: Vec<camera::NamedView>,
    /// Camera paths (`<path>` elements), for the benchmark's shimmer measurement.
    pub paths: Vec<camera_path::CameraPath>,
    pub lights: Vec<Light>,
    pub materials: Vec<Material>,
    pub models: Vec<Model>,
    /// What was missing or odd but did not stop the scene from loading (an OBJ file's missing MTL
    /// file or textures, each naming the file); the command line prints them.
    pub warnings: Vec<String>,
}

impl Scene {
    /// Makes every material use `technique` (the `--technique` option).
    pub fn set_technique(&mut self, technique: Technique) {
        for m in &mut self.materials {
            m.technique = technique;
            if !technique.supports_self_shadow() {
                m.params.self_shadow = false;
            }
            if !technique.supports_alpha_test() {
                m.params.alpha_test = false;
            }
        }
    }

    /// Rejects a scene that makes no sense, naming the part and field.
    pub fn check(&self) -> Result<(), String> {
        let source = &self.source;
        self.settings
            .check()
            .map_err(|e| format!("{source}: settings.{e}"))?;
        self.camera
            .check()
            .map_err(|e| format!("{source}: camera.{e}"))?;
        if self.lights.len() > light::MAX_LIGHTS {
            return Err(format!(
                "{source}: {} lights, at most {} are supported",
                self.lights.len(),
                light::MAX_LIGHTS
            ));
        }
        for (i, l) in self.lights.iter().enumerate() {
            l.check().map_err(|e| format!("{source}: light{i}.{e}"))?;
        }
        for m in &self.materials {
            m.check()
                .map_err(|e| format!("{source}: material `{}`: {e}", m.name))?;
        }
        for (i, model) in self.models.iter().enumerate() {
            model
                .check()
                .map_err(|e| format!("{source}: model{i}.{e}"))?;
            let count = self.materials.len();
            if let Some(m) = model.materials().into_iter().find(|&m| m >= count) {
                return Err(format!(
                    "{source}: model{i} names material {m} but there are {count}"
                ));
            }
            if let Geometry::Obj(obj) = &model.geometry {
                if obj.materials.len() != obj.data.materials.len() {
                    return Err(format!(
                        "{source}: model{i}: {} has {} MTL materials but {} are mapped",
                        obj.path.display(),
                        obj.data.materials.len(),
                        obj.materials.len()
                    ));
                }
            }
        }
        Ok(())
    }

    /// The materials some model draws with.
    pub fn used_materials(&self) -> BTreeSet<usize> {
        self.models.iter().flat_map(Model::materials).collect()
    }

    /// The distinct OBJ files the models draw, each once.
    pub fn obj_files(&self) -> Vec<&ObjModel> {
        let mut files: Vec<&ObjModel> = Vec::new();
        for model in &self.models {
            if let Geometry::Obj(obj) = &model.geometry {
                if !files.iter().any(|f| Arc::ptr_eq(&f.data, &obj.data)) {
                    files.push(obj);
                }
            }
        }
        files
    }
}
