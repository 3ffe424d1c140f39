//! The error type of the Vulkan layer. Every failing call says which call it was.

use ash::vk;

#[derive(thiserror::Error, Debug)]
pub enum VkError {
    #[error("{call} failed: {result}")]
    Call {
        call: &'static str,
        result: vk::Result,
    },
    #[error("cannot load the Vulkan loader (libvulkan.so.1; on Debian: apt install libvulkan1 mesa-vulkan-drivers): {0}")]
    Loading(#[from] ash::LoadingError),
    #[error("GPU memory allocation for `{name}` failed: {source}")]
    Allocation {
        name: String,
        source: gpu_allocator::AllocationError,
    },
    #[error("{0}")]
    Unsupported(String),
}

pub type VkResult<T> = Result<T, VkError>;

/// Names the call that produced a `vk::Result` error: `unsafe { device.create_x(..) }.call("vkCreateX")?`.
pub trait VkResultExt<T> {
    fn call(self, call: &'static str) -> VkResult<T>;
}

impl<T> VkResultExt<T> for Result<T, vk::Result> {
    fn call(self, call: &'static str) -> VkResult<T> {
        self.map_err(|result| VkError::Call { call, result })
    }
}
