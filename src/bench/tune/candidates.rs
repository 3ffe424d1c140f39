//! The configurations the tuner measures (docs/tuning.md): normal mapping as the floor, parallax,
//! steep parallax, relief and POM over a small grid of layer counts and refinement steps, and
//! maxmip, the exact search. Every one is a kind of `auto`'s one pipeline (`Config::KINDS`), so
//! whatever a band chooses can be drawn beside the other bands' choices.

use crate::model::tuning::Config;
use crate::permutation::Technique;

/// The layered searches' layer counts (min_layers at the normal, max_layers at grazing views).
const LAYERS: [(u32, u32); 4] = [(4, 16), (8, 32), (16, 64), (32, 128)];

/// Every candidate, cheapest kinds first.
pub fn candidates() -> Vec<Config> {
    let mut all = vec![
        Config::of(Technique::Normal),
        Config::of(Technique::Parallax),
    ];
    for (min, max) in [LAYERS[1], LAYERS[3]] {
        all.push(Config::layered(Technique::SteepParallax, min, max, 0));
    }
    for (min, max) in &LAYERS[..3] {
        for binary in [4, 8] {
            all.push(Config::layered(Technique::Relief, *min, *max, binary));
        }
    }
    for (min, max) in LAYERS {
        for secant in [0, 3] {
            all.push(Config::layered(Technique::Pom, min, max, secant));
        }
    }
    all.push(Config::of(Technique::MaxMip));
    all
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_candidate_is_a_kind_of_the_auto_pipeline_and_named_once() {
        let all = candidates();
        assert!(all.iter().all(|c| Config::KINDS.contains(&c.technique)));
        let mut labels: Vec<String> = all.iter().map(Config::label).collect();
        labels.sort();
        labels.dedup();
        assert_eq!(labels.len(), all.len());
        assert_eq!(all[0].technique, Technique::Normal);
    }
}
