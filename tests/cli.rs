//! The command line as a user meets it: exit codes, one-line errors that name the field, outputs.

use crate::common;

use std::process::Command;

fn tmtechs(args: &[&str]) -> std::process::Output {
    common::cold_cone_cache();
    Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .args(args)
        .output()
        .expect("run tmtechs")
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn render_writes_the_png_with_validation_clean() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    let out = dir.join("cli-render.png");
    let _ = std::fs::remove_file(&out);
    let o = tmtechs(&[
        "render",
        "--validate",
        "--size",
        "64x48",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("[vulkan"), "{}", stderr(&o));
    let img = image::open(&out).expect("a PNG");
    assert_eq!((img.width(), img.height()), (64, 48));
    assert!(String::from_utf8_lossy(&o.stdout).contains("wrote"));
}

#[test]
fn forcing_the_layer_through_the_loader_is_not_a_validation_warning() {
    // VK_INSTANCE_LAYERS is the usual way to force the layer on; the loader then says the variable is
    // defined, through the same messenger. That notice must not fail a `--validate` run.
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    let out = dir.join("cli-render-env-layer.png");
    let o = Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .args(["render", "--validate", "--size", "32x24", "--out"])
        .arg(&out)
        .env("VK_INSTANCE_LAYERS", "VK_LAYER_KHRONOS_validation")
        .output()
        .expect("run tmtechs");
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stderr(&o).contains("[vulkan warning]"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("[vulkan error]"), "{}", stderr(&o));
}

#[test]
fn bad_input_is_one_line_and_non_zero() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["render", "--technique", "bumpy"],
            "unknown technique `bumpy`",
        ),
        (&["render", "--preset", "nope"], "unknown preset `nope`"),
        (
            &["render", "--set", "material.height_scale=abc"],
            "material.height_scale",
        ),
        (
            &["render", "--set", "material.height_scale=5"],
            "height_scale = 5",
        ),
        (&["render", "--set", "material.min_layers=64"], "min_layers"),
        (&["render", "--set", "camera.eye=1,2"], "camera.eye"),
        (&["render", "--set", "light3.kind=spot"], "light3"),
        (&["render", "--set", "material.bogus=1"], "bogus"),
        (&["render", "--set", "noequals"], "KEY=VALUE"),
        (
            &["render", "--set", "light0.kind=laser"],
            "directional, point or spot",
        ),
        (
            &[
                "render",
                "--set",
                "material.self_shadow=true",
                "--technique",
                "normal",
            ],
            "self_shadow",
        ),
        (&["render", "--device", "no-such-gpu"], "no-such-gpu"),
        (
            &["render", "--out", "/no/such/dir/x.png", "--size", "8x8"],
            "/no/such/dir/x.png",
        ),
    ];
    for (args, needle) in cases {
        let o = tmtechs(args);
        let err = stderr(&o);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert!(err.contains(needle), "{args:?}: `{err}` lacks `{needle}`");
        let lines: Vec<_> = err.lines().filter(|l| l.starts_with("tmtechs:")).collect();
        assert_eq!(lines.len(), 1, "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    // clap's own errors for malformed option values.
    let o = tmtechs(&["render", "--size", "0x10"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--size"), "{}", stderr(&o));
}

#[test]
fn list_and_devices() {
    let o = tmtechs(&["list", "techniques"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    let names: Vec<_> = text
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert_eq!(
        names,
        [
            "texture",
            "normal",
            "parallax",
            "steep-parallax",
            "relief",
            "pom",
            "displacement",
            "tessellation",
            "maxmip",
            "packed-maxmip",
            "cone",
            "reference",
            "auto"
        ]
    );
    let o = tmtechs(&["list", "presets"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("default"));
    let o = tmtechs(&["devices"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("Vulkan 1."));
}

// An option only some techniques take is set for those and dropped for the others, as drawing
// does: `self_shadow` with normal mapping in the list runs, although the base scene's technique is
// normal mapping; an invalid value is refused.
#[test]
fn bench_takes_an_option_only_some_techniques_take() {
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-bench-shadow");
    let o = tmtechs(&[
        "bench",
        "--validate",
        "--quick",
        "--techniques",
        "normal,pom",
        "--set",
        "material.self_shadow=true",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let bad = tmtechs(&[
        "bench",
        "--quick",
        "--set",
        "material.height_scale=7",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!bad.status.success() && stderr(&bad).contains("height_scale"));
}

/// `bench --validate --quick` at `size` of `techniques` with `sets`, into a folder named `name`:
/// the folder and its results.json.
fn quick_bench(
    name: &str,
    size: &str,
    techniques: &str,
    sets: &[&str],
) -> (std::path::PathBuf, serde_json::Value) {
    quick_bench_with(name, size, techniques, sets, &[])
}

/// `quick_bench` with more arguments (`extra`) after the others.
fn quick_bench_with(
    name: &str,
    size: &str,
    techniques: &str,
    sets: &[&str],
    extra: &[&str],
) -> (std::path::PathBuf, serde_json::Value) {
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let mut args = vec![
        "bench",
        "--validate",
        "--quick",
        "--size",
        size,
        "--techniques",
        techniques,
        "--out",
        out.to_str().unwrap(),
    ];
    for s in sets {
        args.extend(["--set", s]);
    }
    args.extend(extra);
    let o = tmtechs(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(out.join("results.json")).unwrap();
    (out, serde_json::from_str(&text).unwrap())
}

#[test]
fn bench_reports_the_anisotropy_the_maps_were_filtered_with() {
    // lavapipe takes anisotropy up to 16: the report says what the sampler got, default or set.
    let anisotropy = |name: &str, sets: &[&str]| {
        let (out, report) = quick_bench(name, "32x24", "normal", sets);
        let md = std::fs::read_to_string(out.join("report.md")).unwrap();
        let value = report["anisotropy"].as_f64().unwrap();
        assert!(
            md.contains(&format!("anisotropy {value}")),
            "report.md names it: {md}"
        );
        value
    };
    assert_eq!(anisotropy("cli-bench-anisotropy-default", &[]), 8.0);
    assert_eq!(
        anisotropy("cli-bench-anisotropy-1", &["settings.anisotropy=1"]),
        1.0
    );
}

// Without the map reads the rows time the same searches: the report says so, and the uv error and
// the reads per pixel are those of a run with the maps, row for row.
#[test]
fn bench_without_map_reads_measures_the_same_searches() {
    let (_, with_maps) = quick_bench("cli-bench-map-reads", "32x24", "pom,maxmip", &[]);
    let (out, without) = quick_bench(
        "cli-bench-no-map-reads",
        "32x24",
        "pom,maxmip",
        &["settings.map_reads=false"],
    );
    assert_eq!(with_maps["map_reads"], true);
    assert_eq!(without["map_reads"], false);
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("maps not read"), "report.md says so: {md}");
    let rows = |report: &serde_json::Value| report["results"].as_array().unwrap().clone();
    let (a, b) = (rows(&with_maps), rows(&without));
    assert!(!a.is_empty());
    assert_eq!(a.len(), b.len());
    // No normal mapping in these runs: no time over it.
    assert!(a.iter().all(|r| r["gpu_ms_over_normal"].is_null()));
    for (x, y) in a.iter().zip(&b) {
        assert_eq!((&x["technique"], &x["view"]), (&y["technique"], &y["view"]));
        assert_eq!(x["uv_error_texels"], y["uv_error_texels"], "{x} / {y}");
        assert_eq!(x["samples_per_pixel"], y["samples_per_pixel"], "{x} / {y}");
    }
}

// --without-maps times every row a second time without the maps, in the same rounds: each row has
// both times, the rounds counted both, and every output shows the second.
#[test]
fn bench_without_maps_times_each_row_twice_in_the_same_rounds() {
    let (out, report) = quick_bench_with(
        "cli-bench-without-maps",
        "32x24",
        "normal,pom",
        &[],
        &["--without-maps"],
    );
    let rows = report["results"].as_array().unwrap();
    assert!(!rows.is_empty());
    for r in rows {
        let without = &r["gpu_ms_without_maps"];
        assert!(without["median"].as_f64().unwrap() > 0.0, "{r}");
        assert!(
            without["samples"].as_u64().unwrap() >= report["frames"].as_u64().unwrap(),
            "{r}"
        );
    }
    assert_eq!(
        report["rounds"]["rows"].as_u64().unwrap(),
        2 * rows.len() as u64
    );
    // Each row's time over normal mapping's at its view, timed next to it: 1 for normal mapping
    // itself.
    for r in rows {
        assert_eq!(r["ratio_baseline"], "normal");
        assert_eq!(r["gpu_ms_over_normal"], r["gpu_ratio"]["median"], "{r}");
        if r["technique"] == "normal" {
            assert_eq!(r["gpu_ms_over_normal"], 1.0);
        }
    }
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        md.contains("timed again without reading them (--without-maps)"),
        "{md}"
    );
    assert!(md.contains("| GPU ms without maps |"), "{md}");
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let mut lines = csv.lines();
    assert!(lines
        .next()
        .unwrap()
        .ends_with(",gpu_ms_without_maps_median,gpu_ms_over_normal,gpu_ratio_median,gpu_ratio_ci95_low,gpu_ratio_ci95_high,ratio_baseline,converged_on,compression_uv_error_texels,compression_over_1_texel,compression_flip,texture_bytes,uncompressed_texture_bytes"));
    assert!(
        // The seven timing columns before the compression columns (empty: nothing compressed).
        lines.all(|l| l.rsplit(',').skip(5).take(7).all(|cell| !cell.is_empty())),
        "{csv}"
    );

    // Both times without the maps would be one time twice: refused, naming the option.
    let o = tmtechs(&[
        "bench",
        "--quick",
        "--without-maps",
        "--set",
        "settings.map_reads=false",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--without-maps"), "{}", stderr(&o));
}

// A `--set` of a field the benchmark sets for a technique (POM's layer counts, relief's binary
// steps) is what runs outside a sweep, and the rows say so, rather than the benchmark's own 8-32
// layers. The sample counts show it ran: a flat-topped field read at fewer layers takes fewer
// reads.
#[test]
fn bench_runs_the_layer_counts_set_on_the_command_line() {
    let run = |name: &str, sets_given: &[&str]| {
        let (_, report) = quick_bench(name, "48x36", "pom,relief", sets_given);
        let sets: Vec<&str> = report["sets"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap())
            .collect();
        assert_eq!(sets, sets_given, "the report's sets");
        report["results"].as_array().unwrap().clone()
    };
    let setting = |row: &serde_json::Value, key: &str| row["settings"][key].as_f64().unwrap();
    let reads = |rows: &[serde_json::Value], technique: &str| -> f64 {
        rows.iter()
            .filter(|r| r["technique"] == technique)
            .map(|r| r["samples_per_pixel"]["mean"].as_f64().unwrap())
            .sum()
    };
    let defaults = run("cli-bench-defaults", &[]);
    let set = run(
        "cli-bench-set-layers",
        &[
            "material.max_layers=8",
            "material.min_layers=2",
            "material.binary_steps=1",
        ],
    );
    for row in &defaults {
        if row["technique"] == "pom" {
            assert_eq!(
                (setting(row, "min_layers"), setting(row, "max_layers")),
                (8.0, 32.0)
            );
        }
    }
    for row in &set {
        assert_eq!(
            (setting(row, "min_layers"), setting(row, "max_layers")),
            (2.0, 8.0),
            "{row}"
        );
        if row["technique"] == "relief" {
            assert_eq!(setting(row, "binary_steps"), 1.0);
        }
    }
    for technique in ["pom", "relief"] {
        assert!(
            reads(&set, technique) < reads(&defaults, technique),
            "{technique}: {} reads at the set layers, {} at the defaults",
            reads(&set, technique),
            reads(&defaults, technique)
        );
    }
}
