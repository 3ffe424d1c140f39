//! Geometry built on the CPU: the procedural shapes' meshes, tangent frames, vertex welding and the
//! stress scenes.

pub mod shapes;
pub mod stress;
pub mod tangents;
pub mod weld;
