//! The font the charts and the heat maps' legends write with.

use plotters::style::FontStyle;
use std::sync::Once;

/// Plotters draws text with ab_glyph from a registered font (the machine has no fontconfig); the
/// font comes from egui's font crate.
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}
