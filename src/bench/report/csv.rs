//! `results.csv`: one line per row (columns in docs/bench-format.md).

use super::{settings_text, BenchReport};
use std::fmt::Write as _;
use std::path::Path;

impl BenchReport {
    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        std::fs::write(path, self.csv())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }

    /// The text of `results.csv`.
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "technique,textures,view_deg,settings,gpu_ms_median,gpu_ms_min,gpu_ms_p90,gpu_ms_max,gpu_ms_ci95_low,gpu_ms_ci95_high,gpu_frames,converged,post_ms_median,fragments,ns_per_fragment,samples_mean,samples_p95,samples_max,samples_lockstep_8,samples_lockstep_32,cap_hits,texel_error_mean,texel_error_p95,texel_error_max,over_1_texel,coverage_mismatch,image_rmse,image_flip,view,error,gpu_ms_without_maps_median,gpu_ms_over_normal,gpu_ratio_median,gpu_ratio_ci95_low,gpu_ratio_ci95_high,ratio_baseline,converged_on,compression_uv_error_texels,compression_over_1_texel,compression_flip,texture_bytes,uncompressed_texture_bytes\n",
        );
        for r in &self.results {
            let opt = |v: Option<f64>| v.map(|v| format!("{v}")).unwrap_or_default();
            let ci = r.gpu_ms.median_ci95;
            let ratio = r.gpu_ratio.as_ref();
            let ratio_ci = ratio.and_then(|t| t.median_ci95);
            let c = r.compression.as_ref();
            writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.technique,
                r.textures,
                r.view_deg,
                settings_text(&r.settings),
                r.gpu_ms.median,
                r.gpu_ms.min,
                r.gpu_ms.p90,
                r.gpu_ms.max,
                opt(ci.map(|c| c[0])),
                opt(ci.map(|c| c[1])),
                r.gpu_ms.samples,
                r.converged,
                r.post_ms.median,
                r.fragments.map(|f| f.to_string()).unwrap_or_default(),
                opt(r.ns_per_fragment),
                r.samples_per_pixel.mean,
                r.samples_per_pixel.p95,
                r.samples_per_pixel.max,
                r.samples_per_pixel.lockstep_8,
                r.samples_per_pixel.lockstep_32,
                r.samples_per_pixel.cap_hits,
                r.uv_error_texels.mean,
                r.uv_error_texels.p95,
                r.uv_error_texels.max,
                r.over_1_texel,
                r.coverage_mismatch,
                opt(r.image_rmse),
                opt(r.image_flip),
                r.view,
                r.error.label(),
                opt(r.gpu_ms_without_maps.as_ref().map(|t| t.median)),
                opt(r.gpu_ms_over_normal),
                opt(ratio.map(|t| t.median)),
                opt(ratio_ci.map(|c| c[0])),
                opt(ratio_ci.map(|c| c[1])),
                r.ratio_baseline.as_deref().unwrap_or_default(),
                r.converged_on.name(),
                opt(c.and_then(|c| c.uv_error_texels)),
                opt(c.and_then(|c| c.over_1_texel)),
                opt(c.and_then(|c| c.flip)),
                c.and_then(|c| c.texture_bytes).map_or(String::new(), |b| b.to_string()),
                c.and_then(|c| c.uncompressed_texture_bytes)
                    .map_or(String::new(), |b| b.to_string()),
            )
            .unwrap();
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use crate::bench::report::tests::synthetic_report;

    #[test]
    fn the_ratio_to_the_baseline_is_in_every_output() {
        let report = synthetic_report();
        let json = serde_json::to_value(&report).unwrap();
        let (pom, relief) = (&json["results"][0], &json["results"][1]);
        assert_eq!(pom["gpu_ratio"]["median"], 1.5);
        assert_eq!(
            (&pom["ratio_baseline"], &pom["converged_on"]),
            (&"normal".into(), &"ratio".into())
        );
        assert!(relief["gpu_ratio"].is_null() && relief["converged_on"] == "ms");
        let csv = report.csv();
        let line = csv.lines().nth(1).unwrap();
        // The compression columns are empty for an uncompressed row.
        assert!(line.ends_with(",1.5,1.5,1.5,normal,ratio,,,,,"), "{line}");
        assert!(report.table().contains("x1.500 ±0.00% of normal |"));
    }
}
