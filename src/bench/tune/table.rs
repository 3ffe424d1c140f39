//! What the tuner chose and why, as a text table: per band the configuration, its error, share
//! over one texel and time, and the runner-up; a band no configuration meets says so, with the
//! best error reachable; then the cheapest single configuration that meets the budget everywhere.

use super::resolve::MaterialTuning;
use crate::model::tuning::{BandMeasure, Config};
use std::fmt::Write;

fn cell(config: &Config, m: &BandMeasure) -> String {
    format!(
        "{} ({:.3} texel, {:.2} ms)",
        config.label(),
        m.mean_texels,
        m.gpu_ms
    )
}

/// The table of one material's choice under its budget.
pub fn text(t: &MaterialTuning) -> String {
    let b = &t.budget;
    let over = b.max_over.map_or(String::new(), |o| {
        format!(", at most {:.2}% over 1 texel", o * 100.0)
    });
    let mut s = format!(
        "material `{}`: budget {} texel mean{over}{}\n",
        t.material,
        b.mean_texels,
        if t.measured {
            " (measured now)"
        } else {
            " (from the tuning file)"
        }
    );
    let _ = writeln!(
        s,
        "  {:<10} {:<16} {:>9} {:>7} {:>8}  runner-up",
        "band (deg)", "chosen", "texels", "over1%", "GPU ms"
    );
    let width = t.tuning.band_deg;
    for (band, c) in t.tuning.choose(b).iter().enumerate() {
        let angles = format!(
            "{:.0}-{:.0}",
            band as f64 * width,
            (band + 1) as f64 * width
        );
        let runner_up = match (&c.runner_up, c.met) {
            (Some((config, m)), _) => cell(config, m),
            (None, true) => "none".into(),
            (None, false) => format!(
                "NOT MET: the best reachable is {:.3} texel",
                c.measure.mean_texels
            ),
        };
        let _ = writeln!(
            s,
            "  {angles:<10} {:<16} {:>9.3} {:>7.2} {:>8.2}  {runner_up}",
            c.config.label(),
            c.measure.mean_texels,
            c.measure.over_1_texel * 100.0,
            c.measure.gpu_ms
        );
    }
    match t.tuning.cheapest_fixed(b) {
        Some(fixed) => {
            let ms: f64 = fixed.bands.iter().map(|m| m.gpu_ms).sum();
            let auto: f64 = t.tuning.choose(b).iter().map(|c| c.measure.gpu_ms).sum();
            let _ = writeln!(
                s,
                "  one configuration for every band: {} ({:.2} ms summed over the bands; auto {:.2} ms)",
                fixed.config.label(),
                ms,
                auto
            );
        }
        None => s.push_str("  no single configuration meets the budget in every band\n"),
    }
    s
}
