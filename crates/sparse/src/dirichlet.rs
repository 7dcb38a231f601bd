//! Linear solves on one factorization: the Dirichlet problem and `(a M + b K) x = r`.
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Mat, MatRef, Par};

use crate::{Factorization, SparseError};

/// Solves `K_II h_I = −K_IB h_B` (docs/math.md §2, thesis Eqs. 4.2-4.3 corrected): the harmonic
/// extension of values given on the vertex set `B`. The factorization of `K_II` is kept, so
/// any number of boundary data can be solved for.
pub struct DirichletSolver {
    n: usize,
    boundary: Vec<usize>,
    /// Interior position of each vertex (`usize::MAX` on the boundary).
    pos: Vec<usize>,
    interior: Vec<usize>,
    kmat: SparseColMat<usize, f64>,
    factor: Factorization,
}

impl DirichletSolver {
    /// Factors `K_II` for the fixed vertices `boundary` (any order, no repeats).
    ///
    /// # Errors
    /// [`SparseError::Shape`] for out-of-range or repeated vertices, or no interior left;
    /// [`SparseError::NotPositiveDefinite`] when some connected component has no fixed
    /// vertex (its `K_II` block is singular).
    pub fn new(
        stiffness: &SparseColMat<usize, f64>,
        boundary: &[usize],
        par: Par,
    ) -> Result<Self, SparseError> {
        let n = stiffness.nrows();
        let mut pos = vec![0usize; n];
        for &b in boundary {
            if b >= n {
                return Err(SparseError::Shape(format!(
                    "fixed vertex {b} is out of range (the mesh has {n} vertices)"
                )));
            }
            if pos[b] == usize::MAX {
                return Err(SparseError::Shape(format!(
                    "fixed vertex {b} is listed twice"
                )));
            }
            pos[b] = usize::MAX;
        }
        if boundary.is_empty() {
            return Err(SparseError::Shape(
                "no fixed vertices: the Dirichlet problem needs at least one".into(),
            ));
        }
        let mut interior = Vec::with_capacity(n - boundary.len());
        for (v, p) in pos.iter_mut().enumerate() {
            if *p != usize::MAX {
                *p = interior.len();
                interior.push(v);
            }
        }
        if interior.is_empty() {
            return Err(SparseError::Shape(
                "every vertex is fixed: nothing to solve".into(),
            ));
        }
        // K_II as its own CSC matrix.
        let s = stiffness.symbolic();
        let mut col_ptr = vec![0usize];
        let mut rows = Vec::new();
        let mut vals = Vec::new();
        for &j in &interior {
            for p in s.col_ptr()[j]..s.col_ptr()[j + 1] {
                let i = s.row_idx()[p];
                if pos[i] != usize::MAX {
                    rows.push(pos[i]);
                    vals.push(stiffness.val()[p]);
                }
            }
            col_ptr.push(rows.len());
        }
        let ni = interior.len();
        let kii = SparseColMat::new(
            SymbolicSparseColMat::new_checked(ni, ni, col_ptr, None, rows),
            vals,
        );
        let factor = Factorization::new(&kii, par).map_err(|e| {
            e.renumber(&interior).in_matrix(
                "the matrix of the free vertices",
                "every connected component needs a fixed (Dirichlet) vertex, and no element may be degenerate",
            )
        })?;
        Ok(DirichletSolver {
            n,
            boundary: boundary.to_vec(),
            pos,
            interior,
            kmat: stiffness.clone(),
            factor,
        })
    }

    /// The fixed vertices, in the order their values are expected.
    pub fn boundary(&self) -> &[usize] {
        &self.boundary
    }

    /// Solves for several boundary data at once: `values` is `#B by r` (row `i` for
    /// `boundary()[i]`); returns `#V by r` with the fixed values in place.
    pub fn solve_many(&self, values: MatRef<'_, f64>) -> Result<Mat<f64>, SparseError> {
        let nb = self.boundary.len();
        if values.nrows() != nb {
            return Err(SparseError::Shape(format!(
                "{} boundary values given for {nb} fixed vertices",
                values.nrows()
            )));
        }
        let r = values.ncols();
        let ni = self.interior.len();
        let mut rhs = Mat::<f64>::zeros(ni, r);
        let s = self.kmat.symbolic();
        for (bi, &j) in self.boundary.iter().enumerate() {
            for p in s.col_ptr()[j]..s.col_ptr()[j + 1] {
                let i = s.row_idx()[p];
                let pi = self.pos[i];
                if pi != usize::MAX {
                    let kij = self.kmat.val()[p];
                    for c in 0..r {
                        rhs[(pi, c)] -= kij * values[(bi, c)];
                    }
                }
            }
        }
        let x = self.factor.solve(rhs.as_ref());
        let mut out = Mat::<f64>::zeros(self.n, r);
        for (pi, &v) in self.interior.iter().enumerate() {
            for c in 0..r {
                out[(v, c)] = x[(pi, c)];
            }
        }
        for (bi, &v) in self.boundary.iter().enumerate() {
            for c in 0..r {
                out[(v, c)] = values[(bi, c)];
            }
        }
        Ok(out)
    }

    /// Solves `A_II x_I = f_I` with `x = 0` on the fixed vertices (the matrix given to
    /// [`DirichletSolver::new`] in the role of `A`): `f` has `#V` entries, those on fixed
    /// vertices are ignored; returns `#V` values, zero on the fixed vertices. With
    /// `A = M_L + tK` this is the Dirichlet heat step of the heat method (docs/math.md §10).
    ///
    /// # Errors
    /// [`SparseError::Shape`] when `f` does not have `#V` entries.
    pub fn solve_zero_boundary(&self, f: &[f64]) -> Result<Vec<f64>, SparseError> {
        if f.len() != self.n {
            return Err(SparseError::Shape(format!(
                "right-hand side has {} entries, the mesh {} vertices",
                f.len(),
                self.n
            )));
        }
        let rhs = Mat::<f64>::from_fn(self.interior.len(), 1, |i, _| f[self.interior[i]]);
        let x = self.factor.solve(rhs.as_ref());
        let mut out = vec![0.0; self.n];
        for (pi, &v) in self.interior.iter().enumerate() {
            out[v] = x[(pi, 0)];
        }
        Ok(out)
    }

    /// Solves for one boundary datum (`values[i]` at `boundary()[i]`); returns `#V` values.
    pub fn solve(&self, values: &[f64]) -> Result<Vec<f64>, SparseError> {
        let m = Mat::<f64>::from_fn(values.len(), 1, |i, _| values[i]);
        let x = self.solve_many(m.as_ref())?;
        Ok((0..self.n).map(|i| x[(i, 0)]).collect())
    }

    /// The factorization's sizes and timings.
    pub fn factor_info(&self) -> &crate::FactorInfo {
        &self.factor.info
    }
}
