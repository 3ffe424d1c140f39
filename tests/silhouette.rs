//! Silhouettes on curved meshes (`silhouette`): with the option the coverage of a
//! parallax technique on a sphere and a torus is that of the same surface drawn as geometry
//! (tessellation displacement, same height map and scale), closer than without it: the relief
//! lies below the mesh, so its outline is inside the mesh's. Validation on.

use crate::common;

use common::Gpu;
use tmtechs::formats::{overrides, presets};
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;

const W: u32 = 160;
const H: u32 = 120;
const BACKGROUND: [f32; 3] = [0.0, 0.0, 0.0];

fn scene(shape: &str, eye: &str, technique: Technique, sets: &[&str]) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(technique);
    let base = [
        format!("model.shape={shape}"),
        "model.tiling=4".into(),
        "material.height_scale=0.15".into(),
        format!("camera.eye={eye}"),
        "camera.target=0,0,0".into(),
        "settings.background=0,0,0".into(),
    ];
    for set in base.iter().map(String::as_str).chain(sets.iter().copied()) {
        overrides::apply(&mut scene, set).unwrap();
    }
    scene
}

#[test]
fn silhouette_coverage_follows_the_displaced_surface() {
    let gpu = Gpu::open();
    let coverage = |s: &Scene| common::render(&gpu, s, W, H).coverage(BACKGROUND);
    for shape in ["sphere", "torus"] {
        let (mut all_with, mut all_without) = (0, 0);
        for eye in ["0,0.5,3", "2.2,1.4,1.6", "0.3,2.8,0.8"] {
            let reference = coverage(&scene(
                shape,
                eye,
                Technique::Tessellation,
                &[
                    "material.tess_edge_px=1",
                    "material.tess_factor=64",
                    "settings.triangle_budget=400000",
                ],
            ));
            let mismatch = |sets: &[&str]| {
                coverage(&scene(shape, eye, Technique::Pom, sets))
                    .iter()
                    .zip(&reference)
                    .filter(|(a, b)| a != b)
                    .count()
            };
            let without = mismatch(&[]);
            let with = mismatch(&["material.silhouette=true"]);
            println!("{shape} from {eye}: coverage mismatch {without} pixels without, {with} with");
            (all_with, all_without) = (all_with + with, all_without + without);
            // The check on the sphere: at least 4 times fewer at every view and 5 times fewer over
            // the three (docs/techniques.md). The torus is reported and only asserted fewer.
            let factor = if shape == "sphere" { 4 } else { 1 };
            assert!(
                factor * with < without,
                "{shape} from {eye}: {with} pixels off with the option, {without} without"
            );
        }
        if shape == "sphere" {
            assert!(
                5 * all_with <= all_without,
                "{shape}: {all_with} pixels off with the option over the views, {all_without} without"
            );
        }
    }
    gpu.finish();
}
