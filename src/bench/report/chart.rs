//! `error_vs_time.png` / `.svg`: mean texel error against GPU time, log-log, one panel per view
//! angle (per texture set and view when a run measures several sets), one point per technique and
//! setting with the median's 95% interval as a horizontal error bar (a hollow point where the
//! interval did not converge), the Pareto front (no other point is both faster and more accurate)
//! drawn as a black line. In a sweep each technique's points are joined in the order of the swept
//! parameter, with its first and last values written at the ends. `error_vs_samples.png` / `.svg`:
//! the same against height-map reads per pixel, the cost that does not depend on the device.
//!
//! The ticks are chosen here, not by plotters: its log axis puts ticks only at round numbers, so a
//! panel whose times fall within a narrow range would have no labels at all.

use crate::bench::report::font::register_font;
use crate::bench::report::{BenchResult, ErrorKind};
use plotters::coord::combinators::WithKeyPoints;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Errors below this are drawn at it (a log axis has no zero).
const ERROR_FLOOR: f64 = 1e-3;

/// One colour per technique (eleven with maxmip and cone): a repeated colour would make two
/// techniques one.
pub(crate) const PALETTE: [RGBColor; 12] = [
    RGBColor(120, 120, 120),
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(0, 0, 0),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 90, 50),
];

/// What the horizontal axis shows: GPU time, or the device-independent cost.
#[derive(Clone, Copy)]
pub struct XAxis {
    title: &'static str,
    label: &'static str,
    value: fn(&BenchResult) -> f64,
    /// The value's 95% interval, drawn as an error bar, where it has one.
    interval: fn(&BenchResult) -> Option<[f64; 2]>,
}

/// Median scene-pass GPU time.
pub const GPU_TIME: XAxis = XAxis {
    title: "mean texel error against GPU time (scene pass, median and its 95% interval)",
    label: "GPU ms",
    value: |r| r.gpu_ms.median,
    interval: |r| r.gpu_ms.median_ci95,
};

/// Mean height-map reads per pixel; techniques that read none are drawn at half a read (a log axis
/// has no zero).
pub const SAMPLES: XAxis = XAxis {
    title: "mean texel error against height-map reads per pixel (mean)",
    label: "samples per pixel",
    value: |r| r.samples_per_pixel.mean.max(0.5),
    interval: |_| None,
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
    let chart = ErrorChart {
        results,
        techniques,
        x,
    };
    write_png_and_svg(stem, (1400, 900), &chart)
}

/// A chart that draws onto any plotters backend, so one drawing makes both files.
pub(crate) trait Figure {
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), Box<dyn std::error::Error + 'static>>
    where
        DB::ErrorType: 'static;
}

/// Writes `figure` at `size` pixels as PNG and SVG next to each other (`stem.png`, `stem.svg`).
pub(crate) fn write_png_and_svg(
    stem: &Path,
    size: (u32, u32),
    figure: &impl Figure,
) -> Result<(), String> {
    register_font();
    let png = stem.with_extension("png");
    let mut buffer = vec![255u8; (size.0 * size.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buffer, size).into_drawing_area();
        figure.draw(&root).map_err(|e| format!("chart: {e}"))?;
        root.present().map_err(|e| format!("chart: {e}"))?;
    }
    image::save_buffer(&png, &buffer, size.0, size.1, image::ColorType::Rgb8)
        .map_err(|e| format!("cannot write {}: {e}", png.display()))?;
    let svg = stem.with_extension("svg");
    let root = SVGBackend::new(&svg, size).into_drawing_area();
    figure.draw(&root).map_err(|e| format!("chart: {e}"))?;
    root.present()
        .map_err(|e| format!("cannot write {}: {e}", svg.display()))
}

/// The error against the time or the reads: the rows, the legend's techniques and the axis.
struct ErrorChart<'a> {
    results: &'a [BenchResult],
    techniques: &'a [String],
    x: XAxis,
}

impl Figure for ErrorChart<'_> {
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), Box<dyn std::error::Error + 'static>>
    where
        DB::ErrorType: 'static,
    {
        let (results, techniques, x) = (self.results, self.techniques, self.x);
        root.fill(&WHITE)?;
        // Views in the order the rows name them (the plane's angles come in order).
        let mut views: Vec<&str> = Vec::new();
        for r in results {
            if !views.contains(&r.view.as_str()) {
                views.push(&r.view);
            }
        }
        let image_error = results
            .iter()
            .any(|r| r.error == ErrorKind::ImageVsReference);
        // A scene run's error is FLIP against the reference, not texel error: the title says so.
        let title = match image_error {
            true => x
                .title
                .replace("mean texel error", "mean FLIP against the reference"),
            false => x.title.to_string(),
        };
        let titled = root.titled(&title, ("sans-serif", 24))?;
        // The legend gets a strip of its own on the right, so it never hides a point.
        let (plots, legend) = titled.split_horizontally(titled.dim_in_pixel().0 as i32 - 170);
        draw_legend(&legend, techniques)?;

        let panels_of = panel_keys(results, &views);
        let panels = split_panels(&plots, &panels_of, views.len());
        let (tmin, tmax) = bounds(results.iter().flat_map(|r| {
            let v = (x.value)(r);
            let [lo, hi] = (x.interval)(r).unwrap_or([v; 2]);
            [lo, v, hi]
        }));
        let (emin, emax) = bounds(results.iter().map(error_of));
        let shared = Panels {
            results,
            techniques,
            x,
            image_error,
            x_range: (tmin, tmax),
            y_range: (emin, emax),
            x_ticks: log_ticks(tmin, tmax),
            y_ticks: log_ticks(emin, emax),
        };
        for (panel, (set, view)) in panels.iter().zip(&panels_of) {
            draw_panel(panel, &shared, set.as_ref(), view)?;
        }
        Ok(())
    }
}

/// A panel's coordinates: the horizontal axis' value against the error, both on log axes with the
/// ticks chosen here.
type LogLog = Cartesian2d<WithKeyPoints<LogCoord<f64>>, WithKeyPoints<LogCoord<f64>>>;

/// What every panel of a chart shares: the rows, the techniques in the legend's order, the
/// horizontal axis, whether the error is FLIP against the reference, and both axes' ranges with
/// their ticks and decimals.
struct Panels<'a> {
    results: &'a [BenchResult],
    techniques: &'a [String],
    x: XAxis,
    image_error: bool,
    x_range: (f64, f64),
    y_range: (f64, f64),
    x_ticks: (Vec<f64>, usize),
    y_ticks: (Vec<f64>, usize),
}

/// The legend: a filled point per technique in its colour, a hollow one for "not converged", and
/// the Pareto front's line.
fn draw_legend<DB: DrawingBackend>(
    legend: &DrawingArea<DB, Shift>,
    techniques: &[String],
) -> Result<(), Box<dyn std::error::Error + 'static>>
where
    DB::ErrorType: 'static,
{
    for (i, name) in techniques.iter().enumerate() {
        let colour = PALETTE[i % PALETTE.len()];
        let y = 40 + 22 * i as i32;
        legend.draw(&Circle::new((16, y), 5, colour.filled()))?;
        legend.draw(&Text::new(name.clone(), (28, y - 7), ("sans-serif", 14)))?;
    }
    let y = 50 + 22 * techniques.len() as i32;
    legend.draw(&Circle::new((16, y), 5, BLACK.stroke_width(1)))?;
    legend.draw(&Text::new("not converged", (28, y - 7), ("sans-serif", 14)))?;
    legend.draw(&PathElement::new(
        vec![(8, y + 22), (24, y + 22)],
        BLACK.stroke_width(1),
    ))?;
    legend.draw(&Text::new("Pareto front", (28, y + 15), ("sans-serif", 14)))?;
    Ok(())
}

/// One panel: the rows of `view` (and of texture set `set`, when the chart has several) with
/// their axes, the Pareto front, and every technique's points.
fn draw_panel<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    shared: &Panels,
    set: Option<&String>,
    view: &str,
) -> Result<(), Box<dyn std::error::Error + 'static>>
where
    DB::ErrorType: 'static,
{
    let (results, x) = (shared.results, shared.x);
    let ((tmin, tmax), (emin, emax)) = (shared.x_range, shared.y_range);
    let ((x_ticks, x_decimals), (y_ticks, y_decimals)) = (&shared.x_ticks, &shared.y_ticks);
    let caption = match set {
        Some(set) => format!("{set}, {view}"),
        None => match results.iter().find(|r| r.view == *view).map(|r| r.view_deg) {
            Some(deg) if deg.is_finite() => format!("{deg} degrees from the normal"),
            _ => format!("view {view}"),
        },
    };
    let mut chart = ChartBuilder::on(panel)
        .caption(caption, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(56)
        .build_cartesian_2d(
            (tmin..tmax).log_scale().with_key_points(x_ticks.clone()),
            (emin..emax).log_scale().with_key_points(y_ticks.clone()),
        )?;
    chart
        .configure_mesh()
        .x_desc(x.label)
        .y_desc(match shared.image_error {
            true => "mean FLIP against the reference",
            false => "mean texel error",
        })
        .x_label_formatter(&|v| tick_label(*v, *x_decimals))
        .y_label_formatter(&|v| tick_label(*v, *y_decimals))
        .light_line_style(WHITE.mix(0.0))
        .label_style(("sans-serif", 12))
        .draw()?;
    let here: Vec<&BenchResult> = results
        .iter()
        .filter(|r| r.view == *view && set.is_none_or(|s| &r.textures == s))
        .collect();
    let point = |r: &BenchResult| ((x.value)(r), error_of(r));
    chart.draw_series(LineSeries::new(
        pareto_front(&here, |r| point(r)),
        BLACK.stroke_width(1),
    ))?;
    for (i, name) in shared.techniques.iter().enumerate() {
        let colour = PALETTE[i % PALETTE.len()];
        let mine: Vec<&BenchResult> = here
            .iter()
            .copied()
            .filter(|r| &r.technique == name)
            .collect();
        draw_technique(&mut chart, &mine, colour, x)?;
    }
    Ok(())
}

/// One technique's rows in a panel, in its colour: each sweep's series joined with its first and
/// last values written at its ends, the intervals as horizontal error bars, and the points (hollow
/// where the interval did not converge).
fn draw_technique<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, LogLog>,
    mine: &[&BenchResult],
    colour: RGBColor,
    x: XAxis,
) -> Result<(), Box<dyn std::error::Error + 'static>>
where
    DB::ErrorType: 'static,
{
    let point = |r: &BenchResult| ((x.value)(r), error_of(r));
    for series in sweep_series(mine) {
        let line: Vec<(f64, f64)> = series.points.iter().map(|r| point(r)).collect();
        chart.draw_series(LineSeries::new(line.clone(), colour.stroke_width(1)))?;
        // Beside the point (pixels), not on it: the circle would hide the first digit.
        let label = |text: String, at: (f64, f64)| {
            EmptyElement::at(at)
                + Text::new(
                    text,
                    (7, -12),
                    ("sans-serif", 12).into_font().color(&colour),
                )
        };
        if let (Some(first), Some(last)) = (line.first(), line.last()) {
            chart.draw_series([
                label(series.first_label.clone(), *first),
                label(series.last_label.clone(), *last),
            ])?;
        }
    }
    chart.draw_series(mine.iter().filter_map(|r| {
        let [lo, hi] = (x.interval)(r)?;
        let (x, y) = point(r);
        Some(ErrorBar::new_horizontal(
            y,
            lo,
            x,
            hi,
            colour.stroke_width(1),
            6,
        ))
    }))?;
    chart.draw_series(mine.iter().map(|r| {
        let style = match r.converged {
            true => colour.filled(),
            false => colour.stroke_width(1),
        };
        Circle::new(point(r), 4, style)
    }))?;
    Ok(())
}

/// The chart's error value of a row (a log axis has no zero).
fn error_of(r: &BenchResult) -> f64 {
    match r.error {
        ErrorKind::UvOracle => r.uv_error_texels.mean,
        ErrorKind::ImageVsReference => r.image_flip.unwrap_or(0.0),
    }
    .max(ERROR_FLOOR)
}

/// One technique's sweep of one parameter, in its order, with the labels of its two ends.
struct Series<'a> {
    points: Vec<&'a BenchResult>,
    first_label: String,
    last_label: String,
}

/// A technique's rows grouped by the parameter they sweep, each sorted by its value; rows outside
/// a sweep (and sweeps of one point) make no series.
fn sweep_series<'a>(rows: &[&'a BenchResult]) -> Vec<Series<'a>> {
    let mut parameters: Vec<&str> = rows.iter().filter_map(|r| r.swept.as_deref()).collect();
    parameters.sort();
    parameters.dedup();
    parameters
        .into_iter()
        .filter_map(|parameter| {
            // `maxmip_cells` is maxmip's cell walk, whose series varies its iteration cap.
            let key = match parameter {
                "maxmip_cells" => "maxmip_iterations",
                other => other,
            };
            let value = |r: &BenchResult| r.settings.get(key).copied().unwrap_or(0.0);
            let mut points: Vec<&BenchResult> = rows
                .iter()
                .copied()
                .filter(|r| r.swept.as_deref() == Some(parameter))
                .collect();
            points.sort_by(|a, b| value(a).total_cmp(&value(b)));
            let unit = match parameter {
                "max_layers" => "layers",
                "binary_steps" => "binary steps",
                "cone_steps" => "cone steps",
                "cone_layers" => "cone layers",
                "tess_factor" => "tess factor",
                "layer_texels" => "texels per layer",
                "maxmip_iterations" => "node visits",
                "maxmip_cells" => "cells",
                "maxmip_levels" => "levels",
                other => other,
            };
            (points.len() > 1).then(|| Series {
                first_label: format!("{}", value(points[0])),
                last_label: format!("{} {unit}", value(points[points.len() - 1])),
                points,
            })
        })
        .collect()
}

/// The panels: one per view, or with several texture sets one per set and view (the set named).
fn panel_keys<'a>(results: &[BenchResult], views: &[&'a str]) -> Vec<(Option<String>, &'a str)> {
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
    keys: &[(Option<String>, &str)],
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
pub(crate) fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo > hi {
        return (0.1, 10.0);
    }
    (lo / 1.5, (hi * 1.5).max(lo * 2.0))
}

/// Ticks for a log axis over `[lo, hi]` (`0 < lo < hi`): at least three, at 1-2-5 steps per decade
/// when the range spans enough decades, at every integer mantissa when it spans less, and evenly
/// spaced round values when it is narrower still; with the number of decimals that tells them
/// apart.
pub fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, usize) {
    let decade_ticks = |mantissas: &[f64]| -> Vec<f64> {
        let (first, last) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        (first..=last)
            .flat_map(|e| mantissas.iter().map(move |m| m * 10f64.powi(e)))
            .filter(|v| (lo..=hi).contains(v))
            .collect()
    };
    let mut ticks = decade_ticks(&[1.0, 2.0, 5.0]);
    if ticks.len() < 3 {
        ticks = decade_ticks(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    }
    if ticks.len() < 3 {
        let step = nice_step((hi - lo) / 4.0);
        let first = (lo / step).ceil() as i64;
        let last = (hi / step).floor() as i64;
        ticks = (first..=last).map(|i| i as f64 * step).collect();
    }
    // Enough decimals that neighbours print differently, and the smallest tick shows a digit.
    let decimals = (0..=9)
        .find(|d| {
            let text: Vec<String> = ticks.iter().map(|v| format!("{v:.d$}")).collect();
            text.windows(2).all(|p| p[0] != p[1])
                && ticks
                    .first()
                    .is_none_or(|v| format!("{v:.d$}").parse::<f64>().is_ok_and(|p| p > 0.0))
        })
        .unwrap_or(9);
    (ticks, decimals)
}

/// A tick's text: at most `decimals` decimals (enough to tell the axis' ticks apart), without
/// trailing zeros, so 50 reads "50" on an axis that also has 0.001.
pub fn tick_label(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    match text.contains('.') {
        true => text.trim_end_matches('0').trim_end_matches('.').to_string(),
        false => text,
    }
}

/// The round step (1, 2 or 5 times a power of ten) nearest above `raw`.
fn nice_step(raw: f64) -> f64 {
    let power = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * power)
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

    /// Every axis gets at least three labelled ticks inside its range, whether it spans decades
    /// or a few percent (a sweep's times can all lie between two round numbers).
    #[test]
    fn tick_labels_drop_trailing_zeros() {
        assert_eq!(tick_label(50.0, 3), "50");
        assert_eq!(tick_label(0.001, 3), "0.001");
        assert_eq!(tick_label(0.30000000000000004, 2), "0.3");
        assert_eq!(tick_label(2000.0, 0), "2000");
    }

    #[test]
    fn log_axes_always_have_distinct_labelled_ticks() {
        for (lo, hi) in [
            (0.001, 100.0),
            (0.3, 4.0),
            (0.33, 0.83),
            (0.50, 0.55),
            (1.234, 1.236),
            (2000.0, 2600.0),
        ] {
            let (ticks, decimals) = log_ticks(lo, hi);
            assert!(ticks.len() >= 3, "{lo}..{hi}: {ticks:?}");
            assert!(ticks.len() <= 20, "{lo}..{hi}: {ticks:?}");
            assert!(ticks.iter().all(|t| (lo..=hi).contains(t)), "{ticks:?}");
            let labels: Vec<String> = ticks.iter().map(|v| tick_label(*v, decimals)).collect();
            assert!(labels.windows(2).all(|p| p[0] != p[1]), "{labels:?}");
        }
    }
}
