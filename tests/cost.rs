//! The per-pixel cost the measurement permutation writes (glsl/include/cost.glsl): height-map reads
//! per pixel are smallest on a flat field, grow with the layer count where a layered search takes
//! them all, and are the same on every run; the lockstep counts wait for each block's slowest
//! pixel. Validation on.

use crate::common;

use common::Gpu;
use tmtechs::bench::metrics::cost::{sample_cost, SampleCost};
use tmtechs::bench::run::view_camera;
use tmtechs::formats::presets;
use tmtechs::model::material::TextureSource;
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::{Headless, Measured};

fn scene_with(technique: Technique, set: &str, view_deg: f64) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(technique);
    scene.materials[0].textures = TextureSource::Generated {
        name: set.into(),
        size: 128,
    };
    scene.materials[0].params.height_scale = 0.08;
    scene.camera = view_camera(&scene.camera, view_deg);
    scene
}

const WIDTH: u32 = 96;
const HEIGHT: u32 = 72;

fn measure(gpu: &Gpu, scene: &Scene) -> Vec<Measured> {
    let mut headless = Headless::new(&gpu.device, scene, WIDTH, HEIGHT, true).unwrap();
    headless.render(scene).unwrap();
    headless.read_measure().unwrap().unwrap()
}

fn cost(gpu: &Gpu, scene: &Scene) -> SampleCost {
    let c = sample_cost(&measure(gpu, scene), WIDTH as usize);
    assert!(c.mean.is_finite() && c.max.is_finite());
    c
}

#[test]
fn a_flat_field_costs_the_fewest_samples() {
    let gpu = Gpu::open();
    // The layered searches and maxmip: the techniques that march toward a light too.
    for t in Technique::COMPILED
        .into_iter()
        .filter(|t| t.supports_self_shadow() && *t != Technique::Auto)
    {
        let flat = cost(&gpu, &scene_with(t, "flat", 70.0));
        for set in ["bricks", "noise"] {
            let other = cost(&gpu, &scene_with(t, set, 70.0));
            assert!(
                flat.mean < other.mean,
                "{}: flat {} samples per pixel, {set} {}",
                t.name(),
                flat.mean,
                other.mean
            );
        }
        if t == Technique::SteepParallax {
            // The first sample is already at the surface.
            assert_eq!((flat.mean, flat.max), (1.0, 1.0), "{flat:?}");
        }
    }
    // Normal mapping reads no height at all.
    assert_eq!(
        cost(&gpu, &scene_with(Technique::Normal, "bricks", 70.0)).max,
        0.0
    );
    gpu.finish();
}

#[test]
fn steep_parallax_cost_grows_with_max_layers_at_grazing_views() {
    let gpu = Gpu::open();
    let at = |layers: f32| {
        let mut scene = scene_with(Technique::SteepParallax, "noise", 85.0);
        scene.materials[0].params.min_layers = 4.0;
        scene.materials[0].params.max_layers = layers;
        cost(&gpu, &scene).mean
    };
    let (few, some, many) = (at(16.0), at(32.0), at(64.0));
    // At 85 degrees n is nearly max_layers. Finer layers also find noise's first crossing a little
    // shallower, so 4x the layers measured 2.4x the reads (7.0 and 17.0 per pixel).
    assert!(
        few < some && some < many && many > 2.0 * few,
        "16 layers: {few}, 32: {some}, 64: {many}"
    );
    gpu.finish();
}

#[test]
fn lockstep_counts_wait_for_each_blocks_slowest_pixel() {
    let gpu = Gpu::open();
    // Every pixel of the flat field takes steep parallax's one read: nothing to wait for.
    let flat = cost(&gpu, &scene_with(Technique::SteepParallax, "flat", 70.0));
    assert_eq!((flat.lockstep_8, flat.lockstep_32), (1.0, 1.0), "{flat:?}");
    // On noise neighbours take different walks: a block waits for its slowest, the bigger block
    // for more.
    let noise = cost(&gpu, &scene_with(Technique::MaxMip, "noise", 70.0));
    assert!(
        noise.mean < noise.lockstep_8 && noise.lockstep_8 < noise.lockstep_32,
        "{noise:?}"
    );
    assert!(noise.lockstep_32 <= noise.max, "{noise:?}");
    gpu.finish();
}

#[test]
fn counts_are_the_same_on_two_runs() {
    let gpu = Gpu::open();
    for t in [Technique::Pom, Technique::MaxMip] {
        let scene = scene_with(t, "spikes", 80.0);
        let (a, b) = (measure(&gpu, &scene), measure(&gpu, &scene));
        assert!(a.iter().any(|m| m.samples > 0.0), "{}", t.name());
        let same = a
            .iter()
            .zip(&b)
            .all(|(x, y)| x.samples == y.samples && x.loop_caps == y.loop_caps);
        assert!(same, "{}: counts differ between runs", t.name());
    }
    gpu.finish();
}

#[test]
fn refinements_cost_exactly_their_fetches_on_a_flat_field() {
    // On the flat field every search stops at its first sample, so the refinements' own fetches
    // are all that is added: binary_steps for relief (the linear search's layer is not read twice),
    // one for the thesis' POM (its second read of the layer above), and for POM with secant steps
    // those steps alone (it takes the layer above from the search).
    let gpu = Gpu::open();
    let mut relief = scene_with(Technique::Relief, "flat", 60.0);
    relief.materials[0].params.binary_steps = 5;
    assert_eq!(cost(&gpu, &relief).max, 6.0);
    let mut pom = scene_with(Technique::Pom, "flat", 60.0);
    assert_eq!(cost(&gpu, &pom).max, 2.0);
    pom.materials[0].params.secant_steps = 3;
    assert_eq!(cost(&gpu, &pom).max, 4.0);
    gpu.finish();
}

#[test]
fn cone_layers_bound_the_march_as_a_layered_search_is_bounded() {
    // With cone_layers N no cone step is shorter than 1/N of the depth, so the march is at the
    // field's bottom, below every surface, after N steps (N + 1 where the steps' sum rounds just
    // short of it): with no refinement at most 1 + N + 1 reads, however narrow the cones. Without
    // the floor the spikes' narrow cones keep grazing rays crawling toward the surface.
    let gpu = Gpu::open();
    let at = |layers: u32| {
        let mut scene = scene_with(Technique::Cone, "spikes", 85.0);
        let params = &mut scene.materials[0].params;
        params.cone_steps = 256;
        params.cone_layers = layers;
        params.binary_steps = 0;
        cost(&gpu, &scene)
    };
    let (free, floored) = (at(0), at(16));
    assert!(floored.max <= 18.0, "cone_layers 16: {floored:?}");
    assert!(
        free.max > 18.0 && floored.mean < free.mean,
        "no floor: {free:?}, cone_layers 16: {floored:?}"
    );
    gpu.finish();
}

#[test]
fn the_cost_view_shows_the_reads() {
    let gpu = Gpu::open();
    let view = |set: &str| {
        let mut scene = scene_with(Technique::SteepParallax, set, 70.0);
        scene.materials[0].params.show_cost = true;
        let frame = common::render(&gpu, &scene, 64, 48);
        assert!(frame.all_finite());
        let covered = frame.coverage(scene.settings.background);
        let mut colours: Vec<[u32; 3]> = frame
            .hdr
            .chunks_exact(4)
            .zip(&covered)
            .filter(|(_, c)| **c)
            .map(|(p, _)| [p[0].to_bits(), p[1].to_bits(), p[2].to_bits()])
            .collect();
        assert!(colours.len() > 200, "{set}: {} pixels", colours.len());
        colours.sort_unstable();
        colours.dedup();
        colours.len()
    };
    // One read everywhere on the flat field: one colour. Noise: as many as the counts vary.
    assert_eq!(view("flat"), 1);
    assert!(view("noise") > 5);
    gpu.finish();
}
