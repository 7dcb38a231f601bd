//! A stress corpus for the gray-matter pipeline (docs/math.md §12): seeded perturbations of a
//! real pial/white pair that create the defects real hemispheres bring, so that the repair
//! and the tetrahedralization are tested on more than the surfaces we ship.
//!
//! Every perturbation moves cortex vertices only (the medial wall, where pial = white, stays)
//! and works in patches: a patch is the set of cortex vertices within `radius` (Euclidean, on
//! the white surface) of a centre vertex drawn uniformly from the cortex, and a vertex at
//! distance `r` from the centre gets the weight `w = exp(−r² / (2 (radius/2)²))`.
//!
//! * [`Perturbation::Jitter`]: independent Gaussian jitter along the vertex normals,
//!   `x ← x + w a z n`, `z ~ N(0, 1)`, amplitude `a ~ U(lo, hi)` per patch, on the pial or the
//!   white surface or both: hundreds of self-intersections and pial/white crossings.
//! * [`Perturbation::Fold`]: a smooth bump pushing the pial surface out by `w h`: in a sulcus
//!   the two banks are pushed through each other.
//! * [`Perturbation::Sheets`]: pial pulled onto the white surface, `pial ← white + g (pial −
//!   white)/‖pial − white‖` where `w > 1/2`: sheets `g` apart (nearly coincident).
//! * [`Perturbation::Spikes`]: single pial vertices `u` moved past a neighbour `v` along
//!   their edge, `u ← v + s (v − u)`: `u`'s fan folds over `v`'s, a small knot of
//!   intersecting faces around one edge (what a bad vertex of a reconstruction looks
//!   like). Not patches: `count` vertices drawn from the cortex whose two rings are cortex
//!   and meet no other spike's.

use crate::pair::{vertex_normals, SurfacePair};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spdeshape_mesh::{vec3, Point};

/// Which surfaces a jitter moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Surfaces {
    /// The pial surface.
    Pial,
    /// The white surface.
    White,
    /// Both, independently.
    Both,
}

/// One kind of perturbation (see the module's documentation).
#[derive(Clone, Debug, serde::Serialize)]
pub enum Perturbation {
    /// Gaussian jitter along the normals.
    Jitter {
        /// Patches.
        patches: usize,
        /// Patch radius (surface units).
        radius: f64,
        /// Amplitude range `(lo, hi)`: each patch draws its own.
        amplitude: (f64, f64),
        /// Which surfaces move.
        surfaces: Surfaces,
    },
    /// Pial bumps pushed outwards.
    Fold {
        /// Patches.
        patches: usize,
        /// Patch radius.
        radius: f64,
        /// Height of the bump at its centre.
        height: f64,
    },
    /// Pial pulled to `gap` above the white surface.
    Sheets {
        /// Patches.
        patches: usize,
        /// Patch radius.
        radius: f64,
        /// The distance left between the sheets.
        gap: f64,
    },
    /// Pial vertices moved past a neighbour.
    Spikes {
        /// Spikes (fewer when the cortex has no more room for disjoint ones).
        count: usize,
        /// How far past the neighbour, as a fraction `s` of their edge.
        past: f64,
    },
}

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    // Box-Muller (one of the pair).
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    let v: f64 = rng.random_range(0.0..1.0);
    (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
}

/// The patches of `patches` centres drawn from the cortex: `(vertex, weight)` lists.
fn patches(
    pair: &SurfacePair,
    cortex: &[bool],
    count: usize,
    radius: f64,
    rng: &mut ChaCha8Rng,
) -> Vec<Vec<(usize, f64)>> {
    let ids: Vec<usize> = (0..pair.n_vertices()).filter(|&v| cortex[v]).collect();
    if ids.is_empty() || !(radius > 0.0) {
        return Vec::new();
    }
    let s2 = 2.0 * (0.5 * radius).powi(2);
    (0..count)
        .map(|_| {
            let c = pair.white[ids[rng.random_range(0..ids.len())]];
            ids.iter()
                .filter_map(|&v| {
                    let d2 = vec3::dist(&pair.white[v], &c).powi(2);
                    (d2 <= radius * radius).then(|| (v, (-d2 / s2).exp()))
                })
                .collect()
        })
        .collect()
}

/// The pair perturbed by `what` with the seed `seed` (the same seed, the same surfaces);
/// `cortex` (`#V`) says which vertices may move.
pub fn perturb(pair: &SurfacePair, cortex: &[bool], what: &Perturbation, seed: u64) -> SurfacePair {
    let mut out = pair.clone();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    match *what {
        Perturbation::Jitter {
            patches: count,
            radius,
            amplitude: (lo, hi),
            surfaces,
        } => {
            let np = vertex_normals(&pair.pial, &pair.faces);
            let nw = vertex_normals(&pair.white, &pair.faces);
            for patch in patches(pair, cortex, count, radius, &mut rng) {
                let a = lo + (hi - lo) * rng.random::<f64>();
                for (v, w) in patch {
                    if surfaces != Surfaces::White {
                        let z = normal(&mut rng);
                        add(&mut out.pial[v], &np[v], w * a * z);
                    }
                    if surfaces != Surfaces::Pial {
                        let z = normal(&mut rng);
                        add(&mut out.white[v], &nw[v], w * a * z);
                    }
                }
            }
        }
        Perturbation::Fold {
            patches: count,
            radius,
            height,
        } => {
            let np = vertex_normals(&pair.pial, &pair.faces);
            for patch in patches(pair, cortex, count, radius, &mut rng) {
                for (v, w) in patch {
                    add(&mut out.pial[v], &np[v], w * height);
                }
            }
        }
        Perturbation::Sheets {
            patches: count,
            radius,
            gap,
        } => {
            for patch in patches(pair, cortex, count, radius, &mut rng) {
                for (v, w) in patch {
                    if w > 0.5 {
                        let d = vec3::sub(&out.pial[v], &out.white[v]);
                        let l = vec3::norm(&d);
                        if l > gap {
                            for k in 0..3 {
                                out.pial[v][k] = out.white[v][k] + gap * d[k] / l;
                            }
                        }
                    }
                }
            }
        }
        Perturbation::Spikes { count, past } => {
            let adj = crate::repair::adjacency(pair.n_vertices(), &pair.faces);
            let mut used = vec![false; pair.n_vertices()];
            let ids: Vec<usize> = (0..pair.n_vertices()).filter(|&v| cortex[v]).collect();
            let mut made = 0;
            // Bounded draws: a cortex too small for `count` disjoint spikes gets fewer.
            for _ in 0..20 * count {
                if made == count || ids.is_empty() {
                    break;
                }
                let u = ids[rng.random_range(0..ids.len())];
                let two_rings: Vec<usize> = adj[u]
                    .iter()
                    .flat_map(|&w| {
                        adj[w as usize]
                            .iter()
                            .map(|&x| x as usize)
                            .chain([w as usize])
                    })
                    .collect();
                if adj[u].is_empty() || two_rings.iter().any(|&w| used[w] || !cortex[w]) {
                    continue;
                }
                let v = adj[u][rng.random_range(0..adj[u].len())] as usize;
                let (pu, pv) = (pair.pial[u], pair.pial[v]);
                out.pial[u] = [0, 1, 2].map(|c| pv[c] + past * (pv[c] - pu[c]));
                used[u] = true;
                for w in two_rings {
                    used[w] = true;
                }
                made += 1;
            }
        }
    }
    out
}

fn add(x: &mut Point, n: &Point, s: f64) {
    for k in 0..3 {
        x[k] += s * n[k];
    }
}
