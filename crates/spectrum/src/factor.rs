//! Sparse Cholesky `A = Pᵀ L Lᵀ P` of a symmetric positive definite matrix, with a METIS
//! nested-dissection ordering and faer's supernodal numeric factorization.
use std::time::Instant;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::matmul::matmul;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, supernodal::SupernodalLltRef, CholeskySymbolicParams, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::reborrow::*;
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Accum, Conj, Mat, MatMut, MatRef, Par, Side};

use crate::ordering::nested_dissection;
use crate::SpectrumError;

/// Timings and sizes of a factorization.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FactorInfo {
    /// Matrix order.
    pub n: usize,
    /// Non-zeros of the input (both triangles).
    pub nnz_a: usize,
    /// Non-zeros of the factor `L`.
    pub nnz_l: usize,
    /// Seconds computing the METIS ordering.
    pub ordering_seconds: f64,
    /// Seconds of faer's symbolic factorization.
    pub symbolic_seconds: f64,
    /// Seconds of the numeric factorization.
    pub numeric_seconds: f64,
}

/// A Cholesky factorization kept for many solves ("factor once, solve many").
pub struct Factorization {
    /// `perm[new] = old`.
    perm: Vec<usize>,
    /// `iperm[old] = new`.
    iperm: Vec<usize>,
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
    par: Par,
    /// Sizes and timings.
    pub info: FactorInfo,
}

/// `P A Pᵀ` (both triangles), given `perm[new] = old` and `iperm[old] = new`.
pub(crate) fn permute(a: &SparseColMat<usize, f64>, perm: &[usize], iperm: &[usize]) -> SparseColMat<usize, f64> {
    let n = a.nrows();
    let s = a.symbolic();
    let (cp, ri, v) = (s.col_ptr(), s.row_idx(), a.val());
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut rows = Vec::with_capacity(ri.len());
    let mut vals = Vec::with_capacity(ri.len());
    col_ptr.push(0);
    let mut buf: Vec<(usize, f64)> = Vec::new();
    for &old in perm.iter() {
        buf.clear();
        buf.extend((cp[old]..cp[old + 1]).map(|p| (iperm[ri[p]], v[p])));
        buf.sort_unstable_by_key(|e| e.0);
        for &(r, x) in &buf {
            rows.push(r);
            vals.push(x);
        }
        col_ptr.push(rows.len());
    }
    let sym = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, rows);
    SparseColMat::new(sym, vals)
}

impl Factorization {
    /// Factors the symmetric positive definite `a` (both triangles stored).
    ///
    /// # Errors
    /// [`SpectrumError::NotPositiveDefinite`] when a pivot is not positive;
    /// [`SpectrumError::Factorization`] when faer fails (out of memory).
    pub fn new(a: &SparseColMat<usize, f64>, par: Par) -> Result<Self, SpectrumError> {
        let n = a.nrows();
        let t0 = Instant::now();
        let perm = nested_dissection(a)?;
        let mut iperm = vec![0usize; n];
        for (new, &old) in perm.iter().enumerate() {
            iperm[old] = new;
        }
        let ordering_seconds = t0.elapsed().as_secs_f64();
        let b = permute(a, &perm, &iperm);
        let t1 = Instant::now();
        let symbolic = factorize_symbolic_cholesky(
            b.symbolic(),
            Side::Lower,
            SymmetricOrdering::Identity,
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .map_err(|e| SpectrumError::Factorization(format!("{e:?}")))?;
        let symbolic_seconds = t1.elapsed().as_secs_f64();
        let t2 = Instant::now();
        let mut values = Vec::new();
        values
            .try_reserve_exact(symbolic.len_val())
            .map_err(|_| SpectrumError::Factorization(format!("cannot allocate {} factor entries", symbolic.len_val())))?;
        values.resize(symbolic.len_val(), 0.0);
        let mut mem = MemBuffer::try_new(symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()))
            .map_err(|_| SpectrumError::Factorization("cannot allocate the factorization workspace".into()))?;
        symbolic
            .factorize_numeric_llt(
                &mut values,
                b.as_ref(),
                Side::Lower,
                LltRegularization::default(),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            )
            .map_err(|e| SpectrumError::NotPositiveDefinite(format!("{e:?}")))?;
        let numeric_seconds = t2.elapsed().as_secs_f64();
        let nnz_l = symbolic.len_val();
        Ok(Factorization {
            perm,
            iperm,
            symbolic,
            values,
            par,
            info: FactorInfo {
                n,
                nnz_a: a.val().len(),
                nnz_l,
                ordering_seconds,
                symbolic_seconds,
                numeric_seconds,
            },
        })
    }

    /// Matrix order.
    pub fn n(&self) -> usize {
        self.perm.len()
    }

    fn supernodal(&self) -> SupernodalLltRef<'_, usize, f64> {
        match self.symbolic.raw() {
            SymbolicCholeskyRaw::Supernodal(s) => SupernodalLltRef::new(s, &self.values),
            SymbolicCholeskyRaw::Simplicial(_) => unreachable!("supernodal factorization is forced"),
        }
    }

    fn scratch(&self, ncols: usize) -> MemBuffer {
        MemBuffer::new(self.symbolic.solve_in_place_scratch::<f64>(ncols, self.par))
    }

    /// In the permuted space: `x <- L⁻¹ x`.
    pub(crate) fn l_solve(&self, x: MatMut<'_, f64>) {
        let mut mem = self.scratch(x.ncols());
        self.supernodal().l_solve_with_conj(Conj::No, x, Par::Seq, MemStack::new(&mut mem));
    }

    /// In the permuted space: `x <- L⁻ᵀ x`.
    pub(crate) fn lt_solve(&self, x: MatMut<'_, f64>) {
        let mut mem = self.scratch(x.ncols());
        self.supernodal().l_transpose_solve_with_conj(Conj::No, x, Par::Seq, MemStack::new(&mut mem));
    }

    /// Old-to-new and new-to-old index maps.
    pub(crate) fn perms(&self) -> (&[usize], &[usize]) {
        (&self.perm, &self.iperm)
    }

    /// Solves `A X = B` for every column of `b` (`n by r`), returning `X`.
    pub fn solve(&self, b: MatRef<'_, f64>) -> Mat<f64> {
        let n = self.n();
        let mut x = Mat::<f64>::zeros(n, b.ncols());
        for j in 0..b.ncols() {
            for old in 0..n {
                x[(self.iperm[old], j)] = b[(old, j)];
            }
        }
        self.l_solve(x.as_mut());
        self.lt_solve(x.as_mut());
        let mut out = Mat::<f64>::zeros(n, b.ncols());
        for j in 0..b.ncols() {
            for old in 0..n {
                out[(old, j)] = x[(self.iperm[old], j)];
            }
        }
        out
    }
}

/// `y = A x` for a sparse `A` and dense `x` (several columns).
pub(crate) fn spmm(a: &SparseColMat<usize, f64>, x: MatRef<'_, f64>, mut y: MatMut<'_, f64>, par: Par) {
    faer::sparse::linalg::matmul::sparse_dense_matmul(y.rb_mut(), Accum::Replace, a.as_ref(), x, 1.0, par);
}

/// `c = aᵀ b` (dense).
pub(crate) fn gemm_tn(a: MatRef<'_, f64>, b: MatRef<'_, f64>, par: Par) -> Mat<f64> {
    let mut c = Mat::<f64>::zeros(a.ncols(), b.ncols());
    matmul(c.as_mut(), Accum::Replace, a.transpose(), b, 1.0, par);
    c
}
