//! The benchmark's results and their files: `results.json` (schema in docs/bench-format.md),
//! `results.csv` and `report.md`.

use super::cost::SampleCost;
use super::metrics::TexelError;
use super::stats::TimeStats;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// One technique, at one setting, at one view.
#[derive(Clone, Debug, Serialize)]
pub struct BenchResult {
    pub technique: String,
    /// The texture set measured: a generated set's name or a file set's folder.
    pub textures: String,
    pub view_deg: f64,
    /// The parameters that define this point (layer counts, binary steps, tessellation factor).
    pub settings: BTreeMap<String, f64>,
    /// Scene pass GPU time per frame, ms.
    pub gpu_ms: TimeStats,
    /// Post pass (tone map) GPU time per frame, ms.
    pub post_ms: TimeStats,
    /// Fragment shader invocations of the scene pass (pipeline statistics), if counted.
    pub fragments: Option<u64>,
    /// Median scene time divided by the fragment count.
    pub ns_per_fragment: Option<f64>,
    /// Height-map reads per covered pixel (mean, p95, max) and the share of covered pixels where a
    /// loop hit its iteration cap: the device-independent cost.
    pub samples_per_pixel: SampleCost,
    pub uv_error_texels: TexelError,
    pub over_1_texel: f64,
    pub coverage_mismatch: f64,
    /// RMSE of the tone-mapped picture against the `reference` technique's, in [0, 1].
    pub image_rmse: Option<f64>,
    /// Mean FLIP error of the picture against the reference's, in [0, 1].
    pub image_flip: Option<f64>,
    /// Pixels where both the technique and the exact surface hit.
    pub compared_pixels: usize,
    /// The picture and the error heat map, relative to the output folder.
    pub picture: String,
    pub error_map: String,
    /// The heat map of height-map reads per pixel, relative to the output folder.
    pub cost_map: String,
}

/// The whole run.
#[derive(Clone, Debug, Serialize)]
pub struct BenchReport {
    pub tool: String,
    pub device: String,
    pub driver: String,
    pub api: String,
    pub size: [u32; 2],
    pub frames: u32,
    pub warmup: u32,
    pub scene: String,
    pub texture: String,
    pub texture_size: [u32; 2],
    pub height_scale: f64,
    pub wall_seconds: f64,
    pub results: Vec<BenchResult>,
}

fn settings_text(settings: &BTreeMap<String, f64>) -> String {
    settings
        .iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect::<Vec<_>>()
        .join(" ")
}

impl BenchReport {
    pub fn write_json(&self, path: &Path) -> Result<(), String> {
        let text = serde_json::to_string_pretty(self).map_err(|e| e.to_string())?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }

    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        let mut out = String::from(
            "technique,textures,view_deg,settings,gpu_ms_median,gpu_ms_min,gpu_ms_p90,gpu_ms_max,post_ms_median,fragments,ns_per_fragment,samples_mean,samples_p95,samples_max,cap_hits,texel_error_mean,texel_error_p95,texel_error_max,over_1_texel,coverage_mismatch,image_rmse,image_flip\n",
        );
        for r in &self.results {
            let opt = |v: Option<f64>| v.map(|v| format!("{v}")).unwrap_or_default();
            writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.technique,
                r.textures,
                r.view_deg,
                settings_text(&r.settings),
                r.gpu_ms.median,
                r.gpu_ms.min,
                r.gpu_ms.p90,
                r.gpu_ms.max,
                r.post_ms.median,
                r.fragments.map(|f| f.to_string()).unwrap_or_default(),
                opt(r.ns_per_fragment),
                r.samples_per_pixel.mean,
                r.samples_per_pixel.p95,
                r.samples_per_pixel.max,
                r.samples_per_pixel.cap_hits,
                r.uv_error_texels.mean,
                r.uv_error_texels.p95,
                r.uv_error_texels.max,
                r.over_1_texel,
                r.coverage_mismatch,
                opt(r.image_rmse),
                opt(r.image_flip),
            )
            .unwrap();
        }
        std::fs::write(path, out).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }

    /// The table of `report.md`, also printed at the end of a run.
    pub fn table(&self) -> String {
        let mut out = String::from(
            "| technique | textures | view | settings | GPU ms (median) | p90 | ns/fragment | samples/pixel mean | p95 | max | cap hits | texel error mean | p95 | > 1 texel | coverage mismatch | image RMSE | FLIP |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        );
        for r in &self.results {
            writeln!(
                out,
                "| {} | {} | {} | {} | {:.3} | {:.3} | {} | {:.1} | {:.0} | {:.0} | {:.2}% | {:.3} | {:.3} | {:.1}% | {:.2}% | {} | {} |",
                r.technique,
                r.textures,
                r.view_deg,
                settings_text(&r.settings),
                r.gpu_ms.median,
                r.gpu_ms.p90,
                r.ns_per_fragment
                    .map(|v| format!("{v:.1}"))
                    .unwrap_or_else(|| "-".into()),
                r.samples_per_pixel.mean,
                r.samples_per_pixel.p95,
                r.samples_per_pixel.max,
                100.0 * r.samples_per_pixel.cap_hits,
                r.uv_error_texels.mean,
                r.uv_error_texels.p95,
                100.0 * r.over_1_texel,
                100.0 * r.coverage_mismatch,
                r.image_rmse
                    .map(|v| format!("{v:.4}"))
                    .unwrap_or_else(|| "-".into()),
                r.image_flip
                    .map(|v| format!("{v:.4}"))
                    .unwrap_or_else(|| "-".into()),
            )
            .unwrap();
        }
        out
    }

    pub fn write_markdown(&self, path: &Path) -> Result<(), String> {
        let mut out = String::new();
        writeln!(out, "# tmtechs benchmark\n").unwrap();
        writeln!(
            out,
            "Device **{}**, driver {}, Vulkan {}. {}x{} pixels, {} frames after {} warm-up frames. \
             Scene: {}, texture {} ({}x{}), height scale {}. Wall time {:.1} s.\n",
            self.device,
            self.driver,
            self.api,
            self.size[0],
            self.size[1],
            self.frames,
            self.warmup,
            self.scene,
            self.texture,
            self.texture_size[0],
            self.texture_size[1],
            self.height_scale,
            self.wall_seconds
        )
        .unwrap();
        writeln!(
            out,
            "GPU ms is the scene pass (timestamp queries), the median over the measured frames. \
             Texel error is `|uv - uv_exact| * texture size` against the exact ray/bilinear \
             height-field intersection, over the pixels both cover; `> 1 texel` is the share of \
             those pixels more than one texel off. Image RMSE is against the `reference` \
             technique's picture (tone-mapped, [0, 1]); FLIP is NVIDIA's perceptual difference (mean, \
             [0, 1]) against the same picture.\n"
        )
        .unwrap();
        writeln!(out, "![error against time](error_vs_time.png)\n").unwrap();
        writeln!(
            out,
            "![error against height-map reads per pixel](error_vs_samples.png)\n"
        )
        .unwrap();
        out.push_str(&self.table());
        std::fs::write(path, out).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}
