//! The project's own generated texture sets by name, and what each offers: known without generating
//! one, because a material's permutation depends on it. `surface::texgen` generates them.

/// The names [`crate::surface::texgen::by_name`] knows, in a stable order.
pub const NAMES: [&str; 7] = [
    "bricks", "tiles", "sine", "flat", "spikes", "terraces", "noise",
];

/// Whether generated set `name` has AO and specular maps (known without generating it, so the plan
/// can pick a permutation before anything is loaded).
pub fn has_ao_specular(name: &str) -> bool {
    matches!(name, "bricks" | "tiles")
}
