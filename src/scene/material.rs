//! Materials: a technique with its parameter block (numbers that are uniforms, never permutations),
//! the texture set it reads and the set's conventions.

use crate::permutation::Technique;

/// Where a material's maps come from.
#[derive(Clone, Debug, PartialEq)]
pub enum TextureSource {
    /// One of the project's own generated sets (`scene::texgen::NAMES`), at `size` texels square.
    Generated { name: String, size: u32 },
}

/// Which way the normal map's green channel points (DESIGN section 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalY {
    /// Green = +B (+v, toward the bottom of the image).
    Dx,
    /// Green = -B (toward the top of the image).
    Gl,
}

/// The technique's numbers, named as in the thesis. Defaults in `Default`; ranges in
/// `MaterialParams::check`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialParams {
    /// Depth of the height field in texture-coordinate units (one texture repeat = 1).
    pub height_scale: f32,
    /// The thesis' height sample bias, added to the sampled depth (parallax only), uv units.
    pub height_bias: f32,
    /// The thesis' effect clamp: the largest parallax offset, uv units; 0 = no clamp.
    pub effect_clamp: f32,
    /// Parallax without the division by V.z (Welsh's offset limiting).
    pub offset_limiting: bool,
    /// Layer count at a view along the normal ...
    pub min_layers: f32,
    /// ... and at a grazing view; linear in |V.z| between.
    pub max_layers: f32,
    /// Relief mapping's binary search steps.
    pub binary_steps: u32,
    pub self_shadow: bool,
    /// 0 = no shadow, 1 = full shadow.
    pub shadow_strength: f32,
    /// Show the self-shadow factor instead of the lit colour.
    pub show_shadow_only: bool,
    /// Discard pixels whose final uv leaves the model's uv range (plane only, as in the thesis).
    pub edge_discard: bool,
    /// Tessellation factor at `tess_dist_min` and closer; 1 at `tess_dist_max` and farther.
    pub tess_factor: f32,
    pub tess_dist_min: f32,
    pub tess_dist_max: f32,
    /// The thesis' position modifier: extra displacement along -N, uv units.
    pub displacement_offset: f32,
    pub shininess: f32,
    /// How much the AO map darkens the ambient term, 0..1.
    pub ao_strength: f32,
    pub use_colour_map: bool,
    pub use_specular_map: bool,
    pub use_ao_map: bool,
}

impl Default for MaterialParams {
    fn default() -> Self {
        MaterialParams {
            height_scale: 0.05,
            height_bias: 0.0,
            effect_clamp: 0.0,
            offset_limiting: false,
            min_layers: 8.0,
            max_layers: 32.0,
            binary_steps: 5,
            self_shadow: false,
            shadow_strength: 1.0,
            show_shadow_only: false,
            edge_discard: false,
            tess_factor: 16.0,
            tess_dist_min: 1.0,
            tess_dist_max: 10.0,
            displacement_offset: 0.0,
            shininess: 32.0,
            ao_strength: 1.0,
            use_colour_map: true,
            use_specular_map: true,
            use_ao_map: true,
        }
    }
}

impl MaterialParams {
    /// Rejects values that make no sense, naming the field.
    pub fn check(&self) -> Result<(), String> {
        let ranges: [(&str, f32, f32, f32); 11] = [
            ("height_scale", self.height_scale, 0.0, 1.0),
            ("height_bias", self.height_bias, -1.0, 1.0),
            ("effect_clamp", self.effect_clamp, 0.0, 10.0),
            ("min_layers", self.min_layers, 1.0, 1024.0),
            ("max_layers", self.max_layers, 1.0, 1024.0),
            ("shadow_strength", self.shadow_strength, 0.0, 1.0),
            ("tess_factor", self.tess_factor, 1.0, 64.0),
            ("tess_dist_min", self.tess_dist_min, 0.0, 1e6),
            ("tess_dist_max", self.tess_dist_max, 0.0, 1e6),
            ("shininess", self.shininess, 0.0, 10000.0),
            ("ao_strength", self.ao_strength, 0.0, 1.0),
        ];
        for (name, value, lo, hi) in ranges {
            if !value.is_finite() || value < lo || value > hi {
                return Err(format!("{name} = {value} is outside [{lo}, {hi}]"));
            }
        }
        if !self.displacement_offset.is_finite() || self.displacement_offset.abs() > 1.0 {
            return Err(format!(
                "displacement_offset = {} is outside [-1, 1]",
                self.displacement_offset
            ));
        }
        if self.binary_steps > 32 {
            return Err(format!(
                "binary_steps = {} is outside [0, 32]",
                self.binary_steps
            ));
        }
        if self.min_layers > self.max_layers {
            return Err(format!(
                "min_layers = {} is larger than max_layers = {}",
                self.min_layers, self.max_layers
            ));
        }
        if self.tess_dist_min > self.tess_dist_max {
            return Err(format!(
                "tess_dist_min = {} is larger than tess_dist_max = {}",
                self.tess_dist_min, self.tess_dist_max
            ));
        }
        Ok(())
    }
}

/// A material: what a model looks like and which technique draws it.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    pub name: String,
    pub technique: Technique,
    pub params: MaterialParams,
    pub textures: TextureSource,
    pub normal_y: NormalY,
    /// Linear RGB multiplier of the colour map.
    pub base_colour: [f32; 3],
}

impl Material {
    pub fn generated(name: &str, technique: Technique, set: &str) -> Material {
        Material {
            name: name.into(),
            technique,
            params: MaterialParams::default(),
            textures: TextureSource::Generated {
                name: set.into(),
                size: 256,
            },
            normal_y: NormalY::Dx,
            base_colour: [1.0, 1.0, 1.0],
        }
    }
}
