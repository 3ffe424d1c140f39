//! `error_vs_time.png` / `.svg`: mean texel error against GPU time, log-log, one panel per view
//! angle (per texture set and view when a run measures several sets), one point per technique and setting, the Pareto front (no other point is both faster and
//! more accurate) drawn as a line. `error_vs_samples.png` / `.svg`: the same against height-map
//! reads per pixel, the cost that does not depend on the device.

use super::report::BenchResult;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

/// Plotters draws text with ab_glyph from a registered font (the machine has no fontconfig); the
/// font comes from egui's font crate.
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

/// Errors below this are drawn at it (a log axis has no zero).
const ERROR_FLOOR: f64 = 1e-3;

const PALETTE: [RGBColor; 9] = [
    RGBColor(120, 120, 120),
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(0, 0, 0),
];

/// What the horizontal axis shows: GPU time, or the device-independent cost.
#[derive(Clone, Copy)]
pub struct XAxis {
    title: &'static str,
    label: &'static str,
    value: fn(&BenchResult) -> f64,
}

/// Median scene-pass GPU time.
pub const GPU_TIME: XAxis = XAxis {
    title: "mean texel error against GPU time (scene pass, median)",
    label: "GPU ms",
    value: |r| r.gpu_ms.median,
};

/// Mean height-map reads per pixel; techniques that read none are drawn at half a read (a log axis
/// has no zero).
pub const SAMPLES: XAxis = XAxis {
    title: "mean texel error against height-map reads per pixel (mean)",
    label: "samples per pixel",
    value: |r| r.samples_per_pixel.mean.max(0.5),
};

/// Writes the charts: error against time (`stem.png`, `stem.svg`) and error against samples per
/// pixel (`error_vs_samples.png`, `.svg` beside it).
pub fn write_chart(
    stem: &Path,
    results: &[BenchResult],
    techniques: &[String],
) -> Result<(), String> {
    write_chart_of(stem, results, techniques, GPU_TIME)?;
    write_chart_of(
        &stem.with_file_name("error_vs_samples"),
        results,
        techniques,
        SAMPLES,
    )
}

/// Writes one chart as PNG and SVG next to each other (`stem.png`, `stem.svg`).
pub fn write_chart_of(
    stem: &Path,
    results: &[BenchResult],
    techniques: &[String],
    x: XAxis,
) -> Result<(), String> {
    register_font();
    let size = (1400u32, 900u32);
    let png = stem.with_extension("png");
    let mut buffer = vec![255u8; (size.0 * size.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buffer, size).into_drawing_area();
        draw(&root, results, techniques, x).map_err(|e| format!("chart: {e}"))?;
        root.present().map_err(|e| format!("chart: {e}"))?;
    }
    image::save_buffer(&png, &buffer, size.0, size.1, image::ColorType::Rgb8)
        .map_err(|e| format!("cannot write {}: {e}", png.display()))?;
    let svg = stem.with_extension("svg");
    let root = SVGBackend::new(&svg, size).into_drawing_area();
    draw(&root, results, techniques, x).map_err(|e| format!("chart: {e}"))?;
    root.present()
        .map_err(|e| format!("cannot write {}: {e}", svg.display()))
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    results: &[BenchResult],
    techniques: &[String],
    x: XAxis,
) -> Result<(), Box<dyn std::error::Error + 'static>>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let mut views: Vec<f64> = results.iter().map(|r| r.view_deg).collect();
    views.sort_by(f64::total_cmp);
    views.dedup();
    let titled = root.titled(x.title, ("sans-serif", 24))?;
    // The legend gets a strip of its own on the right, so it never hides a point.
    let (plots, legend) = titled.split_horizontally(titled.dim_in_pixel().0 as i32 - 160);
    for (i, name) in techniques.iter().enumerate() {
        let colour = PALETTE[i % PALETTE.len()];
        let y = 40 + 22 * i as i32;
        legend.draw(&Circle::new((16, y), 5, colour.filled()))?;
        legend.draw(&Text::new(name.clone(), (28, y - 7), ("sans-serif", 14)))?;
    }
    let panels_of = panel_keys(results, &views);
    let panels = split_panels(&plots, &panels_of, views.len());
    let (tmin, tmax) = bounds(results.iter().map(x.value));
    let (emin, emax) = bounds(
        results
            .iter()
            .map(|r| r.uv_error_texels.mean.max(ERROR_FLOOR)),
    );
    for (panel, (set, view)) in panels.iter().zip(&panels_of) {
        let caption = match set {
            Some(set) => format!("{set}, {view} degrees"),
            None => format!("{view} degrees from the normal"),
        };
        let mut chart = ChartBuilder::on(panel)
            .caption(caption, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d((tmin..tmax).log_scale(), (emin..emax).log_scale())?;
        chart
            .configure_mesh()
            .x_desc(x.label)
            .y_desc("mean texel error")
            .x_labels(6)
            .y_labels(6)
            .x_label_formatter(&|v| format!("{v:.3}"))
            .y_label_formatter(&|v| format!("{v:.3}"))
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 12))
            .draw()?;
        let here: Vec<&BenchResult> = results
            .iter()
            .filter(|r| r.view_deg == *view && set.as_ref().is_none_or(|s| &r.textures == s))
            .collect();
        let point = |r: &BenchResult| ((x.value)(r), r.uv_error_texels.mean.max(ERROR_FLOOR));
        chart.draw_series(LineSeries::new(
            pareto_front(&here, |r| point(r)),
            BLACK.stroke_width(1),
        ))?;
        for (i, name) in techniques.iter().enumerate() {
            let colour = PALETTE[i % PALETTE.len()];
            let points: Vec<_> = here
                .iter()
                .filter(|r| &r.technique == name)
                .map(|r| point(r))
                .collect();
            chart.draw_series(points.iter().map(|p| Circle::new(*p, 4, colour.filled())))?;
        }
    }
    Ok(())
}

/// The panels: one per view, or with several texture sets one per set and view (the set named).
fn panel_keys(results: &[BenchResult], views: &[f64]) -> Vec<(Option<String>, f64)> {
    let mut sets: Vec<&String> = Vec::new();
    for r in results {
        if !sets.contains(&&r.textures) {
            sets.push(&r.textures);
        }
    }
    if sets.len() <= 1 {
        return views.iter().map(|v| (None, *v)).collect();
    }
    sets.iter()
        .flat_map(|s| views.iter().map(move |v| (Some(s.to_string()), *v)))
        .collect()
}

/// A grid of `keys.len()` panels: up to 3 columns for one set, a row per set (a column per view)
/// for several.
fn split_panels<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    keys: &[(Option<String>, f64)],
    views: usize,
) -> Vec<DrawingArea<DB, Shift>> {
    let columns = if keys.first().is_some_and(|k| k.0.is_some()) {
        views.max(1)
    } else {
        keys.len().clamp(1, 3)
    };
    let rows = keys.len().div_ceil(columns).max(1);
    area.split_evenly((rows, columns))
}

/// Log-axis bounds with a margin; never empty.
fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo > hi {
        return (0.1, 10.0);
    }
    (lo / 1.5, (hi * 1.5).max(lo * 2.0))
}

/// The points no other point beats in both time and error, by increasing time.
pub fn pareto_front<T>(items: &[T], point: impl Fn(&T) -> (f64, f64)) -> Vec<(f64, f64)> {
    let mut points: Vec<(f64, f64)> = items.iter().map(point).collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut front: Vec<(f64, f64)> = Vec::new();
    for p in points {
        if front.last().is_none_or(|last| p.1 < last.1) {
            front.push(p);
        }
    }
    front
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_front_keeps_only_undominated_points() {
        let pts = [
            (1.0, 5.0),
            (2.0, 3.0),
            (3.0, 4.0),
            (4.0, 1.0),
            (0.5, 9.0),
            (2.0, 2.5),
        ];
        let front = pareto_front(&pts, |p| *p);
        assert_eq!(front, vec![(0.5, 9.0), (1.0, 5.0), (2.0, 2.5), (4.0, 1.0)]);
    }
}
