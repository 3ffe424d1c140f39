//! The tuner's measurements of one material on its plane (docs/tuning.md): every candidate's
//! texture coordinates at every tuning view against the exact oracle, each pixel's error put into
//! the band of that pixel's own view angle (the angle `auto` switches on), a band's error the
//! worst of the views' means there, then every
//! candidate's GPU time at each band's middle view in interleaved rounds, as the benchmark takes
//! it (`timing::rounds`).

use super::TuneConfig;
use crate::bench::metrics::uv_errors;
use crate::bench::run::{view_camera, BenchError};
use crate::bench::timers::Timers;
use crate::bench::timing::rounds::{run_rounds, RoundPlan};
use crate::bench::timing::stats::TimeStats;
use crate::bench::truth::ground_truth::MeasuredPlane;
use crate::model::camera::Camera;
use crate::model::tuning::{BandMeasure, Candidate, Config, TIME_TIE};
use crate::model::Scene;
use crate::render::headless::Headless;
use crate::vk::Device;
use std::cell::Cell;
use std::sync::Arc;
use std::time::Instant;

/// Per band, the sums the band's mean and share over one texel come from.
#[derive(Clone, Copy, Default)]
struct BandSums {
    error: f64,
    over: u64,
    pixels: u64,
}

/// A view's band counts only with at least this many of its pixels in it: fewer are too few for
/// their mean to say anything of the band.
const MIN_BAND_PIXELS: u64 = 50;

/// The band of each pixel of `camera`'s picture of the plane (y = 0, normal +Y): its view angle
/// from the normal over `band_deg`, the last band open; `None` off the plane.
pub fn pixel_bands(camera: &Camera, config: &TuneConfig) -> Vec<Option<usize>> {
    let (w, h) = (config.width, config.height);
    let eye = camera.eye.as_dvec3();
    let band_deg = config.band_deg();
    let mut bands = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let ray = camera.pixel_ray(x, y, w, h);
            bands.push((ray.y < 0.0 && eye.y > 0.0).then(|| {
                let hit = eye + ray * (-eye.y / ray.y);
                let angle = (eye - hit)
                    .normalize()
                    .y
                    .clamp(-1.0, 1.0)
                    .acos()
                    .to_degrees();
                ((angle / band_deg) as usize).min(config.bands - 1)
            }));
        }
    }
    bands
}

/// Every candidate's error per band: one measuring frame per candidate and tuning view.
pub fn band_errors(
    device: &Arc<Device>,
    config: &TuneConfig,
    plane: &MeasuredPlane,
    scenes: &[Scene],
    label: &str,
) -> Result<Vec<Vec<BandMeasure>>, BenchError> {
    let (w, h) = (config.width, config.height);
    let cameras: Vec<Camera> = config
        .views_deg
        .iter()
        .map(|v| view_camera(&scenes[0].camera, *v))
        .collect();
    let exact: Vec<_> = cameras.iter().map(|c| plane.exact(c, w, h)).collect();
    let bands: Vec<_> = cameras.iter().map(|c| pixel_bands(c, config)).collect();
    let progress = crate::progress::bar(scenes.len() * cameras.len(), "");
    progress.set_message(format!("{label}: error of every candidate"));
    let mut all = Vec::new();
    for scene in scenes {
        let mut scene = scene.clone();
        let mut measuring = Headless::new(device, &scene, w, h, true)?;
        let mut worst = vec![BandMeasure::default(); config.bands];
        for (view, camera) in cameras.iter().enumerate() {
            let mut sums = vec![BandSums::default(); config.bands];
            scene.camera = *camera;
            measuring.render(&scene)?;
            let measured = measuring.read_measure()?.expect("a measuring renderer");
            let uv: Vec<[f32; 2]> = measured.iter().map(|m| m.uv).collect();
            let (per_pixel, _) = uv_errors(&uv, &exact[view], plane.texture_size);
            for (error, band) in per_pixel.iter().zip(&bands[view]) {
                if let (Some(b), true) = (band, error.is_finite()) {
                    sums[*b].error += error;
                    sums[*b].over += u64::from(*error > 1.0);
                    sums[*b].pixels += 1;
                }
            }
            for (band, s) in worst.iter_mut().zip(&sums) {
                *band = worse(band, s);
            }
            progress.inc(1);
        }
        all.push(worst);
    }
    progress.finish_and_clear();
    Ok(all)
}

/// A band's measure with one more view's pixels in it: the larger mean and share over one texel
/// of the views with `MIN_BAND_PIXELS` there (so a budget met in a band is met at each of those
/// views, not only on their pooled pixels), and their pixels counted.
fn worse(band: &BandMeasure, s: &BandSums) -> BandMeasure {
    if s.pixels < MIN_BAND_PIXELS {
        return *band;
    }
    let pixels = band.pixels + s.pixels;
    let (mean, over) = (s.error / s.pixels as f64, s.over as f64 / s.pixels as f64);
    let counted = band.mean_texels.is_finite();
    BandMeasure {
        mean_texels: if counted {
            band.mean_texels.max(mean)
        } else {
            mean
        },
        over_1_texel: if counted {
            band.over_1_texel.max(over)
        } else {
            over
        },
        pixels,
        gpu_ms: 0.0,
        gpu_ms_ci95: None,
    }
}

/// A candidate's GPU milliseconds in a band: the median and its 95% interval, if known.
pub type BandTime = (f64, Option<[f64; 2]>);

/// Every candidate's GPU ms per band, at the band's middle view, in interleaved rounds (row
/// `c * bands + b` is candidate `c` in band `b`), each timed beside normal mapping (candidate 0)
/// in the same band and taken as normal mapping's median times its ratio to it (the ratio's
/// interval likewise); 0 where the device gives no timestamps.
pub fn band_times(
    device: &Arc<Device>,
    config: &TuneConfig,
    scenes: &[Scene],
) -> Result<Vec<Vec<BandTime>>, BenchError> {
    let (w, h) = (config.width, config.height);
    let bands = config.bands;
    let cameras: Vec<Camera> = (0..bands)
        .map(|b| view_camera(&scenes[0].camera, config.band_middle(b)))
        .collect();
    let rows = scenes.len() * bands;
    let mut scenes = scenes.to_vec();
    let mut timers = Timers::new(device, &scenes, (w, h), false, config.fresh_renderers)?;
    // The round the rounds are in (0: the warm-up frames), for the renderers it draws with.
    let round = Cell::new(0u32);
    let mut frames = |row: usize, count: u32| -> Result<Vec<f64>, BenchError> {
        let (c, b) = (row / bands, row % bands);
        scenes[c].camera = cameras[b];
        let timer = timers.for_round(c, &scenes[c], round.get())?;
        let mut ms = Vec::new();
        for _ in 0..count {
            if let Some(t) = timer.render(&scenes[c])? {
                ms.push(t.scene_ms);
            }
        }
        Ok(ms)
    };
    for row in 0..rows {
        frames(row, config.warmup)?;
    }
    let plan = RoundPlan {
        frames_per_visit: 3,
        min_frames: config.frames,
        target_half_width: TIME_TIE,
        max_seconds: config.max_seconds,
        seed: 1,
    };
    // Every candidate beside normal mapping (candidate 0) at the same band, so that what slows a
    // round slows both.
    let baselines: Vec<Option<usize>> = (0..rows)
        .map(|row| (row >= bands).then_some(row % bands))
        .collect();
    let start = Instant::now();
    let (times, _) = run_rounds(
        &baselines,
        &plan,
        |row, count| {
            frames(row, 1)?;
            frames(row, count)
        },
        || start.elapsed().as_secs_f64(),
        |finished, _| round.set(finished),
    )?;
    let stats = |s: &[f64]| -> BandTime {
        TimeStats::of(s).map_or((0.0, None), |t| (t.median, t.median_ci95))
    };
    // Milliseconds as normal mapping's median times the row's ratio to it.
    Ok((0..scenes.len())
        .map(|c| {
            (0..bands)
                .map(|b| {
                    let (base, base_ci) = stats(&times.ms[b]);
                    if c == 0 {
                        return (base, base_ci);
                    }
                    let (ratio, ci) = stats(&times.ratios[c * bands + b]);
                    (
                        base * ratio,
                        ci.map(|[low, high]| [base * low, base * high]),
                    )
                })
                .collect()
        })
        .collect())
}

/// The candidates with their errors and times.
pub fn candidates_measured(
    configs: &[Config],
    errors: Vec<Vec<BandMeasure>>,
    times: &[Vec<BandTime>],
) -> Vec<Candidate> {
    configs
        .iter()
        .zip(errors)
        .zip(times)
        .map(|((config, mut bands), ms)| {
            for (band, (t, ci)) in bands.iter_mut().zip(ms) {
                (band.gpu_ms, band.gpu_ms_ci95) = (*t, *ci);
            }
            Candidate {
                config: *config,
                bands,
            }
        })
        .collect()
}
