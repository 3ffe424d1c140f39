//! Tunings for a scene's materials: each found in the tuning file under its key, or measured and
//! kept there (`tune`); `auto` materials then take their bands under their own budget.

use super::{key_of, plane_of, tiling_of, tune_plane, TuneConfig};
use crate::bench::run::BenchError;
use crate::bench::truth::ground_truth::MeasuredPlane;
use crate::formats::tuning_file::TuningFile;
use crate::model::material::Material;
use crate::model::tuning::{Budget, Tuning};
use crate::model::Scene;
use crate::permutation::Technique;
use crate::vk::Device;
use std::path::Path;
use std::sync::Arc;

/// A material's tuning, and whether it was measured just now (rather than found in the file).
#[derive(Clone, Debug)]
pub struct MaterialTuning {
    pub material: String,
    pub budget: Budget,
    pub tuning: Arc<Tuning>,
    pub measured: bool,
}

/// Which materials to tune.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// The `auto` ones (what drawing the scene needs).
    Auto,
    /// Every material with a height map (`tmtechs tune`).
    HeightMapped,
}

impl Which {
    fn takes(self, m: &Material) -> bool {
        match self {
            Which::Auto => m.technique == Technique::Auto,
            Which::HeightMapped => m.has_height_map(),
        }
    }
}

/// Finds or measures the tuning of every material `which` takes, keeps new ones in the file at
/// `path`, and gives each `auto` material its bands. A tuning whose key differs in anything (the
/// height map's texels, height scale, tiling, device, driver, tool version, grid) is not used:
/// it is measured again; with `config.again` every one is.
pub fn resolve(
    device: &Arc<Device>,
    scene: &mut Scene,
    path: &Path,
    config: &TuneConfig,
    which: Which,
) -> Result<Vec<MaterialTuning>, BenchError> {
    let setup = BenchError::Setup;
    let mut file = TuningFile::read(path).map_err(setup)?;
    let max_size = device.physical.limits.max_image_dimension2_d;
    let mut tuned = Vec::new();
    let mut measured_now = Vec::new();
    for index in 0..scene.materials.len() {
        let material = &scene.materials[index];
        if !which.takes(material) {
            continue;
        }
        let tiling = tiling_of(scene, index);
        let plane_scene = plane_of(material, tiling);
        let plane = MeasuredPlane::of_scene(&plane_scene, max_size)
            .map_err(|e| setup(format!("material `{}`: {e}", material.name)))?;
        let key = key_of(device, &plane, tiling, config);
        // With `again`, a key is measured once in this call, then found like any other.
        let found = file
            .find(&key)
            .filter(|_| !config.again || measured_now.contains(&key));
        let (tuning, measured) = match found {
            Some(t) => (Arc::new(t.clone()), false),
            None => {
                let t = tune_plane(device, &plane_scene, &plane, key.clone(), config)?;
                measured_now.push(key);
                file.put(t.clone());
                file.write(path).map_err(setup)?;
                (Arc::new(t), true)
            }
        };
        let budget = Budget::of(&material.params);
        let material = &mut scene.materials[index];
        if material.technique == Technique::Auto {
            material.auto = Some(tuning.auto_bands(&budget));
        }
        tuned.push(MaterialTuning {
            material: material.name.clone(),
            budget,
            tuning,
            measured,
        });
    }
    Ok(tuned)
}
