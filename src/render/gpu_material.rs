//! A material on the GPU: the maps its plan needs (shared textures, see `textures.rs`), its
//! parameter block and its descriptor set. Maps the technique does not read are never created;
//! their bindings point at shared 1x1 neutral textures (`Fallbacks`), so every permutation shares
//! one set layout.

use super::plan::MapNeeds;
use super::textures::{upload_texture, GpuTexture};
use super::uniforms::MaterialUniforms;
use crate::scene::texture_set::{self, MapRole};
use crate::vk::descriptors::{write_set, Binding, DescriptorPool, DescriptorSetLayout};
use crate::vk::{Buffer, BufferDesc, Commands, Device, Image, VkResult};
use ash::vk;
use std::sync::Arc;

/// The material set's bindings, in order (glsl/include/material.glsl).
pub const MATERIAL_BINDINGS: [vk::DescriptorType; 7] = [
    vk::DescriptorType::UNIFORM_BUFFER,
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // colour
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // normal
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // height
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // specular
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // ambient occlusion
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // height bounds (max-height mips)
];

/// 1x1 neutral maps bound where a material has no map of that kind.
pub struct Fallbacks {
    pub white_srgb: Image,
    pub flat_normal: Image,
    pub height_top: Image,
    pub white_linear: Image,
}

impl Fallbacks {
    /// Uploads `texture_set::neutral` of each role: one definition of what a missing map means.
    pub fn new(device: &Arc<Device>, commands: &mut Commands) -> VkResult<Self> {
        let mut upload =
            |role: MapRole| upload_texture(device, commands, &texture_set::neutral(role));
        Ok(Fallbacks {
            white_srgb: upload(MapRole::Colour)?,
            flat_normal: upload(MapRole::Normal)?,
            height_top: upload(MapRole::Height)?,
            white_linear: upload(MapRole::Specular)?,
        })
    }
}

/// Owns a material's uniform buffer and shares its textures; its descriptor set lives in the
/// scene's pool.
pub struct GpuMaterial {
    /// Per role (`MapRole::ALL` order), the texture bound there; `None`: the neutral fallback.
    pub maps: [Option<Arc<GpuTexture>>; 6],
    pub uniforms: Buffer,
    pub set: vk::DescriptorSet,
    pub needs: MapNeeds,
}

/// The two samplers a material uses.
pub struct MaterialSamplers {
    pub maps: vk::Sampler,
    pub height: vk::Sampler,
}

impl Fallbacks {
    /// The stand-in bound for a missing map of `role`.
    pub fn of(&self, role: MapRole) -> &Image {
        match role {
            MapRole::Colour => &self.white_srgb,
            MapRole::Normal => &self.flat_normal,
            // One level at the top: the hierarchy of the neutral height map.
            MapRole::Height | MapRole::HeightBounds => &self.height_top,
            MapRole::Specular | MapRole::Ao => &self.white_linear,
        }
    }
}

impl GpuMaterial {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        device: &Arc<Device>,
        maps: [Option<Arc<GpuTexture>>; 6],
        needs: MapNeeds,
        uniforms: &MaterialUniforms,
        pool: &DescriptorPool,
        layout: &DescriptorSetLayout,
        fallbacks: &Fallbacks,
        samplers: &MaterialSamplers,
    ) -> VkResult<Self> {
        let size = std::mem::size_of::<MaterialUniforms>() as u64;
        let buffer = Buffer::with_data(
            device,
            &BufferDesc::uniform(size, "material uniforms"),
            std::slice::from_ref(uniforms),
        )?;
        let set = pool.allocate(layout)?;
        let binding = |role: MapRole| {
            let texture = maps[role as usize].as_ref();
            let view = texture.map_or(fallbacks.of(role).view, |t| t.image.view);
            let sampler = if matches!(role, MapRole::Height | MapRole::HeightBounds) {
                samplers.height
            } else {
                samplers.maps
            };
            Binding::Texture(view, sampler)
        };
        let mut bindings = vec![Binding::Uniform(buffer.raw, size)];
        bindings.extend(MapRole::ALL.map(binding));
        write_set(device, set, &bindings);
        Ok(GpuMaterial {
            maps,
            uniforms: buffer,
            set,
            needs,
        })
    }

    /// Rewrites the parameter block (the viewer's sliders; the GPU must not be using it).
    pub fn update(&mut self, uniforms: &MaterialUniforms) {
        self.uniforms.write(0, std::slice::from_ref(uniforms));
    }
}
