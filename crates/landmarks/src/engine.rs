//! Greedy selection by maximal posterior variance = partial pivoted Cholesky (docs/math.md §6).

use crate::{Kernel, LandmarkError};
use std::time::Instant;

/// When to stop, and the jitter.
#[derive(Clone, Debug)]
pub struct GreedyParams {
    /// Landmarks to select at most.
    pub count: usize,
    /// Stop when the largest residual variance is at most `tol · max diag(K)` (the
    /// numerical rank; default 1e-10).
    pub tol: f64,
    /// Stop when the largest residual variance falls to this absolute value (default 0:
    /// off).
    pub min_variance: f64,
    /// Jitter added to the diagonal, relative to its mean (default 1e-10).
    pub jitter: f64,
    /// Keep the Cholesky columns in the result.
    pub keep_columns: bool,
    /// Entries of a new column `ℓ` with `|ℓ_i| <= drop · √d_p` are dropped (default 1e-9:
    /// each changes a variance by at most `1e-18 · d_p`). Without it, fill spreads through
    /// overlapping supports and a step's cost grows with the landmark count.
    pub drop: f64,
    /// Points never to select (`n` flags, `true` = excluded), e.g. the medial wall; their
    /// posterior variances are still updated and reported. `None`: every point may be
    /// chosen.
    pub exclude: Option<Vec<bool>>,
}

impl Default for GreedyParams {
    fn default() -> Self {
        GreedyParams {
            count: 200,
            tol: 1e-10,
            min_variance: 0.0,
            jitter: 1e-10,
            keep_columns: false,
            drop: 1e-9,
            exclude: None,
        }
    }
}

/// The result of [`greedy`].
#[derive(Clone, Debug)]
pub struct Selection {
    /// The landmarks, in the order chosen.
    pub landmarks: Vec<u32>,
    /// The posterior variance of each landmark when it was chosen (the pivots; it never
    /// increases).
    pub variances: Vec<f64>,
    /// The posterior variance of every point after the last step (`n`; the saliency map).
    pub residual: Vec<f64>,
    /// The columns of `L` (`n by m`, `L Lᵀ = K(:,S) K(S,S)⁻¹ K(S,:)`), sparse, when kept.
    pub columns: Vec<Vec<(u32, f64)>>,
    /// Seconds of each step.
    pub step_seconds: Vec<f64>,
    /// Why selection stopped: "count", "tolerance" or "exhausted".
    pub stopped: &'static str,
}

/// A binary max-heap on `(key, lowest index first)`, used lazily: posterior variances only
/// decrease, so each key is an upper bound of its variance, refreshed only when its entry
/// reaches the top. A step then costs `O(log n)` per stale entry met at the top instead of
/// a decrease-key for every entry of the new column.
struct Heap {
    key: Vec<f64>,
    heap: Vec<u32>,
    pos: Vec<u32>,
}

const NONE: u32 = u32::MAX;

impl Heap {
    fn new(key: Vec<f64>) -> Self {
        let n = key.len();
        let mut h = Heap {
            key,
            heap: (0..n as u32).collect(),
            pos: (0..n as u32).collect(),
        };
        for i in (0..n / 2).rev() {
            h.down(i);
        }
        h
    }
    fn better(&self, a: u32, b: u32) -> bool {
        let (ka, kb) = (self.key[a as usize], self.key[b as usize]);
        ka > kb || (ka == kb && a < b)
    }
    fn swap(&mut self, i: usize, j: usize) {
        self.heap.swap(i, j);
        self.pos[self.heap[i] as usize] = i as u32;
        self.pos[self.heap[j] as usize] = j as u32;
    }
    fn down(&mut self, mut i: usize) {
        loop {
            let (l, r) = (2 * i + 1, 2 * i + 2);
            let mut b = i;
            if l < self.heap.len() && self.better(self.heap[l], self.heap[b]) {
                b = l;
            }
            if r < self.heap.len() && self.better(self.heap[r], self.heap[b]) {
                b = r;
            }
            if b == i {
                break;
            }
            self.swap(i, b);
            i = b;
        }
    }
    fn top(&self) -> Option<u32> {
        self.heap.first().copied()
    }
    fn pop(&mut self) -> Option<u32> {
        let t = self.top()?;
        let last = self.heap.len() - 1;
        self.swap(0, last);
        self.heap.pop();
        self.pos[t as usize] = NONE;
        if !self.heap.is_empty() {
            self.down(0);
        }
        Some(t)
    }
    /// Lowers the key of the top entry to `v` (`v <=` its key) and restores the heap.
    fn lower_top(&mut self, v: f64) {
        let t = self.heap[0];
        self.key[t as usize] = v;
        self.down(0);
    }
}

/// Selects landmarks one at a time, each the point of largest posterior variance given
/// those before (ties: the lowest index). Step `m`: `p = argmax d`,
/// `ℓ = (K(:,p) − L(:,1:m−1) L(p,1:m−1)ᵀ)/√d_p`, `d ← d − ℓ²`. Only the entries of `ℓ`
/// that can be non-zero are formed: `K(:,p)`'s support and the columns of earlier pivots
/// with `L(p,j) ≠ 0`. `d` is updated there; the max-heap holds upper bounds of `d` and is
/// corrected only at its top (lazy greedy), which selects exactly the same pivot: when the
/// top's bound equals its variance, no other point can beat it, ties included.
///
/// # Errors
/// [`LandmarkError::Parameter`] for an empty kernel, a negative tolerance or a drop
/// tolerance outside `[0, 1)`.
pub fn greedy(kernel: &dyn Kernel, params: &GreedyParams) -> Result<Selection, LandmarkError> {
    let n = kernel.n();
    if !(params.drop >= 0.0 && params.drop < 1.0) {
        return Err(LandmarkError::Parameter(format!(
            "the drop tolerance must be in [0, 1), got {}",
            params.drop
        )));
    }
    if let Some(x) = &params.exclude {
        if x.len() != n {
            return Err(LandmarkError::Parameter(format!(
                "the exclusion mask has {} entries for {n} points",
                x.len()
            )));
        }
    }
    if n == 0 || !(params.tol >= 0.0) || !(params.jitter >= 0.0) {
        return Err(LandmarkError::Parameter(format!(
            "greedy selection needs points and tolerances >= 0 (n = {n}, tol = {}, jitter = {})",
            params.tol, params.jitter
        )));
    }
    let mut d = kernel.diag();
    let mean = d.iter().sum::<f64>() / n as f64;
    let jitter = params.jitter * mean.abs();
    for x in &mut d {
        *x += jitter;
    }
    let dmax = d.iter().copied().fold(0.0, f64::max);
    let mut heap = Heap::new(d.clone());
    // L: sparse columns, and per row the (column, value) pairs.
    let mut cols: Vec<Vec<(u32, f64)>> = Vec::new();
    // Rows of L as singly linked lists in one arena (`(next, column, value)`, newest first):
    // a push is O(1) with no reallocation. Per-vertex `Vec`s spent as long growing (malloc,
    // realloc, memmove) as the accumulation itself at 5,000 landmarks on S1.
    let mut row_head = vec![NONE; n];
    let mut arena: Vec<(u32, u32, f64)> = Vec::new();
    let mut row_p: Vec<(u32, f64)> = Vec::new();
    let mut work = vec![0.0; n];
    let mut acc = vec![0.0; n];
    // `stamp[i] == step + 1` when `i` is already in `touched` this step (a sum that passes
    // through exactly 0 must not list `i` twice).
    let mut stamp = vec![0u32; n];
    let mut touched: Vec<u32> = Vec::new();
    let mut kcol = Vec::new();
    let mut sel = Selection {
        landmarks: Vec::new(),
        variances: Vec::new(),
        residual: Vec::new(),
        columns: Vec::new(),
        step_seconds: Vec::new(),
        stopped: "count",
    };
    let count = params.count.min(n);
    while sel.landmarks.len() < count {
        let t = Instant::now();
        // Refresh stale bounds at the top until the top is exact.
        let p = loop {
            let Some(p) = heap.top() else {
                break None;
            };
            if params.exclude.as_ref().is_some_and(|x| x[p as usize]) {
                heap.pop();
                continue;
            }
            let exact = d[p as usize];
            if heap.key[p as usize] == exact {
                break Some(p);
            }
            heap.lower_top(exact);
        };
        let Some(p) = p else {
            sel.stopped = "exhausted";
            break;
        };
        let dp = d[p as usize];
        if !(dp > params.tol * dmax) || dp <= params.min_variance {
            sel.stopped = "tolerance";
            break;
        }
        heap.pop();
        let step = sel.landmarks.len() as u32 + 1;
        kernel.column(p as usize, &mut kcol, &mut work);
        for &(i, v) in &kcol {
            if stamp[i as usize] != step {
                stamp[i as usize] = step;
                touched.push(i);
            }
            acc[i as usize] += v;
        }
        // Row p in ascending column order (the summation order of every earlier version).
        row_p.clear();
        let mut e = row_head[p as usize];
        while e != NONE {
            let (next, j, v) = arena[e as usize];
            row_p.push((j, v));
            e = next;
        }
        row_p.reverse();
        for &(j, lpj) in &row_p {
            for &(i, lij) in &cols[j as usize] {
                if stamp[i as usize] != step {
                    stamp[i as usize] = step;
                    touched.push(i);
                }
                acc[i as usize] -= lij * lpj;
            }
        }
        // `touched` holds each index once, in first-touch order (deterministic); columns are
        // sorted only when returned.
        let s = dp.sqrt();
        let m = cols.len() as u32;
        if arena.len() + touched.len() >= NONE as usize {
            return Err(LandmarkError::Parameter(format!(
                "the Cholesky factor outgrew 2^32 entries at landmark {m}; ask for fewer landmarks or raise the drop tolerance"
            )));
        }
        let mut col = Vec::with_capacity(touched.len());
        for &i in &touched {
            let v = if i == p { s } else { acc[i as usize] / s };
            acc[i as usize] = 0.0;
            if v == 0.0 || (i != p && v.abs() <= params.drop * s) {
                continue;
            }
            col.push((i, v));
            arena.push((row_head[i as usize], m, v));
            row_head[i as usize] = (arena.len() - 1) as u32;
            if i != p {
                d[i as usize] -= v * v;
            }
        }
        touched.clear();
        d[p as usize] = 0.0;
        cols.push(col);
        sel.landmarks.push(p);
        sel.variances.push(dp);
        sel.step_seconds.push(t.elapsed().as_secs_f64());
    }
    if sel.landmarks.len() == n {
        sel.stopped = "exhausted";
    }
    sel.residual = d;
    for &p in &sel.landmarks {
        sel.residual[p as usize] = 0.0;
    }
    if params.keep_columns {
        for c in &mut cols {
            c.sort_unstable_by_key(|e| e.0);
        }
        sel.columns = cols;
    }
    Ok(sel)
}

/// The reference: the same greedy on the dense kernel with the posterior variance
/// `K(x,x) − K(x,S) K(S,S)⁻¹ K(S,x)` recomputed from scratch each step (`O(n m³)`), for
/// tests on small meshes.
pub fn dense_greedy(k: &[Vec<f64>], count: usize, jitter: f64, tol: f64) -> (Vec<u32>, Vec<f64>) {
    let n = k.len();
    let mean = (0..n).map(|i| k[i][i]).sum::<f64>() / n as f64;
    let j = jitter * mean.abs();
    let kk = |a: usize, b: usize| k[a][b] + if a == b { j } else { 0.0 };
    let dmax = (0..n).map(|i| kk(i, i)).fold(0.0, f64::max);
    let mut s: Vec<usize> = Vec::new();
    let mut vars = Vec::new();
    for _ in 0..count.min(n) {
        // Cholesky of K(S,S).
        let m = s.len();
        let mut l = vec![vec![0.0; m]; m];
        for a in 0..m {
            for b in 0..=a {
                let mut v = kk(s[a], s[b]);
                for c in 0..b {
                    v -= l[a][c] * l[b][c];
                }
                l[a][b] = if a == b { v.sqrt() } else { v / l[b][b] };
            }
        }
        let mut best = (f64::NEG_INFINITY, usize::MAX);
        for x in 0..n {
            if s.contains(&x) {
                continue;
            }
            // z = L⁻¹ K(S,x); variance = K(x,x) − zᵀz.
            let mut z = vec![0.0; m];
            for a in 0..m {
                let mut v = kk(s[a], x);
                for c in 0..a {
                    v -= l[a][c] * z[c];
                }
                z[a] = v / l[a][a];
            }
            let var = kk(x, x) - z.iter().map(|v| v * v).sum::<f64>();
            if var > best.0 {
                best = (var, x);
            }
        }
        if !(best.0 > tol * dmax) {
            break;
        }
        s.push(best.1);
        vars.push(best.0);
    }
    (s.into_iter().map(|x| x as u32).collect(), vars)
}
