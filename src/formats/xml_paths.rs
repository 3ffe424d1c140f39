//! The scene file's `<path>` elements: a camera path's name, frame count and `<key eye target>`
//! key frames (docs/scene-format.md), checked where they are written.

use super::{Reader, SceneError};
use crate::formats::fields;
use crate::model::camera_path::{CameraPath, PathKey, DEFAULT_FRAMES};
use crate::model::Scene;
use glam::Vec3;
use roxmltree::Node;

/// The fields of `<key>`.
const KEY: &[fields::Field<PathKey>] = &[
    fields::field("eye", |k, v| fields::parse_vec3(v).map(|x| k.eye = x)),
    fields::field("target", |k, v| fields::parse_vec3(v).map(|x| k.target = x)),
];

impl Reader<'_, '_> {
    /// A `<path name="..." frames="N">` with its `<key>` children, each key's target defaulting to
    /// the scene camera's and its eye required.
    pub(super) fn path(&self, node: Node, scene: &Scene) -> Result<CameraPath, SceneError> {
        let Some(name) = node.attribute("name").map(str::trim) else {
            let message = "a <path> needs a name=\"...\" (bench --path names it)".into();
            return Err(self.at_node(node, message));
        };
        if name.is_empty() || scene.paths.iter().any(|p| p.name == name) {
            let message = format!("path name `{name}` is empty or used twice");
            return Err(self.at_attribute(node, "name", message));
        }
        let mut path = CameraPath {
            name: name.to_string(),
            keys: Vec::new(),
            frames: DEFAULT_FRAMES,
        };
        let frames = [fields::field("frames", |p: &mut CameraPath, v| {
            v.trim()
                .parse()
                .map(|n| p.frames = n)
                .map_err(|_| "expected a whole number of frames".to_string())
        })];
        self.fill(node, &frames, &mut path, &["name"])?;
        for child in self.children(node)? {
            if child.tag_name().name() != "key" {
                let name = child.tag_name().name();
                let message = format!("unknown element `{name}` in <path>: expected <key>");
                return Err(self.at_node(child, message));
            }
            if let Some(grandchild) = self.children(child)?.next() {
                let message = "a <key> has no child elements".to_string();
                return Err(self.at_node(grandchild, message));
            }
            if child.attribute("eye").is_none() {
                let message = "a <key> needs an eye=\"x,y,z\"".to_string();
                return Err(self.at_node(child, message));
            }
            let mut key = PathKey {
                eye: Vec3::ZERO,
                target: scene.camera.target,
            };
            self.fill(child, KEY, &mut key, &[])?;
            self.checked(child, key.check())?;
            path.keys.push(key);
        }
        self.checked(node, path.check())?;
        Ok(path)
    }
}
