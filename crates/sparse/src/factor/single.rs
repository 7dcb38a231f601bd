//! Kernels that apply an `f32` factor in `f64` arithmetic (multiversioned for AVX2 and
//! AVX-512 at run time): dots and axpys, and the forward and backward sweeps, including the
//! panel kernels that use both threads on the widest supernodes. faer has no
//! mixed-precision products, hence these.
use super::*;

/// Column `c` of a supernode's `f32` block (faer stores the columns contiguously).
pub(super) fn column<'a>(ls: MatRef<'a, f32>, c: usize) -> &'a [f32] {
    ls.col(c)
        .try_as_col_major()
        .expect("supernode columns are contiguous")
        .as_slice()
}

/// The largest `f(supernode)` over `nodes` (buffer sizes of the `f32` kernels).
pub(super) fn max_over(
    l: &SupernodalLltRef<'_, usize, f32>,
    nodes: &[usize],
    f: impl Fn(faer::sparse::linalg::cholesky::supernodal::SupernodeRef<'_, usize, f32>) -> usize,
) -> usize {
    nodes.iter().map(|&k| f(l.supernode(k))).max().unwrap_or(0)
}

/// Columns per panel of [`forward_single_wide`] and [`backward_single_wide`].
pub(super) const PANEL: usize = 128;

/// [`forward_single`] on one large supernode with both threads: `y` holds the supernode's
/// rows (`x` on its columns, then zeros for its pattern rows); per panel of `PANEL`
/// columns the triangle is solved on one thread, then the rows below the panel are
/// updated by the panel, split in two halves.
pub(super) fn forward_single_wide(ls: MatRef<'_, f32>, y: &mut [f64]) {
    let size = ls.ncols();
    let col = |c: usize| column(ls, c);
    let mut c0 = 0;
    while c0 < size {
        let c1 = (c0 + PANEL).min(size);
        for c in c0..c1 {
            let l = col(c);
            let v = y[c] / f64::from(l[c]);
            y[c] = v;
            axpy_single(&mut y[c + 1..c1], &l[c + 1..c1], v);
        }
        let (head, rest) = y.split_at_mut(c1);
        let xp = &head[c0..c1];
        let mid = rest.len() / 2;
        let (ra, rb) = rest.split_at_mut(mid);
        let update = |part: &mut [f64], from: usize| {
            for (k, &v) in xp.iter().enumerate() {
                let l = col(c0 + k);
                axpy_single(part, &l[c1 + from..c1 + from + part.len()], v);
            }
        };
        rayon::join(|| update(ra, 0), || update(rb, mid));
        c0 = c1;
    }
}

/// [`backward_single`] on one large supernode with both threads: per panel (last first)
/// the dot products with the rows below it (already final) are split between the threads
/// by column, then the triangle is solved on one thread.
pub(super) fn backward_single_wide(ls: MatRef<'_, f32>, y: &mut [f64]) {
    let size = ls.ncols();
    let col = |c: usize| column(ls, c);
    let mut c1 = size;
    let mut s = vec![0.0f64; PANEL];
    while c1 > 0 {
        let c0 = c1.saturating_sub(PANEL);
        {
            let below = &y[c1..];
            let w = c1 - c0;
            let (sa, sb) = s[..w].split_at_mut(w / 2);
            let dots = |out: &mut [f64], first: usize| {
                for (k, o) in out.iter_mut().enumerate() {
                    *o = dot_single(&col(first + k)[c1..], below);
                }
            };
            rayon::join(|| dots(sa, c0), || dots(sb, c0 + w / 2));
        }
        for c in (c0..c1).rev() {
            let l = col(c);
            let v = y[c] - s[c - c0] - dot_single(&l[c + 1..c1], &y[c + 1..c1]);
            y[c] = v / f64::from(l[c]);
        }
        c1 = c0;
    }
}

/// `Σ a_i b_i` of an `f32` and an `f64` slice in `f64`, with 32 partial sums so that the
/// compiler vectorizes it (a single running sum forces sequential adds), compiled for
/// AVX-512 and AVX2 and picked at run time (`multiversion`): the kernels of the `f32`
/// solves are written here because faer has no mixed-precision products.
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl", "x86_64+avx2+fma"))]
pub(super) fn dot_single(a: &[f32], b: &[f64]) -> f64 {
    const W: usize = 32;
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0f64; W];
    let (ac, bc) = (a.chunks_exact(W), b.chunks_exact(W));
    let (ar, br) = (ac.remainder(), bc.remainder());
    for (x, y) in ac.zip(bc) {
        for q in 0..W {
            acc[q] += f64::from(x[q]) * y[q];
        }
    }
    // Short columns (most supernodes) end here: an 8-wide step before the scalar tail.
    let mut acc8 = [0.0f64; 8];
    let (ac8, bc8) = (ar.chunks_exact(8), br.chunks_exact(8));
    let (ar8, br8) = (ac8.remainder(), bc8.remainder());
    for (x, y) in ac8.zip(bc8) {
        for q in 0..8 {
            acc8[q] += f64::from(x[q]) * y[q];
        }
    }
    let mut s = acc.iter().sum::<f64>() + acc8.iter().sum::<f64>();
    for (x, y) in ar8.iter().zip(br8) {
        s += f64::from(*x) * y;
    }
    s
}

/// `y ← y − v a` for an `f32` slice `a`, in `f64` (multiversioned as [`dot_single`]).
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl", "x86_64+avx2+fma"))]
pub(super) fn axpy_single(y: &mut [f64], a: &[f32], v: f64) {
    for (y, &a) in y.iter_mut().zip(a) {
        *y -= f64::from(a) * v;
    }
}

/// Forward substitution with an `f32` factor in `f64` arithmetic: each supernode's
/// columns (diagonal block and off-diagonal rows, contiguous in faer's layout) are read
/// once per right-hand side, as `y ← y − L[:, c] x_c` updates.
pub(super) fn forward_single(
    l: &SupernodalLltRef<'_, usize, f32>,
    nodes: &[usize],
    mut x: MatMut<'_, f64>,
    wide: bool,
) {
    let mut tmp = vec![0.0f64; max_over(l, nodes, |sn| sn.pattern().len())];
    for j in 0..x.ncols() {
        let xc = col_slice_mut(x.rb_mut(), j);
        for &k in nodes {
            let sn = l.supernode(k);
            let ls = sn.val();
            let size = ls.ncols();
            let start = sn.start();
            let pat = sn.pattern();
            if par_for(wide, ls.nrows(), size) != Par::Seq {
                let mut y = vec![0.0f64; ls.nrows()];
                y[..size].copy_from_slice(&xc[start..start + size]);
                forward_single_wide(ls, &mut y);
                xc[start..start + size].copy_from_slice(&y[..size]);
                for (&i, &v) in pat.iter().zip(&y[size..]) {
                    xc[i] += v;
                }
                continue;
            }
            let t = &mut tmp[..pat.len()];
            t.fill(0.0);
            let xs = &mut xc[start..start + size];
            for c in 0..size {
                let col = column(ls, c);
                let v = xs[c] / f64::from(col[c]);
                xs[c] = v;
                axpy_single(&mut xs[c + 1..], &col[c + 1..size], v);
                axpy_single(t, &col[size..], v);
            }
            for (&i, &v) in pat.iter().zip(t.iter()) {
                xc[i] += v;
            }
        }
    }
}

/// Backward substitution with an `f32` factor in `f64` arithmetic (columns as dot
/// products, last supernode first).
pub(super) fn backward_single(
    l: &SupernodalLltRef<'_, usize, f32>,
    nodes: &[usize],
    mut x: MatMut<'_, f64>,
    wide: bool,
) {
    let mut tmp = vec![0.0f64; max_over(l, nodes, |sn| sn.pattern().len())];
    let mut sbuf = vec![0.0f64; max_over(l, nodes, |sn| sn.val().ncols())];
    for j in 0..x.ncols() {
        let xc = col_slice_mut(x.rb_mut(), j);
        for &k in nodes.iter().rev() {
            let sn = l.supernode(k);
            let ls = sn.val();
            let size = ls.ncols();
            let start = sn.start();
            let pat = sn.pattern();
            if par_for(wide, ls.nrows(), size) != Par::Seq {
                let mut y = vec![0.0f64; ls.nrows()];
                y[..size].copy_from_slice(&xc[start..start + size]);
                for (o, &i) in y[size..].iter_mut().zip(pat) {
                    *o = xc[i];
                }
                backward_single_wide(ls, &mut y);
                xc[start..start + size].copy_from_slice(&y[..size]);
                continue;
            }
            let t = &mut tmp[..pat.len()];
            for (o, &i) in t.iter_mut().zip(pat) {
                *o = xc[i];
            }
            let col = |c: usize| column(ls, c);
            // The pattern rows first, columns in memory order (they do not depend on each
            // other), then the triangle from the last column back.
            let s = &mut sbuf[..size];
            for (c, o) in s.iter_mut().enumerate() {
                *o = dot_single(&col(c)[size..], t);
            }
            let xs = &mut xc[start..start + size];
            for c in (0..size).rev() {
                let l = col(c);
                let v = xs[c] - s[c] - dot_single(&l[c + 1..size], &xs[c + 1..]);
                xs[c] = v / f64::from(l[c]);
            }
        }
    }
}
