//! The folders and files of tmtechs' on-disk caches (the cone maps, the block-compressed maps):
//! where they live, and writing a file so that a reader never sees half of it and nothing another
//! user placed at its name is followed or overwritten.

use std::path::{Path, PathBuf};

/// A cache's folder: `$ENV` if set (empty: no cache), else `$XDG_CACHE_HOME/tmtechs/NAME`, else
/// `$HOME/.cache/tmtechs/NAME`; `None` when it is turned off or no home is known.
pub fn dir(env: &str, name: &str) -> Option<PathBuf> {
    let var = |name| std::env::var_os(name).filter(|v| !v.is_empty());
    if let Some(path) = std::env::var_os(env) {
        return (!path.is_empty()).then(|| PathBuf::from(path));
    }
    let base = var("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| var("HOME").map(|home| PathBuf::from(home).join(".cache")))?;
    Some(base.join("tmtechs").join(name))
}

/// FNV-1a (64-bit) of `bytes`, continuing from `hash` (start from [`FNV_START`]).
pub fn fnv1a(mut hash: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        hash ^= u64::from(b);
        hash = hash.wrapping_mul(FNV_PRIME);
    }
    hash
}

/// FNV-1a over `bytes` eight at a time (each little-endian word one step, the tail byte by
/// byte), continuing from `hash`: a hash of megabytes of texels in milliseconds.
pub fn fnv1a_words(hash: u64, bytes: &[u8]) -> u64 {
    let mut words = bytes.chunks_exact(8);
    let mut hash = hash;
    for w in &mut words {
        hash = (hash ^ u64::from_le_bytes(w.try_into().expect("8 bytes"))).wrapping_mul(FNV_PRIME);
    }
    fnv1a(hash, words.remainder())
}

/// FNV-1a's 64-bit prime.
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a's offset basis.
pub const FNV_START: u64 = 0xcbf2_9ce4_8422_2325;

/// Writes the file whole under a temporary name, then renames it: a reader never sees half a file.
/// The folder is made owner-only and the temporary file is created exclusively, readable and
/// writable by its owner alone, so nothing already at that name (a link put there by someone
/// else) is followed or overwritten.
pub fn write(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    if let Some(parent) = path.parent() {
        private_dir(parent)?;
    }
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    let tmp = path.with_extension(format!("tmp{}-{nanos}", std::process::id()));
    let written = private_file(&tmp).and_then(|mut file| file.write_all(bytes));
    let renamed = written.and_then(|()| std::fs::rename(&tmp, path));
    if renamed.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    renamed
}

/// Creates `dir` and the folders above it that are missing, owner-only where the system has
/// permissions.
fn private_dir(dir: &Path) -> std::io::Result<()> {
    let mut builder = std::fs::DirBuilder::new();
    builder.recursive(true);
    #[cfg(unix)]
    std::os::unix::fs::DirBuilderExt::mode(&mut builder, 0o700);
    builder.create(dir)
}

/// Creates a new file at `path` (an error if anything is there), owner-only where the system has
/// permissions.
fn private_file(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.write(true).create_new(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::mode(&mut options, 0o600);
    options.open(path)
}
