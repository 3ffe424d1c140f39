//! tmtechs: surface-detail techniques on raw Vulkan, timed with GPU timestamps and measured against
//! an exact ground truth. The library holds everything; `main.rs` is the thin command line.

pub mod bench;
pub mod cli;
pub mod formats;
pub mod fuzz_entry;
pub mod geometry;
pub mod gpu;
pub mod heap;
pub mod model;
pub mod permutation;
pub mod progress;
pub mod provenance;
pub mod render;
pub mod shaders;
pub mod surface;
#[cfg(test)]
pub(crate) mod test_dir;
pub mod viewer;
pub mod vk;
