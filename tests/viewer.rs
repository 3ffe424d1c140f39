//! The viewer end to end, as CI runs it: a real window under Xvfb on lavapipe with validation on.
//! It opens a preset, runs frames, changes technique and window size mid-run, and writes a
//! screenshot that must show a lit scene and the panels.

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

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
            .find(|n| !Path::new(&format!("/tmp/.X11-unix/X{n}")).exists())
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

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[test]
fn viewer_runs_changes_and_screenshots_validation_clean() {
    let x = Xvfb::start();
    let shot = Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer-test.png");
    let _ = std::fs::remove_file(&shot);
    let output = Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .args([
            "view",
            "--validate",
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
            "--screenshot",
        ])
        .arg(&shot)
        .output()
        .expect("run tmtechs view");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(!stderr.contains("[vulkan"), "validation messages: {stderr}");

    let img = image::open(&shot).expect("the screenshot").to_rgb8();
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
    let lum: Vec<f32> = (350..600)
        .flat_map(|y| (420..800).map(move |x| (x, y)))
        .map(|(x, y)| {
            let p = img.get_pixel(x, y);
            (p[0] as f32 + p[1] as f32 + p[2] as f32) / 3.0
        })
        .collect();
    let mean = lum.iter().sum::<f32>() / lum.len() as f32;
    let std = (lum.iter().map(|l| (l - mean).powi(2)).sum::<f32>() / lum.len() as f32).sqrt();
    assert!(
        mean > 60.0 && std > 10.0,
        "scene area mean {mean}, std {std}"
    );
}

#[test]
fn viewer_keeps_its_scene_when_a_loaded_one_does_not_fit_the_device() {
    let x = Xvfb::start();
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
    let shot = dir.join("viewer-kept.png");
    let _ = std::fs::remove_file(&shot);
    let output = Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .args(["view", "--validate", "--preset", "pom", "--size", "640x480"])
        .args(["--frames", "12", "--at"])
        .arg(format!("4:scene={}", huge_file.display()))
        .arg("--screenshot")
        .arg(&shot)
        .output()
        .expect("run tmtechs view");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(!stderr.contains("[vulkan"), "validation messages: {stderr}");
    // Still the POM plane right of the panel: lit and not uniform.
    let img = image::open(&shot).expect("the screenshot").to_rgb8();
    let lum: Vec<f32> = (280..480)
        .flat_map(|y| (380..640).map(move |x| (x, y)))
        .map(|(x, y)| {
            let p = img.get_pixel(x, y);
            (p[0] as f32 + p[1] as f32 + p[2] as f32) / 3.0
        })
        .collect();
    let mean = lum.iter().sum::<f32>() / lum.len() as f32;
    let std = (lum.iter().map(|l| (l - mean).powi(2)).sum::<f32>() / lum.len() as f32).sqrt();
    assert!(
        mean > 60.0 && std > 10.0,
        "scene area mean {mean}, std {std}"
    );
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
