//! Thick-restart block Lanczos for the largest eigenvalues of the symmetric operator
//! `A = L⁻¹ (P M Pᵀ) L⁻ᵀ`, `P (K − σM) Pᵀ = L Lᵀ`. Its eigenvalues are `μ = 1/(λ − σ)`,
//! so its largest are the `λ` nearest above `σ`; eigenvectors map back by `φ = Pᵀ L⁻ᵀ y`.
//!
//! Written here because no Rust crate does sparse generalized shift-invert (linfa-linalg's lobpcg has no B matrix, arpack-ng's wrapper is complex non-symmetric only), and
//! faer's Krylov–Schur reorthogonalizes one column at a time. Here each step applies the
//! operator to a block of `b` vectors at once (multi-right-hand-side triangular solves) and
//! reorthogonalizes the block against the whole basis with two matrix products (block
//! classical Gram–Schmidt, twice), so nearly all the work is gemm or blocked solves.
//!
//! With full reorthogonalization `A V = V H + Q R Eᵀ` holds for the basis `V` (`n by m`),
//! the projected matrix `H = Vᵀ A V` (kept explicitly, so the arrow shape after a restart
//! needs no special case), the next block `Q` and its coupling `R`. The residual of the
//! Ritz pair `(θ, V y)` is `‖R (Eᵀ y)‖`. A restart keeps the best `p` Ritz vectors
//! (`V ← V Y_p`, `H ← diag θ_p`) and continues from `Q`.
use faer::linalg::matmul::matmul;
use faer::reborrow::*;
use faer::{Accum, Mat, MatMut, MatRef, Par, Side};

use crate::SpectrumError;
use spdeshape_sparse::products::{gemm_tn, sym_spmm, sym_spmm_rows};
use spdeshape_sparse::{pack, unpack, Factorization, LANES};

/// What the iteration did.
#[derive(Clone, Debug)]
pub(crate) struct LanczosOut {
    pub theta: Vec<f64>,
    /// `n by k` Ritz vectors of `A` (permuted space), in the basis's own storage.
    pub y: Columns,
    pub restarts: usize,
    pub block_applications: usize,
    pub converged: bool,
    /// The `(k+1)`-th largest Ritz value of the last Rayleigh–Ritz step (`0` when the
    /// basis held only `k`): by interlacing a lower bound of `μ_{k+1}`, so `σ + 1/θ` is
    /// an upper bound of the next eigenvalue `λ_{k+1}` of the pencil.
    pub next_theta: f64,
    /// Seconds in operator applications, block orthogonalization and in-block QR.
    pub t_apply: f64,
    pub t_orth: f64,
    pub t_qr: f64,
    /// Seconds in Rayleigh–Ritz steps, restarts (`V Y_p`) and the Ritz vectors' extraction.
    pub t_ritz: f64,
    /// Multiply-adds ×2 and bytes of the basis read by the full reorthogonalization passes.
    pub orth_flops: f64,
    pub orth_bytes: f64,
}

/// `nrows × ncols` column-major values in a plain `Vec`: the Krylov basis, and the Ritz
/// vectors formed in its first columns. faer's `Mat` cannot hand back the columns it no
/// longer needs; a `Vec` shrinks in place (`realloc` of a large block is `mremap` on Linux),
/// so the `n × k` Ritz vectors need no second array beside the `n × m` basis (57 MiB at the
/// eigensolve's peak on the 52³ cube, docs/benchmarks.md).
#[derive(Clone, Debug, Default)]
pub(crate) struct Columns {
    data: Vec<f64>,
    nrows: usize,
    ncols: usize,
}

impl Columns {
    /// Zeros (`calloc`: pages are touched only as columns are written).
    pub fn zeros(nrows: usize, ncols: usize) -> Self {
        Self {
            data: vec![0.0; nrows * ncols],
            nrows,
            ncols,
        }
    }

    pub fn nrows(&self) -> usize {
        self.nrows
    }

    pub fn ncols(&self) -> usize {
        self.ncols
    }

    pub fn as_ref(&self) -> MatRef<'_, f64> {
        MatRef::from_column_major_slice(&self.data, self.nrows, self.ncols)
    }

    pub fn as_mut(&mut self) -> MatMut<'_, f64> {
        MatMut::from_column_major_slice_mut(&mut self.data, self.nrows, self.ncols)
    }

    /// Column `j` as a slice.
    fn col_mut(&mut self, j: usize) -> &mut [f64] {
        &mut self.data[j * self.nrows..(j + 1) * self.nrows]
    }

    /// Keeps the first `ncols` columns and gives the memory of the others back.
    pub fn truncate_cols(&mut self, ncols: usize) {
        self.ncols = self.ncols.min(ncols);
        self.data.truncate(self.nrows * self.ncols);
        self.data.shrink_to_fit();
    }
}

/// The seeded generator of start vectors (ChaCha8, as everywhere in spdeshape).
pub(crate) type Rng = rand_chacha::ChaCha8Rng;

/// A uniform number in `[-1, 1)`.
fn uniform(rng: &mut Rng) -> f64 {
    use rand::Rng as _;
    rng.random::<f64>() * 2.0 - 1.0
}

pub(crate) struct Operator<'a> {
    pub factor: &'a Factorization,
    /// `P M Pᵀ` (symmetric, both triangles).
    pub mass: faer::sparse::SparseColMatRef<'a, usize, f64>,
    pub par: Par,
}

impl Operator<'_> {
    /// `w = L⁻¹ Mp L⁻ᵀ x` (the solves parallelize internally over the elimination tree),
    /// with `t` (the shape of `x`) as work space. A block of [`LANES`] columns stays in
    /// row-major order from the first solve to the last (`rows`: two `n × LANES` work
    /// vectors).
    fn apply(
        &self,
        x: MatRef<'_, f64>,
        mut t: MatMut<'_, f64>,
        mut w: MatMut<'_, f64>,
        rows: &mut [Vec<f64>; 2],
    ) {
        if x.ncols() == LANES && self.factor.rows_solves() {
            let [a, b] = rows;
            pack(x, 0, LANES, a);
            self.factor.lt_solve_rows(a);
            sym_spmm_rows(self.mass, a, LANES, b);
            self.factor.l_solve_rows(b);
            unpack(b, 0, LANES, w);
            return;
        }
        t.copy_from(x);
        self.factor.lt_solve(t.rb_mut());
        sym_spmm(self.mass, t.rb(), w.rb_mut());
        self.factor.l_solve(w);
    }
}

/// Orthogonalizes the columns of `w` against `v` and returns the coefficients `vᵀ w_in`.
///
/// First the last `local` columns of `v` (the current and previous blocks, which carry
/// nearly all of a Lanczos vector's components) are projected out cheaply; then one pass
/// against all of `v`. A second full pass follows only when that pass removed more than 30%
/// of some column's norm (the Daniel–Gragg–Kaufman–Stewart criterion), so orthogonality is
/// kept to working precision while usually paying for a single full pass.
fn orthogonalize(
    v: MatRef<'_, f64>,
    mut w: MatMut<'_, f64>,
    local: usize,
    par: Par,
    passes: &mut usize,
) -> Mat<f64> {
    let norms =
        |w: MatRef<'_, f64>| -> Vec<f64> { (0..w.ncols()).map(|j| w.col(j).norm_l2()).collect() };
    let m = v.ncols();
    let local = local.min(m);
    let vl = v.subcols(m - local, local);
    let cl = gemm_tn(vl, w.rb(), par);
    matmul(w.rb_mut(), Accum::Add, vl, cl.as_ref(), -1.0, par);
    let before = norms(w.rb());
    let mut c = gemm_tn(v, w.rb(), par);
    matmul(w.rb_mut(), Accum::Add, v, c.as_ref(), -1.0, par);
    for i in 0..local {
        for j in 0..c.ncols() {
            c[(m - local + i, j)] += cl[(i, j)];
        }
    }
    let after = norms(w.rb());
    *passes += 1;
    if before.iter().zip(&after).all(|(b, a)| *a > 0.7 * b) {
        return c;
    }
    *passes += 1;
    let c2 = gemm_tn(v, w.rb(), par);
    matmul(w.rb_mut(), Accum::Add, v, c2.as_ref(), -1.0, par);
    c += &c2;
    c
}

/// Removes from column `j` of `w` its components along columns `0..j` (orthonormal), as two
/// matrix–vector products; returns the coefficients (`j by 1`).
fn project_out_previous(mut w: MatMut<'_, f64>, j: usize) -> Mat<f64> {
    let (done, mut rest) = w.rb_mut().split_at_col_mut(j);
    let mut col = rest.rb_mut().subcols_mut(0, 1);
    let d = gemm_tn(done.rb(), col.rb(), Par::Seq);
    matmul(
        col.rb_mut(),
        Accum::Add,
        done.rb(),
        d.as_ref(),
        -1.0,
        Par::Seq,
    );
    d
}

/// Orthonormalizes the block `w` in place (against `v` already done); returns `R` with
/// `w_in = Q R`. Columns that have collapsed (rank deficiency, invariant subspace found) are
/// replaced by random directions orthogonal to `v` and the rest, with a zero row in `R`.
fn block_qr(
    v: MatRef<'_, f64>,
    mut w: MatMut<'_, f64>,
    scale: f64,
    rng: &mut Rng,
    par: Par,
) -> Mat<f64> {
    let b = w.ncols();
    let n = w.nrows();
    let mut r = Mat::<f64>::zeros(b, b);
    // Classical Gram–Schmidt of each column against the ones before it, twice, as two
    // matrix–vector products per pass (vectorized), then column-wise normalization.
    for j in 0..b {
        for _pass in 0..2 {
            let d = project_out_previous(w.rb_mut(), j);
            for i in 0..j {
                r[(i, j)] += d[(i, 0)];
            }
        }
        let nrm = w.rb().col(j).norm_l2();
        if nrm > 1e-12 * scale.max(f64::MIN_POSITIVE) {
            r[(j, j)] = nrm;
            let inv = 1.0 / nrm;
            w.rb_mut().col_mut(j).iter_mut().for_each(|x| *x *= inv);
        } else {
            // Replace by a random direction orthogonal to v and to the columns before it.
            for i in 0..b {
                r[(j, i)] = 0.0;
            }
            for k in 0..n {
                w[(k, j)] = uniform(rng);
            }
            for _ in 0..2 {
                let mut col = w.rb_mut().subcols_mut(j, 1);
                let c = gemm_tn(v, col.rb(), par);
                matmul(col.rb_mut(), Accum::Add, v, c.as_ref(), -1.0, par);
                project_out_previous(w.rb_mut(), j);
            }
            let nrm = w.rb().col(j).norm_l2();
            let inv = 1.0 / nrm;
            w.rb_mut().col_mut(j).iter_mut().for_each(|x| *x *= inv);
        }
    }
    r
}

/// `v[:, ..p] ← v y` in place for `y` of `v.ncols() × p` (`p <= v.ncols()`), by blocks of
/// rows on two threads: a restart then needs `2 × ROWS × p` entries beside the basis
/// instead of a second `n × p` array (125 MB at 156k vertices and `p = 100`, which set the
/// eigensolve's peak memory).
fn combine_in_place(v: MatMut<'_, f64>, y: MatRef<'_, f64>) {
    const ROWS: usize = 2048;
    let (m, p) = (v.ncols(), y.ncols());
    debug_assert!(y.nrows() == m && p <= m);
    let rows = |mut v: MatMut<'_, f64>| {
        let mut tmp = Mat::<f64>::zeros(ROWS.min(v.nrows()), p);
        let mut r0 = 0;
        while r0 < v.nrows() {
            let h = ROWS.min(v.nrows() - r0);
            let mut t = tmp.as_mut().subrows_mut(0, h);
            matmul(
                t.rb_mut(),
                Accum::Replace,
                v.rb().subrows(r0, h),
                y,
                1.0,
                Par::Seq,
            );
            v.rb_mut().submatrix_mut(r0, 0, h, p).copy_from(t.rb());
            r0 += h;
        }
    };
    let half = v.nrows() / 2;
    let (a, b) = v.split_at_row_mut(half);
    rayon::join(|| rows(a), || rows(b));
}

/// Parameters of the iteration.
pub(crate) struct LanczosParams {
    pub k: usize,
    pub block: usize,
    pub basis: usize,
    pub tol: f64,
    pub max_restarts: usize,
    pub seed: u64,
}

/// The columns of `y` orthonormalized (block classical Gram–Schmidt, twice); collapsed
/// columns become random directions orthogonal to the rest.
pub(crate) fn orthonormalize(mut y: Mat<f64>, par: Par) -> Mat<f64> {
    let mut rng = <Rng as rand::SeedableRng>::seed_from_u64(0);
    let empty = Mat::<f64>::zeros(y.nrows(), 0);
    let scale = (0..y.ncols())
        .map(|j| y.col(j).norm_l2())
        .fold(0.0, f64::max);
    block_qr(empty.as_ref(), y.as_mut(), scale, &mut rng, par);
    y
}

/// `w ← w − Y (Yᵀ w)`, twice, for orthonormal `y` (no-op when `y` has no columns).
fn deflate(y: MatRef<'_, f64>, mut w: MatMut<'_, f64>, par: Par) {
    if y.ncols() == 0 {
        return;
    }
    for _ in 0..2 {
        let c = gemm_tn(y, w.rb(), par);
        matmul(w.rb_mut(), Accum::Add, y, c.as_ref(), -1.0, par);
    }
}

/// Runs thick-restart block Lanczos; `progress(converged, wanted)` is called after each
/// Rayleigh–Ritz step. `locked` (`n by j`, orthonormal, possibly empty) holds eigenvectors
/// already found: every block is kept orthogonal to them, so the iteration finds the next
/// ones (deflation).
pub(crate) fn run(
    op: &Operator<'_>,
    p: &LanczosParams,
    locked: MatRef<'_, f64>,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<LanczosOut, SpectrumError> {
    let n = op.factor.n();
    let b = p.block;
    let m = p.basis;
    let k = p.k;
    let par = op.par;
    let mut rng = <Rng as rand::SeedableRng>::seed_from_u64(p.seed);
    let mut v = Columns::zeros(n, m + b);
    let mut h = Mat::<f64>::zeros(m + b, m + b);
    for j in 0..b {
        for x in v.col_mut(j) {
            *x = uniform(&mut rng);
        }
    }
    deflate(locked, v.as_mut().subcols_mut(0, b), par);
    {
        let empty = Mat::<f64>::zeros(n, 0);
        block_qr(
            empty.as_ref(),
            v.as_mut().subcols_mut(0, b),
            1.0,
            &mut rng,
            par,
        );
    }
    let mut cur = 0usize; // columns whose images are in H
    let mut out = LanczosOut {
        theta: Vec::new(),
        y: Columns::default(),
        restarts: 0,
        block_applications: 0,
        converged: false,
        next_theta: 0.0,
        t_apply: 0.0,
        t_orth: 0.0,
        t_qr: 0.0,
        t_ritz: 0.0,
        orth_flops: 0.0,
        orth_bytes: 0.0,
    };
    let mut scale = 0.0f64;
    // The operator's work arrays, made once for the whole run (docs/benchmarks.md: fresh
    // `n × b` arrays per block cost more in page faults than the products on them).
    let mut w = op.factor.take(n, b);
    let by_rows = b == LANES && op.factor.rows_solves();
    let mut t_work = if by_rows {
        Mat::new() // the row-major path needs no column-major copy
    } else {
        op.factor.take(n, b)
    };
    let mut rows = if by_rows {
        [op.factor.take_vec(n * LANES), op.factor.take_vec(n * LANES)]
    } else {
        [Vec::new(), Vec::new()]
    };
    let result = loop {
        while cur + b <= m {
            let t = std::time::Instant::now();
            op.apply(
                v.as_ref().subcols(cur, b),
                t_work.as_mut(),
                w.as_mut(),
                &mut rows,
            );
            out.t_apply += t.elapsed().as_secs_f64();
            out.block_applications += 1;
            let t = std::time::Instant::now();
            deflate(locked, w.as_mut(), par);
            let basis = v.as_ref().subcols(0, cur + b);
            let mut passes = 0;
            let c = orthogonalize(basis, w.as_mut(), 2 * b, par, &mut passes);
            // Each full pass is two n × (cur + b) × b products, reading the basis twice.
            out.orth_flops += passes as f64 * 4.0 * (n * (cur + b) * b) as f64;
            out.orth_bytes += passes as f64 * 16.0 * (n * (cur + b)) as f64;
            out.t_orth += t.elapsed().as_secs_f64();
            for i in 0..cur + b {
                for j in 0..b {
                    h[(i, cur + j)] = c[(i, j)];
                    h[(cur + j, i)] = c[(i, j)];
                }
            }
            // Symmetrize the diagonal block.
            for i in 0..b {
                for j in 0..i {
                    let s = 0.5 * (h[(cur + i, cur + j)] + h[(cur + j, cur + i)]);
                    h[(cur + i, cur + j)] = s;
                    h[(cur + j, cur + i)] = s;
                }
            }
            for i in 0..b {
                scale = scale.max(h[(cur + i, cur + i)].abs());
            }
            let t = std::time::Instant::now();
            let r = block_qr(basis, w.as_mut(), scale, &mut rng, par);
            out.t_qr += t.elapsed().as_secs_f64();
            v.as_mut().subcols_mut(cur + b, b).copy_from(w.as_ref());
            for i in 0..b {
                for j in 0..b {
                    h[(cur + b + i, cur + j)] = r[(i, j)];
                    h[(cur + j, cur + b + i)] = r[(i, j)];
                }
            }
            cur += b;
        }
        // Rayleigh–Ritz on the current basis H[0..ms, 0..ms] (ms <= m after a restart).
        let t_ritz = std::time::Instant::now();
        let ms = cur;
        let hm = h.as_ref().submatrix(0, 0, ms, ms).to_owned();
        let eig = hm.self_adjoint_eigen(Side::Lower).map_err(|_| {
            SpectrumError::NoConvergence(
                "the projected (Rayleigh-Ritz) eigenproblem did not converge".into(),
            )
        })?;
        let s = eig.S().column_vector();
        let u = eig.U();
        // Descending order of θ.
        let order: Vec<usize> = (0..ms).rev().collect();
        let r = h.as_ref().submatrix(ms, ms - b, b, b).to_owned();
        let mut done = 0;
        for &i in order.iter().take(k) {
            let y_last = u.submatrix(ms - b, i, b, 1);
            let mut ry = Mat::<f64>::zeros(b, 1);
            matmul(ry.as_mut(), Accum::Replace, r.as_ref(), y_last, 1.0, par);
            let nrm = (0..b).map(|q| ry[(q, 0)] * ry[(q, 0)]).sum::<f64>().sqrt();
            if nrm <= p.tol * s[i].abs() {
                done += 1;
            }
        }
        progress(done, k);
        let converged = done == k;
        if converged || out.restarts >= p.max_restarts {
            // The work arrays go before the n × k Ritz vectors are made beside the basis:
            // that moment sets the eigensolve's peak memory.
            (w, t_work, rows) = (Mat::new(), Mat::new(), [Vec::new(), Vec::new()]);
            op.factor.release_scratch();
            let mut ysel = Mat::<f64>::zeros(ms, k);
            for (c, &i) in order.iter().take(k).enumerate() {
                ysel.as_mut().col_mut(c).copy_from(u.col(i));
            }
            // V[:, ..k] ← V[:, ..ms] Y_k in place; the rest of the basis goes back.
            combine_in_place(v.as_mut().subcols_mut(0, ms), ysel.as_ref());
            v.truncate_cols(k);
            out.theta = order.iter().take(k).map(|&i| s[i]).collect();
            out.next_theta = order.get(k).map_or(0.0, |&i| s[i]);
            out.y = v;
            out.converged = converged;
            out.t_ritz += t_ritz.elapsed().as_secs_f64();
            break Ok(out);
        }
        // Thick restart: keep the best `keep` Ritz vectors, leaving room for a whole number
        // of blocks.
        let target = ((m + k) / 2).min(m - 2 * b);
        let keep = m - b * (m - target).div_ceil(b);
        let mut ysel = Mat::<f64>::zeros(ms, keep);
        for (c, &i) in order.iter().take(keep).enumerate() {
            ysel.as_mut().col_mut(c).copy_from(u.col(i));
        }
        // V[:, ..keep] ← V[:, ..ms] Y_keep in place, then the next block beside it.
        combine_in_place(v.as_mut().subcols_mut(0, ms), ysel.as_ref());
        {
            let (mut head, tail) = v.as_mut().split_at_col_mut(ms);
            head.rb_mut()
                .subcols_mut(keep, b)
                .copy_from(tail.rb().subcols(0, b));
        }
        // Coupling of the next block to the kept vectors: R (Eᵀ Y_keep).
        let mut coup = Mat::<f64>::zeros(b, keep);
        matmul(
            coup.as_mut(),
            Accum::Replace,
            r.as_ref(),
            ysel.as_ref().subrows(ms - b, b),
            1.0,
            par,
        );
        h.fill(0.0);
        for (c, &i) in order.iter().take(keep).enumerate() {
            h[(c, c)] = s[i];
        }
        for i in 0..b {
            for j in 0..keep {
                h[(keep + i, j)] = coup[(i, j)];
                h[(j, keep + i)] = coup[(i, j)];
            }
        }
        cur = keep;
        out.restarts += 1;
        out.t_ritz += t_ritz.elapsed().as_secs_f64();
    };
    op.factor
        .give([w, t_work].into_iter().filter(|m| m.nrows() > 0));
    op.factor
        .give_vecs(rows.into_iter().filter(|v| !v.is_empty()));
    result
}
