//! The report's table of what block compression adds (docs/textures.md): one line per compressed
//! row (per material in a scene run), beside the same technique, setting and view drawn
//! uncompressed where the run measured that too.

use super::{markdown_table, settings_text, BenchReport, BenchResult};

impl BenchReport {
    /// The table's header.
    pub const COMPRESSION_COLUMNS: [&'static str; 11] = [
        "technique",
        "textures",
        "view",
        "settings",
        "texel error (decoded surface)",
        "texel error (uncompressed surface)",
        "uncompressed row's texel error",
        "> 1 texel (uncompressed surface)",
        "FLIP vs uncompressed",
        "GPU ms (uncompressed)",
        "texture MiB (uncompressed)",
    ];

    /// The rows of the same technique, setting and view without compression, by compressed row.
    fn uncompressed_twin(&self, row: &BenchResult) -> Option<&BenchResult> {
        let set = row.textures.strip_suffix(":bc")?;
        self.results.iter().find(|r| {
            r.textures == set
                && r.technique == row.technique
                && r.settings == row.settings
                && r.view == row.view
        })
    }

    /// The table, empty when no row was drawn compressed.
    pub fn compression_table(&self) -> String {
        let f = |v: Option<f64>, digits: usize| v.map_or("-".into(), |v| format!("{v:.digits$}"));
        let mib = |b: Option<u64>| b.map(|b| b as f64 / (1024.0 * 1024.0));
        let mut lines = Vec::new();
        for r in &self.results {
            let Some(c) = &r.compression else { continue };
            let twin = self.uncompressed_twin(r);
            let plane = c.uv_error_texels.is_some();
            let mut cells = vec![
                r.technique.clone(),
                r.textures.clone(),
                r.view.clone(),
                settings_text(&r.settings),
                if plane {
                    f(Some(r.uv_error_texels.mean), 4)
                } else {
                    "-".into()
                },
                f(c.uv_error_texels, 4),
                f(twin.filter(|_| plane).map(|t| t.uv_error_texels.mean), 4),
                f(c.over_1_texel.map(|o| 100.0 * o), 2) + if plane { "%" } else { "" },
                f(c.flip, 4),
                format!(
                    "{:.3} ({})",
                    r.gpu_ms.median,
                    f(twin.map(|t| t.gpu_ms.median), 3)
                ),
                format!(
                    "{} ({})",
                    f(mib(c.texture_bytes), 2),
                    f(mib(c.uncompressed_texture_bytes), 2)
                ),
            ];
            lines.push(cells.clone());
            for m in &r.materials {
                let Some(mc) = &m.compression else { continue };
                cells[1] = format!("{} / {}", r.textures, m.material);
                cells[8] = f(mc.flip, 4);
                cells[10] = format!(
                    "{} ({})",
                    f(mib(mc.texture_bytes), 2),
                    f(mib(mc.uncompressed_texture_bytes), 2)
                );
                cells[9] = m
                    .gpu_ms
                    .as_ref()
                    .map_or("-".into(), |t| format!("{:.3}", t.median));
                lines.push(cells.clone());
            }
        }
        if lines.is_empty() {
            return String::new();
        }
        markdown_table(&Self::COMPRESSION_COLUMNS, lines)
    }
}

#[cfg(test)]
mod tests {
    use crate::bench::report::tests::synthetic_report;
    use crate::bench::report::CompressionCost;

    #[test]
    fn a_compressed_row_is_listed_beside_its_uncompressed_twin() {
        let mut report = synthetic_report();
        assert_eq!(report.compression_table(), "");
        let mut row = report.results[0].clone();
        row.textures = format!("{}:bc", row.textures);
        row.compression = Some(CompressionCost {
            uv_error_texels: Some(0.25),
            over_1_texel: Some(0.01),
            flip: Some(0.03),
            texture_bytes: Some(1 << 20),
            uncompressed_texture_bytes: Some(4 << 20),
        });
        report.results.push(row);
        let table = report.compression_table();
        let lines: Vec<&str> = table.lines().collect();
        assert_eq!(lines.len(), 3, "{table}");
        let cells: Vec<&str> = lines[2].split(" | ").collect();
        assert_eq!(cells[1], "bricks:bc");
        assert_eq!(&cells[5..9], ["0.2500", "0.0000", "1.00%", "0.0300"]);
        assert_eq!(cells[10].trim_end_matches(" |"), "1.00 (4.00)");
        let csv = report.csv();
        let last = csv.lines().last().unwrap();
        assert!(last.ends_with(",0.25,0.01,0.03,1048576,4194304"), "{last}");
    }
}
