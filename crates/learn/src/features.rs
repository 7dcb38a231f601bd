//! Per-shape feature vectors from a per-landmark matrix (docs/math.md §11.2).
//!
//! A shape's descriptor restricted to its `m` landmarks is a matrix `F` (`m by p`: landmarks
//! by descriptor columns). Shapes have their own landmarks, in their own order, so the
//! feature must not depend on which landmark is which:
//! * [`Mode::PcaAxes`]: the principal axes of `F`'s rows, sign-fixed, flattened axis by axis
//!   (MATLAB's `coeff(:)`): `p·r` values with `r = min(p, m − 1)`.
//! * [`Mode::PcaCov`]: the covariance `Cᵀ C / (m − 1)` of the centred rows, sign-free; its upper
//!   triangle row by row with the off-diagonal entries times `√2`, so that the dot product of
//!   two features is the Frobenius product of the two covariance matrices (`p(p+1)/2` values).
//! * [`Mode::Concat`]: the rows in landmark order (`m·p` values; order-dependent, the deep-GP
//!   input).
use faer::{Mat, MatRef};
use spdeshape_names::Named;

use crate::pca::pca;
use crate::LearnError;

/// How a per-landmark matrix becomes one feature vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Principal axes, sign-fixed, flattened (the authors' practice).
    PcaAxes,
    /// The covariance matrix's scaled upper triangle.
    PcaCov,
    /// The rows concatenated in landmark order.
    Concat,
}

spdeshape_names::named!(Mode, "landmark-matrix mode" {
    Mode::PcaAxes => "pca_axes": "Principal axes, sign-fixed, flattened",
    Mode::PcaCov => "pca_cov": "The covariance's scaled upper triangle",
    Mode::Concat => "concat": "The rows in landmark order",
});

impl Mode {}

/// The feature vector of one shape's `m by p` matrix `f` (see the module docs for lengths).
///
/// # Errors
/// [`LearnError::Parameter`] for fewer than 2 rows (PCA modes), no columns or a non-finite
/// entry.
pub fn shape_feature(f: MatRef<'_, f64>, mode: Mode) -> Result<Vec<f64>, LearnError> {
    let (m, p) = (f.nrows(), f.ncols());
    if p == 0 || m == 0 || (mode != Mode::Concat && m < 2) {
        return Err(LearnError::Parameter(format!(
            "{} needs at least 2 landmarks and 1 descriptor column (got {m} by {p})",
            mode.name()
        )));
    }
    crate::pca::check_finite(f, "per-landmark matrix")?;
    Ok(match mode {
        Mode::PcaAxes => {
            let fit = pca(f)?;
            let r = p.min(m - 1);
            let mut out = Vec::with_capacity(p * r);
            for j in 0..r {
                out.extend((0..p).map(|i| fit.axes[(i, j)]));
            }
            out
        }
        Mode::PcaCov => {
            let mean: Vec<f64> = (0..p)
                .map(|j| (0..m).map(|i| f[(i, j)]).sum::<f64>() / m as f64)
                .collect();
            let c = Mat::<f64>::from_fn(m, p, |i, j| f[(i, j)] - mean[j]);
            let cov = c.transpose() * &c;
            let s = 1.0 / (m - 1) as f64;
            let mut out = Vec::with_capacity(p * (p + 1) / 2);
            for i in 0..p {
                out.push(cov[(i, i)] * s);
                for j in i + 1..p {
                    out.push(cov[(i, j)] * s * std::f64::consts::SQRT_2);
                }
            }
            out
        }
        Mode::Concat => {
            let mut out = Vec::with_capacity(m * p);
            for i in 0..m {
                out.extend((0..p).map(|j| f[(i, j)]));
            }
            out
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn random(m: usize, p: usize, seed: u64) -> Mat<f64> {
        let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        // Columns with distinct spreads so the axes are well separated.
        Mat::from_fn(m, p, |_, j| (j + 1) as f64 * r.random_range(-1.0..1.0))
    }

    #[test]
    fn pca_modes_ignore_landmark_order_and_concat_does_not() {
        let f = random(30, 4, 1);
        let rev = Mat::<f64>::from_fn(30, 4, |i, j| f[(29 - i, j)]);
        for mode in [Mode::PcaAxes, Mode::PcaCov] {
            let (a, b) = (
                shape_feature(f.as_ref(), mode).unwrap(),
                shape_feature(rev.as_ref(), mode).unwrap(),
            );
            assert_eq!(a.len(), if mode == Mode::PcaAxes { 16 } else { 10 });
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() < 1e-10, "{mode:?}");
            }
        }
        let (a, b) = (
            shape_feature(f.as_ref(), Mode::Concat).unwrap(),
            shape_feature(rev.as_ref(), Mode::Concat).unwrap(),
        );
        assert_eq!(a.len(), 120);
        assert_ne!(a, b);
    }

    #[test]
    fn cov_dot_products_are_frobenius_products() {
        let (f, g) = (random(20, 3, 2), random(25, 3, 3));
        let cov = |x: &Mat<f64>| {
            let m = x.nrows();
            let mean: Vec<f64> = (0..3)
                .map(|j| (0..m).map(|i| x[(i, j)]).sum::<f64>() / m as f64)
                .collect();
            let c = Mat::<f64>::from_fn(m, 3, |i, j| x[(i, j)] - mean[j]);
            let mut k = c.transpose() * &c;
            k *= faer::Scale(1.0 / (m - 1) as f64);
            k
        };
        let (a, b) = (cov(&f), cov(&g));
        let frob: f64 = (0..3)
            .flat_map(|i| (0..3).map(move |j| (i, j)))
            .map(|(i, j)| a[(i, j)] * b[(i, j)])
            .sum();
        let (u, v) = (
            shape_feature(f.as_ref(), Mode::PcaCov).unwrap(),
            shape_feature(g.as_ref(), Mode::PcaCov).unwrap(),
        );
        let dot: f64 = u.iter().zip(&v).map(|(x, y)| x * y).sum();
        assert!((dot - frob).abs() < 1e-12 * frob.abs().max(1.0));
    }

    #[test]
    fn few_landmarks_give_m_minus_one_axes() {
        let f = random(3, 5, 4);
        assert_eq!(shape_feature(f.as_ref(), Mode::PcaAxes).unwrap().len(), 10);
        assert!(shape_feature(random(1, 5, 5).as_ref(), Mode::PcaAxes).is_err());
    }
}
