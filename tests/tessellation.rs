//! Tessellation bounded by the screen and by the triangle budget: the densest mesh at
//! the highest factor finishes a frame within the budget's triangles, as the pipeline statistics
//! count them; the screen mode follows the screen; split vertices of a UV seam leave no crack.

use crate::common;

use common::Gpu;
use tmtechs::formats::{overrides, presets, xml};
use tmtechs::model::shape::MAX_SUBDIVISIONS;
use tmtechs::model::Scene;
use tmtechs::render::headless::Headless;

fn tessellation(assignments: &[&str]) -> Scene {
    let mut scene = presets::by_name("tessellation").unwrap();
    for a in assignments {
        overrides::apply(&mut scene, a).unwrap_or_else(|e| panic!("{a}: {e}"));
    }
    scene
}

/// Draws one frame; returns the triangles the GPU drew and the renderer's estimate of them.
fn triangles(gpu: &Gpu, scene: &Scene, width: u32, height: u32) -> (u64, u64, f32) {
    let mut headless = Headless::new(&gpu.device, scene, width, height, false).unwrap();
    let timings = headless
        .render(scene)
        .unwrap()
        .expect("timestamps on lavapipe");
    let drawn = timings.primitives.expect("pipeline statistics on lavapipe");
    let fit = headless
        .renderer
        .tess_budget()
        .expect("the scene tessellates");
    (drawn, fit.triangles, fit.scale)
}

#[test]
fn factor_64_at_the_most_subdivisions_stays_within_the_budget() {
    let gpu = Gpu::open();
    let budget = 200_000;
    for mode in ["distance", "screen"] {
        let scene = tessellation(&[
            "model.shape=grid",
            &format!("model.subdivisions={MAX_SUBDIVISIONS}"),
            "material.tess_factor=64",
            &format!("material.tess_mode={mode}"),
            &format!("settings.triangle_budget={budget}"),
        ]);
        let (drawn, estimate, scale) = triangles(&gpu, &scene, 200, 150);
        eprintln!("{mode}: {drawn} triangles drawn, {estimate} estimated, scale {scale}");
        assert!(
            drawn <= budget,
            "{mode}: {drawn} triangles over the budget {budget}"
        );
        // The mesh was coarsened to fit, not emptied.
        assert!(drawn > budget / 4, "{mode}: only {drawn} triangles");
    }
    gpu.finish();
}

#[test]
fn the_budget_scales_a_dense_grid_and_the_estimate_is_what_the_gpu_draws() {
    // 256 x 256 quads at factor 64 in distance mode ask for 805 million triangles unscaled.
    let gpu = Gpu::open();
    let scene = tessellation(&[
        "model.shape=grid",
        "model.subdivisions=256",
        "material.tess_factor=64",
        "material.tess_mode=distance",
        "settings.triangle_budget=300000",
    ]);
    let budget = 300_000;
    let (drawn, estimate, scale) = triangles(&gpu, &scene, 200, 150);
    assert!(scale < 0.5, "scale {scale}");
    assert!(
        drawn <= budget,
        "{drawn} triangles over the budget {budget}"
    );
    assert!(drawn > budget / 2, "scaled far below the budget: {drawn}");
    // The CPU's count of the scaled factors is the GPU's, give or take a factor's rounding.
    let off = drawn.abs_diff(estimate) as f64 / estimate as f64;
    assert!(off < 0.01, "estimate {estimate}, drawn {drawn}");
    gpu.finish();
}

#[test]
fn screen_mode_makes_more_triangles_on_a_larger_screen() {
    let gpu = Gpu::open();
    let scene = tessellation(&["material.tess_factor=64"]);
    let (small, _, s) = triangles(&gpu, &scene, 80, 60);
    let (large, estimate, l) = triangles(&gpu, &scene, 320, 240);
    assert_eq!((s, l), (1.0, 1.0), "within the budget");
    // 16 times the pixels: edges four times longer on screen, about 16 times the triangles.
    assert!(large > 6 * small, "{small} at 80x60, {large} at 320x240");
    assert_eq!(large, estimate, "the CPU counts what the GPU draws");
    gpu.finish();
}

/// Background pixels of the displaced frog (`covered`) that look like cracks: background with the
/// surface within two pixels on both sides (horizontally or vertically), deep inside the silhouette
/// of the undisplaced frog (`flat` covers every pixel within `DEEP` of it), where no gap between
/// toes or limbs is.
fn cracks(covered: &[bool], flat: &[bool], width: usize, height: usize) -> usize {
    const REACH: usize = 2;
    const DEEP: usize = 5;
    let at = |c: &[bool], x: usize, y: usize| c[y * width + x];
    let mut count = 0;
    for y in DEEP..height - DEEP {
        for x in DEEP..width - DEEP {
            if at(covered, x, y) {
                continue;
            }
            let side = |dx: i64, dy: i64| {
                (1..=REACH as i64).any(|d| {
                    at(
                        covered,
                        (x as i64 + d * dx) as usize,
                        (y as i64 + d * dy) as usize,
                    )
                })
            };
            let thin = (side(-1, 0) && side(1, 0)) || (side(0, -1) && side(0, 1));
            let deep = (y - DEEP..=y + DEEP).all(|j| (x - DEEP..=x + DEEP).all(|i| at(flat, i, j)));
            if thin && deep {
                count += 1;
            }
        }
    }
    count
}

#[test]
fn the_frogs_uv_seams_do_not_open() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/frog.xml");
    let scene = match xml::load_scene(&path) {
        Ok(scene) => scene,
        // The frog lives beside the repository (../shared/textures); without it there is nothing to test.
        Err(e) if e.to_string().contains("monsterfrog") => {
            eprintln!("skipped: {e}");
            return;
        }
        Err(e) => panic!("{e}"),
    };
    let mut flat = scene.clone();
    overrides::apply(&mut flat, "material.height_scale=0").unwrap();
    let gpu = Gpu::open();
    let (w, h) = (320, 240);
    let frame = common::render(&gpu, &scene, w, h);
    frame.save("frog");
    let background = scene.settings.background;
    let covered = frame.coverage(background);
    let flat = common::render(&gpu, &flat, w, h).coverage(background);
    assert!(covered.iter().filter(|c| **c).count() > (w * h / 10) as usize);
    // Unwelded seams would open cracks along the back and flanks; a few pixels remain at the
    // hump's join, where the surface folds.
    let holes = cracks(&covered, &flat, w as usize, h as usize);
    assert!(
        holes <= 12,
        "{holes} crack pixels inside the frog's silhouette"
    );
    gpu.finish();
}
