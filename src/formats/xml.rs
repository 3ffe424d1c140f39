//! Scene files: XML (roxmltree) into a [`Scene`]. The format is documented in
//! `docs/scene-format.md`; this module owns reading it and pointing at what is wrong.
//!
//! Every attribute goes through the same field tables as `--set` (`fields.rs`), so names and value
//! syntax are one thing. What this module adds is what only a file has: elements, positions, and
//! names for materials. Each object is checked as soon as it is read (its `check()`), so an
//! out-of-range value is reported at its attribute's line and column; `Scene::check` runs at the end
//! for what spans objects. Unknown elements and attributes are errors with the nearest valid name:
//! a typo must not silently leave a default in place.
//!
//! Paths in the file are relative to the file's folder (`shared_data::resolve`, which also finds
//! Sponza's `../assets/sponza/...` wherever it is), and texture and OBJ files must exist when the
//! scene is read, so a missing file is reported where it is named rather than when the renderer
//! loads it. OBJ files are loaded here, once each (`xml_models.rs`), because their MTL materials are
//! scene materials that the file's `<material>` elements may refine by name; what is missing inside
//! an OBJ file (its MTL, a texture) is a warning in `Scene::warnings`, not an error.

use crate::formats::fields::{self, Field};
use crate::formats::shared_data;
use crate::model::camera::{Camera, NamedView, SCENE_CAMERA_VIEW};
use crate::model::field_error::FieldError;
use crate::model::light::{self, Light, LightKind};
use crate::model::material::{Material, TextureSource};
use crate::model::{Geometry, Scene, Settings};
use crate::permutation::Technique;
use glam::Vec3;
use roxmltree::{Attribute, Document, Node};
use std::path::{Path, PathBuf};

/// Why a scene file could not be read. Every message names the file; the `At` kind also the line
/// and column and the element or attribute.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The file is missing or unreadable.
    #[error("cannot read scene file {}: {source}", .path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// Something at a place in the file: broken XML, an unknown name, a bad or out-of-range value.
    #[error("{file}:{line}:{column}: {message}")]
    At {
        file: String,
        line: u32,
        column: u32,
        message: String,
    },
    /// The scene as a whole makes no sense (`Scene::check`; the message starts with the file).
    #[error("{0}")]
    Invalid(String),
}

/// The child elements of `<scene>`.
const ELEMENTS: [&str; 8] = [
    "settings", "camera", "view", "path", "light", "material", "model", "stress",
];

/// The `<material>` attributes that make its textures a file set.
const FILE_ATTRIBUTES: [&str; 10] = [
    "colour",
    "color",
    "normal",
    "height",
    "height_kind",
    "specular",
    "ao",
    "alpha",
    "metal_roughness",
    "emissive",
];

/// Reads and parses the scene file at `path`; its relative paths are relative to its folder.
pub fn load_scene(path: &Path) -> Result<Scene, SceneError> {
    if is_model_file(path) {
        return model_scene(path);
    }
    let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io {
        path: path.into(),
        source,
    })?;
    let base_dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    parse_scene(&text, &path.display().to_string(), base_dir)
}

/// Whether `path` names a model file (`.obj`, `.gltf`, `.glb`) rather than a scene file: such a
/// file given as a scene (`--scene model.gltf`, or dropped on the viewer) is drawn by
/// [`model_scene`].
pub fn is_model_file(path: &Path) -> bool {
    path.extension().is_some_and(|e| {
        let e = e.to_string_lossy().to_ascii_lowercase();
        ["obj", "gltf", "glb"].contains(&e.as_str())
    })
}

/// A scene of one model file with its own materials: a sun from above and in front, and a camera
/// that frames the model's bounds (looking at its centre from the front, slightly above, at a
/// distance that fits its bounding sphere into the vertical field of view).
pub fn model_scene(path: &Path) -> Result<Scene, SceneError> {
    let attribute = match path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
    {
        Some(e) if e == "obj" => "obj",
        _ => "gltf",
    };
    let name = path.file_name().map(PathBuf::from).unwrap_or_default();
    let escaped = name
        .to_string_lossy()
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('"', "&quot;");
    let text = format!(
        r#"<scene description="{escaped}">
             <light kind="directional" direction="-0.3,-1,-0.5" ambient="0.25" specular="0.3"/>
             <model {attribute}="{escaped}"/>
           </scene>"#
    );
    let base_dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    // Errors come from the model file, never from the few lines made here: they name the file
    // alone (the loader's message starts with it), not a place in the made-up text.
    let mut scene =
        parse_scene(&text, &path.display().to_string(), base_dir).map_err(|e| match e {
            SceneError::At { message, .. } => SceneError::Invalid(
                message
                    .split_once("\": ")
                    .map_or(message.clone(), |(_, rest)| rest.to_string()),
            ),
            other => other,
        })?;
    if let Some(Geometry::Obj(model)) = scene.models.first().map(|m| &m.geometry) {
        let (lo, hi) = model.data.bounds;
        let (lo, hi) = (Vec3::from(lo), Vec3::from(hi));
        let centre = (lo + hi) * 0.5;
        let radius = ((hi - lo).length() * 0.5).max(1e-3);
        let fov = scene.camera.fov_y_deg.to_radians();
        let distance = radius / (fov * 0.5).sin() * 1.05;
        scene.camera.target = centre;
        scene.camera.eye = centre + Vec3::new(0.0, 0.35, 1.0).normalize() * distance;
        scene.camera.near = (distance - radius).max(distance * 1e-3) * 0.5;
        scene.camera.far = (distance + radius) * 2.0;
    }
    Ok(scene)
}

/// Parses scene XML. `source_name` names it in messages and becomes `Scene::source`; relative paths
/// are taken relative to `base_dir`.
pub fn parse_scene(text: &str, source_name: &str, base_dir: &Path) -> Result<Scene, SceneError> {
    let doc = Document::parse(text).map_err(|e| {
        let pos = e.pos();
        SceneError::At {
            file: source_name.into(),
            line: pos.row,
            column: pos.col,
            message: format!("not well-formed XML: {e}"),
        }
    })?;
    Reader {
        doc: &doc,
        file: source_name,
        base_dir,
    }
    .scene()
}

/// The `description` attribute of the root element, if the text is XML and has one (for listing
/// presets without building them).
pub fn description(text: &str) -> Option<String> {
    let doc = Document::parse(text).ok()?;
    doc.root_element()
        .attribute("description")
        .map(str::to_string)
}

struct Reader<'a, 'input> {
    doc: &'a Document<'input>,
    file: &'a str,
    base_dir: &'a Path,
}

impl Reader<'_, '_> {
    fn at(&self, pos: usize, message: String) -> SceneError {
        let p = self.doc.text_pos_at(pos);
        SceneError::At {
            file: self.file.into(),
            line: p.row,
            column: p.col,
            message,
        }
    }

    fn at_node(&self, node: Node, message: String) -> SceneError {
        self.at(node.range().start, message)
    }

    fn scene(&self) -> Result<Scene, SceneError> {
        let root = self.doc.root_element();
        if root.tag_name().name() != "scene" {
            let name = root.tag_name().name();
            return Err(self.at_node(
                root,
                format!("the root element is <{name}>, expected <scene>"),
            ));
        }
        let mut scene = Scene {
            source: self.file.into(),
            settings: Settings::default(),
            camera: Camera::default(),
            views: Vec::new(),
            paths: Vec::new(),
            lights: Vec::new(),
            materials: Vec::new(),
            models: Vec::new(),
            warnings: Vec::new(),
        };
        self.fill::<()>(root, &[], &mut (), &["description"])?;
        let (mut settings_seen, mut camera_seen) = (false, false);
        // Materials and models are read after the rest, so that a model may come before its
        // material and a material may refine one that an OBJ file brings.
        let (mut material_nodes, mut placed) = (Vec::new(), Vec::new());
        // Views after the camera, whose lens (field of view, near, far) they start from.
        let (mut view_nodes, mut path_nodes) = (Vec::new(), Vec::new());
        for node in self.children(root)? {
            match node.tag_name().name() {
                "settings" => {
                    self.once(node, &mut settings_seen)?;
                    self.fill(node, fields::SETTINGS, &mut scene.settings, &[])?;
                    self.checked(node, scene.settings.check())?;
                }
                "camera" => {
                    self.once(node, &mut camera_seen)?;
                    self.fill(node, fields::CAMERA, &mut scene.camera, &[])?;
                    self.checked(node, scene.camera.check())?;
                }
                "light" => {
                    if scene.lights.len() == light::MAX_LIGHTS {
                        let message = format!(
                            "<light>: at most {} lights are supported",
                            light::MAX_LIGHTS
                        );
                        return Err(self.at_node(node, message));
                    }
                    scene.lights.push(self.light(node)?);
                }
                "view" => view_nodes.push(node),
                "path" => {
                    path_nodes.push(node);
                    continue;
                }
                "material" => material_nodes.push(node),
                "model" | "stress" => placed.push(node),
                other => {
                    let message = fields::unknown("element", other, ELEMENTS.into_iter());
                    return Err(self.at_node(node, message));
                }
            }
            if let Some(child) = self.children(node)?.next() {
                let (parent, name) = (node.tag_name().name(), child.tag_name().name());
                let message = format!("unknown element `{name}`: <{parent}> has no child elements");
                return Err(self.at_node(child, message));
            }
        }
        for node in view_nodes {
            let view = self.view(node, &scene)?;
            scene.views.push(view);
        }
        for node in path_nodes {
            let path = self.path(node, &scene)?;
            scene.paths.push(path);
        }
        let mut objs = self.obj_files(&placed)?;
        // The file's own materials first, then those of its OBJ files, then refinements of those.
        let mut refinements = Vec::new();
        for node in material_nodes {
            match self.refined(node, &objs)? {
                Some(target) => refinements.push((node, target)),
                None => {
                    let material = self.material(node)?;
                    self.add_material(&mut scene.materials, material, node)?;
                }
            }
        }
        for obj in &mut objs {
            obj.place_materials(&mut scene.materials);
            scene.warnings.extend(obj.data.warnings.iter().cloned());
        }
        for (node, target) in refinements {
            for index in target.indices(&objs) {
                self.material_attributes(node, &mut scene.materials[index], &["name"])?;
            }
        }
        for node in placed {
            if node.tag_name().name() == "stress" {
                scene.models.extend(self.stress(node, &scene.materials)?);
            } else {
                scene
                    .models
                    .push(self.model(node, &scene.materials, &objs)?);
            }
        }
        scene.check().map_err(SceneError::Invalid)?;
        Ok(scene)
    }

    /// Adds `material`, read from `node`, unless its name is taken.
    fn add_material(
        &self,
        materials: &mut Vec<Material>,
        material: Material,
        node: Node,
    ) -> Result<(), SceneError> {
        if materials.iter().any(|m| m.name == material.name) {
            let message = format!("material name `{}` is used twice", material.name);
            return Err(self.at_attribute(node, "name", message));
        }
        materials.push(material);
        Ok(())
    }

    /// The element children of `node`; text other than white space is an error.
    fn children<'a>(
        &self,
        node: Node<'a, 'a>,
    ) -> Result<impl Iterator<Item = Node<'a, 'a>>, SceneError> {
        for child in node.children().filter(|c| c.is_text()) {
            let text = child.text().unwrap_or("");
            // At the first character that is not white space, not where the white space starts.
            if let Some(offset) = text.find(|c: char| !c.is_whitespace()) {
                let name = node.tag_name().name();
                let message = format!("unexpected text inside <{name}>");
                return Err(self.at(child.range().start + offset, message));
            }
        }
        Ok(node.children().filter(|c| c.is_element()))
    }

    fn once(&self, node: Node, seen: &mut bool) -> Result<(), SceneError> {
        if std::mem::replace(seen, true) {
            let name = node.tag_name().name();
            return Err(self.at_node(node, format!("<{name}> may appear only once")));
        }
        Ok(())
    }

    /// Writes every attribute of `node` through `table`, except those in `handled` (which the caller
    /// reads itself). An attribute in neither is an error suggesting the nearest valid name.
    fn fill<T>(
        &self,
        node: Node,
        table: &[Field<T>],
        object: &mut T,
        handled: &[&str],
    ) -> Result<(), SceneError> {
        for a in node.attributes() {
            if !handled.contains(&a.name()) {
                self.set_attribute(node, a, table, object, handled)?;
            }
        }
        Ok(())
    }

    /// Writes attribute `a` of `node` through `table`; `handled` are the other names valid there.
    fn set_attribute<T>(
        &self,
        node: Node,
        a: Attribute,
        table: &[Field<T>],
        object: &mut T,
        handled: &[&str],
    ) -> Result<(), SceneError> {
        let element = self.element_label(node);
        let Some(field) = table.iter().find(|f| f.name == a.name()) else {
            let valid = table.iter().map(|f| f.name).chain(handled.iter().copied());
            let message = format!(
                "{element}: {}",
                fields::unknown("attribute", a.name(), valid)
            );
            return Err(self.at(a.range().start, message));
        };
        field.write(object, a.value()).map_err(|e| {
            let message = format!("{element} {}=\"{}\": {e}", a.name(), a.value());
            self.at(a.range().start, message)
        })
    }

    /// Places an object's check failure at the attribute it names (or the element, if the value
    /// was a default).
    fn checked(&self, node: Node, result: Result<(), FieldError>) -> Result<(), SceneError> {
        result.map_err(|e| {
            let element = self.element_label(node);
            self.at_attribute(node, e.field, format!("{element}: {e}"))
        })
    }

    /// An error at attribute `field` of `node` (spelt either way, colour or color), or at `node`.
    fn at_attribute(&self, node: Node, field: &str, message: String) -> SceneError {
        let attribute = node
            .attributes()
            .find(|a| a.name() == field || a.name().replace("color", "colour") == field);
        match attribute {
            Some(a) => self.at(a.range().start, message),
            None => self.at_node(node, message),
        }
    }

    /// `<material name="bricks">`, `<light>`: the element as a message names it.
    fn element_label(&self, node: Node) -> String {
        let name = node.tag_name().name();
        match node.attribute("name") {
            Some(n) => format!("<{name} name=\"{n}\">"),
            None => format!("<{name}>"),
        }
    }

    /// A `<view>`: a name and the camera attributes that differ from the scene's `<camera>`.
    fn view(&self, node: Node, scene: &Scene) -> Result<NamedView, SceneError> {
        let Some(name) = node.attribute("name").map(str::trim) else {
            let message = "a <view> needs a name=\"...\" (reports and --views name it)".into();
            return Err(self.at_node(node, message));
        };
        let taken = name == SCENE_CAMERA_VIEW || scene.views.iter().any(|v| v.name == name);
        if name.is_empty() || taken || name.contains([';', '=', '/']) {
            let message = match taken {
                true => format!("view name `{name}` is used twice (`camera` is the <camera>'s)"),
                false => format!("view name `{name}` must be non-empty, without `;`, `=` or `/`"),
            };
            return Err(self.at_attribute(node, "name", message));
        }
        let mut camera = scene.camera;
        self.fill(node, fields::CAMERA, &mut camera, &["name"])?;
        self.checked(node, camera.check())?;
        Ok(NamedView {
            name: name.to_string(),
            camera,
        })
    }

    fn light(&self, node: Node) -> Result<Light, SceneError> {
        // The kind first, because it decides the defaults (a point light attenuates).
        let mut light = Light::directional(Vec3::NEG_Y);
        if let Some(kind) = node.attribute_node("kind") {
            self.set_attribute(node, kind, fields::LIGHT, &mut light, &[])?;
        }
        let above = Vec3::new(0.0, 2.0, 0.0);
        light = match light.kind {
            LightKind::Directional => light,
            LightKind::Point => Light::point(above),
            LightKind::Spot => Light::spot(above, Vec3::NEG_Y),
        };
        self.fill(node, fields::LIGHT, &mut light, &["kind"])?;
        self.checked(node, light.check())?;
        Ok(light)
    }

    /// A new material: its name and attributes over the defaults.
    fn material(&self, node: Node) -> Result<Material, SceneError> {
        let mut material = Material::generated("", Technique::Normal, "bricks");
        self.material_attributes(node, &mut material, &[])?;
        if material.name.is_empty() {
            let message = "a <material> needs a name=\"...\" (models refer to it)".to_string();
            return Err(self.at_node(node, message));
        }
        Ok(material)
    }

    /// Applies the attributes of `node` (but those in `handled`) to `material` and checks it: map
    /// files resolved against the scene file's folder and present, their conventions stated.
    fn material_attributes(
        &self,
        node: Node,
        material: &mut Material,
        handled: &[&str],
    ) -> Result<(), SceneError> {
        // Checked before the attributes are applied: applied in order, the last would win.
        let file_map = node
            .attributes()
            .find(|a| FILE_ATTRIBUTES.contains(&a.name()));
        if let (Some(set), Some(file)) = (node.attribute_node("textures"), file_map) {
            let message = format!(
                "{}: textures=\"{}\" (a generated set) and {}=\"...\" (a map file) exclude each other",
                self.element_label(node),
                set.value(),
                file.name()
            );
            return Err(self.at(set.range().start, message));
        }
        self.fill(node, &fields::MATERIAL, material, handled)?;
        if let TextureSource::Files(files) = &mut material.textures {
            let element = self.element_label(node);
            // Only the maps this element names: the others are resolved already (an OBJ file's
            // maps against its MTL file's folder).
            for (field, slot) in files.maps_mut() {
                let named = node
                    .attributes()
                    .any(|a| a.name() == field || (field == "colour" && a.name() == "color"));
                let Some(path) = slot.as_mut().filter(|_| named) else {
                    continue;
                };
                let resolved = shared_data::resolve(self.base_dir, path);
                if !resolved.is_file() {
                    let why = shared_data::missing(path, &resolved);
                    return Err(self.at_attribute(
                        node,
                        field,
                        format!("{element} {field}: {why}"),
                    ));
                }
                *path = resolved;
            }
            // A file's conventions differ from set to set and a wrong one is a subtle error (the
            // relief inverts), so a scene must state them (see the textures README).
            let requirements = [
                ("normal", "normal_y", "normal_y=\"gl\" or \"dx\""),
                (
                    "height",
                    "height_kind",
                    "height_kind=\"height\" or \"depth\"",
                ),
            ];
            for (map, attribute, what) in requirements {
                if node.attribute(map).is_some() && node.attribute(attribute).is_none() {
                    let message = format!("{element}: a map file needs its convention: say {what}");
                    return Err(self.at_node(node, message));
                }
            }
        }
        self.checked(node, material.check())
    }
}

#[path = "xml_models.rs"]
mod models;
#[path = "xml_paths.rs"]
mod paths;
#[cfg(test)]
#[path = "xml_tests.rs"]
mod tests;
