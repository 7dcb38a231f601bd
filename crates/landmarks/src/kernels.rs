//! The kernels of docs/math.md §5, §6, §7 and §8, each as a [`FeatureMap`].
//!
//! Neighbourhoods are Euclidean k-nearest neighbours (self excluded, ties by index) made
//! symmetric by union, as docs/math.md §7 decides; distances are Euclidean.

mod direct;
pub use crate::neighbours::{MeshRef, Neighbours};
use crate::{FeatureMap, LandmarkError};
pub use direct::Direct;
use rayon::prelude::*;
use spdeshape_mesh::Point;
use std::f64::consts::PI;

/// A radial base function `f(r)` for `T_vu = f(r_vu)`.
#[derive(Clone, Debug, PartialEq)]
pub enum Base {
    /// PPD variant A, five damped waves (the authors' MICCAI 2020 code; docs/math.md §7, the
    /// default):
    /// `(1/4π) Σ_{n=1}^{5} e^{−k_n r} cos(k_n r + α_n)`, `k_n = √(0.2πn)`,
    /// `α_n = linspace(0, π/2, 5)`.
    PpdFiveWaves,
    /// PPD variant B (the thesis's Eq. 5.30/5.31 read literally): `ω_n = √(0.2πn)`, rate
    /// `√(ω_n/2)`, phase `ω_n t_n`, `t_n = linspace(0, π/2, N)`, mean over `n`.
    PpdThesis {
        /// Number of frequencies `N` (5 in the code).
        frequencies: usize,
    },
    /// PPD variant C (physically consistent, ours): `Σ_n e^{−k_n r} cos(k_n r − α_n) /
    /// (4π max(r, r_min))`.
    PpdPhysical {
        /// `r_min`; docs/math.md: half the mean neighbour distance.
        r_min: f64,
    },
    /// RBF `exp(−r²/(2ℓ²))` (docs/math.md §8).
    Rbf {
        /// Length scale ℓ (default: the mean neighbour distance).
        ell: f64,
    },
    /// Matérn ν = 3/2: `(1 + √3 r/ℓ) e^{−√3 r/ℓ}`.
    Matern32 {
        /// Length scale `ℓ`.
        ell: f64,
    },
    /// Matérn ν = 5/2: `(1 + √5 r/ℓ + 5r²/(3ℓ²)) e^{−√5 r/ℓ}`.
    Matern52 {
        /// Length scale ℓ.
        ell: f64,
    },
    /// The authors' P-GP (`GetGPLmk_periodic.m`): `Σ_{n=1}^{5} exp(cos(k_n r))`, i.e. the
    /// periodic kernel with `ℓ = 1`, `p = 2π/k_n` (docs/math.md §8), summed.
    Periodic,
    /// Spectral mixture on the scalar distance (docs/math.md §8):
    /// `Σ_q w_q exp(−2π² r² v_q) cos(2π r μ_q)`, `Q = 5`, `w_q = 1/Q`, `μ_q = q/(Q r̄)`,
    /// `v_q = 1/(2π r̄)²`.
    SpectralMixture {
        /// `r̄`, the mean neighbour distance.
        r_bar: f64,
    },
}

fn k_code(n: usize) -> f64 {
    (0.2 * PI * n as f64).sqrt()
}

fn alpha(n: usize, count: usize) -> f64 {
    // linspace(0, π/2, count), n = 1..count
    if count <= 1 {
        0.0
    } else {
        (n - 1) as f64 * (PI / 2.0) / (count - 1) as f64
    }
}

impl Base {
    /// `f(r)`.
    pub fn eval(&self, r: f64) -> f64 {
        match self {
            Base::PpdFiveWaves => {
                (1..=5)
                    .map(|n| {
                        let k = k_code(n);
                        (-k * r).exp() * (k * r + alpha(n, 5)).cos()
                    })
                    .sum::<f64>()
                    / (4.0 * PI)
            }
            Base::PpdThesis { frequencies } => {
                let nf = (*frequencies).max(1);
                (1..=nf)
                    .map(|n| {
                        let w = (0.2 * PI * n as f64).sqrt();
                        let k = (w / 2.0).sqrt();
                        (-k * r).exp() * (k * r + w * alpha(n, nf)).cos()
                    })
                    .sum::<f64>()
                    / (4.0 * PI * nf as f64)
            }
            Base::PpdPhysical { r_min } => {
                (1..=5)
                    .map(|n| {
                        let k = k_code(n);
                        (-k * r).exp() * (k * r - alpha(n, 5)).cos()
                    })
                    .sum::<f64>()
                    / (4.0 * PI * r.max(*r_min))
            }
            Base::Rbf { ell } => (-(r * r) / (2.0 * ell * ell)).exp(),
            Base::Matern32 { ell } => {
                let a = 3f64.sqrt() * r / ell;
                (1.0 + a) * (-a).exp()
            }
            Base::Matern52 { ell } => {
                let a = 5f64.sqrt() * r / ell;
                (1.0 + a + a * a / 3.0) * (-a).exp()
            }
            Base::Periodic => (1..=5).map(|n| (k_code(n) * r).cos().exp()).sum(),
            Base::SpectralMixture { r_bar } => {
                let q = 5;
                (1..=q)
                    .map(|i| {
                        let mu = i as f64 / (q as f64 * r_bar);
                        let v = 1.0 / (2.0 * PI * r_bar).powi(2);
                        (-2.0 * PI * PI * r * r * v).exp() * (2.0 * PI * r * mu).cos() / q as f64
                    })
                    .sum()
            }
        }
    }
}

/// The weight rule of `K = T W T` (docs/math.md §7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Weight {
    /// `W_v = Σ_u |T_vu|` (the thesis; keeps K PSD; default).
    AbsRowSum,
    /// `W_v = (1/B) Σ_{u ∈ KNN(v)} T_vu`, the signed mean of the directed row (the code;
    /// K is not PSD where it goes negative).
    SignedMean,
}

spdeshape_names::named!(Weight, "PPD weight" {
    Weight::AbsRowSum => "abs": "Row sums of `|T|` (PSD; default)",
    Weight::SignedMean => "signed-mean": "The signed mean of the directed row (the authors' code)",
});

/// The neighbour-graph feature map `K = T W T` with `T_vu = f(r_vu)` on the union
/// neighbour graph, zero diagonal (PPD and the baselines in feature-map mode, docs/math.md
/// §7, §8; the thesis's `TWT` form).
///
/// # Errors
/// [`LandmarkError::Parameter`] when the neighbour lists do not fit `n`.
pub fn neighbour_map(
    nb: &Neighbours,
    base: &Base,
    weight: Weight,
) -> Result<FeatureMap, LandmarkError> {
    let n = nb.union.len();
    let rows: Vec<Vec<(u32, f64)>> = nb
        .union
        .par_iter()
        .map(|l| l.iter().map(|&(j, r)| (j, base.eval(r))).collect())
        .collect();
    let w: Vec<f64> = match weight {
        Weight::AbsRowSum => rows
            .iter()
            .map(|r| r.iter().map(|e| e.1.abs()).sum())
            .collect(),
        Weight::SignedMean => nb
            .directed
            .iter()
            .map(|l| l.iter().map(|&(_, r)| base.eval(r)).sum::<f64>() / l.len().max(1) as f64)
            .collect(),
    };
    FeatureMap::new(n, rows, w)
}

/// The heat-kernel feature map of Gao et al. (2019), `K = Φ diag(ω) Φ` (docs/math.md §6a):
/// `Φ_ij = exp(−‖x_i − x_j‖²/ε)` for `j ∈ KNN(i) ∪ {i}`, then `Φ ← (Φ + Φᵀ)/2`;
/// `ω = area · weight`. HK-GP uses `weight = 1`; W-GP the curvature weight
/// ([`curvature_weight`]).
///
/// # Errors
/// [`LandmarkError::Parameter`] for mismatched lengths or `ε <= 0`.
pub fn heat_kernel_map(
    nb: &Neighbours,
    points: &[Point],
    eps: f64,
    omega: Vec<f64>,
) -> Result<FeatureMap, LandmarkError> {
    let n = points.len();
    if omega.len() != n || nb.directed.len() != n || !(eps > 0.0) {
        return Err(LandmarkError::Parameter(format!(
            "Gao kernel: {} weights and {} neighbour lists for {n} points, eps = {eps}",
            omega.len(),
            nb.directed.len()
        )));
    }
    let mut rows: Vec<Vec<(u32, f64)>> = vec![Vec::new(); n];
    for (i, l) in nb.directed.iter().enumerate() {
        rows[i].push((i as u32, 1.0));
        for &(j, r) in l {
            let v = 0.5 * (-(r * r) / eps).exp();
            rows[i].push((j, v));
            rows[j as usize].push((i as u32, v));
        }
    }
    let rows: Vec<Vec<(u32, f64)>> = rows
        .into_par_iter()
        .map(|mut r| {
            r.sort_by_key(|e| e.0);
            let mut out: Vec<(u32, f64)> = Vec::with_capacity(r.len());
            for (j, v) in r {
                match out.last_mut() {
                    Some(last) if last.0 == j => last.1 += v,
                    _ => out.push((j, v)),
                }
            }
            out
        })
        .collect();
    FeatureMap::new(n, rows, omega)
}

/// The W-GP curvature weight (docs/math.md §6, the paper's λ = 1/2):
/// `w = ½|κ|/Σ_u a_u|κ_u| + ½|H|/Σ_u a_u|H_u|`.
pub fn curvature_weight(area: &[f64], gaussian: &[f64], mean: &[f64]) -> Vec<f64> {
    let sk: f64 = area.iter().zip(gaussian).map(|(a, k)| a * k.abs()).sum();
    let sh: f64 = area.iter().zip(mean).map(|(a, h)| a * h.abs()).sum();
    gaussian
        .iter()
        .zip(mean)
        .map(|(k, h)| {
            0.5 * if sk > 0.0 { k.abs() / sk } else { 0.0 }
                + 0.5 * if sh > 0.0 { h.abs() / sh } else { 0.0 }
        })
        .collect()
}

/// Pauly's surface variation per point: `c_v = λ_min / (λ_1 + λ_2 + λ_3)` of the covariance
/// of `v` and its `k` nearest neighbours (the released W-GP code's weight, `k = 10`;
/// docs/math.md §6). 0 on a plane, at most 1/3 (isotropic scatter).
///
/// # Errors
/// [`LandmarkError::Parameter`] for a bad `k`.
pub fn surface_variation(points: &[Point], k: usize) -> Result<Vec<f64>, LandmarkError> {
    let nb = Neighbours::knn(points, k)?;
    Ok(nb
        .directed
        .par_iter()
        .enumerate()
        .map(|(v, l)| {
            let idx: Vec<usize> = std::iter::once(v)
                .chain(l.iter().map(|e| e.0 as usize))
                .collect();
            let m = idx.len() as f64;
            let mut mean = [0.0; 3];
            for &i in &idx {
                for a in 0..3 {
                    mean[a] += points[i][a] / m;
                }
            }
            let c = faer::Mat::<f64>::from_fn(3, 3, |a, b| {
                idx.iter()
                    .map(|&i| (points[i][a] - mean[a]) * (points[i][b] - mean[b]))
                    .sum::<f64>()
                    / m
            });
            let e = c
                .self_adjoint_eigenvalues(faer::Side::Lower)
                .unwrap_or_else(|_| vec![0.0; 3]);
            let total: f64 = e.iter().sum();
            if total > 0.0 {
                e[0].max(0.0) / total
            } else {
                0.0
            }
        })
        .collect())
}

/// M-GP (docs/math.md §5): `K = S_wᵀ H S_w` with `S_w` the SIWKS distance map `s` (rows as
/// `(column, value)` lists) centred over each row's support and `H = diag(hfe)`.
///
/// # Errors
/// [`LandmarkError::Parameter`] for mismatched lengths or a negative entropy.
pub fn mgp(s_rows: &[Vec<(u32, f64)>], hfe: &[f64]) -> Result<FeatureMap, LandmarkError> {
    let n = s_rows.len();
    if hfe.len() != n || hfe.iter().any(|&h| !(h >= 0.0)) {
        return Err(LandmarkError::Parameter(format!(
            "M-GP needs one non-negative heat-flow entropy per point ({} for {n})",
            hfe.len()
        )));
    }
    let rows = s_rows
        .iter()
        .map(|r| {
            let m = r.iter().map(|e| e.1).sum::<f64>() / r.len().max(1) as f64;
            r.iter().map(|&(j, v)| (j, v - m)).collect()
        })
        .collect();
    FeatureMap::new(n, rows, hfe.to_vec())
}

/// Centres `points` and scales them so that their RMS distance from the centroid is
/// `1/√(4π)`, that of the unit-area sphere (the surfaces' normalisation, for points that
/// have no area); returns the scale used (1 for coincident points).
pub fn normalize_points(points: &mut [Point]) -> f64 {
    let n = points.len().max(1) as f64;
    let mut c = [0.0; 3];
    for p in points.iter() {
        for k in 0..3 {
            c[k] += p[k] / n;
        }
    }
    let ms: f64 = points
        .iter()
        .map(|p| (0..3).map(|k| (p[k] - c[k]).powi(2)).sum::<f64>())
        .sum::<f64>()
        / n;
    let s = if ms > 0.0 {
        1.0 / (4.0 * std::f64::consts::PI * ms).sqrt()
    } else {
        1.0
    };
    for p in points.iter_mut() {
        for k in 0..3 {
            p[k] = (p[k] - c[k]) * s;
        }
    }
    s
}

/// Centres `points` and scales them to unit total `measure` (area for surfaces:
/// `scale = 1/√area`; volume for tets: `1/∛volume`); returns the scale used.
pub fn normalize(points: &mut [Point], measure: f64, dim: usize) -> f64 {
    let n = points.len().max(1) as f64;
    let mut c = [0.0; 3];
    for p in points.iter() {
        for k in 0..3 {
            c[k] += p[k] / n;
        }
    }
    let s = if measure > 0.0 {
        measure.powf(-1.0 / dim as f64)
    } else {
        1.0
    };
    for p in points.iter_mut() {
        for k in 0..3 {
            p[k] = (p[k] - c[k]) * s;
        }
    }
    s
}
