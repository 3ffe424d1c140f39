//! `--set KEY=VALUE`: changes one scene attribute by its documented name (docs/scene-format.md), e.g.
//! `material.height_scale=0.08`, `camera.eye=0,1,2`, `light0.kind=spot`, `settings.wireframe=true`.
//! A `material.*` or `model.*` key applies to every material or model; `materialN.*`, `modelN.*`
//! and `lightN.*` to the N-th one.
//!
//! This module only splits the key and picks the objects; the field names and their parsing are the
//! tables in `fields.rs`, shared with the XML attributes, so `--set` accepts exactly what a scene file
//! does. Paths (`material.colour=...`) are relative to the current folder.

use crate::formats::fields::{self, Field};
use crate::model::Scene;

/// One `--set` assignment split into its parts: `material3.max_layers=16` is the object
/// `material3`, named `material` with index 3, field `max_layers`, value `16`.
pub struct Assignment<'a> {
    pub key: &'a str,
    pub object: &'a str,
    pub name: &'a str,
    pub index: Option<usize>,
    pub field: &'a str,
    pub value: &'a str,
}

/// Splits `OBJECT[N].FIELD=VALUE` (the object and field are not checked here; `apply` does).
pub fn parse(assignment: &str) -> Result<Assignment<'_>, String> {
    let (key, value) = assignment
        .split_once('=')
        .ok_or_else(|| format!("--set `{assignment}`: expected KEY=VALUE"))?;
    let (key, value) = (key.trim(), value.trim());
    let (object, field) = key
        .split_once('.')
        .ok_or_else(|| format!("--set {key}: expected OBJECT.FIELD, e.g. material.height_scale"))?;
    let (name, index) = split_index(object);
    Ok(Assignment {
        key,
        object,
        name,
        index,
        field,
        value,
    })
}

/// Applies `key=value` to `scene`. The error names the key and says what was expected.
pub fn apply(scene: &mut Scene, assignment: &str) -> Result<(), String> {
    let a = parse(assignment)?;
    let (key, object, index, field, value) = (a.key, a.object, a.index, a.field, a.value);
    let err = |e: String| format!("--set {key}={value}: {e}");
    match a.name {
        "camera" => fields::set(
            fields::CAMERA,
            "camera field",
            &mut scene.camera,
            field,
            value,
        ),
        "settings" => fields::set(
            fields::SETTINGS,
            "settings field",
            &mut scene.settings,
            field,
            value,
        ),
        "light" => {
            let i = index.ok_or_else(|| err("name the light, e.g. light0".into()))?;
            let count = scene.lights.len();
            let light = scene
                .lights
                .get_mut(i)
                .ok_or_else(|| err(format!("the scene has {count} lights")))?;
            fields::set(fields::LIGHT, "light field", light, field, value)
        }
        "material" => set_each(
            &fields::MATERIAL,
            "material",
            &mut scene.materials,
            index,
            field,
            value,
        ),
        "model" if field == "material" => {
            let material = fields::material_index(&scene.materials, value).map_err(err)?;
            for_each(&mut scene.models, index, "model", |m| {
                m.material = material;
                Ok(())
            })
        }
        "model" => set_each(
            fields::MODEL,
            "model",
            &mut scene.models,
            index,
            field,
            value,
        ),
        _ => Err(format!(
            "unknown object `{object}`; expected camera, settings, lightN, material[N] or model[N]"
        )),
    }
    .map_err(err)
}

/// `material` / `materialN` style: the field of every object, or of the N-th.
fn set_each<T>(
    table: &[Field<T>],
    what: &str,
    objects: &mut [T],
    index: Option<usize>,
    field: &str,
    value: &str,
) -> Result<(), String> {
    let field_kind = format!("{what} field");
    for_each(objects, index, what, |o| {
        fields::set(table, &field_kind, o, field, value)
    })
}

/// Calls `f` on every object, or on the `index`-th only.
fn for_each<T>(
    objects: &mut [T],
    index: Option<usize>,
    what: &str,
    mut f: impl FnMut(&mut T) -> Result<(), String>,
) -> Result<(), String> {
    let count = objects.len();
    match index {
        Some(i) => match objects.get_mut(i) {
            Some(o) => f(o),
            None => Err(format!("the scene has {count} {what}s")),
        },
        None => objects.iter_mut().try_for_each(f),
    }
}

fn split_index(object: &str) -> (&str, Option<usize>) {
    let digits = object.trim_start_matches(|c: char| !c.is_ascii_digit());
    let name = &object[..object.len() - digits.len()];
    (name, digits.parse().ok())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::presets;

    fn scene() -> Scene {
        presets::by_name("default").unwrap()
    }

    #[test]
    fn sets_fields_of_each_object() {
        let mut s = scene();
        for a in [
            "camera.fov_y=45",
            "settings.tone_map=aces",
            "light0.kind=spot",
            "material.height_scale=0.08",
            "material0.normal_y=gl",
            "model.shape=sphere",
            "model0.material=0",
        ] {
            apply(&mut s, a).unwrap_or_else(|e| panic!("{a}: {e}"));
        }
        assert_eq!(s.camera.fov_y_deg, 45.0);
        assert!(s.settings.aces);
        assert_eq!(s.lights[0].kind, crate::model::light::LightKind::Spot);
        assert_eq!(s.materials[0].params.height_scale, 0.08);
        assert_eq!(
            s.models[0].shape().unwrap().shape,
            crate::model::shape::Shape::Sphere
        );
    }

    #[test]
    fn errors_name_the_key_and_suggest() {
        let mut s = scene();
        for (a, needle) in [
            ("material.heigth_scale=1", "did you mean `height_scale`"),
            ("material.height_scale=abc", "material.height_scale"),
            ("light3.kind=spot", "light3"),
            ("light0.kind=laser", "directional, point or spot"),
            ("material4.shininess=3", "the scene has 1 materials"),
            ("model.material=bricsk", "did you mean `bricks`"),
            ("camera.eye=1,2", "camera.eye"),
            ("noequals", "KEY=VALUE"),
            ("thing.x=1", "unknown object `thing`"),
        ] {
            let e = apply(&mut s, a).expect_err(a);
            assert!(e.contains(needle), "{a}: `{e}` lacks `{needle}`");
        }
    }
}
