//! Closed-form references in `f64` (faer, no autodiff): exact GP regression and the optimal
//! variational distribution of a sparse GP with a Gaussian likelihood (docs/math.md §14.4).
//!
//! Exact GP (Rasmussen & Williams 2006, Algorithm 2.1), `n` training points, noise `σ²`:
//! `L Lᵀ = K + σ² I`, `α = L⁻ᵀ L⁻¹ y`, posterior mean `K_*ᵀ α`, posterior latent variance
//! `k_** − ‖L⁻¹ K_*‖²` (per column), and
//! `log p(y) = −½ yᵀα − Σ log L_ii − (n/2) log 2π`.
//!
//! Sparse GP, whitened (`u = L_Z v`, `p(v) = N(0, I)`), with `A = L_Z⁻¹ K_ZX` (`M × n`): the
//! optimal `q(v) = N(m, Σ)` is `Σ = (I + A Aᵀ/σ²)⁻¹`, `m = Σ A y / σ²` (Titsias 2009), and the
//! ELBO at that optimum is the collapsed bound
//! `log N(y | 0, Aᵀ A + σ² I) − tr(K − Aᵀ A) / (2σ²)`.

use crate::GpError;
use faer::{Mat, Par, Side};

fn mat(a: &[f64], n: usize, k: usize) -> Mat<f64> {
    Mat::from_fn(n, k, |i, j| a[i * k + j])
}

fn llt(a: &Mat<f64>, what: &str) -> Result<Mat<f64>, GpError> {
    a.llt(Side::Lower)
        .map(|f| f.L().to_owned())
        .map_err(|_| GpError::NotPositiveDefinite(format!("{what} is not positive definite")))
}

fn solve_lower(l: &Mat<f64>, b: &mut Mat<f64>) {
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(
        l.as_ref(),
        b.as_mut(),
        Par::Seq,
    );
}

fn solve_upper_t(l: &Mat<f64>, b: &mut Mat<f64>) {
    faer::linalg::triangular_solve::solve_upper_triangular_in_place(
        l.transpose(),
        b.as_mut(),
        Par::Seq,
    );
}

/// The exact GP posterior at test points.
#[derive(Clone, Debug)]
pub struct ExactPosterior {
    /// Posterior mean of the latent function at each test point.
    pub mean: Vec<f64>,
    /// Posterior variance of the latent function (without the noise) at each test point.
    pub var: Vec<f64>,
    /// `log p(y | X)`, the log marginal likelihood of the training targets.
    pub log_marginal: f64,
}

/// Exact GP regression: `kxx` the `n × n` training covariance, `kxs` the `n × s` covariance to
/// the test points, `kss` the `s` prior variances at the test points, `y` the `n` targets,
/// `noise` the Gaussian noise variance `σ² > 0`. All matrices row-major.
pub fn exact_posterior(
    kxx: &[f64],
    kxs: &[f64],
    kss: &[f64],
    y: &[f64],
    noise: f64,
) -> Result<ExactPosterior, GpError> {
    let n = y.len();
    let s = kss.len();
    if kxx.len() != n * n || kxs.len() != n * s {
        return Err(GpError::Parameter(format!(
            "exact GP: {} training covariances and {} cross covariances for {n} targets and {s} test points",
            kxx.len(),
            kxs.len()
        )));
    }
    let mut k = mat(kxx, n, n);
    for i in 0..n {
        k[(i, i)] += noise;
    }
    let l = llt(&k, "the training covariance plus noise")?;
    let mut alpha = Mat::from_fn(n, 1, |i, _| y[i]);
    solve_lower(&l, &mut alpha);
    let quad: f64 = (0..n).map(|i| alpha[(i, 0)].powi(2)).sum();
    solve_upper_t(&l, &mut alpha);
    let logdet: f64 = (0..n).map(|i| l[(i, i)].ln()).sum();
    let log_marginal = -0.5 * quad - logdet - 0.5 * n as f64 * (2.0 * std::f64::consts::PI).ln();
    let ks = mat(kxs, n, s);
    let mean = (0..s)
        .map(|j| (0..n).map(|i| ks[(i, j)] * alpha[(i, 0)]).sum())
        .collect();
    let mut v = ks.clone();
    solve_lower(&l, &mut v);
    let var = (0..s)
        .map(|j| kss[j] - (0..n).map(|i| v[(i, j)].powi(2)).sum::<f64>())
        .collect();
    Ok(ExactPosterior {
        mean,
        var,
        log_marginal,
    })
}

/// The optimal whitened variational distribution of a sparse GP with a Gaussian likelihood.
#[derive(Clone, Debug)]
pub struct OptimalQ {
    /// `m`, length `M`.
    pub mean: Vec<f64>,
    /// `chol(Σ)`, `M × M` lower triangular, row-major.
    pub sqrt: Vec<f64>,
    /// The collapsed bound (the ELBO at this `q`).
    pub elbo: f64,
}

/// The optimal `q(v)` of a whitened sparse GP: `kzz` (`M × M`, with its jitter already added),
/// `kzx` (`M × n`), `kxx_diag` (`n`), targets `y` (`n`), noise variance `noise`.
pub fn optimal_q(
    kzz: &[f64],
    kzx: &[f64],
    kxx_diag: &[f64],
    y: &[f64],
    noise: f64,
) -> Result<OptimalQ, GpError> {
    let n = y.len();
    let m = (kzz.len() as f64).sqrt() as usize;
    if m * m != kzz.len() || kzx.len() != m * n || kxx_diag.len() != n {
        return Err(GpError::Parameter(format!(
            "sparse GP: {} inducing covariances, {} cross covariances, {} prior variances for {n} targets",
            kzz.len(),
            kzx.len(),
            kxx_diag.len()
        )));
    }
    let lz = llt(&mat(kzz, m, m), "the inducing covariance")?;
    let mut a = mat(kzx, m, n);
    solve_lower(&lz, &mut a);
    // Λ = I + A Aᵀ/σ²; Σ = Λ⁻¹.
    let mut lam = &a * a.transpose() * (1.0 / noise);
    for i in 0..m {
        lam[(i, i)] += 1.0;
    }
    let ll = llt(&lam, "I + A Aᵀ/σ²")?;
    let mut sigma = Mat::<f64>::identity(m, m);
    solve_lower(&ll, &mut sigma);
    solve_upper_t(&ll, &mut sigma);
    let ay = &a * Mat::from_fn(n, 1, |i, _| y[i]) * (1.0 / noise);
    let mean_v = &sigma * &ay;
    let sqrt = llt(&sigma, "the optimal variational covariance")?;
    // Collapsed bound: log N(y | 0, AᵀA + σ²I) − tr(K − AᵀA)/(2σ²), with the matrix
    // determinant lemma and Woodbury through Λ: (AᵀA + σ²I)⁻¹ = (I − Aᵀ Λ⁻¹ A/σ²)/σ²,
    // det = σ^{2n} det Λ.
    let yy: f64 = y.iter().map(|v| v * v).sum();
    let mut w = ay.clone();
    solve_lower(&ll, &mut w);
    let quad = (yy - noise * (0..m).map(|i| w[(i, 0)].powi(2)).sum::<f64>()) / noise;
    let logdet = n as f64 * noise.ln() + 2.0 * (0..m).map(|i| ll[(i, i)].ln()).sum::<f64>();
    let qdiag: f64 = (0..n)
        .map(|j| (0..m).map(|i| a[(i, j)].powi(2)).sum::<f64>())
        .sum();
    let trace = kxx_diag.iter().sum::<f64>() - qdiag;
    let elbo = -0.5 * quad
        - 0.5 * logdet
        - 0.5 * n as f64 * (2.0 * std::f64::consts::PI).ln()
        - trace / (2.0 * noise);
    let mut s = vec![0.0; m * m];
    for i in 0..m {
        for j in 0..=i {
            s[i * m + j] = sqrt[(i, j)];
        }
    }
    Ok(OptimalQ {
        mean: (0..m).map(|i| mean_v[(i, 0)]).collect(),
        sqrt: s,
        elbo,
    })
}
