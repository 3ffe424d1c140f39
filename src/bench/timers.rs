//! The timing renderers of a run: one per setting, and with fresh renderers a new one for each
//! round that visits the setting (docs/bench-format.md, "Fresh renderers"). On lavapipe one
//! renderer can run markedly slower than an identical one for as long as it lives (where the
//! driver's memory falls in the CPU's caches); a renderer per round gives a row's frames as many
//! placements as it had visits.

use crate::bench::config::BenchError;
use crate::model::Scene;
use crate::render::headless::Headless;
use crate::vk::Device;
use std::sync::Arc;

/// Owns the timing renderers, one per setting.
pub struct Timers {
    device: Arc<Device>,
    size: (u32, u32),
    per_material: bool,
    fresh: bool,
    renderers: Vec<Headless>,
    /// The round each renderer was made for (0: before the rounds).
    made_for: Vec<u32>,
    /// Renderers made so far, the first ones included.
    pub made: usize,
}

impl Timers {
    /// A renderer per scene at `size`; `per_material` times each material's draws, `fresh`
    /// makes each again for every round that asks for it.
    pub fn new(
        device: &Arc<Device>,
        scenes: &[Scene],
        size: (u32, u32),
        per_material: bool,
        fresh: bool,
    ) -> Result<Timers, BenchError> {
        let mut timers = Timers {
            device: device.clone(),
            size,
            per_material,
            fresh,
            renderers: Vec::new(),
            made_for: vec![0; scenes.len()],
            made: 0,
        };
        for scene in scenes {
            let renderer = timers.make(scene)?;
            timers.renderers.push(renderer);
        }
        Ok(timers)
    }

    fn make(&mut self, scene: &Scene) -> Result<Headless, BenchError> {
        let mut timer = Headless::new(&self.device, scene, self.size.0, self.size.1, false)?;
        timer.renderer.time_materials(self.per_material);
        self.made += 1;
        Ok(timer)
    }

    /// Setting `s`'s renderer for `round` (drawing `scene`): made anew if it was made for an
    /// earlier round and renderers are fresh. The new one is made before the old one is dropped,
    /// so its memory lies elsewhere. Its first frame is slow; a visit discards it anyway.
    pub fn for_round(
        &mut self,
        s: usize,
        scene: &Scene,
        round: u32,
    ) -> Result<&mut Headless, BenchError> {
        if self.fresh && self.made_for[s] != round {
            let fresh = self.make(scene)?;
            self.renderers[s] = fresh;
            self.made_for[s] = round;
        }
        Ok(&mut self.renderers[s])
    }
}
