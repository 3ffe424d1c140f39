//! The texture-convention check as a user meets it: `tmtechs check-textures` reads every set in
//! `assets/` as its README declares it, maps named on the command line whatever their files are
//! called, and a folder with files it cannot read (named, with why) beside a WebP map; and a scene that declares a set wrong warns once per
//! material when drawn (validation on), while the same scene declared right says nothing.

use crate::common;

use common::tmtechs;

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn check_textures_reads_every_asset_set_as_its_readme_declares() {
    // (folder, what the README declares, as the command prints it), one line per normal map.
    let expected = [
        (
            "ambientcg-bricks102",
            r#"normal_y="dx" height_kind="height""#,
        ),
        (
            "ambientcg-bricks102",
            r#"normal_y="gl" height_kind="height""#,
        ),
        (
            "ambientcg-ground054",
            r#"normal_y="dx" height_kind="height""#,
        ),
        (
            "ambientcg-ground054",
            r#"normal_y="gl" height_kind="height""#,
        ),
        ("bevy-parallax-cube", r#"normal_y="gl" height_kind="depth""#),
        ("godot-bricks", r#"normal_y="gl" height_kind="depth""#),
        ("godot-cheese", r#"normal_y="gl" height_kind="depth""#),
        ("monsterfrog", r#"normal_y="gl" height_kind="normal-alpha""#),
        (
            "ogre-rockwall",
            r#"normal_y="gl" height_kind="normal-alpha""#,
        ),
    ];
    let mut folders: Vec<String> = expected
        .iter()
        .map(|(f, _)| format!("assets/{f}"))
        .collect();
    folders.dedup();
    let mut args = vec!["check-textures"];
    args.extend(folders.iter().map(String::as_str));
    let o = tmtechs(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let lines: Vec<&str> = out.lines().filter(|l| !l.starts_with("skipped ")).collect();
    assert_eq!(lines.len(), expected.len(), "{out}");
    // Every other file of the folders is named with the reason it was not checked.
    assert!(
        out.contains("skipped assets/godot-bricks/texture_bricks_ao.jpg: its name says neither"),
        "{out}"
    );
    for (line, (folder, verdict)) in lines.iter().zip(expected) {
        assert!(
            line.starts_with(&format!("assets/{folder}/")) && line.ends_with(verdict),
            "{line}"
        );
    }
}

#[test]
fn check_textures_fails_a_wrong_declaration_and_names_it() {
    let o = tmtechs(&["check-textures", "assets/godot-bricks", "--normal-y", "dx"]);
    assert!(!o.status.success());
    let out = text(&o.stdout);
    assert!(
        out.contains("warning: assets/godot-bricks/texture_bricks_normal.jpg: normal map looks GL"),
        "{out}"
    );
    assert!(text(&o.stderr).starts_with("tmtechs: 1 of 1 pairs disagree"));
    let o = tmtechs(&[
        "check-textures",
        "assets/godot-bricks",
        "--height-kind",
        "height",
    ]);
    assert!(!o.status.success());
    assert!(
        text(&o.stdout).contains("height map looks like a depth map"),
        "{}",
        text(&o.stdout)
    );
    let o = tmtechs(&["check-textures", "README.md"]);
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("no normal map"),
        "{}",
        text(&o.stderr)
    );
}

/// A folder of its own for a test, empty.
fn folder(test: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("check-{test}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const BRICKS_VERDICT: &str = r#"normal_y="gl" height_kind="depth""#;
const ROCK_VERDICT: &str = r#"normal_y="gl" height_kind="normal-alpha""#;

#[test]
fn check_textures_checks_maps_named_on_the_command_line_whatever_they_are_called() {
    let dir = folder("named");
    let godot = std::path::Path::new("assets/godot-bricks");
    let (normal, grey) = (dir.join("normal_map.jpg"), dir.join("surface.jpg"));
    std::fs::copy(godot.join("texture_bricks_normal.jpg"), &normal).unwrap();
    std::fs::copy(godot.join("texture_bricks_depth.jpg"), &grey).unwrap();
    let rock = image::open("assets/ogre-rockwall/rockwall_NH.tga").unwrap();
    let packed = dir.join("rock.png");
    rock.save(&packed).unwrap();
    let o = tmtechs(&[
        "check-textures",
        "--normal",
        normal.to_str().unwrap(),
        "--height",
        grey.to_str().unwrap(),
        "--packed",
        packed.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 2, "{out}");
    assert!(lines[0].starts_with(normal.to_str().unwrap()), "{out}");
    assert!(lines[0].ends_with(BRICKS_VERDICT), "{out}");
    assert!(lines[1].starts_with(packed.to_str().unwrap()), "{out}");
    assert!(lines[1].ends_with(ROCK_VERDICT), "{out}");
    // By name alone these are not a pair: the command says so, naming each file and why.
    let o = tmtechs(&["check-textures", dir.to_str().unwrap()]);
    assert!(!o.status.success());
    let e = text(&o.stderr);
    assert!(e.contains("no normal map with a grey map beside it"), "{e}");
    assert!(e.contains("surface.jpg: its name says neither"), "{e}");
    assert!(
        e.contains("normal_map.jpg: a normal map with no grey map"),
        "{e}"
    );
    // Named as texture libraries name them, a height map called elevation and a packed map
    // called normheight are found in a folder.
    std::fs::rename(&grey, dir.join("elevation_surface.jpg")).unwrap();
    std::fs::rename(&packed, dir.join("rock_normheight.png")).unwrap();
    let o = tmtechs(&["check-textures", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let verdicts: Vec<&str> = out.lines().filter(|l| !l.starts_with("skipped")).collect();
    assert_eq!(verdicts.len(), 2, "{out}");
    assert!(verdicts[0].contains("elevation_surface.jpg") && verdicts[0].ends_with(BRICKS_VERDICT));
    assert!(verdicts[1].contains("rock_normheight.png") && verdicts[1].ends_with(ROCK_VERDICT));
}

#[test]
fn check_textures_reads_webp_and_names_the_files_it_skips() {
    let dir = folder("skips");
    let godot = std::path::Path::new("assets/godot-bricks");
    let normal = image::open(godot.join("texture_bricks_normal.jpg")).unwrap();
    normal.save(dir.join("bricks_normal.webp")).unwrap();
    std::fs::copy(
        godot.join("texture_bricks_depth.jpg"),
        dir.join("bricks_depth.jpg"),
    )
    .unwrap();
    // A DDS file (a header's magic and nothing more) and a text file.
    std::fs::write(dir.join("bricks_height.dds"), b"DDS \x7c\0\0\0").unwrap();
    std::fs::write(dir.join("notes.txt"), "from a texture library").unwrap();
    let o = tmtechs(&["check-textures", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 3, "{out}");
    assert!(lines[0].contains("bricks_normal.webp with "), "{out}");
    assert!(lines[0].ends_with(BRICKS_VERDICT), "{out}");
    let dds = dir.join("bricks_height.dds");
    let txt = dir.join("notes.txt");
    assert!(
        lines[1].starts_with(&format!(
            "skipped {}: a block-compressed .dds file",
            dds.display()
        )),
        "{out}"
    );
    assert!(
        lines[2].starts_with(&format!("skipped {}: not an image file", txt.display())),
        "{out}"
    );
}

/// Renders a POM plane of Godot's bricks declared `normal_y`, `height_kind`; returns stderr.
fn render_bricks(name: &str, normal_y: &str, height_kind: &str) -> String {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    let assets = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/godot-bricks");
    let scene = dir.join(format!("convention-{name}.xml"));
    std::fs::write(
        &scene,
        format!(
            r#"<scene>
  <material name="bricks" technique="pom" height_scale="0.05"
            colour="{0}/texture_bricks.jpg" normal="{0}/texture_bricks_normal.jpg"
            normal_y="{normal_y}" height="{0}/texture_bricks_depth.jpg" height_kind="{height_kind}"/>
  <material name="again" technique="relief" height_scale="0.05"
            normal="{0}/texture_bricks_normal.jpg" normal_y="{normal_y}"
            height="{0}/texture_bricks_depth.jpg" height_kind="{height_kind}"/>
  <model shape="plane" material="bricks"/>
  <model shape="cube" material="again" position="0,0.5,0" scale="0.2,0.2,0.2"/>
</scene>"#,
            assets.display()
        ),
    )
    .unwrap();
    let out = dir.join(format!("convention-{name}.png"));
    let o = tmtechs(&[
        "render",
        "--validate",
        "--scene",
        scene.to_str().unwrap(),
        "--size",
        "32x24",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    text(&o.stderr)
}

#[test]
fn a_scene_declaring_a_set_wrong_warns_once_per_material() {
    assert_eq!(render_bricks("right", "gl", "depth"), "");
    let stderr = render_bricks("wrong", "dx", "height");
    let warnings: Vec<&str> = stderr
        .lines()
        .filter(|l| l.starts_with("warning:"))
        .collect();
    assert_eq!(warnings.len(), 2, "{stderr}");
    for (w, name) in warnings.iter().zip(["bricks", "again"]) {
        assert!(
            w.starts_with(&format!(
                "warning: material {name}: normal map looks GL (y correlation -0.4"
            )) && w.contains("but is declared dx; height map looks like a depth map"),
            "{w}"
        );
    }
    let stderr = render_bricks("green", "dx", "depth");
    assert!(
        stderr.contains("warning: material bricks: normal map looks GL (y correlation"),
        "{stderr}"
    );
}
