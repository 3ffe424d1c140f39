//! What each frame in flight owns: its frame uniforms and their descriptor set, and its queries.
//! A slot may be rewritten only after the GPU has finished the frame that last used it.

use super::material_times::MaterialTimes;
use super::uniforms::FrameUniforms;
use super::{PassTimings, SurfaceLayouts};
use crate::vk::descriptors::{write_set, Binding, DescriptorPool};
use crate::vk::query::{PipelineStatistics, TimestampQueries};
use crate::vk::{Buffer, BufferDesc, Device, VkError, VkResult};
use ash::vk;
use std::sync::Arc;

/// Owns one frame's uniform buffer, descriptor set (in the slot's pool) and queries.
pub struct FrameSlot {
    pub uniforms: Buffer,
    pub set: vk::DescriptorSet,
    pub timestamps: Option<TimestampQueries>,
    pub statistics: Option<PipelineStatistics>,
    /// The timestamps of each material's draws, while the renderer times materials.
    pub materials: Option<MaterialTimes>,
    _pool: DescriptorPool,
}

impl FrameSlot {
    pub fn new(device: &Arc<Device>, layouts: &SurfaceLayouts) -> VkResult<Self> {
        let size = std::mem::size_of::<FrameUniforms>() as u64;
        let uniforms = Buffer::new(device, &BufferDesc::uniform(size, "frame uniforms"))?;
        let pool = DescriptorPool::new(device, 1, &[(vk::DescriptorType::UNIFORM_BUFFER, 1)])?;
        let set = pool.allocate(&layouts.frame)?;
        write_set(device, set, &[Binding::Uniform(uniforms.raw, size)]);
        Ok(FrameSlot {
            uniforms,
            set,
            // Timestamps 0: before the scene pass, 1: after its left half (a split view) or the
            // same as 2, 2: after the scene pass, 3: after the post passes. All four are written
            // every frame, so reading them never waits on an unwritten query.
            timestamps: TimestampQueries::new(device, 4).ok(),
            statistics: PipelineStatistics::new(device)?,
            materials: None,
            _pool: pool,
        })
    }

    /// The GPU times of the frame last recorded in this slot; call after its fence.
    pub fn timings(&self) -> Result<Option<PassTimings>, VkError> {
        let Some(q) = &self.timestamps else {
            return Ok(None);
        };
        let ns = q.read_ns()?;
        let counts = self.statistics.as_ref().map(|f| f.read()).transpose()?;
        Ok(Some(PassTimings {
            scene_ms: (ns[2] - ns[0]) * 1e-6,
            post_ms: (ns[3] - ns[2]) * 1e-6,
            fragments: counts.map(|c| c.fragments),
            primitives: counts.map(|c| c.primitives),
            halves_ms: [(ns[1] - ns[0]) * 1e-6, (ns[2] - ns[1]) * 1e-6],
        }))
    }
}
