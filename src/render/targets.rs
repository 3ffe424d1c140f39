//! The scene pass's attachments: HDR colour, depth and (when measuring) the final texture
//! coordinate and the cost per pixel.

use crate::vk::{Device, Image, ImageDesc, VkResult};
use ash::vk;
use std::sync::Arc;

pub const HDR_FORMAT: vk::Format = vk::Format::R16G16B16A16_SFLOAT;
pub const DEPTH_FORMAT: vk::Format = vk::Format::D32_SFLOAT;
/// The measurement attachment: final uv (xy, NaN where no surface), height-map reads (z) and
/// loop-cap hits (w) per pixel (glsl/include/cost.glsl).
pub const UV_FORMAT: vk::Format = vk::Format::R32G32B32A32_SFLOAT;

/// Owns the scene pass's images.
pub struct SceneTargets {
    pub hdr: Image,
    pub depth: Image,
    /// Present only when measuring.
    pub uv: Option<Image>,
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
        })
    }

    /// Colour formats of the surface pipelines, in attachment order.
    pub fn colour_formats(measure: bool) -> &'static [vk::Format] {
        if measure {
            &[HDR_FORMAT, UV_FORMAT]
        } else {
            &[HDR_FORMAT]
        }
    }
}
