//! The benchmark's settings: the points of the chart, each a technique with the parameters that
//! differ from its defaults, one default setting per technique, or with `--sweep` each technique's
//! sweep of its layer counts, binary, secant and cone steps, node visits and tessellation factors.

use crate::formats::overrides;
use crate::permutation::Technique;
use std::collections::BTreeMap;

/// One point of the chart: a technique with the parameters that differ from its defaults.
#[derive(Clone, Debug, PartialEq)]
pub struct Setting {
    pub(super) technique: Technique,
    pub(super) values: BTreeMap<String, f64>,
    /// In a sweep, the parameter this point's series varies (`max_layers`, `binary_steps`,
    /// `secant_steps`, `cone_steps`, `maxmip_iterations`, `tess_factor`): the chart joins a series' points in its order.
    pub(super) swept: Option<&'static str>,
}

impl Setting {
    /// The setting's part of its files' stems: the technique and each parameter with its value
    /// (`pom-max_layers32-min_layers8`).
    pub fn stem(&self) -> String {
        let values = self.values.iter().map(|(k, v)| format!("-{k}{v}"));
        format!("{}{}", self.technique.name(), values.collect::<String>())
    }
}

/// Every setting of `techniques` in order (each one's sweep when `sweep`); outside a sweep with
/// the values that `sets` assigns to every material (BenchConfig::sets).
pub(super) fn settings_for(techniques: &[Technique], sweep: bool, sets: &[String]) -> Vec<Setting> {
    let mut settings: Vec<Setting> = techniques
        .iter()
        .flat_map(|t| settings_of(*t, sweep))
        .collect();
    if !sweep {
        for setting in &mut settings {
            setting.yield_to(sets);
        }
    }
    settings
}

impl Setting {
    /// Takes the value of each of its fields that a `material.FIELD=VALUE` assignment sets (the
    /// last one wins, as when they were applied). The assignments were applied to the scene
    /// already, so they parse; `materialN.FIELD` names one material, not the row's.
    fn yield_to(&mut self, sets: &[String]) {
        for a in sets.iter().filter_map(|s| overrides::parse(s).ok()) {
            if a.name != "material" || a.index.is_some() {
                continue;
            }
            if let (Some(v), Ok(x)) = (self.values.get_mut(a.field), a.value.parse::<f64>()) {
                *v = x;
            }
        }
    }
}

/// The settings of `technique`: with `sweep` its sweep's points, else its one default setting.
pub(super) fn settings_of(technique: Technique, sweep: bool) -> Vec<Setting> {
    match technique {
        Technique::SteepParallax | Technique::Pom if sweep => layer_sweep(technique),
        Technique::Relief if sweep => relief_sweep(),
        Technique::Cone if sweep => cone_sweep(),
        Technique::MaxMip if sweep => maxmip_sweep(),
        Technique::Tessellation if sweep => tessellation_sweep(),
        _ => default_setting(technique),
    }
}

/// A point of `technique` with `values`, in the series of the parameter `swept` if it has one.
fn setting(technique: Technique, swept: Option<&'static str>, values: &[(&str, f64)]) -> Setting {
    Setting {
        technique,
        values: values.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
        swept,
    }
}

/// The view rule's layer range with at most `l` layers: at least a quarter of them, and one.
fn layers(l: f64) -> [(&'static str, f64); 2] {
    [("min_layers", (l / 4.0).max(1.0)), ("max_layers", l)]
}

/// The one setting of `technique` outside a sweep: steep parallax and POM at 4 to 32 layers,
/// relief there with 5 binary steps, tessellation at factor 16, the others at their defaults.
fn default_setting(technique: Technique) -> Vec<Setting> {
    let one = |values: &[(&str, f64)]| setting(technique, None, values);
    match technique {
        Technique::SteepParallax | Technique::Pom => vec![one(&layers(32.0))],
        Technique::Relief => {
            let [a, b] = layers(32.0);
            vec![one(&[a, b, ("binary_steps", 5.0)])]
        }
        Technique::Tessellation => vec![one(&[("tess_factor", 16.0)])],
        _ => vec![one(&[])],
    }
}

/// Steep parallax's or POM's sweep: 4 to 256 layers at most, POM's secant steps, then the texel
/// layer rule.
fn layer_sweep(technique: Technique) -> Vec<Setting> {
    let of_layers = |values: &[(&str, f64)]| setting(technique, Some("max_layers"), values);
    let mut s: Vec<_> = [4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0]
        .into_iter()
        .map(|l| of_layers(&layers(l)))
        .collect();
    if technique == Technique::Pom {
        s.extend(secant_sweep());
    }
    s.extend(texel_layer_sweep(technique));
    s
}

/// Relief's sweep: 4 to 256 layers at most with 5 binary steps, 0 to 8 binary steps at 16 layers,
/// then the texel layer rule.
fn relief_sweep() -> Vec<Setting> {
    let technique = Technique::Relief;
    let point =
        |swept: Option<&'static str>, values: &[(&str, f64)]| setting(technique, swept, values);
    let of_layers = |values: &[(&str, f64)]| point(Some("max_layers"), values);
    let mut s: Vec<_> = [4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0]
        .into_iter()
        .map(|l| {
            let [a, b] = layers(l);
            of_layers(&[a, b, ("binary_steps", 5.0)])
        })
        .collect();
    for steps in [0.0, 1.0, 2.0, 4.0, 6.0, 8.0] {
        let [a, b] = layers(16.0);
        s.push(point(
            Some("binary_steps"),
            &[a, b, ("binary_steps", steps)],
        ));
    }
    s.extend(texel_layer_sweep(technique));
    s
}

/// Cone's sweep: the cone steps at the default 5 binary steps, then the binary steps at 8 cone
/// steps; and, as single points, the configurations near a quarter of POM 8-32's error at its time
/// on the five sets of docs/techniques.md ("The new techniques against POM 8-32 at its time"): 10
/// to 28 cone steps with a short binary search, or secant steps, after them; then the floored
/// step (`cone_layer_sweep`).
fn cone_sweep() -> Vec<Setting> {
    let technique = Technique::Cone;
    let point =
        |swept: Option<&'static str>, values: &[(&str, f64)]| setting(technique, swept, values);
    let one = |values: &[(&str, f64)]| point(None, values);
    let mut s: Vec<_> = [2.0, 4.0, 8.0, 16.0, 32.0, 64.0]
        .into_iter()
        .map(|n| point(Some("cone_steps"), &[("cone_steps", n)]))
        .collect();
    for steps in [0.0, 2.0, 8.0] {
        s.push(point(
            Some("binary_steps"),
            &[("cone_steps", 8.0), ("binary_steps", steps)],
        ));
    }
    // (cone steps, binary steps, secant steps); secant steps replace the binary search.
    let singles = [
        (12.0, 8.0, 0.0),
        (16.0, 3.0, 0.0),
        (24.0, 5.0, 0.0),
        (24.0, 8.0, 0.0),
        (28.0, 3.0, 0.0),
        (24.0, 0.0, 2.0),
        (24.0, 0.0, 3.0),
        (12.0, 0.0, 2.0),
        (16.0, 0.0, 2.0),
        (20.0, 0.0, 2.0),
        (16.0, 0.0, 1.0),
        (20.0, 0.0, 1.0),
        (10.0, 8.0, 0.0),
        (12.0, 6.0, 0.0),
        (10.0, 6.0, 0.0),
        (14.0, 6.0, 0.0),
        (20.0, 3.0, 0.0),
        (11.0, 7.0, 0.0),
    ];
    for (cone, binary, secant) in singles {
        s.push(if secant > 0.0 {
            one(&[("cone_steps", cone), ("secant_steps", secant)])
        } else {
            one(&[("cone_steps", cone), ("binary_steps", binary)])
        });
    }
    s.extend(cone_layer_sweep());
    s
}

/// Cone with its step floored at one of `cone_layers` layers (docs/techniques.md, "cone"): the
/// floor as a series at 1 secant step, and single points with 2 secant steps or a binary search,
/// the configurations near a quarter of POM 8-32's error at its time on the five sets. Mostly at 64
/// cone steps, enough for the floor to bind before the cap on the smooth sets; at 24 the cap
/// also stops the slowest pixels of a SIMD group.
fn cone_layer_sweep() -> Vec<Setting> {
    let point = |swept, steps: f64, layers: f64, binary: f64, secant: f64| Setting {
        technique: Technique::Cone,
        values: [
            ("cone_steps", steps),
            ("cone_layers", layers),
            ("binary_steps", binary),
            ("secant_steps", secant),
        ]
        .iter()
        .filter(|(_, v)| *v > 0.0)
        .map(|(k, v)| (k.to_string(), *v))
        .collect(),
        swept,
    };
    let mut s: Vec<_> = [32.0, 48.0, 64.0, 96.0, 128.0, 192.0]
        .into_iter()
        .map(|n| point(Some("cone_layers"), 64.0, n, 0.0, 1.0))
        .collect();
    // (cone steps, cone_layers, binary steps, secant steps)
    let singles = [
        (64.0, 32.0, 0.0, 2.0),
        (64.0, 96.0, 0.0, 2.0),
        (64.0, 192.0, 0.0, 2.0),
        (64.0, 128.0, 3.0, 0.0),
        (64.0, 48.0, 5.0, 0.0),
        (64.0, 96.0, 5.0, 0.0),
        (64.0, 128.0, 5.0, 0.0),
        (24.0, 128.0, 0.0, 1.0),
        (24.0, 96.0, 4.0, 0.0),
        (24.0, 192.0, 4.0, 0.0),
    ];
    for (steps, layers, binary, secant) in singles {
        s.push(point(None, steps, layers, binary, secant));
    }
    s
}

/// Maxmip's sweep of the traversal's iteration cap: how many node visits the exact answer needs;
/// the cell walk (maxmip_levels = 1) at caps of 8 to 64 cells, its own series; the hierarchy cut
/// to its lowest 2 to 6 levels at 24 visits (a walk that cannot climb to nodes larger than the
/// field's features spends no visits descending through them); and single points near the
/// frontier on the five sets.
fn maxmip_sweep() -> Vec<Setting> {
    let technique = Technique::MaxMip;
    let point =
        |swept: Option<&'static str>, values: &[(&str, f64)]| setting(technique, swept, values);
    let one = |values: &[(&str, f64)]| point(None, values);
    let mut s: Vec<_> = [8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 2048.0]
        .into_iter()
        .map(|n| point(Some("maxmip_iterations"), &[("maxmip_iterations", n)]))
        .collect();
    for n in [8.0, 12.0, 16.0, 20.0, 24.0, 32.0, 48.0, 64.0] {
        s.push(point(
            Some("maxmip_cells"),
            &[("maxmip_levels", 1.0), ("maxmip_iterations", n)],
        ));
    }
    for levels in [2.0, 3.0, 4.0, 6.0] {
        s.push(point(
            Some("maxmip_levels"),
            &[("maxmip_levels", levels), ("maxmip_iterations", 24.0)],
        ));
    }
    // Single points near the frontier, as the cone's: (levels, visits), 16 levels being
    // the whole hierarchy and 1 the cell walk.
    let singles = [
        (16.0, 24.0),
        (16.0, 28.0),
        (1.0, 28.0),
        (6.0, 16.0),
        (6.0, 20.0),
        (6.0, 28.0),
        (6.0, 32.0),
        (5.0, 20.0),
        (5.0, 24.0),
        (8.0, 32.0),
        (8.0, 48.0),
        (4.0, 32.0),
    ];
    for (levels, n) in singles {
        s.push(one(&[("maxmip_levels", levels), ("maxmip_iterations", n)]));
    }
    s
}

/// Tessellation's sweep: factors 1 to 64.
fn tessellation_sweep() -> Vec<Setting> {
    [1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0]
        .into_iter()
        .map(|f| {
            setting(
                Technique::Tessellation,
                Some("tess_factor"),
                &[("tess_factor", f)],
            )
        })
        .collect()
}

/// The texel layer rule (`layer_texels`) beside the view rule's layer sweep: 4 to 1/4 texels per
/// layer, between 1 and 1024 layers (relief with its default 5 binary steps).
fn texel_layer_sweep(technique: Technique) -> Vec<Setting> {
    [4.0, 2.0, 1.0, 0.5, 0.25]
        .into_iter()
        .map(|texels| {
            let mut values: BTreeMap<String, f64> = [
                ("layer_texels", texels),
                ("min_layers", 1.0),
                ("max_layers", 1024.0),
            ]
            .iter()
            .map(|(k, v)| (k.to_string(), *v))
            .collect();
            if technique == Technique::Relief {
                values.insert("binary_steps".into(), 5.0);
            }
            Setting {
                technique,
                swept: Some("layer_texels"),
                values,
            }
        })
        .collect()
}

/// POM at 16 layers with 1 to 8 secant steps (0 is its layer sweep's 16-layer point).
fn secant_sweep() -> Vec<Setting> {
    [1.0, 2.0, 4.0, 8.0]
        .into_iter()
        .map(|steps| Setting {
            technique: Technique::Pom,
            swept: Some("secant_steps"),
            values: [
                ("min_layers", 4.0),
                ("max_layers", 16.0),
                ("secant_steps", steps),
            ]
            .iter()
            .map(|(k, v)| (k.to_string(), *v))
            .collect(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::material_params::param;

    #[test]
    fn every_setting_varies_only_rows_the_table_lets_sweeps_vary() {
        for sweep in [false, true] {
            for setting in settings_for(&Technique::COMPILED, sweep, &[]) {
                for key in setting.values.keys() {
                    let row = param(key).unwrap_or_else(|| panic!("{key} is no parameter"));
                    assert!(row.sweep, "{key} is not marked for sweeps");
                }
            }
        }
    }
}
