//! The plan: what this scene needs, decided before anything is created (docs/architecture.md,
//! section 4). Only the pipelines of permutations some drawn material uses, only the maps a
//! material's technique reads (a material no model draws loads nothing), the tessellation stages
//! only if a material tessellates, the measurement attachment only if asked.

use crate::model::maps::MapNeeds;
use crate::model::material::Material;
use crate::model::Scene;
use crate::permutation::{PermutationKey, Technique};
use std::collections::BTreeSet;

/// The permutation a material is drawn with; `map_reads` is the scene's `settings.map_reads`.
pub fn permutation_of(
    material: &Material,
    maps: &MapNeeds,
    measure: bool,
    map_reads: bool,
) -> PermutationKey {
    let t = material.technique;
    PermutationKey {
        technique: t,
        self_shadow: material.params.self_shadow && t.supports_self_shadow(),
        // Without map reads the specular and AO maps are not read either (permutation.rs).
        specular_map: maps.specular && map_reads,
        ao_map: maps.ao && map_reads,
        alpha_test: material.params.alpha_test && t.supports_alpha_test(),
        measure,
        // Measuring leaves it out: it changes neither the uv nor the reads (permutation.rs).
        depth_offset: material.params.depth_offset && t.supports_depth_offset() && !measure,
        mip_lod: material.params.mip_lod && t.supports_lod_fade(),
        silhouette: material.params.silhouette && t.supports_silhouette(),
        cell_walk: material.params.maxmip_levels == 1 && t.supports_cell_walk(),
        uv_shading: !map_reads,
    }
}

/// One surface pipeline: a permutation and the fixed-function state that goes with it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PipelineKey {
    pub permutation: PermutationKey,
    /// No back-face culling (the material's `double_sided`).
    pub double_sided: bool,
    /// Blended over what is behind, without depth writes (the material's `alpha_blend`).
    pub alpha_blend: bool,
    /// Lines instead of filled triangles (the scene's `wireframe`).
    pub wireframe: bool,
}

impl PipelineKey {
    /// The permutation's label with the state, e.g. `pom+alpha double-sided`.
    pub fn label(&self) -> String {
        let mut label = self.permutation.label();
        if self.double_sided {
            label.push_str(" double-sided");
        }
        if self.alpha_blend {
            label.push_str(" blended");
        }
        if self.wireframe {
            label.push_str(" wireframe");
        }
        label
    }
}

/// What one material is drawn with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MaterialPlan {
    /// Some model draws it; an unused material loads nothing and builds no pipeline.
    pub used: bool,
    /// The maps it loads (none when unused).
    pub maps: MapNeeds,
    pub permutation: PermutationKey,
    /// With a split view (`settings.split`): the permutation of the right half.
    pub split: Option<PermutationKey>,
    pub double_sided: bool,
    /// Drawn after the opaque materials, back to front (`alpha_blend`).
    pub alpha_blend: bool,
}

/// What the renderer builds for a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Per material, in scene order.
    pub materials: Vec<MaterialPlan>,
    /// The distinct permutations of the used materials.
    pub permutations: BTreeSet<PermutationKey>,
    /// Some used material tessellates: the pipelines with tessellation stages are needed.
    pub tessellation: bool,
    pub measure: bool,
    pub wireframe: bool,
}

impl Plan {
    pub fn new(scene: &Scene, measure: bool) -> Plan {
        let used = scene.used_materials();
        let map_reads = scene.settings.map_reads;
        let materials: Vec<MaterialPlan> = scene
            .materials
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let used = used.contains(&i);
                // The right half of a split view draws the same material with another
                // technique: it needs the maps of both.
                let other = scene.settings.split.map(|t| {
                    let mut o = m.clone();
                    o.technique = t;
                    o.params.self_shadow &= t.supports_self_shadow();
                    o
                });
                let maps = match (used, &other) {
                    (false, _) => MapNeeds::default(),
                    (true, None) => MapNeeds::of(m),
                    (true, Some(o)) => MapNeeds::of(m).union(&MapNeeds::of(o)),
                };
                MaterialPlan {
                    used,
                    maps,
                    permutation: permutation_of(m, &maps, measure, map_reads),
                    split: other.map(|o| permutation_of(&o, &maps, measure, map_reads)),
                    double_sided: m.params.double_sided,
                    alpha_blend: m.params.alpha_blend,
                }
            })
            .collect();
        let permutations: BTreeSet<PermutationKey> = materials
            .iter()
            .filter(|m| m.used)
            .flat_map(|m| std::iter::once(m.permutation).chain(m.split))
            .collect();
        let tessellation = permutations
            .iter()
            .any(|k| k.technique == Technique::Tessellation);
        Plan {
            materials,
            permutations,
            tessellation,
            measure,
            wireframe: scene.settings.wireframe,
        }
    }

    /// The pipeline material `index` is drawn with.
    pub fn pipeline_of(&self, index: usize) -> PipelineKey {
        let m = &self.materials[index];
        PipelineKey {
            permutation: m.permutation,
            double_sided: m.double_sided,
            alpha_blend: m.alpha_blend,
            wireframe: self.wireframe,
        }
    }

    /// The pipeline material `index` is drawn with in the right half of a split view.
    pub fn split_pipeline_of(&self, index: usize) -> Option<PipelineKey> {
        let m = &self.materials[index];
        m.split.map(|permutation| PipelineKey {
            permutation,
            double_sided: m.double_sided,
            alpha_blend: m.alpha_blend,
            wireframe: self.wireframe,
        })
    }

    /// Whether the scene is drawn as a split view.
    pub fn is_split(&self) -> bool {
        self.materials.iter().any(|m| m.split.is_some())
    }

    /// Every pipeline the used materials need, one per distinct key.
    pub fn pipelines(&self) -> BTreeSet<PipelineKey> {
        (0..self.materials.len())
            .filter(|&i| self.materials[i].used)
            .flat_map(|i| std::iter::once(self.pipeline_of(i)).chain(self.split_pipeline_of(i)))
            .collect()
    }
}
