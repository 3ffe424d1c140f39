//! MTL material libraries: finding the files, reading them with tobj, and turning tobj's materials
//! into [`ObjMaterial`]s with resolved texture paths.
//!
//! Real files name their textures loosely: Windows backslashes, a different letter case from the
//! file on disk, map options such as `-bm 0.5` before the name. This module owns that leniency, so
//! the rest of the project sees either a path that exists or `None` with a warning saying why.
//!
//! Which MTL key fills which map (the meaning follows Sponza's README, see assets/README.md: the one real
//! MTL this project ships against, where `map_Bump` and `norm` name tangent-space normal maps):
//!
//! | map | keys (first found wins) |
//! |---|---|
//! | colour | `map_Kd` |
//! | normal | `norm`, then `map_Bump` / `map_bump` / `bump` (tobj folds these three into `normal_texture`) |
//! | height | `disp`, `map_Disp`, `map_disp` (tobj keeps them in `unknown_param`) |
//! | specular | `map_Ks` |
//! | alpha mask | `map_d` |
//!
//! Older MTL files (McGuire's original Sponza among them) use `bump` for a greyscale bump map,
//! which this reads as a normal map: such a scene reassigns the map in its XML, where every
//! material's conventions live (docs/architecture.md, section 7). Sponza's height maps are not in
//! its MTL at all.

use crate::model::imported::ObjMaterial;
use std::path::{Component, Path, PathBuf};

/// Map options of the MTL specification and how many arguments each takes; `-o`, `-s` and `-t` take
/// one to three numbers, handled apart.
const OPTIONS: [(&str, usize); 10] = [
    ("-blendu", 1),
    ("-blendv", 1),
    ("-cc", 1),
    ("-clamp", 1),
    ("-bm", 1),
    ("-boost", 1),
    ("-texres", 1),
    ("-imfchan", 1),
    ("-type", 1),
    ("-mm", 2),
];

/// Materials read from the libraries an OBJ names, in tobj's order (so tobj's `material_id`
/// indexes them), with the warnings met on the way.
#[derive(Default)]
pub(super) struct Libraries {
    /// Each tobj material with the MTL file it came from (texture paths are relative to its folder).
    pub sources: Vec<PathBuf>,
    pub warnings: Vec<String>,
}

impl Libraries {
    /// Reads the library `name` given by an `mtllib` line of `obj`; never fails, a missing or broken
    /// library is a warning and contributes no materials.
    pub fn load(&mut self, obj: &Path, name: &Path) -> tobj::MTLLoadResult {
        let folder = obj.parent().unwrap_or(Path::new(""));
        let name = name.to_string_lossy();
        // `mtllib a.mtl b.mtl` names two files, `mtllib my lib.mtl` one with a space: try the whole.
        let files: Vec<&str> = match find(folder, &name) {
            Some(_) => vec![&name],
            None => name.split_whitespace().collect(),
        };
        let mut materials = Vec::new();
        for file in files {
            let Some(path) = find(folder, file) else {
                self.warnings.push(format!(
                    "{}: material library `{file}` not found in {}; its faces use the model's material",
                    obj.display(),
                    folder.display()
                ));
                continue;
            };
            match read(&path) {
                Ok(mats) => {
                    self.sources.extend(mats.iter().map(|_| path.clone()));
                    materials.extend(mats);
                }
                Err(message) => self.warnings.push(format!(
                    "{message}; its faces use the model's material (required by {})",
                    obj.display()
                )),
            }
        }
        // A name defined twice means the later definition, as tobj has it.
        let names = materials
            .iter()
            .enumerate()
            .map(|(i, m)| (m.name.clone(), i))
            .collect();
        Ok((materials, names))
    }

    /// Converts tobj's materials, resolving their maps; missing texture files become warnings.
    pub fn convert(&mut self, materials: &[tobj::Material]) -> Vec<ObjMaterial> {
        materials
            .iter()
            .zip(&self.sources)
            .map(|(m, mtl)| convert(m, mtl, &mut self.warnings))
            .collect()
    }
}

/// Parses one MTL file; the error names the file and, where it can be found, the line.
fn read(path: &Path) -> Result<Vec<tobj::Material>, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    let text = match std::str::from_utf8(&bytes) {
        Ok(text) => text,
        Err(e) => {
            let line = super::scan::line_of(&bytes, e.valid_up_to());
            return Err(format!("{}:{line}: not UTF-8 text", path.display()));
        }
    };
    let text = &colours_with_three_numbers(text).map_err(|e| format!("{}:{e}", path.display()))?;
    let parse = |text: &str| tobj::load_mtl_buf(&mut text.as_bytes());
    match parse(text) {
        Ok((materials, _)) => Ok(materials),
        Err(e) => {
            let at = super::scan::first_failing_line(text, |prefix| parse(prefix).is_err())
                .map_or(String::new(), |line| format!(":{line}"));
            Err(format!("{}{at}: {e}", path.display()))
        }
    }
}

/// The MTL colour statements (`Ka`, `Kd`, `Ks`, `Ke`) with three numbers each, as tobj needs
/// (it panics on fewer). One number is a grey, as the MTL specification has it (`Kd 0.8` is
/// `Kd 0.8 0.8 0.8`); none or two is an error naming the line.
fn colours_with_three_numbers(text: &str) -> Result<String, String> {
    let mut out = String::with_capacity(text.len() + 16);
    for (i, line) in text.split_inclusive('\n').enumerate() {
        let mut words = line.split_whitespace();
        let key = words.next();
        if !matches!(key, Some("Ka" | "Kd" | "Ks" | "Ke")) {
            out.push_str(line);
            continue;
        }
        let key = key.unwrap_or_default();
        let values: Vec<&str> = words.take(3).collect();
        match values[..] {
            [grey] => out.push_str(&format!("{key} {grey} {grey} {grey}\n")),
            [_, _, _] => out.push_str(line),
            _ => {
                return Err(format!(
                    "{}: `{key}` has {} numbers; it takes three (r g b) or one (a grey)",
                    i + 1,
                    values.len()
                ))
            }
        }
    }
    Ok(out)
}

fn convert(m: &tobj::Material, mtl: &Path, warnings: &mut Vec<String>) -> ObjMaterial {
    let param = |keys: &[&str]| keys.iter().find_map(|k| m.unknown_param.get(*k)).cloned();
    let mut map = |what: &str, value: Option<String>| {
        let value = value?;
        let name = strip_options(&value);
        let folder = mtl.parent().unwrap_or(Path::new(""));
        let found = find(folder, name);
        if found.is_none() {
            warnings.push(format!(
                "{}: material `{}`: {what} map `{name}` not found in {}",
                mtl.display(),
                m.name,
                folder.display()
            ));
        }
        found
    };
    let defaults = ObjMaterial::default();
    let alpha_map = map("alpha", m.dissolve_texture.clone());
    ObjMaterial {
        name: m.name.clone(),
        colour_map: map("colour", m.diffuse_texture.clone()),
        normal_map: map("normal", param(&["norm"]).or(m.normal_texture.clone())),
        height_map: map("height", param(&["disp", "map_Disp", "map_disp"])),
        specular_map: map("specular", m.specular_texture.clone()),
        alpha_test: alpha_map.is_some(),
        double_sided: alpha_map.is_some(),
        alpha_map,
        diffuse: m.diffuse.unwrap_or(defaults.diffuse),
        specular: m.specular.unwrap_or(defaults.specular),
        shininess: m.shininess.unwrap_or(defaults.shininess),
        ..defaults
    }
}

/// The file name of a map statement's value, without the options before it
/// (`-bm 0.3 -o 0 0.5 bricks.png` -> `bricks.png`). The name may contain spaces.
fn strip_options(value: &str) -> &str {
    let mut rest = value.trim();
    loop {
        let (word, after) = split_word(rest);
        let args = match OPTIONS.iter().find(|(o, _)| *o == word) {
            Some(&(_, n)) => n,
            // Up to three numbers follow these.
            None if matches!(word, "-o" | "-s" | "-t") => {
                let mut tail = after;
                for _ in 0..3 {
                    let (number, next) = split_word(tail);
                    if number.parse::<f32>().is_err() {
                        break;
                    }
                    tail = next;
                }
                rest = tail;
                continue;
            }
            None => return rest,
        };
        rest = (0..args).fold(after, |tail, _| split_word(tail).1);
    }
}

/// The first whitespace-separated word of `s` and what follows it, trimmed.
fn split_word(s: &str) -> (&str, &str) {
    let s = s.trim_start();
    let end = s.find(char::is_whitespace).unwrap_or(s.len());
    (&s[..end], s[end..].trim_start())
}

/// The existing file `name` relative to `folder` (or absolute). Backslashes count as separators,
/// and a path component with no exact match takes the folder entry equal to it ignoring case.
pub(super) fn find(folder: &Path, name: &str) -> Option<PathBuf> {
    let name = name.trim();
    if name.is_empty() {
        return None;
    }
    let relative = PathBuf::from(name.replace('\\', "/"));
    let exact = folder.join(&relative);
    if exact.is_file() {
        return Some(exact);
    }
    let mut path = folder.to_path_buf();
    for component in relative.components() {
        path = match component {
            Component::Normal(part) if !path.join(part).exists() => {
                let wanted = part.to_string_lossy().to_lowercase();
                let entries = std::fs::read_dir(if path.as_os_str().is_empty() {
                    Path::new(".")
                } else {
                    &path
                })
                .ok()?;
                let entry = entries
                    .flatten()
                    .find(|e| e.file_name().to_string_lossy().to_lowercase() == wanted)?;
                path.join(entry.file_name())
            }
            other => path.join(other),
        };
    }
    path.is_file().then_some(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_before_the_name_are_dropped() {
        assert_eq!(strip_options("bricks.png"), "bricks.png");
        assert_eq!(strip_options("  -bm 0.3 bricks.png "), "bricks.png");
        assert_eq!(
            strip_options("-o 0 0.5 -s 2 -clamp on my bricks.png"),
            "my bricks.png"
        );
        assert_eq!(strip_options("-mm 0 1 -t 1 1 1 a.png"), "a.png");
        assert_eq!(strip_options("-bm"), "");
    }
}
