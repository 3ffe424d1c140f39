//! Where the data made by others lives: `../shared/` beside the crate (`textures/`, `sponza/`), kept
//! out of the repository (see its READMEs). One place finds it, so that every test and scene that
//! needs it says the same thing when it is absent.

use std::path::PathBuf;

/// The environment variable that overrides the folder (for a checkout that is not beside it).
pub const SHARED_DIR_VAR: &str = "TMTECHS_SHARED_DIR";

/// The shared data folder: `$TMTECHS_SHARED_DIR` if set, else `<crate>/../shared`. The error says
/// where it looked and how to point elsewhere; tests that need the data skip with it.
pub fn shared_dir() -> Result<PathBuf, String> {
    let dir = match std::env::var_os(SHARED_DIR_VAR) {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared"),
    };
    if dir.is_dir() {
        Ok(dir)
    } else {
        Err(format!(
            "shared data folder {} not found (set {SHARED_DIR_VAR} to where shared/ is)",
            dir.display()
        ))
    }
}
