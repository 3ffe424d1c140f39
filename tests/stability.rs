//! The quick stability suite (issue 10) with validation on: every case passes its rules (no NaN or
//! Inf, a picture at 89.9 degrees, finite errors, tessellation within its triangle budget).

mod common;

use common::Gpu;
use tmtechs::bench::stability;

#[test]
fn the_quick_stability_suite_passes() {
    let gpu = Gpu::open();
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("stability-quick");
    let results = stability::run(&gpu.device, true, 128, 96, &out).expect("the suite runs");
    assert!(results.len() >= 20, "{} cases", results.len());
    let failed: Vec<_> = results.iter().filter(|r| !r.pass).collect();
    assert!(failed.is_empty(), "{}", stability::summary(&results));
    // The grazing views drew something and measured a finite error.
    for r in results.iter().filter(|r| r.case.view_deg == 89.9) {
        assert!(r.covered > 0, "{}", r.case.name);
    }
    // Loop caps are a guard, not a limit normal cases reach: at most 1% of any case's pixels.
    for r in &results {
        let caps = r.samples.map_or(0.0, |c| c.cap_hits);
        assert!(
            caps <= 0.01,
            "{}: {:.1}% of pixels hit a loop cap",
            r.case.name,
            100.0 * caps
        );
    }
    assert!(out.join("stability.json").exists() && out.join("stability.md").exists());
    gpu.finish();
}

#[test]
fn more_layers_never_make_the_error_larger_at_any_view() {
    // Within 10% + 0.02 texel, as tests/techniques.rs allows at the benchmark's views.
    let gpu = Gpu::open();
    for technique in ["relief", "pom"] {
        for view_deg in [0.0, 60.0, 85.0, 89.9] {
            let mut previous: Option<(u32, f64)> = None;
            for layers in [8, 32, 128] {
                let case = stability::Case {
                    name: format!("{technique} {layers} layers {view_deg} deg"),
                    technique,
                    view_deg,
                    set: vec![
                        format!("material.min_layers={layers}"),
                        format!("material.max_layers={layers}"),
                    ],
                    scene: None,
                };
                let r = stability::run_case(&gpu.device, &case, 128, 96, None).unwrap();
                let mean = r.error.expect("a plane case")[0];
                eprintln!("{}: {mean:.3}", case.name);
                if let Some((fewer, before)) = previous {
                    assert!(
                        mean <= before * 1.1 + 0.02,
                        "{technique} at {view_deg} deg: {layers} layers {mean:.3} texels, {fewer} layers {before:.3}"
                    );
                }
                previous = Some((layers, mean));
            }
        }
    }
    gpu.finish();
}
