//! The scene file's `<model>` and `<stress>` elements, and the model files they name (OBJ with
//! `obj="..."`, glTF 2.0 with `gltf="..."`): each file loaded once, its materials (MTL or glTF)
//! turned into scene materials called `FILE/MATERIAL` (`sponza.obj/Bricks`, `sponza.gltf/Bricks`),
//! which a `<material name="sponza.obj/Bricks" .../>` refines, and `sponza.obj/*` refines all at
//! once.

use super::{Reader, SceneError};
use crate::formats::fields;
use crate::formats::gltf::load_gltf;
use crate::formats::obj::load_obj;
use crate::formats::shared_data;
use crate::geometry::stress;
use crate::model::imported::ObjScene;
use crate::model::material::{Material, TextureFiles, TextureSource};
use crate::model::shape::{ShapeDesc, MAX_SUBDIVISIONS};
use crate::model::{Geometry, Model, ObjModel};
use crate::permutation::Technique;
use roxmltree::Node;
use std::path::PathBuf;
use std::sync::Arc;

/// An OBJ file that models name, loaded once.
pub(super) struct ObjFile {
    pub path: PathBuf,
    /// The file's name: the prefix of its materials' names.
    pub label: String,
    pub data: Arc<ObjScene>,
    /// Its scene materials, in `data.materials` order, then the neutral `FILE/default` for faces
    /// without a material if it has such faces (indices into the scene's materials, once placed).
    pub materials: Vec<usize>,
    /// The neutral material's index, if there is one.
    pub default: Option<usize>,
}

/// The name of the neutral material of an OBJ file's faces that have no material.
const DEFAULT_MATERIAL: &str = "default";

impl ObjFile {
    /// The names of its materials after the file name's `/`, in `materials` order.
    fn material_names(&self) -> Vec<String> {
        let mut names: Vec<String> = self.data.materials.iter().map(|m| m.name.clone()).collect();
        if self.needs_default() {
            names.push(DEFAULT_MATERIAL.into());
        }
        names
    }

    fn needs_default(&self) -> bool {
        self.data.meshes.iter().any(|m| m.material.is_none())
    }

    /// Appends its materials to the scene's (a name defined twice in its MTL files gets `#2`).
    pub fn place_materials(&mut self, materials: &mut Vec<Material>) {
        for (i, mtl_name) in self.material_names().into_iter().enumerate() {
            let mut name = format!("{}/{mtl_name}", self.label);
            let mut n = 2;
            while materials.iter().any(|m| m.name == name) {
                name = format!("{}/{mtl_name}#{n}", self.label);
                n += 1;
            }
            let material = match self.data.materials.get(i) {
                Some(mtl) => mtl.to_material(name),
                None => {
                    // White, flat, no height: what a missing MTL means.
                    let mut m = Material::generated(&name, Technique::Texture, "flat");
                    m.textures = TextureSource::Files(TextureFiles::default());
                    self.default = Some(materials.len());
                    m
                }
            };
            self.materials.push(materials.len());
            materials.push(material);
        }
    }
}

/// Which OBJ materials a `<material>` element refines: offsets into one file's `materials`.
pub(super) struct Target {
    obj: usize,
    offsets: Vec<usize>,
}

impl Target {
    pub fn indices(&self, objs: &[ObjFile]) -> Vec<usize> {
        self.offsets
            .iter()
            .map(|&o| objs[self.obj].materials[o])
            .collect()
    }
}

impl Reader<'_, '_> {
    /// Loads every OBJ file a `<model obj="...">` names, each once, in the order they are named.
    pub(super) fn obj_files(&self, placed: &[Node]) -> Result<Vec<ObjFile>, SceneError> {
        let mut files: Vec<ObjFile> = Vec::new();
        for node in placed {
            let Some(a) = model_file_attribute(*node) else {
                continue;
            };
            let path = self.obj_path(*node)?.expect("has obj or gltf");
            if files.iter().any(|f| f.path == path) {
                continue;
            }
            let label = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            if let Some(other) = files.iter().find(|f| f.label == label) {
                let message = format!(
                    "<model> {}=\"{}\": another model file has the name {label} ({}); materials are named after the file, so rename one",
                    a.name(),
                    a.value(),
                    other.path.display()
                );
                return Err(self.at(a.range().start, message));
            }
            let loaded = if a.name() == "gltf" {
                load_gltf(&path).map_err(|e| e.to_string())
            } else {
                load_obj(&path).map_err(|e| e.to_string())
            };
            let data = loaded.map_err(|e| {
                self.at(
                    a.range().start,
                    format!("<model> {}=\"{}\": {e}", a.name(), a.value()),
                )
            })?;
            files.push(ObjFile {
                path,
                label,
                data: Arc::new(data),
                materials: Vec::new(),
                default: None,
            });
        }
        Ok(files)
    }

    /// The model file `node`'s `obj` or `gltf` attribute names, resolved, and checked to exist.
    fn obj_path(&self, node: Node) -> Result<Option<PathBuf>, SceneError> {
        if let (Some(_), Some(g)) = (node.attribute_node("obj"), node.attribute_node("gltf")) {
            let message = format!(
                "<model> gltf=\"{}\": a model is one file, obj=\"...\" or gltf=\"...\", not both",
                g.value()
            );
            return Err(self.at(g.range().start, message));
        }
        let Some(a) = model_file_attribute(node) else {
            return Ok(None);
        };
        let named = PathBuf::from(a.value().trim());
        let path = shared_data::resolve(self.base_dir, &named);
        if !path.is_file() {
            let why = shared_data::missing(&named, &path);
            return Err(self.at(
                a.range().start,
                format!("<model> {}=\"{}\": {why}", a.name(), a.value()),
            ));
        }
        Ok(Some(path))
    }

    /// Which OBJ materials `node` refines, if its name is `FILE/MTLNAME` or `FILE/*` for an OBJ
    /// file of the scene; `None` for a material of its own. A name whose prefix looks like an OBJ
    /// file the scene has not loaded is an error (a typo would otherwise refine nothing).
    pub(super) fn refined(
        &self,
        node: Node,
        objs: &[ObjFile],
    ) -> Result<Option<Target>, SceneError> {
        let Some(name) = node.attribute("name").map(str::trim) else {
            return Ok(None);
        };
        let Some((file, material)) = name.split_once('/') else {
            return Ok(None);
        };
        let at_name = |message: String| self.at_attribute(node, "name", message);
        let Some(obj) = objs.iter().position(|o| o.label == file) else {
            let lower = file.to_ascii_lowercase();
            if [".obj", ".gltf", ".glb"].iter().any(|e| lower.ends_with(e)) {
                let labels = objs.iter().map(|o| o.label.as_str());
                let message = format!(
                    "<material name=\"{name}\">: {}",
                    fields::unknown("model file", file, labels)
                );
                return Err(at_name(message));
            }
            return Ok(None);
        };
        let names = objs[obj].material_names();
        let offsets = if material == "*" {
            (0..names.len()).collect()
        } else {
            match names.iter().position(|n| n == material) {
                Some(i) => vec![i],
                None => {
                    let what = format!("material of {file}");
                    let message = format!(
                        "<material name=\"{name}\">: {}",
                        fields::unknown(&what, material, names.iter().map(String::as_str))
                    );
                    return Err(at_name(message));
                }
            }
        };
        Ok(Some(Target { obj, offsets }))
    }

    pub(super) fn model(
        &self,
        node: Node,
        materials: &[Material],
        objs: &[ObjFile],
    ) -> Result<Model, SceneError> {
        let mut model = Model::new(ShapeDesc::default());
        let obj = match self.obj_path(node)? {
            Some(path) => {
                for shape_only in ["shape", "tiling", "subdivisions"] {
                    if let Some(a) = node.attribute_node(shape_only) {
                        let message = format!(
                            "<model> {shape_only}=\"{}\": a model is a shape or a model file (obj=\"...\" or gltf=\"...\"), not both",
                            a.value()
                        );
                        return Err(self.at(a.range().start, message));
                    }
                }
                let file = objs.iter().find(|f| f.path == path).expect("loaded");
                let mapped = file.materials[..file.data.materials.len()].to_vec();
                model.geometry = Geometry::Obj(ObjModel {
                    path,
                    data: file.data.clone(),
                    materials: mapped,
                });
                Some(file)
            }
            None => None,
        };
        self.fill(
            node,
            fields::MODEL,
            &mut model,
            &["material", "obj", "gltf"],
        )?;
        model.material = match (node.attribute_node("material"), obj) {
            (Some(a), _) => fields::material_index(materials, a.value()).map_err(|e| {
                self.at(
                    a.range().start,
                    format!("<model> material=\"{}\": {e}", a.value()),
                )
            })?,
            // Faces without a material use the file's neutral one (if it has such faces).
            (None, Some(file)) => file.default.unwrap_or(file.materials[0]),
            (None, None) if materials.len() == 1 => 0,
            (None, None) => {
                let message = format!(
                    "<model> needs material=\"NAME\": the scene has {} materials",
                    materials.len()
                );
                return Err(self.at_node(node, message));
            }
        };
        self.checked(node, model.check())?;
        Ok(model)
    }

    /// `<stress kind="grid" .../>`: a grid of models cycling through the shapes and `materials`;
    /// `<stress kind="mesh" .../>`: one dense grid of at least `triangles` triangles.
    pub(super) fn stress(
        &self,
        node: Node,
        materials: &[Material],
    ) -> Result<Vec<Model>, SceneError> {
        let kind = node.attribute("kind").map(str::trim);
        let grid = match kind {
            Some("grid") => true,
            Some("mesh") => false,
            _ => {
                let got = kind.map_or("none".to_string(), |k| format!("`{k}`"));
                let message = format!("<stress> needs kind=\"grid\" or \"mesh\" (got {got})");
                return Err(self.at_attribute(node, "kind", message));
            }
        };
        let mut attributes = self.stress_attributes(node, materials, kind, grid)?;
        let chosen = self.stress_materials(node, materials, attributes.chosen.take(), grid)?;
        let models = stress_models(grid, &attributes, &chosen);
        for m in &models {
            self.checked(node, m.check())?;
        }
        Ok(models)
    }

    /// Reads a `<stress>` element's attributes after its `kind`: each must be one that its kind
    /// takes; the model fields go onto the offset model.
    fn stress_attributes(
        &self,
        node: Node,
        materials: &[Material],
        kind: Option<&str>,
        grid: bool,
    ) -> Result<StressAttributes, SceneError> {
        const GRID: [&str; 5] = ["kind", "count", "materials", "subdivisions", "position"];
        const MESH: [&str; 7] = [
            "kind",
            "triangles",
            "material",
            "position",
            "rotation",
            "scale",
            "tiling",
        ];
        let valid: &[&str] = if grid { &GRID } else { &MESH };
        let error = |a: roxmltree::Attribute, e: String| {
            let message = format!(
                "<stress kind=\"{}\"> {}=\"{}\": {e}",
                kind.unwrap_or(""),
                a.name(),
                a.value()
            );
            self.at(a.range().start, message)
        };
        let material_list = |value: &str| -> Result<Vec<usize>, String> {
            value
                .split(',')
                .map(|name| fields::material_index(materials, name))
                .collect()
        };
        let mut count = (10u32, 10u32);
        let mut subdivisions = 16;
        let mut triangles = 1_000_000usize;
        let mut chosen = None;
        let mut offset = Model::new(ShapeDesc::default());
        for a in node.attributes() {
            if !valid.contains(&a.name()) {
                let message = format!(
                    "<stress kind=\"{}\">: {}",
                    kind.unwrap_or(""),
                    fields::unknown("attribute", a.name(), valid.iter().copied())
                );
                return Err(self.at(a.range().start, message));
            }
            let v = a.value();
            match a.name() {
                "kind" => {}
                "count" => count = parse_count(v).map_err(|e| error(a, e))?,
                "subdivisions" => {
                    subdivisions = fields::parse_u32(v).map_err(|e| error(a, e))?;
                }
                "triangles" => {
                    let max = 2 * MAX_SUBDIVISIONS as usize * MAX_SUBDIVISIONS as usize;
                    triangles = v
                        .trim()
                        .parse::<usize>()
                        .ok()
                        .filter(|t| (1..=max).contains(t))
                        .ok_or_else(|| {
                            error(a, format!("expected a whole number in [1, {max}]"))
                        })?;
                }
                "materials" | "material" => {
                    chosen = Some(material_list(v).map_err(|e| error(a, e))?);
                }
                _ => fields::set(fields::MODEL, "model field", &mut offset, a.name(), v)
                    .map_err(|e| error(a, e))?,
            }
        }
        Ok(StressAttributes {
            count,
            subdivisions,
            triangles,
            chosen,
            offset,
        })
    }

    /// The materials a `<stress>` element draws: those it names (a mesh names one), else the
    /// scene's only material.
    fn stress_materials(
        &self,
        node: Node,
        materials: &[Material],
        chosen: Option<Vec<usize>>,
        grid: bool,
    ) -> Result<Vec<usize>, SceneError> {
        match chosen {
            Some(list) if !grid && list.len() != 1 => {
                let message = "<stress kind=\"mesh\"> material=\"...\" names one material".into();
                Err(self.at_attribute(node, "material", message))
            }
            Some(list) => Ok(list),
            None if materials.len() == 1 => Ok(vec![0]),
            None => {
                let attribute = if grid { "materials" } else { "material" };
                let message = format!(
                    "<stress> needs {attribute}=\"...\": the scene has {} materials",
                    materials.len()
                );
                Err(self.at_node(node, message))
            }
        }
    }
}

/// What a `<stress>` element's attributes say: the grid's columns and rows and its models'
/// subdivisions, the mesh's triangles, the materials it names, and the offset model that holds
/// its position and other model fields.
struct StressAttributes {
    count: (u32, u32),
    subdivisions: u32,
    triangles: usize,
    chosen: Option<Vec<usize>>,
    offset: Model,
}

/// A `<stress>` element's models drawn with the `chosen` materials: the grid of models cycling
/// through the shapes and materials, shifted by the offset's position, or the one dense mesh with
/// the offset's fields and tiling.
fn stress_models(grid: bool, attributes: &StressAttributes, chosen: &[usize]) -> Vec<Model> {
    let (count, offset) = (attributes.count, &attributes.offset);
    if grid {
        let mut models =
            stress::stress_grid(count.0, count.1, chosen.len(), attributes.subdivisions);
        for m in &mut models {
            m.material = chosen[m.material];
            m.position += offset.position;
        }
        models
    } else {
        let tiling = offset.shape().map_or(1.0, |s| s.tiling);
        let mut model = offset.clone();
        model.geometry = Geometry::Shape(ShapeDesc {
            tiling,
            ..stress::dense_mesh_desc(attributes.triangles)
        });
        model.material = chosen[0];
        vec![model]
    }
}

/// `COLUMNS,ROWS`, each 1 to 1000.
fn parse_count(value: &str) -> Result<(u32, u32), String> {
    let parts: Vec<Option<u32>> = value
        .split(',')
        .map(|p| p.trim().parse().ok().filter(|n| (1..=1000).contains(n)))
        .collect();
    match parts.as_slice() {
        [Some(x), Some(z)] => Ok((*x, *z)),
        _ => Err("expected COLUMNS,ROWS, each a whole number in [1, 1000]".into()),
    }
}

/// The attribute naming a model file: `obj` or `gltf`.
fn model_file_attribute<'a, 'input>(
    node: Node<'a, 'input>,
) -> Option<roxmltree::Attribute<'a, 'input>> {
    node.attribute_node("obj")
        .or_else(|| node.attribute_node("gltf"))
}
