//! `shimmer_vs_time.png` / `.svg`: the mean temporal residual along the path against the GPU
//! time per frame, log-log, one labelled point per setting in its technique's colour, the Pareto
//! front (no other setting both faster and steadier) as a black line.

use crate::bench::report::chart::{
    bounds, log_ticks, pareto_front, tick_label, write_png_and_svg, Figure, PALETTE,
};
use crate::bench::temporal::TemporalResult;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Residuals below this are drawn at it (a log axis has no zero; a static path's are all 0).
const RESIDUAL_FLOOR: f64 = 1e-4;

/// Writes the chart as PNG and SVG next to each other (`stem.png`, `stem.svg`).
pub fn write_shimmer_chart(
    stem: &Path,
    rows: &[TemporalResult],
    techniques: &[String],
) -> Result<(), String> {
    write_png_and_svg(stem, (1100, 750), &ShimmerChart { rows, techniques })
}

/// The path's settings and the legend's techniques.
struct ShimmerChart<'a> {
    rows: &'a [TemporalResult],
    techniques: &'a [String],
}

impl Figure for ShimmerChart<'_> {
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), Box<dyn std::error::Error + 'static>>
    where
        DB::ErrorType: 'static,
    {
        let (rows, techniques) = (self.rows, self.techniques);
        root.fill(&WHITE)?;
        let path = rows.first().map_or("", |r| r.path.as_str());
        let title = format!("shimmer along the {path} path against GPU time per frame");
        let root = root.titled(&title, ("sans-serif", 22))?;
        let (xmin, xmax) = bounds(rows.iter().map(|r| point(r).0));
        let (ymin, ymax) = bounds(rows.iter().map(|r| point(r).1));
        let ((x_ticks, x_decimals), (y_ticks, y_decimals)) =
            (log_ticks(xmin, xmax), log_ticks(ymin, ymax));
        let mut chart = ChartBuilder::on(&root)
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(
                (xmin..xmax).log_scale().with_key_points(x_ticks),
                (ymin..ymax).log_scale().with_key_points(y_ticks),
            )?;
        chart
            .configure_mesh()
            .x_desc("GPU ms per frame (median along the path)")
            .y_desc("mean temporal residual |D| (display luma)")
            .x_label_formatter(&|v| tick_label(*v, x_decimals))
            .y_label_formatter(&|v| tick_label(*v, y_decimals))
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 12))
            .draw()?;
        chart.draw_series(LineSeries::new(
            pareto_front(rows, point),
            BLACK.stroke_width(1),
        ))?;
        for r in rows {
            let i = techniques
                .iter()
                .position(|t| *t == r.technique)
                .unwrap_or(0);
            let colour = PALETTE[i % PALETTE.len()];
            let label = match r.settings.is_empty() {
                true => r.technique.clone(),
                false => {
                    let values: Vec<String> =
                        r.settings.iter().map(|(k, v)| format!("{k}={v}")).collect();
                    format!("{} {}", r.technique, values.join(" "))
                }
            };
            chart.draw_series([Circle::new(point(r), 5, colour.filled())])?;
            chart.draw_series([Text::new(label, point(r), ("sans-serif", 13))])?;
        }
        Ok(())
    }
}

fn point(r: &TemporalResult) -> (f64, f64) {
    let residual = r.measures.residual_mean.max(RESIDUAL_FLOOR);
    (r.gpu_ms.median.max(1e-3), residual)
}
