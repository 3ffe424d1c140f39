//! `tmtechs check-textures FILES...`: the texture-convention check (`formats::convention`) on image
//! files without a scene. The maps can be named ([`NamedMaps`]: a normal map and its grey map, or a
//! packed normal+height map), whatever their files are called. Otherwise the files (or every file
//! in a folder) are sorted into normal maps and grey maps by their names, as texture sets name them
//! (`*normal*`; `*_nh*`, `*normheight*` or both words for packed normal+height; `*height*`,
//! `*depth*`, `*disp*`, `*bump*`, `*elevation*` for grey maps), and each normal map is checked
//! against the grey map of its folder whose name matches its own best (a packed map against its
//! own alpha). Every file looked at and not checked is reported with the reason. The result says
//! which conventions the maps show and, for a declaration given on the command line, whether they
//! agree with it.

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

/// The words of a grey map's file name.
const GREY_WORDS: [&str; 5] = ["height", "depth", "disp", "bump", "elevation"];

fn role_of(path: &Path) -> Option<Role> {
    let name = path.file_stem()?.to_string_lossy().to_lowercase();
    let grey = GREY_WORDS.iter().any(|w| name.contains(w));
    let normal = name.contains("normal");
    let packed = name.ends_with("_nh") || name.contains("normheight");
    if (normal && grey) || packed {
        Some(Role::Packed)
    } else if normal {
        Some(Role::Normal)
    } else if grey {
        Some(Role::Grey)
    } else {
        None
    }
}

/// The image files read here, by extension.
const IMAGE_EXTENSIONS: [&str; 9] = [
    "png", "jpg", "jpeg", "tga", "bmp", "tif", "tiff", "exr", "webp",
];

/// Why `path` is not read as an image; `None` where it is one.
fn not_an_image(path: &Path) -> Option<String> {
    let ext = path.extension().map(|e| e.to_string_lossy().to_lowercase());
    match ext.as_deref() {
        Some(e) if IMAGE_EXTENSIONS.contains(&e) => None,
        Some(e @ ("dds" | "ktx" | "ktx2")) => Some(format!(
            "a block-compressed .{e} file, which is not decoded (save it as PNG to check it)"
        )),
        _ if path.is_dir() => Some("a folder inside a folder (not searched)".into()),
        _ => Some(format!(
            "not an image file it reads ({})",
            IMAGE_EXTENSIONS.join(", ")
        )),
    }
}

/// Maps named on the command line: checked as named, whatever their files are called.
#[derive(Clone, Debug, Default)]
pub struct NamedMaps {
    /// A normal map and the grey map (height or depth) to check it against.
    pub pair: Option<(PathBuf, PathBuf)>,
    /// A normal map with the height in its alpha channel.
    pub packed: Option<PathBuf>,
}

/// What `check_files` found: the pairs checked, and each file looked at and not checked, with why.
#[derive(Clone, Debug)]
pub struct CheckReport {
    pub checks: Vec<PairCheck>,
    pub skipped: Vec<(PathBuf, String)>,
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

/// Checks the maps `named`, and the normal and grey maps among `paths` (files, or folders whose
/// files are taken). Errors name the file that could not be read, or say that no pair was found
/// (listing what was skipped and why).
pub fn check_files(paths: &[PathBuf], named: &NamedMaps) -> Result<CheckReport, String> {
    let mut checks = Vec::new();
    if let Some((normal, grey)) = &named.pair {
        let height = probe(grey, MapKind::Height)?;
        checks.push(pair(
            normal,
            Some(grey),
            &probe(normal, MapKind::Normal)?,
            &height,
        )?);
    }
    if let Some(packed) = &named.packed {
        checks.push(packed_check(packed)?);
    }
    let mut skipped = Vec::new();
    let named_files: Vec<&PathBuf> = named
        .pair
        .iter()
        .flat_map(|(n, g)| [n, g])
        .chain(&named.packed)
        .collect();
    let files = listed_files(paths, &mut skipped)?
        .into_iter()
        .filter(|f| !named_files.contains(&f));
    let mut classified: Vec<(PathBuf, Role)> = Vec::new();
    for file in files {
        match role_of(&file) {
            Some(role) => classified.push((file, role)),
            None => skipped.push((file, UNNAMED.into())),
        }
    }
    checks.extend(check_by_name(&classified, &mut skipped)?);
    if checks.is_empty() {
        let listed = paths
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>();
        let reasons = skipped
            .iter()
            .map(|(f, why)| format!("\n  {}: {why}", f.display()));
        return Err(format!(
            "no normal map with a grey map beside it among {} (names: *normal*, *_nh* packed; \
             *height*, *depth*, *disp*, *bump*, *elevation*; or name them with --normal and \
             --height, or --packed){}",
            listed.join(", "),
            reasons.collect::<String>()
        ));
    }
    skipped.sort();
    Ok(CheckReport { checks, skipped })
}

/// Why a file whose name says no role is skipped.
const UNNAMED: &str = "its name says neither normal map nor grey map (name it with --normal, \
                       --height or --packed to check it)";

/// The image files of `paths` (a folder's in name order); every other file of a folder goes to
/// `skipped` with the reason.
fn listed_files(
    paths: &[PathBuf],
    skipped: &mut Vec<(PathBuf, String)>,
) -> Result<Vec<PathBuf>, String> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            let mut inside: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(|e| format!("{}: {e}", path.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .collect();
            inside.sort();
            for file in inside {
                match not_an_image(&file) {
                    Some(why) => skipped.push((file, why)),
                    None => files.push(file),
                }
            }
        } else if path.is_file() {
            match not_an_image(path) {
                Some(why) => skipped.push((path.clone(), why)),
                None => files.push(path.clone()),
            }
        } else {
            return Err(format!("no such file or folder {}", path.display()));
        }
    }
    Ok(files)
}

/// Each normal map of `classified` against its partners by name, a packed one against its alpha;
/// maps left without a partner go to `skipped`.
fn check_by_name(
    classified: &[(PathBuf, Role)],
    skipped: &mut Vec<(PathBuf, String)>,
) -> Result<Vec<PairCheck>, String> {
    let folder = |p: &Path| p.parent().map(Path::to_path_buf);
    let mut checks = Vec::new();
    let mut paired: Vec<&PathBuf> = Vec::new();
    for (normal, role) in classified {
        match role {
            Role::Grey => continue,
            Role::Packed => {
                checks.push(packed_check(normal)?);
                continue;
            }
            Role::Normal => {}
        }
        let greys: Vec<&PathBuf> = classified
            .iter()
            .filter(|(g, r)| *r == Role::Grey && folder(g) == folder(normal))
            .map(|(g, _)| g)
            .collect();
        let partners = partners(normal, &greys);
        if partners.is_empty() {
            let why = "a normal map with no grey map named like it beside it (name the pair \
                       with --normal and --height)";
            skipped.push((normal.clone(), why.into()));
            continue;
        }
        let normal_probe = probe(normal, MapKind::Normal)?;
        for grey in partners {
            let height = probe(grey, MapKind::Height)?;
            checks.push(pair(normal, Some(grey), &normal_probe, &height)?);
            paired.push(grey);
        }
    }
    for (grey, role) in classified {
        if *role == Role::Grey && !paired.contains(&grey) {
            let why = "a grey map no normal map beside it is named like (name the pair with \
                       --normal and --height)";
            skipped.push((grey.clone(), why.into()));
        }
    }
    Ok(checks)
}

/// A packed normal+height map checked against its own alpha.
fn packed_check(path: &Path) -> Result<PairCheck, String> {
    let alpha = load_height_from_alpha(path, MAX_SIZE).map_err(|e| e.to_string())?;
    let height = Probe::of(&alpha, false)
        .ok_or_else(|| format!("{}: a packed map without heights", path.display()))?;
    pair(path, None, &probe(path, MapKind::Normal)?, &height)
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
        assert_eq!(role("elevation_surface.jpg"), Some(Role::Grey));
        assert_eq!(role("bricks_normheight.png"), Some(Role::Packed));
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
    fn a_folder_without_pairs_is_an_error_naming_it_and_what_it_skipped() {
        let none = NamedMaps::default();
        let e = check_files(&[PathBuf::from("tests")], &none).unwrap_err();
        assert!(e.contains("no normal map") && e.contains("tests"), "{e}");
        assert!(e.contains("tests/auto.rs: not an image file"), "{e}");
        assert!(e.contains("tests/golden: a folder inside a folder"), "{e}");
        let e = check_files(&[PathBuf::from("no/such/dir")], &none).unwrap_err();
        assert!(e.contains("no/such/dir"), "{e}");
    }
}
