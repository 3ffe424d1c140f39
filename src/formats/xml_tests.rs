//! Tests of the scene format: a good scene read completely, the corpus of bad files in
//! `tests/scenes/bad/` (each states the line and words its error must contain), and the
//! documentation naming every field the tables accept.

use super::*;
use crate::model::material::{HeightKind, NormalY, TextureFiles};
use crate::model::shape::{Shape, ShapeDesc};
use crate::model::{Geometry, Model};
use crate::test_dir::TempDir;

/// Two quads with two MTL materials, one with an alpha mask and a normal map, and one quad with
/// no material.
fn obj_folder(test: &str) -> TempDir {
    let dir = TempDir::new("xml", test);
    let png = |name: &str| {
        image::RgbaImage::from_pixel(2, 2, image::Rgba([128, 128, 255, 200]))
            .save(dir.0.join(name))
            .unwrap();
    };
    png("leaf.png");
    png("leaf_n.png");
    png("stone.png");
    dir.file(
        "m.mtl",
        "newmtl Leaf\nKd 0.5 1 0.5\nNs 10\nmap_Kd leaf.png\nmap_d leaf.png\nnorm leaf_n.png\n\
         newmtl Stone\nmap_Kd stone.png\nmap_Bump missing.png\n",
    );
    dir.file(
        "m.obj",
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 0 -1\nv 0 0 -1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
         f 1/1 2/2 3/3 4/4\nusemtl Leaf\nf 1/1 2/2 3/3 4/4\nusemtl Stone\nf 1/1 2/2 3/3 4/4\n",
    );
    dir
}

fn crate_path(relative: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(relative)
}

fn parse(text: &str) -> Result<Scene, SceneError> {
    parse_scene(text, "test.xml", Path::new("/nowhere"))
}

#[test]
fn a_good_scene_reads_completely() {
    let text = r#"<?xml version="1.0"?>
        <scene description="everything once">
          <!-- Models may come before the materials they name. -->
          <model shape="torus" material="tiles" position="1,0,0" rotation="0,90,0"
                 scale="2,2,2" tiling="3" subdivisions="32"/>
          <settings wireframe="true" ambient="off" exposure="1.5" tone_map="aces"
                    background="0.1,0.2,0.3"/>
          <camera eye="0,1,2" target="0,0,0" up="0,1,0" fov_y="45" near="0.1" far="50"/>
          <light kind="point" position="0,2,0"/>
          <light kind="spot" direction="0,-1,0" inner="10" outer="20" colour="1,0.5,0.5"/>
          <light/>
          <material name="bricks" technique="relief" textures="bricks" texture_size="128"
                    height_scale="0.08" self_shadow="true" binary_steps="7" normal_y="gl"
                    base_color="0.5,0.5,0.5" use_color_map="false"/>
          <material name="tiles" technique="tessellation" textures="tiles" tess_factor="8"/>
          <model shape="plane" material="bricks"/>
        </scene>"#;
    let scene = parse(text).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.source, "test.xml");
    assert!(scene.settings.wireframe && !scene.settings.ambient && scene.settings.aces);
    assert_eq!(scene.settings.background, [0.1, 0.2, 0.3]);
    assert_eq!(scene.camera.fov_y_deg, 45.0);
    assert_eq!(scene.camera.far, 50.0);
    assert_eq!(scene.lights.len(), 3);
    // The kind picks the defaults: a point light attenuates, a directional one does not.
    assert_eq!(scene.lights[0], Light::point(Vec3::new(0.0, 2.0, 0.0)));
    assert_eq!(scene.lights[1].kind, LightKind::Spot);
    assert_eq!(scene.lights[1].linear, Light::point(Vec3::ZERO).linear);
    assert_eq!(scene.lights[1].colour, Vec3::new(1.0, 0.5, 0.5));
    assert_eq!(scene.lights[2], Light::directional(Vec3::NEG_Y));
    let bricks = &scene.materials[0];
    assert_eq!(bricks.technique, Technique::Relief);
    assert_eq!(
        bricks.textures,
        TextureSource::Generated {
            name: "bricks".into(),
            size: 128
        }
    );
    assert_eq!(bricks.params.height_scale, 0.08);
    assert_eq!(bricks.params.binary_steps, 7);
    assert!(bricks.params.self_shadow && !bricks.params.use_colour_map);
    assert_eq!(bricks.normal_y, NormalY::Gl);
    assert_eq!(bricks.base_colour, [0.5; 3]);
    assert_eq!(scene.models.len(), 2);
    let torus = &scene.models[0];
    assert_eq!(
        (torus.shape().unwrap().shape, torus.material),
        (Shape::Torus, 1)
    );
    assert_eq!(
        (
            torus.shape().unwrap().tiling,
            torus.shape().unwrap().subdivisions
        ),
        (3.0, 32)
    );
    assert_eq!(torus.rotation_deg, Vec3::new(0.0, 90.0, 0.0));
    assert_eq!(torus.scale, Vec3::splat(2.0));
    assert_eq!(scene.models[1].material, 0);
}

#[test]
fn defaults_fill_a_minimal_scene() {
    let scene = parse("<scene><material name='m'/><model/></scene>").unwrap();
    assert_eq!(scene.settings, Settings::default());
    assert_eq!(scene.camera, Camera::default());
    assert!(scene.lights.is_empty());
    let m = &scene.materials[0];
    assert_eq!(*m, Material::generated("m", Technique::Normal, "bricks"));
    assert_eq!(scene.models[0], Model::new(ShapeDesc::default()));
}

#[test]
fn file_maps_are_relative_to_the_scene_file() {
    let path = crate_path("tests/scenes/good/files.xml");
    let scene = load_scene(&path).unwrap_or_else(|e| panic!("{e}"));
    let dir = path.parent().unwrap();
    let expected = TextureFiles {
        colour: Some(dir.join("grey-colour.png")),
        normal: Some(dir.join("flat-normal.png")),
        height: Some(dir.join("ramp-height.png")),
        height_kind: HeightKind::Depth,
        ..TextureFiles::default()
    };
    assert_eq!(scene.materials[0].textures, TextureSource::Files(expected));
    assert_eq!(scene.materials[0].normal_y, NormalY::Gl);
    // And the set loads, the depth map inverted into heights.
    let set = crate::formats::texture_set::load(&scene.materials[0].textures, 4096).unwrap();
    let first_row: Vec<u16> = set.height.heights_u16().unwrap()[..4].to_vec();
    assert_eq!(first_row, [65535, 65535 - 85 * 257, 65535 - 170 * 257, 0]);
}

#[test]
fn missing_scene_file_names_it() {
    let e = load_scene(Path::new("/no/such/scene.xml")).unwrap_err();
    assert!(e.to_string().contains("/no/such/scene.xml"), "{e}");
}

/// `<!-- expect: line N; needle; needle -->` at the top of a bad file.
fn expectation(text: &str) -> (u32, Vec<String>) {
    let start = text.find("expect:").expect("an `expect:` comment") + "expect:".len();
    let end = start + text[start..].find("-->").expect("the comment's end");
    let mut parts = text[start..end].split(';').map(str::trim);
    let line = parts
        .next()
        .and_then(|l| l.strip_prefix("line "))
        .and_then(|n| n.parse().ok())
        .expect("`line N` first");
    (line, parts.map(str::to_string).collect())
}

#[test]
fn every_bad_file_fails_at_its_line_naming_the_field() {
    let dir = crate_path("tests/scenes/bad");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "xml") {
            continue;
        }
        count += 1;
        let (line, needles) = expectation(&std::fs::read_to_string(&path).unwrap());
        let message = match load_scene(&path) {
            Ok(_) => panic!("{} loaded", path.display()),
            Err(e) => e.to_string(),
        };
        let file = path.display().to_string();
        assert!(message.starts_with(&format!("{file}:{line}:")), "{message}");
        for needle in &needles {
            assert!(
                message.contains(needle.as_str()),
                "`{message}` lacks `{needle}`"
            );
        }
        assert_eq!(message.lines().count(), 1, "{message}");
    }
    assert!(count >= 7, "only {count} bad files in {}", dir.display());
}

#[test]
fn the_documentation_names_every_field() {
    let doc = std::fs::read_to_string(crate_path("docs/scene-format.md")).unwrap();
    let tables: [(&str, Vec<&str>); 5] = [
        (
            "settings",
            fields::SETTINGS.iter().map(|f| f.name).collect(),
        ),
        ("camera", fields::CAMERA.iter().map(|f| f.name).collect()),
        ("light", fields::LIGHT.iter().map(|f| f.name).collect()),
        (
            "material",
            fields::MATERIAL.iter().map(|f| f.name).collect(),
        ),
        ("model", fields::MODEL.iter().map(|f| f.name).collect()),
    ];
    for (element, names) in tables {
        // Each element's section runs from its heading to the next one.
        let heading = format!("### `<{element}>`");
        let start = doc.find(&heading).unwrap_or_else(|| panic!("no {heading}"));
        let section = &doc[start..];
        let section = &section[..section[4..].find("### ").map_or(section.len(), |e| e + 4)];
        for name in names {
            assert!(
                section.contains(&format!("`{name}`")),
                "docs/scene-format.md: <{element}> does not document `{name}`"
            );
        }
    }
}

#[test]
fn set_and_attributes_share_names() {
    // The same assignment through --set and through an attribute gives the same scene.
    let from_xml = parse(
        "<scene><material name='m' technique='pom' max_layers='40' shininess='8'/><model/></scene>",
    )
    .unwrap();
    let mut from_set = parse("<scene><material name='m'/><model/></scene>").unwrap();
    for a in [
        "material.technique=pom",
        "material.max_layers=40",
        "material.shininess=8",
    ] {
        crate::formats::overrides::apply(&mut from_set, a).unwrap();
    }
    assert_eq!(from_xml.materials, from_set.materials);
}

#[test]
fn obj_models_bring_their_mtl_materials() {
    let dir = obj_folder("obj-materials");
    let scene = dir.file(
        "s.xml",
        r#"<scene>
             <model obj="m.obj" position="1,0,0"/>
             <material name="m.obj/*" shininess="50"/>
             <material name="m.obj/Stone" technique="pom" height="stone.png" height_kind="depth"/>
           </scene>"#,
    );
    let scene = load_scene(&scene).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = scene.materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["m.obj/Leaf", "m.obj/Stone", "m.obj/default"]);
    let (leaf, stone, neutral) = (
        &scene.materials[0],
        &scene.materials[1],
        &scene.materials[2],
    );
    // The MTL's values, then the refinements in file order.
    assert_eq!(leaf.technique, Technique::Normal);
    assert_eq!(leaf.normal_y, NormalY::Gl);
    assert_eq!(leaf.base_colour, [0.5, 1.0, 0.5]);
    assert!(leaf.params.alpha_test && leaf.params.double_sided);
    assert_eq!(leaf.params.shininess, 50.0);
    let TextureSource::Files(files) = &leaf.textures else {
        panic!("file maps")
    };
    // map_d names the colour map: its own alpha.
    assert_eq!(files.alpha, None);
    assert_eq!(files.colour, Some(dir.0.join("leaf.png")));
    assert_eq!(stone.technique, Technique::Pom);
    let TextureSource::Files(files) = &stone.textures else {
        panic!("file maps")
    };
    assert_eq!(files.height, Some(dir.0.join("stone.png")));
    assert_eq!(files.height_kind, HeightKind::Depth);
    assert_eq!(files.normal, None, "the missing normal map is left out");
    assert_eq!(neutral.technique, Technique::Texture);
    // The missing texture is a warning naming it.
    assert!(
        scene.warnings.iter().any(|w| w.contains("missing.png")),
        "{:?}",
        scene.warnings
    );
    let model = &scene.models[0];
    let Geometry::Obj(obj) = &model.geometry else {
        panic!("an OBJ model")
    };
    assert_eq!(obj.materials, [0, 1]);
    assert_eq!(
        model.material, 2,
        "faces without a material: the neutral one"
    );
    assert_eq!(model.position, Vec3::X);
    let mut used: Vec<usize> = scene.used_materials().into_iter().collect();
    used.sort();
    assert_eq!(used, [0, 1, 2]);
}

#[test]
fn two_models_of_one_obj_file_share_it() {
    let dir = obj_folder("obj-shared");
    let scene = dir.file(
        "s.xml",
        r#"<scene>
             <material name="own"/>
             <model obj="m.obj" material="own"/>
             <model obj="./m.obj" position="2,0,0"/>
           </scene>"#,
    );
    let scene = load_scene(&scene).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.materials.len(), 4);
    assert_eq!(scene.obj_files().len(), 1);
    assert_eq!(scene.models[0].material, 0);
    assert_eq!(scene.models[1].material, 3);
}

#[test]
fn obj_model_errors_name_the_place() {
    let dir = obj_folder("obj-errors");
    dir.file("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    dir.file("empty.obj", "v 0 0 0\n");
    let cases = [
        (r#"<model obj="m.obj" shape="cube"/>"#, "not both"),
        (r#"<model obj="m.obj" tiling="2"/>"#, "not both"),
        (r#"<model obj="nope.obj"/>"#, "no such file"),
        (
            r#"<model obj="bad.obj"/>"#,
            "bad.obj:3: vertex index 7 is out of range",
        ),
        (r#"<model obj="empty.obj"/>"#, "no faces"),
        (
            r#"<model obj="m.obj"/><material name="m.obj/Stnoe"/>"#,
            "did you mean `Stone`",
        ),
        (
            r#"<model obj="m.obj"/><material name="n.obj/Stone"/>"#,
            "unknown model file `n.obj`; did you mean `m.obj`",
        ),
        (
            r#"<model obj="m.obj"/><material name="m.obj/Stone" normal="stone.png"/>"#,
            "normal_y",
        ),
        (
            r#"<model obj="m.obj" gltf="m.gltf"/>"#,
            "obj=\"...\" or gltf=\"...\", not both",
        ),
        (
            r#"<model gltf="nope.gltf"/>"#,
            "gltf=\"nope.gltf\": no such file",
        ),
        (
            r#"<model obj="m.obj"/><material name="x.glb/Stone"/>"#,
            "unknown model file `x.glb`",
        ),
    ];
    for (body, needle) in cases {
        let path = dir.file("s.xml", format!("<scene>\n  {body}\n</scene>"));
        let message = load_scene(&path).map(|_| ()).unwrap_err().to_string();
        let at = format!("{}:2:", path.display());
        assert!(message.starts_with(&at), "{body}: {message}");
        assert!(
            message.contains(needle),
            "{body}: `{message}` lacks `{needle}`"
        );
        assert_eq!(message.lines().count(), 1, "{message}");
    }
}

#[test]
fn stress_elements_make_grids_and_dense_meshes() {
    let scene = parse(
        r#"<scene>
             <material name="a"/><material name="b"/>
             <stress kind="grid" count="20,10" materials="a,b" subdivisions="8" position="0,1,0"/>
             <stress kind="mesh" triangles="20000" material="b" scale="5,1,5"/>
           </scene>"#,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.models.len(), 201);
    assert!(scene.models[..200].iter().all(|m| m.position.y == 1.0));
    assert_eq!((scene.models[0].material, scene.models[1].material), (0, 1));
    assert_eq!(scene.models[0].shape().unwrap().subdivisions, 8);
    let dense = &scene.models[200];
    assert_eq!(dense.shape().unwrap().shape, Shape::Grid);
    assert!(crate::geometry::shapes::build(dense.shape().unwrap()).triangle_count() >= 20000);
    assert_eq!((dense.material, dense.scale), (1, Vec3::new(5.0, 1.0, 5.0)));
    for (body, needle) in [
        (r#"<stress kind="grid" count="0,3"/>"#, "COLUMNS,ROWS"),
        (r#"<stress kind="blob"/>"#, "kind=\"grid\" or \"mesh\""),
        (r#"<stress kind="mesh" triangles="-1"/>"#, "triangles"),
        (
            r#"<stress kind="mesh" count="2,2"/>"#,
            "unknown attribute `count`",
        ),
        (r#"<stress kind="grid" materials="a,zz"/>"#, "zz"),
    ] {
        let text = format!("<scene><material name='a'/>\n{body}</scene>");
        let message = parse(&text).map(|_| ()).unwrap_err().to_string();
        assert!(message.starts_with("test.xml:2:"), "{message}");
        assert!(message.contains(needle), "`{message}` lacks `{needle}`");
    }
}

#[test]
fn a_path_reads_its_keys_and_frames() {
    let scene = parse(
        r#"<scene>
             <camera eye="0,1,2" target="0,0.5,0"/>
             <path name="low" frames="24">
               <key eye="0,0.2,3"/>
               <key eye="1,0.2,3" target="1,0,0"/>
             </path>
             <path name="default-frames"><key eye="0,1,1"/></path>
             <material name="m"/>
             <model shape="plane"/>
           </scene>"#,
    )
    .unwrap();
    let (low, other) = (&scene.paths[0], &scene.paths[1]);
    assert_eq!((low.name.as_str(), low.frames), ("low", 24));
    // A key's target defaults to the camera's.
    assert_eq!(low.keys[0].target, Vec3::new(0.0, 0.5, 0.0));
    assert_eq!(low.keys[1].target, Vec3::X);
    assert_eq!(other.frames, crate::model::camera_path::DEFAULT_FRAMES);
    let twice = parse(
        r#"<scene><path name="a"><key eye="0,1,1"/></path><path name="a"><key eye="0,1,1"/></path></scene>"#,
    )
    .unwrap_err();
    assert!(twice.to_string().contains("used twice"), "{twice}");
}

#[test]
fn views_start_from_the_camera_whatever_the_order() {
    let scene = parse(
        r#"<scene>
             <view name="low" eye="0,0.2,3"/>
             <camera eye="0,1,2" target="0,0,0" fov_y="45"/>
             <view name="wide" eye="1,1,1" target="0,0.5,0" fov_y="90"/>
             <material name="m"/>
             <model shape="plane"/>
           </scene>"#,
    )
    .unwrap();
    let names: Vec<&str> = scene.views.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["low", "wide"]);
    let (low, wide) = (&scene.views[0].camera, &scene.views[1].camera);
    assert_eq!(
        (low.eye, low.target, low.fov_y_deg),
        (Vec3::new(0.0, 0.2, 3.0), Vec3::ZERO, 45.0)
    );
    assert_eq!((wide.target.y, wide.fov_y_deg), (0.5, 90.0));
    // The drawn camera is the <camera>'s.
    assert_eq!(scene.camera.eye, Vec3::new(0.0, 1.0, 2.0));
    let reserved = parse(r#"<scene><view name="camera" eye="0,1,1"/></scene>"#).unwrap_err();
    assert!(reserved.to_string().contains("used twice"), "{reserved}");
}
