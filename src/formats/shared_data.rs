//! Where the data made by others lives. The real texture sets and the frog are in the repository's
//! `assets/` (with their sources and licences in `assets/README.md`), so a clone tests on its own.
//! Crytek Sponza (92 MB) stays outside: it is found in a git-ignored `assets/sponza/`, else in the
//! `shared/` folder beside the repository (`shared/sponza/`), or where `$TMTECHS_SHARED_DIR` says.
//! One place finds each, so every test, scene and command that needs them says the same thing
//! when they are absent, and the tests that need Sponza skip (or, under CI, fail) in one way.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The environment variable that overrides the shared folder (for a checkout not beside it).
pub const SHARED_DIR_VAR: &str = "TMTECHS_SHARED_DIR";

/// The environment variable naming the file where tests that skip append their names
/// (`scripts/test.sh` sets it and lists them in its closing line).
pub const SKIP_LOG_VAR: &str = "TMTECHS_SKIP_LOG";

/// The repository's `assets/` folder: the real texture sets the tests, scenes and benchmark use.
pub fn assets_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets")
}

/// The shared data folder: `$TMTECHS_SHARED_DIR` if set, else the first `shared/` holding a
/// `sponza/` or `textures/` beside or above the crate, the current folder or the executable (CI
/// clones the repository into a fresh folder with `shared/` beside it). The error says where it
/// looked.
pub fn shared_dir() -> Result<PathBuf, String> {
    if let Some(dir) = std::env::var_os(SHARED_DIR_VAR) {
        let dir = PathBuf::from(dir);
        return if is_shared(&dir) {
            Ok(dir)
        } else {
            Err(format!(
                "{SHARED_DIR_VAR}={} has no sponza/ or textures/",
                dir.display()
            ))
        };
    }
    let mut starts = vec![PathBuf::from(env!("CARGO_MANIFEST_DIR"))];
    starts.extend(std::env::current_dir().ok());
    starts.extend(
        std::env::current_exe()
            .ok()
            .and_then(|e| e.parent().map(Path::to_path_buf)),
    );
    starts.dedup();
    for start in &starts {
        // A few levels up: the repository root from target/debug/deps is four.
        for dir in start.ancestors().take(6) {
            let shared = dir.join("shared");
            if is_shared(&shared) {
                return Ok(shared);
            }
        }
    }
    let looked: Vec<String> = starts.iter().map(|s| s.display().to_string()).collect();
    Err(format!(
        "no shared/ folder (with sponza/ or textures/) beside or above {}, and {SHARED_DIR_VAR} is unset",
        looked.join(", ")
    ))
}

/// The Sponza folder (holding `sponza.obj`): `assets/sponza/`, else the shared folder's `sponza/`.
/// The error names every place looked at and where to get it.
pub fn sponza_dir() -> Result<PathBuf, String> {
    let in_assets = assets_dir().join("sponza");
    if is_sponza(&in_assets) {
        return Ok(in_assets);
    }
    let shared = shared_dir().map(|d| d.join("sponza"));
    match shared {
        Ok(dir) if is_sponza(&dir) => Ok(dir),
        Ok(dir) => Err(sponza_missing(&in_assets, &dir.display().to_string())),
        Err(why) => Err(sponza_missing(&in_assets, &why)),
    }
}

fn sponza_missing(in_assets: &Path, shared: &str) -> String {
    format!(
        "Sponza not found (no sponza.obj in {} nor in {shared}); see assets/README.md for where to \
         get it",
        in_assets.display()
    )
}

/// For a test that needs Sponza: its folder, or `None` after recording that `test` is skipped
/// (on stderr and in `$TMTECHS_SKIP_LOG`). Under `CI=true` a missing Sponza fails the test
/// instead, so CI always runs what needs it.
pub fn sponza_for_test(test: &str) -> Option<PathBuf> {
    match sponza_dir() {
        Ok(dir) => Some(dir),
        Err(why) if std::env::var("CI").is_ok_and(|v| v == "true") => {
            panic!("{test}: {why} (CI=true: tests that need Sponza must run)")
        }
        Err(why) => skipped(test, &why),
    }
}

/// Records that `test` is skipped, and why (on stderr and in `$TMTECHS_SKIP_LOG`).
fn skipped(test: &str, why: &str) -> Option<PathBuf> {
    eprintln!("skipped {test}: {why}");
    if let Some(log) = std::env::var_os(SKIP_LOG_VAR) {
        if let Ok(mut file) = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(log)
        {
            let _ = writeln!(file, "{test}");
        }
    }
    None
}

/// For a test that reads Khronos glTF sample model `name`: its file (`NAME/NAME.glb` or
/// `NAME/NAME.gltf` in `assets/gltf-samples/`, else in the shared folder's `gltf-samples/`), or
/// `None` after recording that `test` is skipped. Third-party files that the repository never
/// holds, so their tests skip without them, under CI too.
pub fn gltf_sample_for_test(name: &str, test: &str) -> Option<PathBuf> {
    let mut folders = vec![assets_dir().join("gltf-samples")];
    folders.extend(shared_dir().ok().map(|d| d.join("gltf-samples")));
    let found = folders.iter().find_map(|folder| {
        ["glb", "gltf"]
            .iter()
            .map(|ext| folder.join(name).join(format!("{name}.{ext}")))
            .find(|file| file.is_file())
    });
    found.or_else(|| {
        let looked: Vec<String> = folders.iter().map(|f| f.display().to_string()).collect();
        skipped(
            test,
            &format!("glTF sample {name} not found in {}", looked.join(", ")),
        )
    })
}

/// A path a scene file names: relative to the file's folder `base` (or absolute). A relative path
/// that does not exist there is looked up where the data it names may live instead: a path
/// through `assets/sponza` (`scenes/sponza.xml` says `../assets/sponza/sponza.obj`) in
/// [`sponza_dir`], and a path through a folder named `shared` (older scenes say
/// `../../shared/...`) in [`shared_dir`].
pub fn resolve(base: &Path, path: &Path) -> PathBuf {
    let direct = base.join(path);
    if path.is_absolute() || direct.exists() {
        return direct;
    }
    let names: Vec<&std::ffi::OsStr> = path.components().map(|c| c.as_os_str()).collect();
    let relocated = if let Some(at) = names
        .windows(2)
        .position(|w| w[0] == "assets" && w[1] == "sponza")
    {
        sponza_dir().ok().map(|dir| (dir, at + 2))
    } else if let Some(at) = names.iter().position(|n| *n == "shared") {
        shared_dir().ok().map(|dir| (dir, at + 1))
    } else {
        None
    };
    match relocated {
        Some((dir, rest)) => {
            let inside = dir.join(names[rest..].iter().collect::<PathBuf>());
            if inside.exists() {
                inside
            } else {
                direct
            }
        }
        None => direct,
    }
}

/// Why `path` (as a scene file names it) is not there: `no such file P`, and where the path goes
/// through `assets/sponza` or `shared/`, what the finder says about that folder.
pub fn missing(path: &Path, resolved: &Path) -> String {
    let names: Vec<_> = path.components().map(|c| c.as_os_str()).collect();
    let why = if names
        .windows(2)
        .any(|w| w[0] == "assets" && w[1] == "sponza")
    {
        sponza_dir().err()
    } else if names.contains(&std::ffi::OsStr::new("shared")) {
        shared_dir().err()
    } else {
        None
    };
    match why {
        Some(why) => format!("no such file {} ({why})", resolved.display()),
        None => format!("no such file {}", resolved.display()),
    }
}

fn is_shared(dir: &Path) -> bool {
    dir.join("sponza").is_dir() || dir.join("textures").is_dir()
}

fn is_sponza(dir: &Path) -> bool {
    dir.join("sponza.obj").is_file()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sponza_paths_resolve_where_sponza_is_or_say_why_not() {
        let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
        let named = Path::new("../assets/sponza/textures/lion_bump.png");
        let resolved = resolve(&base, named);
        match sponza_dir() {
            Ok(dir) => assert_eq!(
                resolved.canonicalize().unwrap(),
                dir.join("textures/lion_bump.png").canonicalize().unwrap()
            ),
            Err(why) => {
                assert!(why.contains("Sponza not found"), "{why}");
                assert_eq!(resolved, base.join(named));
                let message = missing(named, &resolved);
                assert!(message.contains("assets/README.md"), "{message}");
            }
        }
    }

    #[test]
    fn other_paths_stay_relative_to_the_scene_file() {
        let base = Path::new("/nonexistent/scenes");
        let named = Path::new("../assets/godot-bricks/none.png");
        assert_eq!(resolve(base, named), base.join(named));
        assert_eq!(
            missing(named, &base.join(named)),
            "no such file /nonexistent/scenes/../assets/godot-bricks/none.png"
        );
    }

    #[test]
    fn the_assets_folder_holds_every_set_with_its_readme() {
        let assets = assets_dir();
        let readme = std::fs::read_to_string(assets.join("README.md")).unwrap();
        for set in [
            "ambientcg-bricks102",
            "ambientcg-ground054",
            "bevy-parallax-cube",
            "godot-bricks",
            "godot-cheese",
            "ogre-rockwall",
            "monsterfrog",
        ] {
            assert!(assets.join(set).is_dir(), "assets/{set}");
            assert!(readme.contains(&format!("`{set}`")), "README lacks {set}");
        }
    }
}
