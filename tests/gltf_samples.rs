//! The Khronos glTF sample models' own pass criteria, checked on the picture (the models are
//! third-party files outside the repository: each test skips without its model).
//!
//! AlphaBlendModeTest: five panels, at x = -3 (opaque), -1.5 (blend), 0 (MASK at 0.25), 1.5 (MASK
//! at the default 0.5) and 3 (MASK at 0.75), each 1.1 wide and from y = 0.1 to 1.97 at z = 0,
//! with a texture whose alpha falls from the bottom up. The criteria: the opaque panel is filled
//! whole; each MASK panel is filled to its cutoff's line, a lower cutoff higher, with a hard edge;
//! the blended panel fades smoothly instead of cutting.

use crate::common;

use common::{render, Frame, Gpu};
use tmtechs::formats::{shared_data, xml};

const W: u32 = 480;
const H: u32 = 270;
const EYE_Z: f32 = 6.0;
const FOV_Y_DEG: f32 = 44.0;

/// The screen column of world x and row of world y on the panels' plane (z = 0).
fn to_screen(x: f32, y: f32) -> (i64, i64) {
    let half_height = EYE_Z * (FOV_Y_DEG.to_radians() / 2.0).tan();
    let half_width = half_height * W as f32 / H as f32;
    let sx = W as f32 / 2.0 * (1.0 + x / half_width);
    let sy = H as f32 / 2.0 * (1.0 - (y - 1.0) / half_height);
    (sx.round() as i64, sy.round() as i64)
}

/// Per row of the panel at `x` (bottom first), the mean green excess (green over the larger of
/// red and blue) across the middle fifth of its width.
fn green_rows(frame: &Frame, x: f32) -> Vec<f32> {
    let (left, top) = to_screen(x - 0.11, 1.97);
    let (right, bottom) = to_screen(x + 0.11, 0.1);
    (top..=bottom)
        .rev()
        .map(|row| {
            let excess: f32 = (left..=right)
                .map(|col| {
                    let i = ((row as u32 * W + col as u32) * 4) as usize;
                    let [r, g, b] = [frame.hdr[i], frame.hdr[i + 1], frame.hdr[i + 2]];
                    (g - r.max(b)).max(0.0)
                })
                .sum();
            excess / (right - left + 1) as f32
        })
        .collect()
}

/// The share of rows whose green excess is over half the opaque panel's median.
fn filled(rows: &[f32], full: f32) -> f32 {
    rows.iter().filter(|&&g| g > 0.5 * full).count() as f32 / rows.len() as f32
}

/// The share of rows partly green: between a fifth and four fifths of the opaque panel's median.
fn partial(rows: &[f32], full: f32) -> f32 {
    let partly = |g: f32| g > 0.2 * full && g < 0.8 * full;
    rows.iter().filter(|&&g| partly(g)).count() as f32 / rows.len() as f32
}

#[test]
fn alpha_blend_mode_test_meets_its_criteria() {
    let Some(model) = shared_data::gltf_sample_for_test(
        "AlphaBlendModeTest",
        "alpha_blend_mode_test_meets_its_criteria",
    ) else {
        return;
    };
    let text = format!(
        r#"<scene>
  <settings background="0,0,0"/>
  <camera eye="0,1,{EYE_Z}" target="0,1,0" fov_y="{FOV_Y_DEG}"/>
  <light ambient="1" diffuse="0" specular="0"/>
  <model gltf="{}"/>
</scene>"#,
        model.display()
    );
    let scene = xml::parse_scene(&text, "abm.xml", std::path::Path::new("."))
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    let gpu = Gpu::open();
    let frame = render(&gpu, &scene, W, H);
    frame.save("alpha-blend-mode-test");
    let panels = [-3.0, -1.5, 0.0, 1.5, 3.0].map(|x| green_rows(&frame, x));
    let mut opaque = panels[0].clone();
    opaque.sort_by(f32::total_cmp);
    let full = opaque[opaque.len() / 2];
    assert!(full > 0.05, "the opaque panel is green: {full}");
    let fills = panels.each_ref().map(|rows| filled(rows, full));
    let partials = panels.each_ref().map(|rows| partial(rows, full));
    eprintln!("filled {fills:?}, partly {partials:?}");
    let [opaque, blend, low, default, high] = fills;
    // The opaque panel's texture is green between its black frame's bars: most of its rows.
    assert!(opaque > 0.75, "the opaque panel is filled: {fills:?}");
    assert!(low > default && default > high && high > 0.05, "{fills:?}");
    // The alpha falls linearly, so the three cut lines are evenly spaced.
    let (upper, lower) = (low - default, default - high);
    assert!(
        (upper - lower).abs() < 0.35 * upper.max(lower),
        "uneven cut lines: {fills:?}"
    );
    // A cut is sharp (its partly green rows are the stripes' edges); a blend fades over much of
    // the panel.
    let sharpest = partials[2].max(partials[3]).max(partials[4]);
    assert!(sharpest < 0.2, "a cut is not sharp: {partials:?}");
    assert!(
        partials[1] > 0.3 && partials[1] > 2.5 * sharpest,
        "the blend does not fade: {partials:?} (filled {blend})"
    );
    drop(frame);
    gpu.finish();
}
