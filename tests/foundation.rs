//! The foundation's end-to-end checks: a validated headless render that is lit, a clean teardown,
//! and a leak that the validation layer is shown to catch (so the clean checks can fail).

use crate::common;

use common::{render, Gpu};
use glam::Vec3;
use tmtechs::formats::presets;
use tmtechs::model::light::Light;
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;

/// `headless` updated to `scene`, one frame drawn, and its HDR picture read back.
fn redrawn_hdr(headless: &mut Headless, scene: &Scene) -> Vec<f32> {
    headless.update_scene(scene).unwrap();
    headless.render(scene).unwrap();
    headless.read_hdr().unwrap()
}

#[test]
fn default_preset_renders_lit_and_validation_clean() {
    let gpu = Gpu::open();
    let mut scene = presets::by_name("default").unwrap();
    // Look straight down at the plane with a point light above its centre: the centre faces the
    // light most closely and is nearest, so it must be brighter than the corners.
    scene.camera.eye = Vec3::new(0.0, 2.2, 0.0);
    scene.camera.target = Vec3::ZERO;
    scene.lights = vec![Light::point(Vec3::new(0.0, 0.6, 0.0))];
    let frame = render(&gpu, &scene, 96, 96);
    frame.save("foundation-default");
    assert!(frame.all_finite());
    let centre = frame.mean_luminance(40, 40, 56, 56);
    let corner = frame.mean_luminance(20, 20, 30, 30);
    assert!(
        centre > corner * 1.3,
        "centre {centre} should be brighter than the plane's corner {corner}"
    );
    // Not uniform: the bricks' colour and relief vary.
    let lum: Vec<f32> = (20..76).map(|x| frame.luminance(x, 48)).collect();
    let mean = lum.iter().sum::<f32>() / lum.len() as f32;
    let var = lum.iter().map(|l| (l - mean).powi(2)).sum::<f32>() / lum.len() as f32;
    assert!(
        var.sqrt() > 0.01,
        "the row is nearly uniform (std {})",
        var.sqrt()
    );
    // Outside the plane: the background colour.
    let bg = scene.settings.background;
    let i = 0;
    assert!((frame.hdr[i] - bg[0]).abs() < 1e-3 && (frame.hdr[i + 2] - bg[2]).abs() < 1e-3);
    gpu.finish();
}

#[test]
fn default_preset_output_matches_tone_mapped_hdr() {
    // The post pass clamps and the sRGB target encodes: check one lit pixel end to end.
    let gpu = Gpu::open();
    let scene = presets::by_name("default").unwrap();
    let frame = render(&gpu, &scene, 64, 48);
    let (x, y) = (32u32, 40u32);
    let i = ((y * 64 + x) * 4) as usize;
    for c in 0..3 {
        let linear = frame.hdr[i + c].clamp(0.0, 1.0);
        let srgb = if linear <= 0.0031308 {
            linear * 12.92
        } else {
            1.055 * linear.powf(1.0 / 2.4) - 0.055
        };
        let got = frame.output[i + c] as f32 / 255.0;
        assert!(
            (got - srgb).abs() < 2.5 / 255.0,
            "channel {c}: {got} vs {srgb}"
        );
    }
    gpu.finish();
}

#[test]
fn every_technique_renders_the_default_plane() {
    let gpu = Gpu::open();
    let mut previous: Vec<(Technique, common::Frame)> = Vec::new();
    for t in Technique::ALL {
        let mut scene = presets::by_name("default").unwrap();
        scene.set_technique(t);
        let frame = render(&gpu, &scene, 80, 60);
        frame.save(&format!("foundation-{}", t.name()));
        assert!(
            frame.all_finite(),
            "{}: NaN or Inf in the HDR target",
            t.name()
        );
        for (other, f) in &previous {
            assert!(
                frame.max_diff(f) > 1e-3,
                "{} and {} drew identical pictures",
                t.name(),
                other.name()
            );
        }
        previous.push((t, frame));
    }
    gpu.finish();
}

#[test]
fn validation_catches_a_leaked_object() {
    // Proves that `Gpu::finish`'s zero-message assertion can fail: leak one sampler on purpose.
    let gpu = Gpu::open();
    let counts = gpu.device.instance.validation_counts().unwrap();
    let sampler =
        tmtechs::vk::sampler::Sampler::new(&gpu.device, &tmtechs::vk::sampler::SamplerDesc::HEIGHT)
            .unwrap();
    // The sampler's Arc<Device> keeps the device alive; leaking both leaks the VkDevice, so destroy
    // it by hand without destroying the sampler first.
    let raw = sampler.raw;
    std::mem::forget(sampler);
    let device = gpu.device.clone();
    drop(gpu);
    // SAFETY: the test owns the only other reference; no work is pending.
    unsafe { device.raw.destroy_device(None) };
    assert!(
        counts.errors() > 0,
        "destroying a device with a live sampler {raw:?} must be reported"
    );
    std::mem::forget(device);
}

#[test]
fn updating_the_scene_matches_building_it_afresh() {
    let gpu = Gpu::open();
    let normal = presets::by_name("default").unwrap();
    let mut pom = normal.clone();
    pom.set_technique(Technique::Pom);
    pom.materials[0].params.height_scale = 0.07;
    let fresh = render(&gpu, &pom, 64, 48);

    let mut headless = Headless::new(&gpu.device, &normal, 64, 48, false).unwrap();
    headless.render(&normal).unwrap();
    assert_eq!(headless.renderer.pipeline_count(), 1);
    // A new technique: its maps are loaded and its pipeline built (new content: the GPU must be
    // idle first).
    assert!(!headless.renderer.updates_in_place(&pom));
    assert_eq!(redrawn_hdr(&mut headless, &pom), fresh.hdr);
    assert_eq!(headless.renderer.pipeline_count(), 2);
    // Back to normal mapping: the cached pipeline serves, nothing new is built.
    headless.update_scene(&normal).unwrap();
    headless.render(&normal).unwrap();
    assert_eq!(headless.renderer.pipeline_count(), 2);
    // A parameter only: taken in place (frames in flight go on), and the picture follows it.
    headless.update_scene(&pom).unwrap();
    let mut deeper = pom.clone();
    deeper.materials[0].params.height_scale = 0.02;
    assert!(headless.renderer.updates_in_place(&deeper));
    let mut grey = deeper.clone();
    grey.settings.greyscale = true;
    assert!(
        !headless.renderer.updates_in_place(&grey),
        "a new post chain"
    );
    let shallow = redrawn_hdr(&mut headless, &deeper);
    assert_eq!(shallow, render(&gpu, &deeper, 64, 48).hdr);
    assert_ne!(shallow, fresh.hdr);
    drop(headless);
    gpu.finish();
}

#[test]
fn anisotropy_reaches_the_maps_sampler_fresh_and_on_update() {
    // A grazing view of the default preset, where the maps' footprints are long and thin: an
    // anisotropic sampler reads them differently from a trilinear one.
    let gpu = Gpu::open();
    let mut trilinear = presets::by_name("default").unwrap();
    tmtechs::formats::overrides::apply(&mut trilinear, "camera.eye=0,0.25,2.5").unwrap();
    tmtechs::formats::overrides::apply(&mut trilinear, "settings.anisotropy=1").unwrap();
    let mut anisotropic = trilinear.clone();
    anisotropic.settings.anisotropy = 16;
    let fresh_trilinear = render(&gpu, &trilinear, 64, 48);
    let fresh_anisotropic = render(&gpu, &anisotropic, 64, 48);
    assert_ne!(fresh_trilinear.hdr, fresh_anisotropic.hdr);

    // A new anisotropy is a new sampler in every material's descriptor set: not in place.
    let mut headless = Headless::new(&gpu.device, &trilinear, 64, 48, false).unwrap();
    headless.render(&trilinear).unwrap();
    assert!(!headless.renderer.updates_in_place(&anisotropic));
    assert_eq!(
        redrawn_hdr(&mut headless, &anisotropic),
        fresh_anisotropic.hdr
    );
    assert_eq!(redrawn_hdr(&mut headless, &trilinear), fresh_trilinear.hdr);
    drop(headless);
    gpu.finish();
}

#[test]
fn without_map_reads_the_search_is_the_same_and_the_picture_shows_its_uv() {
    // POM at a grazing view, where its search moves the uv far from the polygon's.
    let gpu = Gpu::open();
    let mut shaded = presets::by_name("pom").unwrap();
    tmtechs::formats::overrides::apply(&mut shaded, "camera.eye=0,0.6,2.2").unwrap();
    let mut uv_view = shaded.clone();
    tmtechs::formats::overrides::apply(&mut uv_view, "settings.map_reads=false").unwrap();
    let (w, h) = (64, 48);

    let mut headless = Headless::new(&gpu.device, &shaded, w, h, true).unwrap();
    headless.render(&shaded).unwrap();
    let shaded_uv = headless.read_uv().unwrap().unwrap();
    let shaded_hdr = headless.read_hdr().unwrap();
    // Another permutation: the content is rebuilt, not updated in place.
    assert!(!headless.renderer.updates_in_place(&uv_view));
    headless.update_scene(&uv_view).unwrap();
    assert!(headless
        .renderer
        .plan()
        .permutations
        .iter()
        .all(|k| k.uv_shading && k.label().ends_with("+uv")));
    headless.render(&uv_view).unwrap();
    let uv = headless.read_uv().unwrap().unwrap();
    let hdr = headless.read_hdr().unwrap();

    // The same search, so the same uv bit for bit; only the colour changes.
    let same = shaded_uv
        .iter()
        .zip(&uv)
        .all(|(a, b)| a[0].to_bits() == b[0].to_bits() && a[1].to_bits() == b[1].to_bits());
    assert!(same, "the uv changed without the map reads");
    assert_ne!(shaded_hdr, hdr);
    // The colour is the uv: red (fract u) above green (fract v) where u's fraction is the larger
    // by a clear margin, below it where v's is (a white light scales both alike).
    let (mut agree, mut counted) = (0, 0);
    for (p, c) in uv.iter().zip(hdr.chunks_exact(4)) {
        let (fu, fv) = (p[0] - p[0].floor(), p[1] - p[1].floor());
        if !fu.is_finite() || (fu - fv).abs() < 0.3 {
            continue;
        }
        counted += 1;
        if (fu > fv) == (c[0] > c[1]) {
            agree += 1;
        }
    }
    assert!(counted > 200, "only {counted} pixels to compare");
    assert!(
        agree * 100 >= counted * 98,
        "the colour follows the uv at {agree} of {counted} pixels"
    );

    // Back to the maps: the first picture again; and a fresh renderer draws the uv view alike.
    assert_eq!(redrawn_hdr(&mut headless, &shaded), shaded_hdr);
    drop(headless);
    let mut fresh = Headless::new(&gpu.device, &uv_view, w, h, true).unwrap();
    fresh.render(&uv_view).unwrap();
    assert_eq!(fresh.read_hdr().unwrap(), hdr);
    drop(fresh);
    gpu.finish();
}

#[test]
fn post_effects_are_recorded_only_when_on() {
    let gpu = Gpu::open();
    let plain = presets::by_name("pom").unwrap();
    let mut grey = plain.clone();
    grey.settings.greyscale = true;
    let mut fxaa = plain.clone();
    fxaa.settings.fxaa = true;
    let mut both = fxaa.clone();
    both.settings.greyscale = true;

    let mut headless = Headless::new(&gpu.device, &plain, 96, 72, false).unwrap();
    assert_eq!(headless.renderer.post_pass_count(), 1);
    headless.render(&plain).unwrap();
    let colour = headless.read_output().unwrap();

    headless.update_scene(&grey).unwrap();
    assert_eq!(headless.renderer.post_pass_count(), 2);
    headless.render(&grey).unwrap();
    let g = headless.read_output().unwrap();
    assert!(g
        .chunks_exact(4)
        .all(|p| p[0].abs_diff(p[1]) <= 1 && p[1].abs_diff(p[2]) <= 1));
    assert!(colour.chunks_exact(4).any(|p| p[0].abs_diff(p[2]) > 20));

    headless.update_scene(&fxaa).unwrap();
    headless.render(&fxaa).unwrap();
    let f = headless.read_output().unwrap();
    // FXAA moves some pixels (edges) and leaves most (flat areas) as they were.
    let changed = colour
        .chunks_exact(4)
        .zip(f.chunks_exact(4))
        .filter(|(a, b)| (0..3).any(|c| a[c].abs_diff(b[c]) > 2))
        .count();
    let n = colour.len() / 4;
    assert!(
        changed > 0 && changed < n / 2,
        "{changed} of {n} pixels changed"
    );

    headless.update_scene(&both).unwrap();
    assert_eq!(headless.renderer.post_pass_count(), 3);
    headless.update_scene(&plain).unwrap();
    assert_eq!(headless.renderer.post_pass_count(), 1);
    drop(headless);
    gpu.finish();
}

#[test]
fn split_view_draws_each_half_with_its_technique() {
    let gpu = Gpu::open();
    let pom = presets::by_name("pom").unwrap();
    let mut normal = pom.clone();
    normal.set_technique(Technique::Normal);
    let mut split = pom.clone();
    split.settings.split = Some(Technique::Normal);
    let (w, h) = (64u32, 48u32);
    let a = render(&gpu, &pom, w, h);
    let b = render(&gpu, &normal, w, h);
    let s = render(&gpu, &split, w, h);
    for y in 0..h {
        for x in 0..w {
            let i = ((y * w + x) * 4) as usize;
            let expected = if x < w / 2 { &a.hdr } else { &b.hdr };
            assert_eq!(&s.hdr[i..i + 4], &expected[i..i + 4], "pixel ({x}, {y})");
        }
    }
    // And the halves really differ, so the comparison above could fail.
    assert!(a.max_diff(&b) > 0.01);
    gpu.finish();
}

/// Techniques whose derived maps differ (maxmip's hierarchy, cone's cone map, packed-maxmip's
/// packed bounds) share a split view: each half is what its technique draws alone, and the
/// validation layer sees every binding in the form its shader reads it.
#[test]
fn split_views_of_techniques_with_different_derived_maps_draw_both_halves() {
    let gpu = Gpu::open();
    let (w, h) = (64u32, 48u32);
    for (left, right) in [
        (Technique::MaxMip, Technique::PackedMaxMip),
        (Technique::PackedMaxMip, Technique::Cone),
    ] {
        let mut a = presets::by_name("pom").unwrap();
        a.set_technique(left);
        let mut b = a.clone();
        b.set_technique(right);
        let mut split = a.clone();
        split.settings.split = Some(right);
        let (a, b, s) = (
            render(&gpu, &a, w, h),
            render(&gpu, &b, w, h),
            render(&gpu, &split, w, h),
        );
        for y in 0..h {
            for x in 0..w {
                let i = ((y * w + x) * 4) as usize;
                let expected = if x < w / 2 { &a.hdr } else { &b.hdr };
                assert_eq!(
                    &s.hdr[i..i + 4],
                    &expected[i..i + 4],
                    "{} | {}: pixel ({x}, {y})",
                    left.name(),
                    right.name()
                );
            }
        }
    }
    gpu.finish();
}
