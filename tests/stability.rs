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
    assert!(out.join("stability.json").exists() && out.join("stability.md").exists());
    gpu.finish();
}
