//! The measurement (docs/architecture.md, section 9): the exact CPU oracle, the per-pixel ground
//! truth, error metrics, timing statistics, and the benchmark that runs them and writes its
//! reports.

pub mod chart;
pub mod cost;
pub mod flip;
pub mod ground_truth;
pub mod html;
pub mod metrics;
pub mod oracle;
pub mod outputs;
pub mod report;
pub mod rounds;
pub mod run;
pub mod scene_bench;
pub mod sets;
pub mod stability;
pub mod stability_inputs;
pub mod stats;
