//! Principal component analysis by an exact thin SVD (faer), docs/math.md §11.
//!
//! Rows of `X` (`n by p`) are samples. With the column means `μ` removed, `X − 1μᵀ = U Σ Vᵀ`
//! (thin: `r = min(n, p)` columns); the principal axes are the columns of `V` (`p by r`), the
//! scores `U Σ`, and the variance along axis `j` is `σ_j² / (n − 1)`. Each axis's sign makes its
//! largest-magnitude entry positive (MATLAB's `pca` convention; ties go to the first such
//! entry), so the axes are a function of the data alone.
use faer::{Mat, MatRef};

use crate::LearnError;

/// A fitted PCA.
#[derive(Clone, Debug)]
pub struct Pca {
    /// Column means `μ` (length `p`).
    pub mean: Vec<f64>,
    /// Principal axes, `p by r`, orthonormal columns in decreasing variance.
    pub axes: Mat<f64>,
    /// Variance along each axis, `σ_j² / (n − 1)` (length `r`; 0 when `n = 1`).
    pub explained_variance: Vec<f64>,
    /// Each axis's share of the total variance (sums to 1 over all `r` axes unless the data are
    /// constant, when all are 0).
    pub explained_ratio: Vec<f64>,
}

/// Fits a PCA to the rows of `x` (`n by p`).
///
/// # Errors
/// [`LearnError::Parameter`] for an empty matrix or a non-finite entry; [`LearnError::Numerical`]
/// if the SVD does not converge.
pub fn pca(x: MatRef<'_, f64>) -> Result<Pca, LearnError> {
    let (n, p) = (x.nrows(), x.ncols());
    if n == 0 || p == 0 {
        return Err(LearnError::Parameter(format!(
            "PCA needs at least one sample and one feature (got {n} by {p})"
        )));
    }
    check_finite(x, "PCA input")?;
    let mean: Vec<f64> = (0..p)
        .map(|j| (0..n).map(|i| x[(i, j)]).sum::<f64>() / n as f64)
        .collect();
    let c = Mat::<f64>::from_fn(n, p, |i, j| x[(i, j)] - mean[j]);
    let svd = c.thin_svd().map_err(|_| {
        LearnError::Numerical(format!("the SVD of the {n} by {p} data did not converge"))
    })?;
    let s = svd.S().column_vector();
    let v = svd.V();
    let r = n.min(p);
    let mut axes = Mat::<f64>::zeros(p, r);
    for j in 0..r {
        let mut big = 0.0f64;
        for i in 0..p {
            if v[(i, j)].abs() > big.abs() {
                big = v[(i, j)];
            }
        }
        let sign = if big < 0.0 { -1.0 } else { 1.0 };
        for i in 0..p {
            axes[(i, j)] = sign * v[(i, j)];
        }
    }
    let denom = (n.max(2) - 1) as f64;
    let explained_variance: Vec<f64> = (0..r)
        .map(|j| if n > 1 { s[j] * s[j] / denom } else { 0.0 })
        .collect();
    let total: f64 = explained_variance.iter().sum();
    let explained_ratio = explained_variance
        .iter()
        .map(|&v| if total > 0.0 { v / total } else { 0.0 })
        .collect();
    Ok(Pca {
        mean,
        axes,
        explained_variance,
        explained_ratio,
    })
}

impl Pca {
    /// Scores of the rows of `x` (`m by p`) on the first `k` axes: `(x − 1μᵀ) V[:, :k]`
    /// (`m by k`).
    ///
    /// # Errors
    /// [`LearnError::Parameter`] when `x` has another column count or `k` exceeds the axes.
    pub fn transform(&self, x: MatRef<'_, f64>, k: usize) -> Result<Mat<f64>, LearnError> {
        if x.ncols() != self.mean.len() || k > self.axes.ncols() {
            return Err(LearnError::Parameter(format!(
                "PCA fitted on {} features with {} axes cannot project {} features onto {k} axes",
                self.mean.len(),
                self.axes.ncols(),
                x.ncols()
            )));
        }
        let c = Mat::<f64>::from_fn(x.nrows(), x.ncols(), |i, j| x[(i, j)] - self.mean[j]);
        Ok(&c * self.axes.as_ref().subcols(0, k))
    }
}

pub(crate) fn check_finite(x: MatRef<'_, f64>, what: &str) -> Result<(), LearnError> {
    for j in 0..x.ncols() {
        for i in 0..x.nrows() {
            if !x[(i, j)].is_finite() {
                return Err(LearnError::Parameter(format!(
                    "{what}: row {i}, column {j} is {} (remove or impute non-finite values first)",
                    x[(i, j)]
                )));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_of_an_ellipse_and_their_variances() {
        // Points on an ellipse with semi-axes 3 (along (1,1)/√2) and 1 (along (1,−1)/√2):
        // variances 9/2·n/(n−1) and 1/2·n/(n−1) for equally spaced angles.
        let n = 64;
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let x = Mat::<f64>::from_fn(n, 2, |i, j| {
            let t = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            let (a, b) = (3.0 * t.cos(), t.sin());
            if j == 0 {
                s * (a + b) + 5.0
            } else {
                s * (a - b) - 2.0
            }
        });
        let p = pca(x.as_ref()).unwrap();
        assert!((p.mean[0] - 5.0).abs() < 1e-12 && (p.mean[1] + 2.0).abs() < 1e-12);
        let f = n as f64 / (n - 1) as f64;
        assert!((p.explained_variance[0] - 4.5 * f).abs() < 1e-10);
        assert!((p.explained_variance[1] - 0.5 * f).abs() < 1e-10);
        assert!((p.explained_ratio[0] - 0.9).abs() < 1e-12);
        // Sign convention: the largest-magnitude entry is positive.
        assert!((p.axes[(0, 0)] - s).abs() < 1e-10 && (p.axes[(1, 0)] - s).abs() < 1e-10);
        assert!(p.axes[(0, 1)].abs() - s < 1e-10 && p.axes[(0, 1)] > 0.0);
        let z = p.transform(x.as_ref(), 2).unwrap();
        // Scores reproduce the data: z Vᵀ + μ = x.
        for i in 0..n {
            for j in 0..2 {
                let back = p.mean[j] + z[(i, 0)] * p.axes[(j, 0)] + z[(i, 1)] * p.axes[(j, 1)];
                assert!((back - x[(i, j)]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn refuses_nan_with_its_position() {
        let mut x = Mat::<f64>::zeros(3, 2);
        x[(2, 1)] = f64::NAN;
        let e = pca(x.as_ref()).unwrap_err().to_string();
        assert!(e.contains("row 2, column 1"), "{e}");
    }
}
