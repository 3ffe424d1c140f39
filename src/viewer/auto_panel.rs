//! The material panel's part for `auto`: per band of view angle, what the material's budget
//! chooses from its tuning (configuration, predicted error, share over one texel, GPU time, the
//! runner-up), and "measure again": `tmtechs tune` of the scene file in a child process, polled
//! each frame, whose tuning under the material's key replaces the material's when it succeeds.

use crate::formats::tuning_file::TuningFile;
use crate::model::material::Material;
use crate::model::tuning::{Budget, Tuning, TuningKey};
use crate::model::Scene;
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::Arc;

/// One band's line of the table, as shown.
#[derive(Clone, Debug, PartialEq)]
pub struct BandRow {
    /// Degrees from the normal, `0-10°`; the last band is open to 90.
    pub angles: String,
    pub config: String,
    /// The predicted mean error in texels, or `not met (best X texel)`.
    pub error: String,
    pub over_1_texel: String,
    pub gpu_ms: String,
    pub runner_up: String,
}

/// What the panel says of an `auto` material without a tuning.
pub const NO_TUNING: &str = "no tuning: run `tmtechs tune`";

/// The table of `m`'s bands under its own budget; `Err(NO_TUNING)` without a tuning.
pub fn band_rows(m: &Material) -> Result<Vec<BandRow>, &'static str> {
    let tuning = m.auto.as_ref().and_then(|a| a.tuning.as_ref());
    let tuning = tuning.ok_or(NO_TUNING)?;
    let choices = tuning.choose(&Budget::of(&m.params));
    let last = choices.len().saturating_sub(1);
    let rows = choices.iter().enumerate().map(|(band, c)| {
        let from = band as f64 * tuning.band_deg;
        let to = if band == last {
            90.0
        } else {
            from + tuning.band_deg
        };
        let error = if c.met {
            format!("{:.3}", c.measure.mean_texels)
        } else {
            format!("not met (best {:.3} texel)", c.measure.mean_texels)
        };
        BandRow {
            angles: format!("{from:.0}-{to:.0}°"),
            config: c.config.label(),
            error,
            over_1_texel: format!("{:.1}%", 100.0 * c.measure.over_1_texel),
            gpu_ms: format!("{:.3}", c.measure.gpu_ms),
            runner_up: c.runner_up.map_or("-".into(), |(r, _)| r.label()),
        }
    });
    Ok(rows.collect())
}

/// Material `i`'s (`m`) band table and the "measure again" button; a failure to start goes to
/// `message`.
pub fn show(
    ui: &mut egui::Ui,
    m: &Material,
    i: usize,
    retune: &mut Retune,
    message: &mut Option<String>,
) {
    let rows = match band_rows(m) {
        Ok(rows) => rows,
        Err(text) => {
            ui.label(text);
            return;
        }
    };
    egui::Grid::new(format!("auto bands {i}"))
        .striped(true)
        .show(ui, |ui| {
            for head in [
                "view",
                "config",
                "texels",
                ">1 texel",
                "GPU ms",
                "runner-up",
            ] {
                ui.strong(head);
            }
            ui.end_row();
            for r in &rows {
                for cell in [
                    &r.angles,
                    &r.config,
                    &r.error,
                    &r.over_1_texel,
                    &r.gpu_ms,
                    &r.runner_up,
                ] {
                    ui.label(cell.as_str());
                }
                ui.end_row();
            }
        });
    let tuning = m.auto.as_ref().and_then(|a| a.tuning.clone());
    let why_not = retune.why_not();
    let button = ui.add_enabled(why_not.is_none(), egui::Button::new("measure again"));
    let button = button.on_disabled_hover_text(why_not.unwrap_or_default());
    if let (true, Some(tuning)) = (button.clicked(), tuning) {
        if let Err(e) = retune.start(&tuning) {
            *message = Some(e);
        }
    }
}

/// Takes the background measurement's result, once it has finished: the tunings of `scene`
/// replaced (returns true: the renderer must update), or why not in `message`.
pub fn poll(retune: &mut Retune, scene: &mut Scene, message: &mut Option<String>) -> bool {
    match retune.poll(scene) {
        Some(Ok(())) => {
            *message = Some("measured again: the bands come from the measured tuning".into());
            true
        }
        Some(Err(e)) => {
            *message = Some(e);
            false
        }
        None => false,
    }
}

/// `tmtechs tune` of the scene file in the background.
#[derive(Debug, Default)]
pub struct Retune {
    /// The file the scene came from; `None` (a preset) disables "measure again".
    pub scene_file: Option<PathBuf>,
    /// The tuning file (the global `--tuning`).
    pub tuning_file: PathBuf,
    /// The `--device` filter the measurement runs with.
    pub device: Option<String>,
    running: Option<Running>,
}

/// A measurement under way, and the key of the tuning it measures again.
#[derive(Debug)]
struct Running {
    child: Child,
    key: TuningKey,
}

impl Retune {
    pub fn new(scene_file: Option<PathBuf>, tuning_file: PathBuf, device: Option<String>) -> Self {
        Retune {
            scene_file,
            tuning_file,
            device,
            running: None,
        }
    }

    /// Why "measure again" is disabled; `None` when it can run.
    pub fn why_not(&self) -> Option<&'static str> {
        if self.running.is_some() {
            Some("measuring: the bands change when it finishes")
        } else if self.scene_file.is_none() {
            Some("the scene is not from a file: `tmtechs tune` measures scene files")
        } else {
            None
        }
    }

    /// Starts `tmtechs tune --again --scene FILE --tuning FILE`, which measures `previous`'
    /// material again.
    pub fn start(&mut self, previous: &Tuning) -> Result<(), String> {
        let scene_file = self
            .scene_file
            .clone()
            .ok_or("the scene is not from a file")?;
        let exe = std::env::current_exe().map_err(|e| format!("measure again: {e}"))?;
        let mut command = Command::new(exe);
        command
            .args(["tune", "--again", "--scene"])
            .arg(&scene_file);
        command.arg("--tuning").arg(&self.tuning_file);
        if let Some(device) = &self.device {
            command.args(["--device", device]);
        }
        let child = command
            .stdout(Stdio::null())
            .spawn()
            .map_err(|e| format!("cannot run tmtechs tune: {e}"))?;
        self.running = Some(Running {
            child,
            key: previous.key.clone(),
        });
        Ok(())
    }

    /// Once the measurement has finished: on success, every `auto` material of `scene` tuned under
    /// its key takes the tuning the file then holds, under its own budget.
    pub fn poll(&mut self, scene: &mut Scene) -> Option<Result<(), String>> {
        let running = self.running.as_mut()?;
        let status = match running.child.try_wait() {
            Ok(None) => return None,
            Ok(Some(status)) => status,
            Err(e) => return Some(Err(format!("measure again: {e}"))),
        };
        let key = self.running.take()?.key;
        if !status.success() {
            return Some(Err(format!(
                "tmtechs tune failed ({status}): see its output"
            )));
        }
        let file = match TuningFile::read(&self.tuning_file) {
            Ok(file) => file,
            Err(e) => return Some(Err(e)),
        };
        let Some(tuning) = file.find(&key) else {
            return Some(Err(format!(
                "{} holds no tuning under the material's key (edited since the file was read?)",
                self.tuning_file.display()
            )));
        };
        replace_tuning(scene, &Arc::new(tuning.clone()));
        Some(Ok(()))
    }
}

impl Drop for Retune {
    /// A measurement still running when the viewer closes is stopped.
    fn drop(&mut self) {
        if let Some(mut running) = self.running.take() {
            let _ = running.child.kill();
            let _ = running.child.wait();
        }
    }
}

/// Every `auto` material of `scene` whose tuning has `tuning`'s key takes it, with the bands its
/// budget chooses.
pub fn replace_tuning(scene: &mut Scene, tuning: &Arc<Tuning>) {
    for m in &mut scene.materials {
        let same = m.auto.as_ref().and_then(|a| a.tuning.as_ref());
        if same.is_some_and(|t| t.key == tuning.key) {
            m.auto = Some(tuning.auto_bands(&Budget::of(&m.params)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::presets;
    use crate::model::tuning::{example, Config};
    use crate::permutation::Technique;

    /// Two bands of 45 degrees: parallax cheap and coarse, POM middling, maxmip exact and dear.
    fn tuning() -> Arc<Tuning> {
        Arc::new(example(
            0.25,
            &[
                (Config::of(Technique::Parallax), [(0.3, 1.0), (3.0, 1.0)]),
                (
                    Config::layered(Technique::Pom, 8, 32, 2),
                    [(0.08, 2.0), (0.4, 2.5)],
                ),
                (Config::of(Technique::MaxMip), [(0.01, 3.0), (0.05, 4.0)]),
            ],
        ))
    }

    /// The pom preset with its material on `auto`, tuned by `tuning()` under a budget of 0.5.
    fn auto_scene() -> Scene {
        let mut scene = presets::by_name("pom").unwrap();
        scene.set_technique(Technique::Auto);
        let m = &mut scene.materials[0];
        m.params.error_budget = 0.5;
        m.auto = Some(tuning().auto_bands(&Budget::of(&m.params)));
        scene
    }

    fn band_techniques(scene: &Scene) -> Vec<Technique> {
        let auto = scene.materials[0].auto.as_ref().unwrap();
        auto.bands.iter().map(|c| c.technique).collect()
    }

    #[test]
    fn a_budget_edit_chooses_the_bands_again_from_the_stored_tuning() {
        let mut scene = auto_scene();
        assert_eq!(
            band_techniques(&scene),
            [Technique::Parallax, Technique::Pom]
        );
        crate::formats::overrides::apply(&mut scene, "material.error_budget=0.02").unwrap();
        super::super::params::rechoose_auto(&mut scene);
        assert_eq!(
            band_techniques(&scene),
            [Technique::MaxMip, Technique::MaxMip]
        );
    }

    #[test]
    fn the_table_shows_each_band_and_the_budgets_it_misses() {
        let mut scene = auto_scene();
        scene.materials[0].params.error_budget = 0.02;
        let rows = band_rows(&scene.materials[0]).unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0].angles, "0-45°");
        assert_eq!(rows[1].angles, "45-90°");
        assert_eq!(
            (rows[0].config.as_str(), rows[0].error.as_str()),
            ("maxmip", "0.010")
        );
        assert_eq!(rows[0].over_1_texel, "25.0%");
        assert_eq!(rows[0].gpu_ms, "3.000");
        assert_eq!(rows[1].error, "not met (best 0.050 texel)");
        scene.materials[0].params.error_budget = 0.5;
        let rows = band_rows(&scene.materials[0]).unwrap();
        assert_eq!(rows[0].runner_up, "pom 8-32 +2");
        assert_eq!(rows[1].runner_up, "maxmip");
        scene.materials[0].auto = None;
        assert_eq!(band_rows(&scene.materials[0]), Err(NO_TUNING));
    }

    #[test]
    fn a_measured_tuning_replaces_the_one_under_its_key() {
        let mut scene = auto_scene();
        let mut measured = (*tuning()).clone();
        measured.candidates.remove(0);
        replace_tuning(&mut scene, &Arc::new(measured.clone()));
        assert_eq!(band_techniques(&scene), [Technique::Pom, Technique::Pom]);
        measured.key.device = "another".into();
        measured.candidates.remove(0);
        replace_tuning(&mut scene, &Arc::new(measured));
        assert_eq!(band_techniques(&scene), [Technique::Pom, Technique::Pom]);
    }

    #[test]
    fn measure_again_needs_a_scene_file() {
        let retune = Retune::new(None, PathBuf::from("t.json"), None);
        assert!(retune.why_not().is_some());
        let retune = Retune::new(Some("s.xml".into()), PathBuf::from("t.json"), None);
        assert_eq!(retune.why_not(), None);
    }
}
