//! `report.html`: the benchmark on one page to look at, beside `report.md`. Self-contained in the
//! sense that matters for reading it anywhere: no network, no scripts, the style inline; the
//! images are the run's own files, named relative to the output folder.
//!
//! The page is written as well-formed XHTML (every element closed, only XML's five entities), so
//! the tests read it back with an XML parser and check what it names.

use crate::bench::report::{BenchReport, BenchResult, ErrorKind, NOT_CONVERGED};
use std::fmt::Write as _;
use std::path::Path;

const STYLE: &str = "body{font-family:sans-serif;margin:1.5em;color:#222}\
table{border-collapse:collapse;font-size:13px}\
th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}\
th{background:#eee}td:nth-child(-n+3){text-align:left}\
tr.not-converged td{background:#fff3e0}\
.view{display:flex;flex-wrap:wrap;gap:12px}\
figure{margin:0;border:1px solid #ddd;padding:4px}\
figure img{image-rendering:pixelated;vertical-align:top}\
figcaption{font-size:12px}";

/// Escapes text for an XHTML element or attribute.
pub(super) fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A table of `columns` and a row per entry of `rows`, every cell escaped.
pub(super) fn html_table<R: AsRef<[String]>>(w: &mut String, columns: &[&str], rows: Vec<R>) {
    let cell = |tag: &str, text: &str| format!("<{tag}>{}</{tag}>", escape(text));
    let header: Vec<String> = columns.iter().map(|c| cell("th", c)).collect();
    writeln!(w, "<table>\n<tr>{}</tr>", header.concat()).unwrap();
    for cells in rows {
        let cells: Vec<String> = cells.as_ref().iter().map(|c| cell("td", c)).collect();
        writeln!(w, "<tr>{}</tr>", cells.concat()).unwrap();
    }
    writeln!(w, "</table>").unwrap();
}

/// The name of a row's technique and setting, as the gallery's captions show it.
fn caption(r: &BenchResult) -> String {
    let settings: Vec<String> = r.settings.iter().map(|(k, v)| format!("{k}={v}")).collect();
    match settings.is_empty() {
        true => r.technique.clone(),
        false => format!("{} ({})", r.technique, settings.join(" ")),
    }
}

impl BenchReport {
    /// The text of `report.html`.
    pub fn html(&self) -> String {
        let mut out = String::new();
        let w = &mut out;
        self.write_head(w);
        self.write_results_table(w);
        self.write_material_table(w);
        self.write_temporal_html(w);
        self.write_gallery(w);
        writeln!(w, "</body>\n</html>").unwrap();
        out
    }

    /// The page's head and its first lines: the run's header, provenance and rounds, and the
    /// chart.
    fn write_head(&self, w: &mut String) {
        writeln!(w, "<!DOCTYPE html>").unwrap();
        writeln!(
            w,
            "<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">"
        )
        .unwrap();
        writeln!(
            w,
            "<head><meta charset=\"utf-8\"/><title>tmtechs benchmark</title><style>{STYLE}</style></head>"
        )
        .unwrap();
        writeln!(w, "<body>\n<h1>tmtechs benchmark</h1>").unwrap();
        writeln!(w, "<p>{}</p>", escape(&self.header())).unwrap();
        writeln!(w, "<p>{}</p>", escape(&self.provenance())).unwrap();
        writeln!(w, "<p>{}</p>", escape(&self.rounds_text())).unwrap();
        writeln!(
            w,
            "<p><img src=\"error_vs_time.png\" alt=\"mean texel error against GPU time\" \
             style=\"max-width:100%\"/></p>"
        )
        .unwrap();
        if !self.temporal.is_empty() {
            writeln!(
                w,
                "<p><img src=\"shimmer_vs_time.png\" alt=\"shimmer against GPU time\" \
                 style=\"max-width:100%\"/> (<a href=\"#shimmer\">the shimmer table and \
                 flipbooks</a>)</p>"
            )
            .unwrap();
        }
    }

    /// The results table, a row per result (the rows that did not converge marked), and what its
    /// colours and maps mean.
    fn write_results_table(&self, w: &mut String) {
        writeln!(w, "<h2>Results</h2>\n<table>").unwrap();
        let header: Vec<String> = Self::TABLE_COLUMNS
            .iter()
            .map(|c| format!("<th>{}</th>", escape(c)))
            .collect();
        writeln!(w, "<tr>{}</tr>", header.concat()).unwrap();
        for (r, cells) in self.results.iter().zip(self.table_cells()) {
            let class = match r.converged {
                true => "",
                false => " class=\"not-converged\"",
            };
            let cells: Vec<String> = cells
                .iter()
                .map(|c| format!("<td>{}</td>", escape(c)))
                .collect();
            writeln!(w, "<tr{class}>{}</tr>", cells.concat()).unwrap();
        }
        writeln!(w, "</table>").unwrap();
        writeln!(
            w,
            "<p>Rows on an orange background are {NOT_CONVERGED}. Error maps: texel error from 0 \
             (dark blue) to 4 or more texels (red); magenta where only one of the technique and \
             the exact surface covers the pixel; on a scene (error against the reference) the \
             error map is the FLIP map: FLIP per pixel from 0 (black) to 1 (light yellow). Cost \
             maps: height-map reads per pixel from 0 to 128 or more.</p>"
        )
        .unwrap();
    }

    /// The per-material table, where the rows have materials (a scene run).
    fn write_material_table(&self, w: &mut String) {
        if self.results.iter().any(|r| !r.materials.is_empty()) {
            writeln!(w, "<h2>Per material</h2>").unwrap();
            html_table(w, &Self::MATERIAL_COLUMNS, self.material_cells());
        }
    }

    /// The gallery: per view, every technique's picture, error map, FLIP map (when it is not the
    /// error map already) and cost map side by side.
    fn write_gallery(&self, w: &mut String) {
        for view in self.views() {
            let first = self.results.iter().find(|r| r.view == view);
            let title = match first.map(|r| r.view_deg).filter(|d| d.is_finite()) {
                Some(deg) => format!("{deg} degrees from the normal"),
                None => format!("view {view}"),
            };
            writeln!(w, "<h2>{}</h2>\n<div class=\"view\">", escape(&title)).unwrap();
            for r in self.results.iter().filter(|r| r.view == view) {
                let name = escape(&caption(r));
                let error = match r.error {
                    ErrorKind::UvOracle => {
                        format!("mean texel error {:.3}", r.uv_error_texels.mean)
                    }
                    ErrorKind::ImageVsReference => format!(
                        "mean FLIP {:.4} against the reference",
                        r.image_flip.unwrap_or(0.0)
                    ),
                };
                let flip = match &r.flip_map {
                    Some(f) if *f != r.error_map => {
                        format!("<img src=\"{}\" alt=\"{name}: FLIP map\"/>", escape(f))
                    }
                    _ => String::new(),
                };
                writeln!(
                    w,
                    "<figure><img src=\"{}\" alt=\"{name}\"/><img src=\"{}\" alt=\"{name}: error \
                     map\"/>{flip}<img src=\"{}\" alt=\"{name}: cost map\"/><figcaption>{name}: {:.3} \
                     ms, {:.1} height reads per pixel, {error}</figcaption></figure>",
                    escape(&r.picture),
                    escape(&r.error_map),
                    escape(&r.cost_map),
                    r.gpu_ms.median,
                    r.samples_per_pixel.mean,
                )
                .unwrap();
            }
            writeln!(w, "</div>").unwrap();
        }
    }

    pub fn write_html(&self, path: &Path) -> Result<(), String> {
        std::fs::write(path, self.html())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}

/// What a report page names, read back with an XML parser: the images' `src`, and the number of
/// cells in each table row. For the tests, and for anyone checking a page.
pub fn page_contents(html: &str) -> Result<(Vec<String>, Vec<usize>), String> {
    let doc = roxmltree::Document::parse_with_options(
        html,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .map_err(|e| format!("report.html is not well-formed: {e}"))?;
    let images = doc
        .descendants()
        .filter(|n| n.has_tag_name("img"))
        .map(|n| n.attribute("src").unwrap_or_default().to_string())
        .collect();
    let rows = doc
        .descendants()
        .filter(|n| n.has_tag_name("tr"))
        .map(|tr| {
            tr.children()
                .filter(|c| c.has_tag_name("td") || c.has_tag_name("th"))
                .count()
        })
        .collect();
    Ok((images, rows))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bench::report::tests::synthetic_report;

    #[test]
    fn page_names_every_picture_and_has_full_rows() {
        let mut report = synthetic_report();
        report.results[0].technique = "a<b&\"c\"".into();
        let (images, rows) = page_contents(&report.html()).unwrap();
        assert_eq!(images[0], "error_vs_time.png");
        for r in &report.results {
            assert!(images.contains(&r.picture) && images.contains(&r.error_map));
            assert!(images.contains(&r.cost_map));
        }
        for r in &report.results {
            assert!(images.contains(r.flip_map.as_ref().unwrap()));
        }
        assert_eq!(images.len(), 1 + 4 * report.results.len());
        assert_eq!(rows.len(), 1 + report.results.len());
        assert!(rows.iter().all(|n| *n == BenchReport::TABLE_COLUMNS.len()));
        assert!(report.html().contains("class=\"not-converged\""));
    }
}
