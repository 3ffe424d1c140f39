//! The viewer end to end, as CI runs it: a real window under Xvfb on lavapipe with validation on.
//! It opens a preset, runs frames, changes technique and window size mid-run, and writes a
//! screenshot that must show a lit scene and the panels; the scene must be drawn in the area
//! beside the panel, and parameter changes must not wait for the GPU.

mod common;

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};
use tmtechs::permutation::Technique;

/// An Xvfb server on a free display, killed on drop. One at a time: tests run on threads, and two
/// starting together would pick the same free display number.
struct Xvfb {
    child: Child,
    display: String,
    _one_at_a_time: std::sync::MutexGuard<'static, ()>,
}

static XVFB: std::sync::Mutex<()> = std::sync::Mutex::new(());

impl Xvfb {
    fn start() -> Xvfb {
        let guard = XVFB.lock().unwrap_or_else(|e| e.into_inner());
        let n = (90..200)
            .find(|&n| display_is_free(n))
            .expect("a free X display number");
        let display = format!(":{n}");
        let child = Command::new("Xvfb")
            .args([
                display.as_str(),
                "-screen",
                "0",
                "1600x1200x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb (apt install xvfb; scripts/setup.sh installs it)");
        let socket = format!("/tmp/.X11-unix/X{n}");
        let start = Instant::now();
        while !Path::new(&socket).exists() {
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "Xvfb did not start"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
        Xvfb {
            child,
            display,
            _one_at_a_time: guard,
        }
    }
}

/// Whether display `n` can be ours: no server holds it. An X server that was killed without the
/// chance to clean up leaves its lock file and socket behind; those of a process that is not
/// running are removed here, so stale files never use up the display numbers.
fn display_is_free(n: u32) -> bool {
    let lock = format!("/tmp/.X{n}-lock");
    let socket = format!("/tmp/.X11-unix/X{n}");
    if let Ok(text) = std::fs::read_to_string(&lock) {
        let pid = text.trim();
        if !pid.is_empty() && Path::new(&format!("/proc/{pid}")).exists() {
            return false;
        }
    }
    let _ = std::fs::remove_file(&lock);
    let _ = std::fs::remove_file(&socket);
    !Path::new(&lock).exists() && !Path::new(&socket).exists()
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        // SIGTERM first, so that Xvfb removes its lock file and socket; SIGKILL if it lingers.
        let terminated = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status()
            .is_ok_and(|s| s.success());
        let start = Instant::now();
        while terminated && start.elapsed() < Duration::from_secs(5) {
            if let Ok(Some(_)) = self.child.try_wait() {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Runs `tmtechs view --validate ARGS --screenshot NAME.png` in a fresh Xvfb; asserts it succeeded
/// without validation messages, and returns its standard output and the screenshot.
fn view_validated(name: &str, args: &[&str]) -> (String, image::RgbImage) {
    let x = Xvfb::start();
    let shot = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}.png"));
    let _ = std::fs::remove_file(&shot);
    common::cold_cone_cache();
    let output = Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .args(["view", "--validate"])
        .args(args)
        .arg("--screenshot")
        .arg(&shot)
        .output()
        .expect("run tmtechs view");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(!stderr.contains("[vulkan"), "validation messages: {stderr}");
    let img = image::open(&shot).expect("the screenshot").to_rgb8();
    (String::from_utf8_lossy(&output.stdout).into_owned(), img)
}

#[test]
fn viewer_runs_changes_and_screenshots_validation_clean() {
    let (stdout, img) = view_validated(
        "viewer-test",
        &[
            "--preset",
            "pom",
            "--size",
            "640x480",
            "--frames",
            "40",
            "--at",
            "10:material.technique=relief",
            "--at",
            "12:material.self_shadow=true",
            "--at",
            "20:size=800x600",
            "--at",
            "29:material.self_shadow=false",
            "--at",
            "30:material.technique=normal",
            "--at",
            "35:settings.anisotropy=1",
            "--at",
            "37:settings.map_reads=false",
        ],
    );

    // Each technique or self-shadow switch is new content, which waits for the GPU; so is a new
    // anisotropy (a new sampler in every material's descriptor set) and the uv view (another
    // permutation).
    assert!(
        stdout.contains("40 frames, 6 scene updates, 6 of them waited"),
        "{stdout}"
    );
    // The resize mid-run took effect.
    assert_eq!(img.dimensions(), (800, 600));
    // The panels: egui's dark panel fills most of the left strip.
    let panel = (0..600)
        .flat_map(|y| (0..200).map(move |x| (x, y)))
        .filter(|(x, y)| {
            let p = img.get_pixel(*x, *y);
            p[0] < 40 && p[0] == p[1] && p[1] == p[2]
        })
        .count();
    assert!(
        panel > 200 * 600 / 2,
        "no panel on the left ({panel} grey pixels)"
    );
    // The scene, right of the panel (at most 360 wide): a lit plane, brighter than the
    // background and not uniform.
    let (mean, std) = grey_stats(&img, 420..800, 350..600);
    assert!(
        mean > 60.0 && std > 10.0,
        "scene area mean {mean}, std {std}"
    );
}

/// A sphere seen along -Z on a magenta background: it must be drawn round (the camera's aspect is
/// the area's) and centred in the window area beside the panel, not in the whole window; the
/// scripted parameter changes must not wait for the GPU, the technique change (new content) once.
#[test]
fn viewer_draws_beside_the_panel_and_sliders_keep_frames_in_flight() {
    let (stdout, img) = view_validated(
        "viewer-beside-panel",
        &[
            "--preset",
            "normal",
            "--set",
            "model.shape=sphere",
            "--set",
            "camera.eye=0,0,6",
            "--set",
            "camera.target=0,0,0",
            "--set",
            "settings.background=0.5,0.05,0.4",
            "--size",
            "800x600",
            "--frames",
            "14",
            "--at",
            "4:material.height_scale=0.06",
            "--at",
            "5:material.shininess=40",
            "--at",
            "6:material.ao_strength=0.8",
            "--at",
            "8:material.technique=texture",
            "--at",
            "10:material.shininess=20",
        ],
    );
    assert!(
        stdout.contains("14 frames, 5 scene updates, 1 of them waited for the GPU to go idle"),
        "four parameter changes and one technique change: {stdout}"
    );

    let (w, h) = img.dimensions();
    let background = *img.get_pixel(w - 2, 2);
    let is_background = |x: u32, y: u32| {
        let p = img.get_pixel(x, y);
        (0..3)
            .map(|c| p[c].abs_diff(background[c]) as u32)
            .sum::<u32>()
            < 24
    };
    assert!(
        background[0] > 120 && background[2] > 120 && background[1] < 90,
        "magenta background {background:?}"
    );
    // The panel's right edge: the first background pixel of the bottom row (the panel has no
    // widgets there, and the sphere does not reach it).
    let edge = (0..w)
        .find(|&x| is_background(x, h - 3))
        .expect("the scene area");
    assert!((200..420).contains(&edge), "panel edge at x = {edge}");
    let under_panel = (0..h)
        .flat_map(|y| (0..edge).map(move |x| (x, y)))
        .filter(|&(x, y)| is_background(x, y))
        .count();
    assert_eq!(under_panel, 0, "the scene shows under the panel");

    let sphere: Vec<(u32, u32)> = (0..h)
        .flat_map(|y| (edge..w).map(move |x| (x, y)))
        .filter(|&(x, y)| !is_background(x, y))
        .collect();
    assert!(sphere.len() > 5000, "{} sphere pixels", sphere.len());
    let n = sphere.len() as f32;
    let cx = sphere.iter().map(|p| p.0 as f32).sum::<f32>() / n;
    let cy = sphere.iter().map(|p| p.1 as f32).sum::<f32>() / n;
    let (x0, x1) = (
        sphere.iter().map(|p| p.0).min().unwrap(),
        sphere.iter().map(|p| p.0).max().unwrap(),
    );
    let (y0, y1) = (
        sphere.iter().map(|p| p.1).min().unwrap(),
        sphere.iter().map(|p| p.1).max().unwrap(),
    );
    let area_centre = (edge + w) as f32 / 2.0;
    assert!(
        (cx - area_centre).abs() < 4.0 && (cy - h as f32 / 2.0).abs() < 4.0,
        "sphere centred at ({cx}, {cy}), the area beside the panel at ({area_centre}, {})",
        h / 2
    );
    let (bw, bh) = ((x1 - x0 + 1) as f32, (y1 - y0 + 1) as f32);
    assert!(
        (bw / bh - 1.0).abs() < 0.03,
        "the sphere is {bw} x {bh} pixels: the camera's aspect is not the area's"
    );
}

/// Mean and standard deviation of the grey level over a rectangle of the screenshot.
fn grey_stats(
    img: &image::RgbImage,
    xs: std::ops::Range<u32>,
    ys: std::ops::Range<u32>,
) -> (f32, f32) {
    let lum: Vec<f32> = ys
        .flat_map(|y| xs.clone().map(move |x| (x, y)))
        .map(|(x, y)| {
            let p = img.get_pixel(x, y);
            (p[0] as f32 + p[1] as f32 + p[2] as f32) / 3.0
        })
        .collect();
    let mean = lum.iter().sum::<f32>() / lum.len() as f32;
    let std = (lum.iter().map(|l| (l - mean).powi(2)).sum::<f32>() / lum.len() as f32).sqrt();
    (mean, std)
}

#[test]
fn viewer_keeps_its_scene_when_a_loaded_one_does_not_fit_the_device() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    // Three planes with generated 8192x8192 sets each: over lavapipe's 2 GiB heap.
    let mut huge = String::from("<scene>");
    for i in 0..3 {
        huge += &format!(
            r#"<material name="m{i}" textures="bricks" texture_size="{}" technique="pom"/><model shape="plane" material="m{i}"/>"#,
            8192 - i
        );
    }
    let huge_file = dir.join("viewer-huge.xml");
    std::fs::write(&huge_file, huge + "</scene>").unwrap();
    let load = format!("4:scene={}", huge_file.display());
    let (_, img) = view_validated(
        "viewer-kept",
        &[
            "--preset", "pom", "--size", "640x480", "--frames", "12", "--at", &load,
        ],
    );
    // Still the POM plane right of the panel: lit and not uniform.
    let (mean, std) = grey_stats(&img, 380..640, 280..480);
    assert!(
        mean > 60.0 && std > 10.0,
        "scene area mean {mean}, std {std}"
    );
}

/// The model shapes and window sizes the soak visits.
const SOAK_SHAPES: [&str; 7] = [
    "plane",
    "cube",
    "sphere",
    "cylinder",
    "torus",
    "disk",
    "icosahedron",
];
const SOAK_SIZES: [&str; 5] = ["640x480", "1x1", "320x200", "800x600", "17x400"];

/// The soak's script for `frames` frames over `techniques`. Up to `settle`, a sweep that builds
/// every pipeline the walk can ask for (each technique with every combination of the switches that
/// pick a permutation or pipeline state: self-shadow, alpha test, double-siding, specular and AO
/// maps), so the renderer's pipeline cache (bounded: `render::PIPELINE_CACHE`) is full and rotating
/// before memory is judged. Then a deterministic random walk over the viewer's parameters:
/// technique changes, every slider and toggle of the material and light panels within its range,
/// the model's shape, tiling and position, split view on and off, FXAA and greyscale, resizes (1x1
/// included). Twelve frames before every memory sample the preset is reloaded and the window sized
/// back to 640x480 (a scene reload every 100 frames), so every sample sees the same content: a
/// resize takes effect when the window system delivers it, some frames later (with only a few
/// frames a sample may still see the previous size's render targets). Tessellation factors and
/// subdivisions stay moderate: the walk is about leaks, not the triangle budget (the stability
/// suite's part).
fn soak_script(frames: u64, settle: u64, techniques: &[Technique]) -> Vec<String> {
    use tmtechs::model::material_params::PARAMS;
    use tmtechs::viewer::params::{material_widget, Widget, LIGHT_PARAMS};
    let preset = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/presets/pom.xml");
    let mut steps = Vec::new();
    let mut frame = 5;
    let switches = [
        "self_shadow",
        "alpha_test",
        "double_sided",
        "use_specular_map",
        "use_ao_map",
    ];
    for t in techniques {
        let usable = |key: &str| match key {
            "self_shadow" => t.supports_self_shadow(),
            "alpha_test" => t.supports_alpha_test(),
            _ => true,
        };
        steps.push(format!("{frame}:material.technique={}", t.name()));
        for combination in 0..1u32 << switches.len() {
            if switches
                .iter()
                .enumerate()
                .any(|(i, key)| combination & (1 << i) != 0 && !usable(key))
            {
                continue;
            }
            for (i, key) in switches.iter().enumerate() {
                let on = combination & (1 << i) != 0;
                if usable(key) {
                    steps.push(format!("{frame}:material.{key}={on}"));
                }
            }
            steps.push(format!(
                "{frame}:settings.split={}",
                if combination % 2 == 0 {
                    "none"
                } else {
                    "normal"
                }
            ));
            frame += 1;
        }
    }
    for key in switches {
        steps.push(format!("{frame}:material.{key}=false"));
    }
    // Every shape, size and post switch once, so the heaps reach the sizes the walk needs
    // (a sphere's mesh, an 800x600 swapchain) before memory is judged.
    for shape in SOAK_SHAPES {
        steps.push(format!("{frame}:model.shape={shape}"));
        steps.push(format!("{frame}:model.tiling=8"));
        frame += 2;
    }
    for size in SOAK_SIZES {
        steps.push(format!("{frame}:size={size}"));
        steps.push(format!("{frame}:settings.split=normal"));
        steps.push(format!("{frame}:settings.fxaa=true"));
        steps.push(format!("{frame}:settings.greyscale=true"));
        frame += 2;
    }
    steps.push(format!("{frame}:scene={}", preset.display()));
    steps.push(format!("{frame}:size=640x480"));
    frame += 1;
    assert!(frame < settle, "the sweep needs {frame} frames");
    let material_widgets: Vec<Widget> = PARAMS.iter().filter_map(material_widget).collect();
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    frame = settle.max(frame) - settle.max(frame) % 100 + 5;
    while frame < frames {
        let at = |s: String| format!("{frame}:{s}");
        let unit = |r: u64| (r % 1000) as f32 / 999.0;
        match next() % 100 {
            0..=11 => {
                let t = techniques[(next() % techniques.len() as u64) as usize];
                steps.push(at(format!("material.technique={}", t.name())));
            }
            12..=49 => {
                let p = &material_widgets[(next() % material_widgets.len() as u64) as usize];
                // Pairs that must stay ordered, and the costly tessellation numbers, are set apart.
                if [
                    "min_layers",
                    "max_layers",
                    "tess_dist_min",
                    "tess_dist_max",
                    "tess_factor",
                ]
                .contains(&p.key)
                {
                    let layers = 2 + next() % 60;
                    steps.push(at("material.min_layers=1".into()));
                    steps.push(at(format!("material.max_layers={layers}")));
                    steps.push(at(format!("material.min_layers={}", 1 + next() % layers)));
                    steps.push(at(format!("material.tess_factor={}", 1 + next() % 16)));
                } else {
                    let value = random_value(p.kind, &mut next);
                    steps.push(at(format!("material.{}={value}", p.key)));
                }
            }
            50..=64 => {
                let p = &LIGHT_PARAMS[(next() % LIGHT_PARAMS.len() as u64) as usize].widget;
                let value = random_value(p.kind, &mut next);
                steps.push(at(format!("light0.{}={value}", p.key)));
            }
            65..=74 => {
                steps.push(at(match next() % 3 {
                    0 => format!(
                        "model.shape={}",
                        SOAK_SHAPES[(next() % SOAK_SHAPES.len() as u64) as usize]
                    ),
                    1 => format!("model.tiling={}", 1 + next() % 8),
                    _ => format!("model.position=0,{},0", unit(next()) - 0.5),
                }));
            }
            75..=84 => {
                let key = ["settings.fxaa", "settings.greyscale"][(next() % 2) as usize];
                steps.push(at(format!("{key}={}", next().is_multiple_of(2))));
            }
            85..=92 => {
                let split = if next().is_multiple_of(2) {
                    "none"
                } else {
                    "normal"
                };
                steps.push(at(format!("settings.split={split}")));
            }
            _ => {
                steps.push(at(format!(
                    "size={}",
                    SOAK_SIZES[(next() % SOAK_SIZES.len() as u64) as usize]
                )));
            }
        }
        frame += 3 + next() % 5;
        // The reset before the sample at the next multiple of 100.
        let sample = frame - frame % 100 + 100;
        if frame + 15 >= sample {
            steps.push(format!("{}:scene={}", sample - 12, preset.display()));
            steps.push(format!("{}:size=640x480", sample - 12));
            frame = sample + 3;
        }
    }
    steps
}

/// A random value for a panel widget, within its range.
fn random_value(kind: tmtechs::viewer::params::Kind, next: &mut impl FnMut() -> u64) -> String {
    use tmtechs::viewer::params::Kind;
    match kind {
        Kind::Slider { min, max } => {
            format!("{}", min + (max - min) * (next() % 1000) as f32 / 999.0)
        }
        Kind::Whole { min, max } => format!("{}", min + (next() % u64::from(max - min + 1)) as u32),
        Kind::Toggle => format!("{}", next().is_multiple_of(2)),
        Kind::Choice { names } => names[(next() % names.len() as u64) as usize].to_string(),
    }
}

/// Runs the soak for `frames` frames over `techniques` and checks its memory log: after the first
/// `settle` frames the pipeline cache stays within its bound, the GPU allocator's bytes grow by no
/// more than 5%, and resident memory by no more than `resident_growth` (a fraction), both against
/// their values at `settle`.
fn soak(frames: u64, settle: u64, techniques: &[Technique], resident_growth: f64) {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let log = dir.join(format!("soak-{frames}.log"));
    let _ = std::fs::remove_file(&log);
    let mut args: Vec<String> = ["--preset", "pom", "--size", "640x480", "--frames"]
        .map(String::from)
        .to_vec();
    // One frame past the last sample: the screenshot on the last frame (its readback and PNG
    // encoding) comes after the memory log's last line, not in it.
    args.push((frames + 1).to_string());
    args.push("--memory-log".into());
    args.push(log.display().to_string());
    for step in soak_script(frames, settle, techniques) {
        args.push("--at".into());
        args.push(step);
    }
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let (_, img) = view_validated(&format!("soak-{frames}"), &refs);
    assert!(img.width() > 0);
    // frame, resident bytes, GPU allocator bytes, pipelines, Rust heap bytes
    let samples: Vec<[u64; 5]> = std::fs::read_to_string(&log)
        .expect("the memory log")
        .lines()
        .map(|l| {
            let v: Vec<u64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3], v[4]]
        })
        .collect();
    assert_eq!(samples.len() as u64, frames / 100, "{samples:?}");
    eprintln!("soak of {frames} frames: frame, resident MiB, GPU MiB, pipelines, Rust heap MiB");
    for [f, r, g, p, h] in &samples {
        let mib = |b: u64| b as f64 / 1048576.0;
        eprintln!("  {f} {:.1} {:.1} {p} {:.2}", mib(*r), mib(*g), mib(*h));
    }
    let after: Vec<&[u64; 5]> = samples.iter().filter(|s| s[0] >= settle).collect();
    assert!(after.len() >= 3, "too few samples after frame {settle}");
    // After the settling frames each figure stays within its growth of its value then: the GPU
    // allocator's bytes and our own heap (no driver noise in either) 5%, resident memory
    // `resident_growth` (the soak rule: 5% in the long run).
    let columns = [
        (2, "GPU memory", 0.05),
        (4, "the Rust heap", 0.05),
        (1, "resident memory", resident_growth),
    ];
    for s in &after {
        // The pipeline cache is bounded (the plan's own pipelines come on top: a few).
        let bound = (tmtechs::render::PIPELINE_CACHE + 4) as u64;
        assert!(s[3] <= bound, "{} pipelines cached by frame {}", s[3], s[0]);
        for (column, what, growth) in columns {
            assert!(
                s[column] as f64 <= after[0][column] as f64 * (1.0 + growth),
                "{what} grew from {} to {} bytes by frame {}",
                after[0][column],
                s[column],
                s[0]
            );
        }
    }
}

#[test]
fn viewer_soak_shows_no_memory_growth() {
    // `make test` runs a short soak over three techniques; scripts/soak.sh runs the long one over
    // all of them (TMTECHS_SOAK_FRAMES=3000).
    let frames = std::env::var("TMTECHS_SOAK_FRAMES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(600);
    if frames >= 1000 {
        soak(frames, 500, &Technique::COMPILED, 0.05);
    } else {
        // The short run allows 25%: the driver's and the layer's C heaps
        // step by tens of MiB (see tests/memory.rs); the long run holds 5%.
        let some = [Technique::Normal, Technique::Pom, Technique::Relief];
        soak(frames, 300, &some, 0.25);
    }
}

#[test]
fn viewer_rejects_a_bad_script_before_opening() {
    let output = Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .env_remove("DISPLAY")
        .args(["view", "--frames", "1", "--at", "5:material.bogus=1"])
        .output()
        .expect("run tmtechs view");
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("bogus"), "{stderr}");
}

/// An `auto` material on a hand-made tuning of one band (parallax cheap and coarse, maxmip exact
/// and dear): a scripted budget edit chooses maxmip from the stored tuning at once, without a
/// measurement or a wait for the GPU, and the picture beside the panel changes.
#[test]
fn viewer_auto_chooses_again_when_the_budget_changes() {
    use tmtechs::bench::{truth::ground_truth::MeasuredPlane, tune};
    use tmtechs::formats::tuning_file::{TuningFile, FORMAT};
    use tmtechs::model::tuning::{BandMeasure, Candidate, Config, Tuning};
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer-auto-tuning.json");
    let gpu = common::Gpu::open();
    let mut scene = tmtechs::formats::presets::by_name("pom").unwrap();
    scene.set_technique(Technique::Auto);
    let tiling = tune::tiling_of(&scene, 0);
    let max = gpu.device.physical.limits.max_image_dimension2_d;
    let plane = MeasuredPlane::of_scene(&tune::plane_of(&scene.materials[0], tiling), max);
    let config = tune::TuneConfig::standard();
    let key = tune::key_of(&gpu.device, &plane.unwrap(), tiling, &config);
    gpu.finish();
    let candidate = |config, mean_texels, gpu_ms| Candidate {
        config,
        bands: vec![BandMeasure {
            mean_texels,
            over_1_texel: 0.0,
            pixels: 100,
            gpu_ms,
            gpu_ms_ci95: None,
        }],
    };
    let candidates = vec![
        candidate(Config::of(Technique::Parallax), 0.3, 1.0),
        candidate(Config::of(Technique::MaxMip), 0.01, 3.0),
    ];
    let tuning = Tuning {
        key,
        band_deg: 90.0,
        bands: 1,
        candidates,
    };
    let tunings = vec![tuning];
    TuningFile {
        format: FORMAT,
        tunings,
    }
    .write(&path)
    .unwrap();
    let run = |name: &str, budget: &str| {
        let at = format!("2:material.error_budget={budget}");
        let tuning = path.to_str().unwrap();
        view_validated(
            name,
            &[
                "--tuning",
                tuning,
                "--preset",
                "pom",
                "--technique",
                "auto",
                "--set",
                "material.error_budget=0.5",
                "--size",
                "640x480",
                "--frames",
                "6",
                "--at",
                &at,
            ],
        )
    };
    let (_, parallax) = run("viewer-auto-parallax", "0.4");
    let (stdout, maxmip) = run("viewer-auto-maxmip", "0.02");
    assert!(
        stdout.contains("6 frames, 1 scene updates, 0 of them waited"),
        "{stdout}"
    );
    let file = TuningFile::read(&path).unwrap();
    assert_eq!(
        file.tunings.len(),
        1,
        "the viewer measured: the key differs"
    );
    let changed = (0..480)
        .flat_map(|y| (400..640).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let (a, b) = (parallax.get_pixel(x, y), maxmip.get_pixel(x, y));
            (0..3).map(|c| a[c].abs_diff(b[c]) as u32).sum::<u32>() > 12
        })
        .count();
    assert!(
        changed > 240 * 480 / 100,
        "{changed} pixels beside the panel changed"
    );
}
