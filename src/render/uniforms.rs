//! The CPU side of the shaders' uniform blocks and push constants. Layouts mirror
//! `glsl/include/frame.glsl` and `glsl/include/material.glsl` (std140: every member here is a vec4,
//! a mat4 or a run of four scalars, so `#[repr(C)]` matches).

use crate::model::light::{Light, LightKind, MAX_LIGHTS};
use crate::model::material::{Material, NormalY, TessMode};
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

pub const FLAG_OFFSET_LIMITING: u32 = 1;
pub const FLAG_EDGE_DISCARD: u32 = 2;
pub const FLAG_SHOW_SHADOW_ONLY: u32 = 4;
pub const FLAG_USE_COLOUR_MAP: u32 = 8;
pub const FLAG_USE_SPECULAR_MAP: u32 = 16;
pub const FLAG_USE_AO_MAP: u32 = 32;
pub const FLAG_SHOW_COST: u32 = 64;
// 128: free (mip_lod is a permutation axis, src/permutation.rs).
// 256: free (silhouette is a permutation axis, src/permutation.rs).
pub const FLAG_SOFT_SHADOW: u32 = 512;

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct MaterialUniforms {
    pub height_scale: f32,
    pub height_bias: f32,
    pub effect_clamp: f32,
    pub shininess: f32,
    pub min_layers: f32,
    pub max_layers: f32,
    pub binary_steps: f32,
    pub shadow_strength: f32,
    pub tess_factor: f32,
    pub tess_dist_min: f32,
    pub tess_dist_max: f32,
    pub displacement_offset: f32,
    pub ao_strength: f32,
    pub normal_y_sign: f32,
    pub normal_scale: f32,
    pub secant_steps: f32,
    /// 0 = screen, 1 = distance (`TESS_MODE_*` in material.glsl).
    pub tess_mode: f32,
    pub tess_edge_px: f32,
    pub cone_steps: f32,
    /// std140: `uv_bounds` starts on 16 bytes.
    pub maxmip_iterations: f32,
    pub uv_bounds: [f32; 4],
    pub base_colour: [f32; 4],
    pub flags: [u32; 4],
    /// x: `layer_texels` (0 = the view-angle layer rule), y: `fade_start`, z: `fade_end` (world
    /// units), w unused.
    pub sizing: [f32; 4],
    /// The height-bounds techniques': x `maxmip_levels` (1 = the cell walk), y cone's shortest
    /// step, `1 / cone_layers` of the depth (0 = no floor), zw unused.
    pub bounds: [f32; 4],
}

impl MaterialUniforms {
    /// `uv_bounds` is the uv range of the model that uses the material (for edge discard).
    pub fn new(m: &Material, uv_bounds: [f32; 4]) -> Self {
        let p = &m.params;
        let mut flags = 0;
        for (on, bit) in [
            (p.offset_limiting, FLAG_OFFSET_LIMITING),
            (p.edge_discard, FLAG_EDGE_DISCARD),
            (p.show_shadow_only, FLAG_SHOW_SHADOW_ONLY),
            (p.use_colour_map, FLAG_USE_COLOUR_MAP),
            (p.use_specular_map, FLAG_USE_SPECULAR_MAP),
            (p.use_ao_map, FLAG_USE_AO_MAP),
            (p.show_cost, FLAG_SHOW_COST),
            (p.soft_shadow, FLAG_SOFT_SHADOW),
        ] {
            if on {
                flags |= bit;
            }
        }
        let b = m.base_colour;
        MaterialUniforms {
            height_scale: p.height_scale,
            height_bias: p.height_bias,
            effect_clamp: p.effect_clamp,
            shininess: p.shininess,
            min_layers: p.min_layers,
            max_layers: p.max_layers,
            binary_steps: p.binary_steps as f32,
            shadow_strength: p.shadow_strength,
            tess_factor: p.tess_factor,
            tess_dist_min: p.tess_dist_min,
            tess_dist_max: p.tess_dist_max,
            displacement_offset: p.displacement_offset,
            ao_strength: p.ao_strength,
            normal_y_sign: match m.normal_y {
                NormalY::Dx => 1.0,
                NormalY::Gl => -1.0,
            },
            normal_scale: p.normal_scale,
            secant_steps: p.secant_steps as f32,
            tess_mode: match p.tess_mode {
                TessMode::Screen => 0.0,
                TessMode::Distance => 1.0,
            },
            tess_edge_px: p.tess_edge_px,
            cone_steps: p.cone_steps as f32,
            maxmip_iterations: p.maxmip_iterations as f32,
            uv_bounds,
            base_colour: [b[0], b[1], b[2], 1.0],
            flags: [flags, 0, 0, 0],
            sizing: [p.layer_texels, p.fade_start, p.fade_end, 0.0],
            bounds: [
                p.maxmip_levels as f32,
                cone_min_step(p.cone_layers),
                0.0,
                0.0,
            ],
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
        assert_eq!(std::mem::size_of::<MaterialUniforms>(), 20 * 4 + 5 * 16);
        assert_eq!(std::mem::size_of::<DrawPush>(), 128);
    }
}
