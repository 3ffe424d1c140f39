//! Relaxed cone maps, read by the `cone` technique (`glsl/include/cone.glsl`): built on the CPU when
//! a material whose technique reads one is loaded, cached on disk by content hash (`cone_cache`).
//!
//! Relaxed cone step mapping (Policarpo and Oliveira, GPU Gems 3 ch. 18) stores per texel the
//! widest cone, apex at the texel's surface point and opening upward, inside which a view ray from
//! the top of the field may enter the solid but never leave it again: every ray from the top plane
//! point above texel `A` (depth 0) that travels inside A's cone crosses the surface at most once
//! before it reaches the cone's side. The shader steps from cone to cone; a step can end below the
//! surface, and a binary search between the step's ends finds the crossing.
//!
//! Units, on the bilinear field (docs/architecture.md, section 5) in grid coordinates `x = u * W -
//! 0.5`, `y = v * H - 0.5` (texel centres on integers) and depth `d = 1 - h` in layer units: a
//! cone's ratio is its radius over its height, in texels per layer unit, so it does not depend on
//! `height_scale`. Ratios are capped at [`MAX_RATIO`] and stored as `R16Unorm` `ratio / MAX_RATIO`,
//! rounded down (a narrower cone is still a valid one).
//!
//! How a ratio is found, without trying every ray (the brute force is O(N^4)): a ray from the top
//! point `T` above `A` with `rho` texels of horizontal travel per layer of depth leaves the solid at
//! a surface point `E` only where the surface falls away from `A` at least as steeply as the ray
//! does, i.e. where the radial slope of the depth is at least `d(E) / rho(E)` (`rho(E)` its distance
//! from `A`). So an exit needs `rho(E) >= d(E) / S`, `S` a bound on that slope, and the cone must
//! leave it out: `ratio <= rho(E) / (d_A - d(E))`. A quadtree over the cells (each node: its least
//! depth and the box of depth gradients over it) bounds both for a whole node; branch and bound
//! from the top visits only the nodes that could lower the best ratio so far, nearest first. The
//! result is a ratio no exit point of any such ray lies inside: conservative for the relaxed
//! property, exact up to these bounds. The field repeats, so the tile's copies around `A` are
//! searched too (within the cone's reach, `MAX_RATIO * d_A` texels).

use crate::model::texture::{TexelFormat, TextureData};
use crate::surface::maxmip::{level_size, reduce_levels};

/// The widest cone stored, texels per layer unit. Wide cones matter at grazing views (a ray at 85
/// degrees on a 256 map at height scale 0.08 travels 234 texels per layer: a cone of ratio `c`
/// takes it `c / (234 + c)` of the way to the surface per step: with a cap of 16 instead, the bench
/// measured cone's mean error on bricks at 45 and 85 degrees 0.078 and 2.67 texels, against 0.024
/// and 0.128 at 128), and the cap bounds the search's reach, so the build time.
pub const MAX_RATIO: f64 = 128.0;

/// Bumped whenever the ratios a map gets change: part of the cache key.
pub const ALGORITHM_VERSION: u32 = 1;

/// The size from which a build shows a progress bar: 512 x 512 texels, where a CPU's build takes
/// about a second.
const PROGRESS_TEXELS: usize = 1 << 18;

/// A cone map: `ratios[j * width + i]` is texel `(i, j)`'s ratio as `u16` (`ratio / MAX_RATIO`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConeMap {
    pub width: u32,
    pub height: u32,
    pub ratios: Vec<u16>,
}

/// One quadtree node: its least depth, and the box of the depth gradient (per axis, min and max)
/// over every cell in it. Padding nodes are empty: infinite depth, an empty box.
#[derive(Clone, Copy, Debug)]
struct Node {
    depth: f32,
    gx: [f32; 2],
    gy: [f32; 2],
}

const EMPTY: Node = Node {
    depth: f32::INFINITY,
    gx: [f32::INFINITY, f32::NEG_INFINITY],
    gy: [f32::INFINITY, f32::NEG_INFINITY],
};

impl Node {
    fn union(self, o: Node) -> Node {
        Node {
            depth: self.depth.min(o.depth),
            gx: [self.gx[0].min(o.gx[0]), self.gx[1].max(o.gx[1])],
            gy: [self.gy[0].min(o.gy[0]), self.gy[1].max(o.gy[1])],
        }
    }
}

/// The quadtree: level 0 is the cell grid padded to powers of two (cell `(i, j)` between texel
/// centres `i..i+1`, `j..j+1`, wrapping at the far edges, as in `surface::maxmip`).
struct Tree {
    field: [i64; 2],
    padded: [u32; 2],
    levels: Vec<Vec<Node>>,
}

impl Tree {
    fn build(width: usize, height: usize, depth: &[f32]) -> Tree {
        let padded = [
            (width as u32).next_power_of_two(),
            (height as u32).next_power_of_two(),
        ];
        let (pw, ph) = (padded[0] as usize, padded[1] as usize);
        let at = |i: usize, j: usize| depth[(j % height) * width + i % width];
        let mut level0 = vec![EMPTY; pw * ph];
        for j in 0..height {
            for i in 0..width {
                let (d00, d10, d01, d11) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
                // d = d00 + (d10 - d00) s + (d01 - d00) r + (d11 - d10 - d01 + d00) s r: its
                // x-derivative runs from d10 - d00 (r = 0) to d11 - d01 (r = 1), y likewise.
                let (gx0, gx1) = (d10 - d00, d11 - d01);
                let (gy0, gy1) = (d01 - d00, d11 - d10);
                level0[j * pw + i] = Node {
                    depth: d00.min(d10).min(d01).min(d11),
                    gx: [gx0.min(gx1), gx0.max(gx1)],
                    gy: [gy0.min(gy1), gy0.max(gy1)],
                };
            }
        }
        let levels = reduce_levels(padded, level0, EMPTY, Node::union);
        Tree {
            field: [width as i64, height as i64],
            padded,
            levels,
        }
    }

    fn node(&self, k: usize, a: u32, b: u32) -> Node {
        let [w, _] = level_size(self.padded, k as u32);
        self.levels[k][(b * w + a) as usize]
    }
}

/// A node to visit: level, index, and the offset of the tile copy it is in (grid units, relative
/// to the apex).
#[derive(Clone, Copy)]
struct Visit {
    level: usize,
    a: u32,
    b: u32,
    offset: [f64; 2],
}

impl ConeMap {
    /// The cone map of a `width` x `height` map of raw `u16` heights (row-major, row 0 first), on
    /// every core.
    ///
    /// # Panics
    /// If the size is zero or `texels.len() != width * height`.
    pub fn build(width: u32, height: u32, texels: &[u16]) -> ConeMap {
        assert!(width > 0 && height > 0, "empty height map");
        let (w, h) = (width as usize, height as usize);
        assert_eq!(texels.len(), w * h, "texel count");
        let depth: Vec<f32> = texels
            .iter()
            .map(|&t| 1.0 - f32::from(t) / 65535.0)
            .collect();
        let tree = Tree::build(w, h, &depth);
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let rows_per_job = h.div_ceil(threads * 32).max(1);
        let mut ratios = vec![0u16; w * h];
        let jobs: Vec<&mut [u16]> = ratios.chunks_mut(rows_per_job * w).collect();
        let progress = (w * h >= PROGRESS_TEXELS)
            .then(|| crate::progress::bar(jobs.len(), format!("cone map {w}x{h}")));
        let jobs = std::sync::Mutex::new(jobs.into_iter().enumerate().collect::<Vec<_>>());
        std::thread::scope(|scope| {
            for _ in 0..threads {
                scope.spawn(|| loop {
                    let Some((n, rows)) = jobs.lock().expect("no panics").pop() else {
                        break;
                    };
                    let mut hint = MAX_RATIO;
                    for (k, out) in rows.iter_mut().enumerate() {
                        let (i, j) = (k % w, n * rows_per_job + k / w);
                        let apex = [i as i64, j as i64];
                        let apex_depth = f64::from(depth[j * w + i]);
                        // Neighbours' cones are alike: a search that starts from a little more
                        // than the last texel's ratio prunes far more; when nothing is narrower
                        // than that start, the ratio may be wider, so search again in full.
                        let start = (hint * 1.25 + 0.01).min(MAX_RATIO);
                        let mut ratio = cone_ratio(&tree, apex, apex_depth, start);
                        if ratio >= start && start < MAX_RATIO {
                            ratio = cone_ratio(&tree, apex, apex_depth, MAX_RATIO);
                        }
                        hint = ratio;
                        *out = (ratio / MAX_RATIO * 65535.0).floor().clamp(0.0, 65535.0) as u16;
                    }
                    progress.iter().for_each(|p| p.inc(1));
                });
            }
        });
        progress.iter().for_each(|p| p.finish_and_clear());
        ConeMap {
            width,
            height,
            ratios,
        }
    }

    /// The cone map of an `R16Unorm` height texture; `None` for other formats.
    pub fn of_texture(texture: &TextureData) -> Option<ConeMap> {
        let texels = texture.heights_u16()?;
        Some(ConeMap::build(texture.width, texture.height, &texels))
    }

    /// Texel `(i, j)`'s stored ratio, texels per layer unit.
    pub fn ratio(&self, i: u32, j: u32) -> f64 {
        f64::from(self.ratios[(j * self.width + i) as usize]) / 65535.0 * MAX_RATIO
    }

    /// As an `Rg16Unorm` texture (one level) for upload: r the height map's texel (`heights`,
    /// the texels the map was built from), g the ratio, so that the march reads the surface and
    /// the cone under the ray in one bilinear sample.
    pub fn to_texture(&self, heights: &[u16], label: impl Into<String>) -> TextureData {
        assert_eq!(heights.len(), self.ratios.len(), "one height per ratio");
        TextureData {
            width: self.width,
            height: self.height,
            format: TexelFormat::Rg16Unorm,
            data: heights
                .iter()
                .zip(&self.ratios)
                .flat_map(|(h, r)| [h.to_le_bytes(), r.to_le_bytes()])
                .flatten()
                .collect(),
            label: label.into(),
        }
    }
}

/// The relaxed cone ratio of the texel at grid point `apex`, depth `apex_depth`, if narrower than
/// `widest`; else `widest`.
fn cone_ratio(tree: &Tree, apex: [i64; 2], apex_depth: f64, widest: f64) -> f64 {
    let mut best = widest;
    if apex_depth <= 0.0 {
        return best; // the apex is on the top plane: every ray there is already on the surface
    }
    let [w, h] = tree.field;
    // Exits farther than this cannot narrow the cone: start at the level whose nodes are about
    // that size, with the nodes of every tile copy that reach into the square around the apex.
    let reach = (widest * apex_depth).ceil() as i64 + 1;
    let level = (64 - (reach as u64).leading_zeros() as usize).min(tree.levels.len() - 1);
    let span = |size: i64, at: i64, copy: i64| {
        let first = (at - reach - copy * size).max(0) >> level;
        let last = ((at + reach - copy * size).min(size - 1)) >> level;
        first..=last
    };
    let copies = |size: i64, at: i64| (at - reach).div_euclid(size)..=(at + reach).div_euclid(size);
    let mut stack = Vec::with_capacity(64);
    for ky in copies(h, apex[1]) {
        for kx in copies(w, apex[0]) {
            let offset = [(kx * w - apex[0]) as f64, (ky * h - apex[1]) as f64];
            for b in span(h, apex[1], ky) {
                for a in span(w, apex[0], kx) {
                    let v = Visit {
                        level,
                        a: a as u32,
                        b: b as u32,
                        offset,
                    };
                    if let Some(bound) = node_bound(tree, v, apex_depth, best) {
                        stack.push((bound, v));
                    }
                }
            }
        }
    }
    // Lowest bound first (popped last): it lowers `best` soonest, which prunes the rest.
    stack.sort_by(|x, y| y.0.total_cmp(&x.0));
    while let Some((bound, v)) = stack.pop() {
        if bound >= best {
            continue; // `best` fell since it was pushed
        }
        if v.level == 0 {
            best = bound;
            continue;
        }
        let mut children = [(f64::INFINITY, v); 4];
        for (n, child) in children.iter_mut().enumerate() {
            let c = Visit {
                level: v.level - 1,
                a: 2 * v.a + (n as u32 & 1),
                b: 2 * v.b + (n as u32 >> 1),
                offset: v.offset,
            };
            if let Some(bound) = node_bound(tree, c, apex_depth, best) {
                *child = (bound, c);
            }
        }
        children.sort_by(|x, y| y.0.total_cmp(&x.0));
        stack.extend(children.into_iter().filter(|c| c.0 < best));
    }
    best
}

/// The node's footprint relative to the apex, `[x0, x1, y0, y1]`, clipped at the tile's edge;
/// `None` for padding.
fn rect(tree: &Tree, v: Visit) -> Option<[f64; 4]> {
    let [w, h] = tree.field;
    let (x0, y0) = (i64::from(v.a) << v.level, i64::from(v.b) << v.level);
    if x0 >= w || y0 >= h {
        return None;
    }
    let x1 = (i64::from(v.a + 1) << v.level).min(w);
    let y1 = (i64::from(v.b + 1) << v.level).min(h);
    let [ox, oy] = v.offset;
    Some([
        ox + x0 as f64,
        ox + x1 as f64,
        oy + y0 as f64,
        oy + y1 as f64,
    ])
}

/// `sqrt(x^2 + y^2)`: `f64::hypot` guards against overflow these small numbers never reach, at a
/// cost that would be a large share of the build time.
fn length(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

/// The distance from the apex (the origin) to the nearest point of `r`.
fn nearest(r: &[f64; 4]) -> f64 {
    let dx = r[0].max(0.0) + (-r[1]).max(0.0);
    let dy = r[2].max(0.0) + (-r[3]).max(0.0);
    length(dx, dy)
}

/// A lower bound of `rho(E) / (d_A - d(E))` over the exit points `E` a node may hold, or `None`
/// when it holds none that could narrow a cone of ratio `best`.
fn node_bound(tree: &Tree, v: Visit, apex_depth: f64, best: f64) -> Option<f64> {
    let r = rect(tree, v)?;
    let node = tree.node(v.level, v.a, v.b);
    let least = f64::from(node.depth);
    if least >= apex_depth {
        return None; // nothing in it rises above the apex
    }
    let rise = apex_depth - least;
    let near = nearest(&r);
    if near >= best * rise {
        return None;
    }
    let slope = radial_slope(&r, &node);
    if slope <= 0.0 {
        return None; // the surface never falls away from the apex here: no exits
    }
    let far = [r[0].abs().max(r[1].abs()), r[2].abs().max(r[3].abs())];
    let from = near.max(least / slope);
    if from > length(far[0], far[1]) {
        return None;
    }
    Some(from / rise)
}

/// A bound on the depth's slope away from the origin, over the rectangle `r` (the directions from
/// the origin to its points) and the node's gradient box (its corners bound every gradient in it).
fn radial_slope(r: &[f64; 4], node: &Node) -> f64 {
    let corners = [
        [f64::from(node.gx[0]), f64::from(node.gy[0])],
        [f64::from(node.gx[1]), f64::from(node.gy[0])],
        [f64::from(node.gx[0]), f64::from(node.gy[1])],
        [f64::from(node.gx[1]), f64::from(node.gy[1])],
    ];
    let Some([lo, hi]) = direction_arc(r) else {
        return corners
            .iter()
            .map(|g| length(g[0], g[1]))
            .fold(0.0, f64::max);
    };
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    corners
        .iter()
        .map(|&g| {
            if cross(lo, g) >= 0.0 && cross(g, hi) >= 0.0 {
                length(g[0], g[1]) // the gradient points into the arc
            } else {
                dot(g, lo).max(dot(g, hi))
            }
        })
        .fold(0.0, f64::max)
}

/// The directions from the origin to the points of `r`, as the arc from `lo` counter-clockwise to
/// `hi` (unit vectors, at most half a turn); `None` when they are every direction.
fn direction_arc(r: &[f64; 4]) -> Option<[[f64; 2]; 2]> {
    let contains = r[0] <= 0.0 && r[1] >= 0.0 && r[2] <= 0.0 && r[3] >= 0.0;
    if contains {
        // The origin on the boundary: a half-plane or a quadrant; strictly inside: everything.
        let side = |lo: f64, hi: f64| {
            if lo >= 0.0 {
                1
            } else if hi <= 0.0 {
                -1
            } else {
                0
            }
        };
        let (sx, sy) = (side(r[0], r[1]), side(r[2], r[3]));
        let (fx, fy) = (f64::from(sx), f64::from(sy));
        return match (sx, sy) {
            (0, 0) => None,
            (_, 0) => Some([[0.0, -fx], [0.0, fx]]),
            (0, _) => Some([[fy, 0.0], [-fy, 0.0]]),
            // Quadrant (sx, sy): counter-clockwise from one axis to the other.
            _ if sx * sy > 0 => Some([[fx, 0.0], [0.0, fy]]),
            _ => Some([[0.0, fy], [fx, 0.0]]),
        };
    }
    let corners = [[r[0], r[2]], [r[1], r[2]], [r[0], r[3]], [r[1], r[3]]];
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    // The origin is outside the convex rectangle: its corners span less than half a turn, and the
    // arc's ends are the corners that every other corner lies counter-clockwise (clockwise) of.
    let lo = corners
        .iter()
        .find(|&&p| corners.iter().all(|&q| cross(p, q) >= 0.0))?;
    let hi = corners
        .iter()
        .find(|&&p| corners.iter().all(|&q| cross(q, p) >= 0.0))?;
    let unit = |p: &[f64; 2]| {
        let n = length(p[0], p[1]);
        [p[0] / n, p[1] / n]
    };
    Some([unit(lo), unit(hi)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::height_field::HeightField;
    use crate::surface::maxmip::tests::random_texels;

    #[test]
    fn the_texture_carries_the_height_and_the_ratio_of_each_texel() {
        let texels = random_texels(7, 5 * 3);
        let map = ConeMap::build(5, 3, &texels);
        let t = map.to_texture(&texels, "test");
        assert_eq!(
            (t.width, t.height, t.format),
            (5, 3, TexelFormat::Rg16Unorm)
        );
        for (k, pair) in t.data.chunks_exact(4).enumerate() {
            assert_eq!(
                u16::from_le_bytes([pair[0], pair[1]]),
                texels[k],
                "r of texel {k}"
            );
            assert_eq!(
                u16::from_le_bytes([pair[2], pair[3]]),
                map.ratios[k],
                "g of texel {k}"
            );
        }
    }

    /// A smoother field: random texels averaged over a 3x3 window (wrapping), so the cones are
    /// wider and the rays longer than on white noise.
    fn smooth_texels(seed: u64, w: usize, h: usize) -> Vec<u16> {
        let noise = random_texels(seed, w * h);
        (0..w * h)
            .map(|n| {
                let (i, j) = (n % w, n / w);
                let mut sum = 0u32;
                for dj in 0..3 {
                    for di in 0..3 {
                        sum += u32::from(noise[((j + dj) % h) * w + (i + di) % w]);
                    }
                }
                (sum / 9) as u16
            })
            .collect()
    }

    /// Every ray from the top point above a texel that stays inside the texel's cone (sampled
    /// finely up to the cone's side) enters the solid at most once: never below the surface and
    /// then above it again.
    fn assert_relaxed(width: u32, height: u32, texels: &[u16]) {
        let map = ConeMap::build(width, height, texels);
        let (w, h) = (width as usize, height as usize);
        let field = HeightField::new(
            w,
            h,
            texels.iter().map(|&t| f32::from(t) / 65535.0).collect(),
        );
        let depth = |x: f64, y: f64| {
            1.0 - field.sample((x + 0.5) / f64::from(width), (y + 0.5) / f64::from(height))
        };
        let mut narrowest = f64::INFINITY;
        for j in 0..height {
            for i in 0..width {
                let apex = 1.0 - f64::from(texels[j as usize * w + i as usize]) / 65535.0;
                let ratio = map.ratio(i, j);
                narrowest = narrowest.min(ratio);
                for dir in 0..24 {
                    let angle = f64::from(dir) * std::f64::consts::TAU / 24.0 + 0.1;
                    let (ux, uy) = (angle.cos(), angle.sin());
                    for rho in [0.3, 1.0, 3.0, 10.0, 40.0, 150.0] {
                        // The ray meets the cone's side at depth ratio * apex / (rho + ratio).
                        let reach = ratio * apex / (rho + ratio);
                        let steps = 600;
                        let mut inside = false;
                        for s in 0..=steps {
                            let z = reach * f64::from(s) / f64::from(steps);
                            let d = depth(f64::from(i) + ux * rho * z, f64::from(j) + uy * rho * z);
                            if z > d + 1e-9 {
                                inside = true;
                            } else if inside && z < d - 1e-9 {
                                panic!(
                                    "{width}x{height} texel ({i}, {j}), ratio {ratio}: the ray at \
                                     {angle} rad, {rho} texels per layer, leaves the solid at depth {z}"
                                );
                            }
                        }
                    }
                }
            }
        }
        assert!(narrowest > 0.0, "some cone has no width at all");
    }

    #[test]
    fn rays_inside_a_relaxed_cone_enter_the_solid_at_most_once_on_random_fields() {
        assert_relaxed(16, 16, &random_texels(1, 256));
        assert_relaxed(12, 10, &random_texels(2, 120));
        assert_relaxed(24, 24, &smooth_texels(3, 24, 24));
        assert_relaxed(7, 5, &smooth_texels(4, 7, 5));
    }

    #[test]
    fn a_flat_field_has_the_widest_cones_and_a_spike_narrows_its_neighbours() {
        let flat = ConeMap::build(8, 8, &[30000; 64]);
        assert!(flat.ratios.iter().all(|&r| r == 65535));
        let mut texels = vec![0u16; 64];
        texels[3 * 8 + 3] = 65535;
        let spike = ConeMap::build(8, 8, &texels);
        // Rays from above a neighbour can pass through the spike and out of it.
        assert!(spike.ratio(4, 3) < 2.0, "{}", spike.ratio(4, 3));
        assert!(spike.ratio(3, 3) == MAX_RATIO);
        assert!(spike.ratio(0, 0) > spike.ratio(4, 3));
    }

    #[test]
    #[ignore = "a timing, run by hand: cargo test --lib cone::tests::time_1024 -- --ignored --nocapture"]
    fn time_1024() {
        for (name, texels) in [
            ("noise", random_texels(5, 1024 * 1024)),
            ("smooth", smooth_texels(6, 1024, 1024)),
        ] {
            let start = std::time::Instant::now();
            let map = ConeMap::build(1024, 1024, &texels);
            let mean = map.ratios.iter().map(|&r| f64::from(r)).sum::<f64>() / (1024.0 * 1024.0);
            println!(
                "{name}: {:.2} s, mean ratio {:.3}",
                start.elapsed().as_secs_f64(),
                mean / 65535.0 * MAX_RATIO
            );
        }
    }
}
