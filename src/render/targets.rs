//! The scene pass's attachments: HDR colour, depth and (when measuring) the final texture
//! coordinate and the cost per pixel, and the index of the material each pixel shows.

use crate::vk::barrier::state;
use crate::vk::{Buffer, Commands, Device, Image, ImageDesc, VkResult};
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

/// One pixel of the measurement attachment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// The final texture coordinate; NaN where the pixel shows no surface.
    pub uv: [f32; 2],
    /// Height-map reads the pixel's fragment made (0 where no surface).
    pub samples: f32,
    /// How many of its loops stopped at their iteration cap.
    pub loop_caps: f32,
    /// The scene material index of its surface, `targets::NO_MATERIAL` where none.
    pub material: u32,
}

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

    /// The measurement attachments read back, one [`Measured`] per pixel (row 0 at the top); `None`
    /// when not measuring. The GPU must be done with the frame that wrote them, which left them
    /// colour attachments.
    pub fn read_measure(&self, commands: &mut Commands) -> VkResult<Option<Vec<Measured>>> {
        let Some(readback) = self.measure_readback()? else {
            return Ok(None);
        };
        self.copy_measure(commands, &readback)?;
        Ok(Some(readback.measured(self).collect()))
    }

    /// Host buffers that hold the measurement attachments at their current size; `None` when not
    /// measuring.
    pub fn measure_readback(&self) -> VkResult<Option<MeasureReadback>> {
        let (Some(uv), Some(material)) = (&self.uv, &self.material) else {
            return Ok(None);
        };
        Ok(Some(MeasureReadback {
            uv: uv.readback_buffer(16)?,
            material: material.readback_buffer(4)?,
            pixels: Self::pixels(uv),
        }))
    }

    fn pixels(image: &Image) -> usize {
        let e = image.extent();
        e.width as usize * e.height as usize
    }

    /// Copies the measurement attachments into `into` (large enough) and waits, as
    /// [`SceneTargets::read_measure`] does.
    pub fn copy_measure(&self, commands: &mut Commands, into: &MeasureReadback) -> VkResult<()> {
        commands.run_once(|cmd| self.record_measure_copy(cmd, into))
    }

    /// Records the copy of the measurement attachments into `into` (large enough) in `cmd`,
    /// after the frame that writes them: `into` holds them once that submission is done.
    pub fn record_measure_copy(&self, cmd: vk::CommandBuffer, into: &MeasureReadback) {
        debug_assert_eq!(UV_FORMAT, vk::Format::R32G32B32A32_SFLOAT);
        debug_assert_eq!(MATERIAL_FORMAT, vk::Format::R32_UINT);
        if let (Some(uv), Some(material)) = (&self.uv, &self.material) {
            debug_assert!(into.fits(self));
            uv.record_copy_into(cmd, state::COLOUR_ATTACHMENT, &into.uv);
            material.record_copy_into(cmd, state::COLOUR_ATTACHMENT, &into.material);
        }
    }

    /// Per scene material that covers a pixel, the share of its pixels whose loops stopped at
    /// their cap (the viewer warns where it is large).
    pub fn loop_cap_shares(
        measured: impl IntoIterator<Item = Measured>,
    ) -> std::collections::BTreeMap<u32, f64> {
        let mut counts = std::collections::BTreeMap::<u32, (usize, usize)>::new();
        for m in measured.into_iter().filter(|m| m.uv[0].is_finite()) {
            let c = counts.entry(m.material).or_default();
            c.0 += 1;
            c.1 += usize::from(m.loop_caps > 0.0);
        }
        counts
            .into_iter()
            .map(|(material, (covered, capped))| (material, capped as f64 / covered as f64))
            .collect()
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

/// The measurement attachments' host copies ([`SceneTargets::measure_readback`]): a driver that
/// reads them often keeps one and makes a new one only when the targets outgrow it.
pub struct MeasureReadback {
    uv: Buffer,
    material: Buffer,
    /// How many pixels the buffers hold.
    pixels: usize,
}

impl MeasureReadback {
    /// Whether these buffers can hold `targets`' measurement attachments.
    pub fn fits(&self, targets: &SceneTargets) -> bool {
        targets
            .uv
            .as_ref()
            .is_some_and(|uv| SceneTargets::pixels(uv) <= self.pixels)
    }

    /// The pixels of the last copy from `targets`, row 0 at the top.
    pub fn measured(&self, targets: &SceneTargets) -> impl Iterator<Item = Measured> + '_ {
        let n = targets.uv.as_ref().map_or(0, SceneTargets::pixels);
        let word = |b: &[u8]| [b[0], b[1], b[2], b[3]];
        let f = move |b: &[u8]| f32::from_le_bytes(word(b));
        self.uv
            .mapped()
            .chunks_exact(16)
            .zip(self.material.mapped().chunks_exact(4))
            .take(n)
            .map(move |(b, id)| Measured {
                uv: [f(&b[0..4]), f(&b[4..8])],
                samples: f(&b[8..12]),
                loop_caps: f(&b[12..16]),
                material: u32::from_le_bytes(word(id)),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loop_cap_shares_count_covered_pixels_per_material() {
        let px = |material: u32, covered: bool, caps: f32| Measured {
            uv: if covered { [0.5, 0.5] } else { [f32::NAN; 2] },
            samples: 1.0,
            loop_caps: caps,
            material,
        };
        let measured = [
            px(0, true, 1.0),
            px(0, true, 0.0),
            px(0, true, 0.0),
            px(0, true, 2.0),
            px(3, true, 0.0),
            px(NO_MATERIAL, false, 0.0),
        ];
        let shares = SceneTargets::loop_cap_shares(measured);
        assert_eq!(shares.into_iter().collect::<Vec<_>>(), [(0, 0.5), (3, 0.0)]);
    }
}
