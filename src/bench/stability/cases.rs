//! The stability suite's cases as data: what each draws (a technique, a view, `--set`
//! assignments or a scene file of its own) and the limitation it is known to meet, if any. The full
//! suite runs every technique at every view on every height field, then varies one factor at a
//! time around a base case (POM on the bricks at 60 degrees), then draws the OBJ inputs and the
//! sphere; the quick suite keeps a representative subset.

use super::inputs;
use crate::formats::shared_data;
use crate::model::generated_sets;
use crate::permutation::Technique;
use serde::Serialize;
use std::path::Path;

/// Views of the full suite, degrees from the normal.
pub const VIEWS_DEG: [f64; 6] = [0.0, 60.0, 85.0, 88.0, 89.0, 89.9];

/// One case: what is drawn.
#[derive(Clone, Debug, Serialize)]
pub struct Case {
    pub name: String,
    pub technique: &'static str,
    pub view_deg: f64,
    /// `--set` assignments on the benchmark's scene (or on `scene`'s).
    pub set: Vec<String>,
    /// A scene file drawn instead of the benchmark's plane (the OBJ inputs of
    /// `stability_inputs`), from its own camera: the view and the plane's base assignments do not
    /// apply, nor does the oracle.
    pub scene: Option<String>,
    /// Every pixel made NaN by the renderer (`Renderer::inject_nan`): a case built to fail, for the
    /// test that the verdicts can. No case of the suite sets it.
    #[serde(skip)]
    pub inject_nan: bool,
    /// What the product cannot do in this case, if the suite knows it: the rule the case breaks
    /// for that reason and the reason. Breaking that rule makes it a known limitation, not a
    /// failure; breaking another, or passing, is reported as usual.
    pub limitation: Option<Limitation>,
}

/// A case's known limitation ([`Case::limitation`]).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Limitation {
    pub rule: &'static str,
    pub why: &'static str,
}

/// The cases the parallax family cannot draw, by label: it draws the relief on its polygon, and
/// drawing it from inside its volume would need the volume's box as a proxy and searches that
/// start at the eye (docs/stability.md).
pub(super) const LIMITATIONS: [(&str, Limitation); 2] = [
    (
        "eye on the polygon",
        Limitation {
            rule: "empty picture",
            why: "seen edge-on the polygon covers no pixel, and the relief is drawn on it",
        },
    ),
    (
        "eye in the relief",
        Limitation {
            rule: "empty picture",
            why: "seen from below the polygon is culled, and the relief is drawn on it",
        },
    ),
];

/// A case of `technique` at `view_deg` with the assignments `set`, after those that give the
/// geometry techniques their grid.
fn case(name: String, technique: Technique, view_deg: f64, set: &[String]) -> Case {
    let mut set = set.to_vec();
    match technique {
        Technique::Displacement => set.insert(0, "model.shape=grid".into()),
        Technique::Tessellation => {
            set.splice(
                0..0,
                ["model.shape=grid".into(), "model.subdivisions=8".into()],
            );
        }
        _ => {}
    }
    Case {
        name,
        technique: technique.name(),
        view_deg,
        set,
        scene: None,
        inject_nan: false,
        limitation: None,
    }
}

/// The height fields of the full product beyond the generated sets: a 1x1 map, the 16-bit ramp
/// and a real set whose side is no power of two (490), as (label, assignments).
fn extra_fields() -> Vec<(&'static str, Vec<String>)> {
    let inputs = inputs::dir();
    let cheese = shared_data::assets_dir().join("godot-cheese");
    let file = |dir: &Path, name: &str| dir.join(name).display().to_string();
    vec![
        (
            "1x1 map",
            vec![
                "material.textures=bricks".into(),
                "material.texture_size=1".into(),
            ],
        ),
        (
            "16-bit ramp",
            vec![format!("material.height={}", file(&inputs, inputs::RAMP16))],
        ),
        (
            "490x490 real set",
            vec![
                format!(
                    "material.colour={}",
                    file(&cheese, "texture_cheese_albedo.png")
                ),
                format!(
                    "material.normal={}",
                    file(&cheese, "texture_cheese_normal.png")
                ),
                "material.normal_y=gl".into(),
                format!(
                    "material.height={}",
                    file(&cheese, "texture_cheese_depth.png")
                ),
                "material.height_kind=depth".into(),
            ],
        ),
    ]
}

/// The OBJ cases: each input model drawn by the techniques that read its tangent frames or
/// normals in different ways.
fn obj_cases(techniques: &[Technique]) -> Vec<Case> {
    scene_cases(&inputs::OBJ_SCENES, techniques)
}

/// Every technique of `techniques` on each scene file of `scenes` (name, what it shows), all of
/// `stability_inputs`.
fn scene_cases(scenes: &[(&str, &str)], techniques: &[Technique]) -> Vec<Case> {
    let mut all = Vec::new();
    for &(file, what) in scenes {
        for &t in techniques {
            let mut c = case(format!("{} {what}", t.name()), t, 0.0, &[]);
            c.set.clear();
            c.scene = Some(inputs::dir().join(file).display().to_string());
            all.push(c);
        }
    }
    all
}

/// The cases of the full suite, or of the quick one.
pub fn cases(quick: bool) -> Vec<Case> {
    let mut all = field_cases(quick);
    // One factor at a time around POM on the bricks at 60 degrees.
    let mut single = base_factors();
    if !quick {
        single.extend(parameter_factors());
        single.extend(eye_and_light_factors());
    }
    for (label, t, set) in single {
        let name = format!("{} {label} ({})", t.name(), set.join(" "));
        let mut c = case(name, t, 60.0, &set);
        c.limitation = LIMITATIONS.iter().find(|l| l.0 == label).map(|l| l.1);
        all.push(c);
    }
    all.extend(match quick {
        true => obj_cases(&[Technique::Tessellation]),
        false => obj_cases(&[
            Technique::Normal,
            Technique::Pom,
            Technique::Relief,
            Technique::MaxMip,
            Technique::Displacement,
            Technique::Tessellation,
        ]),
    });
    // A sphere's rim: every grazing angle at once, on a curved surface. The cost against normal
    // mapping is the figure to read: at the rim the parallax family's offsets reach many repeats,
    // where the maps are read in the tile's frame (`SAMPLE_MAP` in glsl/surface.frag).
    if !quick {
        let family = Technique::COMPILED
            .into_iter()
            .filter(|t| t.is_parallax_family());
        let family: Vec<Technique> = std::iter::once(Technique::Normal).chain(family).collect();
        all.extend(scene_cases(&[inputs::SPHERE_SCENE], &family));
    }
    all
}

/// Every technique, then maxmip's cell walk (maxmip_levels 1), a shader of its own (the
/// `+cells` permutation), and packed-maxmip, on every field at every view: the quick suite's two views on the
/// bricks, the full suite's on every generated set and the extra fields.
fn field_cases(quick: bool) -> Vec<Case> {
    let (views, fields): (&[f64], &[&str]) = match quick {
        true => (&[0.0, 89.9], &["bricks"]),
        false => (&VIEWS_DEG, &generated_sets::NAMES),
    };
    let mut fields: Vec<(&str, Vec<String>)> = fields
        .iter()
        .map(|f| (*f, vec![format!("material.textures={f}")]))
        .collect();
    if !quick {
        fields.extend(extra_fields());
    }
    let shaders = Technique::ALL.iter().map(|&t| (t.name(), t, None)).chain([
        (
            "maxmip cells",
            Technique::MaxMip,
            Some("material.maxmip_levels=1"),
        ),
        ("packed-maxmip", Technique::PackedMaxMip, None),
    ]);
    let mut all = Vec::new();
    for (label, t, extra) in shaders {
        for (field, set) in &fields {
            let set: Vec<String> = set.iter().cloned().chain(extra.map(String::from)).collect();
            for &view in views {
                all.push(case(format!("{label} {field} {view} deg"), t, view, &set));
            }
        }
    }
    all
}

/// One factor varied around the base case: its label, the technique and the assignments.
type Factor = (&'static str, Technique, Vec<String>);

/// Assignments from their text.
fn assign(v: &[&str]) -> Vec<String> {
    v.iter().map(|a| a.to_string()).collect()
}

/// The factors of the quick suite too: 1 and 1024 layers, a large tiling of a 2048 map, and
/// tessellation's largest factor on the most subdivisions.
fn base_factors() -> Vec<Factor> {
    vec![
        (
            "layers 1",
            Technique::Pom,
            assign(&["material.min_layers=1", "material.max_layers=1"]),
        ),
        (
            "layers 1024",
            Technique::Pom,
            assign(&["material.max_layers=1024", "material.min_layers=1024"]),
        ),
        (
            "tiling 1000, 2048 map",
            Technique::Pom,
            assign(&["model.tiling=1000", "material.texture_size=2048"]),
        ),
        (
            "tess. factor 64, most subdivisions",
            Technique::Tessellation,
            assign(&[
                "material.tess_factor=64",
                "material.tess_mode=distance",
                "model.subdivisions=2048",
            ]),
        ),
    ]
}

/// The full suite's parameters at their ends: height scales, binary steps, cone layers, large
/// tilings and maps, tessellation's smallest factor.
fn parameter_factors() -> Vec<Factor> {
    let mut single = Vec::new();
    for scale in ["0", "0.0001", "0.3", "1"] {
        single.push((
            "height scale",
            Technique::Pom,
            assign(&[&format!("material.height_scale={scale}")]),
        ));
    }
    for steps in ["0", "32"] {
        single.push((
            "binary steps",
            Technique::Relief,
            assign(&[&format!("material.binary_steps={steps}")]),
        ));
    }
    // Cone's floor at its ends: one step to the field's bottom, and steps of 1/1024 of the
    // depth (with the most cone steps, so that the floor can bind).
    for (layers, steps) in [("1", "16"), ("1024", "256")] {
        single.push((
            "cone layers",
            Technique::Cone,
            assign(&[
                &format!("material.cone_layers={layers}"),
                &format!("material.cone_steps={steps}"),
            ]),
        ));
    }
    for (t, k) in [(Technique::Relief, "1000"), (Technique::Pom, "100")] {
        single.push((
            "tiling, 2048 map",
            t,
            assign(&[&format!("model.tiling={k}"), "material.texture_size=2048"]),
        ));
    }
    // Texture mapping at height 0: its error is the rasterizer's interpolation floor, which
    // the tiling cases above are read beside (docs/techniques.md, "Precision at large
    // tilings"). At the base height scale it would be the parallax texture mapping ignores.
    single.push((
        "tiling floor, 2048 map",
        Technique::Texture,
        assign(&[
            "model.tiling=1000",
            "material.texture_size=2048",
            "material.height_scale=0",
        ]),
    ));
    single.push((
        "tess. factor 1",
        Technique::Tessellation,
        assign(&["material.tess_factor=1"]),
    ));
    single.push((
        "8192 map, tiling 1000",
        Technique::Pom,
        assign(&["model.tiling=1000", "material.texture_size=8192"]),
    ));
    single.push((
        "16384-wide map",
        Technique::Pom,
        vec![format!(
            "material.height={}",
            inputs::dir().join(inputs::WIDE).display()
        )],
    ));
    single
}

/// The full suite's eyes, lights and shininess at their ends: the eye on the polygon and inside
/// the relief, a point light on the surface or without attenuation, a spot with no falloff,
/// shininess 0 and 10000.
fn eye_and_light_factors() -> Vec<Factor> {
    vec![
        // The eye exactly on the polygon, looking down through it.
        (
            "eye on the polygon",
            Technique::Pom,
            assign(&["camera.eye=0,0,1", "camera.target=0,-1,0"]),
        ),
        // The eye inside the relief volume: below the polygon, above the floor (0.16 units down).
        (
            "eye in the relief",
            Technique::Pom,
            assign(&["camera.eye=0,-0.05,1", "camera.target=0,-0.06,0"]),
        ),
        (
            "point light on the surface",
            Technique::Pom,
            assign(&["light0.kind=point", "light0.position=0,0,0"]),
        ),
        (
            "no attenuation",
            Technique::Pom,
            assign(&[
                "light0.kind=point",
                "light0.position=0,1,0",
                "light0.constant=0",
                "light0.linear=0",
                "light0.quadratic=0",
            ]),
        ),
        (
            "spot inner = outer",
            Technique::Pom,
            assign(&[
                "light0.kind=spot",
                "light0.position=0,1,0",
                "light0.direction=0,-1,0",
                "light0.inner=20",
                "light0.outer=20",
            ]),
        ),
        (
            "shininess 0",
            Technique::Pom,
            assign(&["material.shininess=0"]),
        ),
        (
            "shininess 10000",
            Technique::Pom,
            assign(&["material.shininess=10000"]),
        ),
    ]
}
