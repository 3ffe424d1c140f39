//! The triangle budget of tessellation, estimated on the CPU before a frame is drawn.
//!
//! A tessellated patch makes about 1.5 n² triangles at factor n, so a dense mesh at a high factor
//! asks for hundreds of millions of triangles (a 256 x 256 grid at factor 64: 805 million), which
//! on a software rasterizer is minutes per frame. Before each frame this module evaluates every
//! patch's edge factors exactly as `glsl/surface.tesc` does (`edge_factor` there and here must stay
//! the same formula), counts the triangles the fixed-function tessellator will make of them, and,
//! when the frame would exceed `settings.triangle_budget`, finds one scale of every factor that
//! fits. The shader multiplies its factors by that scale (`frame.limits.y`).
//!
//! The estimate is skipped when a cheap bound (every patch at its material's largest factor)
//! already fits, so the usual scenes cost nothing; when even factor 1 everywhere exceeds the budget
//! there is nothing to scale and the scale is 0 (factor 1).

use crate::model::material::{MaterialParams, TessMode};
use crate::model::Scene;
use crate::permutation::Technique;
use crate::vk::Device;
use ash::vk;
use glam::{Mat4, Vec3};

/// The object-space triangles of a mesh drawn with tessellation, kept on the CPU for the estimate.
#[derive(Clone, Debug, Default)]
pub struct Patches {
    pub positions: Vec<Vec3>,
    pub indices: Vec<u32>,
}

impl Patches {
    pub fn count(&self) -> usize {
        self.indices.len() / 3
    }
}

/// One tessellated draw: its patches, where the model puts them, and its material's numbers.
pub struct TessDraw<'a> {
    pub patches: &'a Patches,
    pub model: Mat4,
    pub params: &'a MaterialParams,
}

/// The camera and device numbers the control shader reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TessView {
    pub eye: Vec3,
    /// `proj[1][1]`: 1 / tan(fov_y / 2).
    pub proj_y: f32,
    pub viewport_height: f32,
    pub max_level: f32,
}

/// What the estimate found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BudgetFit {
    /// Triangles the frame would make unscaled (a bound when the per-patch count was skipped).
    pub requested: u64,
    /// The scale of every factor (1 = within budget, 0 = factor 1 everywhere).
    pub scale: f32,
    /// Triangles the frame makes at `scale`, as the CPU counts them.
    pub triangles: u64,
    pub budget: u64,
}

impl BudgetFit {
    pub fn over_budget(&self) -> bool {
        self.scale < 1.0
    }
}

/// Above this many patches a frame is not counted patch by patch (a GPU's budget of millions would
/// cost a CPU tenths of a second per camera move): the bound of every patch at its largest factor
/// is scaled instead.
const MAX_COUNTED_PATCHES: u64 = 1_000_000;

/// Below this distance from the eye an edge counts as at this distance (surface.tesc's guard).
const MIN_EDGE_DISTANCE: f32 = 1e-6;

/// An edge's factor before the budget's scale and the clamp: surface.tesc's `edge_factor`.
pub fn edge_factor(a: Vec3, b: Vec3, p: &MaterialParams, view: &TessView) -> f32 {
    let dist = view.eye.distance(0.5 * (a + b)).max(MIN_EDGE_DISTANCE);
    match p.tess_mode {
        TessMode::Screen => {
            let pixels = a.distance(b) / dist * view.proj_y.abs() * 0.5 * view.viewport_height;
            (pixels / p.tess_edge_px).min(p.tess_factor)
        }
        TessMode::Distance => {
            let range = (p.tess_dist_max - p.tess_dist_min).max(1e-4);
            let t = ((dist - p.tess_dist_min) / range).clamp(0.0, 1.0);
            p.tess_factor * (1.0 - t) + t
        }
    }
}

/// The integer level the tessellator uses for `factor` (equal spacing: clamped, rounded up).
fn level(factor: f32, scale: f32, max_level: f32) -> u64 {
    (factor * scale).clamp(1.0, max_level).ceil() as u64
}

/// Triangles of a triangle patch with outer levels `outer` and inner level `inner` (integers,
/// equal spacing, inner = the largest outer as surface.tesc sets it): rings of triangles from the
/// outer edge inward, each ring's inner edges two segments shorter.
pub fn patch_triangles(outer: [u64; 3], inner: u64) -> u64 {
    if inner <= 1 {
        return 1;
    }
    // The outermost ring joins the outer edges to the first inner ring (inner - 2 segments a side).
    let mut triangles = outer.iter().sum::<u64>() + 3 * (inner - 2);
    let mut m = inner - 2;
    while m >= 2 {
        // A ring of m segments a side joined to one of m - 2: 3m + 3(m - 2) triangles.
        triangles += 6 * m - 6;
        m -= 2;
    }
    triangles + u64::from(m == 1)
}

fn count(factors: &[[f32; 3]], scale: f32, max_level: f32) -> u64 {
    factors
        .iter()
        .map(|f| {
            let outer = f.map(|x| level(x, scale, max_level));
            patch_triangles(outer, outer.into_iter().max().unwrap_or(1))
        })
        .sum()
}

/// Finds the scale that keeps `draws` within `budget` triangles.
pub fn fit(draws: &[TessDraw], view: &TessView, budget: u64) -> BudgetFit {
    let patches: u64 = draws.iter().map(|d| d.patches.count() as u64).sum();
    let bound: u64 = draws
        .iter()
        .map(|d| {
            let n = level(d.params.tess_factor, 1.0, view.max_level);
            d.patches.count() as u64 * patch_triangles([n; 3], n)
        })
        .sum();
    let fits = |requested, scale, triangles| BudgetFit {
        requested,
        scale,
        triangles,
        budget,
    };
    if bound <= budget {
        return fits(bound, 1.0, bound);
    }
    if patches >= budget {
        return fits(bound, 0.0, patches);
    }
    if patches > MAX_COUNTED_PATCHES {
        // Too many to count every frame: scale as if every patch were at its largest factor,
        // which bounds the real count from above (and so may scale more than needed).
        let at = |scale: f32| -> u64 {
            draws
                .iter()
                .map(|d| {
                    let n = level(d.params.tess_factor, scale, view.max_level);
                    d.patches.count() as u64 * patch_triangles([n; 3], n)
                })
                .sum()
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..16 {
            let mid = 0.5 * (lo + hi);
            match at(mid) <= budget {
                true => lo = mid,
                false => hi = mid,
            }
        }
        return fits(bound, lo, at(lo));
    }
    let mut factors = Vec::with_capacity(patches as usize);
    for d in draws {
        let world: Vec<Vec3> = d
            .patches
            .positions
            .iter()
            .map(|p| d.model.transform_point3(*p))
            .collect();
        for t in d.patches.indices.chunks_exact(3) {
            let [a, b, c] = [0, 1, 2].map(|i| world[t[i] as usize]);
            // Outer level i belongs to the edge opposite control point i, as in surface.tesc.
            let edge = |p, q| edge_factor(p, q, d.params, view);
            factors.push([edge(b, c), edge(c, a), edge(a, b)]);
        }
    }
    let requested = count(&factors, 1.0, view.max_level);
    if requested <= budget {
        return fits(requested, 1.0, requested);
    }
    // Triangles grow about as the square of the scale, in integer steps as each factor crosses a
    // whole level: start from the square-root guess and bisect for the largest scale that fits.
    // Aim 1% low: the GPU may round a factor's last bit otherwise than we do.
    let target = budget - budget / 100;
    let fits_at = |scale: f32| count(&factors, scale, view.max_level);
    let guess = (target as f32 / requested as f32).sqrt();
    let (mut lo, mut hi) = match fits_at(guess) <= target {
        true => (guess, (2.0 * guess).min(1.0)),
        false => (0.0, guess),
    };
    for _ in 0..12 {
        let mid = 0.5 * (lo + hi);
        match fits_at(mid) <= target {
            true => lo = mid,
            false => hi = mid,
        }
    }
    // At scale 0 every factor is 1: the patches themselves, which fit (checked above).
    fits(requested, lo, fits_at(lo))
}

/// The triangle budget of a device when the scene says `auto`. Lavapipe's cost grows faster than
/// its triangle count once a frame has more than some 50 000 tessellated triangles (a 16 x 16 grid in
/// distance mode at 200x150: 47 000 triangles 0.14 s, 97 000 1.3 s, 193 000 4.3 s of GPU time), so a
/// software device gets 50 000; a GPU draws tens of millions a frame in milliseconds.
pub fn device_default(device: &Device) -> u32 {
    match device.physical.device_type {
        vk::PhysicalDeviceType::CPU => 50_000,
        _ => 20_000_000,
    }
}

/// The budget `scene` asks for on `device`.
pub fn budget(scene: &Scene, device: &Device) -> u32 {
    scene
        .settings
        .triangle_budget
        .unwrap_or_else(|| device_default(device))
}

/// Whether models of `material` are drawn with tessellation (the split view's right half too).
pub fn tessellates(scene: &Scene, material: usize) -> bool {
    scene.materials[material].technique == Technique::Tessellation
        || scene.settings.split == Some(Technique::Tessellation)
}

/// The renderer's side: the last fit (recomputed only when the view, a transform, a material's
/// numbers or the budget change) and whether the warning was given.
#[derive(Default)]
pub struct BudgetState {
    last: Option<LastFit>,
    warned: bool,
}

/// What a fit was computed from, and the fit.
struct LastFit {
    view: TessView,
    /// Each tessellated draw's model matrix and material numbers.
    inputs: Vec<(Mat4, MaterialParams)>,
    budget: u64,
    fit: BudgetFit,
}

impl BudgetState {
    /// The fit of this frame's tessellated draws (`SceneGpu::tess_draws`) within `budget`
    /// triangles; `None` when nothing tessellates. Warns once (on stderr) the first time a frame
    /// is over budget.
    pub fn frame(&mut self, draws: &[TessDraw], view: TessView, budget: u32) -> Option<BudgetFit> {
        if draws.is_empty() {
            return None;
        }
        let inputs: Vec<_> = draws.iter().map(|d| (d.model, *d.params)).collect();
        let budget = u64::from(budget);
        let fit = match &self.last {
            Some(l) if l.view == view && l.inputs == inputs && l.budget == budget => l.fit,
            _ => fit(draws, &view, budget),
        };
        self.last = Some(LastFit {
            view,
            inputs,
            budget,
            fit,
        });
        if fit.over_budget() && !self.warned {
            self.warned = true;
            eprintln!(
                "warning: tessellation would make {} triangles a frame, over the triangle budget of \
                 {} (settings.triangle_budget): every factor scaled by {:.3}, {} triangles; lower \
                 material.tess_factor or raise material.tess_edge_px",
                fit.requested, fit.budget, fit.scale, fit.triangles
            );
        }
        Some(fit)
    }

    /// Drops the cached fit (the meshes changed).
    pub fn forget(&mut self) {
        self.last = None;
    }

    /// The fit of the last frame, if it tessellated.
    pub fn last(&self) -> Option<BudgetFit> {
        self.last.as_ref().map(|l| l.fit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_counts_match_uniform_tessellation() {
        // Level 1: the patch itself; level 2: six around the centre; even levels 1.5 n².
        assert_eq!(patch_triangles([1; 3], 1), 1);
        assert_eq!(patch_triangles([2; 3], 2), 6);
        assert_eq!(patch_triangles([3; 3], 3), 13);
        assert_eq!(patch_triangles([4; 3], 4), 24);
        assert_eq!(patch_triangles([64; 3], 64), 6144);
        // Coarser outer edges remove triangles from the outer ring only.
        assert_eq!(patch_triangles([1, 1, 4], 4), 24 - 6);
    }

    fn grid(n: usize) -> Patches {
        let mut p = Patches::default();
        for j in 0..=n {
            for i in 0..=n {
                p.positions
                    .push(Vec3::new(i as f32 / n as f32, 0.0, j as f32 / n as f32));
            }
        }
        for j in 0..n {
            for i in 0..n {
                let a = (j * (n + 1) + i) as u32;
                let (b, c, d) = (a + 1, a + n as u32 + 1, a + n as u32 + 2);
                p.indices.extend([a, c, b, b, c, d]);
            }
        }
        p
    }

    #[test]
    fn a_dense_grid_at_factor_64_is_scaled_into_the_budget() {
        let patches = grid(64);
        let params = MaterialParams {
            tess_mode: TessMode::Distance,
            tess_factor: 64.0,
            tess_dist_min: 10.0,
            tess_dist_max: 20.0,
            ..MaterialParams::default()
        };
        let draws = [TessDraw {
            patches: &patches,
            model: Mat4::IDENTITY,
            params: &params,
        }];
        let view = TessView {
            eye: Vec3::new(0.5, 1.0, 0.5),
            proj_y: 1.0,
            viewport_height: 150.0,
            max_level: 64.0,
        };
        let fit = fit(&draws, &view, 1_000_000);
        assert_eq!(fit.requested, 8192 * 6144);
        assert!(fit.over_budget());
        assert!(fit.triangles <= 1_000_000, "{fit:?}");
        assert!(
            fit.triangles > 500_000,
            "scaled far more than needed: {fit:?}"
        );
        // Beyond MAX_COUNTED_PATCHES the bound is scaled: still within the budget.
        let dense = grid(1024);
        let draws_dense = [TessDraw {
            patches: &dense,
            ..draws[0]
        }];
        let fit_dense = super::fit(&draws_dense, &view, 20_000_000);
        assert!(
            fit_dense.over_budget() && fit_dense.triangles <= 20_000_000,
            "{fit_dense:?}"
        );
        assert!(fit_dense.triangles > 10_000_000, "{fit_dense:?}");
        // Within budget: untouched.
        let fit = super::fit(&draws, &view, 100_000_000);
        assert_eq!((fit.scale, fit.triangles), (1.0, 8192 * 6144));
    }

    #[test]
    fn screen_mode_follows_the_edge_length_on_screen() {
        let params = MaterialParams::default();
        let view = TessView {
            eye: Vec3::new(0.0, 0.0, 2.0),
            proj_y: 1.0,
            viewport_height: 100.0,
            max_level: 64.0,
        };
        // An edge of 0.8 units at distance 2 spans 0.8 / 2 * 50 = 20 px: 20 / 4 = 5.
        let f = edge_factor(
            Vec3::new(-0.4, 0.0, 0.0),
            Vec3::new(0.4, 0.0, 0.0),
            &params,
            &view,
        );
        assert!((f - 5.0).abs() < 1e-5, "{f}");
        // Both orders of the end points agree (neighbouring patches see the edge reversed).
        let g = edge_factor(
            Vec3::new(0.4, 0.0, 0.0),
            Vec3::new(-0.4, 0.0, 0.0),
            &params,
            &view,
        );
        assert_eq!(f, g);
        // The eye on the edge: capped, finite.
        let on = edge_factor(
            Vec3::new(-0.1, 0.0, 2.0),
            Vec3::new(0.1, 0.0, 2.0),
            &params,
            &view,
        );
        assert_eq!(on, params.tess_factor);
    }
}
