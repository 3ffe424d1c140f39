//! Shader permutation keys: which compile-time variants of the surface uber-shader exist.
//!
//! This file is shared, via `#[path]`, by `build.rs` (which compiles every valid key to SPIR-V) and by the
//! crate (which looks keys up in the generated table), so the list of valid combinations lives in exactly
//! one place. It must therefore stay dependency-free plain Rust.
//!
//! Axes (docs/architecture.md, section 3): technique, self-shadow, optional maps present (specular,
//! AO), the alpha test (masked materials such as foliage and chains) and the measurement output,
//! and options that swap a part of a technique's code for another (depth offset, mip-aware reads,
//! the silhouette search, the cell walk, the uv view without map reads). Light types are not an
//! axis: the light loop branches on a per-light uniform, which is coherent across a draw, and an
//! axis per combination of light types would multiply the fragment variants by eight. Continuous
//! numbers (height scale, layer counts, ...) are uniforms.

/// A surface-detail technique; the names follow the thesis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Technique {
    /// Colour map only, lit with the interpolated vertex normal.
    Texture,
    /// Normal map, lighting in tangent space.
    Normal,
    /// One height sample, offset `V.xy / V.z * (depth + bias)`, optional offset limiting.
    Parallax,
    /// Linear search through depth layers.
    SteepParallax,
    /// Steep search, then binary search between the last two layers.
    Relief,
    /// Steep search, then line intersection between the last two layers.
    Pom,
    /// Vertex displacement of a dense grid or mesh.
    Displacement,
    /// Screen- or distance-adaptive tessellation, displaced in the evaluation shader.
    Tessellation,
    /// Conservative traversal of a max-height mip hierarchy, exact ray/bilinear-patch hit at the
    /// finest level. Not one of the thesis' techniques, so not in `ALL`.
    MaxMip,
    /// maxmip's exact walk over packed bounds: each read gives a 4 x 4 block of one level's node
    /// bounds (8 bits each, rounded up) and a cell's corners come from one gather of the height
    /// map, so nodes skipped within a block cost no read. Not one of the thesis' techniques.
    PackedMaxMip,
    /// Relaxed cone step mapping with a binary refinement (Policarpo and Oliveira, GPU Gems 3
    /// ch. 18), its cone map built on load. Not one of the thesis' techniques.
    Cone,
    /// The benchmark's GPU reference: a very fine linear search and a long binary refinement. Not
    /// one of the thesis' techniques, so not in `ALL`.
    Reference,
    /// The tuner's choice (docs/tuning.md): per pixel, by the view angle's band, the parallax,
    /// layered-search or maxmip configuration that met the material's error budget cheapest there,
    /// all in one pipeline, the bands' settings in the material's uniform block. Not in `NEW`: it
    /// needs a tuning, so the default benchmark does not run it.
    Auto,
}

impl Technique {
    pub const ALL: [Technique; 8] = [
        Technique::Texture,
        Technique::Normal,
        Technique::Parallax,
        Technique::SteepParallax,
        Technique::Relief,
        Technique::Pom,
        Technique::Displacement,
        Technique::Tessellation,
    ];

    /// Techniques beyond the thesis' eight, offered wherever techniques are listed.
    pub const NEW: [Technique; 3] = [Technique::MaxMip, Technique::PackedMaxMip, Technique::Cone];

    /// Every technique that has shaders: the thesis' eight, the ones beyond them (`NEW`), the
    /// benchmark's reference and the tuner's choice (`Auto`, last).
    pub const COMPILED: [Technique; 13] = {
        let mut all = [Technique::Auto; 13];
        let mut i = 0;
        while i < Technique::ALL.len() {
            all[i] = Technique::ALL[i];
            i += 1;
        }
        let mut j = 0;
        while j < Technique::NEW.len() {
            all[i + j] = Technique::NEW[j];
            j += 1;
        }
        all[i + j] = Technique::Reference;
        all
    };

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Technique::Texture => "texture",
            Technique::Normal => "normal",
            Technique::Parallax => "parallax",
            Technique::SteepParallax => "steep-parallax",
            Technique::Relief => "relief",
            Technique::Pom => "pom",
            Technique::Displacement => "displacement",
            Technique::Tessellation => "tessellation",
            Technique::MaxMip => "maxmip",
            Technique::PackedMaxMip => "packed-maxmip",
            Technique::Cone => "cone",
            Technique::Reference => "reference",
            Technique::Auto => "auto",
        }
    }

    /// One line on what it does, for `tmtechs list techniques`.
    pub fn description(self) -> &'static str {
        match self {
            Technique::Texture => "colour map only, lit with the vertex normal",
            Technique::Normal => "normal map, lit in tangent space",
            Technique::Parallax => {
                "one height sample shifts the uv along the view (offset limiting optional)"
            }
            Technique::SteepParallax => "linear search through depth layers",
            Technique::Relief => "steep search, then binary search between the last two layers",
            Technique::Pom => "steep search, then line intersection between the last two layers",
            Technique::Displacement => "moves the vertices of a dense grid along the normal",
            Technique::Tessellation => {
                "screen- or distance-adaptive tessellation, displaced per generated vertex"
            }
            Technique::MaxMip => {
                "conservative max-height mip traversal, exact bilinear hit at the finest level"
            }
            Technique::PackedMaxMip => {
                "maxmip's exact walk, 4 x 4 node bounds per read, a cell's corners in one gather"
            }
            Technique::Cone => "relaxed cone stepping over a cone map, then a binary search",
            Technique::Reference => "benchmark reference: 2048-layer search, 24 binary steps",
            Technique::Auto => {
                "the tuner's cheapest configuration within the error budget, per view band"
            }
        }
    }

    pub fn from_name(name: &str) -> Option<Technique> {
        Technique::COMPILED.into_iter().find(|t| t.name() == name)
    }

    /// The `#define` that selects this technique in `glsl/surface.*`.
    pub fn define(self) -> &'static str {
        match self {
            Technique::Texture => "TECH_TEXTURE",
            Technique::Normal => "TECH_NORMAL",
            Technique::Parallax => "TECH_PARALLAX",
            Technique::SteepParallax => "TECH_STEEP",
            Technique::Relief => "TECH_RELIEF",
            Technique::Pom => "TECH_POM",
            Technique::Displacement => "TECH_DISPLACEMENT",
            Technique::Tessellation => "TECH_TESSELLATION",
            Technique::MaxMip => "TECH_MAXMIP",
            Technique::PackedMaxMip => "TECH_PACKED_MAXMIP",
            Technique::Cone => "TECH_CONE",
            Technique::Reference => "TECH_REFERENCE",
            Technique::Auto => "TECH_AUTO",
        }
    }

    /// Techniques whose search can march toward the light afterwards (maxmip walks its hierarchy
    /// toward the light: hard, exact shadows).
    pub fn supports_self_shadow(self) -> bool {
        matches!(
            self,
            Technique::SteepParallax
                | Technique::Relief
                | Technique::Pom
                | Technique::MaxMip
                | Technique::Auto
        )
    }

    /// The techniques that find the relief per pixel in the fragment shader: parallax, the layered
    /// searches, maxmip and cone (not the reference, which is the benchmark's picture of the field).
    pub fn is_parallax_family(self) -> bool {
        matches!(
            self,
            Technique::Parallax
                | Technique::SteepParallax
                | Technique::Relief
                | Technique::Pom
                | Technique::MaxMip
                | Technique::PackedMaxMip
                | Technique::Cone
                | Technique::Auto
        )
    }

    /// The layered searches: steep parallax, relief and POM (`LAYERED_SEARCH` in surface.frag).
    pub fn is_layered_search(self) -> bool {
        matches!(
            self,
            Technique::SteepParallax | Technique::Relief | Technique::Pom
        )
    }

    /// The techniques with a silhouette search on curved meshes (`silhouette`,
    /// glsl/include/silhouette.glsl): the layered searches.
    pub fn supports_silhouette(self) -> bool {
        self.is_layered_search()
    }

    /// The techniques with a cell walk (`maxmip_levels` 1, glsl/include/maxmip.glsl): maxmip.
    pub fn supports_cell_walk(self) -> bool {
        self == Technique::MaxMip
    }

    /// Techniques whose hit is a point of the relief surface, so that they can write its depth
    /// (`depth_offset`): the parallax family.
    pub fn supports_depth_offset(self) -> bool {
        self.is_parallax_family()
    }

    /// Techniques whose searches read the height map through `depth_at` (glsl/include/parallax.glsl)
    /// and so can sample it at one level of detail per pixel (`mip_lod`) and fade to normal mapping
    /// with distance (`fade_start`, `fade_end`). Not maxmip (exact on mip 0, texel fetches) nor the
    /// reference.
    pub fn supports_lod_fade(self) -> bool {
        matches!(
            self,
            Technique::Parallax | Technique::SteepParallax | Technique::Relief | Technique::Pom
        )
    }

    /// Techniques that can discard masked fragments: all but the benchmark's reference.
    pub fn supports_alpha_test(self) -> bool {
        self != Technique::Reference
    }

    /// Whether the technique reads the height map (and so the plan must load one).
    pub fn reads_height(self) -> bool {
        !matches!(self, Technique::Texture | Technique::Normal)
    }

    /// Whether the technique reads the max-height mip hierarchy of the height map (built on load,
    /// only for such materials).
    pub fn reads_height_bounds(self) -> bool {
        matches!(self, Technique::MaxMip | Technique::Auto)
    }

    /// Whether the technique reads the packed bounds of the height map (`surface::packed_maxmip`,
    /// built on load, bound where the height bounds are).
    pub fn reads_packed_bounds(self) -> bool {
        self == Technique::PackedMaxMip
    }

    /// Whether the technique reads the relaxed cone map of the height map (built on load, only
    /// for such materials, in the binding the height bounds use: a material runs one technique).
    pub fn reads_cone_map(self) -> bool {
        self == Technique::Cone
    }

    /// Whether the technique reads the normal map.
    pub fn reads_normal_map(self) -> bool {
        self != Technique::Texture
    }

    /// Which vertex-stage variant the technique needs.
    pub fn vertex_variant(self) -> VertexVariant {
        match self {
            Technique::Displacement => VertexVariant::Displaced,
            Technique::Tessellation => VertexVariant::Tessellated,
            _ => VertexVariant::Standard,
        }
    }
}

/// The vertex-stage variants; everything else is decided in the fragment stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum VertexVariant {
    /// Transform only.
    Standard,
    /// Moves each vertex along `-N` by the height field.
    Displaced,
    /// Passes control points to the tessellation stages, which displace.
    Tessellated,
}

impl VertexVariant {
    pub const ALL: [VertexVariant; 3] = [
        VertexVariant::Standard,
        VertexVariant::Displaced,
        VertexVariant::Tessellated,
    ];

    pub fn name(self) -> &'static str {
        match self {
            VertexVariant::Standard => "standard",
            VertexVariant::Displaced => "displaced",
            VertexVariant::Tessellated => "tessellated",
        }
    }

    pub fn define(self) -> &'static str {
        match self {
            VertexVariant::Standard => "VERT_STANDARD",
            VertexVariant::Displaced => "VERT_DISPLACED",
            VertexVariant::Tessellated => "VERT_TESSELLATED",
        }
    }
}

/// One compiled variant of the surface pass.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PermutationKey {
    pub technique: Technique,
    /// March toward each light after the search (steep, relief, POM, maxmip only).
    pub self_shadow: bool,
    /// A specular map modulates the specular term.
    pub specular_map: bool,
    /// An ambient-occlusion map modulates the ambient term.
    pub ao_map: bool,
    /// Discard fragments whose colour-map alpha is below 0.5 (masked materials). Not with the
    /// benchmark's reference, which draws the height field only.
    pub alpha_test: bool,
    /// Write the final texture coordinate to a second colour attachment (benchmark and tests only).
    pub measure: bool,
    /// Write the hit's depth (`gl_FragDepth`) instead of the polygon's (`depth_offset`). An axis,
    /// not a uniform flag: a shader that writes gl_FragDepth at all loses early depth testing, so
    /// the default pipelines must not contain the write.
    pub depth_offset: bool,
    /// The layered searches read the height map's averaged mip chain at one LOD per pixel
    /// (`mip_lod`; supports_lod_fade techniques only). An axis, not a uniform flag: as a flag the
    /// choice between the two maps is a test in every read, and llvmpipe runs both reads for every
    /// pixel with the flag off (docs/techniques.md).
    pub mip_lod: bool,
    /// The layered searches march the curved-mesh silhouette search (`silhouette`) instead of the
    /// plane's. An axis for the same reason as `mip_lod`: as a flag both searches would run for
    /// every pixel (docs/techniques.md).
    pub silhouette: bool,
    /// maxmip walks cell by cell without the hierarchy (`maxmip_levels` 1). An axis for the same
    /// reason: behind a uniform test llvmpipe runs the hierarchy's loop beside the cell walk's
    /// (docs/techniques.md).
    pub cell_walk: bool,
    /// The colour and normal maps are not read: the surface shows its final uv as its colour, lit
    /// with the polygon's normal (`settings.map_reads` false). A way to time a technique's search
    /// without the maps' filtering, which is most of a frame on llvmpipe (docs/techniques.md, "What
    /// a frame costs"). An axis for the reason `mip_lod` is: behind a uniform test llvmpipe would
    /// read the maps anyway. Never with the specular or AO map, which it does not read either.
    pub uv_shading: bool,
}

impl PermutationKey {
    /// A key with every option off.
    pub const fn plain(technique: Technique) -> PermutationKey {
        PermutationKey {
            technique,
            self_shadow: false,
            specular_map: false,
            ao_map: false,
            alpha_test: false,
            measure: false,
            depth_offset: false,
            mip_lod: false,
            silhouette: false,
            cell_walk: false,
            uv_shading: false,
        }
    }

    /// Invalid combinations are never compiled: self-shadow needs a technique that marches toward
    /// the light (`supports_self_shadow`), and the reference (the benchmark's picture of the bare
    /// height field) has no alpha test. Depth offset needs a technique whose hit is on the relief,
    /// and is not measured: it changes neither the uv nor the reads, so the measuring pipelines
    /// leave it out (half the variants it would add). The uv view reads neither the specular nor
    /// the AO map.
    pub fn is_valid(&self) -> bool {
        (!self.self_shadow || self.technique.supports_self_shadow())
            && (!self.alpha_test || self.technique.supports_alpha_test())
            && (!self.depth_offset || (self.technique.supports_depth_offset() && !self.measure))
            && (!self.mip_lod || self.technique.supports_lod_fade())
            && (!self.silhouette || self.technique.supports_silhouette())
            && (!self.cell_walk || self.technique.supports_cell_walk())
            && (!self.uv_shading || !(self.specular_map || self.ao_map))
    }

    /// Every valid key, in a stable order (the order of the generated table).
    pub fn all_valid() -> Vec<PermutationKey> {
        let mut keys = Vec::new();
        for technique in Technique::COMPILED {
            // Every combination of the ten options, the last one varying fastest (the order of
            // nested `for option in [false, true]` loops).
            for bits in 0u32..1 << 10 {
                let on = |option: u32| bits & (1 << (9 - option)) != 0;
                let key = PermutationKey {
                    technique,
                    self_shadow: on(0),
                    specular_map: on(1),
                    ao_map: on(2),
                    alpha_test: on(3),
                    measure: on(4),
                    depth_offset: on(5),
                    mip_lod: on(6),
                    silhouette: on(7),
                    cell_walk: on(8),
                    uv_shading: on(9),
                };
                if key.is_valid() {
                    keys.push(key);
                }
            }
        }
        keys
    }

    /// The options, in the table's order: whether each is on, its `#define` and its label part.
    /// The one list `fragment_defines` and `label` read, so an option added here gets both.
    fn options(&self) -> [(bool, &'static str, &'static str); 10] {
        [
            (self.self_shadow, "SELF_SHADOW", "+shadow"),
            (self.specular_map, "SPECULAR_MAP", "+spec"),
            (self.ao_map, "AO_MAP", "+ao"),
            (self.alpha_test, "ALPHA_TEST", "+alpha"),
            (self.measure, "MEASURE", "+measure"),
            (self.depth_offset, "DEPTH_OFFSET", "+depth"),
            (self.mip_lod, "MIP_LOD", "+mip"),
            (self.silhouette, "SILHOUETTE", "+silhouette"),
            (self.cell_walk, "CELL_WALK", "+cells"),
            (self.uv_shading, "UV_SHADING", "+uv"),
        ]
    }

    /// The fragment-stage `#define`s of this key.
    pub fn fragment_defines(&self) -> Vec<&'static str> {
        let mut defines = vec![self.technique.define()];
        defines.extend(self.options().iter().filter(|o| o.0).map(|o| o.1));
        defines
    }

    /// A file-name-safe name, e.g. `pom+shadow+ao+alpha+measure`.
    pub fn label(&self) -> String {
        let mut label = self.technique.name().to_string();
        for (_, _, part) in self.options().iter().filter(|o| o.0) {
            label.push_str(part);
        }
        label
    }
}
