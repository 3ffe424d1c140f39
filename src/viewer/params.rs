//! The viewer's parameter panel as data: each widget names its scene attribute by the same key as
//! `--set` and scene files (`material.height_scale`, `light0.linear`, ...), so the panel, the command
//! line and the XML can never disagree. A widget reads its value with `get` and writes it through
//! `formats::overrides::apply`.

use crate::formats::overrides;
use crate::model::light::Light;
use crate::model::material::{Material, MAX_MAXMIP_ITERATIONS, MAX_MAXMIP_LEVELS};
use crate::model::Scene;
use crate::permutation::Technique;

/// How a number is edited.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Slider { min: f32, max: f32 },
    Whole { min: u32, max: u32 },
    Toggle,
}

/// One widget: a label, its key under the object (`material0.` + key), and how to read it.
pub struct Param<T> {
    pub label: &'static str,
    pub key: &'static str,
    pub kind: Kind,
    pub get: fn(&T) -> f32,
    /// Shown only for materials whose technique this returns true for.
    pub shown: fn(Technique) -> bool,
}

fn always(_: Technique) -> bool {
    true
}
fn parallax_family(t: Technique) -> bool {
    t.is_parallax_family()
}
fn reads_height(t: Technique) -> bool {
    t.reads_height()
}
fn only_parallax(t: Technique) -> bool {
    t == Technique::Parallax
}
fn layered(t: Technique) -> bool {
    t.is_layered_search()
}
fn shadowed(t: Technique) -> bool {
    t.supports_self_shadow()
}
fn binary_refined(t: Technique) -> bool {
    matches!(t, Technique::Relief | Technique::Cone)
}
fn only_cone(t: Technique) -> bool {
    t == Technique::Cone
}
fn only_maxmip(t: Technique) -> bool {
    t == Technique::MaxMip
}
fn secant_refined(t: Technique) -> bool {
    matches!(t, Technique::Pom | Technique::Cone)
}
fn geometric(t: Technique) -> bool {
    matches!(t, Technique::Displacement | Technique::Tessellation)
}
fn only_tessellation(t: Technique) -> bool {
    t == Technique::Tessellation
}

const fn param<T>(
    label: &'static str,
    key: &'static str,
    kind: Kind,
    get: fn(&T) -> f32,
    shown: fn(Technique) -> bool,
) -> Param<T> {
    Param {
        label,
        key,
        kind,
        get,
        shown,
    }
}

const fn slider<T>(
    label: &'static str,
    key: &'static str,
    min: f32,
    max: f32,
    get: fn(&T) -> f32,
    shown: fn(Technique) -> bool,
) -> Param<T> {
    param(label, key, Kind::Slider { min, max }, get, shown)
}

/// A whole number from 0 to `max`.
const fn whole<T>(
    label: &'static str,
    key: &'static str,
    max: u32,
    get: fn(&T) -> f32,
    shown: fn(Technique) -> bool,
) -> Param<T> {
    param(label, key, Kind::Whole { min: 0, max }, get, shown)
}

const fn toggle<T>(
    label: &'static str,
    key: &'static str,
    get: fn(&T) -> f32,
    shown: fn(Technique) -> bool,
) -> Param<T> {
    param(label, key, Kind::Toggle, get, shown)
}

fn b(v: bool) -> f32 {
    if v {
        1.0
    } else {
        0.0
    }
}

/// The material panel, in the thesis' order.
pub const MATERIAL_PARAMS: &[Param<Material>] = &[
    slider(
        "shininess",
        "shininess",
        0.0,
        256.0,
        |m| m.params.shininess,
        always,
    ),
    toggle(
        "colour map",
        "use_colour_map",
        |m| b(m.params.use_colour_map),
        always,
    ),
    toggle(
        "specular map",
        "use_specular_map",
        |m| b(m.params.use_specular_map),
        always,
    ),
    toggle("AO map", "use_ao_map", |m| b(m.params.use_ao_map), always),
    toggle(
        "alpha test",
        "alpha_test",
        |m| b(m.params.alpha_test),
        |t| t.supports_alpha_test(),
    ),
    toggle(
        "double-sided",
        "double_sided",
        |m| b(m.params.double_sided),
        always,
    ),
    slider(
        "AO strength",
        "ao_strength",
        0.0,
        1.0,
        |m| m.params.ao_strength,
        always,
    ),
    slider(
        "normal scale",
        "normal_scale",
        0.0,
        4.0,
        |m| m.params.normal_scale,
        |t| t.reads_normal_map(),
    ),
    slider(
        "height scale",
        "height_scale",
        0.0,
        0.3,
        |m| m.params.height_scale,
        reads_height,
    ),
    slider(
        "height bias",
        "height_bias",
        -0.1,
        0.1,
        |m| m.params.height_bias,
        only_parallax,
    ),
    slider(
        "effect clamp",
        "effect_clamp",
        0.0,
        1.0,
        |m| m.params.effect_clamp,
        only_parallax,
    ),
    toggle(
        "offset limiting",
        "offset_limiting",
        |m| b(m.params.offset_limiting),
        only_parallax,
    ),
    slider(
        "min layers",
        "min_layers",
        1.0,
        256.0,
        |m| m.params.min_layers,
        layered,
    ),
    slider(
        "max layers",
        "max_layers",
        1.0,
        256.0,
        |m| m.params.max_layers,
        layered,
    ),
    slider(
        "texels per layer (0 = by view angle)",
        "layer_texels",
        0.0,
        8.0,
        |m| m.params.layer_texels,
        layered,
    ),
    toggle(
        "silhouette (curved meshes)",
        "silhouette",
        |m| b(m.params.silhouette),
        layered,
    ),
    toggle(
        "mip-aware sampling (one LOD per pixel)",
        "mip_lod",
        |m| b(m.params.mip_lod),
        |t| t.supports_lod_fade(),
    ),
    slider(
        "fade start (distance)",
        "fade_start",
        0.0,
        50.0,
        |m| m.params.fade_start,
        |t| t.supports_lod_fade(),
    ),
    slider(
        "fade end (0 = no fade)",
        "fade_end",
        0.0,
        50.0,
        |m| m.params.fade_end,
        |t| t.supports_lod_fade(),
    ),
    whole(
        "binary steps",
        "binary_steps",
        16,
        |m| m.params.binary_steps as f32,
        binary_refined,
    ),
    whole(
        "cone steps",
        "cone_steps",
        64,
        |m| m.params.cone_steps as f32,
        only_cone,
    ),
    whole(
        "cone layers",
        "cone_layers",
        256,
        |m| m.params.cone_layers as f32,
        only_cone,
    ),
    param(
        "maxmip iterations",
        "maxmip_iterations",
        Kind::Whole {
            min: 1,
            max: MAX_MAXMIP_ITERATIONS,
        },
        |m| m.params.maxmip_iterations as f32,
        only_maxmip,
    ),
    param(
        "maxmip levels",
        "maxmip_levels",
        Kind::Whole {
            min: 1,
            max: MAX_MAXMIP_LEVELS,
        },
        |m| m.params.maxmip_levels as f32,
        only_maxmip,
    ),
    whole(
        "secant steps",
        "secant_steps",
        16,
        |m| m.params.secant_steps as f32,
        secant_refined,
    ),
    toggle(
        "edge discard",
        "edge_discard",
        |m| b(m.params.edge_discard),
        parallax_family,
    ),
    toggle(
        "depth offset (writes the hit's depth)",
        "depth_offset",
        |m| b(m.params.depth_offset),
        |t| t.supports_depth_offset(),
    ),
    toggle(
        "self-shadow",
        "self_shadow",
        |m| b(m.params.self_shadow),
        shadowed,
    ),
    slider(
        "shadow strength",
        "shadow_strength",
        0.0,
        1.0,
        |m| m.params.shadow_strength,
        shadowed,
    ),
    toggle(
        "shadow only",
        "show_shadow_only",
        |m| b(m.params.show_shadow_only),
        shadowed,
    ),
    toggle(
        "soft shadow (else hard and exact)",
        "soft_shadow",
        |m| b(m.params.soft_shadow),
        only_maxmip,
    ),
    toggle(
        "cost view (reads: blue 0 .. red 128+)",
        "show_cost",
        |m| b(m.params.show_cost),
        reads_height,
    ),
    slider(
        "tess. factor",
        "tess_factor",
        1.0,
        64.0,
        |m| m.params.tess_factor,
        only_tessellation,
    ),
    slider(
        "tess. edge px",
        "tess_edge_px",
        1.0,
        64.0,
        |m| m.params.tess_edge_px,
        only_tessellation,
    ),
    slider(
        "tess. dist. min",
        "tess_dist_min",
        0.0,
        20.0,
        |m| m.params.tess_dist_min,
        only_tessellation,
    ),
    slider(
        "tess. dist. max",
        "tess_dist_max",
        0.0,
        50.0,
        |m| m.params.tess_dist_max,
        only_tessellation,
    ),
    slider(
        "position modifier",
        "displacement_offset",
        -0.2,
        0.2,
        |m| m.params.displacement_offset,
        geometric,
    ),
];

/// The numbers of one light's panel (vectors and the type are edited separately).
pub const LIGHT_PARAMS: &[Param<Light>] = &[
    slider("ambient", "ambient", 0.0, 1.0, |l| l.ambient, always),
    slider("diffuse", "diffuse", 0.0, 2.0, |l| l.diffuse, always),
    slider("specular", "specular", 0.0, 2.0, |l| l.specular, always),
    slider("constant", "constant", 0.0, 2.0, |l| l.constant, always),
    slider("linear", "linear", 0.0, 1.0, |l| l.linear, always),
    slider("quadratic", "quadratic", 0.0, 1.0, |l| l.quadratic, always),
    slider("inner cut-off", "inner", 0.0, 90.0, |l| l.inner_deg, always),
    slider("outer cut-off", "outer", 0.0, 90.0, |l| l.outer_deg, always),
];

/// The text `--set` takes for `value` of a widget of `kind`.
pub fn value_text(kind: Kind, value: f32) -> String {
    match kind {
        Kind::Toggle => (value != 0.0).to_string(),
        Kind::Whole { .. } => (value.round().max(0.0) as u32).to_string(),
        Kind::Slider { .. } => format!("{value}"),
    }
}

/// Writes `value` into `object.key` (e.g. `material0`, `light2`) of `scene`.
pub fn apply<T>(
    scene: &mut Scene,
    object: &str,
    param: &Param<T>,
    value: f32,
) -> Result<(), String> {
    overrides::apply(
        scene,
        &format!("{object}.{}={}", param.key, value_text(param.kind, value)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::presets;

    /// A value inside the widget's range that differs from the current one.
    fn other_value(kind: Kind, current: f32) -> f32 {
        match kind {
            Kind::Toggle => 1.0 - current.min(1.0),
            Kind::Whole { min, max } => {
                if current as u32 == max {
                    min as f32
                } else {
                    max as f32
                }
            }
            Kind::Slider { min, max } => {
                let v = min + 0.37 * (max - min);
                if (v - current).abs() < 1e-6 {
                    min + 0.61 * (max - min)
                } else {
                    v
                }
            }
        }
    }

    #[test]
    fn every_material_widget_writes_the_field_it_reads() {
        for param in MATERIAL_PARAMS {
            let mut scene = presets::by_name("pom").unwrap();
            let before = (param.get)(&scene.materials[0]);
            let mut value = other_value(param.kind, before);
            // Keep min <= max while moving one of them.
            if param.key == "min_layers" {
                value = value.min(scene.materials[0].params.max_layers);
            }
            apply(&mut scene, "material0", param, value)
                .unwrap_or_else(|e| panic!("{}: {e}", param.key));
            let after = (param.get)(&scene.materials[0]);
            assert!(
                (after - value).abs() < 1e-4,
                "{}: wrote {value}, read {after}",
                param.key
            );
            // And nothing else changed: reading every other widget gives its old value.
            let fresh = presets::by_name("pom").unwrap();
            for other in MATERIAL_PARAMS.iter().filter(|p| p.key != param.key) {
                assert_eq!(
                    (other.get)(&scene.materials[0]),
                    (other.get)(&fresh.materials[0]),
                    "{} moved {}",
                    param.key,
                    other.key
                );
            }
        }
    }

    #[test]
    fn every_light_widget_writes_the_field_it_reads() {
        for param in LIGHT_PARAMS {
            let mut scene = presets::by_name("default").unwrap();
            let before = (param.get)(&scene.lights[0]);
            let value = other_value(param.kind, before);
            apply(&mut scene, "light0", param, value)
                .unwrap_or_else(|e| panic!("{}: {e}", param.key));
            assert!(
                ((param.get)(&scene.lights[0]) - value).abs() < 1e-4,
                "{}",
                param.key
            );
        }
    }

    #[test]
    fn shown_widgets_follow_the_technique() {
        let shown = |t: Technique| -> Vec<&str> {
            MATERIAL_PARAMS
                .iter()
                .filter(|p| (p.shown)(t))
                .map(|p| p.key)
                .collect()
        };
        assert!(!shown(Technique::Normal).contains(&"height_scale"));
        assert!(shown(Technique::Pom).contains(&"self_shadow"));
        assert!(shown(Technique::Relief).contains(&"binary_steps"));
        assert!(!shown(Technique::Pom).contains(&"binary_steps"));
        assert!(shown(Technique::Pom).contains(&"secant_steps"));
        assert!(shown(Technique::Tessellation).contains(&"tess_factor"));
        assert!(shown(Technique::MaxMip).contains(&"height_scale"));
        assert!(shown(Technique::MaxMip).contains(&"edge_discard"));
        assert!(!shown(Technique::MaxMip).contains(&"max_layers"));
        assert!(shown(Technique::MaxMip).contains(&"self_shadow"));
        assert!(shown(Technique::Cone).contains(&"cone_steps"));
        assert!(shown(Technique::Cone).contains(&"cone_layers"));
        assert!(shown(Technique::Cone).contains(&"binary_steps"));
        assert!(shown(Technique::Cone).contains(&"secant_steps"));
        assert!(!shown(Technique::Cone).contains(&"self_shadow"));
        assert!(!shown(Technique::Relief).contains(&"cone_steps"));
    }
}
