//! Big maps as a user brings them: a generated 8192x4096 set (colour, normal, height) through
//! `bench --quick` (validation on) is measured at the level its views resolve, says so, and
//! stays under 1 GiB of resident memory; its time is the benchmark's to report, not this test's.

use crate::common;

use common::tmtechs;
use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::ExtendedColorType;
use std::path::{Path, PathBuf};

const W: u32 = 8192;
const H: u32 = 4096;

fn write_png(path: &Path, bytes: &[u8], colour: ExtendedColorType) {
    let file = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    let encoder = PngEncoder::new_with_quality(file, CompressionType::Fast, FilterType::Sub);
    image::ImageEncoder::write_image(encoder, bytes, W, H, colour).unwrap();
}

/// Writes the set and a scene naming it into `dir`; returns the scene's path. The height is two
/// crossed sine waves; the normal map is its DX normal; the colour follows the height.
fn write_set(dir: &Path) -> PathBuf {
    let height = |x: u32, y: u32| {
        let (u, v) = (x as f32 / 256.0, y as f32 / 256.0);
        0.5 + 0.25 * (u * std::f32::consts::TAU).sin() * (v * std::f32::consts::TAU).sin()
    };
    let mut grey = Vec::with_capacity((W * H) as usize);
    let mut normal = Vec::with_capacity((W * H * 3) as usize);
    let mut colour = Vec::with_capacity((W * H * 3) as usize);
    for y in 0..H {
        for x in 0..W {
            let h = height(x, y);
            let (dx, dy) = (height(x + 1, y) - h, height(x, y + 1) - h);
            let n = glam::Vec3::new(-dx * 64.0, -dy * 64.0, 1.0).normalize() * 0.5 + 0.5;
            grey.push((h * 255.0) as u8);
            normal.extend((n * 255.0).to_array().map(|c| c as u8));
            colour.extend([(h * 200.0) as u8, 120, (255.0 - h * 200.0) as u8]);
        }
    }
    write_png(&dir.join("big_height.png"), &grey, ExtendedColorType::L8);
    write_png(
        &dir.join("big_normal.png"),
        &normal,
        ExtendedColorType::Rgb8,
    );
    write_png(
        &dir.join("big_colour.png"),
        &colour,
        ExtendedColorType::Rgb8,
    );
    let scene = dir.join("big.xml");
    std::fs::write(
        &scene,
        r#"<scene>
  <material name="big" technique="pom" colour="big_colour.png" normal="big_normal.png"
            normal_y="dx" height="big_height.png" height_kind="height"/>
  <model shape="plane" material="big"/>
</scene>
"#,
    )
    .unwrap();
    scene
}

#[test]
fn a_quick_bench_on_an_8192x4096_set_measures_it_at_the_level_its_views_resolve() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("big-maps");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scene = write_set(&dir);
    let out = dir.join("bench");
    let o = tmtechs(&[
        "--validate",
        "bench",
        "--quick",
        "--textures",
        scene.to_str().unwrap(),
        "--techniques",
        "normal,pom,maxmip",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    // Every map was measured smaller, each by the same factor (the three have one size), and
    // the texel unit is the measured height map's.
    let reduced = results["reduced_maps"].as_array().unwrap();
    let roles: Vec<&str> = reduced
        .iter()
        .map(|m| m["role"].as_str().unwrap())
        .collect();
    assert_eq!(roles, ["colour", "normal", "height"], "{results:#}");
    let measured = &reduced[0]["measured"];
    assert!(reduced
        .iter()
        .all(|m| m["size"] == serde_json::json!([W, H])));
    assert!(reduced.iter().all(|m| &m["measured"] == measured));
    let [mw, mh] = [0, 1].map(|i| measured[i].as_u64().unwrap());
    assert!(
        mw * 8 <= u64::from(W) && mw * H as u64 == mh * W as u64,
        "{measured}"
    );
    assert_eq!(results["texture_size"], *measured);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        report.contains("Maps measured at the level the views resolve"),
        "{report}"
    );
    // maxmip stays exact against the surface measured.
    let rows = results["results"].as_array().unwrap();
    assert_eq!(rows.len(), 6);
    for row in rows.iter().filter(|r| r["technique"] == "maxmip") {
        let mean = row["uv_error_texels"]["mean"].as_f64().unwrap();
        assert!(mean <= 0.05, "maxmip at {}: {mean} texels", row["view"]);
    }
    let peak = results["peak_resident_bytes"].as_u64().unwrap();
    eprintln!("peak resident memory {} MiB", peak >> 20);
    assert!(peak < 1 << 30, "peak resident memory {} MiB", peak >> 20);
}
