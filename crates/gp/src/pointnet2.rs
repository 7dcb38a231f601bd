//! PointNet++ (Qi, Yi, Su and Guibas 2017b), single-scale grouping, scaled down to what
//! trains on 2 cores (docs/math.md §14.8).
//!
//! Two set-abstraction levels and a global one. A set-abstraction level of `M` centroids,
//! radius `r` and group size `K` on points `x₁..x_N` with features `f₁..f_N`:
//! 1. **farthest-point sampling** picks the centroids `c₁..c_M`: the first is the point
//!    farthest from the cloud's centre (the origin of the normalized cloud), each next one the
//!    point farthest from those already picked;
//! 2. **ball query**: the group of `c_j` is its `K` nearest points within distance `r`
//!    (`c_j` itself among them), repeated from the nearest when fewer lie within `r`;
//! 3. a **shared perceptron** on each member's local coordinates `x_k − c_j` (and its
//!    features), then the **maximum** over the group.
//!
//! Ties of distance are broken by the points' coordinates, never by their index, so the
//! groups and the output do not depend on the order of the points. The global level applies
//! a perceptron to each second-level centroid's coordinates and features, its last layer
//! linear (a ReLU there left some of the features zero for every cloud), and takes the
//! maximum over all of them.
//!
//! The reference classification network (SSG) has levels of 512 centroids, `r = 0.2`,
//! `K = 32`, perceptron `[64, 64, 128]`; 128, `0.4`, 64, `[128, 128, 256]`; and a global
//! `[256, 512, 1024]`, on clouds of 1024 points scaled into the unit ball. Here, with `P`
//! points per cloud scaled to unit RMS radius (whose farthest point lies near 2) and the
//! widths `h` (hidden) and `F` (features): `P/2` centroids, `r = 0.4`, `K = 16`, perceptron
//! `[h/2, h]`; `P/8` centroids, `r = 0.8`, `K = 16`, `[h, 2h]`; global `[2h, F]`. The radii
//! are twice the reference's, for clouds of a few hundred points rather than 1024. There is
//! no batch normalization (the reference has it after every layer): the model must predict
//! one cloud as it does in a batch.

use candle_core::{DType, Device, Tensor, Var};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::likelihood::normal;
use crate::param::Named;
use crate::setabs::{group_perceptron, pack, GroupPerceptron};
use crate::GpError;

/// Group size of both set-abstraction levels.
pub const GROUP: usize = 16;
/// Ball-query radii of the two levels, in units of the cloud's RMS radius.
pub const RADII: [f64; 2] = [0.4, 0.8];

/// Centroids of the two levels for clouds of `points` points: `P/2` and `P/8` (the
/// reference's 512 and 128 of 1024), at least 1.
pub fn centroids(points: usize) -> [usize; 2] {
    [(points / 2).max(1), (points / 8).max(1)]
}

/// `a` before `b` in the order that breaks ties: lexicographic on the coordinates.
fn coord_less(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.partial_cmp(b) == Some(std::cmp::Ordering::Less)
}

/// Farthest-point sampling of `m` of the points `x` (`m ≤ x.len()`): indices into `x`, in
/// the order picked. The first is the point farthest from the origin; each next one
/// maximizes the distance to the nearest point picked so far; equal distances go to the
/// point with the smaller coordinates. `O(m · N)`.
pub fn farthest_points(x: &[[f64; 3]], m: usize) -> Vec<usize> {
    let d2 = |a: &[f64; 3], b: &[f64; 3]| {
        (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
    };
    let m = m.min(x.len());
    let mut picked = Vec::with_capacity(m);
    if m == 0 {
        return picked;
    }
    let mut nearest: Vec<f64> = x.iter().map(|p| d2(p, &[0.0; 3])).collect();
    for _ in 0..m {
        let mut best = usize::MAX;
        for (i, &d) in nearest.iter().enumerate() {
            if d < 0.0 {
                continue; // picked
            }
            if best == usize::MAX
                || d > nearest[best]
                || (d == nearest[best] && coord_less(&x[i], &x[best]))
            {
                best = i;
            }
        }
        let first = picked.is_empty();
        picked.push(best);
        let c = x[best];
        for (i, p) in x.iter().enumerate() {
            if nearest[i] >= 0.0 {
                // The distance to the origin only chooses the first point.
                let d = d2(p, &c);
                nearest[i] = if first { d } else { nearest[i].min(d) };
            }
        }
        nearest[best] = -1.0;
    }
    picked
}

/// The ball query of centre `c` among the points `x`: the `k` nearest within distance `r`
/// (ties by coordinates), in order of distance, repeated from the nearest to make `k` when
/// fewer lie within `r` (none: `k` times the nearest point). Indices into `x`.
pub fn ball_query(x: &[[f64; 3]], c: &[f64; 3], r: f64, k: usize) -> Vec<usize> {
    let d2 = |a: &[f64; 3]| (a[0] - c[0]).powi(2) + (a[1] - c[1]).powi(2) + (a[2] - c[2]).powi(2);
    let mut near: Vec<(f64, usize)> = x
        .iter()
        .enumerate()
        .map(|(i, p)| (d2(p), i))
        .filter(|&(d, _)| d <= r * r)
        .collect();
    let order = |a: &(f64, usize), b: &(f64, usize)| {
        a.0.total_cmp(&b.0).then_with(|| {
            x[a.1]
                .partial_cmp(&x[b.1])
                .unwrap_or(std::cmp::Ordering::Equal)
        })
    };
    if near.is_empty() {
        let nearest = x
            .iter()
            .enumerate()
            .map(|(i, p)| (d2(p), i))
            .min_by(order)
            .map_or(0, |(_, i)| i);
        return vec![nearest; k];
    }
    if near.len() > k {
        near.select_nth_unstable_by(k - 1, order);
        near.truncate(k);
    }
    near.sort_by(order);
    let mut out: Vec<usize> = near.iter().map(|&(_, i)| i).collect();
    let first = out[0];
    out.resize(k, first);
    out
}

/// The groups of one cloud: each level's centroids (indices into the level's input points)
/// and, per centroid, its `GROUP` members.
#[derive(Clone, Debug, PartialEq)]
pub struct Groups {
    /// Level 1: centroids among the cloud's points, and their members.
    pub centres1: Vec<usize>,
    /// `centres1.len() × GROUP` members, indices into the cloud's points.
    pub members1: Vec<usize>,
    /// Level 2: centroids among level 1's centroids (indices into `centres1`).
    pub centres2: Vec<usize>,
    /// `centres2.len() × GROUP` members, indices into `centres1`.
    pub members2: Vec<usize>,
}

impl Groups {
    /// The groups of a normalized cloud of `x.len()` points.
    pub fn of(x: &[[f64; 3]]) -> Groups {
        let [m1, m2] = centroids(x.len());
        let centres1 = farthest_points(x, m1);
        let members1 = centres1
            .iter()
            .flat_map(|&c| ball_query(x, &x[c], RADII[0], GROUP))
            .collect();
        let y: Vec<[f64; 3]> = centres1.iter().map(|&i| x[i]).collect();
        let centres2 = farthest_points(&y, m2);
        let members2 = centres2
            .iter()
            .flat_map(|&c| ball_query(&y, &y[c], RADII[1], GROUP))
            .collect();
        Groups {
            centres1,
            members1,
            centres2,
            members2,
        }
    }
}

/// A shared perceptron: `relu(x W + b)` layer after layer.
struct Mlp {
    layers: Vec<(Var, Var)>,
}

impl Mlp {
    fn new(widths: &[usize], rng: &mut ChaCha8Rng, device: &Device) -> Result<Self, GpError> {
        let mut layers = Vec::new();
        for w in widths.windows(2) {
            let weight = (normal(&[w[0], w[1]], rng, device)? * (2.0 / w[0] as f64).sqrt())?;
            layers.push((
                Var::from_tensor(&weight)?,
                Var::zeros(w[1], DType::F64, device)?,
            ));
        }
        Ok(Self { layers })
    }

    /// The perceptron on `groups × members` rows and the maximum over each group's members
    /// (`groups × width`), the last layer followed by a ReLU when `relu_last`: one fused
    /// operation ([`crate::setabs`]).
    fn group_max(
        &self,
        x: &Tensor,
        groups: usize,
        members: usize,
        relu_last: bool,
    ) -> Result<Tensor, GpError> {
        let [(w1, b1), (w2, b2)] = &self.layers[..] else {
            return Err(GpError::Parameter(
                "a set-abstraction perceptron has two layers".into(),
            ));
        };
        let d = w1.as_tensor().dims();
        let op = GroupPerceptron {
            groups,
            members,
            widths: [d[0], d[1], w2.as_tensor().dims()[1]],
            relu_last,
            ..Default::default()
        };
        let p = pack(
            w1.as_tensor(),
            b1.as_tensor(),
            w2.as_tensor(),
            b2.as_tensor(),
        )?;
        Ok(group_perceptron(x, &p, op)?)
    }
}

/// The PointNet++ network of the module's documentation.
pub struct PointNet2 {
    sa1: Mlp,
    sa2: Mlp,
    global: Mlp,
}

/// The widths of each perceptron for `hidden` and `features`: `[3, h/2, h]`,
/// `[3 + h, h, 2h]`, `[3 + 2h, 2h, F]`.
pub fn widths(hidden: usize, features: usize) -> [Vec<usize>; 3] {
    let h = hidden;
    [
        vec![3, (h / 2).max(1), h],
        vec![3 + h, h, 2 * h],
        vec![3 + 2 * h, 2 * h, features],
    ]
}

impl PointNet2 {
    /// Widths `hidden` and `features`; He-normal weights from `seed`, zero biases.
    pub fn new(
        hidden: usize,
        features: usize,
        seed: u64,
        device: &Device,
    ) -> Result<Self, GpError> {
        if hidden == 0 || features == 0 {
            return Err(GpError::Parameter(
                "the point network needs positive widths".into(),
            ));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let [a, b, c] = widths(hidden, features);
        Ok(Self {
            sa1: Mlp::new(&a, &mut rng, device)?,
            sa2: Mlp::new(&b, &mut rng, device)?,
            global: Mlp::new(&c, &mut rng, device)?,
        })
    }

    /// The names and shapes of the parameters, in order, for `hidden` and `features`.
    pub fn shapes(hidden: usize, features: usize) -> Vec<(String, Vec<usize>)> {
        let mut out = Vec::new();
        for (name, w) in ["sa1", "sa2", "global"]
            .iter()
            .zip(widths(hidden, features).iter())
        {
            for (l, pair) in w.windows(2).enumerate() {
                out.push((format!("{name}.w{l}"), vec![pair[0], pair[1]]));
                out.push((format!("{name}.b{l}"), vec![pair[1]]));
            }
        }
        out
    }

    /// Features of `B` normalized clouds (`B × P × 3`) with their groups: `B × features`.
    pub fn forward(&self, clouds: &Tensor, groups: &[&Groups]) -> Result<Tensor, GpError> {
        let (b, p, _) = clouds.dims3()?;
        if groups.len() != b {
            return Err(GpError::Parameter(format!(
                "{} groupings for {b} clouds",
                groups.len()
            )));
        }
        let device = clouds.device();
        let [m1, m2] = centroids(p);
        let idx = |v: Vec<u32>| Tensor::from_vec(v.clone(), v.len(), device);
        // Level 1: members and centres as rows of the (B·P) × 3 points.
        let x = clouds.reshape((b * p, 3))?;
        let mut mem1 = Vec::with_capacity(b * m1 * GROUP);
        let mut cen1 = Vec::with_capacity(b * m1);
        let mut cen1_rep = Vec::with_capacity(b * m1 * GROUP);
        for (s, g) in groups.iter().enumerate() {
            mem1.extend(g.members1.iter().map(|&i| (s * p + i) as u32));
            for &c in &g.centres1 {
                cen1.push((s * p + c) as u32);
                cen1_rep.extend(std::iter::repeat_n((s * p + c) as u32, GROUP));
            }
        }
        let local = (x.index_select(&idx(mem1)?, 0)? - x.index_select(&idx(cen1_rep)?, 0)?)?;
        let f1 = self.sa1.group_max(&local, b * m1, GROUP, true)?;
        let y = x.index_select(&idx(cen1)?, 0)?; // (B·M1) × 3
                                                 // Level 2: members and centres as rows of level 1's (B·M1) centroids.
        let mut mem2 = Vec::with_capacity(b * m2 * GROUP);
        let mut cen2 = Vec::with_capacity(b * m2);
        let mut cen2_rep = Vec::with_capacity(b * m2 * GROUP);
        for (s, g) in groups.iter().enumerate() {
            mem2.extend(g.members2.iter().map(|&i| (s * m1 + i) as u32));
            for &c in &g.centres2 {
                cen2.push((s * m1 + c) as u32);
                cen2_rep.extend(std::iter::repeat_n((s * m1 + c) as u32, GROUP));
            }
        }
        let mem2 = idx(mem2)?;
        let local = (y.index_select(&mem2, 0)? - y.index_select(&idx(cen2_rep)?, 0)?)?;
        let input = Tensor::cat(&[&local, &f1.index_select(&mem2, 0)?], 1)?;
        let f2 = self.sa2.group_max(&input, b * m2, GROUP, true)?;
        let z = y.index_select(&idx(cen2)?, 0)?; // (B·M2) × 3
                                                 // Global: every second-level centroid, its coordinates and features.
        self.global
            .group_max(&Tensor::cat(&[&z, &f2], 1)?, b, m2, false)
    }
}

impl Named for PointNet2 {
    fn named(&self, prefix: &str, out: &mut Vec<(String, Var)>) {
        for (name, mlp) in [
            ("sa1", &self.sa1),
            ("sa2", &self.sa2),
            ("global", &self.global),
        ] {
            for (l, (w, b)) in mlp.layers.iter().enumerate() {
                out.push((format!("{prefix}{name}.w{l}"), w.clone()));
                out.push((format!("{prefix}{name}.b{l}"), b.clone()));
            }
        }
    }
}
