//! The scene model: pure data and CPU work, testable without a GPU (DESIGN section 2). A `Scene`
//! holds what is drawn (models with materials), how it is lit and seen, and global settings; the
//! renderer's plan decides from it what to build.

pub mod camera;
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

use crate::permutation::Technique;
use camera::Camera;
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
        if self.lights.len() > light::MAX_LIGHTS {
            return Err(format!(
                "{}: {} lights, at most {} are supported",
                self.source,
                self.lights.len(),
                light::MAX_LIGHTS
            ));
        }
        for (i, l) in self.lights.iter().enumerate() {
            for (name, v) in [
                ("constant", l.constant),
                ("linear", l.linear),
                ("quadratic", l.quadratic),
                ("ambient", l.ambient),
                ("diffuse", l.diffuse),
                ("specular", l.specular),
            ] {
                if !v.is_finite() || v < 0.0 {
                    return Err(format!(
                        "{}: light{i}.{name} = {v} must be >= 0",
                        self.source
                    ));
                }
            }
            if !(0.0..=90.0).contains(&l.inner_deg) || !(0.0..=90.0).contains(&l.outer_deg) {
                return Err(format!(
                    "{}: light{i} cut-offs must be within [0, 90] degrees",
                    self.source
                ));
            }
        }
        for m in &self.materials {
            m.params
                .check()
                .map_err(|e| format!("{}: material `{}`: {e}", self.source, m.name))?;
            if m.params.self_shadow && !m.technique.supports_self_shadow() {
                return Err(format!(
                    "{}: material `{}`: self_shadow needs steep-parallax, relief or pom, not {}",
                    self.source,
                    m.name,
                    m.technique.name()
                ));
            }
        }
        for (i, model) in self.models.iter().enumerate() {
            if model.material >= self.materials.len() {
                return Err(format!(
                    "{}: model{i} names material {} but there are {}",
                    self.source,
                    model.material,
                    self.materials.len()
                ));
            }
        }
        let c = &self.camera;
        if !(1.0..=179.0).contains(&c.fov_y_deg) {
            return Err(format!(
                "{}: camera.fov_y = {} is outside [1, 179]",
                self.source, c.fov_y_deg
            ));
        }
        if !(c.near > 0.0 && c.far > c.near) {
            return Err(format!(
                "{}: camera.near and camera.far need 0 < near < far",
                self.source
            ));
        }
        if c.eye == c.target {
            return Err(format!("{}: camera.eye equals camera.target", self.source));
        }
        Ok(())
    }
}
