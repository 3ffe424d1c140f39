//! Every built-in preset, and the reference technique, drawn by `tmtechs render` at 96x64 on
//! lavapipe, against the pictures in `tests/golden/presets/`: the shipped SPIR-V draws what it
//! drew when they were made. `TMTECHS_BLESS=1 cargo test --test preset_pictures` rewrites them
//! from the current build; only do that for a change that is meant to alter the pictures.

use crate::common;

use common::tmtechs;
use std::path::{Path, PathBuf};

const SIZE: &str = "96x64";

/// The pictures: a name and the `render` arguments that draw it.
fn pictures() -> Vec<(String, Vec<String>)> {
    let presets = std::fs::read_dir(crate_path("scenes/presets")).expect("scenes/presets/");
    let mut names: Vec<String> = presets
        .filter_map(|e| {
            e.ok()?
                .file_name()
                .to_str()?
                .strip_suffix(".xml")
                .map(String::from)
        })
        .collect();
    names.sort();
    assert!(names.len() >= 10, "the presets: {names:?}");
    let mut pictures: Vec<(String, Vec<String>)> = names
        .into_iter()
        .map(|n| (n.clone(), vec!["--preset".into(), n]))
        .collect();
    let reference = ["--preset", "pom", "--technique", "reference"];
    pictures.push(("reference".into(), reference.map(String::from).to_vec()));
    pictures
}

fn crate_path(relative: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(relative)
}

/// The largest and the mean difference of two RGBA8 pictures, in 8-bit levels.
fn difference(a: &image::RgbaImage, b: &image::RgbaImage) -> (u8, f64) {
    let diffs: Vec<u8> = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(x, y)| x.abs_diff(*y))
        .collect();
    let max = diffs.iter().copied().max().unwrap_or(0);
    let mean = diffs.iter().map(|&d| f64::from(d)).sum::<f64>() / diffs.len().max(1) as f64;
    (max, mean)
}

#[test]
fn every_preset_draws_its_golden_picture() {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("preset-pictures");
    std::fs::create_dir_all(&out).unwrap();
    let bless = std::env::var_os("TMTECHS_BLESS").is_some();
    let mut wrong = Vec::new();
    for (name, args) in pictures() {
        let file = out.join(format!("{name}.png"));
        let mut command: Vec<String> = vec!["render".into(), "--validate".into()];
        command.extend(args);
        command.extend([
            "--size".into(),
            SIZE.into(),
            "--out".into(),
            file.display().to_string(),
        ]);
        let refs: Vec<&str> = command.iter().map(String::as_str).collect();
        let output = tmtechs(&refs);
        assert!(
            output.status.success(),
            "tmtechs {}: {}",
            command.join(" "),
            String::from_utf8_lossy(&output.stderr)
        );
        let golden_path = crate_path(&format!("tests/golden/presets/{name}.png"));
        if bless {
            std::fs::create_dir_all(golden_path.parent().unwrap()).unwrap();
            std::fs::copy(&file, &golden_path).unwrap();
            continue;
        }
        let golden = image::open(&golden_path)
            .unwrap_or_else(|e| panic!("{}: {e}", golden_path.display()))
            .into_rgba8();
        let drawn = image::open(&file).unwrap().into_rgba8();
        assert_eq!(golden.dimensions(), drawn.dimensions(), "{name}");
        let (max, mean) = difference(&golden, &drawn);
        eprintln!("{name}: max {max}, mean {mean:.4} levels");
        // One level allows for llvmpipe's code, which depends on the CPU it runs on.
        if max > 1 || mean > 0.02 {
            wrong.push(format!(
                "{name}: max {max}, mean {mean:.4} levels ({})",
                file.display()
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "pictures that differ from tests/golden/presets/:\n{}",
        wrong.join("\n")
    );
}
