//! Freedman–Lane permutation inference (Winkler, Ridgway, Webster, Smith and Nichols 2014,
//! NeuroImage 92:381, Table 2: the method PALM uses; docs/math.md §15.2).
//!
//! With `X = [Z, g]`: the reduced model's fit `Ŷ = H_Z Y` and residuals `R = Y − Ŷ`; for each
//! permutation `π`, `Y* = P_π R + Ŷ` is fitted against the full `X` and its t map computed.
//! Only `Qᵀ Y*` and `‖y*_v‖²` are needed (`glm` module docs): with `Q`'s first `q` columns
//! spanning `Z`, `Qᵀ Y* = Q_πᵀ R + Qᵀ Ŷ` (`Q_π` the rows of `Q` permuted back) and
//! `‖y*‖² = ‖r‖² + ‖ŷ‖² + 2 (Q_πᵀ R)_Zᵀ (Q_Zᵀ Y)`, one `p by n` times `n by V` product per
//! permutation. For each permutation the maxima over vertices of `|t|`, `|TFCE|` and the
//! cluster mass at the cluster-forming threshold are kept; a vertex's (or cluster's) FWE p
//! is the fraction of permutations, the identity included, whose maximum reaches its value.
use faer::{Mat, MatRef};
use rayon::prelude::*;

use crate::glm::{t_for_two_sided_p, Design, GlmMaps};
use crate::graph::Graph;
use crate::perm::Permutations;
use crate::tfce::{clusters, max_cluster_mass, tfce, Extent, TfceParams};
use crate::StatsError;

/// Settings of [`permutation_inference`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct InferenceSettings {
    /// Permutations asked for, the identity included (5000).
    pub permutations: usize,
    /// Seed (0).
    pub seed: u64,
    /// Cluster-forming threshold as a two-sided parametric p (0.001).
    pub cluster_p: f64,
    /// TFCE height power (2).
    pub tfce_h: f64,
    /// TFCE extent power (1).
    pub tfce_e: f64,
    /// TFCE steps: `dh` is the observed `max |t|` divided by this (100, FSL's and PALM's).
    pub tfce_steps: usize,
    /// TFCE extent measure (area).
    pub tfce_extent: Extent,
}

impl Default for InferenceSettings {
    fn default() -> Self {
        InferenceSettings {
            permutations: 5000,
            seed: 0,
            cluster_p: 0.001,
            tfce_h: 2.0,
            tfce_e: 1.0,
            tfce_steps: 100,
            tfce_extent: Extent::Area,
        }
    }
}

/// A cluster of the observed t map at the cluster-forming threshold.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Cluster {
    /// +1 (first group higher) or −1.
    pub sign: i8,
    /// The vertex of largest `|t|`.
    pub peak: u32,
    /// t there.
    pub peak_t: f64,
    /// Vertices.
    pub size: usize,
    /// Area (mm² on a surface in mm).
    pub area: f64,
    /// `Σ |t|` over its vertices.
    pub mass: f64,
    /// FWE p of its mass.
    pub p_fwe: f64,
    /// Its vertices.
    #[serde(skip)]
    pub vertices: Vec<u32>,
}

/// What [`permutation_inference`] found.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Inference {
    /// t, parametric p, Cohen's d (NaN off the live vertices).
    #[serde(skip)]
    pub maps: GlmMaps,
    /// FWE p of `|t|` (max statistic).
    #[serde(skip)]
    pub p_fwe: Vec<f64>,
    /// Signed TFCE of t.
    #[serde(skip)]
    pub tfce: Vec<f64>,
    /// FWE p of `|TFCE|`.
    #[serde(skip)]
    pub tfce_p_fwe: Vec<f64>,
    /// Clusters of the observed map, positive first.
    pub clusters: Vec<Cluster>,
    /// The cluster-forming t.
    pub cluster_t: f64,
    /// TFCE's integration step.
    pub tfce_dh: f64,
    /// Permutations run (the identity included) and whether that was all distinct ones.
    pub permutations: usize,
    /// Whether every distinct permutation was run.
    pub exhaustive: bool,
    /// Distinct permutations of the design (saturating).
    pub distinct: String,
    /// Per permutation: max |t|, max |TFCE|, max cluster mass.
    pub maxima: Vec<[f64; 3]>,
}

/// The GLM of `design` on `y` (`n by V`) at the `graph`'s live vertices, with Freedman–Lane
/// permutations (module docs) within `blocks` (a block label per subject) and TFCE and
/// cluster mass on `graph`.
///
/// # Errors
/// Data of another shape, NaN at a live vertex, bad settings.
pub fn permutation_inference(
    design: &Design,
    y: MatRef<'_, f64>,
    graph: &Graph,
    blocks: Option<&[usize]>,
    s: &InferenceSettings,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Inference, StatsError> {
    let (n, nv) = (design.n(), graph.n());
    if y.nrows() != n || y.ncols() != nv {
        return Err(StatsError::Design(format!(
            "the data are {} by {} but the design has {n} subjects and the surface {nv} vertices",
            y.nrows(),
            y.ncols()
        )));
    }
    if !(s.cluster_p > 0.0 && s.cluster_p < 1.0) || s.tfce_steps == 0 {
        return Err(StatsError::Setting(format!(
            "the cluster-forming p must lie in (0, 1) and TFCE needs at least one step (got {}, {})",
            s.cluster_p, s.tfce_steps
        )));
    }
    let live: Vec<usize> = (0..nv).filter(|&v| graph.live[v]).collect();
    if let Some(&v) = live
        .iter()
        .find(|&&v| (0..n).any(|i| !y[(i, v)].is_finite()))
    {
        return Err(StatsError::Design(format!(
            "vertex {v} is in the analysis but has a value that is not finite; leave it out of the mask"
        )));
    }
    // The live columns only.
    let yl = Mat::<f64>::from_fn(n, live.len(), |i, j| y[(i, live[j])]);
    let scatter = |vals: &[f64]| -> Vec<f64> {
        let mut out = vec![f64::NAN; nv];
        for (j, &v) in live.iter().enumerate() {
            out[v] = vals[j];
        }
        out
    };
    let obs = design.fit(yl.as_ref())?;
    let maps = GlmMaps {
        t: scatter(&obs.t),
        p: scatter(&obs.p),
        d: scatter(&obs.d),
        df: obs.df,
    };
    let cluster_t = t_for_two_sided_p(s.cluster_p, design.df() as f64);
    let max_abs = obs.t.iter().fold(0.0f64, |m, t| m.max(t.abs()));
    let tp = TfceParams {
        h: s.tfce_h,
        e: s.tfce_e,
        dh: if max_abs > 0.0 {
            max_abs / s.tfce_steps as f64
        } else {
            1.0
        },
        extent: s.tfce_extent,
    };
    let fl = FreedmanLane::new(design, yl.as_ref());
    let p = design.p();
    // Design-row classes (identical rows are interchangeable).
    let mut rows: Vec<(Vec<u64>, usize)> = (0..n)
        .map(|i| ((0..p).map(|j| design.x[(i, j)].to_bits()).collect(), i))
        .collect();
    rows.sort();
    let mut class = vec![0usize; n];
    let mut c = 0;
    for k in 0..n {
        if k > 0 && rows[k].0 != rows[k - 1].0 {
            c += 1;
        }
        class[rows[k].1] = c;
    }
    let perms = Permutations::new(&class, blocks, s.permutations, s.seed)?;
    let full_graph = graph_on(graph, &live);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let maxima: Vec<[f64; 3]> = perms
        .list
        .par_iter()
        .map_init(
            || (vec![0.0; live.len()], Vec::new()),
            |(t, seen), pi| {
                fl.t(pi, t);
                let mt = t.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                let tf = tfce(t, &full_graph, &tp);
                let mtf = tf.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                let mc = max_cluster_mass(t, &full_graph, cluster_t, seen);
                let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                progress(k + 1);
                [mt, mtf, mc]
            },
        )
        .collect();
    let tf_obs = tfce(&obs.t, &full_graph, &tp);
    // The first permutation is the identity: its maxima are the observed ones, taken from
    // the observed maps themselves so that every observed value counts itself (the p of a
    // value is never below 1 / permutations, whatever the rounding of the shortcut).
    let mut maxima = maxima;
    let mut seen = Vec::new();
    maxima[0] = [
        obs.t.iter().fold(0.0f64, |m, x| m.max(x.abs())),
        tf_obs.iter().fold(0.0f64, |m, x| m.max(x.abs())),
        max_cluster_mass(&obs.t, &full_graph, cluster_t, &mut seen),
    ];
    let count = maxima.len() as f64;
    let fwe = |vals: &[f64], which: usize| -> Vec<f64> {
        let mut m: Vec<f64> = maxima.iter().map(|x| x[which]).collect();
        m.sort_unstable_by(f64::total_cmp);
        vals.iter()
            .map(|&x| {
                if x.is_nan() {
                    return f64::NAN;
                }
                // Maxima >= |x| (to a relative 1e-9: a cluster's mass summed in another
                // order is the same mass).
                let below = m.partition_point(|&y| y < x.abs() * (1.0 - 1e-9));
                (m.len() - below) as f64 / count
            })
            .collect()
    };
    let p_fwe = scatter(&fwe(&obs.t, 0));
    let tfce_p = scatter(&fwe(&tf_obs, 1));
    let raw = clusters(&obs.t, &full_graph, cluster_t);
    let masses: Vec<f64> = raw.iter().map(|c| c.mass).collect();
    let cp = fwe(&masses, 2);
    let clusters = raw
        .into_iter()
        .zip(cp)
        .map(|(c, p_fwe)| Cluster {
            sign: c.sign,
            peak: live[c.peak as usize] as u32,
            peak_t: obs.t[c.peak as usize],
            size: c.vertices.len(),
            area: c.area,
            mass: c.mass,
            p_fwe,
            vertices: c
                .vertices
                .iter()
                .map(|&v| live[v as usize] as u32)
                .collect(),
        })
        .collect();
    Ok(Inference {
        maps,
        p_fwe,
        tfce: scatter(&tf_obs),
        tfce_p_fwe: tfce_p,
        clusters,
        cluster_t,
        tfce_dh: tp.dh,
        permutations: perms.list.len(),
        exhaustive: perms.exhaustive,
        distinct: if perms.distinct == u128::MAX {
            "more than 3.4e38".into()
        } else {
            perms.distinct.to_string()
        },
        maxima,
    })
}

/// The Freedman–Lane pieces of a design and data (module docs).
struct FreedmanLane<'d> {
    design: &'d Design,
    /// Residuals of the reduced model, `n by V`.
    r: Mat<f64>,
    /// `Qᵀ Ŷ`, `p by V` (its last row is 0: `Ŷ` lies in the span of `Z`).
    qtyhat: Mat<f64>,
    /// `‖r_v‖² + ‖ŷ_v‖²`.
    ss: Vec<f64>,
}

impl<'d> FreedmanLane<'d> {
    fn new(design: &'d Design, y: MatRef<'_, f64>) -> Self {
        let q = design.q();
        let qz = design.p() - 1;
        let qty = q.transpose() * y;
        // Ŷ = Q_Z Q_Zᵀ Y; R = Y − Ŷ.
        let mut qtyhat = qty.clone();
        for v in 0..qtyhat.ncols() {
            qtyhat[(qz, v)] = 0.0;
        }
        let yhat = q.subcols(0, qz) * qty.as_ref().subrows(0, qz);
        let r = y - &yhat;
        let ss = (0..y.ncols())
            .map(|v| {
                (0..y.nrows())
                    .map(|i| r[(i, v)] * r[(i, v)] + yhat[(i, v)] * yhat[(i, v)])
                    .sum()
            })
            .collect();
        FreedmanLane {
            design,
            r,
            qtyhat,
            ss,
        }
    }

    /// The t map of `y*_i = r_{π(i)} + ŷ_i` into `t`.
    fn t(&self, pi: &[u32], t: &mut [f64]) {
        let q = self.design.q();
        let (n, p) = (q.nrows(), q.ncols());
        // Q_π: row π(i) of it is row i of Q, so Q_πᵀ R = Σ_i Q[i] ⊗ R[π(i)] = Qᵀ P R.
        let mut qp = Mat::<f64>::zeros(n, p);
        for i in 0..n {
            for k in 0..p {
                qp[(pi[i] as usize, k)] = q[(i, k)];
            }
        }
        let qpr = qp.transpose() * self.r.as_ref();
        let qtys = &qpr + &self.qtyhat;
        // ‖y*‖² = ‖r‖² + ‖ŷ‖² + 2 (P r)ᵀ ŷ, and (P r)ᵀ ŷ = (Q_Zᵀ P r)ᵀ (Q_Zᵀ y).
        let yy: Vec<f64> = (0..t.len())
            .map(|v| {
                let cross: f64 = (0..p - 1).map(|k| qpr[(k, v)] * self.qtyhat[(k, v)]).sum();
                self.ss[v] + 2.0 * cross
            })
            .collect();
        self.design.t_from(qtys.as_ref(), &yy, t);
    }
}

/// `graph` renumbered onto its `live` vertices (in order).
fn graph_on(graph: &Graph, live: &[usize]) -> Graph {
    let mut index = vec![u32::MAX; graph.n()];
    for (j, &v) in live.iter().enumerate() {
        index[v] = j as u32;
    }
    let mut offsets = vec![0];
    let mut neighbours = Vec::new();
    for &v in live {
        neighbours.extend(
            graph
                .of(v)
                .iter()
                .map(|&u| index[u as usize])
                .filter(|&u| u != u32::MAX),
        );
        offsets.push(neighbours.len());
    }
    Graph {
        offsets,
        neighbours,
        area: live.iter().map(|&v| graph.area[v]).collect(),
        live: vec![true; live.len()],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_freedman_lane_shortcut_is_the_fit_of_the_permuted_data() {
        let mut rng = spdeshape_testkit::rng(3);
        use spdeshape_testkit::Rng;
        let n = 12;
        let first: Vec<bool> = (0..n).map(|i| i % 2 == 0).collect();
        let cov = Mat::<f64>::from_fn(n, 2, |i, j| {
            (i * (j + 3)) as f64 % 5.0 + rng.random::<f64>()
        });
        let d = Design::new(&first, cov.as_ref(), &["a".into(), "b".into()]).unwrap();
        let y = Mat::<f64>::from_fn(n, 7, |_, _| rng.random::<f64>());
        let fl = FreedmanLane::new(&d, y.as_ref());
        let pi: Vec<u32> = vec![3, 0, 1, 2, 5, 4, 11, 6, 7, 8, 10, 9];
        let mut fast = vec![0.0; 7];
        fl.t(&pi, &mut fast);
        // Y* by hand: the reduced fit plus the permuted reduced residuals.
        let z = d.x.subcols(0, 3);
        let zz = z.transpose() * z;
        let zy = z.transpose() * y.as_ref();
        use faer::linalg::solvers::Solve;
        let b = zz
            .as_ref()
            .llt(faer::Side::Lower)
            .unwrap()
            .solve(zy.as_ref());
        let yhat = z * b.as_ref();
        let r = &y - &yhat;
        let ys = Mat::<f64>::from_fn(n, 7, |i, v| r[(pi[i] as usize, v)] + yhat[(i, v)]);
        let slow = d.fit(ys.as_ref()).unwrap().t;
        for (a, b) in fast.iter().zip(&slow) {
            assert!(
                (a - b).abs() < 1e-10 * b.abs().max(1.0),
                "{fast:?} {slow:?}"
            );
        }
        // The identity gives the observed map.
        let mut id = vec![0.0; 7];
        fl.t(&(0..n as u32).collect::<Vec<_>>(), &mut id);
        let obs = d.fit(y.as_ref()).unwrap().t;
        for (a, b) in id.iter().zip(&obs) {
            assert!((a - b).abs() < 1e-10 * b.abs().max(1.0));
        }
    }
}
