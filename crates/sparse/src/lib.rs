//! Sparse symmetric solves on the operators of `spdeshape-fem`: everything the eigensolver,
//! the heat method, the Dirichlet problems and the template's smoothing factor.
//!
//! * [`Factorization`]: a reusable sparse Cholesky `A = Pᵀ L Lᵀ P` (METIS nested-dissection
//!   ordering, faer's supernodal numeric factorization), in `f64` or `f32`
//!   ([`Precision`]), with an [`Analysis`] shared by every matrix of one pattern and the
//!   [`Inertia`] of `L D Lᵀ` for Sylvester counts.
//! * [`RefinedSolver`]: an `f32` factor refined to the componentwise backward error of a
//!   direct `f64` solve.
//! * [`DirichletSolver`]: `K_II h_I = −K_IB h_B` for values given on a vertex set, one
//!   factorization for any number of right-hand sides.
//! * [`combine`]: `a M + b K` on the shared pattern (the heat method's `M + tK`, the
//!   eigensolver's `K − σM`).
//! * [`memory`]: the estimate every large allocation is checked against first.
//! * [`products`]: the symmetric sparse-dense product and `Aᵀ B` the Krylov solvers share.
//!
//! Conventions follow `spdeshape-fem`: matrices are symmetric with both triangles stored,
//! `K` PSD with `K·1 = 0`, `M` SPD. Vertex numbers in errors are the caller's rows.
#![doc(html_no_source)]

mod dirichlet;
mod factor;
pub mod memory;
mod ordering;
mod refine;

pub use dirichlet::DirichletSolver;
pub use factor::{
    pack, permute, products, unpack, Analysis, FactorInfo, Factorization, Inertia, Ordering,
    Precision, LANES,
};
pub use refine::{RefineInfo, RefineParams, RefinedSolver, Refinement};

use faer::sparse::SparseColMat;

/// Why a factorization or a solve failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SparseError {
    /// A parameter out of range.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// A vertex with zero mass (no element uses it) makes `M` singular.
    #[error("vertex {0} has zero mass (no element, or only degenerate ones, uses it); remove such vertices and elements before solving (`--repair` does)")]
    ZeroMass(usize),
    /// The matrix to factor is not positive definite.
    #[error("{0}")]
    NotPositiveDefinite(String),
    /// The Cholesky factorization met a pivot that is not positive: `matrix` names the
    /// matrix in the user's terms, `vertex` the row (in the caller's vertex numbering, see
    /// [`SparseError::renumber`]), `hint` what to check ([`SparseError::in_matrix`]).
    #[error("{matrix} is not positive definite: the elimination met a pivot that is not positive at vertex {vertex}{}{}", if *single { " (in f32)" } else { "" }, if hint.is_empty() { String::new() } else { format!("; {hint}") })]
    NonPositivePivot {
        /// The matrix, as the caller names it.
        matrix: String,
        /// The row whose pivot failed.
        vertex: usize,
        /// The factorization was in `f32`.
        single: bool,
        /// What to check.
        hint: String,
    },
    /// An allocation would exceed the memory limit ([`memory::reserve`]).
    #[error("{what} needs about {needed}, more than {by} ({limit}); ask for less, or raise the limit with --max-memory")]
    Memory {
        /// What was to be allocated.
        what: String,
        /// Its estimated size, human-readable.
        needed: String,
        /// The limit, human-readable.
        limit: String,
        /// Where the limit comes from.
        by: &'static str,
    },
    /// Ordering or factorization failed (memory, sizes).
    #[error("factorization failed: {0}")]
    Factorization(String),
    /// Inconsistent inputs.
    #[error("{0}")]
    Shape(String),
}

impl SparseError {
    /// A not-positive-definite error as the failure of the caller's `matrix` (its name in
    /// the user's terms, e.g. `K − σM`), with `hint` saying what to check; other errors
    /// unchanged.
    pub fn in_matrix(self, matrix: &str, hint: &str) -> Self {
        match self {
            SparseError::NonPositivePivot { vertex, single, .. } => SparseError::NonPositivePivot {
                matrix: matrix.to_string(),
                vertex,
                single,
                hint: hint.to_string(),
            },
            other => other,
        }
    }

    /// A failed pivot's row renumbered through `rows` (`rows[i]` is the caller's vertex of
    /// row `i`, as for a submatrix); other errors unchanged.
    pub fn renumber(self, rows: &[usize]) -> Self {
        match self {
            SparseError::NonPositivePivot {
                matrix,
                vertex,
                single,
                hint,
            } => SparseError::NonPositivePivot {
                vertex: rows.get(vertex).copied().unwrap_or(vertex),
                matrix,
                single,
                hint,
            },
            other => other,
        }
    }

    /// The factorization failed for want of positive definiteness (either variant).
    pub fn is_not_positive_definite(&self) -> bool {
        matches!(
            self,
            SparseError::NotPositiveDefinite(_) | SparseError::NonPositivePivot { .. }
        )
    }
}

/// `a·M + b·K` on the shared pattern of the two matrices (as `spdeshape-fem` builds them).
///
/// # Errors
/// [`SparseError::Shape`] when the two matrices differ in size or pattern.
pub fn combine(
    m: &SparseColMat<usize, f64>,
    k: &SparseColMat<usize, f64>,
    a: f64,
    b: f64,
) -> Result<SparseColMat<usize, f64>, SparseError> {
    if m.symbolic().col_ptr() != k.symbolic().col_ptr()
        || m.symbolic().row_idx() != k.symbolic().row_idx()
    {
        return Err(SparseError::Shape(
            "K and M must share one sparsity pattern (build both with spdeshape-fem)".into(),
        ));
    }
    let mut out = k.clone();
    for (o, (x, y)) in out.val_mut().iter_mut().zip(m.val().iter().zip(k.val())) {
        *o = a * x + b * y;
    }
    Ok(out)
}

/// Connected components of the graph of a sparse matrix's pattern (`i ~ j` when `A_ij` is
/// stored): for an assembled stiffness matrix, the mesh's components, each of which has
/// one null (constant) eigenpair.
pub fn pattern_components(a: &SparseColMat<usize, f64>) -> usize {
    component_labels(a).1
}

/// Each row's component of the pattern's graph, numbered `0..count` in order of their
/// lowest row, and `count`.
pub fn component_labels(a: &SparseColMat<usize, f64>) -> (Vec<usize>, usize) {
    // Union-find with path halving: a dozen lines, no dependency for it.
    let n = a.nrows();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    let s = a.symbolic();
    for j in 0..n {
        for &i in &s.row_idx()[s.col_ptr()[j]..s.col_ptr()[j + 1]] {
            let (ri, rj) = (root(&mut parent, i), root(&mut parent, j));
            if ri != rj {
                parent[ri.max(rj)] = ri.min(rj);
            }
        }
    }
    // Roots are the lowest row of their component, so labels follow first appearance.
    let mut label = vec![usize::MAX; n];
    let mut count = 0;
    for i in 0..n {
        let r = root(&mut parent, i);
        if label[r] == usize::MAX {
            label[r] = count;
            count += 1;
        }
        label[i] = label[r];
    }
    (label, count)
}
