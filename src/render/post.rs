//! The post pass: a full-screen triangle that tone-maps the HDR colour into the output image.

use super::uniforms::PostPush;
use crate::shaders;
use crate::vk::descriptors::{write_set, Binding, DescriptorPool, DescriptorSetLayout};
use crate::vk::pipeline::{GraphicsPipelineDesc, Pipeline, PipelineLayout, VertexLayout};
use crate::vk::{Device, VkResult};
use ash::vk;
use std::sync::Arc;

/// Owns the post pass's pipeline, layouts and descriptor pool.
pub struct PostPass {
    pub pipeline: Pipeline,
    pub layout: PipelineLayout,
    pub set: vk::DescriptorSet,
    _pool: DescriptorPool,
    _set_layout: DescriptorSetLayout,
    device: Arc<Device>,
}

impl PostPass {
    pub fn new(
        device: &Arc<Device>,
        output_format: vk::Format,
        hdr_view: vk::ImageView,
        sampler: vk::Sampler,
    ) -> VkResult<Self> {
        let set_layout = DescriptorSetLayout::new(
            device,
            &[vk::DescriptorType::COMBINED_IMAGE_SAMPLER],
            vk::ShaderStageFlags::FRAGMENT,
        )?;
        let layout = PipelineLayout::new(
            device,
            &[set_layout.raw],
            std::mem::size_of::<PostPush>() as u32,
            vk::ShaderStageFlags::FRAGMENT,
        )?;
        let pipeline = Pipeline::graphics(
            device,
            &GraphicsPipelineDesc {
                name: "post",
                vertex: shaders::POST_VERT,
                tessellation: None,
                fragment: shaders::POST_FRAG,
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
        write_set(device, set, &[Binding::Texture(hdr_view, sampler)]);
        Ok(PostPass {
            pipeline,
            layout,
            set,
            _pool: pool,
            _set_layout: set_layout,
            device: device.clone(),
        })
    }

    /// Points the pass at a new HDR image (after a resize; the GPU must be idle).
    pub fn set_input(&mut self, hdr_view: vk::ImageView, sampler: vk::Sampler) {
        write_set(
            &self.device,
            self.set,
            &[Binding::Texture(hdr_view, sampler)],
        );
    }
}
