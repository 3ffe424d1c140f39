//! The generated shader table: exactly the valid keys, and every module valid SPIR-V that builds a
//! pipeline on the device with validation on.

use crate::common;

use common::Gpu;
use std::collections::BTreeSet;
use tmtechs::permutation::{PermutationKey, Technique};
use tmtechs::render::pipelines::{surface_pipeline, SurfaceLayouts};
use tmtechs::render::plan::PipelineKey;
use tmtechs::shaders::SURFACE_PERMUTATIONS;

#[test]
fn table_holds_exactly_the_valid_keys() {
    let table: BTreeSet<PermutationKey> = SURFACE_PERMUTATIONS.iter().map(|(k, _)| *k).collect();
    assert_eq!(table.len(), SURFACE_PERMUTATIONS.len(), "duplicate keys");
    // Counted independently of `all_valid`: 13 techniques (the thesis' 8, maxmip, packed-maxmip,
    // cone, auto and the reference) x spec x AO x measure, an alpha-test variant of each for all
    // but the reference, and a self-shadow variant (with and without the alpha test) only for the
    // three layered searches, maxmip and auto; then a depth-offset variant of every unmeasured key
    // of parallax, the three layered searches, maxmip, packed-maxmip, cone and auto (8 x 2 x 4,
    // and the 5 x 2 x 4 self-shadowed ones);
    // then a mip_lod variant of every key of parallax and the three layered searches (parallax:
    // 2 x 8 and its 2 x 4 depth-offset keys; each layered search: 4 x 8 and its 4 x 4); then a
    // silhouette variant of every key of the three layered searches (each: twice 4 x 8 + 4 x 4);
    // then a cell-walk variant of every maxmip key (4 x 8 and its 4 x 4 depth-offset keys); then a
    // uv-view variant (no map reads) of every key so far without the specular and AO maps: a
    // quarter of them, as spec x AO are a factor of every term.
    let without_uv_view = (13 + 12) * 8
        + 5 * 2 * 8
        + 8 * 2 * 4
        + 5 * 2 * 4
        + (2 * 8 + 2 * 4)
        + 3 * (4 * 8 + 4 * 4)
        + 3 * 2 * (4 * 8 + 4 * 4)
        + (4 * 8 + 4 * 4);
    assert_eq!(table.len(), without_uv_view + without_uv_view / 4);
    for key in &table {
        assert!(
            !key.self_shadow
                || matches!(
                    key.technique,
                    Technique::SteepParallax
                        | Technique::Relief
                        | Technique::Pom
                        | Technique::MaxMip
                        | Technique::Auto
                ),
            "invalid key {key:?} compiled"
        );
        assert!(
            !key.alpha_test || key.technique != Technique::Reference,
            "invalid key {key:?} compiled"
        );
        assert!(
            !key.depth_offset || (key.technique.supports_depth_offset() && !key.measure),
            "invalid key {key:?} compiled"
        );
        assert!(
            !key.mip_lod
                || matches!(
                    key.technique,
                    Technique::Parallax
                        | Technique::SteepParallax
                        | Technique::Relief
                        | Technique::Pom
                ),
            "invalid key {key:?} compiled"
        );
        assert!(
            !key.silhouette
                || matches!(
                    key.technique,
                    Technique::SteepParallax | Technique::Relief | Technique::Pom
                ),
            "invalid key {key:?} compiled"
        );
        assert!(
            !key.cell_walk || key.technique == Technique::MaxMip,
            "invalid key {key:?} compiled"
        );
        assert!(
            !key.uv_shading || !(key.specular_map || key.ao_map),
            "invalid key {key:?} compiled"
        );
    }
    assert_eq!(table, PermutationKey::all_valid().into_iter().collect());
    for (key, modules) in SURFACE_PERMUTATIONS {
        let tessellated = key.technique == Technique::Tessellation;
        assert_eq!(modules.tess_control.is_some(), tessellated, "{key:?}");
        assert_eq!(modules.tess_eval.is_some(), tessellated, "{key:?}");
        // SPIR-V magic number, little-endian.
        for spv in [modules.vertex, modules.fragment] {
            assert_eq!(&spv[..4], &[0x03, 0x02, 0x23, 0x07]);
        }
    }
}

#[test]
fn every_permutation_builds_a_pipeline() {
    let gpu = Gpu::open();
    let layouts = SurfaceLayouts::new(&gpu.device).unwrap();
    for (key, _) in SURFACE_PERMUTATIONS {
        let key = PipelineKey {
            permutation: *key,
            double_sided: false,
            alpha_blend: false,
            wireframe: false,
        };
        let pipeline = surface_pipeline(&gpu.device, &layouts, &key)
            .unwrap_or_else(|e| panic!("{}: {e}", key.label()));
        drop(pipeline);
    }
    // Wireframe, double-sided and blending are pipeline states, not permutations: one check
    // each is enough, and blending once more with the measurement's integer attachment (which
    // does not blend).
    let mut measured = PermutationKey::plain(Technique::Pom);
    measured.measure = true;
    for (permutation, double_sided, alpha_blend, wireframe) in [
        (PermutationKey::plain(Technique::Pom), false, false, true),
        (PermutationKey::plain(Technique::Pom), true, false, false),
        (PermutationKey::plain(Technique::Pom), false, true, false),
        (measured, false, true, false),
    ] {
        let key = PipelineKey {
            permutation,
            double_sided,
            alpha_blend,
            wireframe,
        };
        drop(surface_pipeline(&gpu.device, &layouts, &key).unwrap());
    }
    drop(layouts);
    gpu.finish();
}
