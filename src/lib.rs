//! tmtechs: surface-detail techniques on raw Vulkan, timed with GPU timestamps and measured against
//! an exact ground truth. The library holds everything; `main.rs` is the thin command line.

pub mod app;
pub mod bench;
pub mod cli;
pub mod fuzz_entry;
pub mod gpu;
pub mod heap;
pub mod permutation;
pub mod provenance;
pub mod render;
pub mod scene;
pub mod shaders;
pub mod vk;
