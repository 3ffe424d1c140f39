//! `tmtechs check-textures FILES...`: the texture-convention check (`formats::convention`) on image
//! files without a scene. The files (or every image in a folder) are sorted into normal maps and
//! grey maps by their names, as texture sets name them (`*normal*`, `*_nh*` for packed
//! normal+height; `*height*`, `*depth*`, `*disp*`, `*bump*` for grey maps), and each normal map is
//! checked against the grey map of its folder whose name matches its own best (a packed map
//! against its own alpha). The result
//! says which conventions the maps show and, for a declaration given on the command line, whether
//! they agree with it.

use crate::formats::convention::{self, Agreement, Probe};
use crate::formats::image::{load_height_from_alpha, load_map, MapKind};
use crate::model::material::{HeightKind, NormalY};
use std::path::{Path, PathBuf};

/// The largest side accepted (the files are only read on the CPU here).
const MAX_SIZE: u32 = 16384;

/// What a file is, by its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Role {
    Normal,
    /// A normal map with the height in its alpha channel.
    Packed,
    Grey,
}

fn role_of(path: &Path) -> Option<Role> {
    let name = path.file_stem()?.to_string_lossy().to_lowercase();
    let grey = ["height", "depth", "disp", "bump"]
        .iter()
        .any(|w| name.contains(w));
    let normal = name.contains("normal");
    if (normal && grey) || name.ends_with("_nh") {
        Some(Role::Packed)
    } else if normal {
        Some(Role::Normal)
    } else if grey {
        Some(Role::Grey)
    } else {
        None
    }
}

fn is_image(path: &Path) -> bool {
    path.extension().is_some_and(|e| {
        let e = e.to_string_lossy().to_lowercase();
        ["png", "jpg", "jpeg", "tga", "bmp", "tif", "tiff", "exr"].contains(&e.as_str())
    })
}

/// One normal map checked against one grey map (or its own alpha).
#[derive(Clone, Debug)]
pub struct PairCheck {
    pub normal: PathBuf,
    /// The grey map; `None` for a packed map's alpha.
    pub grey: Option<PathBuf>,
    /// The grey map read as a height map (white = high).
    pub agreement: Agreement,
}

impl PairCheck {
    /// The conventions the maps show: `normal_y="gl" height_kind="depth"`, or why they do not
    /// tell.
    pub fn verdict(&self) -> String {
        match self.agreement.detected() {
            Some((inverted, normal_y)) => {
                let kind = match (self.grey.is_none(), inverted) {
                    (true, false) => "normal-alpha",
                    (true, true) => "normal-alpha, but its alpha is a depth (white = deep)",
                    (false, false) => "height",
                    (false, true) => "depth",
                };
                format!("normal_y=\"{}\" height_kind=\"{kind}\"", normal_y.name())
            }
            None => format!(
                "inconclusive (a correlation is within +-{} of zero)",
                convention::THRESHOLD
            ),
        }
    }

    /// The problem with a declaration, as a material would state it (`None`: it agrees, or the
    /// maps do not tell).
    pub fn problem(&self, normal_y: NormalY, kind: HeightKind) -> Option<String> {
        // The grey map was read as a height map: a declared depth map is judged with x flipped.
        let mut a = self.agreement;
        if kind == HeightKind::Depth {
            a.x = -a.x;
            a.y_dx = -a.y_dx;
        }
        let kind = if self.grey.is_none() {
            HeightKind::NormalAlpha
        } else {
            kind
        };
        a.problem(normal_y, kind)
    }
}

/// Checks the normal and grey maps among `paths` (files, or folders whose images are taken).
/// Errors name the file that could not be read, or say that no pair was found.
pub fn check_files(paths: &[PathBuf]) -> Result<Vec<PairCheck>, String> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            let mut inside: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(|e| format!("{}: {e}", path.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| is_image(p))
                .collect();
            inside.sort();
            files.extend(inside);
        } else if path.is_file() {
            files.push(path.clone());
        } else {
            return Err(format!("no such file or folder {}", path.display()));
        }
    }
    let classified: Vec<(PathBuf, Role)> = files
        .into_iter()
        .filter_map(|p| role_of(&p).map(|r| (p, r)))
        .collect();
    let folder = |p: &Path| p.parent().map(Path::to_path_buf);
    let mut checks = Vec::new();
    for (normal, role) in &classified {
        if *role == Role::Grey {
            continue;
        }
        let normal_probe = probe(normal, MapKind::Normal)?;
        if *role == Role::Packed {
            let alpha = load_height_from_alpha(normal, MAX_SIZE).map_err(|e| e.to_string())?;
            let height = Probe::of(&alpha, false).ok_or("a packed map without heights")?;
            checks.push(pair(normal, None, &normal_probe, &height)?);
            continue;
        }
        let greys: Vec<&PathBuf> = classified
            .iter()
            .filter(|(g, r)| *r == Role::Grey && folder(g) == folder(normal))
            .map(|(g, _)| g)
            .collect();
        for grey in partners(normal, &greys) {
            let height = probe(grey, MapKind::Height)?;
            checks.push(pair(normal, Some(grey), &normal_probe, &height)?);
        }
    }
    if checks.is_empty() {
        return Err(format!(
            "no normal map with a grey map beside it among {} (names: *normal*, *_nh* packed; \
             *height*, *depth*, *disp*, *bump*)",
            paths
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    Ok(checks)
}

/// The grey maps of a normal map's folder that belong to it: those whose names share the longest
/// common prefix with its name (`lion_normal` and `lion_bump`, not `vase_round_bump`), at least
/// three characters of it unless the folder has one grey map only.
fn partners<'a>(normal: &Path, greys: &[&'a PathBuf]) -> Vec<&'a PathBuf> {
    if greys.len() == 1 {
        return greys.to_vec();
    }
    let stem = |p: &Path| p.file_stem().map(|s| s.to_string_lossy().to_lowercase());
    let name = stem(normal).unwrap_or_default();
    let shared = |g: &Path| {
        let other = stem(g).unwrap_or_default();
        name.chars()
            .zip(other.chars())
            .take_while(|(a, b)| a == b)
            .count()
    };
    let best = greys.iter().map(|g| shared(g)).max().unwrap_or(0);
    if best < 3 {
        return Vec::new();
    }
    greys
        .iter()
        .copied()
        .filter(|g| shared(g) == best)
        .collect()
}

fn probe(path: &Path, kind: MapKind) -> Result<Probe, String> {
    let data = load_map(path, kind, MAX_SIZE).map_err(|e| e.to_string())?;
    Probe::of(&data, kind == MapKind::Normal)
        .ok_or_else(|| format!("{}: not a map of the expected format", path.display()))
}

fn pair(
    normal: &Path,
    grey: Option<&PathBuf>,
    normal_probe: &Probe,
    height: &Probe,
) -> Result<PairCheck, String> {
    let agreement = convention::agreement(normal_probe, height)
        .ok_or_else(|| format!("{}: no agreement could be computed", normal.display()))?;
    Ok(PairCheck {
        normal: normal.to_path_buf(),
        grey: grey.cloned(),
        agreement,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roles_come_from_names_as_sets_name_their_files() {
        let role = |n: &str| role_of(Path::new(n));
        assert_eq!(role("Bricks102_1K-JPG_NormalGL.jpg"), Some(Role::Normal));
        assert_eq!(role("Bricks102_1K-JPG_Displacement.jpg"), Some(Role::Grey));
        assert_eq!(role("cube_depth.png"), Some(Role::Grey));
        assert_eq!(role("spnza_bricks_a_bump.png"), Some(Role::Grey));
        assert_eq!(role("rockwall_NH.tga"), Some(Role::Packed));
        assert_eq!(role("monsterfrog_normal_height.png"), Some(Role::Packed));
        assert_eq!(role("texture_bricks.jpg"), None);
    }

    #[test]
    fn a_normal_map_pairs_with_the_grey_map_named_like_it() {
        let greys = [
            PathBuf::from("t/lion_bump.png"),
            PathBuf::from("t/sponza_arch_bump.png"),
            PathBuf::from("t/sponza_column_a_bump.png"),
        ];
        let refs: Vec<&PathBuf> = greys.iter().collect();
        let found = |n: &str| partners(Path::new(n), &refs);
        assert_eq!(found("t/lion_normal.png"), vec![&greys[0]]);
        assert_eq!(found("t/sponza_arch_normal.png"), vec![&greys[1]]);
        assert!(found("t/chain_texture_normal.png").is_empty());
        assert_eq!(
            partners(Path::new("t/x_normal.png"), &refs[..1]),
            vec![&greys[0]]
        );
    }

    #[test]
    fn a_folder_without_pairs_is_an_error_naming_it() {
        let e = check_files(&[PathBuf::from("tests")]).unwrap_err();
        assert!(e.contains("no normal map") && e.contains("tests"), "{e}");
        let e = check_files(&[PathBuf::from("no/such/dir")]).unwrap_err();
        assert!(e.contains("no/such/dir"), "{e}");
    }
}
