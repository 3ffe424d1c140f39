//! The viewer's panels (egui): the thesis' menus (main, material, lights, model, camera, settings,
//! scene) plus live GPU times and a frame-time graph. Every edit goes through `params::apply` or
//! `overrides::apply` on the scene, by the names `--set` uses.

use crate::formats::{overrides, presets};
use crate::model::generated_sets;
use crate::model::light::{Light, LightKind, MAX_LIGHTS};
use crate::model::material::Material;
use crate::model::shape::Shape;
use crate::model::{Geometry, Scene, MAX_ANISOTROPY};
use crate::permutation::Technique;
use crate::render::tess_budget::BudgetFit;
use crate::render::PassTimings;
use crate::viewer::auto_panel::{self, Retune};
use crate::viewer::camera_controller::CameraController;
use crate::viewer::params::{self, Kind, Widget};
use crate::vk::swapchain::PresentMode;
use glam::Vec3;
use std::collections::{BTreeMap, VecDeque};

/// Frame times kept for the graph.
const GRAPH_FRAMES: usize = 240;

/// What the panels show and edit.
pub struct UiState {
    pub scene: Scene,
    pub controller: CameraController,
    pub present_mode: PresentMode,
    pub show_help: bool,
    pub scene_path: String,
    /// The last error or notice, shown at the top of the panel.
    pub message: Option<String>,
    /// Per material, the map paths being typed (colour, normal, height, specular, AO).
    pub map_paths: Vec<[String; 5]>,
    /// Exponentially smoothed GPU times.
    pub gpu: PassTimings,
    pub frame_ms: VecDeque<f32>,
    /// The tessellation triangle budget's fit of the last frame, if it tessellated.
    pub tess_budget: Option<BudgetFit>,
    /// Per scene material, the share of its pixels whose loops stopped at their cap, as last read
    /// back (`viewer::LOOP_CAP_PROBE_EVERY`).
    pub loop_caps: BTreeMap<u32, f64>,
    /// "Measure again" of `auto` materials: the scene file, the tuning file, a run under way.
    pub retune: Retune,
}

/// What the panels asked for this frame.
#[derive(Default)]
pub struct UiActions {
    /// The scene's content or parameters changed (the renderer must update).
    pub scene_changed: bool,
    pub present_mode_changed: bool,
    pub screenshot: bool,
    /// Load this scene file.
    pub load_scene: Option<std::path::PathBuf>,
    /// The window area beside the panel, in egui points: where the scene is drawn.
    pub scene_area: Option<egui::Rect>,
}

impl UiState {
    pub fn new(scene: Scene, present_mode: PresentMode) -> Self {
        UiState {
            controller: CameraController::new(&scene.camera),
            scene,
            present_mode,
            show_help: false,
            scene_path: String::new(),
            message: None,
            map_paths: Vec::new(),
            gpu: PassTimings::default(),
            frame_ms: VecDeque::new(),
            tess_budget: None,
            loop_caps: BTreeMap::new(),
            retune: Retune::default(),
        }
    }

    /// Folds one frame's GPU times and CPU frame time into the smoothed values and the graph.
    pub fn record_times(&mut self, timings: Option<PassTimings>, frame_ms: f32) {
        if let Some(t) = timings {
            let k = 0.1;
            self.gpu.scene_ms += (t.scene_ms - self.gpu.scene_ms) * k;
            self.gpu.post_ms += (t.post_ms - self.gpu.post_ms) * k;
            for (smooth, now) in self.gpu.halves_ms.iter_mut().zip(t.halves_ms) {
                *smooth += (now - *smooth) * k;
            }
            self.gpu.fragments = t.fragments;
            self.gpu.primitives = t.primitives;
        }
        self.frame_ms.push_back(frame_ms);
        while self.frame_ms.len() > GRAPH_FRAMES {
            self.frame_ms.pop_front();
        }
    }

    /// Applies a `--set` assignment if the scene it makes is valid; otherwise keeps the scene
    /// and shows why.
    pub fn set(&mut self, assignment: &str, actions: &mut UiActions) {
        let mut scene = self.scene.clone();
        let result = overrides::apply(&mut scene, assignment).and_then(|()| scene.check());
        self.commit(scene, result, actions);
    }

    fn set_param(&mut self, object: &str, widget: &Widget, value: f32, actions: &mut UiActions) {
        let mut scene = self.scene.clone();
        let result = params::apply(&mut scene, object, widget, value).and_then(|()| scene.check());
        self.commit(scene, result, actions);
    }

    fn commit(&mut self, mut scene: Scene, result: Result<(), String>, actions: &mut UiActions) {
        match result {
            Ok(()) => {
                params::rechoose_auto(&mut scene);
                self.scene = scene;
                actions.scene_changed = true;
            }
            Err(e) => self.message = Some(e),
        }
    }
}

/// Draws every panel into `ui`; returns what the user asked for.
pub fn draw(ui: &mut egui::Ui, state: &mut UiState) -> UiActions {
    let mut actions = UiActions::default();
    actions.scene_changed |=
        auto_panel::poll(&mut state.retune, &mut state.scene, &mut state.message);
    egui::Panel::left("tmtechs panels")
        .default_size(300.0)
        .max_size(360.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                if let Some(message) = state.message.clone() {
                    ui.horizontal(|ui| {
                        ui.colored_label(egui::Color32::from_rgb(255, 120, 80), &message);
                        if ui.small_button("x").clicked() {
                            state.message = None;
                        }
                    });
                }
                main_section(ui, state, &mut actions);
                timing_section(ui, state);
                material_section(ui, state, &mut actions);
                light_section(ui, state, &mut actions);
                model_section(ui, state, &mut actions);
                camera_section(ui, state);
                settings_section(ui, state, &mut actions);
                scene_section(ui, state, &mut actions);
            });
        });
    // What the panel leaves of the window.
    actions.scene_area = Some(ui.available_rect_before_wrap());
    let ctx = ui.ctx().clone();
    egui::Window::new("Help")
        .open(&mut state.show_help)
        .default_width(420.0)
        .show(&ctx, help);
    actions
}

fn main_section(ui: &mut egui::Ui, state: &mut UiState, actions: &mut UiActions) {
    ui.heading("tmtechs");
    ui.horizontal(|ui| {
        egui::ComboBox::from_label("preset")
            .selected_text("choose")
            .show_ui(ui, |ui| {
                for p in presets::list() {
                    if ui.selectable_label(false, p.name).clicked() {
                        if let Some(scene) = presets::by_name(p.name) {
                            state.controller = CameraController::new(&scene.camera);
                            state.retune.scene_file = None;
                            state.scene = scene;
                            actions.scene_changed = true;
                        }
                    }
                }
            });
        ui.checkbox(&mut state.show_help, "help");
        if ui.button("screenshot (F12)").clicked() {
            actions.screenshot = true;
        }
    });
    ui.label(format!("scene: {}", state.scene.source));
}

fn timing_section(ui: &mut egui::Ui, state: &mut UiState) {
    egui::CollapsingHeader::new("GPU time")
        .default_open(true)
        .show(ui, |ui| {
            let g = &state.gpu;
            ui.label(format!(
                "scene pass {:.3} ms, post passes {:.3} ms",
                g.scene_ms, g.post_ms
            ));
            if let Some(right) = state.scene.settings.split {
                let left = state
                    .scene
                    .materials
                    .first()
                    .map_or("-", |m| m.technique.name());
                ui.label(format!(
                    "split: left {left} {:.3} ms | right {} {:.3} ms",
                    g.halves_ms[0],
                    right.name(),
                    g.halves_ms[1]
                ));
            }
            if let Some(f) = g.fragments {
                ui.label(format!(
                    "{f} fragments, {:.1} ns per fragment",
                    g.scene_ms * 1e6 / f.max(1) as f64
                ));
            }
            if let Some(t) = g.primitives {
                ui.label(format!("{t} triangles"));
            }
            if let Some(fit) = state.tess_budget.filter(|f| f.over_budget()) {
                // The settings ask for more than the budget: say so, and what to lower.
                ui.colored_label(
                    egui::Color32::from_rgb(255, 170, 60),
                    format!(
                        "tessellation wants {} triangles, over the budget of {} \
                         (settings.triangle_budget): factors scaled by {:.3}; lower tess. factor \
                         or raise tess. edge px",
                        fit.requested, fit.budget, fit.scale
                    ),
                );
            }
            for (&index, &share) in &state.loop_caps {
                let material = state.scene.materials.get(index as usize);
                if let Some(text) = material.and_then(|m| loop_cap_warning(m, share)) {
                    ui.colored_label(egui::Color32::from_rgb(255, 170, 60), text);
                }
            }
            let last = state.frame_ms.back().copied().unwrap_or(0.0);
            ui.label(format!("frame {last:.1} ms (CPU clock)"));
            frame_graph(ui, &state.frame_ms);
        });
}

/// Loop caps hit on more than this share of a material's pixels get a warning line.
const LOOP_CAP_WARNING_SHARE: f64 = 0.01;

/// The panel's warning when `share` of material `m`'s pixels stopped a loop at its cap, naming the
/// parameter that moves the cap; `None` below `LOOP_CAP_WARNING_SHARE`.
pub fn loop_cap_warning(m: &Material, share: f64) -> Option<String> {
    if share <= LOOP_CAP_WARNING_SHARE {
        return None;
    }
    let what = match m.technique {
        Technique::Cone => "raise cone steps (its march ends where they run out)",
        Technique::MaxMip | Technique::PackedMaxMip => "raise maxmip iterations",
        _ => "lower max layers or the height scale",
    };
    Some(format!(
        "loop cap hit on {:.1}% of the pixels of `{}` ({}): {what}",
        100.0 * share,
        m.name,
        m.technique.name()
    ))
}

/// The frame-time graph: one bar per frame, scaled to the slowest.
fn frame_graph(ui: &mut egui::Ui, times: &VecDeque<f32>) {
    let (rect, _) =
        ui.allocate_exact_size(egui::vec2(ui.available_width(), 48.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, egui::Color32::from_gray(30));
    let max = times.iter().copied().fold(1.0f32, f32::max);
    let n = GRAPH_FRAMES as f32;
    for (i, t) in times.iter().enumerate() {
        let x = rect.left() + rect.width() * i as f32 / n;
        let h = rect.height() * (t / max).min(1.0);
        painter.line_segment(
            [
                egui::pos2(x, rect.bottom()),
                egui::pos2(x, rect.bottom() - h),
            ],
            egui::Stroke::new(1.0, egui::Color32::from_rgb(120, 200, 120)),
        );
    }
    painter.text(
        rect.left_top(),
        egui::Align2::LEFT_TOP,
        format!("{max:.0} ms"),
        egui::FontId::monospace(10.0),
        egui::Color32::GRAY,
    );
}

fn param_widget(ui: &mut egui::Ui, param: &Widget, current: f32) -> Option<f32> {
    let mut v = current;
    let changed = match param.kind {
        Kind::Slider { min, max } => ui
            .add(egui::Slider::new(&mut v, min..=max).text(param.label))
            .changed(),
        Kind::Whole { min, max } => {
            let mut n = v as u32;
            let r = ui.add(egui::Slider::new(&mut n, min..=max).text(param.label));
            v = n as f32;
            r.changed()
        }
        Kind::Toggle => {
            let mut on = v != 0.0;
            let r = ui.checkbox(&mut on, param.label);
            v = if on { 1.0 } else { 0.0 };
            r.changed()
        }
        Kind::Choice { names } => {
            let mut index = v as usize;
            egui::ComboBox::from_label(param.label)
                .selected_text(names.get(index).copied().unwrap_or_default())
                .show_ui(ui, |ui| {
                    for (i, name) in names.iter().enumerate() {
                        ui.selectable_value(&mut index, i, *name);
                    }
                });
            let changed = index != v as usize;
            v = index as f32;
            changed
        }
    };
    changed.then_some(v)
}

fn material_section(ui: &mut egui::Ui, state: &mut UiState, actions: &mut UiActions) {
    egui::CollapsingHeader::new("Material")
        .default_open(true)
        .show(ui, |ui| {
            for i in 0..state.scene.materials.len() {
                let object = format!("material{i}");
                let m = state.scene.materials[i].clone();
                ui.label(format!("`{}`", m.name));
                egui::ComboBox::from_id_salt(format!("technique{i}"))
                    .selected_text(m.technique.name())
                    .show_ui(ui, |ui| {
                        for t in Technique::COMPILED {
                            if ui.selectable_label(t == m.technique, t.name()).clicked() {
                                // Self-shadowing belongs to the layered searches only.
                                if !t.supports_self_shadow() {
                                    state.set(&format!("{object}.self_shadow=false"), actions);
                                }
                                state.set(&format!("{object}.technique={}", t.name()), actions);
                            }
                        }
                    });
                egui::ComboBox::from_id_salt(format!("textures{i}"))
                    .selected_text("texture set")
                    .show_ui(ui, |ui| {
                        for name in generated_sets::NAMES {
                            if ui.selectable_label(false, name).clicked() {
                                state.set(&format!("{object}.textures={name}"), actions);
                            }
                        }
                    });
                // Each material's widgets under an id of its own (its choices' combo boxes share
                // their labels with the other materials').
                ui.push_id(i, |ui| {
                    for (widget, value) in params::material_widgets(&m) {
                        if let Some(v) = param_widget(ui, &widget, value) {
                            state.set_param(&object, &widget, v, actions);
                        }
                    }
                });
                if m.technique == Technique::Auto {
                    auto_panel::show(
                        ui,
                        &state.scene.materials[i],
                        i,
                        &mut state.retune,
                        &mut state.message,
                    );
                }
                map_files(ui, state, i, actions);
                ui.separator();
            }
        });
}

/// Loading each map of material `i` by path, with the set's conventions.
fn map_files(ui: &mut egui::Ui, state: &mut UiState, i: usize, actions: &mut UiActions) {
    const MAPS: [&str; 5] = ["colour", "normal", "height", "specular", "ao"];
    if state.map_paths.len() <= i {
        state.map_paths.resize(i + 1, Default::default());
    }
    let object = format!("material{i}");
    egui::CollapsingHeader::new("maps from files")
        .id_salt(format!("maps{i}"))
        .show(ui, |ui| {
            for (k, map) in MAPS.iter().enumerate() {
                ui.horizontal(|ui| {
                    ui.label(*map);
                    ui.text_edit_singleline(&mut state.map_paths[i][k]);
                });
            }
            let m = &state.scene.materials[i];
            let (normal_y, height_kind) = match &m.textures {
                crate::model::material::TextureSource::Files(f) => {
                    (m.normal_y.name(), f.height_kind.name())
                }
                _ => (m.normal_y.name(), "height"),
            };
            ui.horizontal(|ui| {
                for choice in ["gl", "dx"] {
                    if ui
                        .selectable_label(normal_y == choice, format!("normal {choice}"))
                        .clicked()
                    {
                        state.set(&format!("{object}.normal_y={choice}"), actions);
                    }
                }
            });
            ui.horizontal(|ui| {
                for choice in ["height", "depth", "normal-alpha"] {
                    if ui.selectable_label(height_kind == choice, choice).clicked() {
                        state.set(&format!("{object}.height_kind={choice}"), actions);
                    }
                }
            });
            if ui.button("load maps").clicked() {
                for (k, map) in MAPS.iter().enumerate() {
                    let path = state.map_paths[i][k].trim().to_string();
                    if !path.is_empty() {
                        state.set(&format!("{object}.{map}={path}"), actions);
                    }
                }
            }
        });
}

/// Three drag values; `Some` when one changed.
fn vec3_edit(ui: &mut egui::Ui, label: &str, v: Vec3, speed: f64) -> Option<Vec3> {
    let mut a = v.to_array();
    let mut changed = false;
    ui.horizontal(|ui| {
        ui.label(label);
        for c in &mut a {
            changed |= ui.add(egui::DragValue::new(c).speed(speed)).changed();
        }
    });
    changed.then(|| Vec3::from_array(a))
}

fn vec_text(v: Vec3) -> String {
    format!("{},{},{}", v.x, v.y, v.z)
}

fn light_section(ui: &mut egui::Ui, state: &mut UiState, actions: &mut UiActions) {
    egui::CollapsingHeader::new("Lights").show(ui, |ui| {
        ui.horizontal(|ui| {
            for term in ["ambient", "diffuse", "specular"] {
                let mut on = match term {
                    "ambient" => state.scene.settings.ambient,
                    "diffuse" => state.scene.settings.diffuse,
                    _ => state.scene.settings.specular,
                };
                if ui.checkbox(&mut on, term).changed() {
                    state.set(&format!("settings.{term}={on}"), actions);
                }
            }
        });
        let mut remove = None;
        for i in 0..state.scene.lights.len() {
            let l = state.scene.lights[i];
            let object = format!("light{i}");
            egui::CollapsingHeader::new(format!("light {i}: {}", l.kind.name()))
                .id_salt(format!("light{i}"))
                .show(ui, |ui| {
                    let mut enabled = l.enabled;
                    if ui.checkbox(&mut enabled, "enabled").changed() {
                        state.set(&format!("{object}.enabled={enabled}"), actions);
                    }
                    egui::ComboBox::from_id_salt(format!("kind{i}"))
                        .selected_text(l.kind.name())
                        .show_ui(ui, |ui| {
                            for k in [LightKind::Directional, LightKind::Point, LightKind::Spot] {
                                if ui.selectable_label(k == l.kind, k.name()).clicked() {
                                    state.set(&format!("{object}.kind={}", k.name()), actions);
                                }
                            }
                        });
                    let mut colour = l.colour.to_array();
                    ui.horizontal(|ui| {
                        ui.label("colour");
                        if ui.color_edit_button_rgb(&mut colour).changed() {
                            let c = Vec3::from_array(colour);
                            state.set(&format!("{object}.colour={}", vec_text(c)), actions);
                        }
                    });
                    if l.kind != LightKind::Point {
                        if let Some(d) = vec3_edit(ui, "direction", l.direction, 0.01) {
                            state.set(&format!("{object}.direction={}", vec_text(d)), actions);
                        }
                    }
                    if l.kind != LightKind::Directional {
                        if let Some(p) = vec3_edit(ui, "position", l.position, 0.01) {
                            state.set(&format!("{object}.position={}", vec_text(p)), actions);
                        }
                    }
                    for (widget, value) in params::light_widgets(&l) {
                        if let Some(v) = param_widget(ui, &widget, value) {
                            state.set_param(&object, &widget, v, actions);
                        }
                    }
                    if ui.button("remove").clicked() {
                        remove = Some(i);
                    }
                });
        }
        if let Some(i) = remove {
            state.scene.lights.remove(i);
            actions.scene_changed = true;
        }
        if state.scene.lights.len() < MAX_LIGHTS && ui.button("add point light").clicked() {
            state
                .scene
                .lights
                .push(Light::point(state.controller.position));
            actions.scene_changed = true;
        }
    });
}

fn model_section(ui: &mut egui::Ui, state: &mut UiState, actions: &mut UiActions) {
    egui::CollapsingHeader::new("Model").show(ui, |ui| {
        for i in 0..state.scene.models.len() {
            let m = state.scene.models[i].clone();
            let object = format!("model{i}");
            match &m.geometry {
                Geometry::Shape(shape) => {
                    egui::ComboBox::from_id_salt(format!("shape{i}"))
                        .selected_text(shape.shape.name())
                        .show_ui(ui, |ui| {
                            for s in Shape::ALL {
                                if ui.selectable_label(s == shape.shape, s.name()).clicked() {
                                    state.set(&format!("{object}.shape={}", s.name()), actions);
                                }
                            }
                        });
                }
                Geometry::Obj(obj) => {
                    let name = obj.path.file_name().unwrap_or_default().to_string_lossy();
                    ui.label(format!("{object}: {name}"));
                }
            }
            if let Some(p) = vec3_edit(ui, "position", m.position, 0.01) {
                state.set(&format!("{object}.position={}", vec_text(p)), actions);
            }
            if let Some(r) = vec3_edit(ui, "rotation", m.rotation_deg, 1.0) {
                state.set(&format!("{object}.rotation={}", vec_text(r)), actions);
            }
            if let Some(s) = vec3_edit(ui, "scale", m.scale, 0.01) {
                state.set(&format!("{object}.scale={}", vec_text(s)), actions);
            }
            if let Some(shape) = m.shape() {
                let mut tiling = shape.tiling;
                if ui
                    .add(egui::Slider::new(&mut tiling, 0.25..=16.0).text("tiling"))
                    .changed()
                {
                    state.set(&format!("{object}.tiling={tiling}"), actions);
                }
            }
        }
    });
}

fn camera_section(ui: &mut egui::Ui, state: &mut UiState) {
    egui::CollapsingHeader::new("Camera").show(ui, |ui| {
        let c = &mut state.controller;
        let p = c.position;
        let f = c.forward();
        ui.label(format!("position {:.2}, {:.2}, {:.2}", p.x, p.y, p.z));
        ui.label(format!("direction {:.2}, {:.2}, {:.2}", f.x, f.y, f.z));
        ui.add(
            egui::Slider::new(&mut c.speed, 0.01..=100.0)
                .logarithmic(true)
                .text("speed"),
        );
        ui.add(egui::Slider::new(&mut state.scene.camera.fov_y_deg, 10.0..=120.0).text("fov y"));
        if ui.button("reset camera").clicked() {
            c.reset();
        }
    });
}

fn settings_section(ui: &mut egui::Ui, state: &mut UiState, actions: &mut UiActions) {
    egui::CollapsingHeader::new("Settings").show(ui, |ui| {
        let s = state.scene.settings.clone();
        let mut wireframe = s.wireframe;
        if ui.checkbox(&mut wireframe, "wireframe").changed() {
            state.set(&format!("settings.wireframe={wireframe}"), actions);
        }
        let mut bg = s.background;
        ui.horizontal(|ui| {
            ui.label("background");
            if ui.color_edit_button_rgb(&mut bg).changed() {
                state.set(
                    &format!("settings.background={}", vec_text(Vec3::from_array(bg))),
                    actions,
                );
            }
        });
        let mut exposure = s.exposure;
        if ui
            .add(egui::Slider::new(&mut exposure, 0.1..=8.0).text("exposure"))
            .changed()
        {
            state.set(&format!("settings.exposure={exposure}"), actions);
        }
        let mut anisotropy = s.anisotropy;
        if ui
            .add(egui::Slider::new(&mut anisotropy, 1..=MAX_ANISOTROPY).text("anisotropy (maps)"))
            .changed()
        {
            state.set(&format!("settings.anisotropy={anisotropy}"), actions);
        }
        let mut map_reads = s.map_reads;
        if ui
            .checkbox(&mut map_reads, "read the maps")
            .on_hover_text("off: the surface shows its uv, and the timings leave the maps out")
            .changed()
        {
            state.set(&format!("settings.map_reads={map_reads}"), actions);
        }
        for (name, on) in [("fxaa", s.fxaa), ("greyscale", s.greyscale)] {
            let mut on = on;
            if ui.checkbox(&mut on, name).changed() {
                state.set(&format!("settings.{name}={on}"), actions);
            }
        }
        let mut aces = s.aces;
        if ui.checkbox(&mut aces, "ACES tone map").changed() {
            let name = if aces { "aces" } else { "clamp" };
            state.set(&format!("settings.tone_map={name}"), actions);
        }
        let split = s.split.map_or("none", |t| t.name());
        egui::ComboBox::from_label("split view (right half)")
            .selected_text(split)
            .show_ui(ui, |ui| {
                if ui.selectable_label(s.split.is_none(), "none").clicked() {
                    state.set("settings.split=none", actions);
                }
                for t in Technique::COMPILED {
                    if ui.selectable_label(s.split == Some(t), t.name()).clicked() {
                        state.set(&format!("settings.split={}", t.name()), actions);
                    }
                }
            });
        egui::ComboBox::from_label("present mode")
            .selected_text(state.present_mode.name())
            .show_ui(ui, |ui| {
                for mode in PresentMode::ALL {
                    if ui
                        .selectable_value(&mut state.present_mode, mode, mode.name())
                        .clicked()
                    {
                        actions.present_mode_changed = true;
                    }
                }
            });
    });
}

fn scene_section(ui: &mut egui::Ui, state: &mut UiState, actions: &mut UiActions) {
    egui::CollapsingHeader::new("Scene").show(ui, |ui| {
        ui.horizontal(|ui| {
            ui.text_edit_singleline(&mut state.scene_path);
            if ui.button("load").clicked() {
                actions.load_scene = Some(state.scene_path.clone().into());
            }
        });
        ui.label("or drop a scene (.xml), a model (.gltf, .glb, .obj) or an image onto the window");
    });
}

fn help(ui: &mut egui::Ui) {
    ui.label("Controls");
    for line in [
        "W/S or Up/Down: move forward / back",
        "A/D or Left/Right: move left / right",
        "Q/E: move down / up",
        "Shift: move four times faster",
        "left mouse drag: look around",
        "mouse wheel: change the speed",
        "R: reset the camera, F12: screenshot, F1: this help",
    ] {
        ui.label(line);
    }
    ui.separator();
    ui.label("Techniques");
    for t in Technique::COMPILED {
        ui.label(format!("{}: {}", t.name(), t.description()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loop_cap_warnings_name_the_parameter_past_one_percent() {
        let mut m = presets::by_name("default").unwrap().materials[0].clone();
        m.technique = Technique::Cone;
        assert_eq!(loop_cap_warning(&m, 0.01), None);
        let cone = loop_cap_warning(&m, 0.145).unwrap();
        assert!(
            cone.contains("14.5%") && cone.contains("cone steps"),
            "{cone}"
        );
        m.technique = Technique::MaxMip;
        let maxmip = loop_cap_warning(&m, 0.5).unwrap();
        assert!(maxmip.contains("maxmip iterations"), "{maxmip}");
    }
}
