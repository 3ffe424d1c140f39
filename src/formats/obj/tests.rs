//! Tests of the OBJ loader: small files written to a temporary folder, then the real frog from
//! `assets/` and Sponza (skipped, by name, where it is absent; see `shared_data::sponza_for_test`).

use super::*;
use crate::formats::shared_data::{assets_dir, sponza_for_test};
use crate::model::imported::ObjScene;
use crate::test_dir::TempDir;
use glam::Vec3;

fn load(path: &Path) -> ObjScene {
    load_obj(path).unwrap_or_else(|e| panic!("{e}"))
}

fn load_text(test: &str, obj: &str) -> ObjScene {
    let dir = TempDir::new("obj", test);
    load(&dir.file("m.obj", obj))
}

fn error_text(test: &str, obj: impl AsRef<[u8]>) -> String {
    let dir = TempDir::new("obj", test);
    match load_obj(&dir.file("m.obj", obj)) {
        Ok(scene) => panic!("loaded: {:?}", scene.stats),
        Err(e) => e.to_string(),
    }
}

/// Geometric normal of each triangle (unnormalised, so its length is twice the area).
fn face_normals(mesh: &Mesh) -> Vec<Vec3> {
    let p = |i: u32| Vec3::from(mesh.vertices[i as usize].position);
    let tris = mesh.indices.chunks_exact(3);
    tris.map(|t| (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0])))
        .collect()
}

fn assert_frames(scene: &ObjScene) {
    for m in &scene.meshes {
        for v in &m.mesh.vertices {
            if let Some(problem) = v.frame_problem() {
                panic!("mesh `{}`: {problem}: {v:?}", m.name);
            }
        }
    }
}

/// A unit quad in the XZ plane, counter-clockwise seen from +Y, with OBJ-convention UVs.
const QUAD: &str = "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\n\
                    vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 1 0\n\
                    f 1/1/1 2/2/1 3/3/1 4/4/1\n";

#[test]
fn quad_becomes_two_triangles_with_its_winding() {
    let scene = load_text("quad", QUAD);
    assert_eq!(scene.meshes.len(), 1);
    let mesh = &scene.meshes[0].mesh;
    assert_eq!((mesh.triangle_count(), mesh.vertices.len()), (2, 4));
    for n in face_normals(mesh) {
        assert!(n.normalize().abs_diff_eq(Vec3::Y, 1e-6), "{n}");
    }
    assert_eq!(scene.bounds, ([-1.0, 0.0, -1.0], [1.0, 0.0, 1.0]));
    assert_eq!((scene.stats.triangles, scene.stats.vertices), (2, 4));
    // No mtllib, no usemtl: nothing to warn about.
    assert_eq!(scene.warnings, Vec::<String>::new());
    assert_eq!(scene.meshes[0].material, None);
    assert_frames(&scene);
}

#[test]
fn uv_v_is_flipped_to_the_vulkan_convention() {
    let scene = load_text(
        "flip",
        "v 0 0 0\nv 1 0 0\nv 0 0 -1\nvt 0.25 0.1\nvt 1 0.1\nvt 0.25 1\nf 1/1 2/2 3/3\n",
    );
    let uvs: Vec<[f32; 2]> = scene.meshes[0].mesh.vertices.iter().map(|v| v.uv).collect();
    assert_eq!(uvs, [[0.25, 0.9], [1.0, 0.9], [0.25, 0.0]]);
    // v grows toward -Z in the file, so in our convention B = dP/dv points to +Z, T = +X, and
    // cross(N, T) = cross(Y, X) = -Z: handedness -1.
    let v = &scene.meshes[0].mesh.vertices[0];
    assert!(Vec3::from_slice(&v.tangent[..3]).abs_diff_eq(Vec3::X, 1e-5));
    assert_eq!(v.tangent[3], -1.0);
}

#[test]
fn polygon_is_fanned_into_triangles_facing_one_way() {
    // A regular hexagon of radius 1 in the XY plane, counter-clockwise seen from +Z.
    let mut obj = String::new();
    for k in 0..6 {
        let a = k as f32 * std::f32::consts::TAU / 6.0;
        obj += &format!("v {} {} 0\n", a.cos(), a.sin());
    }
    obj += "f 1 2 3 4 5 6\n";
    let scene = load_text("ngon", &obj);
    let mesh = &scene.meshes[0].mesh;
    assert_eq!(mesh.triangle_count(), 4);
    let area: f32 = face_normals(mesh).iter().map(|n| n.z / 2.0).sum();
    assert!((area - 1.5 * 3f32.sqrt()).abs() < 1e-5, "{area}");
    // No normals in the file: generated, facing the winding's side.
    for v in &mesh.vertices {
        assert!(Vec3::from(v.normal).abs_diff_eq(Vec3::Z, 1e-6), "{v:?}");
    }
    assert!(scene
        .warnings
        .iter()
        .any(|w| w.contains("no texture coordinates")));
    // No uvs: the tangent generator's fallback frame, still orthonormal.
    assert_frames(&scene);
}

#[test]
fn missing_normals_are_generated_per_object() {
    // One object with normals (pointing down, to show they are kept), one without.
    let obj = "o a\nv 0 0 0\nv 1 0 0\nv 0 0 -1\nvn 0 -1 0\nf 1//1 2//1 3//1\n\
               o b\nv 0 1 0\nv 1 1 0\nv 0 1 -1\nf 4 5 6\n";
    let scene = load_text("normals", obj);
    let names: Vec<&str> = scene.meshes.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["a", "b"]);
    let normal = |m: usize| Vec3::from(scene.meshes[m].mesh.vertices[0].normal);
    assert!(normal(0).abs_diff_eq(Vec3::NEG_Y, 1e-6));
    assert!(normal(1).abs_diff_eq(Vec3::Y, 1e-6));
    assert_frames(&scene);
}

#[test]
fn one_mesh_per_object_and_material() {
    let dir = TempDir::new("obj", "groups");
    dir.file(
        "m.mtl",
        "newmtl A\nKd 1 0 0\nnewmtl B\nKs 0.5 0.5 0.5\nNs 8\n",
    );
    let obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 0 -1\n\
               o x\nusemtl A\nf 1 2 3\nusemtl B\nf 1 2 3\nusemtl A\nf 1 2 3\no y\nf 1 2 3\n";
    let scene = load(&dir.file("m.obj", obj));
    let groups: Vec<(&str, Option<usize>, usize)> = scene
        .meshes
        .iter()
        .map(|m| (m.name.as_str(), m.material, m.mesh.triangle_count()))
        .collect();
    // `usemtl` carries over into the next object, as in OBJ.
    assert_eq!(
        groups,
        [("x", Some(0), 2), ("x", Some(1), 1), ("y", Some(0), 1)]
    );
    let (a, b) = (&scene.materials[0], &scene.materials[1]);
    assert_eq!(
        (a.diffuse, a.specular, a.shininess),
        ([1.0, 0.0, 0.0], [0.0; 3], 32.0)
    );
    assert_eq!(
        (b.diffuse, b.specular, b.shininess),
        ([1.0; 3], [0.5; 3], 8.0)
    );
}

#[test]
fn maps_resolve_relative_to_the_mtl_folder() {
    let dir = TempDir::new("obj", "maps");
    for name in [
        "colour.png",
        "normal.png",
        "bump.png",
        "height.png",
        "spec.png",
        "alpha.png",
    ] {
        dir.file(&format!("mats/tex/{name}"), b"");
    }
    let mtl = "newmtl one\n\
               map_Kd tex\\Colour.PNG\n\
               map_Bump -bm 0.5 tex/normal.png\n\
               disp tex/height.png\n\
               map_Ks tex/spec.png\n\
               map_d tex/alpha.png\n\
               newmtl two\n\
               bump tex/bump.png\n\
               map_Disp TEX/HEIGHT.png\n\
               map_Kd tex/missing.png\n";
    dir.file("mats/lib.mtl", mtl);
    let scene = load(&dir.file("m.obj", format!("mtllib mats/lib.mtl\nusemtl one\n{QUAD}")));
    let tex = |name: &str| Some(dir.0.join("mats/tex").join(name));
    let one = &scene.materials[0];
    assert_eq!(one.colour_map, tex("colour.png"));
    assert_eq!(one.normal_map, tex("normal.png"));
    assert_eq!(one.height_map, tex("height.png"));
    assert_eq!(one.specular_map, tex("spec.png"));
    assert_eq!(one.alpha_map, tex("alpha.png"));
    let two = &scene.materials[1];
    assert_eq!(two.normal_map, tex("bump.png"));
    assert_eq!(two.height_map, tex("height.png"));
    assert_eq!(two.colour_map, None);
    assert_eq!(scene.warnings.len(), 1, "{:?}", scene.warnings);
    let warning = &scene.warnings[0];
    assert!(
        warning.contains("lib.mtl")
            && warning.contains("`two`")
            && warning.contains("tex/missing.png"),
        "{warning}"
    );
    assert_eq!(scene.meshes[0].material, Some(0));
}

#[test]
fn missing_mtl_is_a_warning() {
    let scene = load_text("nomtl", &format!("mtllib gone.mtl\nusemtl stone\n{QUAD}"));
    assert_eq!(scene.meshes.len(), 1);
    assert_eq!(scene.meshes[0].material, None);
    assert!(scene.materials.is_empty());
    assert_eq!(scene.warnings.len(), 2, "{:?}", scene.warnings);
    assert!(
        scene.warnings[0].contains("m.obj") && scene.warnings[0].contains("`gone.mtl` not found")
    );
    assert!(
        scene.warnings[1].contains("m.obj:2: usemtl `stone`"),
        "{}",
        scene.warnings[1]
    );
}

#[test]
fn broken_mtl_is_a_warning_naming_its_line() {
    let dir = TempDir::new("obj", "badmtl");
    dir.file("m.mtl", "newmtl a\nKd 1 1 1\nKd 1 x 1\n");
    let scene = load(&dir.file("m.obj", format!("mtllib m.mtl\n{QUAD}")));
    assert!(scene.materials.is_empty());
    assert!(
        scene.warnings[0].contains("m.mtl:3: material parse error"),
        "{:?}",
        scene.warnings
    );
}

#[test]
fn errors_name_the_file_and_line() {
    let e = error_text("range", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    assert!(
        e.ends_with("m.obj:4: vertex index 4 is out of range (3 defined above this line)"),
        "{e}"
    );
    // Indices tobj would overflow on (relative, huge) are caught before it sees them.
    let e = error_text("relative", "v 0 0 0\nvt 0 0\nf 1/1 1/-9 1/1\n");
    assert!(
        e.ends_with(
            "m.obj:3: texture coordinate index -9 is out of range (1 defined above this line)"
        ),
        "{e}"
    );
    let e = error_text("huge", "v 0 0 0\nvn 0 1 0\nf 1//99999999999 1//1 1//1\n");
    assert!(e.contains("m.obj:3: normal index"), "{e}");
    let e = error_text("parse", "v 0 0 0\n\nv 1 x 0\nf 1 2 3\n");
    assert!(e.ends_with("m.obj:3: position parse error"), "{e}");
    let e = error_text("face", "v 0 0 0\nf 1 a 1\n");
    assert!(e.ends_with("m.obj:2: face parse error"), "{e}");
    let e = error_text("nan", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n");
    assert!(
        e.ends_with("m.obj:3: a coordinate is not a finite number"),
        "{e}"
    );
    let e = load_obj(Path::new("/nonexistent/x.obj"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("/nonexistent/x.obj: cannot read:"), "{e}");
}

#[test]
fn no_faces_is_an_error() {
    for (test, obj) in [
        ("empty", ""),
        ("points", "v 0 0 0\nv 1 0 0\nf 1\nl 1 2\n"),
        ("text", "hello\nworld"),
    ] {
        let e = error_text(test, obj);
        assert!(e.ends_with("m.obj: no faces"), "{e}");
    }
}

#[test]
fn garbage_and_truncated_files_are_errors_not_panics() {
    let e = error_text("utf8", b"v 0 0 0\nv \xff\xfe 0 0\n");
    assert!(e.ends_with("m.obj:2: not UTF-8 text"), "{e}");
    // Pseudo-random bytes (a fixed LCG, so the test is reproducible).
    let mut x = 0x2545_f491_u32;
    let noise: Vec<u8> = (0..4096)
        .map(|_| {
            x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (x >> 24) as u8
        })
        .collect();
    error_text("noise", &noise);
    // Token soup from OBJ's own vocabulary: whatever tobj makes of it, it must not reach the
    // catch-all for a tobj panic.
    let dir = TempDir::new("obj", "soup");
    let words = [
        "v", "vt", "vn", "f", "l", "o", "g", "usemtl", "mtllib", "1", "2", "-1", "-7", "0", "0.5",
        "nan", "1/1/1", "2//1", "-1/-1", "3/0", "x", "\n", "\n", "\n",
    ];
    for _ in 0..300 {
        let mut obj = String::new();
        for _ in 0..40 {
            x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            obj += words[(x >> 16) as usize % words.len()];
            obj += " ";
        }
        if let Err(e) = load_obj(&dir.file("m.obj", &obj)) {
            assert!(!e.to_string().contains("parser failed"), "{e}\n{obj}");
        }
    }
    // Every prefix of a valid file, cut mid-line and all: loads or errors, never panics.
    let dir = TempDir::new("obj", "truncated");
    dir.file("m.mtl", "newmtl a\nmap_Kd -bm 1 c.png\n");
    let full = format!("mtllib m.mtl\nusemtl a\n{QUAD}f -4/-4/-1 -3/-3/-1 -2/-2/-1\n");
    for end in 0..=full.len() {
        let _ = load_obj(&dir.file("m.obj", &full[..end]));
    }
    assert_eq!(load(&dir.file("m.obj", &full)).stats.triangles, 3);
}

#[test]
fn monsterfrog_loads_its_quads_without_its_mtl() {
    let dir = assets_dir().join("monsterfrog");
    let scene = load(&dir.join("monsterfrog_mapped_00.obj"));
    assert_eq!(scene.stats.triangles, 2584);
    assert!(scene.meshes.iter().all(|m| m.material.is_none()));
    assert!(
        scene
            .warnings
            .iter()
            .any(|w| w.contains("`monsterfrog_mapped_0.mtl` not found")),
        "{:?}",
        scene.warnings
    );
    assert_frames(&scene);
}

#[test]
fn sponza_loads_with_its_materials() {
    let Some(dir) = sponza_for_test("sponza_loads_with_its_materials") else {
        return;
    };
    let scene = load(&dir.join("sponza.obj"));
    let s = scene.stats;
    println!(
        "sponza.obj: parse {:.3} s, tangents {:.3} s, {} triangles, {} vertices, {} meshes",
        s.parse_seconds,
        s.tangent_seconds,
        s.triangles,
        s.vertices,
        scene.meshes.len()
    );
    assert_eq!(s.triangles, 262_087);
    assert_eq!(scene.materials.len(), 24);
    assert_eq!(scene.warnings, Vec::<String>::new());
    assert!(scene.meshes.iter().all(|m| m.material.is_some()));
    // The README's height maps are not in the MTL (map_Bump there is a normal map): a scene assigns
    // them. They sit beside the colour maps the MTL names, which is where a scene finds them.
    let textures = dir.join("textures");
    for (material, height) in [
        ("Bricks", "spnza_bricks_a_bump.png"),
        ("Arches", "sponza_arch_bump.png"),
        ("ColumnA", "sponza_column_a_bump.png"),
        ("Lion", "lion_bump.png"),
        ("VaseRound", "vase_round_bump.png"),
    ] {
        let m = scene.materials.iter().find(|m| m.name == material).unwrap();
        assert_eq!(m.height_map, None, "{material}");
        assert!(m.normal_map.as_ref().is_some_and(|p| p.ends_with(format!("{}_normal.png", &height[..height.len() - 9]))), "{material}: {:?}", m.normal_map);
        assert_eq!(
            m.colour_map.as_ref().unwrap().parent(),
            Some(textures.as_path())
        );
        assert!(textures.join(height).is_file(), "{height}");
    }
    assert_eq!(
        scene
            .materials
            .iter()
            .filter(|m| m.alpha_map.is_some())
            .count(),
        3
    );
    assert_frames(&scene);
}

#[test]
fn mtl_colours_take_one_number_as_a_grey_and_reject_two() {
    // tobj panics on a colour with fewer than three numbers (the OBJ fuzz target found `Ke`
    // alone); one number is a grey in the MTL specification.
    let dir = TempDir::new("obj", "mtl-colours");
    let obj = "mtllib m.mtl\nusemtl A\nv 0 0 0\nv 1 0 0\nv 0 0 -1\nf 1 2 3\n";
    dir.file("m.mtl", "newmtl A\nKd 0.25\nKe\n");
    let scene = load(&dir.file("m.obj", obj));
    assert!(scene.materials.is_empty(), "{:?}", scene.materials.len());
    assert!(
        scene
            .warnings
            .iter()
            .any(|w| w.contains("m.mtl:3: `Ke` has 0 numbers")),
        "{:?}",
        scene.warnings
    );
    dir.file("m.mtl", "newmtl A\nKd 0.25\nKs 1 2\n");
    let scene = load(&dir.file("m.obj", obj));
    assert!(
        scene
            .warnings
            .iter()
            .any(|w| w.contains("m.mtl:3: `Ks` has 2 numbers")),
        "{:?}",
        scene.warnings
    );
    dir.file("m.mtl", "newmtl A\nKd 0.25\n");
    let scene = load(&dir.file("m.obj", obj));
    assert_eq!(scene.materials[0].diffuse, [0.25; 3]);
}
