//! The plan: what this scene needs, decided before anything is created (DESIGN section 4). Only the
//! pipelines of permutations some material uses, only the maps a material's technique reads, the
//! tessellation stages only if a material tessellates, the measurement attachment only if asked.

use crate::permutation::{PermutationKey, Technique};
use crate::scene::material::Material;
use crate::scene::Scene;
use std::collections::BTreeSet;

/// Which maps a material loads.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MapNeeds {
    pub colour: bool,
    pub normal: bool,
    pub height: bool,
    pub specular: bool,
    pub ao: bool,
}

impl MapNeeds {
    /// What `material` reads, given what its texture set offers (`has_specular`, `has_ao`).
    pub fn of(material: &Material, has_specular: bool, has_ao: bool) -> MapNeeds {
        let t = material.technique;
        let p = &material.params;
        MapNeeds {
            colour: p.use_colour_map,
            normal: t.reads_normal_map(),
            height: t.reads_height(),
            specular: has_specular && p.use_specular_map,
            ao: has_ao && p.use_ao_map,
        }
    }
}

impl MapNeeds {
    /// The maps either needs.
    pub fn union(&self, other: &MapNeeds) -> MapNeeds {
        MapNeeds {
            colour: self.colour || other.colour,
            normal: self.normal || other.normal,
            height: self.height || other.height,
            specular: self.specular || other.specular,
            ao: self.ao || other.ao,
        }
    }
}

/// The permutation a material is drawn with.
pub fn permutation_of(material: &Material, maps: &MapNeeds, measure: bool) -> PermutationKey {
    PermutationKey {
        technique: material.technique,
        self_shadow: material.params.self_shadow && material.technique.supports_self_shadow(),
        specular_map: maps.specular,
        ao_map: maps.ao,
        measure,
    }
}

/// What the renderer builds for a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Per material, in scene order: its maps and its permutation.
    pub materials: Vec<(MapNeeds, PermutationKey)>,
    /// With a split view (`settings.split`), per material the permutation of the right half.
    pub split: Vec<Option<PermutationKey>>,
    /// The distinct permutations, one pipeline each.
    pub permutations: BTreeSet<PermutationKey>,
    pub tessellation: bool,
    pub measure: bool,
    pub wireframe: bool,
}

impl Plan {
    /// `offers(i)` says whether material i's texture set has (specular, AO) maps.
    pub fn new(scene: &Scene, measure: bool, offers: impl Fn(usize) -> (bool, bool)) -> Plan {
        let used: BTreeSet<usize> = scene.models.iter().map(|m| m.material).collect();
        let mut materials = Vec::new();
        let mut split = Vec::new();
        let mut permutations = BTreeSet::new();
        for (i, m) in scene.materials.iter().enumerate() {
            let (spec, ao) = offers(i);
            let mut maps = MapNeeds::of(m, spec, ao);
            // The right half of a split view draws the same material with another technique: it
            // needs the maps of both.
            let other = scene.settings.split.map(|t| {
                let mut o = m.clone();
                o.technique = t;
                o.params.self_shadow &= t.supports_self_shadow();
                o
            });
            if let Some(o) = &other {
                maps = maps.union(&MapNeeds::of(o, spec, ao));
            }
            let key = permutation_of(m, &maps, measure);
            let split_key = other.map(|o| permutation_of(&o, &maps, measure));
            if used.contains(&i) {
                permutations.insert(key);
                permutations.extend(split_key);
            }
            materials.push((maps, key));
            split.push(split_key);
        }
        let tessellation = permutations
            .iter()
            .any(|k| k.technique == Technique::Tessellation);
        Plan {
            materials,
            split,
            permutations,
            tessellation,
            measure,
            wireframe: scene.settings.wireframe,
        }
    }
}
