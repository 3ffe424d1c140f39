//! The CPU side of the shaders' uniform blocks and push constants. Layouts mirror
//! `glsl/include/frame.glsl` and the material block `build.rs` writes from the parameter table
//! (std140: every member here is a vec4, a mat4 or a run of four scalars, so `#[repr(C)]` matches).

use crate::model::light::{Light, LightKind, MAX_LIGHTS};
use crate::model::material::{Material, NormalY};
use crate::model::material_params::{
    flag_bit, in_slot, Slot, Value, MAX_AUTO_BANDS, UNIFORM_FLOATS,
};
use crate::model::Scene;
use glam::{Mat4, Vec4};

#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct LightUniform {
    pub position_type: [f32; 4],
    pub direction: [f32; 4],
    pub colour_enabled: [f32; 4],
    pub terms: [f32; 4],
    pub attenuation: [f32; 4],
    pub cutoff: [f32; 4],
}

impl LightUniform {
    pub fn from_light(l: &Light) -> Self {
        let kind = match l.kind {
            LightKind::Directional => 0.0,
            LightKind::Point => 1.0,
            LightKind::Spot => 2.0,
        };
        let c = l.colour;
        LightUniform {
            position_type: [l.position.x, l.position.y, l.position.z, kind],
            direction: [l.direction.x, l.direction.y, l.direction.z, 0.0],
            colour_enabled: [c.x, c.y, c.z, if l.enabled { 1.0 } else { 0.0 }],
            terms: [l.ambient, l.diffuse, l.specular, 0.0],
            attenuation: [l.constant, l.linear, l.quadratic, 0.0],
            cutoff: [
                l.inner_deg.to_radians().cos(),
                l.outer_deg.to_radians().cos(),
                0.0,
                0.0,
            ],
        }
    }
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct FrameUniforms {
    pub view: [[f32; 4]; 4],
    pub proj: [[f32; 4]; 4],
    pub view_proj: [[f32; 4]; 4],
    pub eye: [f32; 4],
    pub term_switches: [f32; 4],
    pub limits: [f32; 4],
    pub lights: [LightUniform; MAX_LIGHTS],
}

/// What the tessellation stages need to know of the device and the frame.
#[derive(Clone, Copy, Debug)]
pub struct TessLimits {
    /// The device's `maxTessellationGenerationLevel`.
    pub max_level: f32,
    /// The triangle budget's scale of every factor (1 = the frame fits the budget).
    pub budget_scale: f32,
    /// The viewport's height in pixels (screen mode measures edges in pixels).
    pub viewport_height: f32,
}

impl FrameUniforms {
    pub fn new(scene: &Scene, aspect: f32, tess: TessLimits) -> Self {
        let view = scene.camera.view();
        let proj = scene.camera.projection(aspect);
        let mut lights = [LightUniform::default(); MAX_LIGHTS];
        for (dst, src) in lights.iter_mut().zip(&scene.lights) {
            *dst = LightUniform::from_light(src);
        }
        let s = &scene.settings;
        let on = |b: bool| if b { 1.0 } else { 0.0 };
        let eye = scene.camera.eye;
        FrameUniforms {
            view: view.to_cols_array_2d(),
            proj: proj.to_cols_array_2d(),
            view_proj: (proj * view).to_cols_array_2d(),
            eye: [eye.x, eye.y, eye.z, 1.0],
            term_switches: [
                on(s.ambient),
                on(s.diffuse),
                on(s.specular),
                scene.lights.len().min(MAX_LIGHTS) as f32,
            ],
            limits: [tess.max_level, tess.budget_scale, tess.viewport_height, 0.0],
            lights,
        }
    }
}

/// The material's uniform block: the parameter table's floats, then a fixed tail
/// (`model::material_params::glsl_block` writes the GLSL side of both).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct MaterialUniforms {
    /// One float per `Slot::Uniform` row of the parameter table, in its order, padded.
    pub params: [f32; UNIFORM_FLOATS],
    pub uv_bounds: [f32; 4],
    pub base_colour: [f32; 4],
    /// x: the `Slot::Flag` rows' bits.
    pub flags: [u32; 4],
    /// x: `normal_y_sign`, y: `cone_min_step`, z: `auto_band_deg`, w: `auto_band_count`.
    pub derived: [f32; 4],
    /// rgb: the emissive colour (linear).
    pub emissive: [f32; 4],
    /// `auto`'s bands (`model::tuning::AutoBands::uniforms`); zeros for other techniques.
    pub auto_bands: [[f32; 4]; MAX_AUTO_BANDS],
}

impl MaterialUniforms {
    /// `uv_bounds` is the uv range of the model that uses the material (for edge discard).
    pub fn new(m: &Material, uv_bounds: [f32; 4]) -> Self {
        let p = &m.params;
        let mut params = [0.0; UNIFORM_FLOATS];
        for (slot, row) in params.iter_mut().zip(in_slot(Slot::Uniform)) {
            *slot = (row.get)(p).as_f32();
        }
        let mut flags = 0;
        for row in in_slot(Slot::Flag) {
            if (row.get)(p) == Value::Switch(true) {
                flags |= flag_bit(row).unwrap_or(0);
            }
        }
        let b = m.base_colour;
        let e = m.emissive_colour;
        let normal_y_sign = match m.normal_y {
            NormalY::Dx => 1.0,
            NormalY::Gl => -1.0,
        };
        let (band_deg, band_count, auto_bands) = m
            .auto
            .as_ref()
            .map_or((90.0, 1.0, [[0.0; 4]; MAX_AUTO_BANDS]), |a| a.uniforms());
        MaterialUniforms {
            params,
            uv_bounds,
            base_colour: [b[0], b[1], b[2], m.base_alpha],
            flags: [flags, 0, 0, 0],
            derived: [
                normal_y_sign,
                cone_min_step(p.cone_layers),
                band_deg,
                band_count,
            ],
            emissive: [e[0], e[1], e[2], 0.0],
            auto_bands,
        }
    }
}

/// Cone's shortest step in layer units (the field's depth is 1) for `cone_layers`, once per
/// material rather than per pixel: 0 when there is no floor.
fn cone_min_step(cone_layers: u32) -> f32 {
    if cone_layers > 0 {
        1.0 / cone_layers as f32
    } else {
        0.0
    }
}

/// Push constants of one draw.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct DrawPush {
    pub model: [[f32; 4]; 4],
    pub normal_matrix: [[f32; 4]; 4],
}

impl DrawPush {
    /// The push constants of a draw of `model`'s transform with scene material `material`.
    pub fn new(model: Mat4, material: usize) -> Self {
        let normal = model.inverse().transpose();
        // Only the upper 3x3 is the normal matrix. The fourth column carries the draw's material
        // index in x (exact as a float below 2^24), for the measurement permutation's material-id
        // output: the block is already 128 bytes, the most push-constant space every device has.
        let normal = Mat4::from_cols(
            normal.x_axis.truncate().extend(0.0),
            normal.y_axis.truncate().extend(0.0),
            normal.z_axis.truncate().extend(0.0),
            Vec4::new(material as f32, 0.0, 0.0, 1.0),
        );
        DrawPush {
            model: model.to_cols_array_2d(),
            normal_matrix: normal.to_cols_array_2d(),
        }
    }
}

/// Push constants of the post pass.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct PostPush {
    pub exposure: f32,
    pub tone_map: u32,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn std140_sizes() {
        assert_eq!(std::mem::size_of::<LightUniform>(), 96);
        assert_eq!(
            std::mem::size_of::<FrameUniforms>(),
            3 * 64 + 3 * 16 + 8 * 96
        );
        assert_eq!(
            std::mem::size_of::<MaterialUniforms>(),
            UNIFORM_FLOATS * 4 + 5 * 16 + MAX_AUTO_BANDS * 16
        );
        assert_eq!(std::mem::size_of::<DrawPush>(), 128);
    }
}
