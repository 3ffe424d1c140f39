//! The exact ground truth: the CPU oracle that intersects a view ray with the bilinear height field,
//! and every pixel's exact texture coordinate from it.

pub mod ground_truth;
pub mod oracle;
