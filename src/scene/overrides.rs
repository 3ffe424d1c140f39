//! `--set KEY=VALUE`: changes one scene attribute by its documented name (docs/cli.md), e.g.
//! `material.height_scale=0.08`, `camera.eye=0,1,2`, `light0.kind=spot`, `settings.wireframe=true`.
//! A `material.*` or `model.*` key applies to every material or model; `materialN.*`, `modelN.*`
//! and `lightN.*` to the N-th one.

use super::light::LightKind;
use super::material::{MaterialParams, NormalY, TextureSource};
use super::shapes::Shape;
use super::Scene;
use crate::permutation::Technique;
use glam::Vec3;

/// Applies `key=value` to `scene`. The error names the key and says what was expected.
pub fn apply(scene: &mut Scene, assignment: &str) -> Result<(), String> {
    let (key, value) = assignment
        .split_once('=')
        .ok_or_else(|| format!("--set `{assignment}`: expected KEY=VALUE"))?;
    let (key, value) = (key.trim(), value.trim());
    let (object, field) = key
        .split_once('.')
        .ok_or_else(|| format!("--set {key}: expected OBJECT.FIELD, e.g. material.height_scale"))?;
    let err = |e: String| format!("--set {key}={value}: {e}");
    let (name, index) = split_index(object);
    match name {
        "camera" => set_camera(scene, field, value).map_err(err),
        "settings" => set_settings(scene, field, value).map_err(err),
        "light" => {
            let i = index.ok_or_else(|| err("name the light, e.g. light0".into()))?;
            let count = scene.lights.len();
            let light = scene
                .lights
                .get_mut(i)
                .ok_or_else(|| err(format!("the scene has {count} lights")))?;
            set_light(light, field, value).map_err(err)
        }
        "material" => {
            let count = scene.materials.len();
            let targets: Vec<usize> = match index {
                Some(i) if i < count => vec![i],
                Some(_) => return Err(err(format!("the scene has {count} materials"))),
                None => (0..count).collect(),
            };
            for i in targets {
                set_material(&mut scene.materials[i], field, value).map_err(err)?;
            }
            Ok(())
        }
        "model" => {
            let count = scene.models.len();
            let targets: Vec<usize> = match index {
                Some(i) if i < count => vec![i],
                Some(_) => return Err(err(format!("the scene has {count} models"))),
                None => (0..count).collect(),
            };
            for i in targets {
                set_model(scene, i, field, value).map_err(err)?;
            }
            Ok(())
        }
        _ => Err(err(format!(
            "unknown object `{object}`; expected camera, settings, lightN, material[N] or model[N]"
        ))),
    }
}

fn split_index(object: &str) -> (&str, Option<usize>) {
    let digits = object.trim_start_matches(|c: char| !c.is_ascii_digit());
    let name = &object[..object.len() - digits.len()];
    (name, digits.parse().ok())
}

pub fn parse_f32(value: &str) -> Result<f32, String> {
    value
        .parse::<f32>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| format!("`{value}` is not a finite number"))
}

pub fn parse_bool(value: &str) -> Result<bool, String> {
    match value {
        "true" | "1" | "on" | "yes" => Ok(true),
        "false" | "0" | "off" | "no" => Ok(false),
        _ => Err(format!("`{value}` is not true or false")),
    }
}

pub fn parse_vec3(value: &str) -> Result<Vec3, String> {
    let parts: Vec<_> = value.split(',').map(|p| parse_f32(p.trim())).collect();
    match parts.as_slice() {
        [Ok(x), Ok(y), Ok(z)] => Ok(Vec3::new(*x, *y, *z)),
        _ => Err(format!("`{value}` is not three numbers X,Y,Z")),
    }
}

fn set_camera(scene: &mut Scene, field: &str, value: &str) -> Result<(), String> {
    let c = &mut scene.camera;
    match field {
        "eye" => c.eye = parse_vec3(value)?,
        "target" => c.target = parse_vec3(value)?,
        "up" => c.up = parse_vec3(value)?,
        "fov_y" => c.fov_y_deg = parse_f32(value)?,
        "near" => c.near = parse_f32(value)?,
        "far" => c.far = parse_f32(value)?,
        _ => return Err("camera fields: eye, target, up, fov_y, near, far".into()),
    }
    Ok(())
}

fn set_settings(scene: &mut Scene, field: &str, value: &str) -> Result<(), String> {
    let s = &mut scene.settings;
    match field {
        "background" => s.background = parse_vec3(value)?.to_array(),
        "wireframe" => s.wireframe = parse_bool(value)?,
        "ambient" => s.ambient = parse_bool(value)?,
        "diffuse" => s.diffuse = parse_bool(value)?,
        "specular" => s.specular = parse_bool(value)?,
        "exposure" => s.exposure = parse_f32(value)?,
        "tone_map" => {
            s.aces = match value {
                "aces" => true,
                "clamp" => false,
                _ => return Err("tone_map is aces or clamp".into()),
            }
        }
        _ => {
            return Err(
                "settings fields: background, wireframe, ambient, diffuse, specular, exposure, tone_map"
                    .into(),
            )
        }
    }
    Ok(())
}

fn set_light(l: &mut super::light::Light, field: &str, value: &str) -> Result<(), String> {
    match field {
        "kind" => {
            l.kind = LightKind::from_name(value)
                .ok_or("kind is directional, point or spot")?
        }
        "enabled" => l.enabled = parse_bool(value)?,
        "position" => l.position = parse_vec3(value)?,
        "direction" => l.direction = parse_vec3(value)?,
        "colour" | "color" => l.colour = parse_vec3(value)?,
        "ambient" => l.ambient = parse_f32(value)?,
        "diffuse" => l.diffuse = parse_f32(value)?,
        "specular" => l.specular = parse_f32(value)?,
        "constant" => l.constant = parse_f32(value)?,
        "linear" => l.linear = parse_f32(value)?,
        "quadratic" => l.quadratic = parse_f32(value)?,
        "inner" => l.inner_deg = parse_f32(value)?,
        "outer" => l.outer_deg = parse_f32(value)?,
        _ => return Err("light fields: kind, enabled, position, direction, colour, ambient, diffuse, specular, constant, linear, quadratic, inner, outer".into()),
    }
    Ok(())
}

fn set_material(m: &mut super::material::Material, field: &str, value: &str) -> Result<(), String> {
    let p: &mut MaterialParams = &mut m.params;
    match field {
        "technique" => {
            m.technique = Technique::from_name(value).ok_or_else(|| {
                format!(
                    "unknown technique; `tmtechs list techniques` lists: {}",
                    Technique::COMPILED.map(|t| t.name()).join(", ")
                )
            })?
        }
        "textures" => {
            let size = match &m.textures {
                TextureSource::Generated { size, .. } => *size,
            };
            if !super::texgen::NAMES.contains(&value) {
                return Err(format!(
                    "unknown texture set; generated sets: {}",
                    super::texgen::NAMES.join(", ")
                ));
            }
            m.textures = TextureSource::Generated {
                name: value.into(),
                size,
            };
        }
        "texture_size" => {
            let v: u32 = value
                .parse()
                .ok()
                .filter(|v| (1..=8192).contains(v))
                .ok_or("texture_size is an integer in [1, 8192]")?;
            match &mut m.textures {
                TextureSource::Generated { size, .. } => *size = v,
            }
        }
        "normal_y" => {
            m.normal_y = match value {
                "dx" => NormalY::Dx,
                "gl" => NormalY::Gl,
                _ => return Err("normal_y is gl or dx".into()),
            }
        }
        "base_colour" | "base_color" => m.base_colour = parse_vec3(value)?.to_array(),
        "height_scale" => p.height_scale = parse_f32(value)?,
        "height_bias" => p.height_bias = parse_f32(value)?,
        "effect_clamp" => p.effect_clamp = parse_f32(value)?,
        "offset_limiting" => p.offset_limiting = parse_bool(value)?,
        "min_layers" => p.min_layers = parse_f32(value)?,
        "max_layers" => p.max_layers = parse_f32(value)?,
        "binary_steps" => {
            p.binary_steps = value
                .parse()
                .map_err(|_| format!("`{value}` is not a whole number"))?
        }
        "self_shadow" => p.self_shadow = parse_bool(value)?,
        "shadow_strength" => p.shadow_strength = parse_f32(value)?,
        "show_shadow_only" => p.show_shadow_only = parse_bool(value)?,
        "edge_discard" => p.edge_discard = parse_bool(value)?,
        "tess_factor" => p.tess_factor = parse_f32(value)?,
        "tess_dist_min" => p.tess_dist_min = parse_f32(value)?,
        "tess_dist_max" => p.tess_dist_max = parse_f32(value)?,
        "displacement_offset" => p.displacement_offset = parse_f32(value)?,
        "shininess" => p.shininess = parse_f32(value)?,
        "ao_strength" => p.ao_strength = parse_f32(value)?,
        "use_colour_map" | "use_color_map" => p.use_colour_map = parse_bool(value)?,
        "use_specular_map" => p.use_specular_map = parse_bool(value)?,
        "use_ao_map" => p.use_ao_map = parse_bool(value)?,
        _ => return Err(format!("unknown material field `{field}`; see docs/cli.md")),
    }
    Ok(())
}

fn set_model(scene: &mut Scene, i: usize, field: &str, value: &str) -> Result<(), String> {
    let m = &mut scene.models[i];
    match field {
        "shape" => {
            m.shape.shape = Shape::from_name(value).ok_or_else(|| {
                format!(
                    "unknown shape; shapes: {}",
                    Shape::ALL.map(|s| s.name()).join(", ")
                )
            })?
        }
        "tiling" => m.shape.tiling = parse_f32(value)?,
        "subdivisions" => {
            m.shape.subdivisions = value
                .parse()
                .map_err(|_| format!("`{value}` is not a whole number"))?
        }
        "position" => m.position = parse_vec3(value)?,
        "rotation" => m.rotation_deg = parse_vec3(value)?,
        "scale" => m.scale = parse_vec3(value)?,
        "material" => {
            m.material = value
                .parse()
                .map_err(|_| format!("`{value}` is not a material index"))?
        }
        _ => {
            return Err(
                "model fields: shape, tiling, subdivisions, position, rotation, scale, material"
                    .into(),
            )
        }
    }
    Ok(())
}
