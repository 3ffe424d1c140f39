//! Where the data made by others lives: the `shared/` folder beside the repository (`textures/`,
//! `sponza/`), kept out of the repository (see its READMEs). One place finds it, so that every test,
//! scene and command that needs it says the same thing when it is absent.

use std::path::{Path, PathBuf};

/// The environment variable that overrides the folder (for a checkout that is not beside it).
pub const SHARED_DIR_VAR: &str = "TMTECHS_SHARED_DIR";

/// The shared data folder: `$TMTECHS_SHARED_DIR` if set, else the first `shared/` holding a
/// `textures/README.md` beside or above the crate, the current folder or the executable (CI clones
/// the repository into a fresh folder with `shared/` beside it). The error says where it looked.
pub fn shared_dir() -> Result<PathBuf, String> {
    if let Some(dir) = std::env::var_os(SHARED_DIR_VAR) {
        let dir = PathBuf::from(dir);
        return if is_shared(&dir) {
            Ok(dir)
        } else {
            Err(format!(
                "{SHARED_DIR_VAR}={} has no textures/README.md",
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
        "the shared data folder (shared/textures/README.md) was not found beside or above {}; \
         put the `shared` folder beside the repository or set {SHARED_DIR_VAR}",
        looked.join(", ")
    ))
}

/// A path a scene file names: relative to the file's folder `base` (or absolute). A relative path
/// that does not exist there and goes through a folder named `shared` is taken from the shared data
/// folder instead, as [`shared_dir`] finds it: scenes say `../../shared/sponza/sponza.obj`, which
/// is right for a clone with `shared/` beside it, and still load from a checkout elsewhere when
/// `$TMTECHS_SHARED_DIR` says where the folder is.
pub fn resolve(base: &Path, path: &Path) -> PathBuf {
    let direct = base.join(path);
    if path.is_absolute() || direct.exists() {
        return direct;
    }
    let components: Vec<_> = path.components().collect();
    let Some(at) = components.iter().position(|c| c.as_os_str() == "shared") else {
        return direct;
    };
    let Ok(dir) = shared_dir() else {
        return direct;
    };
    let inside = dir.join(components[at + 1..].iter().collect::<PathBuf>());
    if inside.exists() {
        inside
    } else {
        direct
    }
}

/// Why `path` (as a scene file names it) is not there: `no such file P`, and where the path goes
/// through `shared/`, what the finder says about the shared data folder.
pub fn missing(path: &Path, resolved: &Path) -> String {
    let through_shared = path.components().any(|c| c.as_os_str() == "shared");
    match (through_shared, shared_dir()) {
        (true, Err(why)) => format!("no such file {} ({why})", resolved.display()),
        _ => format!("no such file {}", resolved.display()),
    }
}

fn is_shared(dir: &Path) -> bool {
    dir.join("textures").join("README.md").is_file()
}
