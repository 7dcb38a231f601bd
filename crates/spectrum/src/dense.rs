//! The dense generalized eigenproblem: small meshes, and the independent reference the
//! tests check the Lanczos solver against.
use faer::sparse::SparseColMat;
use faer::{Mat, Par, Side};
use spdeshape_sparse::SparseError;

use crate::SpectrumError;

/// Dense generalized eigenproblem (small meshes, and the independent check in tests):
/// `M = L Lᵀ`, eigen of `L⁻¹ K L⁻ᵀ`, `φ = L⁻ᵀ y`.
pub fn dense_eigenpairs(
    kmat: &SparseColMat<usize, f64>,
    mmat: &SparseColMat<usize, f64>,
    k: usize,
) -> Result<(Vec<f64>, Mat<f64>), SpectrumError> {
    let n = kmat.nrows();
    // Work at unit scale (mean diagonals 1): the dense eigensolver's accuracy was measured to
    // degrade on meshes far from unit size (residuals 1e-7 at 1e-3 scale without this).
    let mean_diag = |a: &SparseColMat<usize, f64>| {
        let d = a.to_dense();
        ((0..n).map(|i| d[(i, i)].abs()).sum::<f64>() / n as f64).max(f64::MIN_POSITIVE)
    };
    let (ks, ms) = (mean_diag(kmat), mean_diag(mmat));
    let mut kd = kmat.to_dense();
    let mut md = mmat.to_dense();
    for j in 0..n {
        for i in 0..n {
            kd[(i, j)] /= ks;
            md[(i, j)] /= ms;
        }
    }
    let llt = md
        .llt(Side::Lower)
        .map_err(|_| {
            SparseError::NotPositiveDefinite(
                "the mass matrix is not positive definite; look for degenerate elements or unused vertices".into(),
            )
        })?;
    let l = llt.L().to_owned();
    let mut x = kd.clone();
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(
        l.as_ref(),
        x.as_mut(),
        Par::Seq,
    );
    let mut c = x.transpose().to_owned();
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(
        l.as_ref(),
        c.as_mut(),
        Par::Seq,
    );
    let eig = c.self_adjoint_eigen(Side::Lower).map_err(|_| {
        SpectrumError::NoConvergence("the dense eigensolver did not converge".into())
    })?;
    let mut y = eig.U().subcols(0, k).to_owned();
    faer::linalg::triangular_solve::solve_upper_triangular_in_place(
        l.transpose(),
        y.as_mut(),
        Par::Seq,
    );
    let s = eig.S().column_vector();
    let scale = 1.0 / ms.sqrt();
    for j in 0..k {
        for i in 0..n {
            y[(i, j)] *= scale;
        }
    }
    Ok(((0..k).map(|i| s[i] * ks / ms).collect(), y))
}
