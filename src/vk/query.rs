//! GPU queries: timestamps (64-bit, converted with the device's `timestampPeriod`, reset before each
//! use) and pipeline statistics (primitives clipped and fragments shaded).

use super::device::Device;
use super::{VkError, VkResult, VkResultExt};
use ash::vk;
use std::sync::Arc;

/// Owns a timestamp query pool of `count` queries.
pub struct TimestampQueries {
    device: Arc<Device>,
    pool: vk::QueryPool,
    count: u32,
    /// Nanoseconds per tick.
    period_ns: f64,
}

impl TimestampQueries {
    pub fn new(device: &Arc<Device>, count: u32) -> VkResult<Self> {
        let limits = &device.physical.limits;
        if limits.timestamp_compute_and_graphics == vk::FALSE || limits.timestamp_period == 0.0 {
            return Err(VkError::Unsupported(format!(
                "device `{}` has no timestamp queries on graphics queues",
                device.physical.name
            )));
        }
        let info = vk::QueryPoolCreateInfo::default()
            .query_type(vk::QueryType::TIMESTAMP)
            .query_count(count);
        let pool =
            unsafe { device.raw.create_query_pool(&info, None) }.call("vkCreateQueryPool")?;
        Ok(TimestampQueries {
            device: device.clone(),
            pool,
            count,
            period_ns: limits.timestamp_period as f64,
        })
    }

    /// Resets all queries; record before the first `write` of a frame.
    pub fn reset(&self, cmd: vk::CommandBuffer) {
        unsafe {
            self.device
                .raw
                .cmd_reset_query_pool(cmd, self.pool, 0, self.count)
        };
    }

    /// Writes timestamp `index` when all earlier work has passed `stage`.
    pub fn write(&self, cmd: vk::CommandBuffer, stage: vk::PipelineStageFlags2, index: u32) {
        unsafe {
            self.device
                .raw
                .cmd_write_timestamp2(cmd, stage, self.pool, index)
        };
    }

    /// Reads all timestamps in nanoseconds (waits for them). Call after the frame's fence.
    pub fn read_ns(&self) -> VkResult<Vec<f64>> {
        let mut ticks = vec![0u64; self.count as usize];
        unsafe {
            self.device.raw.get_query_pool_results(
                self.pool,
                0,
                &mut ticks,
                vk::QueryResultFlags::TYPE_64 | vk::QueryResultFlags::WAIT,
            )
        }
        .call("vkGetQueryPoolResults")?;
        Ok(ticks.iter().map(|t| *t as f64 * self.period_ns).collect())
    }
}

impl Drop for TimestampQueries {
    fn drop(&mut self) {
        unsafe { self.device.raw.destroy_query_pool(self.pool, None) };
    }
}

/// What one pipeline-statistics query counted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PipelineCounts {
    /// Primitives that reached the clipper: the triangles drawn, after tessellation.
    pub primitives: u64,
    /// Fragment shader invocations.
    pub fragments: u64,
}

/// Owns a one-query pipeline-statistics pool counting clipping and fragment shader invocations.
pub struct PipelineStatistics {
    device: Arc<Device>,
    pool: vk::QueryPool,
}

impl PipelineStatistics {
    /// `None` when the device lacks `pipelineStatisticsQuery`.
    pub fn new(device: &Arc<Device>) -> VkResult<Option<Self>> {
        if !device.features.pipeline_statistics {
            return Ok(None);
        }
        let info = vk::QueryPoolCreateInfo::default()
            .query_type(vk::QueryType::PIPELINE_STATISTICS)
            .query_count(1)
            .pipeline_statistics(
                vk::QueryPipelineStatisticFlags::CLIPPING_INVOCATIONS
                    | vk::QueryPipelineStatisticFlags::FRAGMENT_SHADER_INVOCATIONS,
            );
        let pool =
            unsafe { device.raw.create_query_pool(&info, None) }.call("vkCreateQueryPool")?;
        Ok(Some(PipelineStatistics {
            device: device.clone(),
            pool,
        }))
    }

    /// Resets the query; record outside a render pass instance, before `begin`.
    pub fn reset(&self, cmd: vk::CommandBuffer) {
        unsafe { self.device.raw.cmd_reset_query_pool(cmd, self.pool, 0, 1) };
    }

    pub fn begin(&self, cmd: vk::CommandBuffer) {
        unsafe {
            self.device
                .raw
                .cmd_begin_query(cmd, self.pool, 0, vk::QueryControlFlags::empty())
        };
    }

    pub fn end(&self, cmd: vk::CommandBuffer) {
        unsafe { self.device.raw.cmd_end_query(cmd, self.pool, 0) };
    }

    /// The counts of the last frame (waits for them). Call after the frame's fence.
    pub fn read(&self) -> VkResult<PipelineCounts> {
        // One query of two counters, in the order of the flags' bits: clipping (bit 5) before
        // fragments (bit 7). ash takes the query count from the slice's length, the stride from
        // its element: one element of both counters.
        let mut value = [[0u64; 2]; 1];
        unsafe {
            self.device.raw.get_query_pool_results(
                self.pool,
                0,
                &mut value,
                vk::QueryResultFlags::TYPE_64 | vk::QueryResultFlags::WAIT,
            )
        }
        .call("vkGetQueryPoolResults")?;
        let [primitives, fragments] = value[0];
        Ok(PipelineCounts {
            primitives,
            fragments,
        })
    }
}

impl Drop for PipelineStatistics {
    fn drop(&mut self) {
        unsafe { self.device.raw.destroy_query_pool(self.pool, None) };
    }
}
