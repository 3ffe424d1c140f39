//! The stability suite (`tmtechs stability`): named extreme cases, each drawn headless once, each
//! with a verdict and the rule that gave it, so that anyone can see where a technique breaks.
//!
//! Cases are data (`cases.rs`): a technique, a view (degrees from the plane's normal) and `--set`
//! assignments on the benchmark's scene. The full suite runs every technique at every view on every
//! generated height field at the base height scale, then varies one factor at a time around a base
//! case (POM on the bricks at 60 degrees); `--quick` keeps a representative subset that runs in
//! seconds.

mod cases;
pub mod inputs;

pub use cases::{cases, Case, Limitation, VIEWS_DEG};

use crate::bench::metrics::cost::{sample_cost, write_cost_map, SampleCost};
use crate::bench::metrics::uv_errors;
use crate::bench::report::outputs::write_error_map;
use crate::bench::run::{default_scene, view_camera};
use crate::bench::timing::stats::percentile_sorted;
use crate::bench::truth::ground_truth::MeasuredPlane;
use crate::formats::scene_source::{self, SceneSource};
use crate::model::Scene;
use crate::permutation::Technique;
use crate::render::headless::Headless;
use crate::render::tess_budget;
use crate::vk::debug::MessageCounts;
use crate::vk::Device;
use serde::Serialize;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

/// What a case measured, and its verdict.
#[derive(Clone, Debug, Serialize)]
pub struct CaseResult {
    pub case: Case,
    /// NaN and Inf components in the HDR colour.
    pub hdr_nan: usize,
    pub hdr_inf: usize,
    /// Texture coordinates that are neither finite nor the "no surface" marker (NaN in both).
    pub uv_bad: usize,
    /// Pixels that show the surface.
    pub covered: usize,
    /// Texel error against the exact oracle (plane scenes): mean, p99, max.
    pub error: Option<[f64; 3]>,
    pub gpu_ms: Option<f64>,
    /// GPU time over normal mapping's at the same view on the same height field (reported, not
    /// judged: one frame's time on a shared CPU is too noisy for a rule).
    pub cost_vs_normal: Option<f64>,
    pub triangles: Option<u64>,
    /// Height-map reads per covered pixel and the share of covered pixels whose loop stopped at
    /// its cap (the cost counters), reported, not judged.
    pub samples: Option<SampleCost>,
    /// The tessellation triangle budget, where the case tessellates.
    pub budget: Option<u64>,
    /// Validation errors and warnings while the case ran.
    pub validation_messages: u32,
    pub wall_s: f64,
    pub pass: bool,
    /// The rule that failed the case, or "ok".
    pub rule: String,
    /// The case broke the rule of its known limitation ([`Case::limitation`]): not a failure.
    pub known: bool,
    /// A case that did not pass: its error map (where the oracle measures it) or its cost map,
    /// relative to the output folder, beside its picture `images/NAME.png`.
    pub map: Option<String>,
}

/// Every case's plane is 40 units across (20 repeats, the texel density of the benchmark's 2-unit
/// plane), so that from 2 units away even a view at 89.9 degrees has the plane under the eye and
/// fills part of the picture; a case's own assignments come after these.
const BASE: [&str; 2] = ["model.scale=20,20,20", "model.tiling=20"];

fn scene_of(case: &Case) -> Result<Scene, String> {
    let technique = scene_source::technique(case.technique)
        .map_err(|_| format!("no technique `{}`", case.technique))?;
    let (mut scene, base): (Scene, &[&str]) = match &case.scene {
        Some(path) => (
            scene_source::load(SceneSource::File(Path::new(path)))
                .map_err(|e| format!("{}: {e}", case.name))?,
            &[],
        ),
        None => {
            let mut scene = default_scene();
            // The view first, so that a case may place the camera itself.
            scene.camera = view_camera(&scene.camera, case.view_deg);
            (scene, &BASE)
        }
    };
    let assignments: Vec<&str> = base
        .iter()
        .copied()
        .chain(case.set.iter().map(String::as_str))
        .collect();
    scene_source::assign(&mut scene, Some(technique), &assignments)
        .map_err(|e| format!("{}: {}: {e}", case.name, e.assignment))?;
    Ok(scene)
}

/// Draws `case` once at `width` x `height` and judges it; a failing case's picture goes into
/// `images` when given.
pub fn run_case(
    device: &Arc<Device>,
    case: &Case,
    width: u32,
    height: u32,
    images: Option<&Path>,
) -> Result<CaseResult, String> {
    let start = Instant::now();
    let counts = device.instance.validation_counts();
    let messages =
        |c: &Option<Arc<MessageCounts>>| c.as_ref().map_or(0, |c| c.errors() + c.warnings());
    let before = messages(&counts);
    let scene = scene_of(case)?;
    let mut headless =
        Headless::new(device, &scene, width, height, true).map_err(|e| e.to_string())?;
    headless.renderer.inject_nan(case.inject_nan);
    // The second frame's time: the first pays for cold caches and lazily compiled shaders.
    headless.render(&scene).map_err(|e| e.to_string())?;
    let timings = headless.render(&scene).map_err(|e| e.to_string())?;
    let hdr = headless.read_hdr().map_err(|e| e.to_string())?;
    let measured = headless
        .read_measure()
        .map_err(|e| e.to_string())?
        .unwrap_or_default();
    let uv: Vec<[f32; 2]> = measured.iter().map(|m| m.uv).collect();
    let budget = headless.renderer.tess_budget().map(|f| f.budget);
    let bg = scene.settings.background;
    let covered = hdr
        .chunks_exact(4)
        .filter(|p| (0..3).any(|c| (p[c] - bg[c]).abs() > 1e-3))
        .count();
    let uv_bad = uv.iter().filter(|p| is_bad_uv(p)).count();
    let max_size = device.physical.limits.max_image_dimension2_d;
    // Per pixel texel error and coverage mismatch, where the oracle measures the scene.
    let per_pixel = MeasuredPlane::of_scene(&scene, max_size).ok().map(|plane| {
        let exact = plane.exact(&scene.camera, width, height);
        let (per_pixel, summary) = uv_errors(&uv, &exact, plane.texture_size);
        let mismatch: Vec<bool> = exact
            .iter()
            .zip(&uv)
            .map(|(e, m)| e.is_some() != m[0].is_finite())
            .collect();
        (per_pixel, mismatch, summary.texels)
    });
    let error = per_pixel.as_ref().map(|(per_pixel, _, texels)| {
        let mut e: Vec<f64> = per_pixel.iter().copied().filter(|e| !e.is_nan()).collect();
        e.sort_by(f64::total_cmp);
        let p99 = if e.is_empty() {
            0.0
        } else {
            percentile_sorted(&e, 0.99)
        };
        [texels.mean, p99, texels.max]
    });
    let mut result = CaseResult {
        case: case.clone(),
        hdr_nan: hdr.iter().filter(|v| v.is_nan()).count(),
        hdr_inf: hdr.iter().filter(|v| v.is_infinite()).count(),
        uv_bad,
        covered,
        error,
        gpu_ms: timings.map(|t| t.scene_ms),
        cost_vs_normal: None,
        triangles: timings.and_then(|t| t.primitives),
        samples: (!measured.is_empty()).then(|| sample_cost(&measured, width as usize)),
        budget: budget.or(scene
            .materials
            .iter()
            .any(|m| m.technique == Technique::Tessellation)
            .then(|| u64::from(tess_budget::budget(&scene, device)))),
        validation_messages: 0,
        wall_s: 0.0,
        pass: true,
        rule: "ok".into(),
        known: false,
        map: None,
    };
    result.validation_messages = messages(&counts) - before;
    judge(&mut result);
    if let (false, Some(dir)) = (result.pass, images) {
        let pixels = headless.read_output().map_err(|e| e.to_string())?;
        let name = file_name(&case.name);
        let path = dir.join(format!("{name}.png"));
        image::save_buffer(&path, &pixels, width, height, image::ColorType::Rgba8)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        // Beside it the error map where the oracle measures the case, else the cost map.
        let out_dir = dir.parent().unwrap_or(dir);
        result.map = Some(match &per_pixel {
            Some((per_pixel, mismatch, _)) => {
                let relative = format!("images/{name}-error.png");
                let path = out_dir.join(&relative);
                write_error_map(&path, per_pixel, mismatch, width, height)?;
                relative
            }
            None => write_cost_map(out_dir, &name, &measured, width, height)?,
        });
    }
    result.wall_s = start.elapsed().as_secs_f64();
    Ok(result)
}

/// A texture coordinate that is neither finite nor the "no surface" marker (NaN in both).
fn is_bad_uv(uv: &[f32; 2]) -> bool {
    let finite = uv[0].is_finite() && uv[1].is_finite();
    let no_surface = uv[0].is_nan() && uv[1].is_nan();
    !(finite || no_surface)
}

/// Gives `r` its verdict: the rule it breaks (or "ok"), and whether that is its known limitation.
fn judge(r: &mut CaseResult) {
    r.rule = verdict(r).unwrap_or("ok").into();
    r.pass = r.rule == "ok";
    r.known = r.case.limitation.is_some_and(|l| l.rule == r.rule);
}

/// The first rule `r` breaks, by name (docs/stability.md explains each).
pub fn verdict(r: &CaseResult) -> Option<&'static str> {
    if r.validation_messages > 0 {
        Some("validation messages")
    } else if r.hdr_nan + r.hdr_inf + r.uv_bad > 0 {
        Some("NaN or Inf pixels")
    } else if r.covered == 0 {
        Some("empty picture")
    } else if r.error.is_some_and(|e| e.iter().any(|v| !v.is_finite())) {
        Some("error not finite")
    } else if matches!((r.triangles, r.budget), (Some(t), Some(b)) if t > b) {
        Some("frame over budget")
    } else {
        None
    }
}

/// Whether `r` counts as failing: it broke a rule, and not as its known limitation says.
pub fn fails(r: &CaseResult) -> bool {
    !r.pass && !r.known
}

/// The results as one markdown table, failing cases first, then the known limitations.
pub fn table(results: &[CaseResult]) -> String {
    let mut sorted: Vec<&CaseResult> = results.iter().collect();
    sorted.sort_by_key(|r| (r.pass, r.known));
    let mut md = String::from(
        "| case | verdict | NaN/Inf (HDR, uv) | texel error mean / p99 / max | samples/px mean / max | loop caps | GPU ms | x normal | triangles | wall s |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in sorted {
        let error = r
            .error
            .map(|e| format!("{:.3} / {:.3} / {:.3}", e[0], e[1], e[2]))
            .unwrap_or_else(|| "-".into());
        let opt = |v: Option<String>| v.unwrap_or_else(|| "-".into());
        let name = match r.pass {
            true => r.case.name.clone(),
            false => format!(
                "{} ![](images/{}.png){}",
                r.case.name,
                file_name(&r.case.name),
                r.map
                    .as_ref()
                    .map_or(String::new(), |m| format!(" ![]({m})"))
            ),
        };
        let (samples, caps) = match r.samples {
            Some(c) => (
                format!("{:.1} / {:.0}", c.mean, c.max),
                format!("{:.2}%", 100.0 * c.cap_hits),
            ),
            None => ("-".into(), "-".into()),
        };
        md += &format!(
            "| {name} | {} | {}, {} | {error} | {samples} | {caps} | {} | {} | {} | {:.2} |\n",
            match (r.pass, r.case.limitation.filter(|_| r.known)) {
                (true, _) => "pass".into(),
                (false, Some(l)) => format!("known limitation: {} ({})", r.rule, l.why),
                (false, None) => format!("**fail: {}**", r.rule),
            },
            r.hdr_nan + r.hdr_inf,
            r.uv_bad,
            opt(r.gpu_ms.map(|m| format!("{m:.2}"))),
            opt(r.cost_vs_normal.map(|c| format!("{c:.1}"))),
            opt(r.triangles.map(|t| t.to_string())),
            r.wall_s
        );
    }
    md
}

/// The height field a case draws: its assignments that pick maps (the bricks when it has none),
/// and its scene file if it has one.
fn field_of(case: &Case) -> String {
    let maps: Vec<&str> = case
        .set
        .iter()
        .filter(|a| {
            ["textures=", "texture_size=", "height="]
                .iter()
                .any(|k| a.starts_with(&format!("material.{k}")))
        })
        .map(String::as_str)
        .collect();
    match (&case.scene, maps.is_empty()) {
        (Some(scene), _) => scene.clone(),
        (None, true) => "material.textures=bricks".into(),
        (None, false) => maps.join(" "),
    }
}

/// Fills `cost_vs_normal`: each case's GPU time over that of normal mapping at its view and field.
fn relate_costs(results: &mut [CaseResult]) {
    let baselines: Vec<(f64, String, f64)> = results
        .iter()
        .filter(|r| r.case.technique == Technique::Normal.name())
        .filter_map(|r| Some((r.case.view_deg, field_of(&r.case), r.gpu_ms?)))
        .collect();
    for r in results.iter_mut() {
        let base = baselines
            .iter()
            .find(|(view, field, _)| *view == r.case.view_deg && *field == field_of(&r.case));
        r.cost_vs_normal = match (r.gpu_ms, base) {
            (Some(ms), Some((_, _, base))) if *base > 0.0 => Some(ms / base),
            _ => None,
        };
    }
}

/// A case's name as a file name: letters, digits and dashes.
fn file_name(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        match c.is_ascii_alphanumeric() {
            true => out.push(c),
            false if !out.ends_with('-') => out.push('-'),
            false => {}
        }
    }
    out.trim_end_matches('-').to_string()
}

/// Runs every case of the suite (`quick`: the subset) at `width` x `height`, with a progress line
/// per case on stderr, and writes `stability.json`, `stability.md` and the failing cases' pictures
/// (`images/`) into `out_dir`.
pub fn run(
    device: &Arc<Device>,
    quick: bool,
    width: u32,
    height: u32,
    out_dir: &Path,
) -> Result<Vec<CaseResult>, String> {
    let images = out_dir.join("images");
    std::fs::create_dir_all(&images).map_err(|e| format!("{}: {e}", images.display()))?;
    inputs::write()?;
    let all = cases(quick);
    let mut results = Vec::new();
    for (i, case) in all.iter().enumerate() {
        let r = run_case(device, case, width, height, Some(&images))?;
        eprintln!(
            "[{}/{}] {}: {}",
            i + 1,
            all.len(),
            case.name,
            if r.pass {
                "pass"
            } else if r.known {
                "known limitation"
            } else {
                &r.rule
            }
        );
        results.push(r);
    }
    relate_costs(&mut results);
    let write = |name: &str, text: String| {
        let path = out_dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
    };
    let driver = format!(
        "{} ({})",
        device.physical.driver_name, device.physical.driver_info
    );
    let json = serde_json::json!({
        "device": device.physical.name,
        "driver": driver,
        "commit": crate::provenance::commit(),
        "command": crate::provenance::command_line(),
        "date": crate::provenance::date_utc(),
        "size": [width, height],
        "quick": quick,
        "cases": results,
    });
    write(
        "stability.json",
        serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?,
    )?;
    let md = format!(
        "# Stability suite\n\n{}\n\nDevice: {}, {width}x{height}{}.\n\n{}\n{}\n",
        crate::provenance::stamp(&device.physical.name, &driver),
        device.physical.name,
        if quick { ", quick" } else { "" },
        summary(&results),
        table(&results)
    );
    write("stability.md", md)?;
    Ok(results)
}

/// One line: how many cases passed, and which failed.
pub fn summary(results: &[CaseResult]) -> String {
    let names = |keep: fn(&CaseResult) -> bool| -> Vec<&str> {
        results
            .iter()
            .filter(|r| keep(r))
            .map(|r| r.case.name.as_str())
            .collect()
    };
    let failed = names(fails);
    let known = names(|r| r.known);
    let mut line = match failed.is_empty() {
        true => format!("stability: no case of {} fails", results.len()),
        false => format!(
            "stability: {} of {} cases fail: {}",
            failed.len(),
            results.len(),
            failed.join("; ")
        ),
    };
    if !known.is_empty() {
        line += &format!(
            "; {} known limitations (docs/stability.md): {}",
            known.len(),
            known.join("; ")
        );
    }
    line
}

#[cfg(test)]
mod tests {
    use super::cases::LIMITATIONS;
    use super::*;

    fn result(change: impl Fn(&mut CaseResult)) -> CaseResult {
        let mut r = CaseResult {
            case: cases(true)[0].clone(),
            hdr_nan: 0,
            hdr_inf: 0,
            uv_bad: 0,
            covered: 100,
            error: Some([0.1, 0.5, 2.0]),
            gpu_ms: Some(1.0),
            cost_vs_normal: None,
            triangles: Some(2),
            samples: None,
            budget: None,
            validation_messages: 0,
            wall_s: 0.1,
            pass: true,
            rule: "ok".into(),
            known: false,
            map: None,
        };
        change(&mut r);
        r
    }

    #[test]
    fn each_rule_can_fail_a_case() {
        assert_eq!(verdict(&result(|_| {})), None);
        assert_eq!(
            verdict(&result(|r| r.validation_messages = 1)),
            Some("validation messages")
        );
        assert_eq!(
            verdict(&result(|r| r.hdr_nan = 1)),
            Some("NaN or Inf pixels")
        );
        assert_eq!(
            verdict(&result(|r| r.uv_bad = 3)),
            Some("NaN or Inf pixels")
        );
        assert_eq!(verdict(&result(|r| r.covered = 0)), Some("empty picture"));
        assert_eq!(
            verdict(&result(|r| r.error = Some([f64::NAN; 3]))),
            Some("error not finite")
        );
        assert_eq!(
            verdict(&result(|r| (r.triangles, r.budget) = (Some(10), Some(5)))),
            Some("frame over budget")
        );
    }

    #[test]
    fn a_known_limitation_is_not_a_failure_unless_another_rule_breaks() {
        let limited = |change: fn(&mut CaseResult)| {
            let mut r = result(|r| {
                r.case.limitation = Some(LIMITATIONS[0].1);
            });
            change(&mut r);
            judge(&mut r);
            r
        };
        let empty = limited(|r| r.covered = 0);
        assert!(!empty.pass && empty.known && !fails(&empty));
        let nan = limited(|r| (r.covered, r.hdr_nan) = (0, 1));
        assert!(!nan.known && fails(&nan), "{}", nan.rule);
        let drawn = limited(|_| {});
        assert!(drawn.pass && !drawn.known && !fails(&drawn));
        // The suite's own cases carry them.
        let names: Vec<String> = cases(false)
            .into_iter()
            .filter(|c| c.limitation.is_some())
            .map(|c| c.name)
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
        assert!(summary(&[empty]).contains("no case of 1 fails; 1 known limitations"));
    }

    #[test]
    fn every_case_reads_as_a_scene() {
        inputs::write().unwrap();
        for c in cases(false) {
            scene_of(&c).unwrap_or_else(|e| panic!("{e}"));
        }
    }
}
