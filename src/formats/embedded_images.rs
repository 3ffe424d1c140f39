//! Images that live inside another file (a glTF buffer view, as `.glb` files hold them), kept in
//! memory under a name that says where they came from: `MODEL#images[N].EXT`, the model file's
//! path, the image's index and the extension of its MIME type.
//!
//! A material names such an image by that path like any map file, and the texture loader
//! (`formats::image`) reads the bytes from here, so an embedded image is decoded from memory:
//! nothing is written to disk, and every message about the image names the model and the index.
//! The bytes stay held for the life of the process (a model loaded again replaces its own), as a
//! renderer built later, or again, for the same scene reads them again.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

fn held() -> &'static Mutex<HashMap<PathBuf, Arc<[u8]>>> {
    static HELD: OnceLock<Mutex<HashMap<PathBuf, Arc<[u8]>>>> = OnceLock::new();
    HELD.get_or_init(Default::default)
}

/// The name of image `index` of `model`, with `extension` (`png`, `jpg`, `webp`).
pub fn name(model: &Path, index: usize, extension: &str) -> PathBuf {
    let mut name = model.as_os_str().to_owned();
    name.push(format!("#images[{index}].{extension}"));
    PathBuf::from(name)
}

/// Keeps `bytes` under `name`, replacing what was held there.
pub fn hold(name: PathBuf, bytes: &[u8]) {
    let mut map = held()
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    map.insert(name, Arc::from(bytes));
}

/// The bytes held under `path`, if it names an embedded image.
pub fn bytes(path: &Path) -> Option<Arc<[u8]>> {
    let map = held()
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    map.get(path).cloned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_image_is_found_by_its_name_and_replaced_by_the_next() {
        let model = Path::new("models/crate.glb");
        let name = name(model, 2, "png");
        assert_eq!(name, Path::new("models/crate.glb#images[2].png"));
        assert!(bytes(&name).is_none());
        hold(name.clone(), b"first");
        hold(name.clone(), b"second");
        assert_eq!(&*bytes(&name).unwrap(), b"second");
        assert!(bytes(Path::new("models/crate.glb")).is_none());
    }
}
