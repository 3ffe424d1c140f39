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

fn is_shared(dir: &Path) -> bool {
    dir.join("textures").join("README.md").is_file()
}
