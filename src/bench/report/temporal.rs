//! The report's shimmer section (docs/bench-format.md, "Shimmer"): one line per setting measured
//! along the run's camera path, in report.md, report.html (with the flipbooks and the chart) and
//! `temporal.csv`.

use super::html::{escape, html_table};
use super::{markdown_table, settings_text, BenchReport};
use crate::bench::temporal::residual::VISIBLE_RESIDUAL;
use std::fmt::Write as _;

impl BenchReport {
    /// The table's header.
    pub const TEMPORAL_COLUMNS: [&'static str; 11] = [
        "technique",
        "settings",
        "path",
        "frames",
        "RMSE",
        "FLIP",
        "residual mean",
        "residual p99",
        "visible residual",
        "GPU ms per frame",
        "flipbook",
    ];

    fn temporal_cells(&self) -> Vec<Vec<String>> {
        self.temporal
            .iter()
            .map(|t| {
                let m = &t.measures;
                vec![
                    t.technique.clone(),
                    settings_text(&t.settings),
                    t.path.clone(),
                    m.frames.to_string(),
                    format!("{:.4}", m.rmse),
                    m.flip.map_or("-".into(), |f| format!("{f:.4}")),
                    format!("{:.5}", m.residual_mean),
                    format!("{:.4}", m.residual_p99),
                    format!("{:.2}%", 100.0 * m.residual_visible),
                    format!("{:.3}", t.gpu_ms.median),
                    t.flipbook.clone(),
                ]
            })
            .collect()
    }

    /// What the section's numbers are, one paragraph.
    fn temporal_text(&self) -> String {
        let Some(first) = self.temporal.first() else {
            return String::new();
        };
        format!(
            "Every setting drawn at each of the {} frames of the `{}` path against maxmip drawn \
             at {k} x {k} samples per pixel and box-filtered (the same shading, no distance fade, \
             no FXAA). RMSE and FLIP: the mean over the frames of the picture's error against the \
             reference's. Residual: |D_t| = |(O_t - O_t-1) - (R_t - R_t-1)| per pixel in display \
             luma (0 to 1) over the frames after the first: how much more (or less) the picture \
             changes from frame to frame than the reference does; visible: the share over {:.4} \
             (5 of 255). GPU ms: the median of the scene pass's time of each path frame (one \
             frame each, not the interleaved rounds). Flipbooks: technique, reference, residual \
             (black 0 to white 0.1 and over).",
            first.measures.frames,
            first.path,
            VISIBLE_RESIDUAL,
            k = first.supersampling,
        )
    }

    /// The markdown section, empty without a path.
    pub fn temporal_section(&self) -> String {
        if self.temporal.is_empty() {
            return String::new();
        }
        let table = markdown_table(&Self::TEMPORAL_COLUMNS, self.temporal_cells());
        format!(
            "\n## Shimmer along the camera path\n\n{}\n\n![shimmer against GPU time](shimmer_vs_time.png)\n\n{table}",
            self.temporal_text()
        )
    }

    /// The HTML section: the table and the flipbooks; nothing without a path.
    pub(super) fn write_temporal_html(&self, w: &mut String) {
        if self.temporal.is_empty() {
            return;
        }
        writeln!(w, "<h2 id=\"shimmer\">Shimmer along the camera path</h2>").unwrap();
        writeln!(w, "<p>{}</p>", escape(&self.temporal_text())).unwrap();
        html_table(w, &Self::TEMPORAL_COLUMNS, self.temporal_cells());
        // The chart stands beside the error chart at the page's top (`write_head`).
        writeln!(w, "<div class=\"view\">").unwrap();
        for t in &self.temporal {
            let label = format!("{} {}", t.technique, settings_text(&t.settings));
            writeln!(
                w,
                "<figure><img src=\"{}\" alt=\"{}\"/><figcaption>{}</figcaption></figure>",
                escape(&t.flipbook),
                escape(&label),
                escape(&label)
            )
            .unwrap();
        }
        writeln!(w, "</div>").unwrap();
    }

    /// The text of `temporal.csv` (columns in docs/bench-format.md).
    pub fn temporal_csv(&self) -> String {
        let mut out = String::from(
            "technique,textures,settings,path,frames,supersampling,rmse,flip,residual_mean,residual_p99,residual_visible,gpu_ms_median,gpu_ms_min,gpu_ms_p90,flipbook\n",
        );
        for t in &self.temporal {
            let m = &t.measures;
            writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                t.technique,
                t.textures,
                settings_text(&t.settings),
                t.path,
                m.frames,
                t.supersampling,
                m.rmse,
                m.flip.map(|f| f.to_string()).unwrap_or_default(),
                m.residual_mean,
                m.residual_p99,
                m.residual_visible,
                t.gpu_ms.median,
                t.gpu_ms.min,
                t.gpu_ms.p90,
                t.flipbook
            )
            .unwrap();
        }
        out
    }
}
