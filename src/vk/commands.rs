//! Command pool, command buffers and submission: a reusable primary buffer with its fence, and
//! one-shot submissions for uploads and readbacks.

use super::device::Device;
use super::{VkResult, VkResultExt};
use ash::vk;
use std::sync::Arc;

/// Owns a command pool, one primary command buffer and the fence of its last submission.
pub struct Commands {
    device: Arc<Device>,
    pool: vk::CommandPool,
    pub cmd: vk::CommandBuffer,
    fence: vk::Fence,
    /// Whether a submission may still be running (the fence is unsignalled).
    pending: bool,
}

impl Commands {
    pub fn new(device: &Arc<Device>) -> VkResult<Self> {
        let pool_info = vk::CommandPoolCreateInfo::default()
            .queue_family_index(device.queue_family)
            .flags(vk::CommandPoolCreateFlags::RESET_COMMAND_BUFFER);
        let pool = unsafe { device.raw.create_command_pool(&pool_info, None) }
            .call("vkCreateCommandPool")?;
        let alloc = vk::CommandBufferAllocateInfo::default()
            .command_pool(pool)
            .level(vk::CommandBufferLevel::PRIMARY)
            .command_buffer_count(1);
        let cmd = match unsafe { device.raw.allocate_command_buffers(&alloc) } {
            Ok(b) => b[0],
            Err(result) => {
                unsafe { device.raw.destroy_command_pool(pool, None) };
                return Err(super::VkError::Call {
                    call: "vkAllocateCommandBuffers",
                    result,
                });
            }
        };
        let fence = match unsafe {
            device
                .raw
                .create_fence(&vk::FenceCreateInfo::default(), None)
        } {
            Ok(f) => f,
            Err(result) => {
                unsafe { device.raw.destroy_command_pool(pool, None) };
                return Err(super::VkError::Call {
                    call: "vkCreateFence",
                    result,
                });
            }
        };
        Ok(Commands {
            device: device.clone(),
            pool,
            cmd,
            fence,
            pending: false,
        })
    }

    /// The pool, for a library that records its own one-shot buffers (egui's texture uploads).
    pub fn pool(&self) -> vk::CommandPool {
        self.pool
    }

    /// Waits for the previous submission (if any), then begins recording.
    pub fn begin(&mut self) -> VkResult<vk::CommandBuffer> {
        self.wait()?;
        let raw = &self.device.raw;
        unsafe {
            raw.reset_command_buffer(self.cmd, vk::CommandBufferResetFlags::empty())
                .call("vkResetCommandBuffer")?;
            let info = vk::CommandBufferBeginInfo::default()
                .flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT);
            raw.begin_command_buffer(self.cmd, &info)
                .call("vkBeginCommandBuffer")?;
        }
        Ok(self.cmd)
    }

    /// Ends recording and submits, waiting on and signalling the given semaphores (the window's
    /// acquire/present pair; empty for headless work).
    pub fn submit(
        &mut self,
        wait: &[(vk::Semaphore, vk::PipelineStageFlags2)],
        signal: &[vk::Semaphore],
    ) -> VkResult<()> {
        let raw = &self.device.raw;
        unsafe { raw.end_command_buffer(self.cmd) }.call("vkEndCommandBuffer")?;
        let waits: Vec<_> = wait
            .iter()
            .map(|(s, stage)| {
                vk::SemaphoreSubmitInfo::default()
                    .semaphore(*s)
                    .stage_mask(*stage)
            })
            .collect();
        let signals: Vec<_> = signal
            .iter()
            .map(|s| {
                vk::SemaphoreSubmitInfo::default()
                    .semaphore(*s)
                    .stage_mask(vk::PipelineStageFlags2::ALL_COMMANDS)
            })
            .collect();
        let cmds = [vk::CommandBufferSubmitInfo::default().command_buffer(self.cmd)];
        let submit = vk::SubmitInfo2::default()
            .wait_semaphore_infos(&waits)
            .command_buffer_infos(&cmds)
            .signal_semaphore_infos(&signals);
        unsafe { raw.queue_submit2(self.device.queue, &[submit], self.fence) }
            .call("vkQueueSubmit2")?;
        self.pending = true;
        Ok(())
    }

    /// Waits for the last submission to finish.
    pub fn wait(&mut self) -> VkResult<()> {
        if self.pending {
            let raw = &self.device.raw;
            unsafe {
                raw.wait_for_fences(&[self.fence], true, u64::MAX)
                    .call("vkWaitForFences")?;
                raw.reset_fences(&[self.fence]).call("vkResetFences")?;
            }
            self.pending = false;
        }
        Ok(())
    }

    /// Records with `record`, submits and waits: for uploads and readbacks.
    pub fn run_once(&mut self, record: impl FnOnce(vk::CommandBuffer)) -> VkResult<()> {
        let cmd = self.begin()?;
        record(cmd);
        self.submit(&[], &[])?;
        self.wait()
    }
}

impl Drop for Commands {
    fn drop(&mut self) {
        // SAFETY: wait so the GPU is done with the buffer before it is freed with its pool.
        let _ = self.wait();
        unsafe {
            self.device.raw.destroy_fence(self.fence, None);
            self.device.raw.destroy_command_pool(self.pool, None);
        }
    }
}
