//! Every input the fuzzers found (kept in `tests/fuzz/TARGET/`, see scripts/fuzz.sh) and the seed
//! corpus they start from, replayed through the same entry points (`tmtechs::fuzz_entry`) on
//! stable Rust: each must return in time and without a panic, not even one that a loader's
//! catch-all turns into an error (libFuzzer counts those as crashes, and a user would see the
//! panic message).

use std::path::Path;
use std::time::{Duration, Instant};
use tmtechs::fuzz_entry::TARGETS;

/// One input taking longer than this has hung (the fuzzers' limit is 1 s; a debug-profile
/// replay on a loaded machine gets more room).
const LIMIT: Duration = Duration::from_secs(5);

static PANICS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

#[test]
fn kept_fuzz_inputs_replay_without_a_panic_or_a_hang() {
    std::panic::set_hook(Box::new(|info| {
        PANICS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        eprintln!("panic: {info}");
    }));
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut replayed = 0;
    for (name, entry) in TARGETS {
        let mut inputs: Vec<Vec<u8>> = Vec::new();
        if let Ok(dir) = std::fs::read_dir(root.join("tests/fuzz").join(name)) {
            for file in dir.flatten() {
                inputs.push(std::fs::read(file.path()).unwrap());
            }
        }
        // The seeds too: every malformed file the corpus holds goes through each target.
        for dir in [
            "tests/scenes/bad",
            "tests/scenes/bad/models",
            "tests/scenes/bad-images/images",
        ] {
            for file in std::fs::read_dir(root.join(dir)).unwrap().flatten() {
                if file.path().is_file() {
                    inputs.push(std::fs::read(file.path()).unwrap());
                }
            }
        }
        inputs.push(Vec::new());
        for input in &inputs {
            let start = Instant::now();
            entry(input);
            assert_eq!(
                PANICS.load(std::sync::atomic::Ordering::SeqCst),
                0,
                "{name}: an input of {} bytes panicked",
                input.len()
            );
            assert!(
                start.elapsed() < LIMIT,
                "{name}: an input of {} bytes took {:?}",
                input.len(),
                start.elapsed()
            );
            replayed += 1;
        }
    }
    assert!(replayed > 50, "only {replayed} inputs");
}
