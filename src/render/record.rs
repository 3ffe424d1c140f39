//! Recording a frame: the frame uniforms, the scene pass (both halves of a split view, each
//! material's draws), the post passes into the target, and the queries around them.

use super::frame_slot::FrameSlot;
use super::targets::{self, SceneTargets};
use super::uniforms::{FrameUniforms, PostPush, TessLimits};
use super::{colour_attachment, material_times, set_viewport, tess_budget};
use super::{RenderTarget, Renderer};
use crate::model::Scene;
use crate::vk::barrier::{state, transition, ImageTransition};
use ash::vk;

impl Renderer {
    /// Records one frame of `scene` (camera, lights and settings are read each frame) into `cmd`
    /// with frame slot `slot`, drawing into `target`. The caller submits `cmd`, and must not reuse
    /// `slot` before the GPU has finished this frame.
    pub fn record(
        &mut self,
        cmd: vk::CommandBuffer,
        slot: usize,
        scene: &Scene,
        target: &RenderTarget,
    ) {
        let extent = self.desc.extent;
        let area = clamp_area(target.area, extent);
        self.content.order_blended(scene.camera.eye);
        self.write_frame_uniforms(slot, scene, area);
        let material_sets: Vec<vk::DescriptorSet> = self
            .content
            .materials
            .iter_mut()
            .map(|m| m.set_for(slot))
            .collect();
        let split = self.content.plan.is_split();
        self.prepare_material_times(slot, split);
        let device = &self.device.raw;
        let slot = &self.frames[slot];
        begin_queries(cmd, slot);
        let pass = ScenePass {
            area,
            extent,
            background: scene.settings.background,
            split,
            sets: DrawSets {
                frame: slot.set,
                materials: &material_sets,
                times: slot.materials.as_ref(),
            },
        };
        self.record_scene_pass(device, cmd, slot, &pass);
        self.record_post(device, cmd, slot, scene, target);
    }

    /// Writes the frame slot's uniforms: the camera at the area's aspect ratio, the lights and
    /// settings, and the tessellation limits with this frame's triangle budget scale.
    fn write_frame_uniforms(&mut self, slot: usize, scene: &Scene, area: vk::Rect2D) {
        let aspect = area.extent.width as f32 / area.extent.height.max(1) as f32;
        let view = tess_budget::TessView {
            eye: scene.camera.eye,
            proj_y: scene.camera.projection(aspect).y_axis.y,
            viewport_height: area.extent.height as f32,
            max_level: self
                .device
                .physical
                .limits
                .max_tessellation_generation_level as f32,
        };
        let budget = tess_budget::budget(scene, &self.device);
        let draws = self.content.tess_draws(scene);
        let fit = self.tess_budget.frame(&draws, view, budget);
        let tess = TessLimits {
            max_level: view.max_level,
            budget_scale: fit.map_or(1.0, |f| f.scale),
            viewport_height: view.viewport_height,
        };
        let mut frame = FrameUniforms::new(scene, aspect, tess);
        frame.limits[3] = self.fault;
        self.frames[slot]
            .uniforms
            .write(0, std::slice::from_ref(&frame));
    }

    /// Records the scene pass: the attachments made ready, the left half (all of the area without
    /// a split view), the right half of a split view, with the statistics query around them and
    /// timestamps 1 and 2 after each.
    fn record_scene_pass(
        &self,
        device: &ash::Device,
        cmd: vk::CommandBuffer,
        slot: &FrameSlot,
        pass: &ScenePass,
    ) {
        let (area, extent, split, sets) = (pass.area, pass.extent, pass.split, &pass.sets);
        let t = &self.targets;
        let mut to_attachment = vec![
            ImageTransition::colour(t.hdr.raw, state::UNDEFINED, state::COLOUR_ATTACHMENT),
            ImageTransition {
                aspect: vk::ImageAspectFlags::DEPTH,
                ..ImageTransition::colour(t.depth.raw, state::UNDEFINED, state::DEPTH_ATTACHMENT)
            },
        ];
        for image in t.measurement() {
            to_attachment.push(ImageTransition::colour(
                image.raw,
                state::UNDEFINED,
                state::COLOUR_ATTACHMENT,
            ));
        }
        transition(device, cmd, &to_attachment);

        let bg = pass.background;
        // The split line is the middle of the area the scene is drawn in.
        let left = vk::Rect2D {
            offset: area.offset,
            extent: vk::Extent2D {
                width: if split {
                    area.extent.width / 2
                } else {
                    area.extent.width
                },
                height: area.extent.height,
            },
        };
        let full = vk::Rect2D {
            offset: vk::Offset2D::default(),
            extent,
        };
        // SAFETY: cmd is recording; every handle bound below is owned by self and outlives the
        // submission (the caller waits before dropping or re-recording).
        unsafe {
            begin_scene_rendering(device, cmd, t, bg, full, true);
            set_viewport(device, cmd, area);
            self.draw_all(device, cmd, sets, false, left);
            device.cmd_end_rendering(cmd);
        }
        if let Some(q) = &slot.timestamps {
            q.write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 1);
        }
        if split {
            self.record_right_half(device, cmd, pass, left);
        }
        if let Some(q) = &slot.statistics {
            q.end(cmd);
        }
        if let Some(q) = &slot.timestamps {
            q.write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 2);
        }
    }

    /// Records the right half of a split view, beside `left`: the colour attachments kept from the
    /// left half, each material drawn with its split-view permutation.
    fn record_right_half(
        &self,
        device: &ash::Device,
        cmd: vk::CommandBuffer,
        pass: &ScenePass,
        left: vk::Rect2D,
    ) {
        let (area, t) = (pass.area, &self.targets);
        // The right half is a render pass instance of its own, so that its timestamps bracket
        // its work on tiling renderers too (which draw a pass only when it ends).
        let right = vk::Rect2D {
            offset: vk::Offset2D {
                x: area.offset.x + left.extent.width as i32,
                y: area.offset.y,
            },
            extent: vk::Extent2D {
                width: area.extent.width - left.extent.width,
                height: area.extent.height,
            },
        };
        // Both halves write the colour attachments; the second pass reads the first's.
        let colour: Vec<_> = std::iter::once(&t.hdr)
            .chain(t.measurement())
            .map(|image| {
                ImageTransition::colour(
                    image.raw,
                    state::COLOUR_ATTACHMENT,
                    state::COLOUR_ATTACHMENT,
                )
            })
            .collect();
        transition(device, cmd, &colour);
        // SAFETY: as for the left half: cmd is recording, and self owns every handle bound.
        unsafe {
            begin_scene_rendering(device, cmd, t, pass.background, right, false);
            set_viewport(device, cmd, area);
            self.draw_all(device, cmd, &pass.sets, true, right);
            device.cmd_end_rendering(cmd);
        }
    }

    /// Records the post passes: the HDR colour made readable, tone mapping (and the effects that
    /// are on) into the target, timestamp 3, and the target left in its `after` state.
    fn record_post(
        &self,
        device: &ash::Device,
        cmd: vk::CommandBuffer,
        slot: &FrameSlot,
        scene: &Scene,
        target: &RenderTarget,
    ) {
        let t = &self.targets;
        transition(
            device,
            cmd,
            &[ImageTransition::colour(
                t.hdr.raw,
                state::COLOUR_ATTACHMENT,
                state::SHADER_READ,
            )],
        );
        let push = PostPush {
            exposure: scene.settings.exposure,
            tone_map: u32::from(scene.settings.aces),
        };
        self.post.record(device, cmd, target, &push);
        if let Some(q) = &slot.timestamps {
            q.write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 3);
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

    /// Draws every model, clipped to the scissor rectangle; `right_half` draws each material with
    /// its split-view permutation.
    fn draw_all(
        &self,
        device: &ash::Device,
        cmd: vk::CommandBuffer,
        sets: &DrawSets,
        right_half: bool,
        scissor: vk::Rect2D,
    ) {
        let plan = &self.content.plan;
        // SAFETY: cmd is recording inside the scene pass; every handle is owned by self and
        // outlives the submission.
        unsafe {
            device.cmd_set_scissor(cmd, 0, &[scissor]);
            // Draws are sorted by pipeline and material: bind each only when it changes.
            let (mut bound_pipeline, mut bound_material) = (None, None);
            let times = sets.times.filter(|_| !right_half);
            if let Some(t) = times {
                t.start(cmd);
            }
            let mut span = 0;
            let draws = &self.content.draws;
            for (index, draw) in draws.iter().enumerate() {
                let key = match right_half {
                    true => plan.split_pipeline_of(draw.material),
                    false => None,
                }
                .unwrap_or_else(|| self.content.pipeline_of(draw));
                if bound_pipeline != Some(key) {
                    let pipeline = &self.pipelines[&key];
                    device.cmd_bind_pipeline(cmd, vk::PipelineBindPoint::GRAPHICS, pipeline.raw);
                    bound_pipeline = Some(key);
                    bound_material = None;
                }
                if bound_material != Some(draw.material) {
                    device.cmd_bind_descriptor_sets(
                        cmd,
                        vk::PipelineBindPoint::GRAPHICS,
                        self.layouts.pipeline.raw,
                        0,
                        &[sets.frame, sets.materials[draw.material]],
                        &[],
                    );
                    bound_material = Some(draw.material);
                }
                let mesh = &self.content.meshes[draw.mesh].gpu;
                device.cmd_push_constants(
                    cmd,
                    self.layouts.pipeline.raw,
                    vk::ShaderStageFlags::ALL_GRAPHICS,
                    0,
                    crate::vk::buffer::as_bytes(std::slice::from_ref(&draw.push)),
                );
                device.cmd_bind_vertex_buffers(cmd, 0, &[mesh.vertices.raw], &[0]);
                device.cmd_bind_index_buffer(cmd, mesh.indices.raw, 0, vk::IndexType::UINT32);
                device.cmd_draw_indexed(cmd, mesh.index_count, 1, 0, 0, 0);
                if let (Some(t), true) = (times, material_times::ends_span(draws, index)) {
                    t.end_span(cmd, span);
                    span += 1;
                }
            }
        }
    }

    /// Gives `slot` the material timestamps the current draws need (or none when not timing).
    fn prepare_material_times(&mut self, slot: usize, split: bool) {
        let frame = &mut self.frames[slot];
        if !self.time_materials || split || frame.timestamps.is_none() {
            frame.materials = None;
            return;
        }
        let spans = material_times::spans(&self.content.draws);
        let materials = self.content.materials.len();
        if frame
            .materials
            .as_ref()
            .is_some_and(|m| m.fits(&spans, materials))
        {
            return;
        }
        // A device with timestamps has them for this pool too; if creating it fails anyway, the
        // frame goes untimed per material rather than failing.
        frame.materials = material_times::MaterialTimes::new(&self.device, spans, materials).ok();
    }
}

/// Resets the frame slot's queries, writes timestamp 0 (before the scene pass) and begins the
/// pipeline statistics query.
fn begin_queries(cmd: vk::CommandBuffer, slot: &FrameSlot) {
    if let Some(q) = &slot.statistics {
        q.reset(cmd);
    }
    if let Some(q) = &slot.materials {
        q.reset(cmd);
    }
    if let Some(q) = &slot.timestamps {
        q.reset(cmd);
        q.write(cmd, vk::PipelineStageFlags2::TOP_OF_PIPE, 0);
    }
    if let Some(q) = &slot.statistics {
        q.begin(cmd);
    }
}

/// What one frame's scene pass draws with: the area in the image of size `extent`, the background
/// it clears to, whether the view is split, and the descriptor sets.
struct ScenePass<'a> {
    area: vk::Rect2D,
    extent: vk::Extent2D,
    background: [f32; 3],
    split: bool,
    sets: DrawSets<'a>,
}

/// The descriptor sets one frame draws with: its frame slot's, and each material's for that slot.
struct DrawSets<'a> {
    frame: vk::DescriptorSet,
    materials: &'a [vk::DescriptorSet],
    /// The material timestamps to write, when timing materials.
    times: Option<&'a material_times::MaterialTimes>,
}

/// `area` inside an image of size `extent`, at least one pixel (a window's panel may leave the
/// scene no room at all; a degenerate viewport is invalid).
fn clamp_area(area: vk::Rect2D, extent: vk::Extent2D) -> vk::Rect2D {
    let x = area
        .offset
        .x
        .clamp(0, extent.width.saturating_sub(1) as i32);
    let y = area
        .offset
        .y
        .clamp(0, extent.height.saturating_sub(1) as i32);
    let width = area.extent.width.clamp(1, (extent.width - x as u32).max(1));
    let height = area
        .extent
        .height
        .clamp(1, (extent.height - y as u32).max(1));
    vk::Rect2D {
        offset: vk::Offset2D { x, y },
        extent: vk::Extent2D { width, height },
    }
}

/// Begins the scene pass over `area`: the first instance of a frame clears colour (to the
/// background), the measured uv (to NaN) and depth; a later one keeps the colour and uv and clears
/// only depth within its area.
unsafe fn begin_scene_rendering(
    device: &ash::Device,
    cmd: vk::CommandBuffer,
    targets: &SceneTargets,
    background: [f32; 3],
    area: vk::Rect2D,
    first: bool,
) {
    let load = if first {
        vk::AttachmentLoadOp::CLEAR
    } else {
        vk::AttachmentLoadOp::LOAD
    };
    let bg = background;
    let float = |c: [f32; 4]| vk::ClearColorValue { float32: c };
    let mut colour_attachments = vec![colour_attachment(
        targets.hdr.view,
        load,
        float([bg[0], bg[1], bg[2], 1.0]),
    )];
    if let Some(uv) = &targets.uv {
        // NaN marks pixels that show no surface.
        colour_attachments.push(colour_attachment(
            uv.view,
            load,
            float([f32::NAN, f32::NAN, 0.0, 0.0]),
        ));
    }
    if let Some(material) = &targets.material {
        colour_attachments.push(colour_attachment(
            material.view,
            load,
            vk::ClearColorValue {
                uint32: [targets::NO_MATERIAL; 4],
            },
        ));
    }
    let depth_attachment = vk::RenderingAttachmentInfo::default()
        .image_view(targets.depth.view)
        .image_layout(vk::ImageLayout::DEPTH_ATTACHMENT_OPTIMAL)
        .load_op(vk::AttachmentLoadOp::CLEAR)
        // Stored: the tests read back the depth that depth_offset writes (a split view's second
        // half loads nothing of it, it clears its own area).
        .store_op(vk::AttachmentStoreOp::STORE)
        .clear_value(vk::ClearValue {
            depth_stencil: vk::ClearDepthStencilValue {
                depth: 1.0,
                stencil: 0,
            },
        });
    let rendering = vk::RenderingInfo::default()
        .render_area(area)
        .layer_count(1)
        .color_attachments(&colour_attachments)
        .depth_attachment(&depth_attachment);
    // SAFETY: the caller's contract: cmd is recording, outside a render pass instance.
    unsafe { device.cmd_begin_rendering(cmd, &rendering) };
}
