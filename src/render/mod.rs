//! The renderer: builds the GPU resources of a scene's plan and records a frame into an image it is
//! given. It does not know whether a window, a file or a benchmark asked (DESIGN section 2).
//!
//! A frame is the scene pass (HDR colour + depth [+ measured uv]) and the post pass (tone map into
//! the target), with a timestamp before, between and after.

pub mod gpu_material;
pub mod gpu_mesh;
pub mod headless;
pub mod pipelines;
pub mod plan;
pub mod post;
pub mod targets;
pub mod uniforms;

use crate::permutation::PermutationKey;
use crate::scene::texture::TextureError;
use crate::scene::{shapes, texture_set, Scene};
use crate::vk::barrier::{state, transition, ImageTransition};
use crate::vk::descriptors::{write_set, Binding, DescriptorPool};
use crate::vk::pipeline::Pipeline;
use crate::vk::query::{FragmentInvocations, TimestampQueries};
use crate::vk::sampler::{Sampler, SamplerDesc};
use crate::vk::{Buffer, BufferDesc, Commands, Device, VkError};
use ash::vk;
use gpu_material::{Fallbacks, GpuMaterial, MaterialMaps, MaterialSamplers};
use gpu_mesh::GpuMesh;
use pipelines::{surface_pipeline, SurfaceLayouts};
use plan::Plan;
use post::PostPass;
use std::collections::BTreeMap;
use std::sync::Arc;
use targets::SceneTargets;
use uniforms::{DrawPush, FrameUniforms, MaterialUniforms, PostPush};

/// Why a renderer could not be built or a frame not drawn.
#[derive(thiserror::Error, Debug)]
pub enum RenderError {
    #[error(transparent)]
    Vulkan(#[from] VkError),
    #[error(transparent)]
    Texture(#[from] TextureError),
    #[error("{0}")]
    Scene(String),
}

/// The image a frame is drawn into, owned by the caller (a swapchain image, an offscreen image).
#[derive(Clone, Copy, Debug)]
pub struct RenderTarget {
    pub image: vk::Image,
    pub view: vk::ImageView,
    pub extent: vk::Extent2D,
    /// The state the image is in before the frame, and the one to leave it in.
    pub before: (vk::PipelineStageFlags2, vk::AccessFlags2, vk::ImageLayout),
    pub after: (vk::PipelineStageFlags2, vk::AccessFlags2, vk::ImageLayout),
}

/// GPU time of one frame's passes, in milliseconds, and the scene pass's fragment count.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PassTimings {
    pub scene_ms: f64,
    pub post_ms: f64,
    /// Fragment shader invocations of the scene pass, where the device counts them.
    pub fragments: Option<u64>,
}

/// What to build besides the scene's needs.
#[derive(Clone, Copy, Debug)]
pub struct RendererDesc {
    pub extent: vk::Extent2D,
    /// The target's format; an sRGB format makes the hardware encode the tone-mapped colour.
    pub output_format: vk::Format,
    /// Add the measured-uv attachment (benchmark, tests).
    pub measure: bool,
}

/// A model ready to draw.
struct DrawItem {
    mesh: GpuMesh,
    material: usize,
    push: DrawPush,
}

pub struct Renderer {
    // Field order is drop order: everything that uses a layout, pool or sampler goes first.
    pub plan: Plan,
    pipelines: BTreeMap<PermutationKey, Pipeline>,
    draws: Vec<DrawItem>,
    materials: Vec<GpuMaterial>,
    frame_uniforms: Buffer,
    frame_set: vk::DescriptorSet,
    post: PostPass,
    pub targets: SceneTargets,
    timestamps: Option<TimestampQueries>,
    fragments: Option<FragmentInvocations>,
    _pool: DescriptorPool,
    layouts: SurfaceLayouts,
    _fallbacks: Fallbacks,
    _samplers: [Sampler; 3],
    extent: vk::Extent2D,
    device: Arc<Device>,
}

impl Renderer {
    /// Loads and uploads exactly what `scene`'s plan needs. `commands` is used for uploads.
    pub fn new(
        device: &Arc<Device>,
        commands: &mut Commands,
        scene: &Scene,
        desc: &RendererDesc,
    ) -> Result<Self, RenderError> {
        scene.check().map_err(RenderError::Scene)?;
        let max_size = device.physical.limits.max_image_dimension2_d;

        // CPU side first: texture sets, then the plan from what they offer.
        let mut sets = Vec::new();
        for m in &scene.materials {
            let set = texture_set::load(&m.textures, max_size)
                .map_err(|e| RenderError::Scene(format!("material `{}`: {e}", m.name)))?;
            sets.push(set);
        }
        let plan = Plan::new(scene, desc.measure, |i| {
            (sets[i].specular.is_some(), sets[i].ao.is_some())
        });
        if plan.tessellation && !device.features.tessellation {
            return Err(RenderError::Scene(format!(
                "{} uses tessellation, which device `{}` does not support",
                scene.source, device.physical.name
            )));
        }

        let samplers = [
            Sampler::new(device, &SamplerDesc::MATERIAL)?,
            Sampler::new(device, &SamplerDesc::HEIGHT)?,
            Sampler::new(device, &SamplerDesc::POST)?,
        ];
        let fallbacks = Fallbacks::new(device, commands)?;
        let layouts = SurfaceLayouts::new(device)?;
        let n = scene.materials.len() as u32;
        let pool = DescriptorPool::new(
            device,
            1 + n,
            &[
                (vk::DescriptorType::UNIFORM_BUFFER, 1 + n),
                (vk::DescriptorType::COMBINED_IMAGE_SAMPLER, 5 * n),
            ],
        )?;
        // Meshes, and the uv range each material's model covers (for edge discard).
        let mut draws = Vec::new();
        let mut uv_bounds = vec![[f32::MAX, f32::MAX, f32::MIN, f32::MIN]; scene.materials.len()];
        for (i, model) in scene.models.iter().enumerate() {
            let mesh = shapes::build(&model.shape);
            let b = &mut uv_bounds[model.material];
            for v in &mesh.vertices {
                b[0] = b[0].min(v.uv[0]);
                b[1] = b[1].min(v.uv[1]);
                b[2] = b[2].max(v.uv[0]);
                b[3] = b[3].max(v.uv[1]);
            }
            draws.push(DrawItem {
                mesh: GpuMesh::upload(device, commands, &mesh, &format!("model{i}"))?,
                material: model.material,
                push: DrawPush::new(model.transform()),
            });
        }

        let material_samplers = MaterialSamplers {
            maps: samplers[0].raw,
            height: samplers[1].raw,
        };
        let mut materials = Vec::new();
        for ((m, set), ((needs, _), bounds)) in scene
            .materials
            .iter()
            .zip(sets)
            .zip(plan.materials.iter().zip(&uv_bounds))
        {
            let maps = MaterialMaps {
                colour: needs.colour.then_some(set.colour),
                normal: needs.normal.then_some(set.normal),
                height: needs.height.then_some(set.height),
                specular: set.specular.filter(|_| needs.specular),
                ao: set.ao.filter(|_| needs.ao),
            };
            let bounds = if bounds[0] <= bounds[2] {
                *bounds
            } else {
                [0.0, 0.0, 1.0, 1.0]
            };
            materials.push(GpuMaterial::new(
                device,
                commands,
                &maps,
                *needs,
                &MaterialUniforms::new(m, bounds),
                &pool,
                &layouts.material,
                &fallbacks,
                &material_samplers,
            )?);
        }

        let mut pipelines = BTreeMap::new();
        for key in &plan.permutations {
            pipelines.insert(
                *key,
                surface_pipeline(device, &layouts, key, plan.wireframe)?,
            );
        }

        let frame_size = std::mem::size_of::<FrameUniforms>() as u64;
        let frame_uniforms =
            Buffer::new(device, &BufferDesc::uniform(frame_size, "frame uniforms"))?;
        let frame_set = pool.allocate(&layouts.frame)?;
        write_set(
            device,
            frame_set,
            &[Binding::Uniform(frame_uniforms.raw, frame_size)],
        );

        let targets = SceneTargets::new(device, desc.extent, desc.measure)?;
        let post = PostPass::new(
            device,
            desc.output_format,
            targets.hdr.view,
            samplers[2].raw,
        )?;
        let timestamps = TimestampQueries::new(device, 3).ok();
        let fragments = FragmentInvocations::new(device)?;

        Ok(Renderer {
            plan,
            pipelines,
            draws,
            materials,
            frame_uniforms,
            frame_set,
            post,
            targets,
            timestamps,
            fragments,
            _pool: pool,
            layouts,
            _fallbacks: fallbacks,
            _samplers: samplers,
            extent: desc.extent,
            device: device.clone(),
        })
    }

    /// Records one frame of `scene` (camera, lights and settings are read each frame) into `cmd`,
    /// drawing into `target`. The caller submits `cmd` and must not record the next frame before
    /// this one has finished on the GPU (the frame uniforms are single-buffered).
    pub fn record(&mut self, cmd: vk::CommandBuffer, scene: &Scene, target: &RenderTarget) {
        let device = &self.device.raw;
        let aspect = self.extent.width as f32 / self.extent.height.max(1) as f32;
        let max_tess = self
            .device
            .physical
            .limits
            .max_tessellation_generation_level as f32;
        let frame = FrameUniforms::new(scene, aspect, max_tess);
        self.frame_uniforms.write(0, std::slice::from_ref(&frame));

        if let Some(q) = &self.fragments {
            q.reset(cmd);
        }
        if let Some(q) = &self.timestamps {
            q.reset(cmd);
            q.write(cmd, vk::PipelineStageFlags2::TOP_OF_PIPE, 0);
        }
        if let Some(q) = &self.fragments {
            q.begin(cmd);
        }

        let t = &self.targets;
        let mut to_attachment = vec![
            ImageTransition::colour(t.hdr.raw, state::UNDEFINED, state::COLOUR_ATTACHMENT),
            ImageTransition {
                aspect: vk::ImageAspectFlags::DEPTH,
                ..ImageTransition::colour(t.depth.raw, state::UNDEFINED, state::DEPTH_ATTACHMENT)
            },
        ];
        if let Some(uv) = &t.uv {
            to_attachment.push(ImageTransition::colour(
                uv.raw,
                state::UNDEFINED,
                state::COLOUR_ATTACHMENT,
            ));
        }
        transition(device, cmd, &to_attachment);

        let bg = scene.settings.background;
        let mut colour_attachments = vec![colour_attachment(
            t.hdr.view,
            vk::AttachmentLoadOp::CLEAR,
            [bg[0], bg[1], bg[2], 1.0],
        )];
        if let Some(uv) = &t.uv {
            // NaN marks pixels that show no surface.
            colour_attachments.push(colour_attachment(
                uv.view,
                vk::AttachmentLoadOp::CLEAR,
                [f32::NAN, f32::NAN, 0.0, 0.0],
            ));
        }
        let depth_attachment = vk::RenderingAttachmentInfo::default()
            .image_view(t.depth.view)
            .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
            .load_op(vk::AttachmentLoadOp::CLEAR)
            .store_op(vk::AttachmentStoreOp::DONT_CARE)
            .clear_value(vk::ClearValue {
                depth_stencil: vk::ClearDepthStencilValue {
                    depth: 1.0,
                    stencil: 0,
                },
            });
        let area = vk::Rect2D {
            offset: vk::Offset2D::default(),
            extent: self.extent,
        };
        let rendering = vk::RenderingInfo::default()
            .render_area(area)
            .layer_count(1)
            .color_attachments(&colour_attachments)
            .depth_attachment(&depth_attachment);
        // SAFETY: cmd is recording; every handle bound below is owned by self and outlives the
        // submission (the caller waits before dropping or re-recording).
        unsafe {
            device.cmd_begin_rendering(cmd, &rendering);
            set_viewport(device, cmd, self.extent);
            for draw in &self.draws {
                let material = &self.materials[draw.material];
                let key = self.plan.materials[draw.material].1;
                let pipeline = &self.pipelines[&key];
                device.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, pipeline.raw);
                device.cmd_bind_descriptor_sets(
                    cmd,
                    vk::PipelineBindPoint::GRAPHICS,
                    self.layouts.pipeline.raw,
                    0,
                    &[self.frame_set, material.set],
                    &[],
                );
                device.cmd_push_constants(
                    cmd,
                    self.layouts.pipeline.raw,
                    vk::ShaderStageFlags::ALL_GRAPHICS,
                    0,
                    crate::vk::buffer::as_bytes(std::slice::from_ref(&draw.push)),
                );
                device.cmd_bind_vertex_buffers(cmd, 0, &[draw.mesh.vertices.raw], &[0]);
                device.cmd_bind_index_buffer(cmd, draw.mesh.indices.raw, 0, vk::IndexType::UINT32);
                device.cmd_draw_indexed(cmd, draw.mesh.index_count, 1, 0, 0, 0);
            }
            device.cmd_end_rendering(cmd);
        }
        if let Some(q) = &self.fragments {
            q.end(cmd);
        }
        if let Some(q) = &self.timestamps {
            q.write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 1);
        }

        transition(
            device,
            cmd,
            &[
                ImageTransition::colour(t.hdr.raw, state::COLOUR_ATTACHMENT, state::SHADER_READ),
                ImageTransition::colour(target.image, target.before, state::COLOUR_ATTACHMENT),
            ],
        );
        let post_attachment = [colour_attachment(
            target.view,
            vk::AttachmentLoadOp::DONT_CARE,
            [0.0; 4],
        )];
        let rendering = vk::RenderingInfo::default()
            .render_area(vk::Rect2D {
                offset: vk::Offset2D::default(),
                extent: target.extent,
            })
            .layer_count(1)
            .color_attachments(&post_attachment);
        let push = PostPush {
            exposure: scene.settings.exposure,
            tone_map: u32::from(scene.settings.aces),
        };
        unsafe {
            device.cmd_begin_rendering(cmd, &rendering);
            set_viewport(device, cmd, target.extent);
            device.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, self.post.pipeline.raw);
            device.cmd_bind_descriptor_sets(
                cmd,
                vk::PipelineBindPoint::GRAPHICS,
                self.post.layout.raw,
                0,
                &[self.post.set],
                &[],
            );
            device.cmd_push_constants(
                cmd,
                self.post.layout.raw,
                vk::ShaderStageFlags::FRAGMENT,
                0,
                crate::vk::buffer::as_bytes(std::slice::from_ref(&push)),
            );
            device.cmd_draw(cmd, 3, 1, 0, 0);
            device.cmd_end_rendering(cmd);
        }
        if let Some(q) = &self.timestamps {
            q.write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 2);
        }
        transition(
            device,
            cmd,
            &[ImageTransition::colour(
                target.image,
                state::COLOUR_ATTACHMENT,
                target.after,
            )],
        );
    }

    /// GPU times of the last recorded frame; call after its submission has completed.
    pub fn last_timings(&self) -> Result<Option<PassTimings>, VkError> {
        let Some(q) = &self.timestamps else {
            return Ok(None);
        };
        let ns = q.read_ns()?;
        let fragments = self.fragments.as_ref().map(|f| f.read()).transpose()?;
        Ok(Some(PassTimings {
            scene_ms: (ns[1] - ns[0]) * 1e-6,
            post_ms: (ns[2] - ns[1]) * 1e-6,
            fragments,
        }))
    }

    /// Number of pipelines built for the scene (one per distinct permutation).
    pub fn pipeline_count(&self) -> usize {
        self.pipelines.len()
    }
}

fn colour_attachment(
    view: vk::ImageView,
    load: vk::AttachmentLoadOp,
    clear: [f32; 4],
) -> vk::RenderingAttachmentInfo<'static> {
    vk::RenderingAttachmentInfo::default()
        .image_view(view)
        .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
        .load_op(load)
        .store_op(vk::AttachmentStoreOp::STORE)
        .clear_value(vk::ClearValue {
            color: vk::ClearColorValue { float32: clear },
        })
}

/// Full-extent viewport (positive height: the projection flips y) and scissor.
unsafe fn set_viewport(device: &ash::Device, cmd: vk::CommandBuffer, extent: vk::Extent2D) {
    let viewport = vk::Viewport {
        x: 0.0,
        y: 0.0,
        width: extent.width as f32,
        height: extent.height as f32,
        min_depth: 0.0,
        max_depth: 1.0,
    };
    unsafe {
        device.cmd_set_viewport(cmd, 0, &[viewport]);
        device.cmd_set_scissor(
            cmd,
            0,
            &[vk::Rect2D {
                offset: vk::Offset2D::default(),
                extent,
            }],
        );
    }
}
