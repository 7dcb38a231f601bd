//! The tetrahedral heat-flow signature (docs/math.md §3).

use crate::trace::Trajectory;
use crate::ThicknessError;
use faer::Mat;
use spdeshape_spectrum::Spectrum;

/// Time sampling of the tHFS.
#[derive(Clone, Debug)]
pub struct ThfsParams {
    /// Number of times `N_t` (docs/math.md: 25).
    pub steps: usize,
    /// First time `t_0` (default 0, docs/math.md).
    pub t0: f64,
    /// `δt = dt_factor / λ_max`; the thesis's literal `2/(0.8 λ_max)` is `dt_factor = 2.5`.
    pub dt_factor: f64,
    /// Skip the constant eigenpair(s) (`λ ≈ 0`; default true, docs/math.md §3).
    pub skip_null: bool,
}

impl Default for ThfsParams {
    fn default() -> Self {
        ThfsParams {
            steps: 25,
            t0: 0.0,
            dt_factor: 2.0 / 0.8,
            skip_null: true,
        }
    }
}

/// The single tHFS: `F[p, s] = Σ_n e^{−λ_n t_s} φ_n(x_p) φ_n(y_p)` for each trajectory `p`
/// (start vertex `x_p`, end point `y_p`, where `φ_n` is interpolated barycentrically),
/// `t_s = t_0 + s·δt`, `s = 1..N_t`. Returns `F` (`#pairs by N_t`) and the times.
/// Failed trajectories (NaN length) are skipped; so are null pairs when `skip_null`
/// (eigenvalues below `1e-8 λ_max`).
///
/// # Errors
/// [`ThicknessError::Parameter`] for no usable eigenpair or a non-positive step factor.
pub fn thfs(
    spec: &Spectrum,
    mesh: &spdeshape_mesh::TetMesh,
    pairs: &[Trajectory],
    params: &ThfsParams,
) -> Result<(Mat<f64>, Vec<f64>), ThicknessError> {
    let lmax = spec.values.iter().copied().fold(0.0, f64::max);
    let modes: Vec<usize> = (0..spec.values.len())
        .filter(|&n| !params.skip_null || spec.values[n] > 1e-8 * lmax)
        .collect();
    if modes.is_empty() || !(lmax > 0.0) {
        return Err(ThicknessError::Parameter(
            "the spectrum has no positive eigenvalue to build the tHFS from".into(),
        ));
    }
    if !(params.dt_factor > 0.0) || params.steps == 0 {
        return Err(ThicknessError::Parameter(format!(
            "the tHFS needs steps >= 1 and dt_factor > 0, got {} and {}",
            params.steps, params.dt_factor
        )));
    }
    let dt = params.dt_factor / lmax;
    let times: Vec<f64> = (1..=params.steps)
        .map(|s| params.t0 + s as f64 * dt)
        .collect();
    let ok: Vec<&Trajectory> = pairs
        .iter()
        .filter(|p| p.length.is_finite() && p.end_tet != u32::MAX)
        .collect();
    let tets = mesh.tets();
    let phi = &spec.vectors;
    let mut f = Mat::<f64>::zeros(ok.len(), times.len());
    for (r, p) in ok.iter().enumerate() {
        let tet = tets[p.end_tet as usize];
        for &n in &modes {
            let a = phi[(p.start as usize, n)];
            let b: f64 = (0..4)
                .map(|k| p.end_bary[k] * phi[(tet[k] as usize, n)])
                .sum();
            let ab = a * b;
            for (s, &t) in times.iter().enumerate() {
                f[(r, s)] += (-spec.values[n] * t).exp() * ab;
            }
        }
    }
    Ok((f, times))
}

/// The vector form (docs/math.md §3): the first `axes` principal axes of the rows of `f`
/// (columns centred), concatenated (`axes·N_t` values); each axis's sign makes its
/// largest-magnitude entry positive (MATLAB's `pca` convention).
///
/// # Errors
/// [`ThicknessError::Parameter`] when `f` has fewer than 2 rows or `axes > N_t`.
pub fn vector_form(f: &Mat<f64>, axes: usize) -> Result<Vec<f64>, ThicknessError> {
    let (n, p) = (f.nrows(), f.ncols());
    if n < 2 || axes > p || axes == 0 {
        return Err(ThicknessError::Parameter(format!(
            "PCA of a {n} by {p} tHFS matrix cannot give {axes} axes"
        )));
    }
    let mean: Vec<f64> = (0..p)
        .map(|j| (0..n).map(|i| f[(i, j)]).sum::<f64>() / n as f64)
        .collect();
    let c = Mat::<f64>::from_fn(n, p, |i, j| f[(i, j)] - mean[j]);
    let cov = c.transpose() * &c;
    let eig = cov.self_adjoint_eigen(faer::Side::Lower).map_err(|_| {
        ThicknessError::Parameter(
            "the eigendecomposition of the tHFS covariance did not converge".into(),
        )
    })?;
    // Ascending eigenvalues: the principal axes are the last columns.
    let u = eig.U();
    let mut out = Vec::with_capacity(axes * p);
    for a in 0..axes {
        let col = p - 1 - a;
        let mut v: Vec<f64> = (0..p).map(|i| u[(i, col)]).collect();
        let big = v
            .iter()
            .copied()
            .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m });
        if big < 0.0 {
            for x in &mut v {
                *x = -*x;
            }
        }
        out.extend(v);
    }
    Ok(out)
}
