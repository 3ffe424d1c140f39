//! Memory across a long run: every shipped scene and preset loaded, drawn and dropped in turn,
//! four times, in one process leaves nothing allocated on the device, no Rust heap memory held
//! (a counting allocator), and resident memory flat once warm; and a scene that asks for more
//! device memory than the device has is one clear error, not a crash, after which the same device
//! still draws.

mod common;

use common::{tmtechs, xml_files, Gpu};
use std::path::Path;
use tmtechs::formats::{presets, shared_data, xml};
use tmtechs::model::Scene;
use tmtechs::render::headless::Headless;

/// Counts the bytes the Rust code of this process holds on the heap (the driver's and the
/// validation layer's C allocations are not counted: resident memory covers those).
#[global_allocator]
static ALLOCATOR: tmtechs::heap::CountingAllocator = tmtechs::heap::CountingAllocator;

fn live_bytes() -> i64 {
    tmtechs::heap::live_bytes()
}

/// The two tests measure the process's memory: one at a time.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

extern "C" {
    /// glibc: returns freed heap memory to the system, so resident memory shows what is held,
    /// not what the allocator keeps cached.
    fn malloc_trim(pad: usize) -> i32;
}

/// Anonymous resident memory of this process in bytes (`tmtechs::viewer::resident_bytes`), after
/// giving freed heap memory back.
fn resident_bytes() -> u64 {
    // SAFETY: malloc_trim only releases free memory; it has no preconditions.
    unsafe { malloc_trim(0) };
    tmtechs::viewer::resident_bytes()
}

/// Every shipped scene (Sponza's only where it is found) and every preset.
fn every_scene() -> Vec<Scene> {
    let sponza = shared_data::sponza_dir().is_ok();
    let mut scenes: Vec<Scene> = xml_files("scenes")
        .into_iter()
        .map(|p| Path::new(env!("CARGO_MANIFEST_DIR")).join(p))
        .filter(|p| {
            sponza
                || !std::fs::read_to_string(p)
                    .unwrap()
                    .contains("assets/sponza/")
        })
        .map(|p| xml::load_scene(&p).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    scenes.extend(
        presets::list()
            .iter()
            .map(|p| presets::by_name(p.name).unwrap_or_else(|| panic!("preset {}", p.name))),
    );
    scenes
}

#[test]
fn switching_scenes_leaks_no_device_memory_and_no_host_memory() {
    let _alone = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let scenes = every_scene();
    let gpu = Gpu::open();
    let baseline = gpu.device.allocated_bytes();
    let (mut resident, mut live) = (Vec::new(), Vec::new());
    for round in 0..4 {
        for scene in &scenes {
            let mut headless = Headless::new(&gpu.device, scene, 64, 48, false)
                .unwrap_or_else(|e| panic!("{}: {e}", scene.source));
            headless
                .render(scene)
                .unwrap_or_else(|e| panic!("{}: {e}", scene.source));
            assert!(gpu.device.allocated_bytes() > baseline, "{}", scene.source);
            drop(headless);
            assert_eq!(
                gpu.device.allocated_bytes(),
                baseline,
                "round {round}: {} left device memory allocated",
                scene.source
            );
        }
        resident.push(resident_bytes());
        live.push(live_bytes());
    }
    let mib = |b: u64| b as f64 / 1048576.0;
    eprintln!(
        "{} scenes, four rounds: resident {:?} MiB; Rust heap {:?} MiB",
        scenes.len(),
        resident
            .iter()
            .map(|&b| (mib(b) * 10.0).round() / 10.0)
            .collect::<Vec<_>>(),
        live.iter()
            .map(|&b| (mib(b as u64) * 100.0).round() / 100.0)
            .collect::<Vec<_>>()
    );
    // Our own heap returns to the same size every round (a few KiB of lazily made statics aside).
    assert!(
        (live[3] - live[0]).abs() < 256 << 10,
        "the Rust heap went from {} to {} bytes",
        live[0],
        live[3]
    );
    // Resident (anonymous) memory: the hard checks are the two above; what the driver's and the
    // validation layer's C heaps do is not ours to hold to a few percent. They step up and down by
    // tens of MiB between rounds, with validation or without, while the Rust heap stays flat to the
    // byte; the first round is the cold start. So only a gross leak fails here (Sponza's textures
    // kept per round would add 180 MiB a round): the last round stays within 1.5 times the second.
    assert!(
        resident[3] as f64 <= resident[1] as f64 * 1.5,
        "resident memory grew from {} to {} bytes from the second round to the fourth",
        resident[1],
        resident[3]
    );
    // The validation layer reports any Vulkan object still alive at teardown.
    gpu.finish();
}

/// A scene of `n` planes, each with its own generated 8192x8192 set (about 980 MiB each).
fn huge_scene(n: usize) -> String {
    let mut text = String::from("<scene>\n");
    for i in 0..n {
        text += &format!(
            "  <material name=\"m{i}\" technique=\"pom\" textures=\"bricks\" texture_size=\"{}\"/>\n  <model shape=\"plane\" material=\"m{i}\" position=\"{i},0,0\"/>\n",
            8192 - i
        );
    }
    text + "</scene>\n"
}

#[test]
fn a_scene_larger_than_device_memory_is_one_error_and_the_device_still_draws() {
    let _alone = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let gpu = Gpu::open();
    let heap = gpu.device.physical.device_local_bytes;
    // Enough sets to exceed the heap (lavapipe: 2 GiB, so three).
    let n = (heap / (800 << 20) + 1).clamp(1, 200) as usize;
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let scene = xml::parse_scene(&huge_scene(n), "huge.xml", dir).unwrap_or_else(|e| panic!("{e}"));
    let start = std::time::Instant::now();
    let error = match Headless::new(&gpu.device, &scene, 32, 24, false) {
        Ok(_) => panic!("{n} 8192x8192 sets fit a {heap}-byte heap"),
        Err(e) => e.to_string(),
    };
    assert!(
        error.contains("out of device memory") && error.contains("MiB") && error.contains("bricks"),
        "{error}"
    );
    // Refused from the headers, before generating gigabytes of texels.
    assert!(start.elapsed().as_secs() < 20, "{:?}", start.elapsed());
    // The device is still good for a scene that fits.
    let small = presets::by_name("default").unwrap();
    let frame = common::render(&gpu, &small, 32, 24);
    assert!(frame.all_finite());
    drop(frame);
    gpu.finish();

    // Through the command line: one `tmtechs:` line and a non-zero exit.
    let file = dir.join("huge.xml");
    std::fs::write(&file, huge_scene(n)).unwrap();
    let o = tmtechs(&[
        "render",
        "--scene",
        file.to_str().unwrap(),
        "--size",
        "16x12",
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with("tmtechs: ") && stderr.contains("out of device memory"),
        "{stderr}"
    );
}
