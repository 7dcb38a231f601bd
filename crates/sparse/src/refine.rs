//! Mixed-precision solves: a factorization computed in `f32` ([`Precision::Single`]),
//! refined against the `f64` matrix until the componentwise backward error is that of a
//! direct `f64` solve, with a direct `f64` factorization as the fallback.
//!
//! Why componentwise: the heat step of the heat method has solutions spanning 25 orders of
//! magnitude (1 at the source, 1e-25 across the 52³ cube), and the method needs each
//! vertex's value to *relative* accuracy. The Oettli–Prager backward error
//! `ω = max_i |b − A x|_i / (|A| |x| + |b|)_i` bounds exactly that, row by row, where a
//! norm of the residual would only see the largest values.
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

use faer::sparse::SparseColMat;
use faer::{MatRef, Par};
use rayon::prelude::*;

use crate::{Analysis, Factorization, SparseError};

/// How the approximate factor is used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refinement {
    /// Iterative refinement `x ← x + F⁻¹(b − A x)`: for a factor `F` of `A` itself.
    /// Each step multiplies the error by about `cond · ε_f32`.
    Iterative,
    /// Conjugate gradients preconditioned by `F`: for a factor of a nearby matrix (e.g.
    /// `K + ε' M` with `ε'` large enough to be positive definite in `f32`, for the target
    /// `K + ε M`), whose few outlying eigenvalues CG removes in as many extra steps.
    ConjugateGradient,
}

/// Stopping rule of [`RefinedSolver`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefineParams {
    /// Stop once the componentwise backward error `ω` is at most this. The default 1e-14
    /// is within 10x of what a direct `f64` solve reaches (1e-15 on the 52³ cube).
    pub tol: f64,
    /// At most this many applications of the approximate factor before falling back to a
    /// direct `f64` factorization.
    pub max_solves: usize,
}

impl RefineParams {
    /// No refinement: the factor is taken as exact (one application per solve, the
    /// backward error still reported). For a factorization in [`crate::Precision::Double`].
    pub fn direct() -> Self {
        RefineParams {
            tol: f64::INFINITY,
            max_solves: 1,
        }
    }
}

impl Default for RefineParams {
    fn default() -> Self {
        RefineParams {
            tol: 1e-14,
            max_solves: 12,
        }
    }
}

/// What one refined solve did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RefineInfo {
    /// Applications of the approximate factor (0 after a fallback from the start).
    pub solves: usize,
    /// Final componentwise backward error `ω` (of the returned solution).
    pub backward_error: f64,
    /// Whether the direct `f64` factorization produced the answer.
    pub fell_back: bool,
}

/// Solves `A x = b` for an `f64` matrix `A` with an approximate factorization, refined to
/// `ω ≤ tol`; when refinement stalls or runs out of steps it factors `A` in `f64` (once,
/// on the shared [`Analysis`]) and solves directly.
pub struct RefinedSolver {
    a: SparseColMat<usize, f64>,
    approx: Factorization,
    method: Refinement,
    analysis: Analysis,
    params: RefineParams,
    exact: OnceLock<Result<Factorization, SparseError>>,
    fallbacks: AtomicUsize,
    deflation: Option<Deflation>,
}

/// Groups of vertices (connected components) and weights for
/// [`RefinedSolver::with_deflation`].
struct Deflation {
    group: Vec<usize>,
    weight: Vec<f64>,
    total: Vec<f64>,
}

impl RefinedSolver {
    /// `a` (`n by n`, symmetric, both triangles, the pattern `analysis` was made for) and
    /// `approx`, an approximate factorization on the same analysis.
    ///
    /// # Errors
    /// [`SparseError::Shape`] when the sizes disagree.
    pub fn new(
        a: SparseColMat<usize, f64>,
        approx: Factorization,
        method: Refinement,
        analysis: Analysis,
        params: RefineParams,
    ) -> Result<Self, SparseError> {
        if a.nrows() != a.ncols() || a.nrows() != approx.n() || approx.n() != analysis.n() {
            return Err(SparseError::Shape(format!(
                "refined solver: matrix {}x{}, factor {}, analysis {}",
                a.nrows(),
                a.ncols(),
                approx.n(),
                analysis.n()
            )));
        }
        Ok(RefinedSolver {
            a,
            approx,
            method,
            analysis,
            params,
            exact: OnceLock::new(),
            fallbacks: AtomicUsize::new(0),
            deflation: None,
        })
    }

    /// For [`Refinement::ConjugateGradient`] on `A = K + εW` with a factor of `K + ε'W`
    /// (`W` diagonal, positive, `K` with the constant vector of each group in its null
    /// space, as a stiffness matrix on each connected component): both matrices have the
    /// group indicators `1_g` as eigenvectors (eigenvalues `ε` and `ε'`), so the
    /// preconditioned operator has one outlier `ε/ε'` per group, which makes conjugate
    /// gradients stall. Deflating it (Frank & Vuik 2001, with `Z = [1_g]`, for which
    /// `Zᵀ A z = ε Σ_g W_ii z_i`) means removing the `W`-weighted mean of each group from
    /// every preconditioned residual. The solution is then determined up to a constant per
    /// group, which callers that shift each component (the heat method) remove anyway.
    ///
    /// `group[i]` is vertex `i`'s group (`usize::MAX`: none), `weight[i]` its `W_ii`.
    ///
    /// # Errors
    /// [`SparseError::Shape`] for lengths other than `n`.
    pub fn with_deflation(
        mut self,
        group: Vec<usize>,
        weight: Vec<f64>,
    ) -> Result<Self, SparseError> {
        let n = self.a.nrows();
        if group.len() != n || weight.len() != n {
            return Err(SparseError::Shape(format!(
                "deflation needs {n} groups and weights, got {} and {}",
                group.len(),
                weight.len()
            )));
        }
        let ng = group
            .iter()
            .filter(|&&g| g != usize::MAX)
            .max()
            .map_or(0, |g| g + 1);
        let mut total = vec![0.0; ng];
        for (&g, &w) in group.iter().zip(&weight) {
            if g != usize::MAX {
                total[g] += w;
            }
        }
        self.deflation = Some(Deflation {
            group,
            weight,
            total,
        });
        Ok(self)
    }

    /// Removes each group's weighted mean from `z` (see [`RefinedSolver::with_deflation`]).
    fn deflate(&self, z: &mut [f64]) {
        let Some(d) = &self.deflation else { return };
        let mut mean = vec![0.0; d.total.len()];
        for ((&g, &w), &x) in d.group.iter().zip(&d.weight).zip(z.iter()) {
            if g != usize::MAX {
                mean[g] += w * x;
            }
        }
        for (m, t) in mean.iter_mut().zip(&d.total) {
            if *t > 0.0 {
                *m /= t;
            }
        }
        for (&g, x) in d.group.iter().zip(z.iter_mut()) {
            if g != usize::MAX {
                *x -= mean[g];
            }
        }
    }

    /// The approximate factorization (sizes, timings, precision).
    pub fn factor_info(&self) -> &crate::FactorInfo {
        &self.approx.info
    }

    /// How many solves fell back to the direct `f64` factorization so far.
    pub fn fallbacks(&self) -> usize {
        self.fallbacks.load(Ordering::Relaxed)
    }

    fn apply(&self, r: &[f64]) -> Vec<f64> {
        let n = r.len();
        let x = self.approx.solve(MatRef::from_column_major_slice(r, n, 1));
        x.col_as_slice(0).to_vec()
    }

    /// `r = b − A x` and `ω = max_i |r_i| / (|A||x| + |b|)_i` (rows with a zero
    /// denominator have `r_i = 0` and count as 0). The symmetric `A`'s column `i` is its
    /// row `i`, so rows run in parallel.
    fn residual(&self, x: &[f64], b: &[f64]) -> (Vec<f64>, f64) {
        let s = self.a.symbolic();
        let (cp, ri, v) = (s.col_ptr(), s.row_idx(), self.a.val());
        let rows: Vec<(f64, f64)> = (0..x.len())
            .into_par_iter()
            .with_min_len(4096)
            .map(|i| {
                let (mut r, mut den) = (b[i], b[i].abs());
                for p in cp[i]..cp[i + 1] {
                    let t = v[p] * x[ri[p]];
                    r -= t;
                    den += t.abs();
                }
                let w = if den > 0.0 { r.abs() / den } else { 0.0 };
                (r, w)
            })
            .collect();
        let omega = rows.iter().map(|e| e.1).fold(0.0, f64::max);
        (rows.into_iter().map(|e| e.0).collect(), omega)
    }

    fn fallback(&self, b: &[f64], solves: usize) -> Result<(Vec<f64>, RefineInfo), SparseError> {
        self.fallbacks.fetch_add(1, Ordering::Relaxed);
        let exact = self.exact.get_or_init(|| {
            self.analysis
                .factor_many(&[&self.a], Par::rayon(0))
                .map(|mut v| v.remove(0))
        });
        let exact = exact.as_ref().map_err(Clone::clone)?;
        let n = b.len();
        let x = exact.solve(MatRef::from_column_major_slice(b, n, 1));
        let x = x.col_as_slice(0).to_vec();
        let (_, omega) = self.residual(&x, b);
        Ok((
            x,
            RefineInfo {
                solves,
                backward_error: omega,
                fell_back: true,
            },
        ))
    }

    /// Solves `A x = b` (`b` of length `n`).
    ///
    /// # Errors
    /// [`SparseError::Shape`] for a wrong length; factorization errors of the fallback.
    pub fn solve(&self, b: &[f64]) -> Result<(Vec<f64>, RefineInfo), SparseError> {
        let n = self.a.nrows();
        if b.len() != n {
            return Err(SparseError::Shape(format!(
                "right-hand side of length {} for a matrix of order {n}",
                b.len()
            )));
        }
        if b.iter().any(|x| !x.is_finite()) {
            return Err(SparseError::Parameter(
                "the right-hand side has a NaN or infinite entry".into(),
            ));
        }
        let max = self.params.max_solves.max(1);
        let done = |x: Vec<f64>, solves, omega| {
            Ok((
                x,
                RefineInfo {
                    solves,
                    backward_error: omega,
                    fell_back: false,
                },
            ))
        };
        match self.method {
            Refinement::Iterative => {
                let mut x = self.apply(b);
                let mut solves = 1;
                let mut prev = f64::INFINITY;
                loop {
                    let (r, omega) = self.residual(&x, b);
                    if omega <= self.params.tol {
                        return done(x, solves, omega);
                    }
                    // Stalled (no halving) or out of steps: rounding, or an f32 factor too
                    // far from A (underflow of tiny fill entries).
                    if !omega.is_finite() || omega > 0.5 * prev || solves >= max {
                        return self.fallback(b, solves);
                    }
                    prev = omega;
                    let c = self.apply(&r);
                    solves += 1;
                    for (xi, ci) in x.iter_mut().zip(&c) {
                        *xi += ci;
                    }
                }
            }
            Refinement::ConjugateGradient => {
                let dot = |a: &[f64], b: &[f64]| -> f64 {
                    a.par_iter()
                        .with_min_len(4096)
                        .zip(b)
                        .map(|(x, y)| x * y)
                        .sum()
                };
                let mut x = vec![0.0; n];
                // From x = 0 the residual is b, and ω = 1 unless b = 0.
                if b.iter().all(|&v| v == 0.0) {
                    return done(x, 0, 0.0);
                }
                let mut r = b.to_vec();
                let mut z = self.apply(&r);
                self.deflate(&mut z);
                let mut solves = 1;
                let mut p = z.clone();
                let mut rz = dot(&r, &z);
                let mut best = 1.0;
                let mut since_best = 0;
                loop {
                    let mut ap = vec![0.0; n];
                    crate::products::sym_spmm(
                        self.a.as_ref(),
                        MatRef::from_column_major_slice(&p, n, 1),
                        faer::MatMut::from_column_major_slice_mut(&mut ap, n, 1),
                    );
                    let pap = dot(&p, &ap);
                    if !(pap > 0.0) || !rz.is_finite() {
                        return self.fallback(b, solves);
                    }
                    let alpha = rz / pap;
                    for (xi, pi) in x.iter_mut().zip(&p) {
                        *xi += alpha * pi;
                    }
                    // The true residual each step (not the recurrence), so ω is honest.
                    let (rn, w) = self.residual(&x, b);
                    r = rn;
                    let omega = w;
                    if omega <= self.params.tol {
                        return done(x, solves, omega);
                    }
                    if omega < 0.5 * best {
                        best = omega;
                        since_best = 0;
                    } else {
                        since_best += 1;
                    }
                    if !omega.is_finite() || since_best >= 3 || solves >= max {
                        return self.fallback(b, solves);
                    }
                    z = self.apply(&r);
                    self.deflate(&mut z);
                    solves += 1;
                    let rz_new = dot(&r, &z);
                    let beta = rz_new / rz;
                    rz = rz_new;
                    for (pi, zi) in p.iter_mut().zip(&z) {
                        *pi = zi + beta * *pi;
                    }
                }
            }
        }
    }
}
