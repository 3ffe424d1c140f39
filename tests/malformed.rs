//! The malformed-input corpus in `tests/scenes/`, through the command line as a user meets it:
//! `tmtechs render --scene FILE` on each file, with a time limit (no hang).
//!
//! - `bad/*.xml`: broken XML, wrong value types, out-of-range values, unknown names, missing files,
//!   OBJ files with out-of-range indices or no faces. Each must fail with exactly one line
//!   `tmtechs: FILE:LINE:COLUMN: ...` naming what its `<!-- expect: line N; words -->` says.
//! - `bad-images/*.xml`: truncated, empty, zero-size and garbage images, found when the renderer
//!   decodes them: one line naming the material, the map and the file (`<!-- expect: words -->`).
//! - `fallback/*.xml`: what is missing inside an OBJ model (its MTL file, its textures) is a
//!   documented fallback: the scene renders, and stderr warns about each (`<!-- warns: words -->`).

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A run that takes longer than this has hung.
const LIMIT: Duration = Duration::from_secs(60);

struct Run {
    success: bool,
    stderr: String,
}

fn render(scene: &Path) -> Run {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("malformed.png");
    common::cold_cone_cache();
    let mut child = Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .args(["render", "--size", "16x12", "--out"])
        .arg(&out)
        .arg("--scene")
        .arg(scene)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the tmtechs binary runs");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait") {
            break status;
        }
        if start.elapsed() > LIMIT {
            let _ = child.kill();
            panic!("{}: no answer after {LIMIT:?}", scene.display());
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut stderr).unwrap();
    Run {
        success: status.success(),
        stderr,
    }
}

fn corpus(folder: &str) -> Vec<PathBuf> {
    common::xml_files(&format!("tests/scenes/{folder}"))
}

/// The words after `key` in the file's first comment, split at `;`.
fn expected(path: &Path, key: &str) -> Vec<String> {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap();
    let start = text
        .find(key)
        .unwrap_or_else(|| panic!("{}: no `{key}`", path.display()));
    let rest = &text[start + key.len()..];
    let end = rest.find("-->").expect("the comment's end");
    rest[..end]
        .split(';')
        .map(|s| s.trim().to_string())
        .collect()
}

/// The one failure line, checked: non-zero exit, no panic, exactly one `tmtechs:` line.
fn failure_line(path: &Path, run: &Run) -> String {
    assert!(!run.success, "{} succeeded", path.display());
    assert!(
        !run.stderr.contains("panicked"),
        "{}: {}",
        path.display(),
        run.stderr
    );
    let lines: Vec<&str> = run
        .stderr
        .lines()
        .filter(|l| l.starts_with("tmtechs:"))
        .collect();
    assert_eq!(lines.len(), 1, "{}: {}", path.display(), run.stderr);
    lines[0].to_string()
}

#[test]
fn bad_scene_files_fail_with_one_line_at_their_place() {
    for path in corpus("bad") {
        let words = expected(&path, "expect:");
        let line = words[0].strip_prefix("line ").expect("`line N` first");
        let message = failure_line(&path, &render(&path));
        let at = format!("tmtechs: {}:{line}:", path.display());
        assert!(
            message.starts_with(&at),
            "`{message}` does not start with `{at}`"
        );
        for word in &words[1..] {
            assert!(
                message.contains(word.as_str()),
                "`{message}` lacks `{word}`"
            );
        }
    }
}

#[test]
fn bad_images_fail_naming_the_material_map_and_file() {
    for path in corpus("bad-images") {
        let message = failure_line(&path, &render(&path));
        for word in expected(&path, "expect:") {
            assert!(
                message.contains(word.as_str()),
                "`{message}` lacks `{word}`"
            );
        }
    }
}

#[test]
fn what_an_obj_model_lacks_is_a_warning_and_it_renders() {
    for path in corpus("fallback") {
        let run = render(&path);
        assert!(run.success, "{}: {}", path.display(), run.stderr);
        for word in expected(&path, "warns:") {
            let warned = run
                .stderr
                .lines()
                .any(|l| l.starts_with("warning: ") && l.contains(word.as_str()));
            assert!(
                warned,
                "{}: no warning with `{word}`: {}",
                path.display(),
                run.stderr
            );
        }
    }
}
