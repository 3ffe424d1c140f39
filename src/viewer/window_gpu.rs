//! Everything the viewer's window needs on the GPU: surface, swapchain, frames in flight (a command
//! buffer with its fence and an "image acquired" semaphore each), the renderer drawing into the
//! swapchain image, and egui's renderer drawing the panels on top.

use crate::model::Scene;
use crate::render::targets::{MeasureReadback, SceneTargets};
use crate::render::tess_budget::BudgetFit;
use crate::render::{PassTimings, RenderError, RenderTarget, Renderer, RendererDesc};
use crate::vk::barrier::{state, transition, ImageTransition};
use crate::vk::swapchain::{Acquired, PresentMode, Surface, Swapchain};
use crate::vk::{Buffer, BufferDesc, Commands, Device, VkError, VkResultExt};
use ash::vk;
use std::collections::BTreeMap;
use std::sync::Arc;

/// Frames the CPU may record ahead of the GPU.
pub const FRAMES_IN_FLIGHT: usize = 2;

/// Owns a semaphore.
struct Semaphore {
    device: Arc<Device>,
    raw: vk::Semaphore,
}

impl Semaphore {
    fn new(device: &Arc<Device>) -> Result<Self, VkError> {
        let raw = unsafe {
            device
                .raw
                .create_semaphore(&vk::SemaphoreCreateInfo::default(), None)
        }
        .call("vkCreateSemaphore")?;
        Ok(Semaphore {
            device: device.clone(),
            raw,
        })
    }
}

impl Drop for Semaphore {
    fn drop(&mut self) {
        unsafe { self.device.raw.destroy_semaphore(self.raw, None) };
    }
}

struct FrameInFlight {
    commands: Commands,
    acquired: Semaphore,
    /// Whether the slot has been submitted at least once (its queries hold results).
    used: bool,
}

/// What one drawn frame produced.
pub struct DrawnFrame {
    /// GPU times of the frame that last used this slot, now finished.
    pub timings: Option<PassTimings>,
    /// The tessellation triangle budget's fit of the frame just recorded, if it tessellates.
    pub tess_budget: Option<BudgetFit>,
    /// RGBA8 pixels of the window, when a screenshot was asked for.
    pub screenshot: Option<(u32, u32, Vec<u8>)>,
    /// Per scene material, the share of its pixels whose loops stopped at their cap, from the
    /// frame that last probed (`probe_loop_caps`), once its slot's fence has signalled.
    pub loop_caps: Option<BTreeMap<u32, f64>>,
}

pub struct WindowGpu {
    // Drop order: egui's renderer (it shares the allocator) and everything using the swapchain
    // first, the surface after the swapchain, the device last.
    egui: egui_ash_renderer::Renderer<egui_ash_renderer::allocator::GpuAllocator>,
    pub renderer: Renderer,
    frames: Vec<FrameInFlight>,
    upload: Commands,
    pub swapchain: Swapchain,
    surface: Surface,
    frame_index: usize,
    pub present_mode: PresentMode,
    needs_recreate: bool,
    /// egui textures to free once no frame in flight uses them.
    pending_frees: Vec<egui::TextureId>,
    /// Where the loop-cap probe copies the measurement (kept: a new one each second, or at each
    /// resize, made the soak's resident memory climb), remade only when the targets outgrow it.
    measure_readback: Option<MeasureReadback>,
    /// The frame slot whose frame copies the measurement into `measure_readback`: read when that
    /// slot's fence is next waited on, so the probe never stalls the frames in flight.
    probe_slot: Option<usize>,
    pub device: Arc<Device>,
}

impl WindowGpu {
    pub fn new(
        device: &Arc<Device>,
        surface: Surface,
        size: (u32, u32),
        scene: &Scene,
        present_mode: PresentMode,
    ) -> Result<Self, RenderError> {
        let swapchain = Swapchain::new(device, &surface, size, present_mode, None)?;
        let mut upload = Commands::new(device)?;
        let renderer = Renderer::new(
            device,
            &mut upload,
            scene,
            &RendererDesc {
                extent: swapchain.extent,
                output_format: swapchain.format,
                // The measurement attachments carry each pixel's loop-cap hits, which the panel
                // warns about (`probe_loop_caps`).
                measure: true,
                frames_in_flight: FRAMES_IN_FLIGHT,
            },
        )?;
        let frames = (0..FRAMES_IN_FLIGHT)
            .map(|_| {
                Ok(FrameInFlight {
                    commands: Commands::new(device)?,
                    acquired: Semaphore::new(device)?,
                    used: false,
                })
            })
            .collect::<Result<Vec<_>, VkError>>()?;
        let egui = egui_renderer(device, swapchain.format)?;
        let mut gpu = WindowGpu {
            egui,
            renderer,
            frames,
            upload,
            swapchain,
            surface,
            frame_index: 0,
            present_mode,
            needs_recreate: false,
            pending_frees: Vec::new(),
            measure_readback: None,
            probe_slot: None,
            device: device.clone(),
        };
        gpu.fit_measure_readback()?;
        Ok(gpu)
    }

    /// Makes the renderer draw `scene` from now on. A change of parameters only (a slider) keeps
    /// the frames in flight going; one that replaces GPU content waits for the GPU first.
    pub fn update_scene(&mut self, scene: &Scene) -> Result<(), RenderError> {
        if !self.renderer.updates_in_place(scene) {
            self.device.wait_idle()?;
        }
        self.renderer.update_scene(&mut self.upload, scene)
    }

    /// Asks for a new swapchain (window resized, vsync changed).
    pub fn invalidate(&mut self) {
        self.needs_recreate = true;
    }

    fn recreate(&mut self, size: (u32, u32)) -> Result<(), RenderError> {
        self.device.wait_idle()?;
        let swapchain = Swapchain::new(
            &self.device,
            &self.surface,
            size,
            self.present_mode,
            Some(&self.swapchain),
        )?;
        if swapchain.format != self.swapchain.format {
            self.egui = egui_renderer(&self.device, swapchain.format)?;
        }
        self.swapchain = swapchain;
        self.renderer.resize(self.swapchain.extent)?;
        self.fit_measure_readback()?;
        self.needs_recreate = false;
        Ok(())
    }

    /// A readback for the loop-cap probe that holds the current targets: made when they outgrow
    /// the one kept (at a resize, so the largest size visited sets it), never shrunk.
    fn fit_measure_readback(&mut self) -> Result<(), RenderError> {
        let targets = &self.renderer.targets;
        if !self
            .measure_readback
            .as_ref()
            .is_some_and(|r| r.fits(targets))
        {
            self.measure_readback = None;
            self.measure_readback = targets.measure_readback()?;
        }
        // The GPU is idle here (a resize waits), and a copy of the old size is not worth reading.
        self.probe_slot = None;
        Ok(())
    }

    /// Draws one frame: the scene in `area` (the window beside the panel, in pixels), then
    /// egui's `primitives` on top, and presents it. `size` is the window's inner size; a zero size
    /// (minimised) draws nothing.
    pub fn draw(
        &mut self,
        size: (u32, u32),
        area: vk::Rect2D,
        scene: &Scene,
        egui_output: EguiFrame,
        screenshot: bool,
        probe_loop_caps: bool,
    ) -> Result<DrawnFrame, RenderError> {
        let mut egui_output = egui_output;
        self.upload_egui_textures(&mut egui_output.textures_delta)?;
        let mut drawn = DrawnFrame {
            timings: None,
            tess_budget: None,
            screenshot: None,
            loop_caps: None,
        };
        if size.0 == 0 || size.1 == 0 {
            return Ok(drawn);
        }
        if self.needs_recreate
            || (size.0, size.1) != (self.swapchain.extent.width, self.swapchain.extent.height)
        {
            self.recreate(size)?;
        }
        let slot = self.frame_index % FRAMES_IN_FLIGHT;
        self.read_finished_slot(slot, &mut drawn)?;
        let index = match self.swapchain.acquire(self.frames[slot].acquired.raw)? {
            Acquired::Image(i) => i,
            Acquired::OutOfDate => {
                self.needs_recreate = true;
                return Ok(drawn);
            }
        };

        let image = self.swapchain.images[index as usize];
        let view = self.swapchain.views[index as usize];
        let extent = self.swapchain.extent;
        let readback = if screenshot && self.swapchain.transfer_src {
            let size = extent.width as u64 * extent.height as u64 * 4;
            Some(Buffer::new(
                &self.device,
                &BufferDesc::readback(size, "screenshot"),
            )?)
        } else {
            None
        };
        let target = RenderTarget {
            image,
            view,
            extent,
            area,
            before: state::UNDEFINED,
            after: state::COLOUR_ATTACHMENT,
        };
        let cmd = self.frames[slot].commands.begin()?;
        self.renderer.record(cmd, slot, scene, &target);
        if probe_loop_caps && self.probe_slot.is_none() {
            let targets = &self.renderer.targets;
            if let Some(readback) = self.measure_readback.as_ref().filter(|r| r.fits(targets)) {
                targets.record_measure_copy(cmd, readback);
                self.probe_slot = Some(slot);
            }
        }
        self.record_panels(cmd, &target, &egui_output)?;
        self.record_before_present(cmd, &target, readback.as_ref());
        self.submit_and_present(slot, index)?;
        self.free_pending_textures()?;
        if let Some(buffer) = readback {
            drawn.screenshot = Some(self.read_screenshot(slot, &buffer, extent)?);
        }
        Ok(drawn)
    }

    /// Uploads egui's new and changed textures and keeps the freed ones for
    /// `free_pending_textures`.
    fn upload_egui_textures(
        &mut self,
        textures: &mut egui::TexturesDelta,
    ) -> Result<(), RenderError> {
        // egui's new and changed textures are uploaded whether or not this frame is drawn (its
        // uploads wait for the queue, so frames in flight are not disturbed); freed ones wait
        // until the frame is done with them.
        for (id, deltas) in textures.set.drain() {
            for delta in deltas {
                self.egui
                    .set_texture(self.device.queue, self.upload.pool(), id, &delta)
                    .map_err(|e| RenderError::Scene(format!("egui texture upload: {e}")))?;
            }
        }
        self.pending_frees.extend(textures.free.drain());
        Ok(())
    }

    /// Waits for the frame slot's last frame and reads what it produced: its pass timings, the
    /// loop-cap shares when that frame probed them, and the triangle budget's fit.
    fn read_finished_slot(
        &mut self,
        slot: usize,
        drawn: &mut DrawnFrame,
    ) -> Result<(), RenderError> {
        self.frames[slot].commands.wait()?;
        if self.frames[slot].used {
            drawn.timings = self.renderer.timings(slot)?;
        }
        if self.probe_slot == Some(slot) {
            self.probe_slot = None;
            let targets = &self.renderer.targets;
            if let Some(readback) = self.measure_readback.as_ref().filter(|r| r.fits(targets)) {
                drawn.loop_caps = Some(SceneTargets::loop_cap_shares(readback.measured(targets)));
            }
        }
        drawn.tess_budget = self.renderer.tess_budget();
        Ok(())
    }

    /// Records egui's panels in a colour pass that loads the scene the renderer drew.
    fn record_panels(
        &mut self,
        cmd: vk::CommandBuffer,
        target: &RenderTarget,
        egui_output: &EguiFrame,
    ) -> Result<(), RenderError> {
        let raw = &self.device.raw;
        // SAFETY: the renderer left the image a colour attachment; egui draws over the scene.
        unsafe {
            crate::render::begin_colour_pass(
                raw,
                cmd,
                target.view,
                target.extent,
                vk::AttachmentLoadOp::LOAD,
            )
        };
        self.egui
            .cmd_draw(
                cmd,
                target.extent,
                egui_output.pixels_per_point,
                &egui_output.primitives,
            )
            .map_err(|e| RenderError::Scene(format!("egui draw: {e}")))?;
        unsafe { raw.cmd_end_rendering(cmd) };
        Ok(())
    }

    /// Records the screenshot's copy into `readback`, when there is one, and the image's
    /// transition to presentation.
    fn record_before_present(
        &self,
        cmd: vk::CommandBuffer,
        target: &RenderTarget,
        readback: Option<&Buffer>,
    ) {
        let raw = &self.device.raw;
        let image = target.image;
        // A screenshot copies the finished image (panels included) out before presenting it.
        let mut before_present = state::COLOUR_ATTACHMENT;
        if let Some(buffer) = readback {
            transition(
                raw,
                cmd,
                &[ImageTransition::colour(
                    image,
                    before_present,
                    state::TRANSFER_SRC,
                )],
            );
            crate::vk::image::copy_to_buffer(raw, cmd, image, target.extent, buffer.raw);
            before_present = state::TRANSFER_SRC;
        }
        transition(
            raw,
            cmd,
            &[ImageTransition::colour(
                image,
                before_present,
                state::PRESENT,
            )],
        );
    }

    /// Submits the frame slot's commands (waiting for the image, signalling its "rendered"
    /// semaphore) and presents swapchain image `index`.
    fn submit_and_present(&mut self, slot: usize, index: u32) -> Result<(), RenderError> {
        let frame = &mut self.frames[slot];
        frame.commands.submit(
            &[(
                frame.acquired.raw,
                vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT,
            )],
            &[self.swapchain.rendered[index as usize]],
        )?;
        frame.used = true;
        if self.swapchain.present(index)? {
            self.needs_recreate = true;
        }
        self.frame_index += 1;
        Ok(())
    }

    /// Frees the egui textures kept since their frame, once the GPU is idle.
    fn free_pending_textures(&mut self) -> Result<(), RenderError> {
        if !self.pending_frees.is_empty() {
            // Frames in flight may still sample them.
            self.device.wait_idle()?;
            for id in std::mem::take(&mut self.pending_frees) {
                self.egui
                    .free_texture(id)
                    .map_err(|e| RenderError::Scene(format!("egui texture free: {e}")))?;
            }
        }
        Ok(())
    }

    /// Waits for the frame slot and reads the screenshot's RGBA8 pixels out of `buffer`,
    /// swapping red and blue where the swapchain is BGRA.
    fn read_screenshot(
        &mut self,
        slot: usize,
        buffer: &Buffer,
        extent: vk::Extent2D,
    ) -> Result<(u32, u32, Vec<u8>), RenderError> {
        self.frames[slot].commands.wait()?;
        let bgra = matches!(
            self.swapchain.format,
            vk::Format::B8G8R8A8_SRGB | vk::Format::B8G8R8A8_UNORM
        );
        let mut pixels = buffer.mapped().to_vec();
        if bgra {
            for p in pixels.chunks_exact_mut(4) {
                p.swap(0, 2);
            }
        }
        Ok((extent.width, extent.height, pixels))
    }
}

impl Drop for WindowGpu {
    fn drop(&mut self) {
        let _ = self.device.wait_idle();
    }
}

/// egui's output of one frame, tessellated.
pub struct EguiFrame {
    pub primitives: Vec<egui::ClippedPrimitive>,
    pub textures_delta: egui::TexturesDelta,
    pub pixels_per_point: f32,
}

fn egui_renderer(
    device: &Arc<Device>,
    format: vk::Format,
) -> Result<egui_ash_renderer::Renderer<egui_ash_renderer::allocator::GpuAllocator>, RenderError> {
    egui_ash_renderer::Renderer::with_gpu_allocator(
        device.allocator(),
        device.raw.clone(),
        egui_ash_renderer::RenderMode::DynamicRendering(egui_ash_renderer::DynamicRendering {
            color_attachment_format: format,
            depth_attachment_format: None,
            stencil_attachment_format: None,
        }),
        egui_ash_renderer::Options {
            in_flight_frames: FRAMES_IN_FLIGHT,
            enable_depth_test: false,
            enable_depth_write: false,
            srgb_framebuffer: matches!(
                format,
                vk::Format::B8G8R8A8_SRGB | vk::Format::R8G8B8A8_SRGB
            ),
        },
    )
    .map_err(|e| RenderError::Scene(format!("egui renderer: {e}")))
}
