//! The viewer's parameter panel as data: each widget names its scene attribute by the same key as
//! `--set` and scene files (`material.height_scale`, `light0.linear`, ...), so the panel, the command
//! line and the XML can never disagree. A widget reads its value with `get` and writes it through
//! `formats::overrides::apply`.

use crate::formats::overrides;
use crate::model::light::Light;
use crate::model::material::Material;
use crate::model::material_params::{self, PARAMS};
use crate::model::tuning::Budget;
use crate::model::Scene;

/// How a number is edited.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Slider {
        min: f32,
        max: f32,
    },
    Whole {
        min: u32,
        max: u32,
    },
    Toggle,
    /// One of `names`, the value its index.
    Choice {
        names: &'static [&'static str],
    },
}

/// One widget: a label, its key under the object (`material0.` + key), and how it is edited.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Widget {
    pub label: &'static str,
    pub key: &'static str,
    pub kind: Kind,
}

/// One light widget with how to read its value.
pub struct Param<T> {
    pub widget: Widget,
    pub get: fn(&T) -> f32,
}

const fn slider<T>(
    label: &'static str,
    key: &'static str,
    min: f32,
    max: f32,
    get: fn(&T) -> f32,
) -> Param<T> {
    Param {
        widget: Widget {
            label,
            key,
            kind: Kind::Slider { min, max },
        },
        get,
    }
}

/// The material panel's widget of a row of the parameter table; `None` for rows it does not show.
pub fn material_widget(row: &'static material_params::Param) -> Option<Widget> {
    let kind = match row.widget {
        material_params::Widget::Slider { min, max } => Kind::Slider { min, max },
        material_params::Widget::Whole { min, max } => Kind::Whole { min, max },
        material_params::Widget::Toggle => Kind::Toggle,
        material_params::Widget::Choice => match row.range {
            material_params::Range::Choice(names) => Kind::Choice { names },
            _ => return None,
        },
        material_params::Widget::None => return None,
    };
    Some(Widget {
        label: row.label,
        key: row.name,
        kind,
    })
}

/// The material panel of `m`, in the table's order (the thesis'): each row its technique shows,
/// with its value.
pub fn material_widgets(m: &Material) -> Vec<(Widget, f32)> {
    PARAMS
        .iter()
        .filter(|row| (row.shown)(m.technique))
        .filter_map(|row| Some((material_widget(row)?, (row.get)(&m.params).as_f32())))
        .collect()
}

/// One light's panel with its values.
pub fn light_widgets(l: &Light) -> Vec<(Widget, f32)> {
    LIGHT_PARAMS
        .iter()
        .map(|p| (p.widget, (p.get)(l)))
        .collect()
}

/// The numbers of one light's panel (vectors and the type are edited separately).
pub const LIGHT_PARAMS: &[Param<Light>] = &[
    slider("ambient", "ambient", 0.0, 1.0, |l| l.ambient),
    slider("diffuse", "diffuse", 0.0, 2.0, |l| l.diffuse),
    slider("specular", "specular", 0.0, 2.0, |l| l.specular),
    slider("constant", "constant", 0.0, 2.0, |l| l.constant),
    slider("linear", "linear", 0.0, 1.0, |l| l.linear),
    slider("quadratic", "quadratic", 0.0, 1.0, |l| l.quadratic),
    slider("inner cut-off", "inner", 0.0, 90.0, |l| l.inner_deg),
    slider("outer cut-off", "outer", 0.0, 90.0, |l| l.outer_deg),
];

/// The text `--set` takes for `value` of a widget of `kind`.
pub fn value_text(kind: Kind, value: f32) -> String {
    match kind {
        Kind::Toggle => (value != 0.0).to_string(),
        Kind::Whole { .. } => (value.round().max(0.0) as u32).to_string(),
        Kind::Slider { .. } => format!("{value}"),
        Kind::Choice { names } => {
            let index = (value.round().max(0.0) as usize).min(names.len().saturating_sub(1));
            names.get(index).copied().unwrap_or_default().to_string()
        }
    }
}

/// Writes `value` into `object.key` (e.g. `material0`, `light2`) of `scene`.
pub fn apply(scene: &mut Scene, object: &str, widget: &Widget, value: f32) -> Result<(), String> {
    overrides::apply(
        scene,
        &format!("{object}.{}={}", widget.key, value_text(widget.kind, value)),
    )
}

/// Gives every `auto` material the bands its budget (`error_budget`, `budget_over_percent`)
/// chooses from its stored tuning: a budget edit changes the picture without a measurement. The
/// one step every panel edit and scripted `--at` assignment takes before the renderer sees it.
pub fn rechoose_auto(scene: &mut Scene) {
    for m in &mut scene.materials {
        if let Some(a) = &m.auto {
            m.auto = Some(a.rechoose(&Budget::of(&m.params)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::presets;
    use crate::permutation::Technique;

    /// A value inside the widget's range that differs from the current one.
    fn other_value(kind: Kind, current: f32) -> f32 {
        match kind {
            Kind::Toggle => 1.0 - current.min(1.0),
            Kind::Choice { names } => ((current as usize + 1) % names.len()) as f32,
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

    /// The value of the widget `key` on `m`'s panel.
    fn value_of(m: &Material, key: &str) -> f32 {
        let row = material_params::param(key).unwrap();
        (row.get)(&m.params).as_f32()
    }

    #[test]
    fn every_material_widget_writes_the_field_it_reads() {
        let widgets: Vec<Widget> = PARAMS.iter().filter_map(material_widget).collect();
        assert!(widgets.len() > 30, "the panel shows the table");
        for widget in &widgets {
            let mut scene = presets::by_name("pom").unwrap();
            let before = value_of(&scene.materials[0], widget.key);
            let mut value = other_value(widget.kind, before);
            // Keep min <= max while moving one of them.
            if widget.key == "min_layers" {
                value = value.min(scene.materials[0].params.max_layers);
            }
            apply(&mut scene, "material0", widget, value)
                .unwrap_or_else(|e| panic!("{}: {e}", widget.key));
            let after = value_of(&scene.materials[0], widget.key);
            assert!(
                (after - value).abs() < 1e-4,
                "{}: wrote {value}, read {after}",
                widget.key
            );
            // And nothing else changed: reading every other widget gives its old value.
            let fresh = presets::by_name("pom").unwrap();
            for other in widgets.iter().filter(|w| w.key != widget.key) {
                assert_eq!(
                    value_of(&scene.materials[0], other.key),
                    value_of(&fresh.materials[0], other.key),
                    "{} moved {}",
                    widget.key,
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
            let value = other_value(param.widget.kind, before);
            apply(&mut scene, "light0", &param.widget, value)
                .unwrap_or_else(|e| panic!("{}: {e}", param.widget.key));
            assert!(
                ((param.get)(&scene.lights[0]) - value).abs() < 1e-4,
                "{}",
                param.widget.key
            );
        }
    }

    #[test]
    fn shown_widgets_follow_the_technique() {
        let shown = |t: Technique| -> Vec<&str> {
            let m = Material::generated("m", t, "pyramids");
            material_widgets(&m).iter().map(|(w, _)| w.key).collect()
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
        assert!(shown(Technique::PackedMaxMip).contains(&"maxmip_iterations"));
        assert!(!shown(Technique::PackedMaxMip).contains(&"maxmip_levels"));
        assert!(!shown(Technique::PackedMaxMip).contains(&"self_shadow"));
        assert!(shown(Technique::Cone).contains(&"cone_steps"));
        assert!(shown(Technique::Cone).contains(&"cone_layers"));
        assert!(shown(Technique::Cone).contains(&"binary_steps"));
        assert!(shown(Technique::Cone).contains(&"secant_steps"));
        assert!(!shown(Technique::Cone).contains(&"self_shadow"));
        assert!(!shown(Technique::Relief).contains(&"cone_steps"));
    }
}
