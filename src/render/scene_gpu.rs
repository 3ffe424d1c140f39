//! The GPU side of one scene's content: its plan, its meshes, its materials' maps and parameter
//! blocks, and the draws that pair them. Rebuilt as a whole when the content changes; parameters
//! alone are rewritten in place.
//!
//! Everything is shared where it can be: models of the same shape (a stress grid of thousands) and
//! every model of one OBJ file use one mesh each, and materials that read the same map file use one
//! texture (through the renderer's `TextureCache`).

use super::gpu_material::{Fallbacks, GpuMaterial, MaterialSamplers};
use super::gpu_mesh::GpuMesh;
use super::plan::{PipelineKey, Plan};
use super::tess_budget::{self, tessellates, Patches, TessDraw};
use super::textures::{GpuTexture, TextureCache};
use super::uniforms::{DrawPush, MaterialUniforms};
use super::{LoadStats, RenderError, SurfaceLayouts};
use crate::formats::convention;
use crate::formats::texture_set::{self, TextureKey};
use crate::geometry::shapes;
use crate::model::maps::MapRole;
use crate::model::material::TextureSource;
use crate::model::mesh::Mesh;
use crate::model::shape::{Shape, ShapeDesc};
use crate::model::{Geometry, Scene};
use crate::permutation::Technique;
use crate::vk::descriptors::DescriptorPool;
use crate::vk::{Commands, Device};
use ash::vk;
use std::collections::HashMap;
use std::sync::Arc;
use std::time::Instant;

/// One draw call: a mesh with a material, placed by a model.
pub struct DrawItem {
    /// Index into `SceneGpu::meshes`.
    pub mesh: usize,
    pub material: usize,
    /// The model it draws (for its transform).
    pub model: usize,
    pub push: DrawPush,
    /// The world-space centre of its mesh's bounds: blended draws are ordered by its distance.
    pub centre: glam::Vec3,
}

/// A mesh in device memory and what it is.
pub struct SceneMesh {
    pub gpu: GpuMesh,
    /// `plane 1x0`, `sponza.obj: sponza_00`: for reports.
    pub label: String,
    pub triangles: usize,
    /// The uv range of its vertices (umin, vmin, umax, vmax).
    pub uv_bounds: [f32; 4],
    /// The centre of its vertices' bounding box, in the model's space.
    pub centre: glam::Vec3,
    /// Its triangles on the CPU, for the triangle budget, when the scene tessellates anything.
    pub patches: Option<Patches>,
}

/// A map the plan did not load because no technique reads it.
#[derive(Clone, Debug)]
pub struct UnreadMap {
    pub material: String,
    pub role: MapRole,
    pub key: TextureKey,
}

/// Owns the meshes, materials and their descriptor pool; shares the textures.
pub struct SceneGpu {
    pub plan: Plan,
    /// Sorted by pipeline, then material, so that binds change as rarely as possible.
    pub draws: Vec<DrawItem>,
    pub meshes: Vec<SceneMesh>,
    pub materials: Vec<GpuMaterial>,
    /// The distinct textures the materials bind, in first-use order.
    pub textures: Vec<Arc<GpuTexture>>,
    pub unread: Vec<UnreadMap>,
    /// Materials whose normal and height maps disagree with the conventions declared for them
    /// (`material NAME: normal map looks GL ...`), one line each (`formats::convention`).
    pub convention_warnings: Vec<String>,
    /// Time spent on meshes, decoding and uploads for this content.
    pub stats: LoadStats,
    /// The uv range each material's meshes cover (for edge discard).
    uv_bounds: Vec<[f32; 4]>,
    _pool: DescriptorPool,
}

/// What makes two meshes the same: the shape and its parameters, or one mesh of one loaded OBJ.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum MeshKey {
    Shape(Shape, u32, u32),
    Obj(usize, usize),
}

const EMPTY_BOUNDS: [f32; 4] = [f32::MAX, f32::MAX, f32::MIN, f32::MIN];

impl SceneGpu {
    /// Orders the blended draws (the last ones) back to front from `eye`, by the distance of
    /// their centres, so that each blends over what lies behind it.
    pub fn order_blended(&mut self, eye: glam::Vec3) {
        let plan = &self.plan;
        let first = self
            .draws
            .partition_point(|d| !plan.materials[d.material].alpha_blend);
        let distance = |d: &DrawItem| d.centre.distance_squared(eye);
        self.draws[first..].sort_by(|a, b| distance(b).total_cmp(&distance(a)));
    }

    /// The draws of `scene` that tessellate, with their patches, for the triangle budget.
    pub fn tess_draws<'a>(&'a self, scene: &'a Scene) -> Vec<TessDraw<'a>> {
        let tessellated = self.draws.iter().filter(|d| tessellates(scene, d.material));
        tessellated
            .filter_map(|d| {
                let patches = self.meshes[d.mesh].patches.as_ref()?;
                Some(TessDraw {
                    patches,
                    model: scene.models[d.model].transform(),
                    params: &scene.materials[d.material].params,
                })
            })
            .collect()
    }

    #[allow(clippy::too_many_arguments)]
    pub fn new(
        device: &Arc<Device>,
        commands: &mut Commands,
        scene: &Scene,
        measure: bool,
        frames: usize,
        layouts: &SurfaceLayouts,
        fallbacks: &Fallbacks,
        samplers: &MaterialSamplers,
        cache: &mut TextureCache,
    ) -> Result<Self, RenderError> {
        scene.check().map_err(RenderError::Scene)?;
        let plan = Plan::new(scene, measure);
        if plan.tessellation && !device.features.tessellation {
            return Err(RenderError::Scene(format!(
                "{} uses tessellation, which device `{}` does not support",
                scene.source, device.physical.name
            )));
        }
        let mut stats = LoadStats::default();

        let (meshes, mut draws) = build_meshes(device, commands, scene, &plan, &mut stats)?;
        for d in &mut draws {
            d.centre = scene.models[d.model]
                .transform()
                .transform_point3(meshes[d.mesh].centre);
        }
        // The blended draws last (`order_blended` orders them per frame).
        draws.sort_by_key(|d| {
            let blended = plan.materials[d.material].alpha_blend;
            (blended, plan.pipeline_of(d.material), d.material)
        });
        let uv_bounds = material_uv_bounds(scene, &meshes, &draws);

        let MaterialMaps {
            distinct,
            users,
            slots,
            unread,
        } = MaterialMaps::new(scene, &plan);
        let textures = cache.get(device, commands, &distinct, &users, &mut stats)?;
        let convention_warnings = convention_warnings(scene, &plan, &slots, &textures);

        // One set per material and frame slot (`GpuMaterial`: parameter blocks per frame in flight).
        let n = (scene.materials.len() * frames.max(1)) as u32;
        let pool = DescriptorPool::new(
            device,
            n,
            &[
                (vk::DescriptorType::UNIFORM_BUFFER, n),
                (vk::DescriptorType::COMBINED_IMAGE_SAMPLER, 6 * n),
            ],
        )?;
        let mut materials = Vec::new();
        for (((m, mp), slots), bounds) in scene
            .materials
            .iter()
            .zip(&plan.materials)
            .zip(slots)
            .zip(&uv_bounds)
        {
            materials.push(GpuMaterial::new(
                device,
                slots.map(|s| s.map(|i| textures[i].clone())),
                mp.maps,
                &MaterialUniforms::new(m, *bounds),
                frames,
                &pool,
                &layouts.material,
                fallbacks,
                samplers,
            )?);
        }
        Ok(SceneGpu {
            plan,
            draws,
            meshes,
            materials,
            textures,
            unread,
            convention_warnings,
            stats,
            uv_bounds,
            _pool: pool,
        })
    }

    /// Per scene material, the GPU memory of the textures it binds (a texture that several
    /// materials bind counts in each); the stand-ins for missing maps are not counted.
    pub fn material_texture_bytes(&self) -> Vec<u64> {
        let bytes = |m: &GpuMaterial| {
            m.maps
                .iter()
                .flatten()
                .map(|t| t.image.memory_bytes())
                .sum()
        };
        self.materials.iter().map(bytes).collect()
    }

    /// The GPU memory of every distinct texture the materials bind.
    pub fn texture_bytes(&self) -> u64 {
        self.textures.iter().map(|t| t.image.memory_bytes()).sum()
    }

    /// Whether `scene` can be drawn with these resources after `update_parameters`: the same
    /// models, texture sets and plan (maps, permutations, pipeline state).
    pub fn fits(&self, scene: &Scene, previous: &Scene) -> bool {
        let same_models = scene.models.len() == previous.models.len()
            && scene
                .models
                .iter()
                .zip(&previous.models)
                .all(|(a, b)| a.geometry == b.geometry && a.material == b.material);
        let same_content = same_models
            && scene.materials.len() == previous.materials.len()
            && scene
                .materials
                .iter()
                .zip(&previous.materials)
                .all(|(a, b)| a.textures == b.textures);
        same_content && Plan::new(scene, self.plan.measure).materials == self.plan.materials
    }

    /// Takes the new parameter values and model transforms. Frames in flight are not disturbed:
    /// each slot's parameter blocks are rewritten when it is recorded next (`GpuMaterial`).
    pub fn update_parameters(&mut self, scene: &Scene) {
        for ((gpu, m), bounds) in self
            .materials
            .iter_mut()
            .zip(&scene.materials)
            .zip(&self.uv_bounds)
        {
            gpu.update(&MaterialUniforms::new(m, *bounds));
        }
        for draw in &mut self.draws {
            draw.push = DrawPush::new(scene.models[draw.model].transform(), draw.material);
        }
        self.plan.wireframe = scene.settings.wireframe;
    }

    /// The pipeline a draw uses.
    pub fn pipeline_of(&self, draw: &DrawItem) -> PipelineKey {
        self.plan.pipeline_of(draw.material)
    }
}

/// The uv range each material's meshes cover, over the draws that pair them; the unit square for a
/// material that nothing draws.
fn material_uv_bounds(scene: &Scene, meshes: &[SceneMesh], draws: &[DrawItem]) -> Vec<[f32; 4]> {
    let mut uv_bounds = vec![EMPTY_BOUNDS; scene.materials.len()];
    for d in draws {
        let (b, m) = (&mut uv_bounds[d.material], meshes[d.mesh].uv_bounds);
        *b = [
            b[0].min(m[0]),
            b[1].min(m[1]),
            b[2].max(m[2]),
            b[3].max(m[3]),
        ];
    }
    for b in &mut uv_bounds {
        if b[0] > b[2] {
            *b = [0.0, 0.0, 1.0, 1.0];
        }
    }
    uv_bounds
}

/// The maps a scene's materials read, as keys, and those their plan leaves unread.
struct MaterialMaps {
    /// Each distinct key once, in first-use order: each is loaded once.
    distinct: Vec<TextureKey>,
    /// The first material and map that reads each distinct key, for a message if it cannot be
    /// loaded.
    users: Vec<String>,
    /// Per material, per map role, the index of its map in `distinct`.
    slots: Vec<[Option<usize>; MapRole::ALL.len()]>,
    unread: Vec<UnreadMap>,
}

impl MaterialMaps {
    /// Gives each distinct map key of the scene's materials an index, in first-use order.
    fn new(scene: &Scene, plan: &Plan) -> Self {
        // The maps each material reads, as keys; each distinct key is loaded once. `users` names
        // the first material and map that reads each, for a message if it cannot be loaded.
        let mut distinct: Vec<TextureKey> = Vec::new();
        let mut users: Vec<String> = Vec::new();
        let mut slots = Vec::new();
        let mut unread = Vec::new();
        for (m, mp) in scene.materials.iter().zip(&plan.materials) {
            let keys = texture_set::keys(&m.textures, &mp.maps);
            slots.push(keys.map(|(role, key)| {
                key.map(|key| {
                    distinct.iter().position(|k| *k == key).unwrap_or_else(|| {
                        distinct.push(key);
                        users.push(format!("material `{}`: {} map", m.name, role.name()));
                        distinct.len() - 1
                    })
                })
            }));
            if mp.used {
                unread.extend(texture_set::unread(&m.textures, &mp.maps).into_iter().map(
                    |(role, key)| UnreadMap {
                        material: m.name.clone(),
                        role,
                        key,
                    },
                ));
            }
        }
        MaterialMaps {
            distinct,
            users,
            slots,
            unread,
        }
    }
}

/// One line per used material whose normal and height maps (read from files) disagree with the
/// conventions declared for them.
fn convention_warnings(
    scene: &Scene,
    plan: &Plan,
    slots: &[[Option<usize>; MapRole::ALL.len()]],
    textures: &[Arc<GpuTexture>],
) -> Vec<String> {
    scene
        .materials
        .iter()
        .zip(&plan.materials)
        .zip(slots)
        .filter(|((_, mp), _)| mp.used)
        .filter_map(|((m, _), slots)| {
            let probe =
                |role: MapRole| slots[role as usize].and_then(|i| textures[i].probe.as_ref());
            let TextureSource::Files(files) = &m.textures else {
                return None;
            };
            let agreement =
                convention::agreement(probe(MapRole::Normal)?, probe(MapRole::Height)?)?;
            let problem = agreement.problem(m.normal_y, files.height_kind)?;
            Some(format!("material {}: {problem}", m.name))
        })
        .collect()
}

/// The centre of a mesh's bounding box (the origin for an empty mesh).
fn box_centre(mesh: &Mesh) -> glam::Vec3 {
    let (low, high) = mesh.bounds();
    if low.cmpgt(high).any() {
        return glam::Vec3::ZERO;
    }
    (low + high) * 0.5
}

/// Builds and uploads every distinct mesh the models draw, and one draw per (model, mesh).
fn build_meshes(
    device: &Arc<Device>,
    commands: &mut Commands,
    scene: &Scene,
    plan: &Plan,
    stats: &mut LoadStats,
) -> Result<(Vec<SceneMesh>, Vec<DrawItem>), RenderError> {
    // Displaced meshes weld their seams (geometry::weld); tessellated ones keep their triangles on
    // the CPU for the triangle budget.
    let keep_patches = plan.tessellation;
    let displaced = |t: Technique| matches!(t, Technique::Displacement | Technique::Tessellation);
    let welded = scene.materials.iter().any(|m| displaced(m.technique))
        || scene.settings.split.is_some_and(displaced);
    let mut meshes: Vec<SceneMesh> = Vec::new();
    let mut index: HashMap<MeshKey, usize> = HashMap::new();
    let mut upload = |label: String, mesh: &Mesh, stats: &mut LoadStats| {
        let start = Instant::now();
        let gpu = GpuMesh::upload(device, commands, mesh, welded, &label)?;
        stats.upload_seconds += start.elapsed().as_secs_f64();
        meshes.push(SceneMesh {
            gpu,
            label,
            triangles: mesh.triangle_count(),
            uv_bounds: uv_bounds(mesh),
            centre: box_centre(mesh),
            patches: keep_patches.then(|| Patches {
                positions: mesh.vertices.iter().map(|v| v.position.into()).collect(),
                indices: mesh.indices.clone(),
            }),
        });
        Ok::<usize, RenderError>(meshes.len() - 1)
    };
    let mut draws = Vec::new();
    for (i, model) in scene.models.iter().enumerate() {
        let transform = model.transform();
        let draw = |mesh, material| DrawItem {
            mesh,
            material,
            model: i,
            push: DrawPush::new(transform, material),
            centre: glam::Vec3::ZERO,
        };
        match &model.geometry {
            Geometry::Shape(desc) => {
                let key = MeshKey::Shape(desc.shape, desc.tiling.to_bits(), desc.subdivisions);
                let mesh = match index.get(&key) {
                    Some(&at) => at,
                    None => {
                        let start = Instant::now();
                        let mesh = match tessellates(scene, model.material) {
                            true => within_budget(desc, tess_budget::budget(scene, device)),
                            false => shapes::build(desc),
                        };
                        stats.mesh_seconds += start.elapsed().as_secs_f64();
                        let label = format!(
                            "{} tiling {} subdivisions {}",
                            desc.shape.name(),
                            desc.tiling,
                            desc.subdivisions
                        );
                        let at = upload(label, &mesh, stats)?;
                        index.insert(key, at);
                        at
                    }
                };
                draws.push(draw(mesh, model.material));
            }
            Geometry::Obj(obj) => {
                let file = obj.path.file_name().unwrap_or_default().to_string_lossy();
                let materials = obj.mesh_materials(model.material);
                for (j, (m, material)) in obj.data.meshes.iter().zip(materials).enumerate() {
                    let key = MeshKey::Obj(Arc::as_ptr(&obj.data) as usize, j);
                    let mesh = match index.get(&key) {
                        Some(&at) => at,
                        None => {
                            let at = upload(format!("{file}: {}", m.name), &m.mesh, stats)?;
                            index.insert(key, at);
                            at
                        }
                    };
                    draws.push(draw(mesh, material));
                }
            }
        }
    }
    Ok((meshes, draws))
}

/// The shape of `desc` for a tessellated model: with fewer subdivisions if its patches alone
/// would exceed the triangle budget (tessellation at factor 1 draws each patch as one triangle, so
/// no scale of the factors could bring such a mesh within it). Triangles grow as the square of the
/// subdivisions for every shape.
fn within_budget(desc: &ShapeDesc, budget: u32) -> Mesh {
    let mut mesh = shapes::build(desc);
    let mut reduced = *desc;
    while mesh.triangle_count() > budget as usize && shapes::subdivisions(&reduced) > 1 {
        let n = shapes::subdivisions(&reduced) as f64;
        let ratio = (f64::from(budget) / mesh.triangle_count() as f64).sqrt();
        reduced.subdivisions = ((n * ratio * 0.95).floor() as u32).clamp(1, n as u32 - 1);
        mesh = shapes::build(&reduced);
    }
    if reduced.subdivisions != desc.subdivisions {
        eprintln!(
            "warning: a tessellated {} of {} subdivisions would exceed the triangle budget of {} \
             (settings.triangle_budget) before tessellating: built with {} subdivisions ({} triangles)",
            desc.shape.name(),
            shapes::subdivisions(desc),
            budget,
            reduced.subdivisions,
            mesh.triangle_count()
        );
    }
    mesh
}

fn uv_bounds(mesh: &Mesh) -> [f32; 4] {
    mesh.vertices.iter().fold(EMPTY_BOUNDS, |b, v| {
        [
            b[0].min(v.uv[0]),
            b[1].min(v.uv[1]),
            b[2].max(v.uv[0]),
            b[3].max(v.uv[1]),
        ]
    })
}
