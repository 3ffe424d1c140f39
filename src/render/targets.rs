//! The scene pass's attachments: HDR colour, depth and (when measuring) the final texture
//! coordinate and the cost per pixel, and the index of the material each pixel shows.

use crate::vk::{Device, Image, ImageDesc, VkResult};
use ash::vk;
use std::sync::Arc;

pub const HDR_FORMAT: vk::Format = vk::Format::R16G16B16A16_SFLOAT;
pub const DEPTH_FORMAT: vk::Format = vk::Format::D32_SFLOAT;
/// The measurement attachment: final uv (xy, NaN where no surface), height-map reads (z) and
/// loop-cap hits (w) per pixel (glsl/include/cost.glsl).
pub const UV_FORMAT: vk::Format = vk::Format::R32G32B32A32_SFLOAT;
/// The material-id attachment: the scene material index of the pixel's surface, `NO_MATERIAL`
/// where none (the benchmark attributes pixels to materials with it).
pub const MATERIAL_FORMAT: vk::Format = vk::Format::R32_UINT;
/// The material id of a pixel that shows no surface (the attachment's clear value).
pub const NO_MATERIAL: u32 = u32::MAX;

/// Owns the scene pass's images.
pub struct SceneTargets {
    pub hdr: Image,
    pub depth: Image,
    /// Present only when measuring.
    pub uv: Option<Image>,
    /// Present only when measuring.
    pub material: Option<Image>,
}

impl SceneTargets {
    pub fn new(device: &Arc<Device>, extent: vk::Extent2D, measure: bool) -> VkResult<Self> {
        let (w, h) = (extent.width, extent.height);
        Ok(SceneTargets {
            hdr: Image::new(
                device,
                &ImageDesc::colour_target(w, h, HDR_FORMAT, "hdr colour"),
            )?,
            depth: Image::new(
                device,
                &ImageDesc::depth_target(w, h, DEPTH_FORMAT, "depth"),
            )?,
            uv: if measure {
                Some(Image::new(
                    device,
                    &ImageDesc::colour_target(w, h, UV_FORMAT, "measured uv"),
                )?)
            } else {
                None
            },
            material: if measure {
                Some(Image::new(
                    device,
                    &ImageDesc::colour_target(w, h, MATERIAL_FORMAT, "material id"),
                )?)
            } else {
                None
            },
        })
    }

    /// The measurement attachments, when measuring: measured uv, material id.
    pub fn measurement(&self) -> impl Iterator<Item = &Image> {
        self.uv.iter().chain(&self.material)
    }

    /// Colour formats of the surface pipelines, in attachment order.
    pub fn colour_formats(measure: bool) -> &'static [vk::Format] {
        if measure {
            &[HDR_FORMAT, UV_FORMAT, MATERIAL_FORMAT]
        } else {
            &[HDR_FORMAT]
        }
    }
}
