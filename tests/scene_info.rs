//! `scene-info` tells the truth (docs/architecture.md, section 4): what a scene's plan builds is
//! only what its materials' techniques read, and the report says so. Checked on the renderer's own
//! account of what it built, and once through the command line's JSON.

use crate::common;

use common::{tmtechs, Gpu};
use std::path::Path;
use tmtechs::formats::xml;
use tmtechs::model::Scene;
use tmtechs::render::headless::Headless;
use tmtechs::render::info::SceneInfo;

/// `tests/scenes/good/`, where the small map files are.
fn good_dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/scenes/good"))
}

fn scene(body: &str) -> Scene {
    let text = format!("<scene><light kind='point' position='0,1,0'/>{body}</scene>");
    xml::parse_scene(&text, "test scene", good_dir()).unwrap_or_else(|e| panic!("{e}"))
}

fn info_of(gpu: &Gpu, scene: &Scene) -> SceneInfo {
    let headless = Headless::new(&gpu.device, scene, 32, 24, false).expect("renderer");
    SceneInfo::new(scene, &headless.renderer, 0.0)
}

/// A material of every map file, drawn with `technique`.
fn files_material(name: &str, technique: &str) -> String {
    format!(
        "<material name='{name}' technique='{technique}' colour='grey-colour.png'
                   normal='flat-normal.png' normal_y='gl' height='ramp-height.png'
                   height_kind='depth'/>"
    )
}

#[test]
fn normal_mapping_builds_one_pipeline_and_loads_no_height_map() {
    let gpu = Gpu::open();
    let s = scene(&format!(
        "{}{}<model shape='plane' material='a'/><model shape='sphere' material='b'/>",
        files_material("a", "normal"),
        files_material("b", "normal")
    ));
    let info = info_of(&gpu, &s);
    assert_eq!(info.pipelines.len(), 1, "{:?}", info.pipelines);
    assert_eq!(info.pipelines[0].label, "normal");
    assert_eq!(info.pipelines[0].stages, ["vertex", "fragment"]);
    assert!(!info.tessellation);
    // Both materials read the same two files: two textures, each bound twice; no height map.
    assert_eq!(info.textures.len(), 2, "{:?}", info.textures);
    for t in &info.textures {
        assert!(!t.source.contains("ramp-height"), "{t:?}");
        assert_ne!(t.format, "R16_UNORM", "{t:?}");
        assert_eq!(t.used_as.len(), 2, "{t:?}");
    }
    let not_loaded: Vec<(&str, &str)> = info
        .not_loaded
        .iter()
        .map(|n| (n.material.as_str(), n.role.as_str()))
        .collect();
    assert_eq!(not_loaded, [("a", "height"), ("b", "height")]);
    assert!(info.text().contains("tessellation stages: none"));
    gpu.finish();
}

#[test]
fn texture_mapping_loads_neither_normal_nor_height_and_unused_materials_nothing() {
    let gpu = Gpu::open();
    let s = scene(&format!(
        "{}{}<model shape='plane' material='t'/>",
        files_material("t", "texture"),
        files_material("unused", "pom")
    ));
    let info = info_of(&gpu, &s);
    assert_eq!(info.textures.len(), 1);
    assert!(info.textures[0].source.ends_with("grey-colour.png"));
    assert_eq!(info.permutations, ["texture"]);
    let unused = info.materials.iter().find(|m| m.name == "unused").unwrap();
    assert!(!unused.used && unused.maps.is_empty());
    gpu.finish();
}

#[test]
fn the_tessellation_pipeline_is_listed_only_when_a_material_tessellates() {
    let gpu = Gpu::open();
    let tessellated = scene(
        "<material name='t' technique='tessellation' textures='bricks' texture_size='16'/>
         <material name='p' technique='pom' textures='bricks' texture_size='16'/>
         <model shape='grid' subdivisions='4' material='t'/><model shape='plane' material='p'/>",
    );
    let info = info_of(&gpu, &tessellated);
    assert!(info.tessellation);
    let labels: Vec<&str> = info.pipelines.iter().map(|p| p.label.as_str()).collect();
    assert_eq!(labels, ["pom+spec+ao", "tessellation+spec+ao"]);
    assert_eq!(
        info.pipelines[1].stages,
        [
            "vertex",
            "tessellation control",
            "tessellation evaluation",
            "fragment"
        ]
    );
    assert!(info.text().contains("tessellation stages: yes"));
    // The generated set is made once for both materials and its maps shared.
    assert!(info.textures.iter().all(|t| t.used_as.len() == 2));

    let mut without = tessellated.clone();
    without.materials[0].technique = tmtechs::permutation::Technique::Displacement;
    let info_without = info_of(&gpu, &without);
    assert!(!info_without.tessellation);
    assert!(info_without.pipelines.iter().all(|p| p.stages.len() == 2));
    gpu.finish();
}

#[test]
fn scene_info_prints_text_and_json() {
    let file = "tests/scenes/good/files.xml";
    let o = tmtechs(&["scene-info", "--validate", file]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    for part in [
        "pipelines (1)",
        "textures (3",
        "passes:",
        "GPU memory",
        "load time",
    ] {
        assert!(text.contains(part), "no `{part}` in\n{text}");
    }
    let o = tmtechs(&["scene-info", file, "--json", "--technique", "normal"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(json["permutations"], serde_json::json!(["normal"]));
    assert_eq!(json["not_loaded"][0]["role"], "height");
    assert!(json["gpu_memory"]["total"].as_u64().unwrap() > 0);
    for key in [
        "parse",
        "decode",
        "tangents",
        "upload",
        "pipelines",
        "total",
    ] {
        assert!(json["load_seconds"][key].is_number(), "{key}");
    }
    let o = tmtechs(&["scene-info", "tests/scenes/bad/out-of-range.xml"]);
    assert!(!o.status.success());
}

#[test]
fn odd_files_upload_at_their_own_sizes() {
    let gpu = Gpu::open();
    let s = xml::load_scene(&good_dir().join("odd-textures.xml")).unwrap_or_else(|e| panic!("{e}"));
    let info = info_of(&gpu, &s);
    let sizes: Vec<(String, u32, u32, &str, u32)> = info
        .textures
        .iter()
        .map(|t| {
            let name = t.source.rsplit('/').next().unwrap().to_string();
            (name, t.width, t.height, t.format.as_str(), t.mips)
        })
        .collect();
    let expected = [
        ("palette-colour.png", 5, 3, "R8G8B8A8_SRGB", 3),
        ("flat-normal.png", 4, 4, "R8G8B8A8_UNORM", 3),
        ("ramp16-height.png", 7, 5, "R16_UNORM", 1),
        ("grey-ao.png", 3, 3, "R8_UNORM", 2),
    ];
    let expected: Vec<(String, u32, u32, &str, u32)> = expected
        .iter()
        .map(|(n, w, h, f, m)| (n.to_string(), *w, *h, *f, *m))
        .collect();
    assert_eq!(sizes, expected);
    gpu.finish();
}

#[test]
fn switching_technique_loads_only_the_new_maps_and_matches_a_fresh_build() {
    let gpu = Gpu::open();
    let normal = scene(&format!(
        "{}<model shape='plane' material='a'/>",
        files_material("a", "normal")
    ));
    let mut pom = normal.clone();
    pom.set_technique(tmtechs::permutation::Technique::Pom);
    let mut headless = Headless::new(&gpu.device, &normal, 32, 24, false).unwrap();
    let textures = |h: &Headless| h.renderer.content().textures.len();
    assert_eq!(textures(&headless), 2, "colour and normal");
    headless.update_scene(&pom).unwrap();
    assert_eq!(textures(&headless), 3, "and now the height map");
    headless.render(&pom).unwrap();
    assert_eq!(
        headless.read_hdr().unwrap(),
        common::render(&gpu, &pom, 32, 24).hdr
    );
    headless.update_scene(&normal).unwrap();
    assert_eq!(textures(&headless), 2, "the height map is let go");
    headless.render(&normal).unwrap();
    assert_eq!(
        headless.read_hdr().unwrap(),
        common::render(&gpu, &normal, 32, 24).hdr
    );
    drop(headless);
    gpu.finish();
}

#[test]
fn the_height_bounds_are_built_only_for_maxmip_and_shared() {
    let gpu = Gpu::open();
    let s = scene(&format!(
        "{}{}{}<model shape='plane' material='a'/><model shape='sphere' material='b'/>\
         <model shape='cube' material='c'/>",
        files_material("a", "maxmip"),
        files_material("b", "maxmip"),
        files_material("c", "pom")
    ));
    let info = info_of(&gpu, &s);
    let bounds: Vec<_> = info
        .textures
        .iter()
        .filter(|t| t.source.starts_with("max-height mips of"))
        .collect();
    // One hierarchy for the one height file, bound by both maxmip materials, not by pom.
    assert_eq!(bounds.len(), 1, "{:?}", info.textures);
    let b = bounds[0];
    assert!(b.source.contains("ramp-height"), "{b:?}");
    assert_eq!(b.format, "R16G16B16A16_UNORM");
    assert!(b.mips > 1, "{b:?}");
    let mut users = b.used_as.clone();
    users.sort();
    assert_eq!(users, ["a:height bounds", "b:height bounds"]);
    // And nothing says a pom material left its (derived) bounds unloaded.
    assert!(
        info.not_loaded.iter().all(|n| n.role != "height bounds"),
        "{:?}",
        info.not_loaded
    );
    gpu.finish();
}

#[test]
fn the_cone_map_is_built_only_for_cone_and_shared() {
    let gpu = Gpu::open();
    let s = scene(&format!(
        "{}{}{}<model shape='plane' material='a'/><model shape='sphere' material='b'/>\
         <model shape='cube' material='c'/>",
        files_material("a", "cone"),
        files_material("b", "cone"),
        files_material("c", "maxmip")
    ));
    let info = info_of(&gpu, &s);
    let cones: Vec<_> = info
        .textures
        .iter()
        .filter(|t| t.source.starts_with("cone map of"))
        .collect();
    assert_eq!(cones.len(), 1, "{:?}", info.textures);
    let c = cones[0];
    assert!(c.source.contains("ramp-height"), "{c:?}");
    // The height and the cone ratio per texel, one level.
    assert_eq!((c.format.as_str(), c.mips), ("R16G16_UNORM", 1), "{c:?}");
    let mut users = c.used_as.clone();
    users.sort();
    assert_eq!(users, ["a:height bounds", "b:height bounds"]);
    // maxmip keeps its hierarchy in the same binding.
    assert!(info
        .textures
        .iter()
        .any(|t| t.source.starts_with("max-height mips of") && t.used_as == ["c:height bounds"]));
    let l = &info.load_seconds;
    assert_eq!(l.cone_maps_built + l.cone_maps_cached, 1, "{l:?}");
    gpu.finish();
}

#[test]
fn scene_info_reports_the_cone_map_built_then_read_from_the_cache() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cone-cache-scene-info");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("cone.xml");
    std::fs::write(
        &file,
        "<scene><material name='m' technique='cone' textures='noise' texture_size='64'/>\
         <model shape='plane' material='m'/></scene>",
    )
    .unwrap();
    let cache = dir.join("cache");
    let run = || {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_tmtechs"))
            .args(["scene-info", "--validate", file.to_str().unwrap()])
            .env(tmtechs::surface::cone_cache::ENV, &cache)
            .output()
            .expect("the tmtechs binary runs");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let first = run();
    assert!(first.contains("1 built, 0 from the cache"), "{first}");
    assert_eq!(std::fs::read_dir(&cache).unwrap().count(), 1);
    let second = run();
    assert!(second.contains("0 built, 1 from the cache"), "{second}");
    // The cache is safe to delete: the next load builds the map again.
    std::fs::remove_dir_all(&cache).unwrap();
    assert!(run().contains("1 built, 0 from the cache"));
}
