//! The timing protocol: interleaved rounds until the medians converge, and the statistics of repeated
//! GPU timings.

pub mod rounds;
pub mod stats;
