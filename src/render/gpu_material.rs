//! A material on the GPU: the maps its plan needs, its parameter block and its descriptor set.
//! Maps the technique does not read are never created; their bindings point at shared 1x1 neutral
//! textures (`Fallbacks`), so every permutation shares one set layout.

use super::plan::MapNeeds;
use super::uniforms::MaterialUniforms;
use crate::scene::texture::{TexelFormat, TextureData};
use crate::vk::descriptors::{write_set, Binding, DescriptorPool, DescriptorSetLayout};
use crate::vk::{Buffer, BufferDesc, Commands, Device, Image, ImageDesc, VkResult};
use ash::vk;
use std::sync::Arc;

/// The material set's bindings, in order (glsl/include/material.glsl).
pub const MATERIAL_BINDINGS: [vk::DescriptorType; 6] = [
    vk::DescriptorType::UNIFORM_BUFFER,
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // colour
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // normal
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // height
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // specular
    vk::DescriptorType::COMBINED_IMAGE_SAMPLER, // ambient occlusion
];

/// Uploads a CPU texture. Colour-like maps get a mip chain; the height map gets exactly one level
/// (DESIGN section 5 reads it at mip 0, and the searches' implicit-LOD samples then agree).
pub fn upload_texture(
    device: &Arc<Device>,
    commands: &mut Commands,
    texture: &TextureData,
) -> VkResult<Image> {
    let (format, mips) = match texture.format {
        TexelFormat::Rgba8Srgb => (vk::Format::R8G8B8A8_SRGB, true),
        TexelFormat::Rgba8Unorm => (vk::Format::R8G8B8A8_UNORM, true),
        TexelFormat::R16Unorm => (vk::Format::R16_UNORM, false),
    };
    let image = Image::new(
        device,
        &ImageDesc::texture(texture.width, texture.height, format, mips, &texture.label),
    )?;
    image.upload(commands, &texture.data)?;
    Ok(image)
}

/// 1x1 neutral maps bound where a material has no map of that kind.
pub struct Fallbacks {
    pub white_srgb: Image,
    pub flat_normal: Image,
    pub height_top: Image,
    pub white_linear: Image,
}

impl Fallbacks {
    pub fn new(device: &Arc<Device>, commands: &mut Commands) -> VkResult<Self> {
        let solid = |rgba: [u8; 4], srgb: bool, label: &str, commands: &mut Commands| {
            upload_texture(
                device,
                commands,
                &TextureData::solid_rgba8(rgba, srgb, label),
            )
        };
        Ok(Fallbacks {
            white_srgb: solid([255, 255, 255, 255], true, "fallback colour", commands)?,
            flat_normal: solid([128, 128, 255, 255], false, "fallback normal", commands)?,
            height_top: upload_texture(
                device,
                commands,
                &TextureData::from_heights(1, 1, &[1.0], "fallback height"),
            )?,
            white_linear: solid([255, 255, 255, 255], false, "fallback linear", commands)?,
        })
    }
}

/// The CPU maps of one material, already filtered by its `MapNeeds`.
#[derive(Default)]
pub struct MaterialMaps {
    pub colour: Option<TextureData>,
    pub normal: Option<TextureData>,
    pub height: Option<TextureData>,
    pub specular: Option<TextureData>,
    pub ao: Option<TextureData>,
}

/// Owns a material's images and uniform buffer; its descriptor set lives in the renderer's pool.
pub struct GpuMaterial {
    pub colour: Option<Image>,
    pub normal: Option<Image>,
    pub height: Option<Image>,
    pub specular: Option<Image>,
    pub ao: Option<Image>,
    pub uniforms: Buffer,
    pub set: vk::DescriptorSet,
    pub needs: MapNeeds,
}

/// The two samplers a material uses.
pub struct MaterialSamplers {
    pub maps: vk::Sampler,
    pub height: vk::Sampler,
}

impl GpuMaterial {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        device: &Arc<Device>,
        commands: &mut Commands,
        maps: &MaterialMaps,
        needs: MapNeeds,
        uniforms: &MaterialUniforms,
        pool: &DescriptorPool,
        layout: &DescriptorSetLayout,
        fallbacks: &Fallbacks,
        samplers: &MaterialSamplers,
    ) -> VkResult<Self> {
        let mut upload = |t: &Option<TextureData>| -> VkResult<Option<Image>> {
            t.as_ref()
                .map(|t| upload_texture(device, commands, t))
                .transpose()
        };
        let colour = upload(&maps.colour)?;
        let normal = upload(&maps.normal)?;
        let height = upload(&maps.height)?;
        let specular = upload(&maps.specular)?;
        let ao = upload(&maps.ao)?;
        let size = std::mem::size_of::<MaterialUniforms>() as u64;
        let buffer = Buffer::with_data(
            device,
            &BufferDesc::uniform(size, "material uniforms"),
            std::slice::from_ref(uniforms),
        )?;
        let set = pool.allocate(layout)?;
        let view =
            |image: &Option<Image>, fallback: &Image| image.as_ref().unwrap_or(fallback).view;
        write_set(
            device,
            set,
            &[
                Binding::Uniform(buffer.raw, size),
                Binding::Texture(view(&colour, &fallbacks.white_srgb), samplers.maps),
                Binding::Texture(view(&normal, &fallbacks.flat_normal), samplers.maps),
                Binding::Texture(view(&height, &fallbacks.height_top), samplers.height),
                Binding::Texture(view(&specular, &fallbacks.white_linear), samplers.maps),
                Binding::Texture(view(&ao, &fallbacks.white_linear), samplers.maps),
            ],
        );
        Ok(GpuMaterial {
            colour,
            normal,
            height,
            specular,
            ao,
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
