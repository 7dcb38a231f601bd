//! Sparse Cholesky `A = Pᵀ L Lᵀ P` of a symmetric positive definite matrix, with a METIS
//! nested-dissection ordering and faer's supernodal numeric factorization.
//!
//! This file holds the ordering, the symbolic analysis, the numeric factorizations and the
//! solve entry points; `solve.rs` the two-thread solve plan and the `f64` supernodal
//! triangular solves, `single.rs` the kernels that apply an `f32` factor in `f64`
//! arithmetic, `products.rs` the symmetric sparse-dense product and `Aᵀ B`.
use std::sync::Arc;
use std::time::Instant;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::linalg::matmul::matmul;
use faer::reborrow::*;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky,
    supernodal::{SupernodalLltRef, SymbolicSupernodalCholesky},
    CholeskySymbolicParams, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMat, SparseColMatRef, SymbolicSparseColMat};
use faer::{Accum, Mat, MatMut, MatRef, Par, Side};

use crate::ordering::nested_dissection;
use crate::SparseError;

pub mod products;
mod rows;
mod single;
mod solve;

use rows::*;
pub use rows::{pack, unpack, LANES};
use single::*;
use solve::*;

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
    /// Precision the numeric factorization ran in.
    pub precision: Precision,
    /// Multiply-adds of the numeric factorization ([`Analysis::flops`]).
    pub flops: f64,
}

/// Arithmetic of a numeric factorization. Solves always run in `f64` arithmetic; `Single`
/// computes and stores the factor in `f32` (faer's kernels then do twice the flops per
/// cycle: 2.2 s against 3.4 s on the 52³ cube, 2 threads, and a solve reads half the
/// bytes), for callers that refine the solution against the `f64` matrix
/// ([`crate::RefinedSolver`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Precision {
    /// `f64` throughout: a solve is accurate to rounding.
    #[default]
    Double,
    /// `f32` factor, applied in `f64`: a solve has relative errors near 1e-6 and needs
    /// refinement.
    Single,
}

/// A Cholesky factorization kept for many solves ("factor once, solve many").
pub struct Factorization {
    /// `perm[new] = old`.
    perm: Arc<Vec<usize>>,
    /// `iperm[old] = new`.
    iperm: Arc<Vec<usize>>,
    symbolic: Arc<SymbolicCholesky<usize>>,
    values: Values,
    plan: Arc<SolvePlan>,
    /// Copies of the right-hand sides the two-thread solves work on, kept between calls.
    scratch: Scratch,
    /// Sizes and timings.
    pub info: FactorInfo,
}

/// Dense buffers kept for reuse. The eigensolve makes hundreds of solves of `n × 8`
/// blocks, each needing three copies of its block; allocated afresh, every copy is new
/// pages from the kernel (glibc serves arrays this large by `mmap`), and the page faults
/// and zeroing took 18 % of a surface eigensolve (docs/benchmarks.md, "Where the time
/// goes").
#[derive(Default)]
pub(crate) struct Scratch {
    mats: std::sync::Mutex<Vec<Mat<f64>>>,
    vecs: std::sync::Mutex<Vec<Vec<f64>>>,
}

impl Scratch {
    /// Most buffers kept of each kind (the two-thread solves use three at once).
    const KEEP: usize = 6;

    /// An `nrows × ncols` matrix with unspecified contents (a kept one of that shape when
    /// there is one).
    pub fn take(&self, nrows: usize, ncols: usize) -> Mat<f64> {
        let mut kept = self
            .mats
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        match kept
            .iter()
            .position(|m| m.nrows() == nrows && m.ncols() == ncols)
        {
            Some(i) => kept.swap_remove(i),
            None => Mat::zeros(nrows, ncols),
        }
    }

    /// A vector of `len` entries with unspecified contents.
    pub fn take_vec(&self, len: usize) -> Vec<f64> {
        let mut kept = self
            .vecs
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        match kept.iter().position(|v| v.len() == len) {
            Some(i) => kept.swap_remove(i),
            None => vec![0.0; len],
        }
    }

    /// A copy of `x` in a kept vector.
    pub fn vec_copy(&self, x: &[f64]) -> Vec<f64> {
        let mut v = self.take_vec(x.len());
        v.copy_from_slice(x);
        v
    }

    /// Frees every kept buffer.
    pub fn clear(&self) {
        self.mats
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clear();
        self.vecs
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clear();
    }

    /// Gives vectors back for reuse.
    pub fn give_vecs(&self, bufs: impl IntoIterator<Item = Vec<f64>>) {
        let mut kept = self
            .vecs
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        kept.extend(bufs);
        let extra = kept.len().saturating_sub(Self::KEEP);
        kept.drain(..extra);
    }

    /// A copy of `x` in a kept buffer.
    pub fn copy_of(&self, x: MatRef<'_, f64>) -> Mat<f64> {
        let mut m = self.take(x.nrows(), x.ncols());
        m.copy_from(x);
        m
    }

    /// Gives buffers back for reuse (the oldest are dropped beyond [`Scratch::KEEP`]).
    pub fn give(&self, bufs: impl IntoIterator<Item = Mat<f64>>) {
        let mut kept = self
            .mats
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        kept.extend(bufs);
        let extra = kept.len().saturating_sub(Self::KEEP);
        kept.drain(..extra);
    }
}

/// The factor's entries in faer's supernodal layout.
enum Values {
    Double(Vec<f64>),
    /// Computed and stored in `f32`, applied in `f64` arithmetic: a solve reads half the
    /// bytes (the solves are memory-bound).
    Single(Vec<f32>),
}

/// `P A Pᵀ` (both triangles), and for each of its entries the index of the entry of `a`
/// it holds.
fn permute_with_map(
    a: &SparseColMat<usize, f64>,
    perm: &[usize],
    iperm: &[usize],
) -> (SparseColMat<usize, f64>, Vec<usize>) {
    let n = a.nrows();
    let s = a.symbolic();
    let (cp, ri) = (s.col_ptr(), s.row_idx());
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut rows = Vec::with_capacity(ri.len());
    let mut from = Vec::with_capacity(ri.len());
    col_ptr.push(0);
    let mut buf: Vec<(usize, usize)> = Vec::new();
    for &old in perm.iter() {
        buf.clear();
        buf.extend((cp[old]..cp[old + 1]).map(|p| (iperm[ri[p]], p)));
        buf.sort_unstable_by_key(|e| e.0);
        for &(r, p) in &buf {
            rows.push(r);
            from.push(p);
        }
        col_ptr.push(rows.len());
    }
    let vals = from.iter().map(|&p| a.val()[p]).collect();
    let sym = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, rows);
    (SparseColMat::new(sym, vals), from)
}

/// `P A Pᵀ` (both triangles), given `perm[new] = old` and `iperm[old] = new`.
pub fn permute(
    a: &SparseColMat<usize, f64>,
    perm: &[usize],
    iperm: &[usize],
) -> SparseColMat<usize, f64> {
    permute_with_map(a, perm, iperm).0
}

/// A METIS nested-dissection ordering (`perm[new] = old`) and the seconds it took.
#[derive(Clone, Debug, PartialEq)]
pub struct Ordering {
    perm: Vec<usize>,
    seconds: f64,
}

impl Ordering {
    fn from_parts(perm: Vec<usize>, seconds: f64) -> Self {
        Ordering { perm, seconds }
    }

    /// METIS ordering of the graph with `offsets.len() - 1` vertices whose neighbours of
    /// `j` are `indices[offsets[j]..offsets[j + 1]]` (a mesh's vertex adjacency, which is
    /// the off-diagonal pattern of its FEM matrices).
    ///
    /// # Errors
    /// [`SparseError::Shape`] for offsets that do not index `indices` or a neighbour out
    /// of range; [`SparseError::Factorization`] when METIS fails.
    pub fn of_graph(offsets: &[usize], indices: &[u32]) -> Result<Self, SparseError> {
        let n = offsets.len().saturating_sub(1);
        if offsets.first().is_some_and(|&o| o != 0)
            || offsets.windows(2).any(|w| w[0] > w[1])
            || offsets.last().is_some_and(|&o| o != indices.len())
        {
            return Err(SparseError::Shape(
                "graph offsets must rise from 0 to the number of neighbour entries".into(),
            ));
        }
        let t = Instant::now();
        let perm = crate::ordering::graph_nested_dissection(n, |j| {
            indices[offsets[j]..offsets[j + 1]]
                .iter()
                .map(|&i| i as usize)
        })?;
        Ok(Ordering {
            perm,
            seconds: t.elapsed().as_secs_f64(),
        })
    }

    /// `perm[new] = old`.
    pub fn perm(&self) -> &[usize] {
        &self.perm
    }
}

/// A METIS ordering and faer's symbolic analysis of one sparsity pattern, for numeric
/// factorizations of any matrices with that pattern (e.g. `M + tK` and `K + εM`).
/// Cloning shares the analysis.
#[derive(Clone)]
pub struct Analysis {
    perm: Arc<Vec<usize>>,
    iperm: Arc<Vec<usize>>,
    symbolic: Arc<SymbolicCholesky<usize>>,
    plan: Arc<SolvePlan>,
    /// Multiply-adds of a numeric factorization ([`Analysis::flops`]).
    flops: f64,
    /// The permuted pattern and, for each of its entries, the input entry it comes from:
    /// permuting a matrix of this pattern is then one gather of its values.
    permuted: Arc<SymbolicSparseColMat<usize>>,
    gather: Arc<Vec<usize>>,
    ordering_seconds: f64,
    symbolic_seconds: f64,
}

impl Analysis {
    /// Orders and analyses the pattern of the symmetric `a` (both triangles; values unused).
    ///
    /// # Errors
    /// [`SparseError::Factorization`] when METIS or faer fails.
    pub fn new(a: &SparseColMat<usize, f64>) -> Result<Self, SparseError> {
        let t0 = Instant::now();
        let perm = nested_dissection(a)?;
        Self::with_ordering(a, Ordering::from_parts(perm, t0.elapsed().as_secs_f64()))
    }

    /// Analyses the pattern of `a` under an ordering computed beforehand (e.g. from the
    /// mesh graph by [`Ordering::of_graph`] while the matrix was being assembled).
    ///
    /// # Errors
    /// [`SparseError::Shape`] when the ordering is not a permutation of `0..n`;
    /// [`SparseError::Factorization`] when faer fails.
    pub fn with_ordering(
        a: &SparseColMat<usize, f64>,
        ordering: Ordering,
    ) -> Result<Self, SparseError> {
        let n = a.nrows();
        let Ordering {
            perm,
            seconds: ordering_seconds,
        } = ordering;
        if perm.len() != n {
            return Err(SparseError::Shape(format!(
                "an ordering of {} vertices for a matrix of order {n}",
                perm.len()
            )));
        }
        let mut iperm = vec![usize::MAX; n];
        for (new, &old) in perm.iter().enumerate() {
            if old >= n || iperm[old] != usize::MAX {
                return Err(SparseError::Shape(format!(
                    "the ordering is not a permutation (entry {new} is {old})"
                )));
            }
            iperm[old] = new;
        }
        let (b, gather) = permute_with_map(a, &perm, &iperm);
        let t1 = Instant::now();
        // Supernode relaxation was measured not to matter here (faer's default and four
        // looser settings: numeric 3.82-3.88 s sequential, 2.60-2.95 s on 2 threads, within
        // the noise).
        let symbolic = factorize_symbolic_cholesky(
            b.symbolic(),
            Side::Lower,
            SymmetricOrdering::Identity,
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .map_err(|e| SparseError::Factorization(e.to_string()))?;
        let symbolic_seconds = t1.elapsed().as_secs_f64();
        let flops = supernodal_flops(&symbolic);
        let plan = match symbolic.raw() {
            SymbolicCholeskyRaw::Supernodal(s) => SolvePlan::new(s),
            SymbolicCholeskyRaw::Simplicial(_) => SolvePlan::sequential(0),
        };
        Ok(Analysis {
            perm: Arc::new(perm),
            iperm: Arc::new(iperm),
            symbolic: Arc::new(symbolic),
            plan: Arc::new(plan),
            flops,
            permuted: Arc::new(b.symbolic().to_owned().map_err(|_| {
                SparseError::Factorization("cannot allocate the permuted pattern".into())
            })?),
            gather: Arc::new(gather),
            ordering_seconds,
            symbolic_seconds,
        })
    }

    /// Matrix order.
    pub fn n(&self) -> usize {
        self.perm.len()
    }

    /// Non-zeros of the factor `L`.
    pub fn nnz_l(&self) -> usize {
        self.symbolic.len_val()
    }

    /// Multiply-adds of a numeric factorization, `Σ_j c_j²` over the columns `j` of `L`
    /// with `c_j` non-zeros (the usual Cholesky operation count).
    pub fn flops(&self) -> f64 {
        self.flops
    }

    /// Non-zeros of the input pattern (both triangles).
    fn nnz_a(&self) -> usize {
        self.gather.len()
    }

    /// `s · P m Pᵀ` on the analysis's own permuted pattern (no copy of it), when `m` has that
    /// pattern: the values only, for [`SparseColMatRef::new`] with [`Self::permuted_pattern`].
    /// `None` for a matrix of another pattern.
    pub fn permuted_values(&self, m: &SparseColMat<usize, f64>, s: f64) -> Option<Vec<f64>> {
        if !self.has_pattern(m) {
            return None;
        }
        Some(self.gather_values(m, |x| s * x))
    }

    /// The values of `m` (of this pattern) in the order of the permuted pattern, through `f`
    /// (a scale, or a cast to the factor's precision): one gather.
    fn gather_values<T>(&self, m: &SparseColMat<usize, f64>, f: impl Fn(f64) -> T) -> Vec<T> {
        let v = m.val();
        self.gather.iter().map(|&p| f(v[p])).collect()
    }

    /// The pattern of `P a Pᵀ` for the analysed `a` (both triangles).
    pub fn permuted_pattern(&self) -> faer::sparse::SymbolicSparseColMatRef<'_, usize> {
        (*self.permuted).as_ref()
    }

    /// Whether `m` has the input pattern of this analysis (both triangles, in the
    /// caller's numbering), checked through the permuted pattern and its gather map, so
    /// that no copy of the input pattern is kept: column `perm[c]` of `m` must hold as
    /// many entries as column `c` of the permuted pattern, and entry `q` there must come
    /// from an entry of that column in row `perm[row(q)]`. The gather map is a bijection
    /// (each input entry is gathered once), so this covers every entry of `m`.
    fn has_pattern(&self, m: &SparseColMat<usize, f64>) -> bool {
        let n = self.n();
        let s = m.symbolic();
        if m.nrows() != n || m.ncols() != n || s.col_nnz().is_some() {
            return false;
        }
        let (cp, ri) = (s.col_ptr(), s.row_idx());
        let (pcp, pri) = (self.permuted.col_ptr(), self.permuted.row_idx());
        if ri.len() != self.gather.len() {
            return false;
        }
        (0..n).all(|c| {
            let old = self.perm[c];
            let (lo, hi) = (cp[old], cp[old + 1]);
            hi - lo == pcp[c + 1] - pcp[c]
                && (pcp[c]..pcp[c + 1]).all(|q| {
                    let p = self.gather[q];
                    (lo..hi).contains(&p) && ri[p] == self.perm[pri[q]]
                })
        })
    }

    /// Numeric factorizations of `mats` (each with this pattern), **side by side**, each on
    /// one thread, when there are at least as many matrices as threads; in turn with `par`
    /// otherwise. The first result's [`FactorInfo`] carries the ordering and symbolic times.
    ///
    /// faer's parallel numeric factorization gained only 1.2-1.4x on 2 cores on the 52³
    /// cube (3.9-4.2 s sequential, 2.7-3.4 s on 2 threads), so two sequential
    /// factorizations at once finish sooner than two parallel ones in turn.
    ///
    /// # Errors
    /// [`SparseError::Shape`] for a matrix of another pattern size;
    /// [`SparseError::NotPositiveDefinite`] when a pivot is not positive.
    pub fn factor_many(
        &self,
        mats: &[&SparseColMat<usize, f64>],
        par: Par,
    ) -> Result<Vec<Factorization>, SparseError> {
        self.factor_many_with(mats, par, Precision::Double)
    }

    /// As [`Analysis::factor_many`], computing each factor in `precision`.
    ///
    /// # Errors
    /// As [`Analysis::factor_many`]; with `Single`, a matrix that is positive definite in
    /// `f64` can still fail in `f32` when its smallest eigenvalue is below `f32` rounding
    /// of its entries ([`SparseError::NotPositiveDefinite`]).
    pub fn factor_many_with(
        &self,
        mats: &[&SparseColMat<usize, f64>],
        par: Par,
        precision: Precision,
    ) -> Result<Vec<Factorization>, SparseError> {
        if !mats.iter().all(|m| self.has_pattern(m)) {
            return Err(SparseError::Shape(
                "matrices factored together need the sparsity pattern of the analysis".into(),
            ));
        }
        let width = match precision {
            Precision::Double => 8,
            Precision::Single => 4,
        };
        crate::memory::reserve(
            &format!(
                "{} Cholesky factor(s) of {} nonzeros each",
                mats.len(),
                self.symbolic.len_val()
            ),
            crate::memory::bytes_of(mats.len() as u128 * self.symbolic.len_val() as u128, width),
        )?;
        let side_by_side = mats.len() > 1 && mats.len() >= rayon::current_num_threads();
        let inner = if side_by_side { Par::Seq } else { par };
        let one = |m: &&SparseColMat<usize, f64>| {
            let t = Instant::now();
            // Permuting is one gather, straight into the precision of the factorization, on
            // the analysis's own pattern (no copy of it).
            let pattern = self.permuted_pattern();
            match precision {
                Precision::Double => {
                    let vals = self.gather_values(m, |x| x);
                    let pm = SparseColMatRef::new(pattern, &vals);
                    numeric(&self.symbolic, pm, &self.perm, inner, 0.0f64, false)
                        .map(Values::Double)
                }
                Precision::Single => {
                    let vals = self.gather_values(m, |x| x as f32);
                    let pm = SparseColMatRef::new(pattern, &vals);
                    numeric(&self.symbolic, pm, &self.perm, inner, 0.0f32, true).map(Values::Single)
                }
            }
            .map(|v| (v, t.elapsed().as_secs_f64()))
        };
        let results: Vec<Result<(Values, f64), SparseError>> = if side_by_side {
            use rayon::prelude::*;
            mats.par_iter().map(one).collect()
        } else {
            mats.iter().map(one).collect()
        };
        let nnz_l = self.symbolic.len_val();
        results
            .into_iter()
            .enumerate()
            .map(|(i, r)| {
                let (values, numeric_seconds) = r?;
                Ok(Factorization {
                    perm: self.perm.clone(),
                    iperm: self.iperm.clone(),
                    symbolic: self.symbolic.clone(),
                    values,
                    plan: self.plan.clone(),
                    scratch: Scratch::default(),
                    info: FactorInfo {
                        n: self.n(),
                        nnz_a: self.nnz_a(),
                        nnz_l,
                        ordering_seconds: if i == 0 { self.ordering_seconds } else { 0.0 },
                        symbolic_seconds: if i == 0 { self.symbolic_seconds } else { 0.0 },
                        numeric_seconds,
                        precision,
                        flops: self.flops,
                    },
                })
            })
            .collect()
    }
}

/// The inertia of a symmetric matrix: how many eigenvalues are negative, zero and positive
/// (Sylvester's law of inertia: the signs of `D` in any `A = L D Lᵀ`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Inertia {
    /// Negative pivots: eigenvalues below zero.
    pub negative: usize,
    /// Positive pivots.
    pub positive: usize,
}

impl Analysis {
    /// The inertia of the symmetric, possibly indefinite `a` (this analysis's pattern),
    /// from faer's supernodal `L D Lᵀ` without pivoting under this ordering, and the
    /// seconds it took.
    ///
    /// Used with `a = K − σM` it counts the eigenvalues of `K φ = λ M φ` below `σ` (the
    /// Sturm-sequence check of structural eigensolvers; `M` positive definite). Without
    /// pivoting the elimination can meet an exact zero pivot (a shift that sits on an
    /// eigenvalue, or a singular leading block): that is an error, and the caller moves
    /// the shift.
    ///
    /// # Errors
    /// [`SparseError::Factorization`] at a zero pivot (naming its row);
    /// [`SparseError::Shape`] for a matrix of another pattern;
    /// [`SparseError::Memory`] / [`SparseError::Factorization`] when the factor does
    /// not fit.
    pub fn inertia(
        &self,
        a: &SparseColMat<usize, f64>,
        par: Par,
    ) -> Result<(Inertia, f64), SparseError> {
        use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
        let t = Instant::now();
        if !self.has_pattern(a) {
            return Err(SparseError::Shape(
                "the matrix of an inertia count needs the sparsity pattern of the analysis".into(),
            ));
        }
        let len = self.symbolic.len_val();
        crate::memory::reserve(
            &format!("an LDLᵀ factor of {len} nonzeros (the inertia count)"),
            crate::memory::bytes_of(len as u128, 8),
        )?;
        let vals = self.gather_values(a, |x| x);
        let pm = SparseColMatRef::new(self.permuted_pattern(), &vals);
        let mut values = Vec::new();
        values.try_reserve_exact(len).map_err(|_| {
            SparseError::Factorization(format!("cannot allocate {len} factor entries"))
        })?;
        values.resize(len, 0.0f64);
        let mut mem = MemBuffer::try_new(
            self.symbolic
                .factorize_numeric_ldlt_scratch::<f64>(par, Default::default()),
        )
        .map_err(|_| {
            SparseError::Factorization("cannot allocate the factorization workspace".into())
        })?;
        let mut inertia = Inertia::default();
        on_own_threads(par, || {
            self.symbolic.factorize_numeric_ldlt(
                &mut values,
                pm,
                Side::Lower,
                LdltRegularization::default(),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            )
        })
        .map_err(|e| {
            let faer::linalg::cholesky::ldlt::factor::LdltError::ZeroPivot { index } = e;
            SparseError::Factorization(format!(
                "the LDLᵀ elimination met a zero pivot at vertex {}",
                self.perm.get(index).copied().unwrap_or(index)
            ))
        })?;
        // D sits on the diagonal of each supernode's leading block (unit L below it).
        let SymbolicCholeskyRaw::Supernodal(sn) = self.symbolic.raw() else {
            return Err(SparseError::Factorization(
                "the inertia count needs a supernodal analysis".into(),
            ));
        };
        let ldlt = faer::sparse::linalg::cholesky::supernodal::SupernodalLdltRef::new(sn, &values);
        for k in 0..sn.n_supernodes() {
            let node = ldlt.supernode(k);
            let m = node.val();
            for i in 0..m.ncols() {
                let d = m[(i, i)];
                if d < 0.0 {
                    inertia.negative += 1;
                } else {
                    inertia.positive += 1;
                }
            }
        }
        Ok((inertia, t.elapsed().as_secs_f64()))
    }
}

impl Factorization {
    /// Factors the symmetric positive definite `a` (both triangles stored).
    ///
    /// # Errors
    /// [`SparseError::NotPositiveDefinite`] when a pivot is not positive;
    /// [`SparseError::Factorization`] when faer fails (out of memory).
    pub fn new(a: &SparseColMat<usize, f64>, par: Par) -> Result<Self, SparseError> {
        let mut v = Self::new_many(&[a], par)?;
        Ok(v.remove(0))
    }

    /// Factors several matrices that share one sparsity pattern (that of `mats[0]`): one
    /// [`Analysis`], then [`Analysis::factor_many`].
    ///
    /// # Errors
    /// [`SparseError::Shape`] for an empty list or a different pattern size; as
    /// [`Factorization::new`].
    pub fn new_many(
        mats: &[&SparseColMat<usize, f64>],
        par: Par,
    ) -> Result<Vec<Self>, SparseError> {
        let Some(a) = mats.first() else {
            return Err(SparseError::Shape("no matrix to factor".into()));
        };
        Analysis::new(a)?.factor_many(mats, par)
    }

    /// Matrix order.
    pub fn n(&self) -> usize {
        self.perm.len()
    }

    fn raw(&self) -> &SymbolicSupernodalCholesky<usize> {
        match self.symbolic.raw() {
            SymbolicCholeskyRaw::Supernodal(s) => s,
            SymbolicCholeskyRaw::Simplicial(_) => {
                unreachable!("supernodal factorization is forced")
            }
        }
    }

    /// Forward substitution over `nodes`, in the precision the factor is stored in.
    fn forward_on(&self, nodes: &[usize], x: MatMut<'_, f64>, wide: bool) {
        match &self.values {
            Values::Double(v) => forward(&SupernodalLltRef::new(self.raw(), v), nodes, x, wide),
            Values::Single(v) => {
                forward_single(&SupernodalLltRef::new(self.raw(), v), nodes, x, wide)
            }
        }
    }

    /// Backward substitution over `nodes`.
    fn backward_on(&self, nodes: &[usize], x: MatMut<'_, f64>, wide: bool) {
        match &self.values {
            Values::Double(v) => backward(&SupernodalLltRef::new(self.raw(), v), nodes, x, wide),
            Values::Single(v) => {
                backward_single(&SupernodalLltRef::new(self.raw(), v), nodes, x, wide)
            }
        }
    }

    /// In the permuted space: `x <- L⁻¹ x` (forward substitution).
    ///
    /// Each supernode is processed sequentially (faer's internal parallelism costs more than
    /// it gains on these many small supernodes, measured); the two largest independent
    /// subtrees of the elimination tree run on two threads instead.
    pub fn l_solve(&self, mut x: MatMut<'_, f64>) {
        if x.row_stride() != 1 {
            // The kernels below index contiguous columns.
            let mut c = x.to_owned();
            self.l_solve(c.as_mut());
            x.copy_from(&c);
            return;
        }
        if self.rows_solves() && x.ncols() >= ROWS_MIN {
            self.by_row_blocks(x, Self::l_solve_rows);
            return;
        }
        let p = &self.plan;
        if !p.parallel {
            self.forward_on(&p.all, x, false);
            return;
        }
        let s = &self.scratch;
        let orig = s.copy_of(x.rb());
        let (mut xa, mut xb) = (s.copy_of(x.rb()), s.copy_of(x.rb()));
        rayon::join(
            || self.forward_on(&p.bins[0], xa.as_mut(), false),
            || self.forward_on(&p.bins[1], xb.as_mut(), false),
        );
        merge(x.rb_mut(), &orig, &xa, &xb, &p.row_owner, p.chain_start);
        s.give([orig, xa, xb]);
        self.forward_on(&p.chain, x, true);
    }

    /// In the permuted space: `x <- L⁻ᵀ x` (backward substitution), parallel as above.
    pub fn lt_solve(&self, mut x: MatMut<'_, f64>) {
        if x.row_stride() != 1 {
            let mut c = x.to_owned();
            self.lt_solve(c.as_mut());
            x.copy_from(&c);
            return;
        }
        if self.rows_solves() && x.ncols() >= ROWS_MIN {
            self.by_row_blocks(x, Self::lt_solve_rows);
            return;
        }
        let p = &self.plan;
        if !p.parallel {
            self.backward_on(&p.all, x, false);
            return;
        }
        self.backward_on(&p.chain, x.rb_mut(), true);
        let s = &self.scratch;
        let (mut xa, mut xb) = (s.copy_of(x.rb()), s.copy_of(x.rb()));
        rayon::join(
            || self.backward_on(&p.bins[0], xa.as_mut(), false),
            || self.backward_on(&p.bins[1], xb.as_mut(), false),
        );
        for j in 0..x.ncols() {
            let (a, b) = (xa.col_as_slice(j), xb.col_as_slice(j));
            for i in 0..p.chain_start {
                x[(i, j)] = if p.row_owner[i] == 0 { a[i] } else { b[i] };
            }
        }
        s.give([xa, xb]);
    }

    /// Whether the row-major solves ([`Factorization::l_solve_rows`]) apply: the factor
    /// is stored in `f64`.
    pub fn rows_solves(&self) -> bool {
        matches!(self.values, Values::Double(_))
    }

    /// `solve` on the columns of `x`, [`LANES`] at a time, each block copied to row-major
    /// order and back (the last padded with zero lanes).
    fn by_row_blocks(&self, mut x: MatMut<'_, f64>, solve: fn(&Self, &mut [f64])) {
        let n = x.nrows();
        let mut rows = self.scratch.take_vec(n * LANES);
        for c0 in (0..x.ncols()).step_by(LANES) {
            let w = LANES.min(x.ncols() - c0);
            pack(x.rb(), c0, w, &mut rows);
            solve(self, &mut rows);
            unpack(&rows, c0, w, x.rb_mut());
        }
        self.scratch.give_vecs([rows]);
    }

    /// The `f64` factor's values.
    fn double(&self) -> SupernodalLltRef<'_, usize, f64> {
        match &self.values {
            Values::Double(v) => SupernodalLltRef::new(self.raw(), v),
            Values::Single(_) => unreachable!("the row-major solves need the f64 factor"),
        }
    }

    /// In the permuted space, on a row-major block of [`LANES`] right-hand sides
    /// (`n × LANES`, row `i` at `x[i·LANES..]`): `x ← L⁻¹ x`. The two independent subtrees
    /// of the plan run side by side (the second on a copy whose chain rows are merged
    /// back as `x + (x_b − x_before)`), then the chain above them. `f64` factors only
    /// ([`Factorization::rows_solves`]).
    pub fn l_solve_rows(&self, x: &mut [f64]) {
        debug_assert_eq!(x.len(), self.n() * LANES);
        let l = self.double();
        let p = &self.plan;
        if !p.parallel {
            forward_rows(&l, &p.all, x, false);
            return;
        }
        let s = &self.scratch;
        let cs = p.chain_start * LANES;
        let before = s.vec_copy(&x[cs..]);
        let mut xb = s.vec_copy(x);
        rayon::join(
            || forward_rows(&l, &p.bins[0], x, false),
            || forward_rows(&l, &p.bins[1], &mut xb, false),
        );
        second_bin_rows(x, &xb, &p.row_owner, cs);
        for ((o, b), a) in x[cs..].iter_mut().zip(&xb[cs..]).zip(&before) {
            *o += b - a;
        }
        s.give_vecs([before, xb]);
        forward_rows(&l, &p.chain, x, true);
    }

    /// `x ← L⁻ᵀ x` on a row-major block, as [`Factorization::l_solve_rows`]: the chain
    /// first, then the two subtrees side by side (each writes only its own rows).
    pub fn lt_solve_rows(&self, x: &mut [f64]) {
        debug_assert_eq!(x.len(), self.n() * LANES);
        let l = self.double();
        let p = &self.plan;
        if !p.parallel {
            backward_rows(&l, &p.all, x, false);
            return;
        }
        backward_rows(&l, &p.chain, x, true);
        let s = &self.scratch;
        let cs = p.chain_start * LANES;
        let mut xb = s.vec_copy(x);
        rayon::join(
            || backward_rows(&l, &p.bins[0], x, false),
            || backward_rows(&l, &p.bins[1], &mut xb, false),
        );
        second_bin_rows(x, &xb, &p.row_owner, cs);
        s.give_vecs([xb]);
    }

    /// Row-major work vectors from the kept buffers ([`Factorization::take`]).
    pub fn take_vec(&self, len: usize) -> Vec<f64> {
        self.scratch.take_vec(len)
    }

    /// Frees the work arrays kept between solves (before a large allocation).
    pub fn release_scratch(&self) {
        self.scratch.clear()
    }

    /// Returns row-major work vectors for reuse.
    pub fn give_vecs(&self, bufs: impl IntoIterator<Item = Vec<f64>>) {
        self.scratch.give_vecs(bufs)
    }

    /// An `nrows × ncols` work array from this factorization's kept buffers (contents
    /// unspecified); [`Factorization::give`] returns it.
    pub fn take(&self, nrows: usize, ncols: usize) -> Mat<f64> {
        self.scratch.take(nrows, ncols)
    }

    /// Returns work arrays for reuse by later solves.
    pub fn give(&self, bufs: impl IntoIterator<Item = Mat<f64>>) {
        self.scratch.give(bufs)
    }
    /// Old-to-new and new-to-old index maps.
    pub fn perms(&self) -> (&[usize], &[usize]) {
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

/// After the two subtrees ran side by side on `x` and on its copy `xb`: the rows of the
/// second subtree (below the chain, row-major entries `..cs`) from `xb`.
fn second_bin_rows(x: &mut [f64], xb: &[f64], owner: &[u8], cs: usize) {
    for (i, (o, b)) in x[..cs]
        .chunks_exact_mut(LANES)
        .zip(xb[..cs].chunks_exact(LANES))
        .enumerate()
    {
        if owner[i] == 1 {
            o.copy_from_slice(b);
        }
    }
}

/// Fewest right-hand sides for the row-major solves: below it the zero lanes of the
/// padding would cost more than the row-major layout gains.
const ROWS_MIN: usize = 4;

/// `Σ_j c_j²` over the columns of a supernodal factor (NaN for a simplicial one, which is
/// never made here).
fn supernodal_flops(symbolic: &SymbolicCholesky<usize>) -> f64 {
    match symbolic.raw() {
        SymbolicCholeskyRaw::Supernodal(sn) => {
            let (b, e) = (sn.supernode_begin(), sn.supernode_end());
            (0..sn.n_supernodes())
                .map(|k| {
                    let (w, r) = (e[k] - b[k], sn.supernode(k).pattern().len());
                    (0..w).map(|i| ((w - i + r) as f64).powi(2)).sum::<f64>()
                })
                .sum()
        }
        SymbolicCholeskyRaw::Simplicial(_) => f64::NAN,
    }
}

/// Runs `f` (a numeric factorization with `par`) on a thread pool of its own that ends
/// with it, when `par` is parallel and the caller is not itself a rayon worker; in place
/// otherwise.
///
/// faer's dense kernels (the `private-gemm-x86` backend of its matrix products) give every
/// thread that runs a product a packing buffer of twice the L3 cache (33.5 MB with a 16 MiB
/// L3), kept for the thread's life; the large supernodal updates of a factorization fill
/// them. On the global pool's threads that memory would stay resident through the
/// eigensolver beside the factor and the Krylov basis (10 MiB at the peak on the 52³ cube,
/// docs/benchmarks.md); on threads that end here it goes back to the system. A rayon
/// worker (nested parallelism: factorizations side by side, one per vertex) runs `f` in
/// place: a worker waiting on another pool steals work from its own, and would nest one
/// factorization in another. Starting a pool costs well under a millisecond; if one cannot
/// be started, `f` runs in place.
pub(crate) fn on_own_threads<R: Send>(par: Par, f: impl FnOnce() -> R + Send) -> R {
    let Par::Rayon(threads) = par else {
        return f();
    };
    if rayon::current_thread_index().is_some() {
        return f();
    }
    match rayon::ThreadPoolBuilder::new()
        .num_threads(threads.get())
        .build()
    {
        Ok(pool) => pool.install(f),
        Err(_) => f(),
    }
}

/// faer's supernodal numeric LLᵀ of the permuted matrix `b`, in the precision of `T`
/// (`zero` fills the factor first; `single` says the values are `f32`, for the error).
fn numeric<T: faer::traits::ComplexField + Copy>(
    symbolic: &SymbolicCholesky<usize>,
    b: SparseColMatRef<'_, usize, T>,
    perm: &[usize],
    par: Par,
    zero: T,
    single: bool,
) -> Result<Vec<T>, SparseError> {
    let len = symbolic.len_val();
    let mut values = Vec::new();
    values
        .try_reserve_exact(len)
        .map_err(|_| SparseError::Factorization(format!("cannot allocate {len} factor entries")))?;
    values.resize(len, zero);
    let mut mem =
        MemBuffer::try_new(symbolic.factorize_numeric_llt_scratch::<T>(par, Default::default()))
            .map_err(|_| {
                SparseError::Factorization("cannot allocate the factorization workspace".into())
            })?;
    on_own_threads(par, || {
        symbolic.factorize_numeric_llt(
            &mut values,
            b,
            Side::Lower,
            LltRegularization::default(),
            par,
            MemStack::new(&mut mem),
            Default::default(),
        )
    })
    .map_err(|e| {
        let faer::linalg::solvers::LltError::NonPositivePivot { index } = e;
        // `perm[new] = old`: the failing pivot's row in the matrix's own numbering
        SparseError::NonPositivePivot {
            matrix: "the matrix".into(),
            vertex: perm.get(index).copied().unwrap_or(index),
            single,
            hint: String::new(),
        }
    })?;
    Ok(values)
}

#[cfg(test)]
mod tests;
