//! Shared by the integration tests: a validated device, headless renders, and image statistics.
//! Every test that draws runs with the Khronos validation layer on; `Gpu::finish` tears everything
//! down and fails on any validation error or warning, leak reports at device destruction included.
#![allow(dead_code)]

pub mod gltf;

use std::sync::Arc;
use tmtechs::model::Scene;
use tmtechs::render::headless::Headless;
use tmtechs::vk::debug::MessageCounts;
use tmtechs::vk::Device;

pub struct Gpu {
    pub device: Arc<Device>,
    counts: Arc<MessageCounts>,
}

impl Gpu {
    pub fn open() -> Gpu {
        cold_cone_cache();
        let device =
            tmtechs::gpu::open(true, None).expect("a Vulkan device (lavapipe) with validation");
        let counts = device
            .instance
            .validation_counts()
            .expect("validation is on");
        Gpu { device, counts }
    }

    /// Drops the device and instance, then asserts the validation layer said nothing.
    pub fn finish(self) {
        let counts = self.counts.clone();
        drop(self.device);
        assert_eq!(
            (counts.errors(), counts.warnings()),
            (0, 0),
            "validation errors/warnings (see stderr)"
        );
    }
}

/// One frame of `scene`: HDR colour (RGBA f32) and the tone-mapped RGBA8 output.
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub hdr: Vec<f32>,
    pub output: Vec<u8>,
}

/// A benchmark configuration for correctness, not times: `config` at `size` with one measured
/// frame per row, no warm-up frames and a single round.
pub fn one_frame_rows(
    config: tmtechs::bench::run::BenchConfig,
    (width, height): (u32, u32),
) -> tmtechs::bench::run::BenchConfig {
    tmtechs::bench::run::BenchConfig {
        width,
        height,
        frames: 1,
        warmup: 0,
        frames_per_visit: 1,
        max_seconds: 0.0,
        ..config
    }
}

/// Runs the `tmtechs` binary with `args` in the crate's folder (so `tests/...` paths work).
/// Points the cone-map cache (`surface::cone_cache`) and the block-compressed maps' cache
/// (`formats::block::cache`) of this test process, and of the binaries it runs, at folders of its
/// own, empty at the start: no test depends on (or fills) a user's cache.
pub fn cold_cone_cache() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let root = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
        let id = std::process::id().to_string();
        for (name, env) in [
            ("cone-cache", tmtechs::surface::cone_cache::ENV),
            ("bc-cache", tmtechs::formats::block::cache::ENV),
        ] {
            let dir = root.join(name).join(&id);
            let _ = std::fs::remove_dir_all(&dir);
            std::env::set_var(env, dir);
        }
    });
}

pub fn tmtechs(args: &[&str]) -> std::process::Output {
    cold_cone_cache();
    std::process::Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the tmtechs binary runs")
}

/// The `.xml` files of `dir` (relative to the crate), by name, as paths relative to the crate (as
/// the binary, run in the crate's folder, names them in messages). Panics if there are none.
pub fn xml_files(dir: &str) -> Vec<std::path::PathBuf> {
    let dir = std::path::Path::new(dir);
    let absolute = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut files: Vec<_> = std::fs::read_dir(&absolute)
        .unwrap_or_else(|e| panic!("{}: {e}", absolute.display()))
        .map(|e| dir.join(e.unwrap().file_name()))
        .filter(|p| p.extension().is_some_and(|e| e == "xml"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no scene files in {}", dir.display());
    files
}

pub fn render(gpu: &Gpu, scene: &Scene, width: u32, height: u32) -> Frame {
    let mut headless =
        Headless::new(&gpu.device, scene, width, height, false).expect("renderer for the scene");
    headless.render(scene).expect("frame");
    Frame {
        width,
        height,
        hdr: headless.read_hdr().expect("hdr readback"),
        output: headless.read_output().expect("output readback"),
    }
}

impl Frame {
    /// Linear luminance of HDR pixel (x, y).
    pub fn luminance(&self, x: u32, y: u32) -> f32 {
        let i = ((y * self.width + x) * 4) as usize;
        0.2126 * self.hdr[i] + 0.7152 * self.hdr[i + 1] + 0.0722 * self.hdr[i + 2]
    }

    /// Mean luminance over the rectangle [x0, x1) x [y0, y1).
    pub fn mean_luminance(&self, x0: u32, y0: u32, x1: u32, y1: u32) -> f32 {
        let mut sum = 0.0;
        for y in y0..y1 {
            for x in x0..x1 {
                sum += self.luminance(x, y);
            }
        }
        sum / ((x1 - x0) * (y1 - y0)) as f32
    }

    pub fn all_finite(&self) -> bool {
        self.hdr.iter().all(|v| v.is_finite())
    }

    /// Pixels whose HDR colour differs from `background` (the surface's coverage).
    pub fn coverage(&self, background: [f32; 3]) -> Vec<bool> {
        self.hdr
            .chunks_exact(4)
            .map(|p| (0..3).any(|c| (p[c] - background[c]).abs() > 1e-3))
            .collect()
    }

    /// Root-mean-square difference of the HDR colour (RGB) against another frame.
    pub fn rmse(&self, other: &Frame) -> f32 {
        let mut sum = 0.0f64;
        let mut n = 0usize;
        for (a, b) in self.hdr.chunks_exact(4).zip(other.hdr.chunks_exact(4)) {
            for c in 0..3 {
                let d = (a[c] - b[c]) as f64;
                sum += d * d;
                n += 1;
            }
        }
        (sum / n as f64).sqrt() as f32
    }

    /// Largest per-channel HDR difference against another frame.
    pub fn max_diff(&self, other: &Frame) -> f32 {
        self.hdr
            .iter()
            .zip(&other.hdr)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f32::max)
    }

    /// Writes the output PNG under target/test-output/ for a human to look at after a failure.
    pub fn save(&self, name: &str) -> std::path::PathBuf {
        let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("test-output");
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{name}.png"));
        image::save_buffer(
            &path,
            &self.output,
            self.width,
            self.height,
            image::ColorType::Rgba8,
        )
        .unwrap();
        path
    }
}

/// Every file a benchmark run writes into `dir` exists and is not nearly empty.
pub fn assert_bench_outputs(dir: &std::path::Path) {
    for file in [
        "results.json",
        "results.csv",
        "report.md",
        "report.html",
        "error_vs_time.png",
        "error_vs_time.svg",
        "error_vs_samples.png",
        "error_vs_samples.svg",
    ] {
        let meta = std::fs::metadata(dir.join(file)).unwrap_or_else(|_| panic!("{file} missing"));
        assert!(meta.len() > 100, "{file} is nearly empty");
    }
}
