//! Exact CPU ground truth for where a view ray meets the height-field surface.
//!
//! This module owns the benchmark's definition of the "true" surface and the reference intersection
//! that every GPU technique (parallax, relief, parallax occlusion mapping, ...) is scored against.
//! It is pure `std` and runs in `f64`.
//!
//! # The surface
//!
//! The height `h(u, v)` in `[0, 1]` is the mip-0 height map read with bilinear filtering and repeat
//! wrap, laid out as a GPU sampler does: texel `(i, j)` (column `i`, row `j`, row 0 at `v` near 0)
//! is centred at `u = (i + 0.5) / W`, `v = (j + 0.5) / H`. The surface lies below the polygon at
//! `depth(u, v) = height_scale * (1 - h(u, v))`. A ray entering the polygon at `uv0` with
//! tangent-space view vector `V` (towards the eye, `V.z > 0` from above) is at depth `d` at
//! `uv(d) = uv0 - d * V.xy / V.z`, and its exact hit is the smallest `d >= 0` with
//! `f(d) = d - depth(uv(d)) >= 0`. Because `depth <= height_scale`, `f(height_scale) >= 0`, so
//! every valid ray hits by `d = height_scale`.
//!
//! # Why the method is exact
//!
//! In grid coordinates `x = u * W - 0.5`, `y = v * H - 0.5` the bilinear field is, inside each unit
//! cell between four texel centres, the patch `h = a + b*s + c*t + e*s*t` (`s`, `t` the cell-local
//! coordinates). Along the ray `s` and `t` are affine in `d`, so on one cell `f(d)` is a quadratic
//! in `d` (the `e*s*t` term gives the square). [`intersect`] walks the cells the ray crosses in
//! order (an Amanatides-Woo DDA from `d = 0` to `d = height_scale`), splits each cell's
//! `d`-interval at the quadratic's vertex so `f` is monotone on each piece, finds the first piece
//! whose end has `f >= 0` and takes its root from the numerically stable quadratic formula. The
//! first root found is therefore the smallest one: no step size, no tolerance, only `f64` rounding.
//!
//! Known limits, all deliberate: a tangential touch (a double root where `f` reaches exactly 0 and
//! turns back) can be lost to rounding; walks longer than [`MAX_CELLS`] cells give up; and the
//! bilinear weights are exact, i.e. this is the intended field, not a particular GPU's version of
//! it (real samplers quantise the sub-texel fraction, typically to 8 bits).

/// Most cells one ray may visit before [`intersect`] gives up and returns `None`.
///
/// A ray crosses about `height_scale * |V.xy| / V.z * W` cells, which is unbounded as `V.z -> 0`.
/// The walk is still tried honestly up to this many cells (grazing rays often hit early), and 4M
/// cells is far beyond any view the benchmark renders (89 degrees on a 4096-wide map at scale 0.1
/// is about 24k cells), while bounding the worst case (about 0.1 s per ray at `opt-level = 1`).
pub const MAX_CELLS: usize = 1 << 22;

pub use crate::surface::height_field::HeightField;

#[cfg(test)]
fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

/// Where a ray meets the surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Depth below the polygon along the ray, in `[0, height_scale]` (texture-coordinate units).
    pub depth: f64,
    /// Texture coordinate of the hit, `uv0 - depth * V.xy / V.z` (not wrapped into `[0, 1)`).
    pub uv: [f64; 2],
}

/// The exact first intersection of a view ray with the surface (see the module docs).
///
/// `height_scale` is in texture-coordinate units; `view_ts` is the tangent-space vector towards the
/// eye. `bounds = Some([umin, vmin, umax, vmax])` discards hits outside that (inclusive) uv
/// rectangle, as edge discard on a plane does. Returns `None` when the ray misses: `V.z <= 0`, any
/// input not finite, a negative `height_scale`, a hit outside `bounds`, a ray so grazing that its
/// walk needs more than [`MAX_CELLS`] cells before it hits (or whose uv step per unit depth
/// overflows `f64`), or a field with values below 0 that the ray passes under.
pub fn intersect(
    hf: &HeightField,
    height_scale: f64,
    uv0: [f64; 2],
    view_ts: [f64; 3],
    bounds: Option<[f64; 4]>,
) -> Option<Hit> {
    let ray = Ray::new(hf, height_scale, uv0, view_ts)?;
    let depth = ray.walk(hf, height_scale)?;
    ray.finish(uv0, depth, bounds)
}

/// Slow brute-force reference for tests: samples `f(d)` through [`HeightField::sample`] at `steps`
/// evenly spaced depths in `(0, height_scale]` and bisects the first sign change to `f64`
/// precision.
///
/// It shares no geometry with [`intersect`] (only the input validation and the bounds test), so the
/// two cross-check each other. It can miss a root only where `f` rises above 0 and falls back
/// within one step, so pick `steps` to give many samples per texel the ray crosses.
pub fn intersect_linear_reference(
    hf: &HeightField,
    height_scale: f64,
    uv0: [f64; 2],
    view_ts: [f64; 3],
    bounds: Option<[f64; 4]>,
    steps: usize,
) -> Option<Hit> {
    let ray = Ray::new(hf, height_scale, uv0, view_ts)?;
    let f = |d: f64| {
        let h = hf.sample(uv0[0] + d * ray.du, uv0[1] + d * ray.dv);
        d - height_scale * (1.0 - h)
    };
    if f(0.0) >= 0.0 {
        return ray.finish(uv0, 0.0, bounds);
    }
    let steps = steps.max(1);
    let mut lo = 0.0;
    for k in 1..=steps {
        let mut hi = height_scale * k as f64 / steps as f64;
        if f(hi) >= 0.0 {
            // f(lo) < 0 <= f(hi): bisect while the midpoint is distinct from both ends.
            loop {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    return ray.finish(uv0, hi, bounds);
                }
                if f(mid) >= 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
        }
        lo = hi;
    }
    None
}

/// A validated ray, in grid coordinates (`x = u * W - 0.5`, `y = v * H - 0.5`) for the walk.
struct Ray {
    /// uv change per unit depth, `-V.xy / V.z`.
    du: f64,
    dv: f64,
    /// Start in grid coordinates, with `uv0` first reduced into `[0, 1)`: the field repeats, and
    /// small coordinates keep the per-cell arithmetic precise.
    x0: f64,
    y0: f64,
    /// Grid cells per unit depth along x and y.
    dx: f64,
    dy: f64,
}

impl Ray {
    fn new(hf: &HeightField, height_scale: f64, uv0: [f64; 2], view_ts: [f64; 3]) -> Option<Self> {
        let [vx, vy, vz] = view_ts;
        let finite = [vx, vy, vz, uv0[0], uv0[1], height_scale]
            .iter()
            .all(|c| c.is_finite());
        if !finite || vz <= 0.0 || height_scale < 0.0 {
            return None;
        }
        let (w, h) = (hf.width as f64, hf.height as f64);
        let (du, dv) = (-vx / vz, -vy / vz);
        let (dx, dy) = (du * w, dv * h);
        if !dx.is_finite() || !dy.is_finite() {
            return None;
        }
        let x0 = (uv0[0] - uv0[0].floor()) * w - 0.5;
        let y0 = (uv0[1] - uv0[1].floor()) * h - 0.5;
        Some(Self {
            du,
            dv,
            x0,
            y0,
            dx,
            dy,
        })
    }

    /// The DDA: visits cells in the order the ray crosses them and returns the first root's depth.
    fn walk(&self, hf: &HeightField, height_scale: f64) -> Option<f64> {
        let (mut ix, mut iy) = (self.x0.floor() as i64, self.y0.floor() as i64);
        let mut d_enter = 0.0;
        for _ in 0..MAX_CELLS {
            // Exit depths are recomputed from the start point, not accumulated, so they do not
            // drift and are monotone in the cell index. The `max` keeps the interval well formed.
            let next_x = crossing(self.x0, self.dx, ix);
            let next_y = crossing(self.y0, self.dy, iy);
            let d_exit = next_x.min(next_y).min(height_scale).max(d_enter);
            if let Some(d) = self.root_in_cell(hf, height_scale, ix, iy, d_enter, d_exit) {
                return Some(d);
            }
            if d_exit >= height_scale {
                // Only reachable if the field has values below 0: f(height_scale) >= 0 otherwise.
                return None;
            }
            // On a tie (through a grid corner) step x now and y next time: the cell in between has
            // zero length and is harmless, since it is only evaluated at that corner.
            if next_x <= next_y {
                ix += if self.dx > 0.0 { 1 } else { -1 };
            } else {
                iy += if self.dy > 0.0 { 1 } else { -1 };
            }
            d_enter = d_exit;
        }
        None
    }

    /// The smallest root of `f` in the closed interval `[d_enter, d_exit]` within cell `(ix, iy)`.
    fn root_in_cell(
        &self,
        hf: &HeightField,
        height_scale: f64,
        ix: i64,
        iy: i64,
        d_enter: f64,
        d_exit: f64,
    ) -> Option<f64> {
        let h00 = hf.texel(ix, iy);
        let h10 = hf.texel(ix + 1, iy);
        let h01 = hf.texel(ix, iy + 1);
        let h11 = hf.texel(ix + 1, iy + 1);
        let (b, c, e) = (h10 - h00, h01 - h00, h11 - h10 - h01 + h00);
        // Parametrise the cell by sigma in [0, 1] from entry to exit: the coefficients stay of
        // order one however fast the ray crosses cells, so grazing rays do not overflow or lose
        // precision.
        let len = d_exit - d_enter;
        let s = (self.x0 - ix as f64) + self.dx * d_enter;
        let t = (self.y0 - iy as f64) + self.dy * d_enter;
        let (ds, dt) = (self.dx * len, self.dy * len);
        // f(d_enter + sigma * len) = qa * sigma^2 + qb * sigma + qc.
        let qc = d_enter - height_scale * (1.0 - (h00 + b * s + (c + e * s) * t));
        if qc >= 0.0 {
            return Some(d_enter);
        }
        let qb = len + height_scale * (b * ds + c * dt + e * (s * dt + t * ds));
        let qa = height_scale * e * ds * dt;
        first_root(qa, qb, qc).map(|sigma| d_enter + sigma * len)
    }

    fn finish(&self, uv0: [f64; 2], depth: f64, bounds: Option<[f64; 4]>) -> Option<Hit> {
        let uv = [uv0[0] + depth * self.du, uv0[1] + depth * self.dv];
        if let Some([umin, vmin, umax, vmax]) = bounds {
            if !((umin..=umax).contains(&uv[0]) && (vmin..=vmax).contains(&uv[1])) {
                return None;
            }
        }
        Some(Hit { depth, uv })
    }
}

/// Depth at which a ray at `p0 + dp * d` leaves the unit interval `[i, i + 1]`.
fn crossing(p0: f64, dp: f64, i: i64) -> f64 {
    if dp > 0.0 {
        ((i + 1) as f64 - p0) / dp
    } else if dp < 0.0 {
        (i as f64 - p0) / dp
    } else {
        f64::INFINITY
    }
}

/// The smallest root in `[0, 1]` of `q(x) = a x^2 + b x + c`, given `c < 0`.
///
/// `[0, 1]` is split at the vertex so `q` is monotone on each piece. A piece starts with `q < 0`,
/// so it holds the first root exactly when `q` at its end is `>= 0`; checking end values directly
/// (rather than trusting the formula's roots to land inside) keeps roots on the closed interval's
/// ends.
fn first_root(a: f64, b: f64, c: f64) -> Option<f64> {
    let q = |x: f64| (a * x + b) * x + c;
    let vertex = -b / (2.0 * a); // +-inf or NaN when a == 0, and then no split
    let pieces: &[f64] = if vertex > 0.0 && vertex < 1.0 {
        &[vertex, 1.0]
    } else {
        &[1.0]
    };
    let mut lo = 0.0;
    for &hi in pieces {
        if q(hi) >= 0.0 {
            return Some(root_in_bracket(a, b, c, lo, hi));
        }
        lo = hi;
    }
    None
}

/// The root of `q` in `[lo, hi]`, where `q` is monotone and `q(lo) < 0 <= q(hi)`.
fn root_in_bracket(a: f64, b: f64, c: f64, lo: f64, hi: f64) -> f64 {
    let root = if a == 0.0 {
        -c / b // b > 0: q rises across the bracket
    } else {
        // Stable form: never subtract two nearly equal terms. A negative discriminant can only be
        // rounding here (a sign change exists), so treat it as a double root.
        let sq = (b * b - 4.0 * a * c).max(0.0).sqrt();
        let qq = -0.5 * (b + sq.copysign(b));
        let (r1, r2) = (qq / a, c / qq);
        // Exactly one root is in the bracket: take the one nearest it, in case rounding nudged it
        // just outside.
        let dist = |r: f64| (lo - r).max(r - hi).max(0.0);
        if dist(r1) <= dist(r2) {
            r1
        } else {
            r2
        }
    };
    root.clamp(lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// xorshift64*: tiny, deterministic, good enough to scatter test rays.
    struct Rng(u64);

    impl Rng {
        fn next_u64(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
        }

        /// Uniform in `[lo, hi)`.
        fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn random_field(rng: &mut Rng, width: usize, height: usize) -> HeightField {
        let data = (0..width * height)
            .map(|_| rng.range(0.0, 1.0) as f32)
            .collect();
        HeightField::new(width, height, data)
    }

    /// Tangent-space view vector `theta_deg` from the normal, azimuth `phi` radians.
    fn view(theta_deg: f64, phi: f64) -> [f64; 3] {
        let theta = theta_deg.to_radians();
        [
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        ]
    }

    /// `f(d)` evaluated through the sampler, independent of the cell walk.
    fn f_at(hf: &HeightField, scale: f64, uv0: [f64; 2], v: [f64; 3], d: f64) -> f64 {
        let h = hf.sample(uv0[0] - d * v[0] / v[2], uv0[1] - d * v[1] / v[2]);
        d - scale * (1.0 - h)
    }

    /// Distance between two uvs in texels (the larger axis).
    fn texel_error(hf: &HeightField, a: [f64; 2], b: [f64; 2]) -> f64 {
        let du = (a[0] - b[0]).abs() * hf.width as f64;
        let dv = (a[1] - b[1]).abs() * hf.height as f64;
        du.max(dv)
    }

    /// Enough reference samples for 64 per texel crossed, and never fewer than 1024.
    fn reference_steps(hf: &HeightField, scale: f64, v: [f64; 3]) -> usize {
        let texels = scale * (v[0].abs() * hf.width as f64 + v[1].abs() * hf.height as f64) / v[2];
        (texels * 64.0) as usize + 1024
    }

    /// Checks `intersect` against the brute-force reference and that no earlier root was skipped;
    /// returns the disagreement as (uv in texels, depth).
    fn check_against_reference(
        hf: &HeightField,
        scale: f64,
        uv0: [f64; 2],
        v: [f64; 3],
    ) -> (f64, f64) {
        let hit = intersect(hf, scale, uv0, v, None).expect("intersect hits");
        // Sampling can step over a narrow spike where f pokes above 0 (grazing rays over a sharp
        // peak). More samples only ever move the reference's hit earlier: refine while it is later.
        let mut steps = reference_steps(hf, scale, v);
        let mut reference =
            intersect_linear_reference(hf, scale, uv0, v, None, steps).expect("ref");
        for _ in 0..3 {
            if reference.depth <= hit.depth + 1e-9 {
                break;
            }
            steps *= 16;
            reference = intersect_linear_reference(hf, scale, uv0, v, None, steps).expect("ref");
        }
        let err = texel_error(hf, hit.uv, reference.uv);
        let depth_err = (hit.depth - reference.depth).abs();
        let ctx = format!("uv0 {uv0:?} view {v:?} scale {scale}: {hit:?} vs {reference:?}");
        assert!(err < 1e-6, "{ctx}: {err} texels");
        assert!(depth_err < 1e-9, "{ctx}");
        assert!(hit.depth >= 0.0 && hit.depth <= scale, "{ctx}");
        if hit.depth > 0.0 {
            assert!(f_at(hf, scale, uv0, v, hit.depth).abs() < 1e-12, "{ctx}");
        }
        for k in 0..512 {
            let d = hit.depth * k as f64 / 512.0;
            assert!(
                f_at(hf, scale, uv0, v, d) < 0.0,
                "{ctx}: f >= 0 at earlier depth {d}"
            );
        }
        (err, depth_err)
    }

    #[test]
    fn sample_follows_the_gpu_convention() {
        let hf = HeightField::from_fn(4, 2, |i, j| (i + 4 * j) as f32 / 8.0);
        assert_eq!(hf.sample(2.5 / 4.0, 0.5 / 2.0), hf.texel(2, 0));
        assert_eq!(hf.sample(0.5 / 4.0, 1.5 / 2.0), hf.texel(0, 1));
        // u = 0 sits halfway between the last and the first column (repeat wrap).
        let edge = hf.sample(0.0, 0.25);
        assert!((edge - 0.5 * (hf.texel(3, 0) + hf.texel(0, 0))).abs() < 1e-15);
        assert_eq!(hf.texel(-1, 2), hf.texel(3, 0));
        assert!((hf.sample(1.3, -0.7) - hf.sample(0.3, 0.3)).abs() < 1e-12);
        assert!(hf.sample(1e300, -1e300).is_finite());
    }

    #[test]
    fn constant_field_hits_at_scale_times_one_minus_c() {
        for c in [0.0f32, 0.3, 0.75] {
            let hf = HeightField::from_fn(16, 8, |_, _| c);
            let scale = 0.1;
            for (theta, phi) in [
                (0.0, 0.0),
                (30.0, 0.4),
                (60.0, 2.0),
                (85.0, -2.5),
                (85.0, 1.0),
            ] {
                let v = view(theta, phi);
                let uv0 = [0.37, 0.81];
                let hit = intersect(&hf, scale, uv0, v, None).expect("hit");
                let d = scale * (1.0 - f64::from(c));
                let uv = [uv0[0] - d * v[0] / v[2], uv0[1] - d * v[1] / v[2]];
                assert!(
                    (hit.depth - d).abs() < 1e-12,
                    "c {c} theta {theta}: {hit:?}"
                );
                assert!(
                    texel_error(&hf, hit.uv, uv) < 1e-6,
                    "c {c} theta {theta}: {hit:?}"
                );
            }
        }
    }

    #[test]
    fn full_height_hits_at_the_entry_point() {
        let hf = HeightField::from_fn(8, 8, |_, _| 1.0);
        let hit = intersect(&hf, 0.2, [0.3, 0.6], view(70.0, 1.0), None).expect("hit");
        assert_eq!(
            hit,
            Hit {
                depth: 0.0,
                uv: [0.3, 0.6]
            }
        );
    }

    #[test]
    fn zero_height_scale_hits_at_uv0() {
        let mut rng = Rng(7);
        let hf = random_field(&mut rng, 16, 16);
        for v in [view(0.0, 0.0), view(45.0, 1.0), view(89.0, 3.0)] {
            let hit = intersect(&hf, 0.0, [0.42, 0.13], v, None).expect("hit");
            assert_eq!(
                hit,
                Hit {
                    depth: 0.0,
                    uv: [0.42, 0.13]
                }
            );
        }
    }

    #[test]
    fn tilted_plane_matches_closed_form() {
        // h = x / 32 on grid x in [0, 32]: exactly linear (and exact in f32) off the wrap seam.
        let w = 33;
        let hf = HeightField::from_fn(w, 8, |i, _| i as f32 / 32.0);
        let scale = 0.1;
        let uv0 = [0.5, 0.5];
        let x0 = uv0[0] * w as f64 - 0.5;
        for theta in [0.0, 20.0, 45.0, 70.0] {
            for phi in [0.0, 1.0, 2.5, std::f64::consts::PI, -1.2] {
                let v = view(theta, phi);
                let dx = -v[0] / v[2] * w as f64;
                // d = scale * (1 - x(d) / 32) with x(d) = x0 + dx * d.
                let d = scale * (1.0 - x0 / 32.0) / (1.0 + scale * dx / 32.0);
                let x = x0 + dx * d;
                assert!((0.0..=32.0).contains(&x), "test ray must stay on the plane");
                let uv = [uv0[0] - d * v[0] / v[2], uv0[1] - d * v[1] / v[2]];
                let hit = intersect(&hf, scale, uv0, v, None).expect("hit");
                assert!(
                    (hit.depth - d).abs() < 1e-12,
                    "theta {theta} phi {phi}: {hit:?} vs {d}"
                );
                assert!(
                    texel_error(&hf, hit.uv, uv) < 1e-6,
                    "theta {theta} phi {phi}"
                );
            }
        }
    }

    #[test]
    fn step_is_hit_on_its_bilinear_ramp() {
        // h = 1 for columns left of u = 0.5, else 0: bilinear blurs it to h = 8 - x for x in 7..8.
        let w = 16;
        let hf = HeightField::from_fn(w, 4, |i, _| if i < w / 2 { 1.0 } else { 0.0 });
        let scale = 0.1;
        for (theta, u0) in [(60.0, 0.6), (45.0, 0.55), (80.0, 0.9)] {
            let v = view(theta, 0.0); // moving towards smaller u
            let uv0 = [u0, 0.3];
            let x0 = u0 * w as f64 - 0.5;
            let dx = -v[0] / v[2] * w as f64;
            // d = scale * (1 - (8 - x(d))) with x(d) = x0 + dx * d.
            let d = scale * (x0 - 7.0) / (1.0 - scale * dx);
            assert!(
                (7.0..=8.0).contains(&(x0 + dx * d)),
                "test ray must hit the ramp"
            );
            let hit = intersect(&hf, scale, uv0, v, None).expect("hit");
            assert!(
                (hit.depth - d).abs() < 1e-12,
                "theta {theta}: {hit:?} vs {d}"
            );
            assert!(texel_error(&hf, hit.uv, [u0 - d * v[0] / v[2], 0.3]) < 1e-6);
            check_against_reference(&hf, scale, uv0, v);
        }
        // From the top of the step the ray is already on the surface.
        let hit = intersect(&hf, scale, [0.3, 0.3], view(60.0, 3.0), None).expect("hit");
        assert_eq!(hit.depth, 0.0);
    }

    #[test]
    fn vertical_ray_hits_below_uv0() {
        let mut rng = Rng(11);
        let hf = random_field(&mut rng, 16, 16);
        for _ in 0..100 {
            let uv0 = [rng.range(-1.0, 2.0), rng.range(-1.0, 2.0)];
            let hit = intersect(&hf, 0.15, uv0, [0.0, 0.0, 1.0], None).expect("hit");
            let d = 0.15 * (1.0 - hf.sample(uv0[0], uv0[1]));
            assert!((hit.depth - d).abs() < 1e-12);
            assert_eq!(hit.uv, uv0);
        }
    }

    #[test]
    fn rays_along_grid_lines_and_through_corners() {
        let mut rng = Rng(13);
        let hf = random_field(&mut rng, 16, 16);
        let centre = |i: f64| (i + 0.5) / 16.0; // texel centres are the grid lines
        let (a, z) = (0.6, 0.8);
        // Exact axis-aligned and diagonal directions (no cos(pi/2) residue): on a square map the
        // diagonals pass exactly through grid corners, where x and y are crossed at the same depth.
        for v in [
            [a, 0.0, z],
            [-a, 0.0, z],
            [0.0, a, z],
            [0.0, -a, z],
            [a, a, z],
            [-a, a, z],
        ] {
            check_against_reference(&hf, 0.1, [centre(5.0), 0.43], v);
            check_against_reference(&hf, 0.1, [0.61, centre(9.0)], v);
            check_against_reference(&hf, 0.1, [centre(3.0), centre(12.0)], v);
        }
        // Along the grid line x = 5 the field is the linear interpolation of column 5 alone.
        let v = [0.0, a, z];
        let hit = intersect(&hf, 0.1, [centre(5.0), 0.43], v, None).expect("hit");
        let y = hit.uv[1] * 16.0 - 0.5;
        let j = y.floor() as i64;
        let h = lerp(hf.texel(5, j), hf.texel(5, j + 1), y - j as f64);
        assert!((hit.depth - 0.1 * (1.0 - h)).abs() < 1e-12, "{hit:?}");
        assert_eq!(hit.uv[0], centre(5.0));
    }

    #[test]
    fn misses() {
        let hf = HeightField::from_fn(8, 8, |_, _| 0.5);
        let uv0 = [0.5, 0.5];
        assert_eq!(intersect(&hf, 0.1, uv0, [0.3, 0.0, -0.5], None), None);
        assert_eq!(intersect(&hf, 0.1, uv0, [1.0, 0.0, 0.0], None), None);
        assert_eq!(intersect(&hf, 0.1, uv0, [f64::NAN, 0.0, 1.0], None), None);
        assert_eq!(
            intersect(&hf, 0.1, uv0, [0.0, 0.0, f64::INFINITY], None),
            None
        );
        assert_eq!(
            intersect(&hf, 0.1, [f64::NAN, 0.5], [0.0, 0.0, 1.0], None),
            None
        );
        assert_eq!(intersect(&hf, -0.1, uv0, [0.0, 0.0, 1.0], None), None);
        assert_eq!(intersect(&hf, 0.1, uv0, [1.0, 0.0, 1e-320], None), None);
        // Hit at u = 0.5 - 0.05 * tan(60 deg) = 0.4134: inside [0.4, 1] but outside [0.42, 1].
        let v = view(60.0, 0.0);
        let inside = intersect(&hf, 0.1, uv0, v, Some([0.4, 0.0, 1.0, 1.0])).expect("inside");
        assert!((inside.uv[0] - (0.5 - 0.05 * 3f64.sqrt())).abs() < 1e-12);
        assert_eq!(
            intersect(&hf, 0.1, uv0, v, Some([0.42, 0.0, 1.0, 1.0])),
            None
        );
        assert_eq!(
            intersect(&hf, 0.1, uv0, v, Some([0.0, 0.6, 1.0, 1.0])),
            None
        );
    }

    #[test]
    fn grazing_rays_match_reference() {
        let mut rng = Rng(17);
        let hf = random_field(&mut rng, 64, 64);
        for theta in [85.0, 89.0] {
            for _ in 0..40 {
                let uv0 = [rng.range(0.0, 1.0), rng.range(0.0, 1.0)];
                let v = view(theta, rng.range(0.0, std::f64::consts::TAU));
                check_against_reference(&hf, 0.05, uv0, v);
            }
        }
    }

    #[test]
    fn random_fields_match_reference() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for (w, h) in [(16, 16), (64, 32)] {
            let hf = random_field(&mut rng, w, h);
            let (mut worst_uv, mut worst_depth) = (0.0f64, 0.0f64);
            for _ in 0..1500 {
                let uv0 = [rng.range(-1.0, 2.0), rng.range(-1.0, 2.0)];
                let v = view(rng.range(0.0, 80.0), rng.range(0.0, std::f64::consts::TAU));
                let (uv, depth) = check_against_reference(&hf, rng.range(0.005, 0.25), uv0, v);
                (worst_uv, worst_depth) = (worst_uv.max(uv), worst_depth.max(depth));
            }
            // Visible with --nocapture: the observed accuracy, far inside the asserted 1e-6 texel.
            eprintln!("{w}x{h}: worst disagreement {worst_uv:e} texels, depth {worst_depth:e}");
        }
    }

    #[test]
    fn uv0_outside_unit_square_is_the_same_surface() {
        let mut rng = Rng(19);
        let hf = random_field(&mut rng, 16, 16);
        let v = view(70.0, 0.7);
        let a = intersect(&hf, 0.1, [0.3, 0.8], v, None).expect("hit");
        let b = intersect(&hf, 0.1, [3.3, -1.2], v, None).expect("hit");
        assert!((a.depth - b.depth).abs() < 1e-12);
        assert!(texel_error(&hf, [a.uv[0] + 3.0, a.uv[1] - 2.0], b.uv) < 1e-6);
    }

    #[test]
    fn near_horizontal_rays_walk_until_the_cap() {
        // V.z = 1e-9 crosses ~1.6e9 cells by d = scale, beyond MAX_CELLS: no hit on a flat floor...
        let flat = HeightField::from_fn(16, 4, |_, _| 0.0);
        assert_eq!(
            intersect(&flat, 0.1, [0.5, 0.5], [1.0, 0.0, 1e-9], None),
            None
        );
        // ...but a wall a few cells away is still found: a ramp from h = 1 at x = 3 to 0 at x = 4.
        let wall = HeightField::from_fn(16, 4, |i, _| if i == 3 { 1.0 } else { 0.0 });
        let v = [1.0, 0.0, 1e-9];
        let hit = intersect(&wall, 0.1, [0.5, 0.5], v, None).expect("hit");
        let x = hit.uv[0] * 16.0 - 0.5;
        assert!((3.0..4.0).contains(&x), "{hit:?}");
        assert!(f_at(&wall, 0.1, [0.5, 0.5], v, hit.depth).abs() < 1e-12);
    }

    /// Broader sweep (`cargo test -- --ignored`, ~15 s): odd sizes down to 1x1, uv0 far outside
    /// the unit square, scales up to 0.5, a fifth of the rays between 80 and 89.9 degrees.
    #[test]
    #[ignore]
    fn random_fields_match_reference_stress() {
        let sizes = [(16, 16), (64, 32), (7, 3), (1, 1), (2, 5), (128, 128)];
        let (mut worst_uv, mut worst_depth) = (0.0f64, 0.0f64);
        for seed in 1..40u64 {
            let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
            let (w, h) = sizes[seed as usize % sizes.len()];
            let hf = random_field(&mut rng, w, h);
            for _ in 0..3000 {
                let uv0 = [rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)];
                let grazing = rng.range(0.0, 1.0) < 0.2;
                let theta = if grazing {
                    rng.range(80.0, 89.9)
                } else {
                    rng.range(0.0, 80.0)
                };
                let v = view(theta, rng.range(0.0, std::f64::consts::TAU));
                let (uv, depth) = check_against_reference(&hf, rng.range(0.0, 0.5), uv0, v);
                (worst_uv, worst_depth) = (worst_uv.max(uv), worst_depth.max(depth));
            }
        }
        eprintln!("stress: worst disagreement {worst_uv:e} texels, depth {worst_depth:e}");
    }
}
