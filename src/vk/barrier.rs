//! Image layout transitions with synchronization2, spelled out at each call site's need.

use ash::vk;

/// One image memory barrier: from (stage, access, layout) to (stage, access, layout).
#[derive(Clone, Copy, Debug)]
pub struct ImageTransition {
    pub image: vk::Image,
    pub aspect: vk::ImageAspectFlags,
    pub base_mip: u32,
    pub mip_count: u32,
    pub src: (vk::PipelineStageFlags2, vk::AccessFlags2, vk::ImageLayout),
    pub dst: (vk::PipelineStageFlags2, vk::AccessFlags2, vk::ImageLayout),
}

impl ImageTransition {
    /// All mips of a colour image.
    pub fn colour(
        image: vk::Image,
        src: (vk::PipelineStageFlags2, vk::AccessFlags2, vk::ImageLayout),
        dst: (vk::PipelineStageFlags2, vk::AccessFlags2, vk::ImageLayout),
    ) -> Self {
        ImageTransition {
            image,
            aspect: vk::ImageAspectFlags::COLOR,
            base_mip: 0,
            mip_count: vk::REMAINING_MIP_LEVELS,
            src,
            dst,
        }
    }
}

/// Records the transitions in one `vkCmdPipelineBarrier2`.
pub fn transition(device: &ash::Device, cmd: vk::CommandBuffer, transitions: &[ImageTransition]) {
    let barriers: Vec<_> = transitions
        .iter()
        .map(|t| {
            vk::ImageMemoryBarrier2::default()
                .image(t.image)
                .src_stage_mask(t.src.0)
                .src_access_mask(t.src.1)
                .old_layout(t.src.2)
                .dst_stage_mask(t.dst.0)
                .dst_access_mask(t.dst.1)
                .new_layout(t.dst.2)
                .src_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
                .dst_queue_family_index(vk::QUEUE_FAMILY_IGNORED)
                .subresource_range(vk::ImageSubresourceRange {
                    aspect_mask: t.aspect,
                    base_mip_level: t.base_mip,
                    level_count: t.mip_count,
                    base_array_layer: 0,
                    layer_count: 1,
                })
        })
        .collect();
    let dependency = vk::DependencyInfo::default().image_memory_barriers(&barriers);
    // SAFETY: cmd is in the recording state (the caller's contract).
    unsafe { device.cmd_pipeline_barrier2(cmd, &dependency) };
}

/// Common (stage, access, layout) states.
pub mod state {
    use ash::vk::{AccessFlags2 as A, ImageLayout as L, PipelineStageFlags2 as S};

    pub const UNDEFINED: (S, A, L) = (S::TOP_OF_PIPE, A::NONE, L::UNDEFINED);
    pub const TRANSFER_DST: (S, A, L) = (S::TRANSFER, A::TRANSFER_WRITE, L::TRANSFER_DST_OPTIMAL);
    pub const TRANSFER_SRC: (S, A, L) = (S::TRANSFER, A::TRANSFER_READ, L::TRANSFER_SRC_OPTIMAL);
    pub const COLOUR_ATTACHMENT: (S, A, L) = (
        S::COLOR_ATTACHMENT_OUTPUT,
        A::from_raw(A::COLOR_ATTACHMENT_WRITE.as_raw() | A::COLOR_ATTACHMENT_READ.as_raw()),
        L::COLOR_ATTACHMENT_OPTIMAL,
    );
    pub const DEPTH_ATTACHMENT: (S, A, L) = (
        S::from_raw(S::EARLY_FRAGMENT_TESTS.as_raw() | S::LATE_FRAGMENT_TESTS.as_raw()),
        A::from_raw(
            A::DEPTH_STENCIL_ATTACHMENT_WRITE.as_raw() | A::DEPTH_STENCIL_ATTACHMENT_READ.as_raw(),
        ),
        L::DEPTH_ATTACHMENT_OPTIMAL,
    );
    /// Sampled by any graphics stage (textures are read by vertex, tessellation and fragment).
    pub const SHADER_READ: (S, A, L) = (
        S::ALL_GRAPHICS,
        A::SHADER_SAMPLED_READ,
        L::SHADER_READ_ONLY_OPTIMAL,
    );
    pub const PRESENT: (S, A, L) = (S::BOTTOM_OF_PIPE, A::NONE, L::PRESENT_SRC_KHR);
}
