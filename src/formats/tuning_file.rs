//! The tuning file (docs/tuning.md): JSON, `{"format": 1, "tunings": [TUNING, ...]}`, each
//! tuning a material's measurements under its key (`model::tuning`). Read whole and checked; an
//! error names the file and the line, column or field.

use crate::model::material_params::MAX_AUTO_BANDS;
use crate::model::tuning::{Tuning, TuningKey};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The version of the layout below.
pub const FORMAT: u32 = 1;

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TuningFile {
    pub format: u32,
    pub tunings: Vec<Tuning>,
}

impl TuningFile {
    /// The file at `path`; an empty one where there is no file yet.
    pub fn read(path: &Path) -> Result<TuningFile, String> {
        match std::fs::read_to_string(path) {
            Ok(text) => TuningFile::parse(&text).map_err(|e| format!("{}: {e}", path.display())),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(TuningFile {
                format: FORMAT,
                tunings: Vec::new(),
            }),
            Err(e) => Err(format!("cannot read {}: {e}", path.display())),
        }
    }

    /// Parses and checks a tuning file's text.
    pub fn parse(text: &str) -> Result<TuningFile, String> {
        let file: TuningFile = serde_json::from_str(text).map_err(|e| e.to_string())?;
        if file.format != FORMAT {
            return Err(format!(
                "format {} is not this tool's tuning format {FORMAT}",
                file.format
            ));
        }
        for (i, t) in file.tunings.iter().enumerate() {
            check(t).map_err(|e| format!("tunings[{i}]: {e}"))?;
        }
        Ok(file)
    }

    pub fn write(&self, path: &Path) -> Result<(), String> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
        let text = serde_json::to_string_pretty(self).expect("a tuning serialises");
        std::fs::write(path, text + "\n")
            .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }

    /// The tuning measured under exactly `key`.
    pub fn find(&self, key: &TuningKey) -> Option<&Tuning> {
        self.tunings.iter().find(|t| &t.key == key)
    }

    /// Keeps `tuning`, in place of one under the same key.
    pub fn put(&mut self, tuning: Tuning) {
        self.tunings.retain(|t| t.key != tuning.key);
        self.tunings.push(tuning);
    }
}

/// A tuning's numbers agree with each other: 1 to `MAX_AUTO_BANDS` bands of a positive width,
/// every candidate measured in each, no negative or non-finite time or error.
fn check(t: &Tuning) -> Result<(), String> {
    if !(1..=MAX_AUTO_BANDS).contains(&t.bands) {
        return Err(format!(
            "bands = {} is outside [1, {MAX_AUTO_BANDS}]",
            t.bands
        ));
    }
    if !(t.band_deg.is_finite() && t.band_deg > 0.0 && t.band_deg <= 90.0) {
        return Err(format!("band_deg = {} is outside (0, 90]", t.band_deg));
    }
    if t.candidates.is_empty() {
        return Err("no candidates".into());
    }
    for (i, c) in t.candidates.iter().enumerate() {
        if c.bands.len() != t.bands {
            return Err(format!(
                "candidates[{i}].bands has {} entries, not {}",
                c.bands.len(),
                t.bands
            ));
        }
        let bad = c.bands.iter().any(|m| {
            m.gpu_ms.is_nan()
                || m.gpu_ms < 0.0
                || m.mean_texels.is_nan()
                || m.mean_texels < 0.0
                || !(0.0..=1.0).contains(&m.over_1_texel)
                || m.gpu_ms_ci95
                    .is_some_and(|[low, high]| !(0.0 <= low && low <= high))
        });
        if bad {
            return Err(format!(
                "candidates[{i}]: a negative or NaN measurement, or an interval whose low end \
                 is above its high end"
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_line_or_the_field() {
        let e = TuningFile::parse("{\"format\": 1,\n \"tunings\": [}").unwrap_err();
        assert!(e.contains("line 2"), "{e}");
        let e = TuningFile::parse("{\"format\": 7, \"tunings\": []}").unwrap_err();
        assert!(e.contains("format 7"), "{e}");
        let bands_zero = r#"{"format": 1, "tunings": [{"key": {"height_hash": "0",
            "height_scale": "0.1", "tiling": "1", "device": "d", "driver": "v", "tool": "t",
            "grid": "g"}, "band_deg": 10.0, "bands": 0, "candidates": []}]}"#;
        let e = TuningFile::parse(bands_zero).unwrap_err();
        assert!(e.contains("tunings[0]: bands = 0"), "{e}");
        let foreign = bands_zero.replace("\"bands\": 0, \"candidates\": []", "\"bands\": 1, \"candidates\": [{\"config\": {\"technique\": \"cone\"}, \"bands\": []}]");
        let e = TuningFile::parse(&foreign).unwrap_err();
        assert!(e.contains("`cone` is not a technique auto draws"), "{e}");
        // An interval whose low end is above its high end.
        let measure = r#"{"mean_texels": 0.1, "over_1_texel": 0.0, "pixels": 9, "gpu_ms": 2.0"#;
        let band = |extra: &str| {
            bands_zero.replace(
                "\"bands\": 0, \"candidates\": []",
                &format!(
                    "\"bands\": 1, \"candidates\": [{{\"config\": {{\"technique\": \"pom\", \
                     \"min_layers\": 8, \"max_layers\": 32, \"steps\": 0}}, \"bands\": [{measure}{extra}}}]}}]"
                ),
            )
        };
        assert!(TuningFile::parse(&band(", \"gpu_ms_ci95\": [1.9, 2.1]")).is_ok());
        let e = TuningFile::parse(&band(", \"gpu_ms_ci95\": [2.1, 1.9]")).unwrap_err();
        assert!(
            e.contains("candidates[0]: a negative or NaN measurement"),
            "{e}"
        );
    }

    #[test]
    fn a_missing_file_is_an_empty_tuning() {
        let f = TuningFile::read(Path::new("/nonexistent/tuning.json")).unwrap();
        assert!(f.tunings.is_empty());
    }
}
