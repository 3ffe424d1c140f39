//! Inputs of the stability suite that no shipped file provides, written before the suite runs
//! into one folder (`dir()`): a 16-bit height ramp finer than 8 bits can hold, a height map as wide
//! as Vulkan's guaranteed-at-least image limit on lavapipe (16384), and OBJ models with mirrored
//! UVs (negative tangent-space handedness), a degenerate UV triangle and zero-length normals, each
//! with a scene file that draws it with the generated bricks; and a scene of the bricks on a
//! sphere, whose rim the parallax family sees at every grazing angle.

use std::path::{Path, PathBuf};

/// Where the inputs are written: the system's temporary folder, one folder shared by every run
/// (the files are small and always rewritten the same).
pub fn dir() -> PathBuf {
    std::env::temp_dir().join("tmtechs-stability-inputs")
}

/// The 16-bit ramp: 1024 x 16, the height rising by 64 / 65535 per texel along u, so an 8-bit
/// reading would see steps four texels wide.
pub const RAMP16: &str = "ramp16.png";
/// The wide map: 16384 x 8, a 16-bit sine along u of period 64 texels.
pub const WIDE: &str = "wide-16384.png";

/// The OBJ models' scene files, with what each model has.
pub const OBJ_SCENES: [(&str, &str); 3] = [
    ("mirrored-uv.xml", "OBJ with mirrored UVs"),
    ("degenerate-uv.xml", "OBJ with a degenerate UV triangle"),
    ("zero-normals.xml", "OBJ with zero-length normals"),
];

/// The sphere's scene file.
pub const SPHERE_SCENE: (&str, &str) = ("sphere.xml", "on a sphere");

/// Writes every input into `dir()`.
pub fn write() -> Result<(), String> {
    let dir = dir();
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let ramp = image::ImageBuffer::<image::Luma<u16>, _>::from_fn(1024, 16, |x, _| {
        image::Luma([(x * 64) as u16])
    });
    save(&dir.join(RAMP16), ramp)?;
    let wide = image::ImageBuffer::<image::Luma<u16>, _>::from_fn(16384, 8, |x, _| {
        let phase = x as f64 / 64.0 * std::f64::consts::TAU;
        image::Luma([((0.5 + 0.5 * phase.sin()) * 65535.0).round() as u16])
    });
    save(&dir.join(WIDE), wide)?;
    for (scene, _) in OBJ_SCENES {
        let stem = scene.trim_end_matches(".xml");
        let obj = format!("{stem}.obj");
        text(&dir.join(&obj), &obj_text(stem))?;
        text(
            &dir.join(scene),
            &scene_text(&obj, &format!(r#"obj="{obj}""#)),
        )?;
    }
    text(
        &dir.join(SPHERE_SCENE.0),
        &scene_text("a sphere", r#"shape="sphere""#),
    )?;
    Ok(())
}

fn save(path: &Path, image: image::ImageBuffer<image::Luma<u16>, Vec<u16>>) -> Result<(), String> {
    replace(path, |tmp| {
        image
            .save_with_format(tmp, image::ImageFormat::Png)
            .map_err(|e| e.to_string())
    })
}

fn text(path: &Path, text: &str) -> Result<(), String> {
    replace(path, |tmp| {
        std::fs::write(tmp, text).map_err(|e| e.to_string())
    })
}

/// Writes `path` through `write` into a file of its own beside it, then renames it into place:
/// several suites (tests in parallel, or processes) may write the same inputs at once, and a
/// reader must never see a file half written.
fn replace(path: &Path, write: impl FnOnce(&Path) -> Result<(), String>) -> Result<(), String> {
    static NEXT: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let tmp = path.with_extension(format!("{}-{n}.part", std::process::id()));
    write(&tmp)
        .and_then(|()| std::fs::rename(&tmp, path).map_err(|e| e.to_string()))
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// A 2 x 2 unit square in the XZ plane facing +Y, as four quads; `kind` picks its defect.
fn obj_text(kind: &str) -> String {
    let mut obj = format!("# tmtechs stability input: {kind}\n");
    for z in 0..3 {
        for x in 0..3 {
            obj += &format!("v {} 0 {}\n", x as f32 - 1.0, 1.0 - z as f32);
        }
    }
    // Texture coordinates per vertex; `mirrored-uv` flips u on the right half (its tangent frames
    // take the other handedness there), `degenerate-uv` gives one corner quad a single uv.
    for z in 0..3 {
        for x in 0..3 {
            let u = match kind {
                "mirrored-uv" if x == 2 => 0.0,
                _ => x as f32 * 0.5,
            };
            obj += &format!("vt {u} {}\n", z as f32 * 0.5);
        }
    }
    obj += "vt 0.25 0.25\n";
    obj += match kind {
        "zero-normals" => "vn 0 0 0\n",
        _ => "vn 0 1 0\n",
    };
    for z in 0..2 {
        for x in 0..2 {
            let i = |dx: usize, dz: usize| (z + dz) * 3 + x + dx + 1;
            let corners = [i(0, 0), i(1, 0), i(1, 1), i(0, 1)];
            let degenerate = kind == "degenerate-uv" && x == 0 && z == 0;
            obj += "f";
            for c in corners {
                let t = if degenerate { 10 } else { c };
                obj += &format!(" {c}/{t}/1");
            }
            obj += "\n";
        }
    }
    obj
}

/// A scene drawing the bricks on `what`, the model with attributes `model` (an `obj` file or a
/// `shape`).
fn scene_text(what: &str, model: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by tmtechs stability (src/bench/stability/inputs.rs). -->
<scene description="stability input {what}">
  <camera eye="0,1.0,1.7" target="0,0,0"/>
  <light kind="directional" direction="-0.4,-1,-0.3"/>
  <material name="bricks" technique="pom" textures="bricks" height_scale="0.08"/>
  <model {model} material="bricks"/>
</scene>
"#
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_inputs_are_what_they_claim() {
        super::write().unwrap();
        let dir = super::dir();
        let ramp = image::open(dir.join(super::RAMP16)).unwrap().to_luma16();
        assert_eq!((ramp.width(), ramp.get_pixel(3, 0).0[0]), (1024, 192));
        let wide = image::open(dir.join(super::WIDE)).unwrap();
        assert_eq!(wide.width(), 16384);
        let mirrored = std::fs::read_to_string(dir.join("mirrored-uv.obj")).unwrap();
        assert!(mirrored.contains("vt 0 1\n") && mirrored.matches("\nf ").count() == 4);
        let zero = std::fs::read_to_string(dir.join("zero-normals.obj")).unwrap();
        assert!(zero.contains("vn 0 0 0"));
    }
}
