//! What block compression adds to a benchmark row (docs/textures.md): a scene whose materials draw
//! with `texture_compression="bc"` is also drawn uncompressed, setting by setting and view by view,
//! and each compressed picture is compared with its uncompressed twin (FLIP); on the plane, the
//! row's uv is also measured against the uncompressed surface's exact uv (`run`).

use crate::bench::metrics::flip::{flip_map, mean_where};
use crate::model::camera::Camera;
use crate::model::material_params::TextureCompression;
use crate::model::Scene;
use crate::render::headless::Headless;
use crate::render::RenderError;
use crate::vk::Device;
use std::sync::Arc;

/// Whether some material of `scene` draws block-compressed.
pub fn is_compressed(scene: &Scene) -> bool {
    scene
        .materials
        .iter()
        .any(|m| m.params.texture_compression == TextureCompression::Bc)
}

/// `scene` with every material drawn uncompressed.
pub fn uncompressed(scene: &Scene) -> Scene {
    let mut plain = scene.clone();
    for m in &mut plain.materials {
        m.params.texture_compression = TextureCompression::None;
    }
    plain
}

/// The uncompressed twin of one setting's scene: its pictures, view by view.
pub struct Twin {
    headless: Headless,
    scene: Scene,
}

impl Twin {
    /// The twin of `scene` at `width` x `height`; `None` when nothing in it is compressed.
    pub fn of(
        device: &Arc<Device>,
        scene: &Scene,
        width: u32,
        height: u32,
    ) -> Result<Option<Twin>, RenderError> {
        if !is_compressed(scene) {
            return Ok(None);
        }
        let scene = uncompressed(scene);
        let headless = Headless::new(device, &scene, width, height, false)?;
        Ok(Some(Twin { headless, scene }))
    }

    /// The GPU memory of the twin's textures: per material, and of the distinct ones.
    pub fn texture_bytes(&self) -> (Vec<u64>, u64) {
        let content = self.headless.renderer.content();
        (content.material_texture_bytes(), content.texture_bytes())
    }

    /// The uncompressed picture from `camera`.
    pub fn picture(&mut self, camera: Camera) -> Result<Vec<u8>, RenderError> {
        self.scene.camera = camera;
        self.headless.render(&self.scene)?;
        self.headless.read_output()
    }
}

/// The FLIP map of a compressed picture against its uncompressed twin, and its mean.
pub fn flip_against(twin: &[u8], picture: &[u8], width: u32, height: u32) -> (Vec<f32>, f64) {
    let map = flip_map(twin, picture, width, height);
    let mean = mean_where(&map, |_| true);
    (map, mean)
}

/// What a scene run's compressed pictures are compared with, per setting and view: the FLIP map
/// against the uncompressed picture, and the textures' GPU memory per material drawn and
/// uncompressed.
pub struct TwinMaps<'a> {
    pub flip: &'a [f32],
    pub bytes: &'a [u64],
    pub uncompressed_bytes: &'a [u64],
}
