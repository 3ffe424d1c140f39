//! The maps a material reads: their roles in binding order, and which of them a material's technique
//! and switches need ([`MapNeeds`]), decided before anything is loaded.

use crate::model::material_params::{Shading, TextureCompression};
use crate::model::Material;
/// Which maps a material reads, decided by the plan before anything is loaded.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct MapNeeds {
    pub colour: bool,
    pub normal: bool,
    pub height: bool,
    pub specular: bool,
    pub ao: bool,
    /// The max-height hierarchy of the height map (`surface::maxmip`), built on load.
    pub height_bounds: bool,
    /// The relaxed cone map of the height map (`surface::cone`), built on load or read from its
    /// cache, bound where the height bounds are (`MapRole::HeightBounds`).
    pub cone_map: bool,
    /// The packed bounds of the height map's hierarchy (`surface::packed_maxmip`), built on load.
    pub packed_bounds: bool,
    /// The averaged mip chain of the height map (`surface::height_mips`), for `mip_lod`.
    pub height_mips: bool,
    /// Metallic-roughness shading's maps.
    pub metal_roughness: bool,
    pub emissive: bool,
    /// The maps are drawn block-compressed (`texture_compression`); the derived ones are built
    /// from the decoded heights and stay uncompressed.
    pub compressed: bool,
}

impl MapNeeds {
    /// Every map of a whole set (the height bounds are derived, not one of its maps).
    pub const ALL: MapNeeds = MapNeeds {
        colour: true,
        normal: true,
        height: true,
        specular: true,
        ao: true,
        height_bounds: false,
        cone_map: false,
        packed_bounds: false,
        height_mips: false,
        metal_roughness: true,
        emissive: true,
        compressed: false,
    };

    /// What `material`'s technique and switches read of what its texture set offers: texture
    /// mapping never reads a normal or height map, normal mapping never a height map; the colour
    /// map is read for its colour or for the alpha test.
    pub fn of(material: &Material) -> MapNeeds {
        let t = material.technique;
        let p = &material.params;
        let (has_specular, has_ao) = material.textures.offers();
        let (has_metal_roughness, has_emissive) = material.textures.offers_metallic_roughness();
        let metallic_roughness = p.shading == Shading::MetallicRoughness;
        MapNeeds {
            colour: p.use_colour_map || p.alpha_test,
            normal: t.reads_normal_map(),
            height: t.reads_height(),
            specular: has_specular && p.use_specular_map,
            ao: has_ao && p.use_ao_map,
            height_bounds: t.reads_height_bounds(),
            cone_map: t.reads_cone_map(),
            packed_bounds: t.reads_packed_bounds(),
            height_mips: p.mip_lod && t.supports_lod_fade(),
            metal_roughness: has_metal_roughness && metallic_roughness,
            emissive: has_emissive && metallic_roughness,
            compressed: p.texture_compression == TextureCompression::Bc,
        }
    }

    /// The maps either needs.
    pub fn union(&self, other: &MapNeeds) -> MapNeeds {
        MapNeeds {
            colour: self.colour || other.colour,
            normal: self.normal || other.normal,
            height: self.height || other.height,
            specular: self.specular || other.specular,
            ao: self.ao || other.ao,
            height_bounds: self.height_bounds || other.height_bounds,
            cone_map: self.cone_map || other.cone_map,
            packed_bounds: self.packed_bounds || other.packed_bounds,
            height_mips: self.height_mips || other.height_mips,
            metal_roughness: self.metal_roughness || other.metal_roughness,
            emissive: self.emissive || other.emissive,
            compressed: self.compressed || other.compressed,
        }
    }

    /// Whether `role` is read.
    pub fn reads(&self, role: MapRole) -> bool {
        match role {
            MapRole::Colour => self.colour,
            MapRole::Normal => self.normal,
            MapRole::Height => self.height,
            MapRole::Specular => self.specular,
            MapRole::Ao => self.ao,
            MapRole::HeightBounds => self.height_bounds || self.cone_map,
            MapRole::PackedBounds => self.packed_bounds,
            MapRole::HeightMips => self.height_mips,
            MapRole::MetalRoughness => self.metal_roughness,
            MapRole::Emissive => self.emissive,
        }
    }
}

/// The maps of a material, in binding order (glsl/include/material.glsl).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MapRole {
    Colour,
    Normal,
    Height,
    Specular,
    Ao,
    /// Derived from the height map: its max-height hierarchy or its cone map (the auxiliary
    /// height data of the one technique a material runs).
    #[serde(rename = "height_bounds")]
    HeightBounds,
    /// Derived from the height map: its averaged mip chain (`mip_lod`).
    #[serde(rename = "height_mips")]
    HeightMips,
    /// Metallic-roughness shading's: roughness in green, metalness in blue.
    #[serde(rename = "metal_roughness")]
    MetalRoughness,
    Emissive,
    /// Derived from the height map: its hierarchy's bounds packed 16 to a texel
    /// (`surface::packed_maxmip`), unsigned integers.
    #[serde(rename = "packed_bounds")]
    PackedBounds,
}

impl MapRole {
    pub const ALL: [MapRole; 10] = [
        MapRole::Colour,
        MapRole::Normal,
        MapRole::Height,
        MapRole::Specular,
        MapRole::Ao,
        MapRole::HeightBounds,
        MapRole::HeightMips,
        MapRole::MetalRoughness,
        MapRole::Emissive,
        MapRole::PackedBounds,
    ];

    /// Whether the role is made from the height map rather than being a map a set has.
    pub fn is_derived(self) -> bool {
        matches!(
            self,
            MapRole::HeightBounds | MapRole::HeightMips | MapRole::PackedBounds
        )
    }

    pub fn name(self) -> &'static str {
        match self {
            MapRole::Colour => "colour",
            MapRole::Normal => "normal",
            MapRole::Height => "height",
            MapRole::Specular => "specular",
            MapRole::Ao => "ao",
            MapRole::HeightBounds => "height bounds",
            MapRole::HeightMips => "height mips",
            MapRole::MetalRoughness => "metal-roughness",
            MapRole::Emissive => "emissive",
            MapRole::PackedBounds => "packed bounds",
        }
    }
}
