//! The benchmark's results and their files: `results.json` (schema in docs/bench-format.md),
//! `results.csv` and `report.md`.

pub mod chart;
mod compression;
mod csv;
pub mod font;
pub mod html;
pub mod outputs;
pub mod shimmer_chart;
mod temporal;

use crate::bench::metrics::cost::SampleCost;
use crate::bench::metrics::TexelError;
use crate::bench::timing::rounds::{Quantity, RoundsSummary};
use crate::bench::timing::stats::TimeStats;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// Which error a row has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// A plane: texture coordinates against the exact oracle (and the picture against the
    /// reference technique's).
    #[default]
    UvOracle,
    /// Any other scene: the picture against the same scene and view drawn with the reference
    /// technique (RMSE, FLIP); no texel error.
    ImageVsReference,
}

impl ErrorKind {
    /// How the tables name it.
    pub fn label(self) -> &'static str {
        match self {
            ErrorKind::UvOracle => "uv oracle",
            ErrorKind::ImageVsReference => "image vs reference",
        }
    }
}

/// One material's share of a row (scene benchmark): the pixels that show it in the reference
/// picture, the image error over them, and the GPU time of its draws.
#[derive(Clone, Debug, Serialize)]
pub struct MaterialResult {
    /// The scene material's name, or `(others)` for every material without a height map.
    pub material: String,
    /// Its lighting model (`phong`, `metallic_roughness`); `None` for `(others)`.
    pub shading: Option<String>,
    /// Pixels the reference picture shows it on (its material-id output).
    pub pixels: usize,
    /// RMSE over those pixels, in [0, 1].
    pub image_rmse: Option<f64>,
    /// Mean FLIP over those pixels.
    pub image_flip: Option<f64>,
    /// Height-map reads per pixel of this material in the technique's own picture.
    pub samples_mean: f64,
    /// GPU time of its draws per frame (timestamps around them), ms; `None` without timestamps.
    pub gpu_ms: Option<TimeStats>,
    /// With block-compressed maps: the mean FLIP over its pixels against the scene drawn
    /// uncompressed, and its textures' GPU memory drawn and uncompressed (docs/textures.md).
    pub compression: Option<CompressionCost>,
}

/// One technique, at one setting, at one view.
#[derive(Clone, Debug, Serialize)]
pub struct BenchResult {
    pub technique: String,
    /// The texture set measured: a generated set's name or a file set's folder.
    pub textures: String,
    /// The view's name: `45deg` for the plane's angles, a `<view>`'s name or `camera`.
    pub view: String,
    /// Degrees from the plane's normal; `null` (NaN) for a named view of a scene.
    pub view_deg: f64,
    /// Which error this row has.
    pub error: ErrorKind,
    /// The parameters that define this point (layer counts, binary steps, tessellation factor).
    pub settings: BTreeMap<String, f64>,
    /// In a sweep, the parameter this row's series varies; `None` outside sweeps.
    pub swept: Option<String>,
    /// Scene pass GPU time per frame, ms.
    pub gpu_ms: TimeStats,
    /// With `--without-maps`: the same row's scene pass without the maps' reads
    /// (`settings.map_reads` false), timed in the same rounds; `None` otherwise.
    pub gpu_ms_without_maps: Option<TimeStats>,
    /// `gpu_ratio`'s median where the baseline is normal mapping (the run has it at the row's
    /// texture set and view; 1 for normal mapping itself), null otherwise.
    pub gpu_ms_over_normal: Option<f64>,
    /// The scene pass's time over the baseline's (`ratio_baseline`) timed next to it in the same
    /// visits, frame by frame; all 1 for the baseline itself; `None` for a row without a baseline.
    pub gpu_ratio: Option<TimeStats>,
    /// The row `gpu_ratio` is over: its technique and settings (`normal`).
    pub ratio_baseline: Option<String>,
    /// Whether the median interval of `converged_on`'s quantity reached the target half-width
    /// (with enough frames), and `gpu_ms_without_maps`'s too where there is one; a row that did
    /// not is marked in every output.
    pub converged: bool,
    /// What `converged` judges: `ratio` (`gpu_ratio`) for a row with a baseline, `ms` (`gpu_ms`)
    /// for one without.
    pub converged_on: Quantity,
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
    /// RMSE of the tone-mapped picture against the image reference's (`run::image_reference`:
    /// `maxmip`, else `reference`), in [0, 1].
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
    /// The FLIP heat map against the reference's picture, when there is one.
    pub flip_map: Option<String>,
    /// Per material (scene benchmark): each height-mapped material, then `(others)`.
    pub materials: Vec<MaterialResult>,
    /// `auto`'s rows and the fixed configuration compared with it: the budget, whether the view
    /// was held out of the tuning, whether the error met the budget (docs/tuning.md).
    pub tuned: Option<TunedRow>,
    /// A row drawn with block-compressed maps: what compression adds (docs/textures.md).
    pub compression: Option<CompressionCost>,
}

/// What block compression (`texture_compression="bc"`) adds to a row, against the same scene drawn
/// uncompressed.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct CompressionCost {
    /// Mean distance in texels of the row's uv from the uncompressed surface's exact uv (plane
    /// runs; the row's own error is against the decoded surface's).
    pub uv_error_texels: Option<f64>,
    /// Share of the compared pixels more than one texel from it.
    pub over_1_texel: Option<f64>,
    /// Mean FLIP of the picture against the same technique's, setting's and view's picture drawn
    /// uncompressed; `None` where that picture was not drawn.
    pub flip: Option<f64>,
    /// The texture memory the maps take on the GPU compressed, and uncompressed (plane runs).
    pub texture_bytes: Option<u64>,
    pub uncompressed_texture_bytes: Option<u64>,
}

/// A tuned row's part of the results: `auto` or the fixed configuration it is compared with.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TunedRow {
    /// `auto` or `fixed`.
    pub role: &'static str,
    pub budget_texels: f64,
    pub budget_over_1_texel: Option<f64>,
    /// Whether the view was not one of the tuning's views.
    pub held_out: bool,
    /// Whether the row's measured mean error (and share over one texel) met the budget.
    pub met: bool,
}

/// The whole run.
#[derive(Clone, Debug, Serialize)]
pub struct BenchReport {
    pub tool: String,
    /// The source commit (`crate::provenance::commit`) and the command line that made the run.
    pub commit: String,
    pub command: String,
    /// The day the run was made, UTC, `YYYY-MM-DD`.
    pub date: String,
    pub device: String,
    pub driver: String,
    pub api: String,
    pub size: [u32; 2],
    pub frames: u32,
    pub warmup: u32,
    pub scene: String,
    /// The command line's `--set` assignments, in order, as applied to the scene: what a row's
    /// settings leave out (they hold the fields the benchmark sets, e.g. not `secant_steps`).
    pub sets: Vec<String>,
    pub texture: String,
    pub texture_size: [u32; 2],
    pub height_scale: f64,
    /// The anisotropy the colour, normal, specular and AO maps were filtered with: the scene's
    /// `settings.anisotropy` as the device takes it (1 without the feature). On llvmpipe these
    /// reads are most of a frame at grazing views (docs/techniques.md, "What a frame costs").
    pub anisotropy: f32,
    /// The scene's `settings.map_reads`: false when the maps were not read and every time leaves
    /// their reads and filtering out (the `+uv` permutation), so that it is the search's.
    pub map_reads: bool,
    /// The maps a plane run measured at the level its views resolve (`bench::view_level`); empty
    /// where every map was measured as it is.
    pub reduced_maps: Vec<crate::bench::view_level::ReducedMap>,
    pub wall_seconds: f64,
    /// The most resident memory the process had held by the end of the run (`None` where the
    /// system does not say).
    pub peak_resident_bytes: Option<u64>,
    /// How the timing rounds ran and why they stopped.
    pub rounds: RoundsSummary,
    pub results: Vec<BenchResult>,
    /// With a camera path (`bench --path`): each setting's shimmer along it.
    pub temporal: Vec<crate::bench::temporal::TemporalResult>,
}

/// A Markdown table of `columns` and one line per row of cells.
pub(crate) fn markdown_table<R: AsRef<[String]>>(
    columns: &[&str],
    rows: impl IntoIterator<Item = R>,
) -> String {
    let mut out = format!(
        "| {} |\n|{}\n",
        columns.join(" | "),
        "---|".repeat(columns.len())
    );
    for cells in rows {
        writeln!(out, "| {} |", cells.as_ref().join(" | ")).unwrap();
    }
    out
}

pub(crate) fn settings_text(settings: &BTreeMap<String, f64>) -> String {
    settings
        .iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// `"1.23%"`, or `"-"` without an interval.
fn half_width_text(t: &TimeStats) -> String {
    t.ci_half_width()
        .map(|h| format!("{:.2}%", 100.0 * h))
        .unwrap_or_else(|| "-".into())
}

/// The mark of a row whose interval did not reach the target, in the table and report.
pub const NOT_CONVERGED: &str = "not converged";

impl BenchReport {
    pub fn write_json(&self, path: &Path) -> Result<(), String> {
        let text = serde_json::to_string_pretty(self).map_err(|e| e.to_string())?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }

    /// The column names of `table`, also the columns of report.html's table.
    pub const TABLE_COLUMNS: [&'static str; 24] = [
        "technique",
        "textures",
        "view",
        "error against",
        "settings",
        "GPU ms (median)",
        "95% interval",
        "p90",
        "spread",
        "ns/fragment",
        "samples/pixel mean",
        "p95",
        "max",
        "lockstep 8",
        "cap hits",
        "texel error mean",
        "p95",
        "> 1 texel",
        "coverage mismatch",
        "image RMSE",
        "FLIP",
        "GPU ms without maps",
        "x normal",
        "x baseline (95% interval)",
    ];

    /// Each row of the table as its cells' text, in `TABLE_COLUMNS` order.
    pub fn table_cells(&self) -> Vec<[String; 24]> {
        let dash = |v: Option<String>| v.unwrap_or_else(|| "-".into());
        self.results
            .iter()
            .map(|r| {
                let mark = |judged: Quantity| match r.converged || r.converged_on != judged {
                    true => String::new(),
                    false => format!(" {NOT_CONVERGED}"),
                };
                let interval = format!("±{}{}", half_width_text(&r.gpu_ms), mark(Quantity::Ms));
                // An image-error row has no texel error: its cells say so rather than 0.
                let texels = |text: String| match r.error {
                    ErrorKind::UvOracle => text,
                    ErrorKind::ImageVsReference => "-".to_string(),
                };
                [
                    r.technique.clone(),
                    r.textures.clone(),
                    r.view.clone(),
                    r.error.label().into(),
                    settings_text(&r.settings),
                    format!("{:.3}", r.gpu_ms.median),
                    interval,
                    format!("{:.3}", r.gpu_ms.p90),
                    format!("{:.1}%", 100.0 * r.gpu_ms.spread),
                    dash(r.ns_per_fragment.map(|v| format!("{v:.1}"))),
                    format!("{:.1}", r.samples_per_pixel.mean),
                    format!("{:.0}", r.samples_per_pixel.p95),
                    format!("{:.0}", r.samples_per_pixel.max),
                    format!("{:.1}", r.samples_per_pixel.lockstep_8),
                    format!("{:.2}%", 100.0 * r.samples_per_pixel.cap_hits),
                    texels(format!("{:.3}", r.uv_error_texels.mean)),
                    texels(format!("{:.3}", r.uv_error_texels.p95)),
                    texels(format!("{:.1}%", 100.0 * r.over_1_texel)),
                    texels(format!("{:.2}%", 100.0 * r.coverage_mismatch)),
                    dash(r.image_rmse.map(|v| format!("{v:.4}"))),
                    dash(r.image_flip.map(|v| format!("{v:.4}"))),
                    dash(
                        r.gpu_ms_without_maps
                            .as_ref()
                            .map(|t| format!("{:.3}", t.median)),
                    ),
                    dash(r.gpu_ms_over_normal.map(|x| format!("x{x:.2}"))),
                    dash(r.gpu_ratio.as_ref().map(|t| {
                        let base = r.ratio_baseline.as_deref().unwrap_or_default();
                        let hw = half_width_text(t);
                        format!("x{:.3} ±{hw} of {base}{}", t.median, mark(Quantity::Ratio))
                    })),
                ]
            })
            .collect()
    }

    /// Where the run comes from: the command, the commit and the day.
    pub fn provenance(&self) -> String {
        format!(
            "Made by `{}` at commit {} on {} (UTC).",
            self.command, self.commit, self.date
        )
    }

    /// The run in one sentence: device, size, scene and what was measured, wall time.
    pub fn header(&self) -> String {
        let subject = match self.texture_size {
            [0, 0] => format!("Scene: {}, {}", self.scene, self.texture),
            [tw, th] => format!(
                "Scene: {}, texture {} ({tw}x{th}), height scale {}",
                self.scene, self.texture, self.height_scale
            ),
        };
        let sets = if self.sets.is_empty() {
            String::new()
        } else {
            format!(" With --set {}.", self.sets.join(", "))
        };
        let maps = if self.map_reads && self.timed_without_maps() {
            format!(
                "maps filtered with anisotropy {}, and each row timed again without reading them \
                 (--without-maps)",
                self.anisotropy
            )
        } else if self.map_reads {
            format!("maps filtered with anisotropy {}", self.anisotropy)
        } else {
            "maps not read (settings.map_reads false: the times leave their reads out)".to_string()
        };
        format!(
            "Device {}, driver {}, Vulkan {}. {}x{} pixels, {maps}. {subject}.{sets}{} Wall time \
             {:.1} s{}.",
            self.device,
            self.driver,
            self.api,
            self.size[0],
            self.size[1],
            self.reduced_text(),
            self.wall_seconds,
            self.peak_resident_bytes.map_or(String::new(), |b| format!(
                ", peak resident memory {:.0} MiB",
                b as f64 / 1048576.0
            ))
        )
    }

    /// What the run reduced, in a sentence (empty if nothing).
    fn reduced_text(&self) -> String {
        if self.reduced_maps.is_empty() {
            return String::new();
        }
        let maps: Vec<String> = self
            .reduced_maps
            .iter()
            .map(|m| {
                let ([w, h], [mw, mh]) = (m.size, m.measured);
                format!("{} {} {w}x{h} at {mw}x{mh}", m.role, m.file)
            })
            .collect();
        format!(
            " Maps measured at the level the views resolve (at least {} texels across every \
             pixel's footprint; `--full-maps` measures them whole): {}.",
            crate::bench::view_level::MIN_TEXELS_PER_PIXEL,
            maps.join(", ")
        )
    }

    /// The views of the rows, in the order they first appear.
    pub fn views(&self) -> Vec<String> {
        let mut views: Vec<String> = Vec::new();
        for r in &self.results {
            if !views.contains(&r.view) {
                views.push(r.view.clone());
            }
        }
        views
    }

    /// The columns of the per-material table (scene runs), in report.md and report.html.
    pub const MATERIAL_COLUMNS: [&'static str; 10] = [
        "technique",
        "view",
        "settings",
        "material",
        "pixels",
        "GPU ms (median)",
        "share of pass",
        "samples/pixel mean",
        "image RMSE",
        "FLIP",
    ];

    /// Each row's materials as the per-material table's cells, in `MATERIAL_COLUMNS` order.
    pub fn material_cells(&self) -> Vec<[String; 10]> {
        let dash = |v: Option<String>| v.unwrap_or_else(|| "-".into());
        let mut rows = Vec::new();
        for r in &self.results {
            for m in &r.materials {
                let ms = m.gpu_ms.as_ref().map(|t| t.median);
                let share = ms
                    .filter(|_| r.gpu_ms.median > 0.0)
                    .map(|ms| format!("{:.0}%", 100.0 * ms / r.gpu_ms.median));
                rows.push([
                    r.technique.clone(),
                    r.view.clone(),
                    settings_text(&r.settings),
                    m.material.clone(),
                    m.pixels.to_string(),
                    dash(ms.map(|v| format!("{v:.3}"))),
                    dash(share),
                    format!("{:.1}", m.samples_mean),
                    dash(m.image_rmse.map(|v| format!("{v:.4}"))),
                    dash(m.image_flip.map(|v| format!("{v:.4}"))),
                ]);
            }
        }
        rows
    }

    /// The per-material table of `report.md` (empty when no row has materials).
    pub fn material_table(&self) -> String {
        let cells = self.material_cells();
        if cells.is_empty() {
            return String::new();
        }
        markdown_table(&Self::MATERIAL_COLUMNS, cells)
    }

    /// The table of `report.md`, also printed at the end of a run.
    pub fn table(&self) -> String {
        markdown_table(&Self::TABLE_COLUMNS, self.table_cells())
    }

    /// What the rounds did, one paragraph: how many ran, why they stopped, which rows converged
    /// and on what.
    pub fn rounds_text(&self) -> String {
        let r = &self.rounds;
        let mut text = format!(
            "Timing: {} interleaved rounds in {:.1} s ({} frames per row per round, order shuffled \
             with seed {}; a row leaves the rounds once converged), after {} warm-up frames per \
             row; stopped because {}. {} of {} rows converged (95% interval of the median within \
             ±{}% of it, with at least {} frames; time cap {} s): {} on their ratio to a baseline \
             timed next to them in each visit, {} on their milliseconds.",
            r.rounds,
            r.seconds,
            r.frames_per_visit,
            r.seed,
            self.warmup,
            r.stop.describe(),
            r.converged_rows,
            r.rows,
            100.0 * r.target_half_width,
            r.min_frames,
            r.max_seconds,
            r.converged_on_ratio,
            r.converged_on_ms,
        );
        if let Some(base) = self.results.iter().find_map(|r| r.ratio_baseline.as_ref()) {
            text.push_str(&format!(
                " The baseline is {base} at the same view; its own ratio is 1 by definition."
            ));
        }
        if self.timed_without_maps() {
            text.push_str(
                " With --without-maps each row is timed twice, with and without the maps, and \
                 both count here.",
            );
        }
        if r.fresh_renderers {
            text.push_str(&format!(
                " Each round drew every setting it visited with a timing renderer made for that \
                 round ({} made in all), so no row's median rests on one renderer's memory \
                 placement.",
                r.renderers_made
            ));
        }
        if r.set_aside_rows > 0 {
            text.push_str(&format!(
                " The last round left out {} rows whose projected frames would have taken longer \
                 than the time left, so that the rows needing least of it could converge.",
                r.set_aside_rows
            ));
        }
        if r.converged_rows < r.rows {
            text.push_str(&format!(
                " Rows marked \"{NOT_CONVERGED}\" have a median known less well than that."
            ));
        }
        text
    }

    /// Whether the rows were also timed without the maps' reads (`--without-maps`).
    pub fn timed_without_maps(&self) -> bool {
        self.results.iter().any(|r| r.gpu_ms_without_maps.is_some())
    }

    pub fn write_markdown(&self, path: &Path) -> Result<(), String> {
        let mut out = String::new();
        writeln!(out, "# tmtechs benchmark\n").unwrap();
        writeln!(out, "{}\n", self.header()).unwrap();
        writeln!(out, "{}\n", self.provenance()).unwrap();
        writeln!(out, "{}\n", self.rounds_text()).unwrap();
        writeln!(
            out,
            "GPU ms is the scene pass (timestamp queries), the median over the measured frames; \
             the 95% interval is the distribution-free order-statistics interval of that median \
             (the true median of this row's frame times lies in it with 95% probability, if the \
             frames are independent), given as its half-width relative to the median; spread is \
             (p90 - min) / median. Texel error is `|uv - uv_exact| * texture size` against the \
             exact ray/bilinear height-field intersection, over the pixels both cover; `> 1 texel` \
             is the share of those pixels more than one texel off. Image RMSE is against the \
             picture of `maxmip` (the exact traversal), or of `reference` (the 2048-layer search) \
             in runs without maxmip (tone-mapped, [0, 1]); FLIP is NVIDIA's perceptual \
             difference (mean, [0, 1]) against the same picture.\n"
        )
        .unwrap();
        writeln!(out, "![error against time](error_vs_time.png)\n").unwrap();
        writeln!(
            out,
            "![error against height-map reads per pixel](error_vs_samples.png)\n"
        )
        .unwrap();
        out.push_str(&self.table());
        let materials = self.material_table();
        if !materials.is_empty() {
            writeln!(
                out,
                "\n## Per material\n\nPixels are those the reference picture shows the material \
                 on (the measuring pass's material-id output); RMSE and FLIP are over them; GPU ms \
                 is the time between timestamps around the material's draws, per frame, and its \
                 share of the scene pass.\n"
            )
            .unwrap();
            out.push_str(&materials);
        }
        let compression = self.compression_table();
        if !compression.is_empty() {
            writeln!(
                out,
                "\n## Block compression\n\nRows drawn with `texture_compression=\"bc\"` \
                 (docs/textures.md): the texel error against the decoded surface (the row's own, \
                 the oracle on the BC4 heights) and against the uncompressed surface's exact uv, \
                 beside the uncompressed row's; FLIP against the same technique, setting and view \
                 drawn uncompressed; GPU ms and the maps' GPU memory, the uncompressed row's in \
                 parentheses. A scene run adds a line per material.\n"
            )
            .unwrap();
            out.push_str(&compression);
        }
        out.push_str(&self.temporal_section());
        writeln!(out, "\n## Pictures\n").unwrap();
        for r in &self.results {
            let flip = match &r.flip_map {
                Some(f) if *f != r.error_map => format!(" ![FLIP map]({f})"),
                _ => String::new(),
            };
            writeln!(
                out,
                "- {} {} {}: ![picture]({}) ![error map]({}){flip}",
                r.technique,
                settings_text(&r.settings),
                r.view,
                r.picture,
                r.error_map
            )
            .unwrap();
        }
        std::fs::write(path, out).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::bench::timing::rounds::StopReason;

    /// A report of two rows, the second not converged, with synthetic numbers.
    pub(crate) fn synthetic_report() -> BenchReport {
        let row = |technique: &str, samples: &[f64], converged: bool| BenchResult {
            technique: technique.into(),
            textures: "bricks".into(),
            samples_per_pixel: crate::bench::metrics::cost::SampleCost::default(),
            cost_map: format!("images/{technique}-45deg-cost.png"),
            view: "45deg".into(),
            view_deg: 45.0,
            error: ErrorKind::UvOracle,
            flip_map: Some(format!("images/{technique}-45deg-flip.png")),
            materials: Vec::new(),
            tuned: None,
            compression: None,
            settings: BTreeMap::from([("max_layers".to_string(), 32.0)]),
            swept: None,
            gpu_ms: TimeStats::of(samples).unwrap(),
            gpu_ms_without_maps: None,
            gpu_ms_over_normal: None,
            gpu_ratio: None,
            ratio_baseline: None,
            converged,
            converged_on: Quantity::Ms,
            post_ms: TimeStats::of(&[0.1]).unwrap(),
            fragments: Some(1000),
            ns_per_fragment: Some(1.0),
            uv_error_texels: TexelError::default(),
            over_1_texel: 0.0,
            coverage_mismatch: 0.0,
            image_rmse: Some(0.01),
            image_flip: None,
            compared_pixels: 10,
            picture: format!("images/{technique}-45deg.png"),
            error_map: format!("images/{technique}-45deg-error.png"),
        };
        let mut pom = row("pom", &[1.0; 6], true);
        pom.gpu_ratio = TimeStats::of(&[1.5; 6]);
        pom.ratio_baseline = Some("normal".into());
        pom.converged_on = Quantity::Ratio;
        BenchReport {
            tool: "tmtechs test".into(),
            commit: "0000000".into(),
            command: "tmtechs bench".into(),
            date: "1970-01-01".into(),
            device: "none".into(),
            driver: "none".into(),
            api: "1.3".into(),
            size: [8, 6],
            frames: 6,
            warmup: 0,
            scene: "synthetic".into(),
            sets: Vec::new(),
            texture: "none".into(),
            texture_size: [1, 1],
            height_scale: 0.1,
            anisotropy: 8.0,
            map_reads: true,
            reduced_maps: Vec::new(),
            peak_resident_bytes: None,
            wall_seconds: 1.0,
            rounds: RoundsSummary {
                rounds: 3,
                stop: StopReason::TimeCap,
                seconds: 0.5,
                frames_per_visit: 2,
                min_frames: 6,
                target_half_width: 0.02,
                max_seconds: 0.5,
                seed: 1,
                converged_rows: 1,
                rows: 2,
                converged_on_ratio: 1,
                converged_on_ms: 0,
                set_aside_rows: 1,
                renderers_made: 2,
                fresh_renderers: false,
            },
            results: vec![pom, row("relief", &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], false)],
            temporal: Vec::new(),
        }
    }

    #[test]
    fn a_non_converged_row_is_marked_in_every_output() {
        let report = synthetic_report();
        let table = report.table();
        let lines: Vec<&str> = table.lines().collect();
        assert!(!lines[2].contains(NOT_CONVERGED), "{}", lines[2]);
        assert!(lines[3].contains(NOT_CONVERGED), "{}", lines[3]);
        // Every table line has one cell per column.
        for line in &lines {
            assert_eq!(
                line.matches('|').count(),
                BenchReport::TABLE_COLUMNS.len() + 1
            );
        }
        let csv = report.csv();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let column = header.iter().position(|c| *c == "converged").unwrap();
        let cell = |row: usize| {
            csv.lines()
                .nth(row)
                .unwrap()
                .split(',')
                .nth(column)
                .unwrap()
        };
        assert_eq!((cell(1), cell(2)), ("true", "false"));
        let json = serde_json::to_value(&report).unwrap();
        assert_eq!(json["results"][1]["converged"], false);
        assert_eq!(json["rounds"]["stop"], "time_cap");
        assert!(json["results"][1]["gpu_ms"]["median_ci95"].is_array());
        let text = report.rounds_text();
        assert!(text.contains("3 interleaved rounds") && text.contains("time cap was reached"));
        assert!(text.contains("1 of 2 rows converged"), "{text}");
        assert!(text.contains("1 on their ratio") && text.contains("baseline is normal"));
    }
}
