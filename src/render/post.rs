//! The post passes: full-screen triangles after the scene pass. Tone mapping (HDR -> LDR) always
//! runs; FXAA and greyscale are recorded only when the scene turns them on. Between passes the
//! image is an sRGB 8-bit intermediate; the last pass writes the caller's target.

use super::uniforms::PostPush;
use super::RenderTarget;
use crate::shaders;
use crate::vk::barrier::{state, transition, ImageTransition};
use crate::vk::descriptors::{write_set, Binding, DescriptorPool, DescriptorSetLayout};
use crate::vk::pipeline::{GraphicsPipelineDesc, Pipeline, PipelineLayout, VertexLayout};
use crate::vk::{Device, Image, ImageDesc, VkResult};
use ash::vk;
use std::sync::Arc;

/// The format between post passes: 8 bits per channel, stored sRGB-encoded, read back as linear.
pub const INTERMEDIATE_FORMAT: vk::Format = vk::Format::R8G8B8A8_SRGB;

/// Owns one full-screen pass: its pipeline, layouts and the descriptor set of its input.
pub struct FullscreenPass {
    pipeline: Pipeline,
    layout: PipelineLayout,
    set: vk::DescriptorSet,
    _pool: DescriptorPool,
    _set_layout: DescriptorSetLayout,
    push_bytes: u32,
}

impl FullscreenPass {
    fn new(
        device: &Arc<Device>,
        name: &str,
        fragment: &[u8],
        output_format: vk::Format,
        input: vk::ImageView,
        sampler: vk::Sampler,
        push_bytes: u32,
    ) -> VkResult<Self> {
        let set_layout = DescriptorSetLayout::new(
            device,
            &[vk::DescriptorType::COMBINED_IMAGE_SAMPLER],
            vk::ShaderStageFlags::FRAGMENT,
        )?;
        let layout = PipelineLayout::new(
            device,
            &[set_layout.raw],
            push_bytes,
            vk::ShaderStageFlags::FRAGMENT,
        )?;
        let pipeline = Pipeline::graphics(
            device,
            &GraphicsPipelineDesc {
                alpha_blend: false,
                name,
                vertex: shaders::POST_VERT,
                tessellation: None,
                fragment,
                vertex_layout: VertexLayout::default(),
                wireframe: false,
                cull_mode: vk::CullModeFlags::NONE,
                colour_formats: &[output_format],
                depth_format: None,
                layout: layout.raw,
            },
        )?;
        let pool = DescriptorPool::new(
            device,
            1,
            &[(vk::DescriptorType::COMBINED_IMAGE_SAMPLER, 1)],
        )?;
        let set = pool.allocate(&set_layout)?;
        write_set(device, set, &[Binding::Texture(input, sampler)]);
        Ok(FullscreenPass {
            pipeline,
            layout,
            set,
            _pool: pool,
            _set_layout: set_layout,
            push_bytes,
        })
    }

    /// Draws into `view` (already a colour attachment) of size `extent`.
    fn record(
        &self,
        device: &ash::Device,
        cmd: vk::CommandBuffer,
        view: vk::ImageView,
        extent: vk::Extent2D,
        push: &PostPush,
    ) {
        // SAFETY: cmd is recording; the pipeline, layout and set are owned by self, which the
        // renderer keeps until the frame has finished.
        unsafe {
            super::begin_colour_pass(device, cmd, view, extent, vk::AttachmentLoadOp::DONT_CARE);
            super::set_viewport(device, cmd, vk::Rect2D::default().extent(extent));
            device.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, self.pipeline.raw);
            device.cmd_bind_descriptor_sets(
                cmd,
                vk::PipelineBindPoint::GRAPHICS,
                self.layout.raw,
                0,
                &[self.set],
                &[],
            );
            if self.push_bytes > 0 {
                device.cmd_push_constants(
                    cmd,
                    self.layout.raw,
                    vk::ShaderStageFlags::FRAGMENT,
                    0,
                    crate::vk::buffer::as_bytes(std::slice::from_ref(push)),
                );
            }
            device.cmd_draw(cmd, 3, 1, 0, 0);
            device.cmd_end_rendering(cmd);
        }
    }
}

/// Which optional post passes run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PostEffects {
    pub fxaa: bool,
    pub greyscale: bool,
}

/// Owns the chain: its passes and the intermediates between them.
pub struct PostChain {
    /// Tone map first, then the effects that are on, in order.
    passes: Vec<FullscreenPass>,
    /// `passes.len() - 1` images; pass i writes intermediate i.
    intermediates: Vec<Image>,
    pub effects: PostEffects,
}

impl PostChain {
    pub fn new(
        device: &Arc<Device>,
        output_format: vk::Format,
        extent: vk::Extent2D,
        hdr: vk::ImageView,
        sampler: vk::Sampler,
        effects: PostEffects,
    ) -> VkResult<Self> {
        let mut stages: Vec<(&str, &[u8], u32)> = vec![(
            "tone map",
            shaders::POST_FRAG,
            std::mem::size_of::<PostPush>() as u32,
        )];
        if effects.fxaa {
            stages.push(("fxaa", shaders::FXAA_FRAG, 0));
        }
        if effects.greyscale {
            stages.push(("greyscale", shaders::GREYSCALE_FRAG, 0));
        }
        let intermediates = (1..stages.len())
            .map(|i| {
                Image::new(
                    device,
                    &ImageDesc::colour_target(
                        extent.width,
                        extent.height,
                        INTERMEDIATE_FORMAT,
                        &format!("post intermediate {i}"),
                    ),
                )
            })
            .collect::<VkResult<Vec<_>>>()?;
        let mut passes = Vec::new();
        for (i, (name, fragment, push)) in stages.iter().enumerate() {
            let input = if i == 0 {
                hdr
            } else {
                intermediates[i - 1].view
            };
            let format = if i + 1 == stages.len() {
                output_format
            } else {
                INTERMEDIATE_FORMAT
            };
            passes.push(FullscreenPass::new(
                device, name, fragment, format, input, sampler, *push,
            )?);
        }
        Ok(PostChain {
            passes,
            intermediates,
            effects,
        })
    }

    /// Records every pass; the HDR image is already in SHADER_READ_ONLY layout. Leaves `target` in
    /// COLOUR_ATTACHMENT layout (the caller transitions it to `target.after`).
    pub fn record(
        &self,
        device: &ash::Device,
        cmd: vk::CommandBuffer,
        target: &RenderTarget,
        push: &PostPush,
    ) {
        let last = self.passes.len() - 1;
        for (i, pass) in self.passes.iter().enumerate() {
            if i == last {
                transition(
                    device,
                    cmd,
                    &[ImageTransition::colour(
                        target.image,
                        target.before,
                        state::COLOUR_ATTACHMENT,
                    )],
                );
                pass.record(device, cmd, target.view, target.extent, push);
            } else {
                let image = &self.intermediates[i];
                transition(
                    device,
                    cmd,
                    &[ImageTransition::colour(
                        image.raw,
                        state::UNDEFINED,
                        state::COLOUR_ATTACHMENT,
                    )],
                );
                pass.record(device, cmd, image.view, image.extent(), push);
                transition(
                    device,
                    cmd,
                    &[ImageTransition::colour(
                        image.raw,
                        state::COLOUR_ATTACHMENT,
                        state::SHADER_READ,
                    )],
                );
            }
        }
    }

    /// The number of passes recorded per frame.
    pub fn pass_count(&self) -> usize {
        self.passes.len()
    }
}
