//! The renderer: builds the GPU resources of a scene's plan and records a frame into an image it is
//! given. It does not know whether a window, a file or a benchmark asked (docs/architecture.md,
//! section 2).
//!
//! A frame is the scene pass (HDR colour + depth [+ measured uv and material id]) and the post
//! pass (tone map into the target), with a timestamp before, between and after (and, when timing
//! materials, around each material's draws).

pub mod frame_slot;
pub mod gpu_material;
pub mod gpu_mesh;
pub mod headless;
pub mod info;
pub mod material_times;
pub mod pipelines;
pub mod plan;
pub mod post;
pub mod scene_gpu;
pub mod targets;
pub mod tess_budget;
pub mod textures;
pub mod uniforms;

use crate::formats::image::TextureError;
use crate::model::Scene;
use crate::vk::barrier::{state, transition, ImageTransition};
use crate::vk::pipeline::Pipeline;
use crate::vk::sampler::{Sampler, SamplerDesc};
use crate::vk::{Commands, Device, VkError};
use ash::vk;
use frame_slot::FrameSlot;
use gpu_material::{Fallbacks, MaterialSamplers};
use pipelines::{surface_pipeline, SurfaceLayouts};
use plan::{PipelineKey, Plan};
use post::{PostChain, PostEffects};
use scene_gpu::SceneGpu;
use std::collections::{BTreeMap, HashSet};
use std::sync::Arc;
use std::time::Instant;
use targets::SceneTargets;
use textures::TextureCache;
use uniforms::{FrameUniforms, PostPush, TessLimits};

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
    /// The part of the image the scene is drawn in: all of it for a file or a benchmark, the
    /// window beside the panel in the viewer. The camera's aspect ratio and the split view follow
    /// it; the rest of the image shows the background.
    pub area: vk::Rect2D,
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
    /// Primitives of the scene pass that reached the clipper (triangles after tessellation).
    pub primitives: Option<u64>,
    /// With a split view, the scene pass's left and right halves (the right is 0 without one).
    pub halves_ms: [f64; 2],
}

/// Where the time to load a scene's content went, in seconds, measured where the work happens.
/// Parsing the scene file and its OBJ files (and their tangent frames) happens before the renderer
/// sees the scene: `model::imported::LoadStats` has those.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct LoadStats {
    /// Building procedural meshes (with their tangent frames).
    pub mesh_seconds: f64,
    /// Decoding texture files and generating the project's sets (in parallel: wall time).
    pub decode_seconds: f64,
    /// Creating and filling vertex, index and image memory, mipmaps included.
    pub upload_seconds: f64,
    /// Building cone maps or reading them from their cache (`surface::cone_cache`).
    pub cone_seconds: f64,
    /// Cone maps built, and read from the cache.
    pub cones_built: u32,
    pub cones_cached: u32,
    /// Creating surface pipelines (the ones this content needed that were not built yet).
    pub pipeline_seconds: f64,
}

/// What to build besides the scene's needs.
#[derive(Clone, Copy, Debug)]
pub struct RendererDesc {
    pub extent: vk::Extent2D,
    /// The target's format; an sRGB format makes the hardware encode the tone-mapped colour.
    pub output_format: vk::Format,
    /// Add the measurement attachments: measured uv and cost, material id (benchmark, tests).
    pub measure: bool,
    /// Frame slots (uniforms, queries) for frames the GPU may still be drawing.
    pub frames_in_flight: usize,
}

/// How many surface pipelines the renderer keeps (besides the current plan's) so that switching
/// back is free. Bounded because a pipeline is not small everywhere: on lavapipe each holds its
/// JIT-compiled code, megabytes of it, and a long viewer run that visits every permutation would
/// otherwise keep them all.
pub const PIPELINE_CACHE: usize = 32;

pub struct Renderer {
    // Field order is drop order: everything that uses a layout, pool or sampler goes first.
    content: SceneGpu,
    /// Every texture loaded so far that some material still binds (or may again).
    textures: TextureCache,
    /// The pipelines built so far, up to [`PIPELINE_CACHE`] beyond the current plan's: a change
    /// back to a recent permutation is free.
    pipelines: BTreeMap<PipelineKey, Pipeline>,
    /// The cached pipelines' keys, least recently used first.
    pipeline_use: Vec<PipelineKey>,
    /// The load times of the current content.
    stats: LoadStats,
    frames: Vec<FrameSlot>,
    post: PostChain,
    pub targets: SceneTargets,
    layouts: SurfaceLayouts,
    fallbacks: Fallbacks,
    /// Material maps, height, post, height mips (`SamplerDesc`'s of those names).
    samplers: [Sampler; 4],
    desc: RendererDesc,
    /// The scene the content was built or last updated from.
    built_from: Scene,
    /// Convention warnings already printed, so a rebuild (a technique switch in the viewer) does
    /// not repeat them: each is said once per material.
    warned: HashSet<String>,
    /// The triangle budget of tessellation: the last frame's fit.
    tess_budget: tess_budget::BudgetState,
    /// Whether frames write each material's timestamps (`time_materials`).
    time_materials: bool,
    /// Added to every surface colour (`frame.limits.w`): 0, or NaN while a test injects a fault
    /// (`inject_nan`) to show that the stability verdicts catch one. Nothing a user sets reaches it.
    fault: f32,
    device: Arc<Device>,
}

/// What a material's descriptor set names from the renderer's samplers (maps, height, post, height
/// mips): `maps` in place of the renderer's maps sampler where given (a new anisotropy's).
fn material_samplers(samplers: &[Sampler; 4], maps: Option<&Sampler>) -> MaterialSamplers {
    MaterialSamplers {
        maps: maps.unwrap_or(&samplers[0]).raw,
        height: samplers[1].raw,
        height_mips: samplers[3].raw,
    }
}

impl Renderer {
    /// Loads and uploads exactly what `scene`'s plan needs. `commands` is used for uploads.
    pub fn new(
        device: &Arc<Device>,
        commands: &mut Commands,
        scene: &Scene,
        desc: &RendererDesc,
    ) -> Result<Self, RenderError> {
        let samplers = [
            Sampler::new(device, &SamplerDesc::material(scene.settings.anisotropy))?,
            Sampler::new(device, &SamplerDesc::HEIGHT)?,
            Sampler::new(device, &SamplerDesc::POST)?,
            Sampler::new(device, &SamplerDesc::HEIGHT_MIPS)?,
        ];
        let fallbacks = Fallbacks::new(device, commands)?;
        let layouts = SurfaceLayouts::new(device)?;
        let material_samplers = material_samplers(&samplers, None);
        let mut textures = TextureCache::default();
        let content = SceneGpu::new(
            device,
            commands,
            scene,
            desc.measure,
            desc.frames_in_flight,
            &layouts,
            &fallbacks,
            &material_samplers,
            &mut textures,
        )?;
        let frames = (0..desc.frames_in_flight.max(1))
            .map(|_| FrameSlot::new(device, &layouts))
            .collect::<Result<Vec<_>, _>>()?;
        let targets = SceneTargets::new(device, desc.extent, desc.measure)?;
        let post = PostChain::new(
            device,
            desc.output_format,
            desc.extent,
            targets.hdr.view,
            samplers[2].raw,
            effects_of(scene),
        )?;
        let mut renderer = Renderer {
            stats: content.stats,
            content,
            textures,
            pipelines: BTreeMap::new(),
            pipeline_use: Vec::new(),
            frames,
            post,
            targets,
            layouts,
            fallbacks,
            samplers,
            desc: *desc,
            built_from: scene.clone(),
            warned: HashSet::new(),
            tess_budget: Default::default(),
            time_materials: false,
            fault: 0.0,
            device: device.clone(),
        };
        renderer.warn_conventions();
        renderer.build_pipelines()?;
        Ok(renderer)
    }

    /// Prints, once each, the content's texture-convention warnings on stderr (like the scene
    /// loader's warnings: a `warning:` line, never the `tmtechs:` line of a failure), whichever
    /// driver renders.
    fn warn_conventions(&mut self) {
        for w in &self.content.convention_warnings {
            if self.warned.insert(w.clone()) {
                eprintln!("warning: {w}");
            }
        }
    }

    /// Builds the pipelines of the current plan that the cache lacks, then lets go of the least
    /// recently used ones beyond [`PIPELINE_CACHE`] that the plan does not use. Only a rebuild of
    /// the content builds pipelines, and the GPU is idle then (`update_scene`), so a dropped
    /// pipeline is not in use.
    fn build_pipelines(&mut self) -> Result<(), RenderError> {
        let start = Instant::now();
        let wanted = self.content.plan.pipelines();
        let mut built = false;
        for key in &wanted {
            if !self.pipelines.contains_key(key) {
                let pipeline = surface_pipeline(&self.device, &self.layouts, key)?;
                self.pipelines.insert(*key, pipeline);
                built = true;
            }
            self.pipeline_use.retain(|k| k != key);
            self.pipeline_use.push(*key);
        }
        let limit = PIPELINE_CACHE.max(wanted.len());
        while built && self.pipelines.len() > limit {
            let Some(at) = self.pipeline_use.iter().position(|k| !wanted.contains(k)) else {
                break;
            };
            let key = self.pipeline_use.remove(at);
            self.pipelines.remove(&key);
        }
        self.stats.pipeline_seconds += start.elapsed().as_secs_f64();
        Ok(())
    }

    /// Whether [`Renderer::update_scene`] with `scene` would only take new parameter values
    /// (material parameters, transforms, wireframe): then frames in flight may go on, since the
    /// next frame of each slot picks the values up. Otherwise content or post passes are replaced
    /// and the GPU must be idle first.
    pub fn updates_in_place(&self, scene: &Scene) -> bool {
        self.content_fits(scene) && self.post.effects == effects_of(scene)
    }

    /// Whether the content (its descriptor sets included) can draw `scene`: a new anisotropy is a
    /// new maps sampler, which every material's set names.
    fn content_fits(&self, scene: &Scene) -> bool {
        self.content.fits(scene, &self.built_from)
            && scene.settings.anisotropy == self.built_from.settings.anisotropy
    }

    /// Makes the renderer draw `scene` from now on: parameters are taken in place; other content
    /// (models, texture sets, maps a new technique reads, post effects) is rebuilt; missing
    /// pipelines are built once. Unless [`Renderer::updates_in_place`] says so, the GPU must be
    /// idle (the caller waits; such changes are rare and user-driven).
    pub fn update_scene(
        &mut self,
        commands: &mut Commands,
        scene: &Scene,
    ) -> Result<(), RenderError> {
        scene.check().map_err(RenderError::Scene)?;
        if self.content_fits(scene) {
            self.content.update_parameters(scene);
        } else {
            // The old content's sets name the old sampler: it is replaced after the content.
            let anisotropy = scene.settings.anisotropy;
            let maps = (anisotropy != self.built_from.settings.anisotropy)
                .then(|| Sampler::new(&self.device, &SamplerDesc::material(anisotropy)))
                .transpose()?;
            let samplers = material_samplers(&self.samplers, maps.as_ref());
            let content = SceneGpu::new(
                &self.device,
                commands,
                scene,
                self.desc.measure,
                self.desc.frames_in_flight,
                &self.layouts,
                &self.fallbacks,
                &samplers,
                &mut self.textures,
            )?;
            self.content = content;
            if let Some(maps) = maps {
                self.samplers[0] = maps;
            }
            // New meshes: the cached fit does not describe them (the warning stays given).
            self.tess_budget.forget();
            self.textures.prune();
            self.stats = self.content.stats;
            self.warn_conventions();
        }
        self.built_from = scene.clone();
        if self.post.effects != effects_of(scene) {
            self.rebuild_post()?;
        }
        self.build_pipelines()
    }

    fn rebuild_post(&mut self) -> Result<(), RenderError> {
        self.post = PostChain::new(
            &self.device,
            self.desc.output_format,
            self.desc.extent,
            self.targets.hdr.view,
            self.samplers[2].raw,
            effects_of(&self.built_from),
        )?;
        Ok(())
    }

    /// New target size (a resized window). The GPU must be idle.
    pub fn resize(&mut self, extent: vk::Extent2D) -> Result<(), RenderError> {
        self.targets = SceneTargets::new(&self.device, extent, self.desc.measure)?;
        self.desc.extent = extent;
        self.rebuild_post()
    }

    /// The plan the renderer currently draws.
    pub fn plan(&self) -> &Plan {
        &self.content.plan
    }

    /// The content the renderer currently draws: meshes, materials, textures, what was left out.
    pub fn content(&self) -> &SceneGpu {
        &self.content
    }

    /// Where the time to load the current content went (pipelines: those it had to build).
    pub fn load_stats(&self) -> LoadStats {
        self.stats
    }

    /// The surface pipelines built so far, by key.
    pub fn pipeline_keys(&self) -> impl Iterator<Item = &PipelineKey> {
        self.pipelines.keys()
    }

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

        let bg = scene.settings.background;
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
        let sets = DrawSets {
            frame: slot.set,
            materials: &material_sets,
            times: slot.materials.as_ref(),
        };
        // SAFETY: cmd is recording; every handle bound below is owned by self and outlives the
        // submission (the caller waits before dropping or re-recording).
        unsafe {
            begin_scene_rendering(device, cmd, t, bg, full, true);
            set_viewport(device, cmd, area);
            self.draw_all(device, cmd, &sets, false, left);
            device.cmd_end_rendering(cmd);
        }
        if let Some(q) = &slot.timestamps {
            q.write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 1);
        }
        if split {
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
            unsafe {
                begin_scene_rendering(device, cmd, t, bg, right, false);
                set_viewport(device, cmd, area);
                self.draw_all(device, cmd, &sets, true, right);
                device.cmd_end_rendering(cmd);
            }
        }
        if let Some(q) = &slot.statistics {
            q.end(cmd);
        }
        if let Some(q) = &slot.timestamps {
            q.write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 2);
        }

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

    /// Makes frames write each material's timestamps (the benchmark's time per material), or
    /// stops them. A split view is not timed per material.
    pub fn time_materials(&mut self, on: bool) {
        self.time_materials = on;
    }

    /// GPU milliseconds per scene material of the frame last recorded with `slot`, when timing
    /// materials; call after its submission has completed.
    pub fn material_timings(&self, slot: usize) -> Result<Option<Vec<f64>>, VkError> {
        self.frames[slot]
            .materials
            .as_ref()
            .map(|m| m.read_ms())
            .transpose()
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

    /// GPU times of the frame last recorded with `slot`; call after its submission has completed.
    pub fn timings(&self, slot: usize) -> Result<Option<PassTimings>, VkError> {
        self.frames[slot].timings()
    }

    /// Makes every surface pixel NaN from the next frame on (or not): a fault for tests of the
    /// stability suite's verdicts, which the scene checks would otherwise never let through.
    #[doc(hidden)]
    pub fn inject_nan(&mut self, on: bool) {
        self.fault = if on { f32::NAN } else { 0.0 };
    }

    /// The triangle budget's fit of the last frame recorded, if it tessellated anything.
    pub fn tess_budget(&self) -> Option<tess_budget::BudgetFit> {
        self.tess_budget.last()
    }

    /// The number of post passes recorded per frame (tone map plus the effects that are on).
    pub fn post_pass_count(&self) -> usize {
        self.post.pass_count()
    }

    /// Number of pipelines built so far (one per distinct permutation and polygon mode).
    pub fn pipeline_count(&self) -> usize {
        self.pipelines.len()
    }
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

/// Begins a render pass instance drawing into one colour attachment `view` of size `extent`.
///
/// # Safety
/// `cmd` is recording, outside a render pass instance; `view` is in COLOR_ATTACHMENT_OPTIMAL.
pub unsafe fn begin_colour_pass(
    device: &ash::Device,
    cmd: vk::CommandBuffer,
    view: vk::ImageView,
    extent: vk::Extent2D,
    load: vk::AttachmentLoadOp,
) {
    let attachment = [colour_attachment(
        view,
        load,
        vk::ClearColorValue { float32: [0.0; 4] },
    )];
    let rendering = vk::RenderingInfo::default()
        .render_area(vk::Rect2D {
            offset: vk::Offset2D::default(),
            extent,
        })
        .layer_count(1)
        .color_attachments(&attachment);
    unsafe { device.cmd_begin_rendering(cmd, &rendering) };
}

/// The post effects a scene turns on.
fn effects_of(scene: &Scene) -> PostEffects {
    PostEffects {
        fxaa: scene.settings.fxaa,
        greyscale: scene.settings.greyscale,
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

fn colour_attachment(
    view: vk::ImageView,
    load: vk::AttachmentLoadOp,
    clear: vk::ClearColorValue,
) -> vk::RenderingAttachmentInfo<'static> {
    vk::RenderingAttachmentInfo::default()
        .image_view(view)
        .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
        .load_op(load)
        .store_op(vk::AttachmentStoreOp::STORE)
        .clear_value(vk::ClearValue { color: clear })
}

/// Viewport and scissor over `area` (positive height: the projection flips y).
pub(crate) unsafe fn set_viewport(device: &ash::Device, cmd: vk::CommandBuffer, area: vk::Rect2D) {
    let viewport = vk::Viewport {
        x: area.offset.x as f32,
        y: area.offset.y as f32,
        width: area.extent.width as f32,
        height: area.extent.height as f32,
        min_depth: 0.0,
        max_depth: 1.0,
    };
    unsafe {
        device.cmd_set_viewport(cmd, 0, &[viewport]);
        device.cmd_set_scissor(cmd, 0, &[area]);
    }
}
