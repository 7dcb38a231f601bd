//! The supernodal triangular solves in `f64`: the plan that splits the elimination tree
//! into two subtrees solved side by side, and the forward and backward sweeps.
use super::*;

/// Which supernodes each thread solves.
pub(super) struct SolvePlan {
    pub(super) parallel: bool,
    /// Every supernode, ascending.
    pub(super) all: Vec<usize>,
    /// Two sets of independent subtrees, ascending.
    pub(super) bins: [Vec<usize>; 2],
    /// The supernodes above the branching point (ancestors of both bins), ascending.
    pub(super) chain: Vec<usize>,
    /// First column of the chain; rows below it belong to one bin.
    pub(super) chain_start: usize,
    /// Bin of each row below `chain_start`.
    pub(super) row_owner: Vec<u8>,
}

impl SolvePlan {
    pub(super) fn sequential(ns: usize) -> Self {
        SolvePlan {
            parallel: false,
            all: (0..ns).collect(),
            bins: [Vec::new(), Vec::new()],
            chain: Vec::new(),
            chain_start: 0,
            row_owner: Vec::new(),
        }
    }

    pub(super) fn new(s: &SymbolicSupernodalCholesky<usize>) -> Self {
        let ns = s.n_supernodes();
        let begin = s.supernode_begin();
        let end = s.supernode_end();
        let mut plan = Self::sequential(ns);
        if ns < 64 || rayon::current_num_threads() < 2 {
            return plan;
        }
        // Parent of each supernode: the one holding its first off-diagonal row.
        let owner_of_col = |c: usize| begin.partition_point(|&b| b <= c) - 1;
        let mut parent = vec![usize::MAX; ns];
        let mut weight = vec![0f64; ns];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); ns];
        for k in 0..ns {
            let pat = s.supernode(k).pattern();
            let size = end[k] - begin[k];
            weight[k] = (size * (size + pat.len())) as f64;
            if let Some(&r) = pat.first() {
                parent[k] = owner_of_col(r);
                children[parent[k]].push(k);
            }
        }
        // Subtree weights (children come before their parents).
        let mut sub = weight.clone();
        for k in 0..ns {
            if parent[k] != usize::MAX {
                let w = sub[k];
                sub[parent[k]] += w;
            }
        }
        let total: f64 = (0..ns)
            .filter(|&k| parent[k] == usize::MAX)
            .map(|k| sub[k])
            .sum();
        // Walk down from a single root through single-child nodes: that chain is shared.
        let mut chain = Vec::new();
        let mut tops: Vec<usize> = (0..ns).filter(|&k| parent[k] == usize::MAX).collect();
        while tops.len() == 1 {
            let t = tops[0];
            chain.push(t);
            tops = children[t].clone();
        }
        if tops.len() < 2 {
            return plan;
        }
        // Heaviest subtrees first, each to the lighter bin.
        tops.sort_by(|a, b| sub[*b].total_cmp(&sub[*a]));
        let mut bin_of = vec![u8::MAX; ns];
        let mut load = [0f64; 2];
        for &t in &tops {
            let b = usize::from(load[0] > load[1]);
            load[b] += sub[t];
            bin_of[t] = b as u8;
        }
        if load[0].min(load[1]) < 0.1 * total {
            return plan; // too unbalanced to gain
        }
        chain.sort_unstable();
        // The chain must be the last supernodes (ancestors come after descendants).
        if chain
            .iter()
            .enumerate()
            .any(|(i, &c)| c != ns - chain.len() + i)
        {
            return plan;
        }
        for k in (0..ns).rev() {
            if bin_of[k] == u8::MAX && parent[k] != usize::MAX && chain.binary_search(&k).is_err() {
                bin_of[k] = bin_of[parent[k]];
            }
        }
        let chain_start = chain.first().map(|&c| begin[c]).unwrap_or(s.nrows());
        let mut row_owner = vec![0u8; chain_start];
        let mut bins = [Vec::new(), Vec::new()];
        for k in 0..ns {
            if bin_of[k] <= 1 {
                bins[bin_of[k] as usize].push(k);
                for r in begin[k]..end[k] {
                    row_owner[r] = bin_of[k];
                }
            }
        }
        plan.parallel = true;
        plan.bins = bins;
        plan.chain = chain;
        plan.chain_start = chain_start;
        plan.row_owner = row_owner;
        plan
    }
}

/// Both threads for one supernode (faer's own parallelism, or the panel kernels of the
/// `f32` solves): only on the chain above the two parallel subtrees (`wide`, when the
/// other thread is idle) and only for blocks of at least `WIDE_MIN` entries, where it pays
/// (on small blocks it costs more than it gains).
pub(super) fn par_for(wide: bool, nrows: usize, ncols: usize) -> Par {
    if wide && nrows * ncols >= wide_min() && rayon::current_num_threads() >= 2 {
        Par::rayon(2)
    } else {
        Par::Seq
    }
}

/// `WIDE_MIN`: 2^20 entries (8 MB in f64) and up, measured on the 52³ cube: the block
/// solves of the eigensolve took 5.7-5.8 s against 6.2-6.7 s without, and a threshold of
/// 2^18 gained less (6.0-6.5 s). Tests lower it to reach the wide kernels on small meshes.
pub(super) static WIDE_MIN: std::sync::atomic::AtomicUsize =
    std::sync::atomic::AtomicUsize::new(1 << 20);

pub(super) fn wide_min() -> usize {
    WIDE_MIN.load(std::sync::atomic::Ordering::Relaxed)
}

/// One reusable `max pattern length by r` buffer for the off-diagonal block products.
pub(super) fn workspace(
    l: &SupernodalLltRef<'_, usize, f64>,
    nodes: &[usize],
    r: usize,
) -> Mat<f64> {
    let maxp = nodes
        .iter()
        .map(|&k| l.supernode(k).pattern().len())
        .max()
        .unwrap_or(0);
    Mat::<f64>::zeros(maxp, r)
}

/// Column `j` of a matrix with contiguous columns (every matrix here is a `Mat` or a row
/// range of one).
pub(super) fn col_slice<'a>(m: MatRef<'a, f64>, j: usize) -> &'a [f64] {
    m.col(j)
        .try_as_col_major()
        .expect("dense columns are contiguous")
        .as_slice()
}

/// Mutable column `j` (as [`col_slice`]).
pub(super) fn col_slice_mut<'a>(m: MatMut<'a, f64>, j: usize) -> &'a mut [f64] {
    m.col_mut(j)
        .try_as_col_major_mut()
        .expect("dense columns are contiguous")
        .as_slice_mut()
}

/// Forward substitution over the given supernodes (ascending).
pub(super) fn forward(
    l: &SupernodalLltRef<'_, usize, f64>,
    nodes: &[usize],
    mut x: MatMut<'_, f64>,
    wide: bool,
) {
    let r = x.ncols();
    let mut work = workspace(l, nodes, r);
    for &k in nodes {
        let sn = l.supernode(k);
        let ls = sn.val();
        let size = ls.ncols();
        let (top, bot) = ls.split_at_row(size);
        let start = sn.start();
        let par = par_for(wide, ls.nrows(), size);
        let mut xt = x.rb_mut().subrows_mut(start, size);
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(top, xt.rb_mut(), par);
        let pat = sn.pattern();
        if pat.is_empty() {
            continue;
        }
        let mut tmp = work.as_mut().subrows_mut(0, pat.len());
        matmul(tmp.rb_mut(), Accum::Replace, bot, xt.rb(), 1.0, par);
        for j in 0..r {
            let t = col_slice(tmp.rb(), j);
            let xc = col_slice_mut(x.rb_mut(), j);
            for (&i, &v) in pat.iter().zip(t) {
                xc[i] -= v;
            }
        }
    }
}

/// Backward substitution over the given supernodes (visited in descending order).
pub(super) fn backward(
    l: &SupernodalLltRef<'_, usize, f64>,
    nodes: &[usize],
    mut x: MatMut<'_, f64>,
    wide: bool,
) {
    let r = x.ncols();
    let mut work = workspace(l, nodes, r);
    for &k in nodes.iter().rev() {
        let sn = l.supernode(k);
        let ls = sn.val();
        let size = ls.ncols();
        let (top, bot) = ls.split_at_row(size);
        let start = sn.start();
        let par = par_for(wide, ls.nrows(), size);
        let pat = sn.pattern();
        if !pat.is_empty() {
            let mut tmp = work.as_mut().subrows_mut(0, pat.len());
            for j in 0..r {
                let xc = col_slice(x.rb(), j);
                let t = col_slice_mut(tmp.rb_mut(), j);
                for (o, &i) in t.iter_mut().zip(pat) {
                    *o = xc[i];
                }
            }
            let xt = x.rb_mut().subrows_mut(start, size);
            matmul(xt, Accum::Add, bot.transpose(), tmp.rb(), -1.0, par);
        }
        let xt = x.rb_mut().subrows_mut(start, size);
        faer::linalg::triangular_solve::solve_upper_triangular_in_place(top.transpose(), xt, par);
    }
}

/// After the parallel forward pass: rows of each bin from its copy, chain rows with both
/// bins' updates (`xa + xb - x`).
pub(super) fn merge(
    mut x: MatMut<'_, f64>,
    orig: &Mat<f64>,
    xa: &Mat<f64>,
    xb: &Mat<f64>,
    owner: &[u8],
    chain_start: usize,
) {
    let n = x.nrows();
    for j in 0..x.ncols() {
        let (o, a, b) = (orig.col_as_slice(j), xa.col_as_slice(j), xb.col_as_slice(j));
        for i in 0..n {
            x[(i, j)] = if i < chain_start {
                if owner[i] == 0 {
                    a[i]
                } else {
                    b[i]
                }
            } else {
                a[i] + b[i] - o[i]
            };
        }
    }
}
