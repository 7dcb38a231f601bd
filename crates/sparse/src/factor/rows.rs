//! The `f64` supernodal triangular solves on row-major blocks of [`LANES`] right-hand
//! sides: row `i` of a block is `x[i·LANES .. (i + 1)·LANES]`, one 64-byte cache line.
//!
//! Each factor entry `L[i, c]` is read once per block and used in `LANES` multiply-adds on
//! row `i`, so a sweep streams the factor once and touches one line per row it updates.
//! With the block column-major (as faer's kernels take it) the gathers and scatters of a
//! supernode's pattern rows touch `LANES` lines per row, and the sweeps ran at 18 % of the
//! machine's read bandwidth on a gray-matter mesh (docs/benchmarks.md, "Where the time
//! goes"). faer has no sparse triangular solve for row-major blocks, hence these kernels;
//! only the widest supernodes (on the chain above the two parallel subtrees) go to faer's
//! dense `trsm` and `gemm` on two threads, on row-major views.
//!
//! The arithmetic is plain multiply and subtract (no fused multiply-add), so that every
//! instruction set gives the same bits.
use super::*;

/// Right-hand sides per row-major block: 8 `f64`, one cache line per row.
pub const LANES: usize = 8;

/// `x_c ← x_c / L[c, c]`, then `x_i ← x_i − L[i, c] x_c` for the rows below `c`, for each
/// column `c` of one supernode (columns `start..start + size`, rows below them `pat`).
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl", "x86_64+avx2+fma"))]
fn forward_node<'a>(ls: MatRef<'a, f64>, start: usize, pat: &[usize], x: &mut [f64]) {
    const W: usize = LANES;
    let size = ls.ncols();
    let end = start + size;
    let (head, tail) = x.split_at_mut(end * W);
    let xs = &mut head[start * W..];
    for c in 0..size {
        let col = col_slice(ls, c);
        let (done, below) = xs.split_at_mut((c + 1) * W);
        let xc: &mut [f64; W] = (&mut done[c * W..]).try_into().expect("one row");
        let d = col[c];
        for v in xc.iter_mut() {
            *v /= d;
        }
        let v = *xc;
        for (row, &a) in below.chunks_exact_mut(W).zip(&col[c + 1..size]) {
            for q in 0..W {
                row[q] -= a * v[q];
            }
        }
        for (&i, &a) in pat.iter().zip(&col[size..]) {
            let o = (i - end) * W;
            let row: &mut [f64; W] = (&mut tail[o..o + W]).try_into().expect("one row");
            for q in 0..W {
                row[q] -= a * v[q];
            }
        }
    }
}

/// `x_c ← (x_c − Σ_{i > c} L[i, c] x_i) / L[c, c]` for each column `c` of one supernode,
/// last first (the rows below are final). Two partial sums per lane, so that the sums
/// do not wait on one another.
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl", "x86_64+avx2+fma"))]
fn backward_node<'a>(ls: MatRef<'a, f64>, start: usize, pat: &[usize], x: &mut [f64]) {
    const W: usize = LANES;
    let size = ls.ncols();
    let end = start + size;
    let (head, tail) = x.split_at_mut(end * W);
    let xs = &mut head[start * W..];
    for c in (0..size).rev() {
        let col = col_slice(ls, c);
        let mut s0 = [0.0f64; W];
        let mut s1 = [0.0f64; W];
        let cp = &col[size..];
        let (pi, pa) = (pat.chunks_exact(2), cp.chunks_exact(2));
        let (ri, ra) = (pi.remainder(), pa.remainder());
        for (i, a) in pi.zip(pa) {
            let (o0, o1) = ((i[0] - end) * W, (i[1] - end) * W);
            let r0: &[f64; W] = tail[o0..o0 + W].try_into().expect("one row");
            let r1: &[f64; W] = tail[o1..o1 + W].try_into().expect("one row");
            for q in 0..W {
                s0[q] += a[0] * r0[q];
                s1[q] += a[1] * r1[q];
            }
        }
        for (&i, &a) in ri.iter().zip(ra) {
            let o = (i - end) * W;
            let r: &[f64; W] = tail[o..o + W].try_into().expect("one row");
            for q in 0..W {
                s0[q] += a * r[q];
            }
        }
        let (done, below) = xs.split_at_mut((c + 1) * W);
        let ct = &col[c + 1..size];
        let (bi, ba) = (below.chunks_exact(2 * W), ct.chunks_exact(2));
        let (br, bra) = (bi.remainder(), ba.remainder());
        for (rows, a) in bi.zip(ba) {
            for q in 0..W {
                s0[q] += a[0] * rows[q];
                s1[q] += a[1] * rows[W + q];
            }
        }
        for (row, &a) in br.chunks_exact(W).zip(bra) {
            for q in 0..W {
                s0[q] += a * row[q];
            }
        }
        let xc = &mut done[c * W..];
        let d = col[c];
        for q in 0..W {
            xc[q] = (xc[q] - (s0[q] + s1[q])) / d;
        }
    }
}

/// [`forward_node`] with faer's `trsm` and `gemm` on both threads (the widest supernodes).
fn forward_node_wide(
    ls: MatRef<'_, f64>,
    start: usize,
    pat: &[usize],
    x: &mut [f64],
    tmp: &mut Vec<f64>,
    par: Par,
) {
    const W: usize = LANES;
    let size = ls.ncols();
    let end = start + size;
    let (top, bot) = ls.split_at_row(size);
    let (head, tail) = x.split_at_mut(end * W);
    let mut xt = MatMut::from_row_major_slice_mut(&mut head[start * W..], size, W);
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(top, xt.rb_mut(), par);
    if pat.is_empty() {
        return;
    }
    tmp.clear();
    tmp.resize(pat.len() * W, 0.0);
    let t = MatMut::from_row_major_slice_mut(&mut tmp[..], pat.len(), W);
    matmul(t, Accum::Replace, bot, xt.rb(), 1.0, par);
    for (&i, u) in pat.iter().zip(tmp.chunks_exact(W)) {
        let o = (i - end) * W;
        for (r, v) in tail[o..o + W].iter_mut().zip(u) {
            *r -= v;
        }
    }
}

/// [`backward_node`] with faer's `gemm` and `trsm` on both threads.
fn backward_node_wide(
    ls: MatRef<'_, f64>,
    start: usize,
    pat: &[usize],
    x: &mut [f64],
    tmp: &mut Vec<f64>,
    par: Par,
) {
    const W: usize = LANES;
    let size = ls.ncols();
    let end = start + size;
    let (top, bot) = ls.split_at_row(size);
    let (head, tail) = x.split_at_mut(end * W);
    let mut xt = MatMut::from_row_major_slice_mut(&mut head[start * W..], size, W);
    if !pat.is_empty() {
        tmp.clear();
        for &i in pat {
            let o = (i - end) * W;
            tmp.extend_from_slice(&tail[o..o + W]);
        }
        let t = MatRef::from_row_major_slice(&tmp[..], pat.len(), W);
        matmul(xt.rb_mut(), Accum::Add, bot.transpose(), t, -1.0, par);
    }
    faer::linalg::triangular_solve::solve_upper_triangular_in_place(top.transpose(), xt, par);
}

/// Forward substitution `x ← L⁻¹ x` over `nodes` (ascending) on a row-major block
/// (`n × LANES`); `wide` lets the widest supernodes use both threads.
pub(super) fn forward_rows(
    l: &SupernodalLltRef<'_, usize, f64>,
    nodes: &[usize],
    x: &mut [f64],
    wide: bool,
) {
    let mut tmp = Vec::new();
    for &k in nodes {
        let sn = l.supernode(k);
        let ls = sn.val();
        match par_for(wide, ls.nrows(), ls.ncols()) {
            Par::Seq => forward_node(ls, sn.start(), sn.pattern(), x),
            par => forward_node_wide(ls, sn.start(), sn.pattern(), x, &mut tmp, par),
        }
    }
}

/// Backward substitution `x ← L⁻ᵀ x` over `nodes` (visited in descending order) on a
/// row-major block, as [`forward_rows`].
pub(super) fn backward_rows(
    l: &SupernodalLltRef<'_, usize, f64>,
    nodes: &[usize],
    x: &mut [f64],
    wide: bool,
) {
    let mut tmp = Vec::new();
    for &k in nodes.iter().rev() {
        let sn = l.supernode(k);
        let ls = sn.val();
        match par_for(wide, ls.nrows(), ls.ncols()) {
            Par::Seq => backward_node(ls, sn.start(), sn.pattern(), x),
            par => backward_node_wide(ls, sn.start(), sn.pattern(), x, &mut tmp, par),
        }
    }
}

/// Columns `c0..c0 + w` of `x` (`w <= LANES`) into the row-major block `rows`, the lanes
/// beyond `w` zero.
pub fn pack(x: MatRef<'_, f64>, c0: usize, w: usize, rows: &mut [f64]) {
    let n = x.nrows();
    debug_assert_eq!(rows.len(), n * LANES);
    if w < LANES {
        rows.fill(0.0);
    }
    for j in 0..w {
        match x.col(c0 + j).try_as_col_major() {
            Some(col) => {
                for (r, &v) in rows.chunks_exact_mut(LANES).zip(col.as_slice()) {
                    r[j] = v;
                }
            }
            None => {
                for (i, r) in rows.chunks_exact_mut(LANES).enumerate() {
                    r[j] = x[(i, c0 + j)];
                }
            }
        }
    }
}

/// The first `w` lanes of the row-major block `rows` into columns `c0..c0 + w` of `x`.
pub fn unpack(rows: &[f64], c0: usize, w: usize, mut x: MatMut<'_, f64>) {
    for j in 0..w {
        match x.rb_mut().col_mut(c0 + j).try_as_col_major_mut() {
            Some(col) => {
                for (o, r) in col.as_slice_mut().iter_mut().zip(rows.chunks_exact(LANES)) {
                    *o = r[j];
                }
            }
            None => {
                for (i, r) in rows.chunks_exact(LANES).enumerate() {
                    x[(i, c0 + j)] = r[j];
                }
            }
        }
    }
}
