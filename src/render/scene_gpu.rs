//! The GPU side of one scene's content: its plan, its models' meshes and its materials' maps and
//! parameter blocks. Rebuilt as a whole when the content changes; parameters alone are rewritten.

use super::gpu_material::{Fallbacks, GpuMaterial, MaterialMaps, MaterialSamplers};
use super::gpu_mesh::GpuMesh;
use super::plan::Plan;
use super::uniforms::{DrawPush, MaterialUniforms};
use super::{RenderError, SurfaceLayouts};
use crate::scene::{shapes, texture_set, Scene};
use crate::vk::descriptors::DescriptorPool;
use crate::vk::{Commands, Device};
use ash::vk;
use std::sync::Arc;

/// A model ready to draw.
pub struct DrawItem {
    pub mesh: GpuMesh,
    pub material: usize,
    pub push: DrawPush,
}

/// Owns the meshes, materials and their descriptor pool.
pub struct SceneGpu {
    pub plan: Plan,
    pub draws: Vec<DrawItem>,
    pub materials: Vec<GpuMaterial>,
    /// The uv range each material's models cover (for edge discard).
    uv_bounds: Vec<[f32; 4]>,
    /// Per material, whether its texture set has (specular, AO) maps.
    offers: Vec<(bool, bool)>,
    _pool: DescriptorPool,
}

impl SceneGpu {
    pub fn new(
        device: &Arc<Device>,
        commands: &mut Commands,
        scene: &Scene,
        measure: bool,
        layouts: &SurfaceLayouts,
        fallbacks: &Fallbacks,
        samplers: &MaterialSamplers,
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
        let offers: Vec<(bool, bool)> = sets
            .iter()
            .map(|s| (s.specular.is_some(), s.ao.is_some()))
            .collect();
        let plan = Plan::new(scene, measure, |i| offers[i]);
        if plan.tessellation && !device.features.tessellation {
            return Err(RenderError::Scene(format!(
                "{} uses tessellation, which device `{}` does not support",
                scene.source, device.physical.name
            )));
        }

        let n = scene.materials.len() as u32;
        let pool = DescriptorPool::new(
            device,
            n,
            &[
                (vk::DescriptorType::UNIFORM_BUFFER, n),
                (vk::DescriptorType::COMBINED_IMAGE_SAMPLER, 5 * n),
            ],
        )?;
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
        for b in &mut uv_bounds {
            if b[0] > b[2] {
                *b = [0.0, 0.0, 1.0, 1.0];
            }
        }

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
            materials.push(GpuMaterial::new(
                device,
                commands,
                &maps,
                *needs,
                &MaterialUniforms::new(m, *bounds),
                &pool,
                &layouts.material,
                fallbacks,
                samplers,
            )?);
        }
        Ok(SceneGpu {
            plan,
            draws,
            materials,
            uv_bounds,
            offers,
            _pool: pool,
        })
    }

    /// Whether `scene` can be drawn with these resources after `update_parameters`: the same
    /// models, texture sets and plan (maps and permutations).
    pub fn fits(&self, scene: &Scene, previous: &Scene) -> bool {
        let same_models = scene.models.len() == previous.models.len()
            && scene
                .models
                .iter()
                .zip(&previous.models)
                .all(|(a, b)| a.shape == b.shape && a.material == b.material);
        let same_content = same_models
            && scene.materials.len() == previous.materials.len()
            && scene
                .materials
                .iter()
                .zip(&previous.materials)
                .all(|(a, b)| a.textures == b.textures);
        if !same_content {
            return false;
        }
        let plan = Plan::new(scene, self.plan.measure, |i| self.offers[i]);
        plan.materials == self.plan.materials
    }

    /// Rewrites the parameter blocks and model transforms (the GPU must be idle).
    pub fn update_parameters(&mut self, scene: &Scene) {
        for ((gpu, m), bounds) in self
            .materials
            .iter_mut()
            .zip(&scene.materials)
            .zip(&self.uv_bounds)
        {
            gpu.update(&MaterialUniforms::new(m, *bounds));
        }
        for (draw, model) in self.draws.iter_mut().zip(&scene.models) {
            draw.push = DrawPush::new(model.transform());
        }
        self.plan.wireframe = scene.settings.wireframe;
    }
}
