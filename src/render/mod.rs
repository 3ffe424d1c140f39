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
mod record;
pub mod scene_gpu;
pub mod targets;
pub mod tess_budget;
pub mod textures;
pub mod uniforms;

use crate::formats::image::TextureError;
use crate::model::Scene;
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
    samplers: [Sampler; 5],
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
/// mips, texels): `maps` in place of the renderer's maps sampler where given (a new anisotropy's).
fn material_samplers(samplers: &[Sampler; 5], maps: Option<&Sampler>) -> MaterialSamplers {
    MaterialSamplers {
        maps: maps.unwrap_or(&samplers[0]).raw,
        height: samplers[1].raw,
        height_mips: samplers[3].raw,
        texels: samplers[4].raw,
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
            Sampler::new(device, &SamplerDesc::TEXELS)?,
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
