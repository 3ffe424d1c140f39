//! Thin owners of Vulkan objects, one module per concept. No rendering policy lives here: the
//! renderer (`crate::render`) decides what to create; these types only create, hold and destroy.
//!
//! Every object holds an `Arc` of what it was created from and destroys itself in `Drop`, so
//! destruction runs in reverse order of creation and the validation layer's leak report at shutdown
//! stays empty.

pub mod barrier;
pub mod buffer;
pub mod commands;
pub mod debug;
pub mod descriptors;
pub mod device;
pub mod error;
pub mod image;
pub mod instance;
pub mod pipeline;
pub mod query;
pub mod sampler;
pub mod swapchain;

pub use ash::vk;
pub use buffer::{Buffer, BufferDesc};
pub use commands::Commands;
pub use device::{Device, DeviceDesc, PhysicalDeviceInfo};
pub use error::{VkError, VkResult, VkResultExt};
pub use image::{Image, ImageDesc};
pub use instance::{Instance, InstanceDesc};
