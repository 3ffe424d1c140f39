//! What `tmtechs scene-info` reports: the plan of a scene and what the renderer built for it
//! (docs/architecture.md, section 4) — permutations, pipelines, textures with sizes and formats,
//! the maps left out because no technique reads them, passes, GPU memory — and where the load time
//! went. Built from a live renderer, so it tells what was built, not what was meant to be; the
//! tests assert on it.

use super::plan::Plan;
use super::scene_gpu::SceneGpu;
use super::targets::{DEPTH_FORMAT, HDR_FORMAT, MATERIAL_FORMAT, UV_FORMAT};
use super::{LoadStats, Renderer};
use crate::model::Scene;
use crate::permutation::Technique;
use serde::Serialize;
use std::fmt::Write as _;
use std::sync::Arc;

/// The report.
#[derive(Clone, Debug, Serialize)]
pub struct SceneInfo {
    /// Where the scene came from.
    pub scene: String,
    /// The device it was built on.
    pub device: String,
    pub models: usize,
    /// Draw calls per frame (one per model and mesh).
    pub draws: usize,
    /// Distinct meshes in device memory (models of one shape or one OBJ file share them).
    pub meshes: usize,
    /// Triangles drawn per frame, before tessellation.
    pub triangles: usize,
    pub materials: Vec<MaterialInfo>,
    /// Labels of the distinct permutations, e.g. `pom+alpha`.
    pub permutations: Vec<String>,
    pub pipelines: Vec<PipelineInfo>,
    /// Some pipeline has tessellation stages.
    pub tessellation: bool,
    pub textures: Vec<TextureInfo>,
    /// Maps the scene's materials have but do not read, so not loaded.
    pub not_loaded: Vec<NotLoaded>,
    pub passes: Vec<PassInfo>,
    pub gpu_memory: GpuMemory,
    pub load_seconds: LoadTimes,
    /// What was missing but did not stop the load.
    pub warnings: Vec<String>,
}

#[derive(Clone, Debug, Serialize)]
pub struct MaterialInfo {
    pub name: String,
    pub technique: String,
    /// The lighting model (`phong`, `metallic_roughness`).
    pub shading: String,
    /// Some model draws it; an unused material loads nothing.
    pub used: bool,
    /// The pipeline it is drawn with (empty when unused).
    pub pipeline: String,
    /// The maps bound to it that were loaded (the rest are 1x1 neutral stand-ins).
    pub maps: Vec<String>,
}

#[derive(Clone, Debug, Serialize)]
pub struct PipelineInfo {
    pub label: String,
    /// Its stages: `vertex`, `tessellation control`, `tessellation evaluation`, `fragment`.
    pub stages: Vec<&'static str>,
    /// How many materials draw with it.
    pub materials: usize,
    /// Whether depth can be tested before the fragment shader runs: false where the shader writes
    /// the fragment's depth (`depth_offset`), which the device can only test after it.
    pub early_depth_test: bool,
}

#[derive(Clone, Debug, Serialize)]
pub struct TextureInfo {
    /// A file path (or `generated bricks 256x256 normal`).
    pub source: String,
    /// `material:role` for each material and map that binds it.
    pub used_as: Vec<String>,
    pub width: u32,
    pub height: u32,
    pub format: String,
    pub mips: u32,
    /// Device memory, mips included.
    pub bytes: u64,
}

#[derive(Clone, Debug, Serialize)]
pub struct NotLoaded {
    pub material: String,
    pub role: String,
    pub source: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct PassInfo {
    pub name: &'static str,
    pub attachments: Vec<String>,
}

/// Device memory in bytes.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct GpuMemory {
    /// Everything the allocator hands out (textures, meshes, targets, uniforms, stand-ins, and the
    /// caller's output image).
    pub total: u64,
    pub textures: u64,
    pub meshes: u64,
    pub targets: u64,
}

/// Where the time went, in seconds.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct LoadTimes {
    /// Reading the scene file and its OBJ/MTL files.
    pub parse: f64,
    /// Normals and tangent frames of the OBJ meshes.
    pub tangents: f64,
    /// Building the procedural meshes (their tangent frames included).
    pub meshes: f64,
    /// Decoding texture files and generating the project's sets (on all cores).
    pub decode: f64,
    /// Buffers, images and mipmaps to the GPU.
    pub upload: f64,
    /// Building the cone maps (or reading them from the cache, `surface::cone_cache`).
    pub cone_maps: f64,
    /// How many cone maps were built, and how many read from the cache.
    pub cone_maps_built: u32,
    pub cone_maps_cached: u32,
    /// Surface pipeline creation.
    pub pipelines: f64,
    pub total: f64,
}

impl SceneInfo {
    /// The report on `renderer`, built for `scene`; `scene_load_seconds` is the time it took to
    /// read the scene (file, OBJ files and their tangents), which happened before the renderer.
    pub fn new(scene: &Scene, renderer: &Renderer, scene_load_seconds: f64) -> SceneInfo {
        let content = renderer.content();
        let plan = &content.plan;
        let materials = material_infos(scene, content);
        let pipelines = pipeline_infos(plan);
        let textures = texture_infos(scene, content);
        let load = LoadTimes::new(scene, renderer.load_stats(), scene_load_seconds);
        let targets = &renderer.targets;
        SceneInfo {
            scene: scene.source.clone(),
            device: renderer.device.physical.name.clone(),
            models: scene.models.len(),
            draws: content.draws.len(),
            meshes: content.meshes.len(),
            triangles: content
                .draws
                .iter()
                .map(|d| content.meshes[d.mesh].triangles)
                .sum(),
            materials,
            permutations: plan.permutations.iter().map(|k| k.label()).collect(),
            tessellation: pipelines.iter().any(|p| p.stages.len() > 2),
            pipelines,
            gpu_memory: GpuMemory {
                total: renderer.device.allocated_bytes(),
                textures: textures.iter().map(|t| t.bytes).sum(),
                meshes: content
                    .meshes
                    .iter()
                    .map(|m| m.gpu.vertices.memory_bytes() + m.gpu.indices.memory_bytes())
                    .sum(),
                targets: targets.hdr.memory_bytes()
                    + targets.depth.memory_bytes()
                    + targets.measurement().map(|m| m.memory_bytes()).sum::<u64>(),
            },
            textures,
            not_loaded: content
                .unread
                .iter()
                .map(|u| NotLoaded {
                    material: u.material.clone(),
                    role: u.role.name().into(),
                    source: u.key.describe(),
                })
                .collect(),
            passes: pass_infos(scene, plan),
            load_seconds: load,
            warnings: scene.warnings.clone(),
        }
    }

    /// The report as text, one section per part.
    pub fn text(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(out, "scene     {} (on {})", self.scene, self.device);
        let _ = writeln!(
            out,
            "geometry  {} models, {} draws, {} meshes, {} triangles",
            self.models, self.draws, self.meshes, self.triangles
        );
        self.write_materials(&mut out);
        self.write_pipelines(&mut out);
        self.write_textures(&mut out);
        let _ = writeln!(out, "\npasses:");
        for p in &self.passes {
            let _ = writeln!(out, "  {:<6} {}", p.name, p.attachments.join(", "));
        }
        let g = &self.gpu_memory;
        let _ = writeln!(
            out,
            "GPU memory {:.1} MiB: textures {:.1}, meshes {:.1}, targets {:.1}",
            mib(g.total),
            mib(g.textures),
            mib(g.meshes),
            mib(g.targets)
        );
        self.write_load_times(&mut out);
        if !self.warnings.is_empty() {
            let _ = writeln!(out, "\nwarnings ({}):", self.warnings.len());
            for w in &self.warnings {
                let _ = writeln!(out, "  {w}");
            }
        }
        out
    }

    /// The materials section: each material's technique, shading, pipeline and loaded maps.
    fn write_materials(&self, out: &mut String) {
        let _ = writeln!(out, "\nmaterials ({}):", self.materials.len());
        for m in &self.materials {
            if m.used {
                let maps = if m.maps.is_empty() {
                    "no maps".to_string()
                } else {
                    m.maps.join(", ")
                };
                let _ = writeln!(
                    out,
                    "  {:<28} {:<15} {:<18} {} [{maps}]",
                    m.name, m.technique, m.shading, m.pipeline
                );
            } else {
                let _ = writeln!(
                    out,
                    "  {:<28} {:<15} {:<18} (unused: nothing loaded)",
                    m.name, m.technique, m.shading
                );
            }
        }
    }

    /// The permutations, the pipelines with their stages, and whether any tessellates.
    fn write_pipelines(&self, out: &mut String) {
        let _ = writeln!(
            out,
            "\npermutations ({}): {}",
            self.permutations.len(),
            self.permutations.join(", ")
        );
        let _ = writeln!(out, "pipelines ({}):", self.pipelines.len());
        for p in &self.pipelines {
            let _ = writeln!(
                out,
                "  {:<32} {} ({} materials){}",
                p.label,
                p.stages.join(" + "),
                p.materials,
                if p.early_depth_test {
                    ""
                } else {
                    ", writes depth: no early depth test"
                }
            );
        }
        let _ = writeln!(
            out,
            "tessellation stages: {}",
            if self.tessellation { "yes" } else { "none" }
        );
    }

    /// The textures with their sizes, formats and users, and the maps left unloaded.
    fn write_textures(&self, out: &mut String) {
        let _ = writeln!(
            out,
            "\ntextures ({}, {:.1} MiB):",
            self.textures.len(),
            mib(self.gpu_memory.textures)
        );
        for t in &self.textures {
            let _ = writeln!(
                out,
                "  {}x{} {} {} mips {:.2} MiB  {}  ({})",
                t.width,
                t.height,
                t.format,
                t.mips,
                mib(t.bytes),
                t.source,
                t.used_as.join(", ")
            );
        }
        let _ = writeln!(
            out,
            "not loaded, no technique reads them ({}):",
            self.not_loaded.len()
        );
        for n in &self.not_loaded {
            let _ = writeln!(out, "  {}:{}  {}", n.material, n.role, n.source);
        }
    }

    /// Where the load time went, and the cone maps built or read from the cache.
    fn write_load_times(&self, out: &mut String) {
        let l = &self.load_seconds;
        let _ = writeln!(
            out,
            "load time {:.3} s: parse {:.3}, tangents {:.3}, meshes {:.3}, decode {:.3}, upload {:.3}, pipelines {:.3}",
            l.total, l.parse, l.tangents, l.meshes, l.decode, l.upload, l.pipelines
        );
        if l.cone_maps_built + l.cone_maps_cached > 0 {
            let _ = writeln!(
                out,
                "cone maps {:.3} s: {} built, {} from the cache ({})",
                l.cone_maps,
                l.cone_maps_built,
                l.cone_maps_cached,
                crate::surface::cone_cache::dir()
                    .map_or("off".to_string(), |d| d.display().to_string())
            );
        }
    }
}

/// Bytes in MiB.
fn mib(bytes: u64) -> f64 {
    bytes as f64 / (1024.0 * 1024.0)
}

/// Each scene material with its technique, its pipeline and the maps bound to it that were loaded.
fn material_infos(scene: &Scene, content: &SceneGpu) -> Vec<MaterialInfo> {
    let plan = &content.plan;
    scene
        .materials
        .iter()
        .zip(&plan.materials)
        .zip(&content.materials)
        .enumerate()
        .map(|(i, ((m, mp), gpu))| MaterialInfo {
            name: m.name.clone(),
            technique: m.technique.name().into(),
            shading: m.params.shading.name().into(),
            used: mp.used,
            pipeline: if mp.used {
                plan.pipeline_of(i).label()
            } else {
                String::new()
            },
            maps: crate::model::maps::MapRole::ALL
                .iter()
                .zip(&gpu.maps)
                .filter(|(_, t)| t.is_some())
                .map(|(role, _)| role.name().to_string())
                .collect(),
        })
        .collect()
}

/// The plan's pipelines with their stages and how many materials draw with each.
fn pipeline_infos(plan: &Plan) -> Vec<PipelineInfo> {
    plan.pipelines()
        .into_iter()
        .map(|key| {
            let tessellated = key.permutation.technique == Technique::Tessellation;
            let mut stages = vec!["vertex"];
            if tessellated {
                stages.extend(["tessellation control", "tessellation evaluation"]);
            }
            stages.push("fragment");
            PipelineInfo {
                label: key.label(),
                stages,
                materials: (0..plan.materials.len())
                    .filter(|&i| plan.materials[i].used && plan.pipeline_of(i) == key)
                    .count(),
                early_depth_test: !key.permutation.depth_offset,
            }
        })
        .collect()
}

impl LoadTimes {
    /// The renderer's load `stats` with the scene's parse and tangent times, which
    /// `scene_load_seconds` holds together.
    fn new(scene: &Scene, stats: LoadStats, scene_load_seconds: f64) -> LoadTimes {
        let obj_tangents: f64 = scene
            .obj_files()
            .iter()
            .map(|o| o.data.stats.tangent_seconds)
            .fold(0.0, |a, b| a + b);
        LoadTimes {
            parse: (scene_load_seconds - obj_tangents).max(0.0),
            tangents: obj_tangents,
            meshes: stats.mesh_seconds,
            decode: stats.decode_seconds,
            upload: stats.upload_seconds,
            cone_maps: stats.cone_seconds,
            cone_maps_built: stats.cones_built,
            cone_maps_cached: stats.cones_cached,
            pipelines: stats.pipeline_seconds,
            total: scene_load_seconds
                + stats.mesh_seconds
                + stats.decode_seconds
                + stats.upload_seconds
                + stats.cone_seconds
                + stats.pipeline_seconds,
        }
    }
}

/// The scene pass with its attachments, and the post pass.
fn pass_infos(scene: &Scene, plan: &Plan) -> Vec<PassInfo> {
    let mut scene_attachments = vec![
        format!("HDR colour {HDR_FORMAT:?}"),
        format!("depth {DEPTH_FORMAT:?}"),
    ];
    if plan.measure {
        scene_attachments.push(format!("measured uv and cost {UV_FORMAT:?}"));
        scene_attachments.push(format!("material id {MATERIAL_FORMAT:?}"));
    }
    let tone_map = if scene.settings.aces { "aces" } else { "clamp" };
    vec![
        PassInfo {
            name: "scene",
            attachments: scene_attachments,
        },
        PassInfo {
            name: "post",
            attachments: vec![format!("tone map ({tone_map}) into the target")],
        },
    ]
}

/// The distinct textures with the `material:role` slots that bind each.
fn texture_infos(scene: &Scene, content: &SceneGpu) -> Vec<TextureInfo> {
    content
        .textures
        .iter()
        .map(|t| {
            let mut used_as = Vec::new();
            for (m, gpu) in scene.materials.iter().zip(&content.materials) {
                for (role, slot) in crate::model::maps::MapRole::ALL.iter().zip(&gpu.maps) {
                    if slot.as_ref().is_some_and(|s| Arc::ptr_eq(s, t)) {
                        used_as.push(format!("{}:{}", m.name, role.name()));
                    }
                }
            }
            let desc = &t.image.desc;
            TextureInfo {
                source: t.key.describe(),
                used_as,
                width: desc.width,
                height: desc.height,
                format: t.format_name(),
                mips: desc.mip_levels,
                bytes: t.image.memory_bytes(),
            }
        })
        .collect()
}
