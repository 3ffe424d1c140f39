//! The tuner's measurements of one material and what `auto` draws from them (docs/tuning.md).
//!
//! A tuning holds, for every candidate configuration, per band of view angle, the mean texel error
//! of its pixels at those angles against the exact oracle, the share of them over one texel, and
//! its GPU time at the band's middle view. Choosing under a budget is pure arithmetic on that
//! table, so a budget can change (the viewer's slider, `--set material.error_budget=`) without a
//! new measurement; what the table depends on (`TuningKey`) cannot.

use crate::model::material_params::{MaterialParams, MAX_AUTO_BANDS};
use crate::permutation::Technique;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// One configuration the tuner measures and `auto` can draw in a band: a technique of the one
/// `auto` pipeline and its numbers (layer counts and refinement steps for the layered searches).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Config {
    #[serde(with = "technique_name")]
    pub technique: Technique,
    #[serde(default)]
    pub min_layers: u32,
    #[serde(default)]
    pub max_layers: u32,
    /// Relief's binary steps or POM's secant steps.
    #[serde(default)]
    pub steps: u32,
}

impl Config {
    /// The techniques `auto`'s pipeline holds, in the order of `glsl/include/auto.glsl`'s kinds.
    pub const KINDS: [Technique; 6] = [
        Technique::Parallax,
        Technique::SteepParallax,
        Technique::Relief,
        Technique::Pom,
        Technique::MaxMip,
        Technique::Normal,
    ];

    pub fn of(technique: Technique) -> Config {
        Config {
            technique,
            min_layers: 0,
            max_layers: 0,
            steps: 0,
        }
    }

    pub fn layered(technique: Technique, min_layers: u32, max_layers: u32, steps: u32) -> Config {
        Config {
            technique,
            min_layers,
            max_layers,
            steps,
        }
    }

    /// A short name: `pom 8-32 +2`, `relief 4-16 +5`, `maxmip`.
    pub fn label(&self) -> String {
        let name = self.technique.name();
        if !self.technique.is_layered_search() {
            return name.to_string();
        }
        let steps = match self.technique {
            Technique::SteepParallax => String::new(),
            _ => format!(" +{}", self.steps),
        };
        format!("{name} {}-{}{steps}", self.min_layers, self.max_layers)
    }

    /// The material fields, with their values, that make a material draw this configuration alone.
    pub fn settings(&self) -> Vec<(&'static str, u32)> {
        if !self.technique.is_layered_search() {
            return Vec::new();
        }
        let mut values = vec![
            ("min_layers", self.min_layers),
            ("max_layers", self.max_layers),
        ];
        match self.technique {
            Technique::Relief => values.push(("binary_steps", self.steps)),
            Technique::Pom => values.push(("secant_steps", self.steps)),
            _ => {}
        }
        values
    }

    /// The band's vec4 in the uniform block: kind, min_layers, max_layers, steps.
    pub fn uniform(&self) -> [f32; 4] {
        let kind = Config::KINDS
            .iter()
            .position(|t| *t == self.technique)
            .unwrap_or(0);
        [
            kind as f32,
            self.min_layers as f32,
            self.max_layers as f32,
            self.steps as f32,
        ]
    }
}

/// A technique as its command-line name in the tuning file (permutation.rs stays free of serde:
/// build.rs includes it).
mod technique_name {
    use crate::permutation::Technique;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(t: &Technique, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(t.name())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Technique, D::Error> {
        let name = String::deserialize(d)?;
        Technique::from_name(&name)
            .filter(|t| super::Config::KINDS.contains(t))
            .ok_or_else(|| {
                serde::de::Error::custom(format!("`{name}` is not a technique auto draws"))
            })
    }
}

/// What a tuning was measured for: a stale or foreign key is measured again, never reused.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TuningKey {
    /// FNV-1a 64 of the height map's size and texels, as drawn, in hex.
    pub height_hash: String,
    /// The height scale and the tiling, as written by `{}` of their f32 values.
    pub height_scale: String,
    pub tiling: String,
    pub device: String,
    pub driver: String,
    pub tool: String,
    /// The tuner's views (degrees from the normal) and image size, written as `0-85/9@160x120`.
    pub grid: String,
}

/// One candidate's measurement in one band.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BandMeasure {
    /// Mean texture-coordinate error, texels, of the band's pixels: the largest of the tuning
    /// views' means there (of the views with enough pixels in the band).
    pub mean_texels: f64,
    /// Share (0-1) of those pixels more than one texel off, likewise the largest of the views'.
    pub over_1_texel: f64,
    /// How many pixels of those views fell in the band.
    pub pixels: u64,
    /// Median GPU milliseconds of a frame at the band's middle view.
    pub gpu_ms: f64,
    /// The 95% interval of that median, `[low, high]` (normal mapping's median milliseconds
    /// times the interval of the candidate's ratio to it); `None` where it is not known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gpu_ms_ci95: Option<[f64; 2]>,
}

/// A candidate configuration with its measurement in every band.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    pub config: Config,
    pub bands: Vec<BandMeasure>,
}

/// One material's tuning: its key, the bands (equal, `band_deg` wide from the normal, the last
/// open to 90 degrees) and every candidate's measurements.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tuning {
    pub key: TuningKey,
    pub band_deg: f64,
    pub bands: usize,
    pub candidates: Vec<Candidate>,
}

/// An error budget: the mean texel error, and optionally the largest share of pixels over one
/// texel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Budget {
    pub mean_texels: f64,
    /// 0-1; `None`: no limit.
    pub max_over: Option<f64>,
}

impl Budget {
    /// A material's budget: `error_budget`, and `budget_over_percent` below 100.
    pub fn of(p: &MaterialParams) -> Budget {
        Budget {
            // Through the f32's shortest decimal, so a budget of 0.1 is 0.1 here too.
            mean_texels: decimal(p.error_budget),
            max_over: (p.budget_over_percent < 100.0)
                .then(|| decimal(p.budget_over_percent) / 100.0),
        }
    }

    pub fn met_by(&self, m: &BandMeasure) -> bool {
        m.pixels > 0
            && m.mean_texels <= self.mean_texels
            && self.max_over.is_none_or(|limit| m.over_1_texel <= limit)
    }
}

/// The share of the cheapest's time within which the tuner takes candidates' times as equal: its
/// rounds' target, each median's 95% interval within this share of it (`bench::tune::measure`).
pub const TIME_TIE: f64 = 0.05;

/// What a band runs under a budget and why.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BandChoice {
    pub config: Config,
    pub measure: BandMeasure,
    /// Whether the configuration meets the budget; false when none does (then it is the one with
    /// the least error, the best reachable).
    pub met: bool,
    /// The next cheapest configuration meeting the budget.
    pub runner_up: Option<(Config, BandMeasure)>,
}

impl Tuning {
    /// Per band, the cheapest candidate that meets `budget`, or the least-error one where none
    /// does. Of the candidates meeting it whose median time is within `TIME_TIE` of the
    /// cheapest's (what the tuner's rounds cannot tell apart), the one with the least error: so
    /// two runs choose alike where their times differ only by noise, and a tighter budget still
    /// never chooses a cheaper one (the window grows with the cheapest's time). Bands no pixel
    /// fell in take the band below's choice.
    pub fn choose(&self, budget: &Budget) -> Vec<BandChoice> {
        let mut choices: Vec<BandChoice> = Vec::new();
        for band in 0..self.bands {
            let mut meeting: Vec<&Candidate> = self
                .candidates
                .iter()
                .filter(|c| budget.met_by(&c.bands[band]))
                .collect();
            meeting.sort_by(|a, b| a.bands[band].gpu_ms.total_cmp(&b.bands[band].gpu_ms));
            if let Some(cheapest) = meeting.first().map(|c| c.bands[band].gpu_ms) {
                let high = cheapest * (1.0 + TIME_TIE);
                let tied = meeting.iter().take_while(|c| c.bands[band].gpu_ms <= high);
                let error = |c: &&&Candidate| c.bands[band].mean_texels;
                let best = tied
                    .enumerate()
                    .min_by(|a, b| error(&a.1).total_cmp(&error(&b.1)));
                if let Some((i, _)) = best {
                    let chosen = meeting.remove(i);
                    meeting.insert(0, chosen);
                }
            }
            let choice = match meeting.first() {
                Some(best) => BandChoice {
                    config: best.config,
                    measure: best.bands[band],
                    met: true,
                    runner_up: meeting.get(1).map(|c| (c.config, c.bands[band])),
                },
                None => match (self.least_error(band), choices.last()) {
                    (Some(best), _) => BandChoice {
                        config: best.config,
                        measure: best.bands[band],
                        met: false,
                        runner_up: None,
                    },
                    (None, Some(below)) => *below,
                    (None, None) => BandChoice {
                        config: Config::of(Technique::MaxMip),
                        measure: BandMeasure::default(),
                        met: false,
                        runner_up: None,
                    },
                },
            };
            choices.push(choice);
        }
        choices
    }

    /// The candidate with the least mean error in `band`, of those with pixels there.
    fn least_error(&self, band: usize) -> Option<&Candidate> {
        self.candidates
            .iter()
            .filter(|c| c.bands[band].pixels > 0)
            .min_by(|a, b| {
                a.bands[band]
                    .mean_texels
                    .total_cmp(&b.bands[band].mean_texels)
            })
    }

    /// The cheapest single configuration (least time summed over the bands) that meets `budget`
    /// in every band with pixels, if any does: what `auto` is compared against.
    pub fn cheapest_fixed(&self, budget: &Budget) -> Option<&Candidate> {
        self.candidates
            .iter()
            .filter(|c| c.bands.iter().all(|m| m.pixels == 0 || budget.met_by(m)))
            .min_by(|a, b| total_ms(a).total_cmp(&total_ms(b)))
    }

    /// What a material with this tuning draws under `budget`; the bands keep the tuning, so a
    /// new budget chooses again without a measurement (`AutoBands::rechoose`).
    pub fn auto_bands(self: &Arc<Tuning>, budget: &Budget) -> AutoBands {
        AutoBands {
            band_deg: self.band_deg as f32,
            bands: self.choose(budget).iter().map(|c| c.config).collect(),
            tuning: Some(self.clone()),
        }
    }
}

impl Default for BandMeasure {
    fn default() -> Self {
        BandMeasure {
            mean_texels: f64::INFINITY,
            over_1_texel: 1.0,
            pixels: 0,
            gpu_ms: 0.0,
            gpu_ms_ci95: None,
        }
    }
}

fn decimal(x: f32) -> f64 {
    format!("{x}").parse().unwrap_or(x as f64)
}

fn total_ms(c: &Candidate) -> f64 {
    c.bands.iter().map(|m| m.gpu_ms).sum()
}

/// What an `auto` material draws: a configuration per band of `band_deg` degrees from the normal
/// (at most `MAX_AUTO_BANDS`; the last band is open to 90), and the tuning they were chosen from.
#[derive(Clone, Debug, PartialEq)]
pub struct AutoBands {
    pub band_deg: f32,
    pub bands: Vec<Config>,
    pub tuning: Option<Arc<Tuning>>,
}

impl AutoBands {
    /// One configuration at every angle.
    pub fn fixed(config: Config) -> AutoBands {
        AutoBands {
            band_deg: 90.0,
            bands: vec![config],
            tuning: None,
        }
    }

    /// The bands `budget` chooses from the same tuning (unchanged without one).
    pub fn rechoose(&self, budget: &Budget) -> AutoBands {
        match &self.tuning {
            Some(t) => t.auto_bands(budget),
            None => self.clone(),
        }
    }

    /// The uniform block's part: band width, band count and the bands' vec4s.
    pub fn uniforms(&self) -> (f32, f32, [[f32; 4]; MAX_AUTO_BANDS]) {
        let mut bands = [[0.0; 4]; MAX_AUTO_BANDS];
        for (dst, c) in bands.iter_mut().zip(&self.bands) {
            *dst = c.uniform();
        }
        let count = self.bands.len().clamp(1, MAX_AUTO_BANDS);
        (self.band_deg, count as f32, bands)
    }
}

/// A tuning for tests: two bands of 45 degrees, each candidate's (mean texels, GPU ms) per band,
/// every band with 100 pixels and `over` of them over one texel.
#[cfg(test)]
pub(crate) fn example(over: f64, candidates: &[(Config, [(f64, f64); 2])]) -> Tuning {
    let measure = |(mean_texels, gpu_ms): (f64, f64)| BandMeasure {
        mean_texels,
        over_1_texel: over,
        pixels: 100,
        gpu_ms,
        gpu_ms_ci95: None,
    };
    Tuning {
        key: TuningKey {
            height_hash: "0".into(),
            height_scale: "0.05".into(),
            tiling: "1".into(),
            device: "d".into(),
            driver: "v".into(),
            tool: "t".into(),
            grid: "g".into(),
        },
        band_deg: 45.0,
        bands: 2,
        candidates: candidates
            .iter()
            .map(|(config, bands)| Candidate {
                config: *config,
                bands: bands.map(measure).to_vec(),
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three candidates over two bands: cheap and coarse, middling, exact and dear.
    fn tuning() -> Tuning {
        example(
            0.0,
            &[
                (Config::of(Technique::Parallax), [(0.3, 1.0), (3.0, 1.0)]),
                (
                    Config::layered(Technique::Pom, 8, 32, 0),
                    [(0.08, 2.0), (0.4, 2.5)],
                ),
                (Config::of(Technique::MaxMip), [(0.01, 3.0), (0.01, 4.0)]),
            ],
        )
    }

    fn budget(mean_texels: f64) -> Budget {
        Budget {
            mean_texels,
            max_over: None,
        }
    }

    #[test]
    fn each_band_takes_the_cheapest_configuration_within_the_budget() {
        let t = tuning();
        let chosen = t.choose(&budget(0.5));
        assert_eq!(chosen[0].config.technique, Technique::Parallax);
        assert_eq!(chosen[1].config.technique, Technique::Pom);
        assert_eq!(
            chosen[0].runner_up.map(|r| r.0.technique),
            Some(Technique::Pom)
        );
        assert!(chosen.iter().all(|c| c.met));
        assert_eq!(
            t.cheapest_fixed(&budget(0.5)).map(|c| c.config.technique),
            Some(Technique::Pom)
        );
    }

    #[test]
    fn of_times_within_the_tie_the_least_error_is_chosen() {
        // Band 0: POM 3% slower than parallax with less error is chosen, maxmip 10% slower is
        // not; band 1: POM 20% slower is not.
        let t = example(
            0.0,
            &[
                (Config::of(Technique::Parallax), [(0.3, 1.0), (0.3, 1.0)]),
                (
                    Config::layered(Technique::Pom, 8, 32, 0),
                    [(0.08, 1.03), (0.08, 1.2)],
                ),
                (Config::of(Technique::MaxMip), [(0.01, 1.1), (0.01, 1.3)]),
            ],
        );
        let chosen = t.choose(&budget(0.5));
        assert_eq!(chosen[0].config.technique, Technique::Pom);
        assert_eq!(
            chosen[0].runner_up.map(|r| r.0.technique),
            Some(Technique::Parallax)
        );
        assert_eq!(chosen[1].config.technique, Technique::Parallax);
    }

    #[test]
    fn a_tighter_budget_never_costs_less() {
        let t = tuning();
        let mut last = [0.0; 2];
        for b in [1.0, 0.5, 0.1, 0.05, 0.01] {
            for (band, c) in t.choose(&budget(b)).iter().enumerate() {
                assert!(c.measure.gpu_ms >= last[band], "budget {b} band {band}");
                last[band] = c.measure.gpu_ms;
            }
        }
    }

    #[test]
    fn an_unreachable_budget_is_reported_with_the_best_reachable_error() {
        let chosen = tuning().choose(&budget(0.001));
        assert!(chosen.iter().all(|c| !c.met));
        assert!(chosen
            .iter()
            .all(|c| c.config.technique == Technique::MaxMip));
        assert_eq!(chosen[1].measure.mean_texels, 0.01);
        assert!(tuning().cheapest_fixed(&budget(0.001)).is_none());
    }

    #[test]
    fn the_share_over_one_texel_can_rule_a_configuration_out() {
        let mut t = tuning();
        t.candidates[0].bands[0].over_1_texel = 0.2;
        let strict = Budget {
            mean_texels: 0.5,
            max_over: Some(0.01),
        };
        assert_eq!(t.choose(&strict)[0].config.technique, Technique::Pom);
    }

    #[test]
    fn bands_pack_into_the_uniform_block() {
        let auto = Arc::new(tuning()).auto_bands(&budget(0.5));
        let (deg, count, bands) = auto.uniforms();
        assert_eq!((deg, count), (45.0, 2.0));
        assert_eq!(bands[0][0], 0.0);
        assert_eq!(bands[1], [3.0, 8.0, 32.0, 0.0]);
    }
}
