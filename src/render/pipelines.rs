//! The surface pass's layouts and pipelines: one descriptor layout for the frame (set 0), one for
//! materials (set 1), one push-constant range, shared by every permutation; and the pipeline of a
//! permutation key, built from the generated SPIR-V table.

use super::gpu_material::MATERIAL_BINDINGS;
use super::gpu_mesh;
use super::plan::PipelineKey;
use super::targets::{SceneTargets, DEPTH_FORMAT};
use super::uniforms::DrawPush;
use crate::shaders;
use crate::vk::descriptors::DescriptorSetLayout;
use crate::vk::pipeline::{GraphicsPipelineDesc, Pipeline, PipelineLayout};
use crate::vk::{Device, VkError, VkResult};
use ash::vk;
use std::sync::Arc;

/// Owns the layouts every surface pipeline is created against.
pub struct SurfaceLayouts {
    pub pipeline: PipelineLayout,
    pub frame: DescriptorSetLayout,
    pub material: DescriptorSetLayout,
}

impl SurfaceLayouts {
    pub fn new(device: &Arc<Device>) -> VkResult<Self> {
        // Textures and uniforms are read by the vertex (displacement), tessellation and fragment
        // stages alike.
        let frame = DescriptorSetLayout::new(
            device,
            &[vk::DescriptorType::UNIFORM_BUFFER],
            vk::ShaderStageFlags::ALL_GRAPHICS,
        )?;
        let material = DescriptorSetLayout::new(
            device,
            &MATERIAL_BINDINGS,
            vk::ShaderStageFlags::ALL_GRAPHICS,
        )?;
        let pipeline = PipelineLayout::new(
            device,
            &[frame.raw, material.raw],
            std::mem::size_of::<DrawPush>() as u32,
            vk::ShaderStageFlags::ALL_GRAPHICS,
        )?;
        Ok(SurfaceLayouts {
            pipeline,
            frame,
            material,
        })
    }
}

/// The pipeline of `key`: its permutation's shaders, colour attachments following
/// `measure`, back faces culled unless double-sided, blended without depth writes where
/// `alpha_blend`.
pub fn surface_pipeline(
    device: &Arc<Device>,
    layouts: &SurfaceLayouts,
    key: &PipelineKey,
) -> VkResult<Pipeline> {
    let permutation = &key.permutation;
    let modules = shaders::surface(permutation).ok_or_else(|| {
        VkError::Unsupported(format!(
            "permutation {} was not compiled",
            permutation.label()
        ))
    })?;
    Pipeline::graphics(
        device,
        &GraphicsPipelineDesc {
            name: &key.label(),
            vertex: modules.vertex,
            tessellation: modules.tess_control.zip(modules.tess_eval),
            fragment: modules.fragment,
            vertex_layout: gpu_mesh::vertex_layout(),
            wireframe: key.wireframe,
            cull_mode: if key.double_sided {
                vk::CullModeFlags::NONE
            } else {
                vk::CullModeFlags::BACK
            },
            colour_formats: SceneTargets::colour_formats(permutation.measure),
            alpha_blend: key.alpha_blend,
            depth_format: Some(DEPTH_FORMAT),
            layout: layouts.pipeline.raw,
        },
    )
}
