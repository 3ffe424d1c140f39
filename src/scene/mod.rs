//! The scene model: pure data and CPU work, testable without a GPU (DESIGN section 2). A `Scene`
//! holds what is drawn (models with materials), how it is lit and seen, and global settings; the
//! renderer's plan decides from it what to build.

pub mod camera;
pub mod fields;
pub mod light;
pub mod material;
pub mod mesh;
pub mod obj;
pub mod overrides;
pub mod presets;
pub mod shapes;
pub mod shared_data;
pub mod stress;
pub mod tangents;
pub mod texgen;
pub mod texture;
pub mod texture_set;
pub mod xml;

use crate::permutation::Technique;
use camera::Camera;
use fields::FieldError;
use glam::{Mat4, Quat, Vec3};
use light::Light;
use material::Material;
use shapes::ShapeDesc;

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
        Ok(())
    }
}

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
        }
    }
}

/// One object: a shape with a material, placed in the world.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub shape: ShapeDesc,
    /// Index into `Scene::materials`.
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
            shape,
            material: 0,
            position: Vec3::ZERO,
            rotation_deg: Vec3::ZERO,
            scale: Vec3::ONE,
        }
    }

    /// Rejects values that make no sense, naming the field (the material index is the scene's to
    /// check).
    pub fn check(&self) -> Result<(), FieldError> {
        let tiling = self.shape.tiling;
        if !(tiling > 0.0 && tiling <= 1000.0) {
            return Err(FieldError::new(
                "tiling",
                format!("tiling = {tiling} is outside (0, 1000]"),
            ));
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
    pub lights: Vec<Light>,
    pub materials: Vec<Material>,
    pub models: Vec<Model>,
}

impl Scene {
    /// Makes every material use `technique` (the `--technique` option).
    pub fn set_technique(&mut self, technique: Technique) {
        for m in &mut self.materials {
            m.technique = technique;
            if !technique.supports_self_shadow() {
                m.params.self_shadow = false;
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
            if model.material >= self.materials.len() {
                return Err(format!(
                    "{source}: model{i} names material {} but there are {}",
                    model.material,
                    self.materials.len()
                ));
            }
        }
        Ok(())
    }
}
