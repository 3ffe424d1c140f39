//! The timing protocol: interleaved rounds until the medians (of each row's ratio to a baseline
//! timed next to it, or of its milliseconds) converge, the rows' results from them, and the
//! statistics of repeated GPU timings.

pub mod rounds;
pub mod rows;
pub mod stats;
