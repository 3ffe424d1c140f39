//! Materials: a technique with its parameter block (numbers that are uniforms, never permutations),
//! the texture set it reads and the set's conventions.
//!
//! A file's conventions (green up or down, height or depth) are part of the material, not of the
//! file: real sets differ (see `assets/README.md`), and the files are used as they are.

use crate::model::field_error::FieldError;
pub use crate::model::material_params::{
    MaterialParams, TessMode, MAX_CONE_LAYERS, MAX_CONE_STEPS, MAX_MAXMIP_ITERATIONS,
    MAX_MAXMIP_LEVELS,
};
use crate::model::material_params::{Range, Value, PARAMS};
use crate::model::tuning::AutoBands;
use crate::permutation::Technique;
use std::path::{Path, PathBuf};

/// Side of a generated set when the scene does not say (`texture_size`).
pub const GENERATED_SIZE: u32 = 256;

/// Where a material's maps come from.
#[derive(Clone, Debug, PartialEq)]
pub enum TextureSource {
    /// One of the project's own generated sets (`model::generated_sets::NAMES`), at `size` texels square.
    Generated { name: String, size: u32 },
    /// Image files on disk, each map optional.
    Files(TextureFiles),
}

impl TextureSource {
    /// Whether the set has a metal-roughness and an emissive map (generated sets have neither).
    pub fn offers_metallic_roughness(&self) -> (bool, bool) {
        match self {
            TextureSource::Generated { .. } => (false, false),
            TextureSource::Files(files) => {
                (files.metal_roughness.is_some(), files.emissive.is_some())
            }
        }
    }

    /// Whether the set has (specular, AO) maps, known without loading it: their presence picks the
    /// permutation.
    pub fn offers(&self) -> (bool, bool) {
        match self {
            TextureSource::Generated { name, .. } => {
                let both = crate::model::generated_sets::has_ao_specular(name);
                (both, both)
            }
            TextureSource::Files(files) => (files.specular.is_some(), files.ao.is_some()),
        }
    }
}

/// How a set's height field is stored.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum HeightKind {
    /// A grey map, white = high (at the polygon), black = deepest.
    #[default]
    Height,
    /// A grey map, white = deepest: read as `1 - value`.
    Depth,
    /// No height file: the normal map's alpha channel holds the height (white = high).
    NormalAlpha,
}

impl HeightKind {
    /// The name in scene files.
    pub fn name(self) -> &'static str {
        match self {
            HeightKind::Height => "height",
            HeightKind::Depth => "depth",
            HeightKind::NormalAlpha => "normal-alpha",
        }
    }
}

/// A texture set from image files. Every map is optional; a missing one is neutral (white colour,
/// flat normal, height 1 = the polygon itself, no specular or AO map), so a set with only a colour
/// map draws like texture mapping with every technique.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TextureFiles {
    /// Colour (albedo), sRGB.
    pub colour: Option<PathBuf>,
    /// Tangent-space normal map, linear; its green convention is the material's `normal_y`.
    pub normal: Option<PathBuf>,
    /// Grey height or depth map, linear (see `height_kind`); unused with `NormalAlpha`.
    pub height: Option<PathBuf>,
    /// What the height data is and where it is.
    pub height_kind: HeightKind,
    /// Specular intensity, linear grey.
    pub specular: Option<PathBuf>,
    /// Ambient occlusion, linear grey.
    pub ao: Option<PathBuf>,
    /// An alpha mask for the colour map (MTL `map_d`): its alpha channel if it has one, else its
    /// grey level, becomes the colour map's alpha. `None`: the colour map's own alpha.
    pub alpha: Option<PathBuf>,
    /// Metallic-roughness shading's map, linear: roughness in green, metalness in blue (glTF's
    /// `metallicRoughnessTexture`).
    pub metal_roughness: Option<PathBuf>,
    /// Metallic-roughness shading's emissive map, sRGB, times the emissive colour.
    pub emissive: Option<PathBuf>,
}

impl TextureFiles {
    /// Every map with its field name, in a fixed order.
    pub fn maps(&self) -> [(&'static str, Option<&Path>); 8] {
        [
            ("colour", self.colour.as_deref()),
            ("normal", self.normal.as_deref()),
            ("height", self.height.as_deref()),
            ("specular", self.specular.as_deref()),
            ("ao", self.ao.as_deref()),
            ("alpha", self.alpha.as_deref()),
            ("metal_roughness", self.metal_roughness.as_deref()),
            ("emissive", self.emissive.as_deref()),
        ]
    }

    /// Every map slot with its field name, in the order of [`TextureFiles::maps`].
    pub fn maps_mut(&mut self) -> [(&'static str, &mut Option<PathBuf>); 8] {
        [
            ("colour", &mut self.colour),
            ("normal", &mut self.normal),
            ("height", &mut self.height),
            ("specular", &mut self.specular),
            ("ao", &mut self.ao),
            ("alpha", &mut self.alpha),
            ("metal_roughness", &mut self.metal_roughness),
            ("emissive", &mut self.emissive),
        ]
    }

    /// Rejects combinations that cannot be loaded.
    pub fn check(&self) -> Result<(), FieldError> {
        if self.height_kind == HeightKind::NormalAlpha {
            if self.normal.is_none() {
                return Err(FieldError::new(
                    "height_kind",
                    "height_kind = normal-alpha needs a normal map (its alpha holds the height)",
                ));
            }
            if self.height.is_some() {
                return Err(FieldError::new(
                    "height",
                    "a height file and height_kind = normal-alpha contradict each other",
                ));
            }
        }
        Ok(())
    }
}

/// Which way the normal map's green channel points (docs/architecture.md, section 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalY {
    /// Green = +B (+v, toward the bottom of the image).
    Dx,
    /// Green = -B (toward the top of the image).
    Gl,
}

impl NormalY {
    /// The name in scene files.
    pub fn name(self) -> &'static str {
        match self {
            NormalY::Dx => "dx",
            NormalY::Gl => "gl",
        }
    }
}

impl MaterialParams {
    /// Rejects values that make no sense, naming the field: each row's range, then the pairs that
    /// must be ordered.
    pub fn check(&self) -> Result<(), FieldError> {
        for row in PARAMS {
            let outside = match (row.range, (row.get)(self)) {
                (Range::Number { min, max }, Value::Number(v)) => {
                    (!v.is_finite() || v < min || v > max)
                        .then(|| format!("{v} is outside [{min}, {max}]"))
                }
                (Range::Whole { min, max }, Value::Whole(v)) => {
                    (!(min..=max).contains(&v)).then(|| format!("{v} is outside [{min}, {max}]"))
                }
                _ => None,
            };
            if let Some(what) = outside {
                return Err(FieldError::new(row.name, format!("{} = {what}", row.name)));
            }
        }
        if self.min_layers > self.max_layers {
            return Err(FieldError::new(
                "min_layers",
                format!(
                    "min_layers = {} is larger than max_layers = {}",
                    self.min_layers, self.max_layers
                ),
            ));
        }
        if self.fade_end > 0.0 && self.fade_start > self.fade_end {
            return Err(FieldError::new(
                "fade_start",
                format!(
                    "fade_start = {} is beyond fade_end = {}",
                    self.fade_start, self.fade_end
                ),
            ));
        }
        if self.tess_dist_min > self.tess_dist_max {
            return Err(FieldError::new(
                "tess_dist_min",
                format!(
                    "tess_dist_min = {} is larger than tess_dist_max = {}",
                    self.tess_dist_min, self.tess_dist_max
                ),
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
    /// Multiplies the colour map's alpha, which the alpha test and blending read (glTF's
    /// `baseColorFactor` alpha); default 1.
    pub base_alpha: f32,
    /// Linear RGB light the surface gives off (metallic-roughness shading), times the emissive map
    /// and `emissive_strength`; default black.
    pub emissive_colour: [f32; 3],
    /// What `Technique::Auto` draws per view band, from the material's tuning (the drivers set it
    /// before drawing: `bench::tune::resolve`); `None` elsewhere.
    pub auto: Option<AutoBands>,
}

impl Material {
    /// Whether the material has a height field for the parallax family (a generated set always
    /// has).
    pub fn has_height_map(&self) -> bool {
        match &self.textures {
            TextureSource::Generated { .. } => true,
            TextureSource::Files(f) => {
                f.height.is_some() || f.height_kind == HeightKind::NormalAlpha
            }
        }
    }

    /// A material on generated set `set` (DX normals, as every generated set is built).
    pub fn generated(name: &str, technique: Technique, set: &str) -> Material {
        Material {
            name: name.into(),
            technique,
            params: MaterialParams::default(),
            textures: TextureSource::Generated {
                name: set.into(),
                size: GENERATED_SIZE,
            },
            normal_y: NormalY::Dx,
            base_colour: [1.0, 1.0, 1.0],
            base_alpha: 1.0,
            emissive_colour: [0.0, 0.0, 0.0],
            auto: None,
        }
    }

    /// Rejects values and combinations that make no sense, naming the field (the material's name is
    /// the caller's to add).
    pub fn check(&self) -> Result<(), FieldError> {
        self.params.check()?;
        if self.params.self_shadow && !self.technique.supports_self_shadow() {
            return Err(FieldError::new(
                "self_shadow",
                format!(
                    "self_shadow needs steep-parallax, relief, pom or maxmip, not {}",
                    self.technique.name()
                ),
            ));
        }
        if self.params.alpha_test && !self.technique.supports_alpha_test() {
            return Err(FieldError::new(
                "alpha_test",
                format!("alpha_test is not available with {}", self.technique.name()),
            ));
        }
        match &self.textures {
            TextureSource::Generated { size, .. } if !(1..=8192).contains(size) => {
                Err(FieldError::new(
                    "texture_size",
                    format!("texture_size = {size} is outside [1, 8192]"),
                ))
            }
            TextureSource::Generated { .. } => Ok(()),
            TextureSource::Files(files) => files.check(),
        }
    }
}
