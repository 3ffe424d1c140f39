//! GPU time per material: a timestamp before the scene pass's first draw and after each
//! run of draws that share a material (the draws are sorted by pipeline and material, so a run is
//! usually a material's every draw), summed per material. Off unless asked for
//! (`Renderer::time_materials`): on tiling GPUs timestamps inside a pass say little, and on
//! lavapipe each one makes the driver rasterize what it has binned so far, which costs time of its
//! own; the benchmark turns it on for scenes of several materials.

use super::scene_gpu::DrawItem;
use crate::vk::query::TimestampQueries;
use crate::vk::{Device, VkResult};
use ash::vk;
use std::sync::Arc;

/// The material of each run of consecutive draws with the same material, in draw order.
pub fn spans(draws: &[DrawItem]) -> Vec<usize> {
    let mut spans: Vec<usize> = draws.iter().map(|d| d.material).collect();
    spans.dedup();
    spans
}

/// Whether draw `index` is the last of its run.
pub fn ends_span(draws: &[DrawItem], index: usize) -> bool {
    draws
        .get(index + 1)
        .is_none_or(|next| next.material != draws[index].material)
}

/// Owns one frame slot's timestamps of the material runs.
pub struct MaterialTimes {
    queries: TimestampQueries,
    spans: Vec<usize>,
    materials: usize,
}

impl MaterialTimes {
    pub fn new(device: &Arc<Device>, spans: Vec<usize>, materials: usize) -> VkResult<Self> {
        Ok(MaterialTimes {
            queries: TimestampQueries::new(device, spans.len() as u32 + 1)?,
            spans,
            materials,
        })
    }

    /// Whether these queries fit draws whose runs are `spans` over `materials` materials.
    pub fn fits(&self, spans: &[usize], materials: usize) -> bool {
        self.spans == spans && self.materials == materials
    }

    /// Resets the queries; record outside a render pass instance, before `start`.
    pub fn reset(&self, cmd: vk::CommandBuffer) {
        self.queries.reset(cmd);
    }

    /// The timestamp before the first draw.
    pub fn start(&self, cmd: vk::CommandBuffer) {
        self.queries
            .write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, 0);
    }

    /// The timestamp after run `span`'s last draw.
    pub fn end_span(&self, cmd: vk::CommandBuffer, span: usize) {
        let index = span as u32 + 1;
        self.queries
            .write(cmd, vk::PipelineStageFlags2::BOTTOM_OF_PIPE, index);
    }

    /// Milliseconds per scene material of the frame last recorded (0 for a material not drawn).
    pub fn read_ms(&self) -> VkResult<Vec<f64>> {
        let ns = self.queries.read_ns()?;
        let mut ms = vec![0.0; self.materials];
        for (span, material) in self.spans.iter().enumerate() {
            ms[*material] += (ns[span + 1] - ns[span]).max(0.0) * 1e-6;
        }
        Ok(ms)
    }
}
