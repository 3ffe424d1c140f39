//! Shader modules, pipeline layouts and graphics pipelines (dynamic rendering, dynamic viewport and
//! scissor, optional tessellation stages and wireframe).

use super::device::Device;
use super::{VkError, VkResult, VkResultExt};
use ash::vk;
use std::sync::Arc;

/// Owns a `VkShaderModule`; only needed until the pipeline is created.
pub struct ShaderModule {
    device: Arc<Device>,
    pub raw: vk::ShaderModule,
}

impl ShaderModule {
    /// `spirv` is a SPIR-V binary as bytes (the generated table's `include_bytes!`).
    pub fn new(device: &Arc<Device>, spirv: &[u8], name: &str) -> VkResult<Self> {
        let words = ash::util::read_spv(&mut std::io::Cursor::new(spirv)).map_err(|e| {
            VkError::Unsupported(format!("shader `{name}` is not valid SPIR-V: {e}"))
        })?;
        let info = vk::ShaderModuleCreateInfo::default().code(&words);
        let raw =
            unsafe { device.raw.create_shader_module(&info, None) }.call("vkCreateShaderModule")?;
        Ok(ShaderModule {
            device: device.clone(),
            raw,
        })
    }
}

impl Drop for ShaderModule {
    fn drop(&mut self) {
        unsafe { self.device.raw.destroy_shader_module(self.raw, None) };
    }
}

/// Owns a `VkPipelineLayout`.
pub struct PipelineLayout {
    device: Arc<Device>,
    pub raw: vk::PipelineLayout,
}

impl PipelineLayout {
    pub fn new(
        device: &Arc<Device>,
        set_layouts: &[vk::DescriptorSetLayout],
        push_constant_bytes: u32,
        push_stages: vk::ShaderStageFlags,
    ) -> VkResult<Self> {
        let ranges = [vk::PushConstantRange {
            stage_flags: push_stages,
            offset: 0,
            size: push_constant_bytes,
        }];
        let mut info = vk::PipelineLayoutCreateInfo::default().set_layouts(set_layouts);
        if push_constant_bytes > 0 {
            info = info.push_constant_ranges(&ranges);
        }
        let raw = unsafe { device.raw.create_pipeline_layout(&info, None) }
            .call("vkCreatePipelineLayout")?;
        Ok(PipelineLayout {
            device: device.clone(),
            raw,
        })
    }
}

impl Drop for PipelineLayout {
    fn drop(&mut self) {
        unsafe { self.device.raw.destroy_pipeline_layout(self.raw, None) };
    }
}

/// Vertex input: one interleaved binding.
#[derive(Clone, Debug, Default)]
pub struct VertexLayout {
    pub stride: u32,
    /// (location, format, offset)
    pub attributes: Vec<(u32, vk::Format, u32)>,
}

/// How to create a graphics pipeline.
pub struct GraphicsPipelineDesc<'a> {
    pub name: &'a str,
    pub vertex: &'a [u8],
    /// Control and evaluation stages; the topology becomes a 3-point patch list.
    pub tessellation: Option<(&'a [u8], &'a [u8])>,
    pub fragment: &'a [u8],
    pub vertex_layout: VertexLayout,
    pub wireframe: bool,
    pub cull_mode: vk::CullModeFlags,
    pub colour_formats: &'a [vk::Format],
    pub depth_format: Option<vk::Format>,
    /// The first colour attachment blends the fragment over what is there by its alpha
    /// (`src_alpha`, `1 - src_alpha`), and depth is tested but not written.
    pub alpha_blend: bool,
    pub layout: vk::PipelineLayout,
}

/// Owns a graphics `VkPipeline`.
pub struct Pipeline {
    device: Arc<Device>,
    pub raw: vk::Pipeline,
}

impl Pipeline {
    pub fn graphics(device: &Arc<Device>, desc: &GraphicsPipelineDesc<'_>) -> VkResult<Self> {
        check_features(device, desc)?;
        let modules = shader_modules(device, desc)?;
        let stages: Vec<_> = modules
            .iter()
            .map(|(m, stage)| {
                vk::PipelineShaderStageCreateInfo::default()
                    .stage(*stage)
                    .module(m.raw)
                    .name(c"main")
            })
            .collect();

        let bindings = [vk::VertexInputBindingDescription {
            binding: 0,
            stride: desc.vertex_layout.stride,
            input_rate: vk::VertexInputRate::VERTEX,
        }];
        let attributes = vertex_attributes(&desc.vertex_layout);
        let mut vertex_input = vk::PipelineVertexInputStateCreateInfo::default();
        if desc.vertex_layout.stride > 0 {
            vertex_input = vertex_input
                .vertex_binding_descriptions(&bindings)
                .vertex_attribute_descriptions(&attributes);
        }
        let topology = if desc.tessellation.is_some() {
            vk::PrimitiveTopology::PATCH_LIST
        } else {
            vk::PrimitiveTopology::TRIANGLE_LIST
        };
        let input_assembly = vk::PipelineInputAssemblyStateCreateInfo::default().topology(topology);
        let tessellation_state =
            vk::PipelineTessellationStateCreateInfo::default().patch_control_points(3);
        let viewport = vk::PipelineViewportStateCreateInfo::default()
            .viewport_count(1)
            .scissor_count(1);
        let raster = rasterization(desc);
        let multisample = vk::PipelineMultisampleStateCreateInfo::default()
            .rasterization_samples(vk::SampleCountFlags::TYPE_1);
        let depth = vk::PipelineDepthStencilStateCreateInfo::default()
            .depth_test_enable(desc.depth_format.is_some())
            .depth_write_enable(desc.depth_format.is_some() && !desc.alpha_blend)
            .depth_compare_op(vk::CompareOp::LESS_OR_EQUAL);
        let blend_attachments = blend_attachments(desc);
        let blend =
            vk::PipelineColorBlendStateCreateInfo::default().attachments(&blend_attachments);
        let dynamic_states = [vk::DynamicState::VIEWPORT, vk::DynamicState::SCISSOR];
        let dynamic = vk::PipelineDynamicStateCreateInfo::default().dynamic_states(&dynamic_states);
        let mut rendering = vk::PipelineRenderingCreateInfo::default()
            .color_attachment_formats(desc.colour_formats)
            .depth_attachment_format(desc.depth_format.unwrap_or(vk::Format::UNDEFINED));

        let mut info = vk::GraphicsPipelineCreateInfo::default()
            .stages(&stages)
            .vertex_input_state(&vertex_input)
            .input_assembly_state(&input_assembly)
            .viewport_state(&viewport)
            .rasterization_state(&raster)
            .multisample_state(&multisample)
            .depth_stencil_state(&depth)
            .color_blend_state(&blend)
            .dynamic_state(&dynamic)
            .layout(desc.layout)
            .push_next(&mut rendering);
        if desc.tessellation.is_some() {
            info = info.tessellation_state(&tessellation_state);
        }
        let raw = unsafe {
            device
                .raw
                .create_graphics_pipelines(vk::PipelineCache::null(), &[info], None)
        }
        .map_err(|(_, result)| VkError::Call {
            call: "vkCreateGraphicsPipelines",
            result,
        })?[0];
        Ok(Pipeline {
            device: device.clone(),
            raw,
        })
    }
}

/// Refuses a pipeline whose tessellation stages or wireframe the device does not support.
fn check_features(device: &Device, desc: &GraphicsPipelineDesc<'_>) -> VkResult<()> {
    if desc.tessellation.is_some() && !device.features.tessellation {
        return Err(VkError::Unsupported(format!(
            "pipeline `{}` needs tessellation shaders, which device `{}` does not support",
            desc.name, device.physical.name
        )));
    }
    if desc.alpha_blend && desc.colour_formats.len() > 1 && !device.features.independent_blend {
        return Err(VkError::Unsupported(format!(
            "pipeline `{}` blends its first attachment only, which needs independentBlend, which \
             device `{}` does not support",
            desc.name, device.physical.name
        )));
    }
    if desc.wireframe && !device.features.wireframe {
        return Err(VkError::Unsupported(format!(
            "wireframe needs fillModeNonSolid, which device `{}` does not support",
            device.physical.name
        )));
    }
    Ok(())
}

/// The shader modules with their stages, in pipeline order: vertex, the two tessellation stages
/// when present, fragment.
fn shader_modules(
    device: &Arc<Device>,
    desc: &GraphicsPipelineDesc<'_>,
) -> VkResult<Vec<(ShaderModule, vk::ShaderStageFlags)>> {
    let mut modules = vec![(
        ShaderModule::new(device, desc.vertex, desc.name)?,
        vk::ShaderStageFlags::VERTEX,
    )];
    if let Some((tesc, tese)) = desc.tessellation {
        modules.push((
            ShaderModule::new(device, tesc, desc.name)?,
            vk::ShaderStageFlags::TESSELLATION_CONTROL,
        ));
        modules.push((
            ShaderModule::new(device, tese, desc.name)?,
            vk::ShaderStageFlags::TESSELLATION_EVALUATION,
        ));
    }
    modules.push((
        ShaderModule::new(device, desc.fragment, desc.name)?,
        vk::ShaderStageFlags::FRAGMENT,
    ));
    Ok(modules)
}

/// The vertex attributes of the one interleaved binding (binding 0).
fn vertex_attributes(layout: &VertexLayout) -> Vec<vk::VertexInputAttributeDescription> {
    layout
        .attributes
        .iter()
        .map(
            |(location, format, offset)| vk::VertexInputAttributeDescription {
                location: *location,
                binding: 0,
                format: *format,
                offset: *offset,
            },
        )
        .collect()
}

/// The rasterisation state: filled or wireframe polygons, the desc's culling, counter-clockwise
/// front faces.
fn rasterization(
    desc: &GraphicsPipelineDesc<'_>,
) -> vk::PipelineRasterizationStateCreateInfo<'static> {
    vk::PipelineRasterizationStateCreateInfo::default()
        .polygon_mode(if desc.wireframe {
            vk::PolygonMode::LINE
        } else {
            vk::PolygonMode::FILL
        })
        .cull_mode(desc.cull_mode)
        // Counter-clockwise seen from outside, with the projection's y flip (see model::camera).
        .front_face(vk::FrontFace::COUNTER_CLOCKWISE)
        .line_width(1.0)
}

/// One blend attachment per colour attachment, all four channels written: no blending, but for
/// the first attachment of an `alpha_blend` pipeline, which blends over by the source alpha (the
/// others, the measurement's, may be integer formats, which cannot blend).
fn blend_attachments(
    desc: &GraphicsPipelineDesc<'_>,
) -> Vec<vk::PipelineColorBlendAttachmentState> {
    desc.colour_formats
        .iter()
        .enumerate()
        .map(|(i, _)| {
            let state = vk::PipelineColorBlendAttachmentState::default()
                .color_write_mask(vk::ColorComponentFlags::RGBA);
            if i > 0 || !desc.alpha_blend {
                return state;
            }
            state
                .blend_enable(true)
                .src_color_blend_factor(vk::BlendFactor::SRC_ALPHA)
                .dst_color_blend_factor(vk::BlendFactor::ONE_MINUS_SRC_ALPHA)
                .color_blend_op(vk::BlendOp::ADD)
                .src_alpha_blend_factor(vk::BlendFactor::ONE)
                .dst_alpha_blend_factor(vk::BlendFactor::ONE_MINUS_SRC_ALPHA)
                .alpha_blend_op(vk::BlendOp::ADD)
        })
        .collect()
}

impl Drop for Pipeline {
    fn drop(&mut self) {
        unsafe { self.device.raw.destroy_pipeline(self.raw, None) };
    }
}
