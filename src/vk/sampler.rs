//! Samplers.

use super::device::Device;
use super::{VkResult, VkResultExt};
use ash::vk;
use std::sync::Arc;

/// How to create a sampler.
#[derive(Clone, Copy, Debug)]
pub struct SamplerDesc {
    pub filter: vk::Filter,
    pub mipmaps: bool,
    pub address: vk::SamplerAddressMode,
    /// Anisotropic filtering, used only when the device supports it.
    pub anisotropy: Option<f32>,
}

impl SamplerDesc {
    /// Colour, normal, specular and AO maps: trilinear, repeat, anisotropic up to `anisotropy`
    /// where available (1: none).
    pub fn material(anisotropy: u32) -> SamplerDesc {
        SamplerDesc {
            filter: vk::Filter::LINEAR,
            mipmaps: true,
            address: vk::SamplerAddressMode::REPEAT,
            anisotropy: (anisotropy > 1).then_some(anisotropy as f32),
        }
    }
    /// The height field of docs/architecture.md, section 5: bilinear at mip 0, repeat wrap, nothing
    /// else.
    pub const HEIGHT: SamplerDesc = SamplerDesc {
        filter: vk::Filter::LINEAR,
        mipmaps: false,
        address: vk::SamplerAddressMode::REPEAT,
        anisotropy: None,
    };
    /// The averaged mips of a height map (`mip_lod`), read at an explicit level: trilinear,
    /// repeat, no anisotropy (at level 0 exactly the bilinear field of `HEIGHT`).
    pub const HEIGHT_MIPS: SamplerDesc = SamplerDesc {
        filter: vk::Filter::LINEAR,
        mipmaps: true,
        address: vk::SamplerAddressMode::REPEAT,
        anisotropy: None,
    };
    /// Integer textures read with texelFetch only (the packed bounds): nearest, as integer formats
    /// are never filtered.
    pub const TEXELS: SamplerDesc = SamplerDesc {
        filter: vk::Filter::NEAREST,
        mipmaps: false,
        address: vk::SamplerAddressMode::CLAMP_TO_EDGE,
        anisotropy: None,
    };
    /// Full-screen passes reading a same-sized image.
    pub const POST: SamplerDesc = SamplerDesc {
        filter: vk::Filter::LINEAR,
        mipmaps: false,
        address: vk::SamplerAddressMode::CLAMP_TO_EDGE,
        anisotropy: None,
    };
}

/// Owns a `VkSampler`.
pub struct Sampler {
    device: Arc<Device>,
    pub raw: vk::Sampler,
}

/// The anisotropy a sampler made from `desc` filters with on `device`: 1 where `desc` asks for none
/// or the device lacks the feature, else at most the device's limit.
pub fn effective_anisotropy(device: &Device, desc: &SamplerDesc) -> f32 {
    desc.anisotropy
        .filter(|_| device.features.anisotropy)
        .map_or(1.0, |a| {
            a.min(device.physical.limits.max_sampler_anisotropy)
        })
}

impl Sampler {
    pub fn new(device: &Arc<Device>, desc: &SamplerDesc) -> VkResult<Self> {
        // 1 is no anisotropy: the same filtering whether enabled at 1 or disabled.
        let max_anisotropy = effective_anisotropy(device, desc);
        let info = vk::SamplerCreateInfo::default()
            .mag_filter(desc.filter)
            .min_filter(desc.filter)
            .mipmap_mode(if desc.filter == vk::Filter::NEAREST {
                vk::SamplerMipmapMode::NEAREST
            } else {
                vk::SamplerMipmapMode::LINEAR
            })
            .address_mode_u(desc.address)
            .address_mode_v(desc.address)
            .address_mode_w(desc.address)
            .anisotropy_enable(max_anisotropy > 1.0)
            .max_anisotropy(max_anisotropy)
            .min_lod(0.0)
            .max_lod(if desc.mipmaps {
                vk::LOD_CLAMP_NONE
            } else {
                0.0
            });
        let raw = unsafe { device.raw.create_sampler(&info, None) }.call("vkCreateSampler")?;
        Ok(Sampler {
            device: device.clone(),
            raw,
        })
    }
}

impl Drop for Sampler {
    fn drop(&mut self) {
        unsafe { self.device.raw.destroy_sampler(self.raw, None) };
    }
}
