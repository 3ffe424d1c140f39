//! The on-disk cache of cone maps (`surface::cone`), so that a height map's cone map is built once:
//! a file per map, named by a hash of the height texels, their size, [`cone::MAX_RATIO`] and
//! [`cone::ALGORITHM_VERSION`], in [`dir`]:
//! `$TMTECHS_CONE_CACHE` if set (empty: no cache), else `$XDG_CACHE_HOME/tmtechs/cone-maps`, else
//! `$HOME/.cache/tmtechs/cone-maps`. Every file can be deleted at any time (it is rebuilt on the
//! next load). A file that cannot be read, or does not match its key, is rebuilt; a cache that
//! cannot be written costs the next load the build again, nothing else. Folders the cache makes
//! and the files it writes are its owner's alone (modes 700 and 600).

use crate::surface::cone::{self, ConeMap};
use crate::surface::disk_cache;
use std::path::PathBuf;

/// The environment variable that overrides the cache's folder (an empty value turns it off).
pub const ENV: &str = "TMTECHS_CONE_CACHE";

/// First bytes of a cache file, then the key, width and height (little-endian), then the ratios.
const MAGIC: &[u8; 8] = b"TMCONE1\0";

/// How a cone map was had.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Origin {
    Built,
    Cached,
}

/// The cache's folder; `None` when it is turned off or no home is known.
pub fn dir() -> Option<PathBuf> {
    disk_cache::dir(ENV, "cone-maps")
}

/// The cache key of a height map's cone map: FNV-1a (64-bit) of everything its ratios depend on.
pub fn key(width: u32, height: u32, texels: &[u16]) -> u64 {
    let mut hash = disk_cache::FNV_START;
    let mut eat = |bytes: &[u8]| hash = disk_cache::fnv1a(hash, bytes);
    eat(&cone::ALGORITHM_VERSION.to_le_bytes());
    eat(&cone::MAX_RATIO.to_le_bytes());
    eat(&width.to_le_bytes());
    eat(&height.to_le_bytes());
    for t in texels {
        eat(&t.to_le_bytes());
    }
    hash
}

/// The cone map of the height texels, from the cache when it has it, else built (and stored).
pub fn cone_map(width: u32, height: u32, texels: &[u16]) -> (ConeMap, Origin) {
    let key = key(width, height, texels);
    let path = dir().map(|d| d.join(format!("{key:016x}.cone")));
    if let Some(map) = path.as_ref().and_then(|p| read(p, key, width, height)) {
        return (map, Origin::Cached);
    }
    let map = ConeMap::build(width, height, texels);
    if let Some(path) = path {
        // Best effort: a read-only or full disk only means building again next time.
        let _ = write(&path, key, &map);
    }
    (map, Origin::Built)
}

fn read(path: &std::path::Path, key: u64, width: u32, height: u32) -> Option<ConeMap> {
    let bytes = std::fs::read(path).ok()?;
    let header = MAGIC.len() + 16;
    let texels = width as usize * height as usize;
    if bytes.len() != header + 2 * texels || &bytes[..MAGIC.len()] != MAGIC {
        return None;
    }
    let word = |at: usize, n: usize| &bytes[MAGIC.len() + at..MAGIC.len() + at + n];
    let stored_key = u64::from_le_bytes(word(0, 8).try_into().ok()?);
    let stored_w = u32::from_le_bytes(word(8, 4).try_into().ok()?);
    let stored_h = u32::from_le_bytes(word(12, 4).try_into().ok()?);
    if (stored_key, stored_w, stored_h) != (key, width, height) {
        return None;
    }
    let ratios = bytes[header..]
        .chunks_exact(2)
        .map(|b| u16::from_le_bytes([b[0], b[1]]))
        .collect();
    Some(ConeMap {
        width,
        height,
        ratios,
    })
}

/// Writes the file whole and owner-only (`disk_cache::write`).
fn write(path: &std::path::Path, key: u64, map: &ConeMap) -> std::io::Result<()> {
    let mut bytes = Vec::with_capacity(MAGIC.len() + 16 + map.ratios.len() * 2);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&key.to_le_bytes());
    bytes.extend_from_slice(&map.width.to_le_bytes());
    bytes.extend_from_slice(&map.height.to_le_bytes());
    bytes.extend(map.ratios.iter().flat_map(|r| r.to_le_bytes()));
    disk_cache::write(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_dir::TempDir;

    #[test]
    fn a_written_map_reads_back_from_owner_only_files() {
        let dir = TempDir::new("cone_cache", "owner_only");
        let map = ConeMap {
            width: 2,
            height: 1,
            ratios: vec![7, 65535],
        };
        let path = dir.0.join("cache").join("maps").join("0001.cone");
        write(&path, 1, &map).unwrap();
        let back = read(&path, 1, 2, 1).expect("the file reads back");
        assert_eq!(back.ratios, map.ratios);
        assert!(
            read(&path, 2, 2, 1).is_none(),
            "another key is not this file"
        );
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode();
            assert_eq!(mode(&path) & 0o777, 0o600);
            assert_eq!(mode(path.parent().unwrap()) & 0o777, 0o700);
            assert_eq!(mode(&dir.0.join("cache")) & 0o777, 0o700);
        }
        let left: Vec<_> = std::fs::read_dir(path.parent().unwrap()).unwrap().collect();
        assert_eq!(left.len(), 1, "no temporary file is left");
    }
}
