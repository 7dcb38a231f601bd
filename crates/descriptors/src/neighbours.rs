//! The union k-nearest-neighbour graph, the SIWKS distance map (thesis Eq. 4.17, docs/math.md §5)
//! and the heat-flow entropy (thesis Eq. 5.7, docs/math.md §5).
use std::num::NonZero;

use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;
use spdeshape_mesh::{vec3, Adjacency, Point};

use crate::{Descriptor, DescriptorError};

/// Directed and union Euclidean k-nearest-neighbour lists with distances (docs/math.md §0).
#[derive(Clone, Debug, PartialEq)]
pub struct KnnGraph {
    /// Per point, its `k` nearest other points `(index, distance)`, nearest first; points at
    /// equal distance by lowest index, also at the `k`-th distance.
    pub directed: Vec<Vec<(u32, f64)>>,
    /// The union graph (`j ∈ N(i)` iff `i` is among `j`'s or `j` among `i`'s nearest),
    /// rows sorted by index.
    pub union: Vec<Vec<(u32, f64)>>,
}

/// The `k` nearest other points of every point (self excluded), ties by lowest index, and
/// their union graph. The k-d tree (kiddo) is asked for a few more than `k`, and for more
/// again while the last one returned is as near as the `k`-th, so a tie at the `k`-th
/// distance never depends on the tree's order.
///
/// # Errors
/// [`DescriptorError::Parameter`] unless `1 <= k < #points`.
pub fn knn_graph(points: &[Point], k: usize) -> Result<KnnGraph, DescriptorError> {
    let n = points.len();
    if k == 0 || k >= n {
        return Err(DescriptorError::Parameter(format!(
            "the neighbour count must be between 1 and #points - 1 = {}, got {k}",
            n.saturating_sub(1)
        )));
    }
    // The directed lists and their union (up to twice as long), 16 bytes an entry.
    spdeshape_sparse::memory::reserve(
        &format!("the {k}-nearest-neighbour lists of {n} points"),
        spdeshape_sparse::memory::bytes_of(n as u128 * k as u128, 48),
    )?;
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(points).map_err(|e| {
        DescriptorError::Parameter(format!("cannot build the k-d tree of the {n} points: {e}"))
    })?;
    let directed: Vec<Vec<(u32, f64)>> = points
        .par_iter()
        .enumerate()
        .map(|(i, p)| {
            // `want >= 2`: `1 <= k < n` was checked above.
            let mut want = NonZero::new((k + 5).min(n)).unwrap_or(NonZero::<usize>::MIN);
            loop {
                let got = tree
                    .query(p)
                    .nearest_n::<SquaredEuclidean<f64>>(want)
                    .execute();
                let mut v: Vec<(u32, f64)> = got
                    .iter()
                    .filter(|r| r.item as usize != i)
                    .map(|r| (r.item, r.distance))
                    .collect();
                v.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
                let last = got.iter().map(|r| r.distance).fold(0.0, f64::max);
                let kth = v.get(k - 1).map_or(f64::INFINITY, |e| e.1);
                if want.get() >= n || last > kth {
                    v.truncate(k);
                    return v
                        .into_iter()
                        .map(|(j, _)| (j, vec3::dist(p, &points[j as usize])))
                        .collect();
                }
                want = NonZero::new((2 * want.get()).min(n)).unwrap_or(want);
            }
        })
        .collect();
    Ok(KnnGraph::from_directed(directed))
}

impl KnnGraph {
    /// The graph of directed neighbour lists (each sorted nearest first) and their union:
    /// `j ∈ union[i]` iff `j ∈ directed[i]` or `i ∈ directed[j]`, rows sorted by index, the
    /// distance of the first list that has the pair (they agree for a symmetric distance).
    pub fn from_directed(directed: Vec<Vec<(u32, f64)>>) -> Self {
        let mut union: Vec<Vec<(u32, f64)>> = directed.clone();
        for (i, l) in directed.iter().enumerate() {
            for &(j, d) in l {
                union[j as usize].push((i as u32, d));
            }
        }
        union.par_iter_mut().for_each(|l| {
            l.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
            l.dedup_by_key(|e| e.0);
        });
        KnnGraph { directed, union }
    }
}

/// The union (symmetrized) Euclidean k-NN graph of [`knn_graph`] without the distances:
/// `j ∈ N(i)` iff `j` is among the `k` nearest of `i` or `i` among the `k` nearest of `j`,
/// self excluded, ties by lowest index. Sorted lists.
///
/// # Errors
/// [`DescriptorError::Parameter`] for `k = 0` or `k >= #points`.
pub fn union_knn(points: &[Point], k: usize) -> Result<Vec<Vec<u32>>, DescriptorError> {
    Ok(knn_graph(points, k)?
        .union
        .into_iter()
        .map(|l| l.into_iter().map(|e| e.0).collect())
        .collect())
}

/// The SIWKS distance map `S_ij = Σ_e |W_i(e) − W_j(e)| / (W_i(e) + W_j(e))` (Canberra) for
/// `j` in the union k-NN graph of `points`, zero elsewhere and on the diagonal; `#V by #V`,
/// symmetric, rows sorted. Terms with `W_i(e) + W_j(e) = 0` count 0.
///
/// # Errors
/// [`DescriptorError::Parameter`] when the descriptor and the points disagree in size, or
/// for a bad `k`.
pub fn siwks_distance_map(
    points: &[Point],
    w: &Descriptor,
    k: usize,
) -> Result<SparseColMat<usize, f64>, DescriptorError> {
    let n = points.len();
    if w.values.nrows() != n {
        return Err(DescriptorError::Parameter(format!(
            "the descriptor has {} rows for {n} points",
            w.values.nrows()
        )));
    }
    let graph = union_knn(points, k)?;
    let ne = w.values.ncols();
    // Row-major copy for cache-friendly pair distances.
    let rows: Vec<f64> = (0..n)
        .flat_map(|i| (0..ne).map(move |e| (i, e)))
        .map(|(i, e)| w.values[(i, e)])
        .collect();
    let vals: Vec<Vec<f64>> = graph
        .par_iter()
        .enumerate()
        .map(|(i, list)| {
            let wi = &rows[i * ne..(i + 1) * ne];
            list.iter()
                .map(|&j| {
                    let wj = &rows[j as usize * ne..(j as usize + 1) * ne];
                    wi.iter()
                        .zip(wj)
                        .map(|(a, b)| {
                            if a + b != 0.0 {
                                (a - b).abs() / (a + b)
                            } else {
                                0.0
                            }
                        })
                        .sum()
                })
                .collect()
        })
        .collect();
    let mut col_ptr = Vec::with_capacity(n + 1);
    col_ptr.push(0usize);
    let mut row_idx = Vec::new();
    let mut values = Vec::new();
    for (list, v) in graph.iter().zip(vals) {
        row_idx.extend(list.iter().map(|&j| j as usize));
        values.extend(v);
        col_ptr.push(row_idx.len());
    }
    Ok(SparseColMat::new(
        SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx),
        values,
    ))
}

/// Heat-flow entropy `HFE(i) = −Σ_j p_ij ln p_ij`, `p_ij = |h_j − h_i| / Σ_j' |h_j' − h_i|`
/// over the mesh neighbours of `i` (`0 ln 0 = 0`; 0 when the denominator is 0). Values lie in
/// `[0, ln deg(i)]`.
///
/// # Errors
/// [`DescriptorError::Parameter`] when `h` and the adjacency disagree in size.
pub fn heat_flow_entropy(adjacency: &Adjacency, h: &[f64]) -> Result<Vec<f64>, DescriptorError> {
    if adjacency.len() != h.len() {
        return Err(DescriptorError::Parameter(format!(
            "{} values for {} vertices",
            h.len(),
            adjacency.len()
        )));
    }
    Ok((0..h.len())
        .map(|i| {
            let nb = adjacency.neighbours(i);
            let total: f64 = nb.iter().map(|&j| (h[j as usize] - h[i]).abs()).sum();
            if total == 0.0 {
                return 0.0;
            }
            -nb.iter()
                .map(|&j| {
                    let p = (h[j as usize] - h[i]).abs() / total;
                    if p > 0.0 {
                        p * p.ln()
                    } else {
                        0.0
                    }
                })
                .sum::<f64>()
        })
        .collect())
}
