//! Built-in presets: scene files in `scenes/presets/`, embedded in the binary so that they work
//! from any folder (docs/architecture.md, section 7). `default` is the plane with normal mapping on
//! the project's own bricks under one directional light; there is one preset per technique, named
//! as the technique, and the thesis' presets (texture map, normal map, relief map, disp. tess.,
//! tess. sphere). Each file's root `description` is what `tmtechs list presets` prints.

use crate::formats::xml;
use crate::model::Scene;
use std::path::Path;

/// A preset's name and what it shows.
pub struct Preset {
    pub name: &'static str,
    pub description: String,
}

/// `(name, contents of scenes/presets/NAME.xml)`, so a name and its file cannot disagree.
macro_rules! preset {
    ($name:literal) => {
        (
            $name,
            include_str!(concat!("../../scenes/presets/", $name, ".xml")),
        )
    };
}

/// Every preset: name and file contents, in the order `list` gives them.
const PRESETS: [(&str, &str); 17] = [
    preset!("default"),
    preset!("texture"),
    preset!("normal"),
    preset!("parallax"),
    preset!("steep-parallax"),
    preset!("relief"),
    preset!("pom"),
    preset!("displacement"),
    preset!("tessellation"),
    preset!("maxmip"),
    preset!("packed-maxmip"),
    preset!("cone"),
    preset!("texture-map"),
    preset!("normal-map"),
    preset!("relief-map"),
    preset!("disp-tess"),
    preset!("tess-sphere"),
];

/// Every preset `by_name` knows.
pub fn list() -> Vec<Preset> {
    PRESETS
        .iter()
        .map(|(name, text)| Preset {
            name,
            description: xml::description(text).unwrap_or_default(),
        })
        .collect()
}

/// The scene of preset `name`.
///
/// # Panics
/// If the embedded file does not parse: that is a bug in the project, which the tests catch.
pub fn by_name(name: &str) -> Option<Scene> {
    let (_, text) = PRESETS.iter().find(|(n, _)| *n == name)?;
    // Presets use generated textures only; a relative path would be taken from the preset folder
    // of the source tree.
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/presets");
    let scene = xml::parse_scene(text, &format!("preset `{name}`"), &base)
        .unwrap_or_else(|e| panic!("built-in {e}"));
    Some(scene)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::shape::Shape;
    use crate::permutation::Technique;

    #[test]
    fn every_preset_parses_and_checks() {
        for p in list() {
            let scene = by_name(p.name).unwrap();
            scene.check().unwrap();
            assert!(!p.description.is_empty(), "{} has no description", p.name);
            assert!(
                !scene.models.is_empty() && !scene.lights.is_empty(),
                "{}",
                p.name
            );
        }
    }

    #[test]
    fn one_preset_per_technique_named_as_it() {
        for t in Technique::ALL.into_iter().chain(Technique::NEW) {
            let scene = by_name(t.name()).unwrap_or_else(|| panic!("no preset {}", t.name()));
            assert!(scene.materials.iter().all(|m| m.technique == t));
        }
        let shape = |name| by_name(name).unwrap().models[0].shape().unwrap().shape;
        assert_eq!(shape("displacement"), Shape::Grid);
        assert_eq!(shape("tess-sphere"), Shape::Sphere);
    }

    #[test]
    fn the_files_on_disk_are_the_presets() {
        // Every scenes/presets/*.xml is embedded (a new file must be added to PRESETS).
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/presets");
        let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .filter_map(|n| n.strip_suffix(".xml").map(str::to_string))
            .collect();
        on_disk.sort();
        let mut embedded: Vec<String> = PRESETS.iter().map(|(n, _)| n.to_string()).collect();
        embedded.sort();
        assert_eq!(on_disk, embedded);
    }

    #[test]
    fn default_matches_the_scene_it_replaced() {
        use glam::Vec3;
        let s = by_name("default").unwrap();
        assert_eq!(s.camera.eye, Vec3::new(0.0, 1.2, 1.5));
        assert_eq!(s.camera.target, Vec3::new(0.0, 0.0, 0.1));
        assert_eq!(
            s.lights,
            vec![crate::model::light::Light::directional(Vec3::new(
                -0.3, -1.0, -0.4
            ))]
        );
        let m = &s.materials[0];
        let expected =
            crate::model::material::Material::generated("bricks", Technique::Normal, "bricks");
        assert_eq!(*m, expected);
        assert_eq!(s.models[0].shape().unwrap().tiling, 2.0);
        assert_eq!(s.models[0].shape().unwrap().shape, Shape::Plane);
    }
}
