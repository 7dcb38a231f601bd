//! Dense products on sparse matrices: the symmetric sparse-dense product `Y = A X` from one
//! stored triangle, and `Aᵀ B`.
use super::*;

/// `y = A x` for a sparse **symmetric** `A` (both triangles stored) and a dense `x` of a
/// few columns (`n by r`).
///
/// Written here because faer's general product scatters column by column, which on a
/// METIS-permuted mass matrix took 28 ms for 8 columns on the 52³ cube (12% of an operator
/// application). Since `A = Aᵀ`, row `c` of `y` is the gather `Σ_p A[p, c] x[p, :]` over
/// column `c`: rows split across threads without conflicts, and with `x` copied to
/// row-major order each gathered row of `x` is one contiguous run of `r` values.
pub fn sym_spmm(a: SparseColMatRef<'_, usize, f64>, x: MatRef<'_, f64>, y: MatMut<'_, f64>) {
    sym_spmm_with(a, x, y, &mut Vec::new(), &mut Vec::new());
}

/// [`sym_spmm`] with its two row-major work arrays passed in (resized as needed), for
/// callers that make many products.
pub fn sym_spmm_with(
    a: SparseColMatRef<'_, usize, f64>,
    x: MatRef<'_, f64>,
    mut y: MatMut<'_, f64>,
    xr: &mut Vec<f64>,
    yr: &mut Vec<f64>,
) {
    let (n, r) = (x.nrows(), x.ncols());
    debug_assert_eq!((a.nrows(), a.ncols()), (n, n));
    debug_assert_eq!((y.nrows(), y.ncols()), (n, r));
    if r == 0 || n == 0 {
        return;
    }
    xr.resize(n * r, 0.0);
    yr.resize(n * r, 0.0);
    for j in 0..r {
        match x.col(j).try_as_col_major() {
            Some(col) => {
                for (i, &v) in col.as_slice().iter().enumerate() {
                    xr[i * r + j] = v;
                }
            }
            None => {
                for i in 0..n {
                    xr[i * r + j] = x[(i, j)];
                }
            }
        }
    }
    sym_spmm_rows(a, xr, r, yr);
    for j in 0..r {
        match y.rb_mut().col_mut(j).try_as_col_major_mut() {
            Some(col) => {
                for (i, o) in col.as_slice_mut().iter_mut().enumerate() {
                    *o = yr[i * r + j];
                }
            }
            None => {
                for i in 0..n {
                    y[(i, j)] = yr[i * r + j];
                }
            }
        }
    }
}

/// [`sym_spmm`] on row-major blocks: `x` and `y` are `n × r` with row `i` at
/// `[i·r .. (i + 1)·r]`; `y` is overwritten.
pub fn sym_spmm_rows(a: SparseColMatRef<'_, usize, f64>, xr: &[f64], r: usize, yr: &mut [f64]) {
    use rayon::prelude::*;
    let n = a.nrows();
    debug_assert_eq!((xr.len(), yr.len()), (n * r, n * r));
    if r == 0 || n == 0 {
        return;
    }
    let s = a.symbolic();
    let (cp, ri, v) = (s.col_ptr(), s.row_idx(), a.val());
    const ROWS: usize = 2048;
    yr.par_chunks_mut(ROWS * r)
        .enumerate()
        .for_each(|(ci, out)| gather_rows(cp, ri, v, xr, r, ci * ROWS, out));
}

/// Rows `first..` of `y = A x` (row-major, `r` lanes) as gathers over the columns of the
/// symmetric `A` (multiversioned: the lane loops vectorize with AVX2 or AVX-512).
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl", "x86_64+avx2+fma"))]
fn gather_rows(
    cp: &[usize],
    ri: &[usize],
    v: &[f64],
    xr: &[f64],
    r: usize,
    first: usize,
    out: &mut [f64],
) {
    for (i, acc) in out.chunks_exact_mut(r).enumerate() {
        acc.fill(0.0);
        let c = first + i;
        for p in cp[c]..cp[c + 1] {
            let (val, src) = (v[p], &xr[ri[p] * r..ri[p] * r + r]);
            for (a, b) in acc.iter_mut().zip(src) {
                *a += val * b;
            }
        }
    }
}

/// `c = aᵀ b` (dense).
pub fn gemm_tn(a: MatRef<'_, f64>, b: MatRef<'_, f64>, par: Par) -> Mat<f64> {
    let mut c = Mat::<f64>::zeros(a.ncols(), b.ncols());
    matmul(c.as_mut(), Accum::Replace, a.transpose(), b, 1.0, par);
    c
}
