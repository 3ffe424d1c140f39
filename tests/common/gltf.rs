//! glTF files written by the tests: a unit quad's accessors and a file of one node drawing it.

use serde_json::json;

/// A unit quad in the XY plane facing +Z, uv (0,0) at its top-left corner, with `indices` of
/// the given byte width, appended to `bin`; returns the accessor JSON for positions, uvs, indices.
pub fn quad(
    bin: &mut Vec<u8>,
    views: &mut Vec<serde_json::Value>,
    width: u32,
) -> [serde_json::Value; 3] {
    let mut view = |bin: &mut Vec<u8>, bytes: Vec<u8>| {
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": bytes.len()}));
        bin.extend(bytes);
        views.len() - 1
    };
    let corners: [[f32; 5]; 4] = [
        [-0.5, 0.5, 0.0, 0.0, 0.0],
        [0.5, 0.5, 0.0, 1.0, 0.0],
        [0.5, -0.5, 0.0, 1.0, 1.0],
        [-0.5, -0.5, 0.0, 0.0, 1.0],
    ];
    let f32s = |range: std::ops::Range<usize>| -> Vec<u8> {
        corners
            .iter()
            .flat_map(|c| c[range.clone()].iter().flat_map(|x| x.to_le_bytes()))
            .collect()
    };
    let p = view(bin, f32s(0..3));
    let t = view(bin, f32s(3..5));
    let order = [0u32, 3, 2, 0, 2, 1];
    let (bytes, component): (Vec<u8>, u32) = match width {
        1 => (order.iter().map(|&i| i as u8).collect(), 5121),
        2 => (
            order
                .iter()
                .flat_map(|&i| (i as u16).to_le_bytes())
                .collect(),
            5123,
        ),
        _ => (order.iter().flat_map(|i| i.to_le_bytes()).collect(), 5125),
    };
    let i = view(bin, bytes);
    [
        json!({"bufferView": p, "componentType": 5126, "count": 4, "type": "VEC3",
               "min": [-0.5, -0.5, 0.0], "max": [0.5, 0.5, 0.0]}),
        json!({"bufferView": t, "componentType": 5126, "count": 4, "type": "VEC2"}),
        json!({"bufferView": i, "componentType": component, "count": 6, "type": "SCALAR"}),
    ]
}

/// A glTF file of one node drawing the quad (`quad`'s accessors) with `material`, whose colour
/// texture is `image`.
pub fn one_quad(
    material: serde_json::Value,
    image: serde_json::Value,
    buffer: serde_json::Value,
    views: Vec<serde_json::Value>,
    accessors: [serde_json::Value; 3],
) -> serde_json::Value {
    json!({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                     "indices": 2, "material": 0}]}],
        "materials": [material],
        "textures": [{"source": 0}],
        "images": [image],
        "buffers": [buffer],
        "bufferViews": views,
        "accessors": accessors
    })
}

/// A scene that draws the glTF file `model` seen from z = 3 under ambient light only, so that a
/// pixel shows the base colour as it is; `background` as `settings.background` where given.
pub fn ambient_scene(model: &std::path::Path, background: Option<&str>) -> String {
    let settings = background.map_or(String::new(), |b| {
        format!(r#"<settings background="{b}"/>"#)
    });
    format!(
        r#"<scene>
  {settings}
  <camera eye="0,0,3" target="0,0,0" fov_y="40"/>
  <light ambient="1" diffuse="0" specular="0"/>
  <model gltf="{}"/>
</scene>"#,
        model.display()
    )
}
