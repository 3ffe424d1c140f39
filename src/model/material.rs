//! Materials: a technique with its parameter block (numbers that are uniforms, never permutations),
//! the texture set it reads and the set's conventions.
//!
//! A file's conventions (green up or down, height or depth) are part of the material, not of the
//! file: real sets differ (see `assets/README.md`), and the files are used as they are.

use crate::model::field_error::FieldError;
use crate::permutation::Technique;
use std::path::{Path, PathBuf};

/// The most cone steps a material may ask for (the shader's loop cap, `glsl/include/cone.glsl`).
pub const MAX_CONE_STEPS: u32 = 256;
/// The most layers `cone_layers` may name (its shortest step is one of them).
pub const MAX_CONE_LAYERS: u32 = 1024;
/// The largest `maxmip_iterations`.
pub const MAX_MAXMIP_ITERATIONS: u32 = 4096;

/// The most `maxmip_levels`, the default: every level a map of the largest size (8192, padded to a
/// power of two: 14 levels) has, and a margin.
pub const MAX_MAXMIP_LEVELS: u32 = 16;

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
}

impl TextureFiles {
    /// Every map with its field name, in a fixed order.
    pub fn maps(&self) -> [(&'static str, Option<&Path>); 6] {
        [
            ("colour", self.colour.as_deref()),
            ("normal", self.normal.as_deref()),
            ("height", self.height.as_deref()),
            ("specular", self.specular.as_deref()),
            ("ao", self.ao.as_deref()),
            ("alpha", self.alpha.as_deref()),
        ]
    }

    /// Every map slot with its field name, in the order of [`TextureFiles::maps`].
    pub fn maps_mut(&mut self) -> [(&'static str, &mut Option<PathBuf>); 6] {
        [
            ("colour", &mut self.colour),
            ("normal", &mut self.normal),
            ("height", &mut self.height),
            ("specular", &mut self.specular),
            ("ao", &mut self.ao),
            ("alpha", &mut self.alpha),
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

/// How the tessellation control shader picks each edge's factor. Both depend on the edge's own end
/// points only, so patches that share an edge agree on it and no cracks open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TessMode {
    /// Edge length on screen over `tess_edge_px`, capped at `tess_factor`: bounded by the screen.
    Screen,
    /// `tess_factor` near the camera, falling to 1 between `tess_dist_min` and `tess_dist_max`.
    Distance,
}

impl TessMode {
    pub fn name(self) -> &'static str {
        match self {
            TessMode::Screen => "screen",
            TessMode::Distance => "distance",
        }
    }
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
    /// The layer rule: 0 = the thesis' (from the view angle, above); > 0 = one layer per this
    /// many texels the ray crosses inside the height range, clamped to `min_layers..max_layers`.
    pub layer_texels: f32,
    /// Sample the height map at one level of detail per pixel, picked from the uv derivatives
    /// before the search, from an averaged mip chain beside the height map (parallax, steep,
    /// relief, pom).
    pub mip_lod: bool,
    /// Discard where the view ray leaves the curved base surface before it meets the relief
    /// (steep, relief, pom; the surface's curvature from the normal's screen derivatives): the
    /// relief gets a silhouette on curved meshes.
    pub silhouette: bool,
    /// Distance fade to normal mapping: the height effect (and the layer count) is whole nearer
    /// than `fade_start` and gone beyond `fade_end` (world distances from the eye), linear
    /// between. `fade_end = 0` (the default) is no fade.
    pub fade_start: f32,
    pub fade_end: f32,
    /// Relief mapping's binary search steps (fetches; see `glsl/include/parallax.glsl`).
    pub binary_steps: u32,
    /// POM's secant refinement steps after its line intersection; 0 = the thesis' POM.
    pub secant_steps: u32,
    /// The cone technique's cone steps before its binary search (`binary_steps` of them).
    pub cone_steps: u32,
    /// The cone march's shortest step, as the number of layers of a layered search over the
    /// field's depth: a step is never shorter than one of them (the last steps before a hit no
    /// longer shrink with the gap). 0 = no floor, the relaxed cone stepping of the paper.
    pub cone_layers: u32,
    /// The cap of maxmip's traversal loops (its trace and its shadow march), in node visits.
    pub maxmip_iterations: u32,
    /// The hierarchy levels maxmip's walk uses, from level 0 up (more than the map has = all);
    /// 1 is the cell walk, over level 0 only (`glsl/include/maxmip.glsl`, `maxmip_cells`).
    pub maxmip_levels: u32,
    pub self_shadow: bool,
    /// 0 = no shadow, 1 = full shadow.
    pub shadow_strength: f32,
    /// Show the self-shadow factor instead of the lit colour.
    pub show_shadow_only: bool,
    /// maxmip's self-shadow soft: occluders weighed by how far they rise above the light ray and
    /// how near the hit they are, as the layered searches' shadow does, instead of hard and exact.
    pub soft_shadow: bool,
    /// Show the pixel's cost (height-map reads, a heat map from 0 to 128+) instead of its colour.
    pub show_cost: bool,
    /// Discard pixels whose final uv leaves the model's uv range (plane only, as in the thesis).
    pub edge_discard: bool,
    /// Write the depth of the hit on the relief surface instead of the polygon's (pixel depth
    /// offset), so other geometry intersects the relief. A permutation: the pipeline loses early
    /// depth testing. Accepted with every technique and a no-op where there is no search hit:
    /// displacement and tessellation draw the relief as geometry (its depth already), texture and
    /// normal mapping have no relief; so a scene can switch a material's technique freely.
    pub depth_offset: bool,
    /// How tessellation picks its factors: from each edge's size on screen (the default) or from
    /// the camera distance (the thesis' way).
    pub tess_mode: TessMode,
    /// The largest tessellation factor. In distance mode the factor at `tess_dist_min` and closer
    /// (1 at `tess_dist_max` and farther); in screen mode the cap on the screen-space factor.
    pub tess_factor: f32,
    pub tess_dist_min: f32,
    pub tess_dist_max: f32,
    /// Screen mode: the edge length, in pixels, that tessellation aims for. Smaller is finer.
    pub tess_edge_px: f32,
    /// The thesis' position modifier: extra displacement along -N, uv units.
    pub displacement_offset: f32,
    pub shininess: f32,
    /// How much the AO map darkens the ambient term, 0..1.
    pub ao_strength: f32,
    /// Scales the normal map's x and y before normalising (glTF's `normalTexture.scale`); 1 keeps it.
    pub normal_scale: f32,
    pub use_colour_map: bool,
    pub use_specular_map: bool,
    pub use_ao_map: bool,
    /// Discard fragments whose colour-map alpha is below 0.5 (foliage, chains): a permutation.
    pub alpha_test: bool,
    /// Draw back faces too, lit from their own side (thin foliage): a pipeline state.
    pub double_sided: bool,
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
            layer_texels: 0.0,
            mip_lod: false,
            silhouette: false,
            fade_start: 0.0,
            fade_end: 0.0,
            binary_steps: 5,
            secant_steps: 0,
            cone_steps: 16,
            cone_layers: 0,
            maxmip_iterations: 2048,
            maxmip_levels: MAX_MAXMIP_LEVELS,
            self_shadow: false,
            shadow_strength: 1.0,
            show_shadow_only: false,
            soft_shadow: false,
            show_cost: false,
            edge_discard: false,
            depth_offset: false,
            tess_mode: TessMode::Screen,
            tess_factor: 16.0,
            tess_dist_min: 1.0,
            tess_dist_max: 10.0,
            tess_edge_px: 4.0,
            displacement_offset: 0.0,
            shininess: 32.0,
            ao_strength: 1.0,
            normal_scale: 1.0,
            use_colour_map: true,
            use_specular_map: true,
            use_ao_map: true,
            alpha_test: false,
            double_sided: false,
        }
    }
}

impl MaterialParams {
    /// Rejects values that make no sense, naming the field.
    pub fn check(&self) -> Result<(), FieldError> {
        let ranges: [(&str, f32, f32, f32); 16] = [
            ("height_scale", self.height_scale, 0.0, 1.0),
            ("height_bias", self.height_bias, -1.0, 1.0),
            ("effect_clamp", self.effect_clamp, 0.0, 10.0),
            ("min_layers", self.min_layers, 1.0, 1024.0),
            ("max_layers", self.max_layers, 1.0, 1024.0),
            ("layer_texels", self.layer_texels, 0.0, 64.0),
            ("fade_start", self.fade_start, 0.0, 1e6),
            ("fade_end", self.fade_end, 0.0, 1e6),
            ("shadow_strength", self.shadow_strength, 0.0, 1.0),
            ("tess_factor", self.tess_factor, 1.0, 64.0),
            ("tess_dist_min", self.tess_dist_min, 0.0, 1e6),
            ("tess_dist_max", self.tess_dist_max, 0.0, 1e6),
            ("tess_edge_px", self.tess_edge_px, 0.5, 1000.0),
            ("shininess", self.shininess, 0.0, 10000.0),
            ("ao_strength", self.ao_strength, 0.0, 1.0),
            ("normal_scale", self.normal_scale, 0.0, 10.0),
        ];
        for (name, value, lo, hi) in ranges {
            if !value.is_finite() || value < lo || value > hi {
                return Err(FieldError::new(
                    name,
                    format!("{name} = {value} is outside [{lo}, {hi}]"),
                ));
            }
        }
        if !self.displacement_offset.is_finite() || self.displacement_offset.abs() > 1.0 {
            return Err(FieldError::new(
                "displacement_offset",
                format!(
                    "displacement_offset = {} is outside [-1, 1]",
                    self.displacement_offset
                ),
            ));
        }
        let whole: [(&str, u32, u32, u32); 6] = [
            ("binary_steps", self.binary_steps, 0, 32),
            ("secant_steps", self.secant_steps, 0, 32),
            ("cone_steps", self.cone_steps, 0, MAX_CONE_STEPS),
            ("cone_layers", self.cone_layers, 0, MAX_CONE_LAYERS),
            (
                "maxmip_iterations",
                self.maxmip_iterations,
                1,
                MAX_MAXMIP_ITERATIONS,
            ),
            ("maxmip_levels", self.maxmip_levels, 1, MAX_MAXMIP_LEVELS),
        ];
        for (name, value, lo, hi) in whole {
            if !(lo..=hi).contains(&value) {
                return Err(FieldError::new(
                    name,
                    format!("{name} = {value} is outside [{lo}, {hi}]"),
                ));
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
}

impl Material {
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
