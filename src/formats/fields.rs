//! The named fields of scene objects: one table per object type, through which both `--set KEY=VALUE`
//! (`overrides.rs`) and XML attributes (`xml.rs`) write values, so the two can never spell a field
//! differently or parse it differently. `docs/scene-format.md` documents every name here (a test in
//! `xml.rs` checks that it does).
//!
//! A table entry is a name and a setter that parses the text value into the object. Setters check
//! only the value's type (a number, three numbers, a known name); ranges are checked on the whole
//! object afterwards (`MaterialParams::check` and friends), because some depend on two fields
//! (`min_layers <= max_layers`).

use crate::model::camera::Camera;
use crate::model::generated_sets;
use crate::model::light::{Light, LightKind};
use crate::model::material::{
    HeightKind, Material, NormalY, TextureFiles, TextureSource, GENERATED_SIZE,
};
use crate::model::material_params::{MaterialParams, Param, Range, Value, PARAMS};
use crate::model::shape::{Shape, ShapeDesc};
use crate::model::{Geometry, Model, Settings};
use crate::permutation::Technique;
use glam::Vec3;
use std::path::PathBuf;
use std::sync::LazyLock;

/// One named field of a `T`: how a text value is written into it.
pub struct Field<T> {
    /// The name in `--set` keys and XML attributes.
    pub name: &'static str,
    pub set: Setter<T>,
}

/// How a field's text value reaches the object.
pub enum Setter<T> {
    /// Parses `value` and stores it; the error says what was expected (not which field: the
    /// caller knows and adds it).
    Text(fn(&mut T, &str) -> Result<(), String>),
    /// A row of the material parameter table, parsed by its range into the object's parameters.
    Param(&'static Param, fn(&mut T) -> &mut MaterialParams),
}

impl<T> Clone for Setter<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Setter<T> {}

impl<T> Clone for Field<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Field<T> {}

impl<T> Field<T> {
    /// Parses `value` and writes it into `object`.
    pub fn write(&self, object: &mut T, value: &str) -> Result<(), String> {
        match self.set {
            Setter::Text(set) => set(object, value),
            Setter::Param(row, params) => {
                let value = parse_value(row.range, value)?;
                (row.set)(params(object), value);
                Ok(())
            }
        }
    }
}

/// `value` as a value of a parameter of `range`'s type (the range itself is checked on the whole
/// object afterwards).
pub fn parse_value(range: Range, value: &str) -> Result<Value, String> {
    match range {
        Range::Number { .. } => parse_f32(value).map(Value::Number),
        Range::Whole { .. } => parse_u32(value).map(Value::Whole),
        Range::Switch => parse_bool(value).map(Value::Switch),
        Range::Choice(names) => {
            let options: Vec<(&str, usize)> = names.iter().copied().zip(0..).collect();
            choice(value, &options).map(Value::Choice)
        }
    }
}

/// Writes `value` into `object`'s field `name`. `what` names the object kind for the message about an
/// unknown field (e.g. "material field").
pub fn set<T>(
    fields: &[Field<T>],
    what: &str,
    object: &mut T,
    name: &str,
    value: &str,
) -> Result<(), String> {
    let field = fields
        .iter()
        .find(|f| f.name == name)
        .ok_or_else(|| unknown(what, name, fields.iter().map(|f| f.name)))?;
    field.write(object, value)
}

/// "unknown WHAT `name`; did you mean `x`?", or the list of valid names when none is close.
pub fn unknown<'a>(what: &str, name: &str, valid: impl Iterator<Item = &'a str>) -> String {
    let valid: Vec<&str> = valid.collect();
    match nearest(name, &valid) {
        Some(best) => format!("unknown {what} `{name}`; did you mean `{best}`?"),
        None => format!(
            "unknown {what} `{name}`; expected one of: {}",
            valid.join(", ")
        ),
    }
}

/// The valid name closest to `name` by edit distance, if it is close enough to be a likely typo
/// (at most a third of the name's length, and at least 1, away).
pub fn nearest<'a>(name: &str, valid: &[&'a str]) -> Option<&'a str> {
    let limit = (name.chars().count() / 3).max(1);
    valid
        .iter()
        .map(|v| (edit_distance(name, v), *v))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, v)| v)
}

/// Edit distance, case-insensitive: inserting, deleting or substituting a character, or swapping
/// two adjacent ones (the commonest typo, `lihgt`), each counts 1 (optimal string alignment).
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_lowercase().chars().collect();
    let b: Vec<char> = b.to_lowercase().chars().collect();
    // d[i][j]: the distance between the first i characters of a and the first j of b.
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    d[0] = (0..=b.len()).collect();
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

/// A finite number.
pub fn parse_f32(value: &str) -> Result<f32, String> {
    value
        .trim()
        .parse::<f32>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("`{value}` is not a finite number"))
}

/// `true`/`false` (also `1`/`0`, `on`/`off`, `yes`/`no`).
pub fn parse_bool(value: &str) -> Result<bool, String> {
    match value.trim() {
        "true" | "1" | "on" | "yes" => Ok(true),
        "false" | "0" | "off" | "no" => Ok(false),
        _ => Err(format!("`{value}` is not true or false")),
    }
}

/// Three finite numbers `X,Y,Z`.
pub fn parse_vec3(value: &str) -> Result<Vec3, String> {
    let parts: Vec<_> = value.split(',').map(parse_f32).collect();
    match parts.as_slice() {
        [Ok(x), Ok(y), Ok(z)] => Ok(Vec3::new(*x, *y, *z)),
        _ => Err(format!("`{value}` is not three numbers X,Y,Z")),
    }
}

/// A whole number >= 0.
pub fn parse_u32(value: &str) -> Result<u32, String> {
    value
        .trim()
        .parse()
        .map_err(|_| format!("`{value}` is not a whole number >= 0"))
}

/// `value` as one of the named `options`; the error lists them (and suggests the nearest).
pub fn choice<K: Copy>(value: &str, options: &[(&str, K)]) -> Result<K, String> {
    let value = value.trim();
    if let Some((_, k)) = options.iter().find(|(name, _)| *name == value) {
        return Ok(*k);
    }
    let names: Vec<&str> = options.iter().map(|(name, _)| *name).collect();
    let list = match names.split_last() {
        Some((last, [])) => last.to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    };
    let hint = nearest(value, &names)
        .map(|n| format!(" (did you mean `{n}`?)"))
        .unwrap_or_default();
    Err(format!("`{value}` is not {list}{hint}"))
}

/// A table entry (a `const fn`, so that the tables are constants and each entry fits on one line).
pub(crate) const fn field<T>(
    name: &'static str,
    set: fn(&mut T, &str) -> Result<(), String>,
) -> Field<T> {
    Field {
        name,
        set: Setter::Text(set),
    }
}

/// The fields of `<camera>` / `camera.*`.
pub const CAMERA: &[Field<Camera>] = &[
    field("eye", |c, v| parse_vec3(v).map(|x| c.eye = x)),
    field("target", |c, v| parse_vec3(v).map(|x| c.target = x)),
    field("up", |c, v| parse_vec3(v).map(|x| c.up = x)),
    field("fov_y", |c, v| parse_f32(v).map(|x| c.fov_y_deg = x)),
    field("near", |c, v| parse_f32(v).map(|x| c.near = x)),
    field("far", |c, v| parse_f32(v).map(|x| c.far = x)),
];

/// The fields of `<settings>` / `settings.*`.
pub const SETTINGS: &[Field<Settings>] = &[
    field("background", |s, v| {
        parse_vec3(v).map(|x| s.background = x.to_array())
    }),
    field("wireframe", |s, v| parse_bool(v).map(|x| s.wireframe = x)),
    field("ambient", |s, v| parse_bool(v).map(|x| s.ambient = x)),
    field("diffuse", |s, v| parse_bool(v).map(|x| s.diffuse = x)),
    field("specular", |s, v| parse_bool(v).map(|x| s.specular = x)),
    field("exposure", |s, v| parse_f32(v).map(|x| s.exposure = x)),
    field("tone_map", |s, v| {
        choice(v, &[("aces", true), ("clamp", false)]).map(|x| s.aces = x)
    }),
    field("fxaa", |s, v| parse_bool(v).map(|x| s.fxaa = x)),
    field("greyscale", |s, v| parse_bool(v).map(|x| s.greyscale = x)),
    field("triangle_budget", |s, v| {
        if v.trim() == "auto" {
            s.triangle_budget = None;
            return Ok(());
        }
        parse_u32(v).map(|x| s.triangle_budget = Some(x))
    }),
    field("anisotropy", |s, v| parse_u32(v).map(|x| s.anisotropy = x)),
    field("map_reads", |s, v| parse_bool(v).map(|x| s.map_reads = x)),
    field("split", |s, v| {
        if v == "none" {
            s.split = None;
            return Ok(());
        }
        choice(v, &Technique::COMPILED.map(|t| (t.name(), t))).map(|x| s.split = Some(x))
    }),
];

/// `(name, value)` pairs for [`choice`], spelt by the type's own `name()`.
macro_rules! named {
    ($($value:expr),+) => {
        [$($value),+].map(|k| (k.name(), k))
    };
}

/// The fields of `<light>` / `lightN.*`.
pub const LIGHT: &[Field<Light>] = &[
    field("kind", |l, v| {
        let kinds = named!(LightKind::Directional, LightKind::Point, LightKind::Spot);
        choice(v, &kinds).map(|x| l.kind = x)
    }),
    field("enabled", |l, v| parse_bool(v).map(|x| l.enabled = x)),
    field("position", |l, v| parse_vec3(v).map(|x| l.position = x)),
    field("direction", |l, v| parse_vec3(v).map(|x| l.direction = x)),
    field("colour", |l, v| parse_vec3(v).map(|x| l.colour = x)),
    field("color", |l, v| parse_vec3(v).map(|x| l.colour = x)),
    field("ambient", |l, v| parse_f32(v).map(|x| l.ambient = x)),
    field("diffuse", |l, v| parse_f32(v).map(|x| l.diffuse = x)),
    field("specular", |l, v| parse_f32(v).map(|x| l.specular = x)),
    field("constant", |l, v| parse_f32(v).map(|x| l.constant = x)),
    field("linear", |l, v| parse_f32(v).map(|x| l.linear = x)),
    field("quadratic", |l, v| parse_f32(v).map(|x| l.quadratic = x)),
    field("inner", |l, v| parse_f32(v).map(|x| l.inner_deg = x)),
    field("outer", |l, v| parse_f32(v).map(|x| l.outer_deg = x)),
];

/// The fields of `<model>` / `modelN.*`, except `material`, which refers to the scene's materials
/// (see [`material_index`]).
pub const MODEL: &[Field<Model>] = &[
    field("shape", |m, v| {
        let shape = choice(v, &Shape::ALL.map(|s| (s.name(), s)))?;
        match m.shape_mut() {
            Some(desc) => desc.shape = shape,
            // An OBJ model becomes the shape.
            None => {
                m.geometry = Geometry::Shape(ShapeDesc {
                    shape,
                    ..ShapeDesc::default()
                })
            }
        }
        Ok(())
    }),
    field("tiling", |m, v| {
        let tiling = parse_f32(v)?;
        shape_of(m, "tiling").map(|s| s.tiling = tiling)
    }),
    field("subdivisions", |m, v| {
        let subdivisions = parse_u32(v)?;
        shape_of(m, "subdivisions").map(|s| s.subdivisions = subdivisions)
    }),
    field("position", |m, v| parse_vec3(v).map(|x| m.position = x)),
    field("rotation", |m, v| parse_vec3(v).map(|x| m.rotation_deg = x)),
    field("scale", |m, v| parse_vec3(v).map(|x| m.scale = x)),
];

/// The model's shape, for a field that only shapes have.
fn shape_of<'a>(m: &'a mut Model, field: &str) -> Result<&'a mut ShapeDesc, String> {
    m.shape_mut()
        .ok_or_else(|| format!("{field} applies to shape models, not to an OBJ model"))
}

/// The material a model's `material` value names: a material's name, or its index in the scene.
pub fn material_index(materials: &[Material], value: &str) -> Result<usize, String> {
    let value = value.trim();
    if let Some(i) = materials.iter().position(|m| m.name == value) {
        return Ok(i);
    }
    match value.parse::<usize>() {
        Ok(i) if i < materials.len() => Ok(i),
        Ok(_) => Err(format!(
            "material index {value} is out of range: the scene has {} materials",
            materials.len()
        )),
        Err(_) => Err(unknown(
            "material",
            value,
            materials.iter().map(|m| m.name.as_str()),
        )),
    }
}

/// Stores `value` (for setters whose value needs no parsing).
fn store<V>(slot: &mut V, value: V) -> Result<(), String> {
    *slot = value;
    Ok(())
}

/// The material's file maps, switching a generated set to files (with no maps yet) first.
fn files_mut(m: &mut Material) -> &mut TextureFiles {
    if let TextureSource::Generated { .. } = m.textures {
        m.textures = TextureSource::Files(TextureFiles::default());
    }
    match &mut m.textures {
        TextureSource::Files(files) => files,
        TextureSource::Generated { .. } => unreachable!("switched to files above"),
    }
}

/// A map's path as written (the XML loader resolves it against the file's folder); the empty
/// string removes the map.
fn map_path(value: &str) -> Option<PathBuf> {
    let value = value.trim();
    (!value.is_empty()).then(|| PathBuf::from(value))
}

/// The fields of `<material>` / `material[N].*`: identity, technique, textures with their
/// conventions ([`MATERIAL_OWN`]), then one per row of the parameter table
/// (`model::material_params::PARAMS`).
pub static MATERIAL: LazyLock<Vec<Field<Material>>> = LazyLock::new(|| {
    let params = PARAMS.iter().map(|row| Field {
        name: row.name,
        set: Setter::Param(row, |m: &mut Material| &mut m.params),
    });
    MATERIAL_OWN.iter().copied().chain(params).collect()
});

/// The fields of a material that are not parameters, and the spellings the table's names also
/// go by (`use_color_map`).
const MATERIAL_OWN: &[Field<Material>] = &[
    field("name", |m, v| store(&mut m.name, v.trim().to_string())),
    field("technique", |m, v| {
        choice(v, &Technique::COMPILED.map(|t| (t.name(), t))).map(|x| m.technique = x)
    }),
    field("textures", |m, v| {
        let name = choice(v, &generated_sets::NAMES.map(|n| (n, n)))?;
        let size = match m.textures {
            TextureSource::Generated { size, .. } => size,
            TextureSource::Files(_) => GENERATED_SIZE,
        };
        let name = name.to_string();
        store(&mut m.textures, TextureSource::Generated { name, size })
    }),
    field("texture_size", |m, v| {
        let v = parse_u32(v)?;
        match &mut m.textures {
            TextureSource::Generated { size, .. } => store(size, v),
            TextureSource::Files(_) => Err("texture_size applies to generated sets only".into()),
        }
    }),
    field("colour", |m, v| {
        store(&mut files_mut(m).colour, map_path(v))
    }),
    field("color", |m, v| store(&mut files_mut(m).colour, map_path(v))),
    field("normal", |m, v| {
        store(&mut files_mut(m).normal, map_path(v))
    }),
    field("height", |m, v| {
        store(&mut files_mut(m).height, map_path(v))
    }),
    field("specular", |m, v| {
        store(&mut files_mut(m).specular, map_path(v))
    }),
    field("ao", |m, v| store(&mut files_mut(m).ao, map_path(v))),
    field("alpha", |m, v| store(&mut files_mut(m).alpha, map_path(v))),
    field("metal_roughness", |m, v| {
        store(&mut files_mut(m).metal_roughness, map_path(v))
    }),
    field("emissive", |m, v| {
        store(&mut files_mut(m).emissive, map_path(v))
    }),
    field("height_kind", |m, v| {
        choice(
            v,
            &named!(
                HeightKind::Height,
                HeightKind::Depth,
                HeightKind::NormalAlpha
            ),
        )
        .map(|x| files_mut(m).height_kind = x)
    }),
    field("normal_y", |m, v| {
        choice(v, &named!(NormalY::Gl, NormalY::Dx)).map(|x| m.normal_y = x)
    }),
    field("base_colour", |m, v| {
        parse_vec3(v).map(|x| m.base_colour = x.to_array())
    }),
    field("base_color", |m, v| {
        parse_vec3(v).map(|x| m.base_colour = x.to_array())
    }),
    field("emissive_colour", |m, v| {
        parse_vec3(v).map(|x| m.emissive_colour = x.to_array())
    }),
    field("emissive_color", |m, v| {
        parse_vec3(v).map(|x| m.emissive_colour = x.to_array())
    }),
    field("use_color_map", |m, v| {
        parse_bool(v).map(|x| m.params.use_colour_map = x)
    }),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distance_counts_single_edits() {
        assert_eq!(edit_distance("height_scale", "height_scale"), 0);
        assert_eq!(edit_distance("heigth_scale", "height_scale"), 1);
        assert_eq!(edit_distance("lihgt", "light"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("eye", "eyes"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("Far", "far"), 0);
    }

    #[test]
    fn nearest_suggests_only_likely_typos() {
        let names = ["height_scale", "height_bias", "shininess"];
        assert_eq!(nearest("heigth_scale", &names), Some("height_scale"));
        assert_eq!(nearest("shinyness", &names), Some("shininess"));
        assert_eq!(nearest("zzz", &names), None);
        let message = unknown("field", "zzz", names.into_iter());
        assert!(
            message.contains("expected one of: height_scale"),
            "{message}"
        );
    }

    #[test]
    fn names_are_unique_per_table() {
        fn unique<T>(fields: &[Field<T>]) {
            let mut names: Vec<_> = fields.iter().map(|f| f.name).collect();
            let count = names.len();
            names.sort();
            names.dedup();
            assert_eq!(names.len(), count, "{names:?}");
        }
        unique(CAMERA);
        unique(SETTINGS);
        unique(LIGHT);
        unique(MODEL);
        unique(&MATERIAL);
    }
}
