//! `tmtechs render`: one frame to a PNG, with the per-pixel uv and the error map on request.

use super::check_validation;
use super::parse_size;
use super::scene_args::load_scene_args;
use super::Global;
use super::SceneArgs;
use crate::bench::metrics;
use crate::bench::report::outputs;
use crate::bench::truth::ground_truth::MeasuredPlane;
use crate::render::headless::Headless;
use anyhow::{anyhow, Context, Result};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Output size in pixels.
    #[arg(long, default_value = "640x480", value_parser = parse_size)]
    pub size: (u32, u32),
    /// The PNG file to write.
    #[arg(long, default_value = "render.png")]
    pub out: PathBuf,
    /// Also write the final texture coordinate of every pixel (RG32F, NaN where no surface).
    #[arg(long, value_name = "FILE.exr")]
    pub uv_out: Option<PathBuf>,
    /// Also write a heat map of the texel error against the exact oracle (plane scenes).
    #[arg(long, value_name = "FILE.png")]
    pub error_out: Option<PathBuf>,
}

pub fn render(global: &Global, args: RenderArgs) -> Result<()> {
    let start = Instant::now();
    let mut scene = load_scene_args(&args.scene)?;
    let device = crate::gpu::open(global.validate, global.device.as_deref())?;
    let counts = device.instance.validation_counts();
    super::tune::resolve_auto(global, &device, &mut scene)?;
    let (w, h) = args.size;
    let measure = args.uv_out.is_some() || args.error_out.is_some();
    let mut headless = Headless::new(&device, &scene, w, h, measure)?;
    let timings = headless.render(&scene)?;
    let pixels = headless.read_output()?;
    image::save_buffer(&args.out, &pixels, w, h, image::ColorType::Rgba8)
        .with_context(|| format!("cannot write {}", args.out.display()))?;
    if measure {
        let uv = headless
            .read_uv()?
            .expect("measuring renderer has a uv target");
        if let Some(path) = &args.uv_out {
            outputs::write_uv_exr(path, &uv, w, h).map_err(|e| anyhow!(e))?;
        }
        if let Some(path) = &args.error_out {
            let max_size = device.physical.limits.max_image_dimension2_d;
            let plane = MeasuredPlane::of_scene(&scene, max_size)
                .map_err(|e| anyhow!("--error-out: {e}"))?;
            let exact = plane.exact(&scene.camera, w, h);
            let (per_pixel, errors) = metrics::uv_errors(&uv, &exact, plane.texture_size);
            let mismatch: Vec<bool> = uv
                .iter()
                .zip(&exact)
                .map(|(m, e)| m[0].is_finite() != e.is_some())
                .collect();
            outputs::write_error_map(path, &per_pixel, &mismatch, w, h).map_err(|e| anyhow!(e))?;
            println!(
                "texel error mean {:.3}, p95 {:.3}, max {:.3}; {:.2}% over one texel; coverage mismatch {:.2}%",
                errors.texels.mean,
                errors.texels.p95,
                errors.texels.max,
                100.0 * errors.over_1_texel,
                100.0 * errors.coverage_mismatch
            );
        }
    }
    let gpu = timings
        .map(|t| {
            let triangles = t
                .primitives
                .map(|n| format!(", {n} triangles"))
                .unwrap_or_default();
            format!(
                ", GPU scene {:.3} ms + post {:.3} ms{triangles}",
                t.scene_ms, t.post_ms
            )
        })
        .unwrap_or_default();
    drop(headless);
    drop(device);
    println!(
        "wrote {} ({w}x{h}, {}{gpu}, {:.2} s)",
        args.out.display(),
        scene.source,
        start.elapsed().as_secs_f64()
    );
    check_validation(counts)
}
