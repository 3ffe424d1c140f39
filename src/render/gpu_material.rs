//! A material on the GPU: the maps its plan needs (shared textures, see `textures.rs`), its
//! parameter block and its descriptor set. Maps the technique does not read are never created;
//! their bindings point at shared 1x1 neutral textures (`Fallbacks`), so every permutation shares
//! one set layout.
//!
//! The parameter block and the set are per frame in flight: a new value (a viewer slider) is kept
//! on the CPU and written into a slot's block only when that slot is recorded next, after its
//! previous frame has finished, so changing a parameter never waits for the GPU.

use super::textures::{upload_texture, GpuTexture};
use super::uniforms::MaterialUniforms;
use crate::formats::texture_set;
use crate::model::maps::MapNeeds;
use crate::model::maps::MapRole;
use crate::vk::descriptors::{write_set, Binding, DescriptorPool, DescriptorSetLayout};
use crate::vk::{Buffer, BufferDesc, Commands, Device, Image, VkResult};
use ash::vk;
use std::sync::Arc;

/// The material set's bindings, in order (glsl/include/material.glsl).
pub const MATERIAL_BINDINGS: [vk::DescriptorType; 11] = [
    vk::DescriptorType::UNIFORM_BUFFER,
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // colour
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // normal
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // height
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // specular
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // ambient occlusion
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // height bounds (max-height mips)
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // height mips (averaged, for mip_lod)
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // metal-roughness
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // emissive
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // packed bounds (integers)
];

/// 1x1 neutral maps bound where a material has no map of that kind.
pub struct Fallbacks {
    pub white_srgb: Image,
    pub flat_normal: Image,
    pub height_top: Image,
    pub white_linear: Image,
    pub white_data: Image,
    pub packed_top: Image,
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
            white_data: upload(MapRole::MetalRoughness)?,
            packed_top: upload(MapRole::PackedBounds)?,
        })
    }
}

/// Owns a material's uniform buffers (one per frame slot) and shares its textures; its descriptor
/// sets (one per frame slot) live in the scene's pool.
pub struct GpuMaterial {
    /// Per role (`MapRole::ALL` order), the texture bound there; `None`: the neutral fallback.
    pub maps: [Option<Arc<GpuTexture>>; MapRole::ALL.len()],
    /// Per frame slot: its parameter block and the set that binds it with the maps.
    slots: Vec<MaterialSlot>,
    /// The newest parameter values, written into each slot's block before its next frame.
    values: MaterialUniforms,
    /// The block's `flags.y`: what the bound maps are (`MAP_FLAG_*`), not a parameter.
    map_flags: u32,
    pub needs: MapNeeds,
}

/// One frame slot's copy of a material's parameter block.
struct MaterialSlot {
    uniforms: Buffer,
    set: vk::DescriptorSet,
    /// The block holds `GpuMaterial::values`.
    current: bool,
}

/// The samplers a material uses.
pub struct MaterialSamplers {
    pub maps: vk::Sampler,
    pub height: vk::Sampler,
    pub height_mips: vk::Sampler,
    /// For integer textures read with texelFetch only (the packed bounds).
    pub texels: vk::Sampler,
}

impl Fallbacks {
    /// The stand-in bound for a missing map of `role`.
    pub fn of(&self, role: MapRole) -> &Image {
        match role {
            MapRole::Colour | MapRole::Emissive => &self.white_srgb,
            MapRole::MetalRoughness => &self.white_data,
            MapRole::Normal => &self.flat_normal,
            // One level at the top: the hierarchy (and the chain) of the neutral height map.
            MapRole::Height | MapRole::HeightBounds | MapRole::HeightMips => &self.height_top,
            MapRole::Specular | MapRole::Ao => &self.white_linear,
            MapRole::PackedBounds => &self.packed_top,
        }
    }
}

impl GpuMaterial {
    /// `frames` is the number of frame slots (frames in flight); `pool` must have room for that
    /// many sets.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        device: &Arc<Device>,
        maps: [Option<Arc<GpuTexture>>; MapRole::ALL.len()],
        needs: MapNeeds,
        uniforms: &MaterialUniforms,
        frames: usize,
        pool: &DescriptorPool,
        layout: &DescriptorSetLayout,
        fallbacks: &Fallbacks,
        samplers: &MaterialSamplers,
    ) -> VkResult<Self> {
        let map_flags = map_flags(&maps);
        let mut uniforms = *uniforms;
        uniforms.flags[1] = map_flags;
        let uniforms = &uniforms;
        let size = std::mem::size_of::<MaterialUniforms>() as u64;
        let binding = |role: MapRole| {
            let texture = maps[role as usize].as_ref();
            let view = texture.map_or(fallbacks.of(role).view, |t| t.image.view);
            let sampler = match role {
                MapRole::PackedBounds => samplers.texels,
                MapRole::Height | MapRole::HeightBounds => samplers.height,
                MapRole::HeightMips => samplers.height_mips,
                _ => samplers.maps,
            };
            Binding::Texture(view, sampler)
        };
        let slots = (0..frames.max(1))
            .map(|_| {
                let buffer = Buffer::with_data(
                    device,
                    &BufferDesc::uniform(size, "material uniforms"),
                    std::slice::from_ref(uniforms),
                )?;
                let set = pool.allocate(layout)?;
                let mut bindings = vec![Binding::Uniform(buffer.raw, size)];
                bindings.extend(MapRole::ALL.map(binding));
                write_set(device, set, &bindings);
                Ok(MaterialSlot {
                    uniforms: buffer,
                    set,
                    current: true,
                })
            })
            .collect::<VkResult<Vec<_>>>()?;
        Ok(GpuMaterial {
            maps,
            slots,
            values: *uniforms,
            map_flags,
            needs,
        })
    }

    /// New parameter values (the viewer's sliders). Nothing the GPU reads is touched here: each
    /// slot's block is rewritten by [`GpuMaterial::set_for`] when that slot is recorded next.
    pub fn update(&mut self, uniforms: &MaterialUniforms) {
        self.values = *uniforms;
        self.values.flags[1] = self.map_flags;
        for slot in &mut self.slots {
            slot.current = false;
        }
    }

    /// The descriptor set to draw with in frame slot `slot`, its parameter block brought up to
    /// date first. The caller records that slot, so the GPU has finished the slot's last frame.
    pub fn set_for(&mut self, slot: usize) -> vk::DescriptorSet {
        let values = self.values;
        let slot = &mut self.slots[slot];
        if !slot.current {
            slot.uniforms.write(0, std::slice::from_ref(&values));
            slot.current = true;
        }
        slot.set
    }
}

/// `MAP_FLAG_NORMAL_XY` (glsl/include/material.glsl) where the normal map is two-channel (BC5).
fn map_flags(maps: &[Option<Arc<GpuTexture>>; MapRole::ALL.len()]) -> u32 {
    let normal = maps[MapRole::Normal as usize].as_ref();
    let two_channel = normal.is_some_and(|t| t.image.desc.format == vk::Format::BC5_UNORM_BLOCK);
    u32::from(two_channel)
}
