//! The texture-convention check as a user meets it: `tmtechs check-textures` reads every set in
//! `assets/` as its README declares it, and a scene that declares a set wrong warns once per
//! material when drawn (validation on), while the same scene declared right says nothing.

mod common;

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
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), expected.len(), "{out}");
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
