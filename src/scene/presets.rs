//! Built-in presets. `default` is the plane with normal mapping on the project's own bricks under
//! one directional light; the others reuse it with another technique. (Presets as XML scene files,
//! DESIGN section 7, come with the scene format.)

use super::camera::Camera;
use super::light::Light;
use super::material::Material;
use super::shapes::{Shape, ShapeDesc};
use super::{Model, Scene, Settings};
use crate::permutation::Technique;
use glam::Vec3;

/// A preset's name and what it shows.
pub struct Preset {
    pub name: &'static str,
    pub description: &'static str,
}

/// Every preset `by_name` knows: `default` plus one per technique.
pub fn list() -> Vec<Preset> {
    let mut presets = vec![Preset {
        name: "default",
        description: "plane, normal mapping, generated bricks, one directional light",
    }];
    for t in Technique::ALL {
        presets.push(Preset {
            name: t.name(),
            description: "the default plane drawn with this technique",
        });
    }
    presets
}

/// The scene of preset `name`.
pub fn by_name(name: &str) -> Option<Scene> {
    if name == "default" {
        return Some(plane(Technique::Normal, "default"));
    }
    Technique::from_name(name).map(|t| plane(t, name))
}

fn plane(technique: Technique, name: &str) -> Scene {
    let mut material = Material::generated("bricks", technique, "bricks");
    material.params.height_scale = 0.05;
    // Displacement moves vertices, so it needs many; tessellation multiplies a coarse grid's
    // triangles (16 x 16 quads at factor 16 gives a vertex every 1/128 of the plane).
    let (shape, subdivisions) = match technique {
        Technique::Displacement => (Shape::Grid, 0),
        Technique::Tessellation => (Shape::Grid, 16),
        _ => (Shape::Plane, 0),
    };
    Scene {
        source: format!("preset `{name}`"),
        settings: Settings::default(),
        camera: Camera {
            eye: Vec3::new(0.0, 1.2, 1.5),
            target: Vec3::new(0.0, 0.0, 0.1),
            ..Camera::default()
        },
        // From above and slightly in front, so the centre of the plane faces the light most.
        lights: vec![Light::directional(Vec3::new(-0.3, -1.0, -0.4))],
        materials: vec![material],
        models: vec![Model {
            shape: ShapeDesc {
                shape,
                tiling: 2.0,
                subdivisions,
            },
            material: 0,
            position: Vec3::ZERO,
            rotation_deg: Vec3::ZERO,
            scale: Vec3::ONE,
        }],
    }
}
