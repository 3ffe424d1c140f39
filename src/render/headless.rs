//! The offscreen driver: a renderer drawing into an image of its own, for `tmtechs render`, the
//! benchmark and the tests. It submits each frame and waits for it, so results can be read back.

use super::targets::{DEPTH_FORMAT, HDR_FORMAT};
use super::{PassTimings, RenderError, RenderTarget, Renderer, RendererDesc};
use crate::model::Scene;
use crate::vk::barrier::state;
use crate::vk::{Commands, Device, Image, ImageDesc};
use ash::vk;
use std::sync::Arc;

/// The output image's format: the post pass writes linear colour, the hardware encodes sRGB.
pub const OUTPUT_FORMAT: vk::Format = vk::Format::R8G8B8A8_SRGB;

pub use super::targets::Measured;

/// Owns a renderer, its output image and the command buffer that drives both.
pub struct Headless {
    // Drop order: the renderer and image before the commands that waited for them.
    pub renderer: Renderer,
    output: Image,
    commands: Commands,
    pub device: Arc<Device>,
    frames: u64,
}

impl Headless {
    pub fn new(
        device: &Arc<Device>,
        scene: &Scene,
        width: u32,
        height: u32,
        measure: bool,
    ) -> Result<Self, RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::Scene(format!(
                "output size {width}x{height}: both sides must be at least 1"
            )));
        }
        let mut commands = Commands::new(device)?;
        let extent = vk::Extent2D { width, height };
        let renderer = Renderer::new(
            device,
            &mut commands,
            scene,
            &RendererDesc {
                extent,
                output_format: OUTPUT_FORMAT,
                measure,
                frames_in_flight: 1,
            },
        )?;
        let output = Image::new(
            device,
            &ImageDesc::colour_target(width, height, OUTPUT_FORMAT, "output"),
        )?;
        Ok(Headless {
            renderer,
            output,
            commands,
            device: device.clone(),
            frames: 0,
        })
    }

    /// Draws one frame of `scene`, waits for it and returns its GPU pass times (if the device has
    /// timestamps).
    pub fn render(&mut self, scene: &Scene) -> Result<Option<PassTimings>, RenderError> {
        let target = RenderTarget {
            image: self.output.raw,
            view: self.output.view,
            extent: self.output.extent(),
            area: vk::Rect2D::default().extent(self.output.extent()),
            before: if self.frames == 0 {
                state::UNDEFINED
            } else {
                state::TRANSFER_SRC
            },
            after: state::TRANSFER_SRC,
        };
        let cmd = self.commands.begin()?;
        self.renderer.record(cmd, 0, scene, &target);
        self.commands.submit(&[], &[])?;
        self.commands.wait()?;
        self.frames += 1;
        Ok(self.renderer.timings(0)?)
    }

    /// Switches to `scene` (see `Renderer::update_scene`); every frame was waited for, so the GPU
    /// is idle.
    pub fn update_scene(&mut self, scene: &Scene) -> Result<(), RenderError> {
        self.renderer.update_scene(&mut self.commands, scene)
    }

    /// The tone-mapped output, RGBA8 sRGB, rows top to bottom. Needs one `render` first.
    pub fn read_output(&mut self) -> Result<Vec<u8>, RenderError> {
        self.assert_rendered();
        Ok(self
            .output
            .read_back(&mut self.commands, state::TRANSFER_SRC, 4)?)
    }

    /// The HDR scene colour as RGBA f32 (converted from half floats).
    pub fn read_hdr(&mut self) -> Result<Vec<f32>, RenderError> {
        self.assert_rendered();
        debug_assert_eq!(HDR_FORMAT, vk::Format::R16G16B16A16_SFLOAT);
        let bytes =
            self.renderer
                .targets
                .hdr
                .read_back(&mut self.commands, state::SHADER_READ, 8)?;
        Ok(bytes
            .chunks_exact(2)
            .map(|b| half::f16::from_le_bytes([b[0], b[1]]).to_f32())
            .collect())
    }

    /// The scene pass's depth buffer (D32 floats, 1 = the far plane or no surface), rows top to
    /// bottom.
    pub fn read_depth(&mut self) -> Result<Vec<f32>, RenderError> {
        self.assert_rendered();
        debug_assert_eq!(DEPTH_FORMAT, vk::Format::D32_SFLOAT);
        let bytes = self.renderer.targets.depth.read_back(
            &mut self.commands,
            state::DEPTH_ATTACHMENT,
            4,
        )?;
        Ok(bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect())
    }

    /// The measured texture coordinates per pixel (NaN where no surface), if measuring.
    pub fn read_uv(&mut self) -> Result<Option<Vec<[f32; 2]>>, RenderError> {
        Ok(self
            .read_measure()?
            .map(|m| m.into_iter().map(|p| p.uv).collect()))
    }

    /// What the measurement attachment holds per pixel, if measuring.
    pub fn read_measure(&mut self) -> Result<Option<Vec<Measured>>, RenderError> {
        self.assert_rendered();
        Ok(self.renderer.targets.read_measure(&mut self.commands)?)
    }

    pub fn extent(&self) -> vk::Extent2D {
        self.output.extent()
    }

    fn assert_rendered(&self) {
        assert!(self.frames > 0, "read back before the first frame");
    }
}
