//! The windowed viewer: a winit event loop driving `WindowGpu` (swapchain, renderer, egui) with the
//! thesis' camera and panels. Thin: input goes to the camera controller and egui, edits go to the
//! scene, and the renderer is told when the scene changed.

pub mod auto_panel;
pub mod camera_controller;
pub mod params;
pub mod ui;
pub mod window_gpu;

use crate::formats::scene_source::{self, SceneSource};
use crate::formats::xml;
use crate::model::material::{TextureFiles, TextureSource};
use crate::model::Scene;
use crate::render::RenderError;
use crate::vk::debug::MessageCounts;
use crate::vk::swapchain::{PresentMode, Surface};
use crate::vk::{Device, DeviceDesc, Instance, InstanceDesc};
use ash::vk;
use camera_controller::MoveKeys;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;
use ui::UiState;
use window_gpu::{DrawnFrame, EguiFrame, WindowGpu};
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{KeyCode, PhysicalKey};
use winit::window::{Window, WindowId};

/// Something a script does at a given frame (`tmtechs view --at FRAME:ACTION`).
#[derive(Clone, Debug, PartialEq)]
pub enum ScriptAction {
    /// A `--set KEY=VALUE` assignment.
    Set(String),
    /// Resize the window to W x H.
    Resize(u32, u32),
    /// Load a scene or model file, as if it were dropped on the window.
    Load(PathBuf),
}

/// How often the memory log (`ViewerOptions::memory_log`) gets a line, in frames.
pub const MEMORY_LOG_EVERY: u64 = 100;

/// How often a frame copies its loop-cap hits to the host for the panel's warning (read when its
/// slot comes round again, without a wait): the copy is a full-size readback, so not every frame.
const LOOP_CAP_PROBE_EVERY: std::time::Duration = std::time::Duration::from_secs(1);

/// Anonymous resident memory of this process in bytes (`RssAnon` of Linux's
/// `/proc/self/status`; 0 elsewhere): the heaps and anonymous mappings, which a leak grows. Not the
/// pages of mapped files: lavapipe's LLVM library alone is over 100 MB of them, and they come and
/// go with the machine's memory pressure, whatever this process does.
pub fn resident_bytes() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            let line = s.lines().find(|l| l.starts_with("RssAnon:"))?;
            line.split_whitespace().nth(1)?.parse::<u64>().ok()
        })
        .map_or(0, |kib| kib * 1024)
}

/// How to run the viewer.
#[derive(Clone, Debug)]
pub struct ViewerOptions {
    pub scene: Scene,
    pub validate: bool,
    pub device: Option<String>,
    pub size: (u32, u32),
    /// Exit after this many frames.
    pub frames: Option<u64>,
    /// Save the last frame (with the panels) here.
    pub screenshot: Option<PathBuf>,
    /// Every [`MEMORY_LOG_EVERY`] frames, append `frame resident_bytes gpu_allocated_bytes
    /// pipelines rust_heap_bytes` here (resident: anonymous, [`resident_bytes`]; the Rust heap:
    /// [`crate::heap::live_bytes`]), for soak tests: memory that grows over a long run is a
    /// leak, unless it is the pipeline cache filling (the pipelines column), and the Rust heap
    /// column tells our own allocations from the driver's and the layer's.
    pub memory_log: Option<PathBuf>,
    pub script: Vec<(u64, ScriptAction)>,
    /// The file the scene came from, if it did: "measure again" tunes it (`viewer::auto_panel`).
    pub scene_file: Option<PathBuf>,
    /// The tuning file (the global `--tuning`) "measure again" writes and reads.
    pub tuning: PathBuf,
}

#[derive(thiserror::Error, Debug)]
pub enum ViewerError {
    #[error("window: {0}")]
    Window(String),
    #[error(transparent)]
    Render(#[from] RenderError),
}

impl From<crate::vk::VkError> for ViewerError {
    fn from(e: crate::vk::VkError) -> Self {
        ViewerError::Render(e.into())
    }
}

/// What a run did, for automation and tests.
#[derive(Clone, Debug, Default)]
pub struct ViewerReport {
    pub frames: u64,
    pub validation_errors: u32,
    pub validation_warnings: u32,
    pub screenshot: Option<PathBuf>,
    /// Scene changes handed to the renderer (panel edits, script actions, dropped files).
    pub scene_updates: u64,
    /// Device wait-idle calls those updates made: only changes that replace GPU content wait;
    /// parameter changes keep the frames in flight.
    pub scene_update_waits: u64,
}

/// Opens the window and runs until it is closed (or `frames` have been drawn).
pub fn run(options: ViewerOptions) -> Result<ViewerReport, ViewerError> {
    let event_loop = EventLoop::new().map_err(|e| ViewerError::Window(e.to_string()))?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let mut ui = UiState::new(options.scene.clone(), PresentMode::Fifo);
    ui.retune = auto_panel::Retune::new(
        options.scene_file.clone(),
        options.tuning.clone(),
        options.device.clone(),
    );
    let mut app = Viewer {
        ui,
        options,
        window: None,
        gpu: None,
        egui: None,
        counts: None,
        keys: MoveKeys::default(),
        dragging: false,
        last_cursor: None,
        last_frame: Instant::now(),
        last_probe: Instant::now(),
        frames: 0,
        error: None,
        screenshots_taken: 0,
        screenshot_key: false,
        scene_updates: 0,
        scene_update_waits: 0,
    };
    event_loop
        .run_app(&mut app)
        .map_err(|e| ViewerError::Window(e.to_string()))?;
    // Tear down in order (GPU state before the window), then read the validation counts.
    app.gpu = None;
    app.window = None;
    if let Some(e) = app.error.take() {
        return Err(e);
    }
    let counts = app.counts.take();
    Ok(ViewerReport {
        frames: app.frames,
        validation_errors: counts.as_ref().map_or(0, |c| c.errors()),
        validation_warnings: counts.as_ref().map_or(0, |c| c.warnings()),
        screenshot: app.options.screenshot.clone(),
        scene_updates: app.scene_updates,
        scene_update_waits: app.scene_update_waits,
    })
}

struct Viewer {
    options: ViewerOptions,
    ui: UiState,
    // Drop order: GPU state, then egui's window state, then the window.
    gpu: Option<WindowGpu>,
    egui: Option<(egui::Context, egui_winit::State)>,
    window: Option<Arc<Window>>,
    counts: Option<Arc<MessageCounts>>,
    keys: MoveKeys,
    dragging: bool,
    last_cursor: Option<(f64, f64)>,
    last_frame: Instant,
    /// When the loop-cap hits were last read back (`LOOP_CAP_PROBE_EVERY`).
    last_probe: Instant,
    frames: u64,
    error: Option<ViewerError>,
    screenshots_taken: u32,
    screenshot_key: bool,
    scene_updates: u64,
    scene_update_waits: u64,
}

impl Viewer {
    fn start(&mut self, event_loop: &ActiveEventLoop) -> Result<(), ViewerError> {
        let (w, h) = self.options.size;
        let attributes = Window::default_attributes()
            .with_title("tmtechs")
            .with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| ViewerError::Window(e.to_string()))?,
        );
        let mut instance_desc = InstanceDesc::headless(self.options.validate);
        instance_desc.extensions = Surface::required_extensions(event_loop)?;
        let instance = Instance::new(&instance_desc)?;
        self.counts = instance.validation_counts();
        let surface = Surface::new(&instance, window.as_ref())?;
        let device = Device::new(
            instance,
            &DeviceDesc {
                name_filter: self.options.device.clone(),
                extensions: vec![ash::khr::swapchain::NAME],
            },
        )?;
        let size = window.inner_size();
        let gpu = WindowGpu::new(
            &device,
            surface,
            (size.width, size.height),
            &self.ui.scene,
            self.ui.present_mode,
        )?;
        let ctx = egui::Context::default();
        let max_texture = device.physical.limits.max_image_dimension2_d as usize;
        let state = egui_winit::State::new(
            ctx.clone(),
            egui::ViewportId::ROOT,
            event_loop,
            Some(window.scale_factor() as f32),
            None,
            Some(max_texture),
        );
        self.egui = Some((ctx, state));
        self.gpu = Some(gpu);
        self.window = Some(window);
        Ok(())
    }

    fn fail(&mut self, event_loop: &ActiveEventLoop, e: ViewerError) {
        self.error = Some(e);
        event_loop.exit();
    }

    /// Runs the script's actions due at this frame.
    fn run_script(&mut self) {
        let due: Vec<ScriptAction> = self
            .options
            .script
            .iter()
            .filter(|(f, _)| *f == self.frames)
            .map(|(_, a)| a.clone())
            .collect();
        for action in due {
            match action {
                ScriptAction::Set(assignment) => {
                    let mut actions = ui::UiActions::default();
                    self.ui.set(&assignment, &mut actions);
                    if actions.scene_changed {
                        self.scene_changed();
                    }
                }
                ScriptAction::Resize(w, h) => {
                    if let Some(window) = &self.window {
                        let _ = window.request_inner_size(winit::dpi::PhysicalSize::new(w, h));
                    }
                }
                ScriptAction::Load(path) => self.load_scene(path),
            }
        }
    }

    /// Hands the edited scene to the renderer; `false` (and the reason on the panel) when it
    /// cannot draw it, e.g. a texture that fails to load: the renderer keeps the last good one.
    fn scene_changed(&mut self) -> bool {
        if let Some(gpu) = &mut self.gpu {
            let waits_before = gpu.device.wait_idle_calls();
            if let Err(e) = gpu.update_scene(&self.ui.scene) {
                self.ui.message = Some(e.to_string());
                return false;
            }
            self.scene_updates += 1;
            self.scene_update_waits += gpu.device.wait_idle_calls() - waits_before;
        }
        true
    }

    /// Loads a scene (or model) file; one the renderer cannot draw (too large for the device,
    /// a map that fails to load) leaves the previous scene, its panels and camera as they were.
    fn load_scene(&mut self, path: PathBuf) {
        match scene_source::load(SceneSource::File(&path)) {
            Ok(scene) => {
                let controller = camera_controller::CameraController::new(&scene.camera);
                let previous = std::mem::replace(&mut self.ui.scene, scene);
                let previous_controller = std::mem::replace(&mut self.ui.controller, controller);
                if self.scene_changed() {
                    self.ui.retune.scene_file = Some(path);
                } else {
                    self.ui.scene = previous;
                    self.ui.controller = previous_controller;
                }
            }
            Err(e) => self.ui.message = Some(e),
        }
    }

    /// An image dropped onto the window becomes the first material's colour map.
    fn load_image(&mut self, path: PathBuf) {
        let Some(material) = self.ui.scene.materials.first_mut() else {
            return;
        };
        let mut files = match &material.textures {
            TextureSource::Files(f) => f.clone(),
            TextureSource::Generated { .. } => TextureFiles::default(),
        };
        files.colour = Some(path);
        material.textures = TextureSource::Files(files);
        self.scene_changed();
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) {
        let (Some(window), Some(gpu), Some((ctx, egui_state))) =
            (self.window.clone(), self.gpu.as_mut(), self.egui.as_mut())
        else {
            return;
        };
        let now = Instant::now();
        let dt = now.duration_since(self.last_frame).as_secs_f32();
        self.last_frame = now;

        let raw_input = egui_state.take_egui_input(&window);
        let ui_state = &mut self.ui;
        let mut actions = ui::UiActions::default();
        let output = ctx.run_ui(raw_input, |ui| actions = ui::draw(ui, ui_state));
        egui_state.handle_platform_output(&window, output.platform_output);
        let primitives = ctx.tessellate(output.shapes, output.pixels_per_point);
        let egui_frame = EguiFrame {
            primitives,
            textures_delta: output.textures_delta,
            pixels_per_point: output.pixels_per_point,
        };

        if actions.present_mode_changed {
            gpu.present_mode = self.ui.present_mode;
            gpu.invalidate();
        }
        if actions.scene_changed {
            self.scene_changed();
        }
        if let Some(path) = actions.load_scene {
            self.load_scene(path);
        }
        self.run_script();

        self.ui.controller.update(self.keys, dt);
        let mut scene = self.ui.scene.clone();
        scene.camera = self.ui.controller.camera(&self.ui.scene.camera);

        let last = self.options.frames.is_some_and(|n| self.frames + 1 >= n);
        let screenshot = actions.screenshot
            || std::mem::take(&mut self.screenshot_key)
            || (last && self.options.screenshot.is_some());
        let size = window.inner_size();
        let area = scene_area(
            actions.scene_area,
            egui_frame.pixels_per_point,
            (size.width, size.height),
        );
        let Some(gpu) = self.gpu.as_mut() else {
            return;
        };
        let probe = now.duration_since(self.last_probe) >= LOOP_CAP_PROBE_EVERY;
        if probe {
            self.last_probe = now;
        }
        match gpu.draw(
            (size.width, size.height),
            area,
            &scene,
            egui_frame,
            screenshot,
            probe,
        ) {
            Ok(drawn) => {
                if let Err(e) = self.show_drawn(drawn, dt, last) {
                    return self.fail(event_loop, e);
                }
            }
            Err(e) => return self.fail(event_loop, e.into()),
        }
        self.frames += 1;
        if self.frames.is_multiple_of(MEMORY_LOG_EVERY) {
            if let Err(e) = self.log_memory() {
                return self.fail(event_loop, e);
            }
        }
        if self.options.frames.is_some_and(|n| self.frames >= n) {
            event_loop.exit();
        }
    }

    /// Hands a drawn frame's timings, triangle budget and loop-cap shares to the panel, and saves
    /// its screenshot, if it took one: to `--screenshot` on the `last` frame, numbered otherwise.
    fn show_drawn(&mut self, drawn: DrawnFrame, dt: f32, last: bool) -> Result<(), ViewerError> {
        self.ui.record_times(drawn.timings, dt * 1000.0);
        self.ui.tess_budget = drawn.tess_budget;
        if let Some(caps) = drawn.loop_caps {
            self.ui.loop_caps = caps;
        }
        if let Some((w, h, pixels)) = drawn.screenshot {
            let path = match (&self.options.screenshot, last) {
                (Some(p), true) => p.clone(),
                _ => {
                    self.screenshots_taken += 1;
                    PathBuf::from(format!("tmtechs-screenshot-{}.png", self.screenshots_taken))
                }
            };
            match image::save_buffer(&path, &pixels, w, h, image::ColorType::Rgba8) {
                Ok(()) => self.ui.message = Some(format!("saved {}", path.display())),
                Err(e) => {
                    return Err(ViewerError::Window(format!(
                        "cannot write {}: {e}",
                        path.display()
                    )));
                }
            }
        }
        Ok(())
    }

    /// Appends a line to the memory log (`ViewerOptions::memory_log`), where there is one.
    fn log_memory(&self) -> Result<(), ViewerError> {
        if let (Some(log), Some(gpu)) = (&self.options.memory_log, &self.gpu) {
            let line = format!(
                "{} {} {} {} {}\n",
                self.frames,
                resident_bytes(),
                gpu.device.allocated_bytes(),
                gpu.renderer.pipeline_count(),
                crate::heap::live_bytes()
            );
            let written = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(log)
                .and_then(|mut f| std::io::Write::write_all(&mut f, line.as_bytes()));
            if let Err(e) = written {
                return Err(ViewerError::Window(format!(
                    "cannot write {}: {e}",
                    log.display()
                )));
            }
        }
        Ok(())
    }

    fn key(&mut self, code: KeyCode, pressed: bool) {
        let k = &mut self.keys;
        match code {
            KeyCode::KeyW | KeyCode::ArrowUp => k.forward = pressed,
            KeyCode::KeyS | KeyCode::ArrowDown => k.back = pressed,
            KeyCode::KeyA | KeyCode::ArrowLeft => k.left = pressed,
            KeyCode::KeyD | KeyCode::ArrowRight => k.right = pressed,
            KeyCode::KeyE => k.up = pressed,
            KeyCode::KeyQ => k.down = pressed,
            KeyCode::ShiftLeft | KeyCode::ShiftRight => k.fast = pressed,
            KeyCode::KeyR if pressed => self.ui.controller.reset(),
            KeyCode::F1 if pressed => self.ui.show_help = !self.ui.show_help,
            KeyCode::F12 if pressed => self.screenshot_key = true,
            _ => {}
        }
    }
}

/// The window's pixels beside the panel: egui's `area` (points) scaled and rounded to whole
/// pixels, the whole window if egui did not say. The renderer keeps it inside the image.
fn scene_area(area: Option<egui::Rect>, pixels_per_point: f32, size: (u32, u32)) -> vk::Rect2D {
    let whole = vk::Rect2D::default().extent(vk::Extent2D {
        width: size.0,
        height: size.1,
    });
    let Some(area) = area else {
        return whole;
    };
    let px = |v: f32| (v * pixels_per_point).round().max(0.0) as u32;
    let (x0, y0) = (px(area.min.x).min(size.0), px(area.min.y).min(size.1));
    let (x1, y1) = (px(area.max.x).min(size.0), px(area.max.y).min(size.1));
    vk::Rect2D {
        offset: vk::Offset2D {
            x: x0 as i32,
            y: y0 as i32,
        },
        extent: vk::Extent2D {
            width: x1.saturating_sub(x0),
            height: y1.saturating_sub(y0),
        },
    }
}

impl ApplicationHandler for Viewer {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_none() {
            if let Err(e) = self.start(event_loop) {
                self.fail(event_loop, e);
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let consumed = match (&self.window, &mut self.egui) {
            (Some(window), Some((_, state))) => state.on_window_event(window, &event).consumed,
            _ => false,
        };
        let egui_wants_pointer = self
            .egui
            .as_ref()
            .is_some_and(|(ctx, _)| ctx.egui_wants_pointer_input());
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::RedrawRequested => self.redraw(event_loop),
            WindowEvent::KeyboardInput { event, .. } if !consumed => {
                if let PhysicalKey::Code(code) = event.physical_key {
                    self.key(code, event.state == ElementState::Pressed);
                }
            }
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Left,
                ..
            } => {
                self.dragging = state == ElementState::Pressed && !egui_wants_pointer;
            }
            WindowEvent::CursorMoved { position, .. } => {
                if let (true, Some((x, y))) = (self.dragging, self.last_cursor) {
                    self.ui
                        .controller
                        .drag((position.x - x) as f32, (position.y - y) as f32);
                }
                self.last_cursor = Some((position.x, position.y));
            }
            WindowEvent::MouseWheel { delta, .. } if !consumed => {
                let notches = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
                self.ui.controller.wheel(notches);
            }
            WindowEvent::DroppedFile(path) => {
                // Scene files and model files (OBJ, glTF: drawn as a scene of their own).
                let is_scene = xml::is_model_file(&path)
                    || path
                        .extension()
                        .is_some_and(|e| e.eq_ignore_ascii_case("xml"));
                if is_scene {
                    self.load_scene(path);
                } else {
                    self.load_image(path);
                }
            }
            _ => {}
        }
    }

    fn about_to_wait(&mut self, _event_loop: &ActiveEventLoop) {
        if let Some(window) = &self.window {
            window.request_redraw();
        }
    }
}
