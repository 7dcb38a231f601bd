//! Threshold-free cluster enhancement and supra-threshold clusters (docs/math.md §15.3).
//!
//! TFCE (Smith and Nichols 2009, NeuroImage 44:83, Eq. 1) of a map `x` at vertex `v`, for the
//! positive part: `TFCE(v) = ∫₀^{x_v} e(h)^E h^H dh`, `e(h)` the extent of the connected set of
//! vertices with `x > h` that holds `v`. The integral is the Riemann sum over the thresholds
//! `h_k = k·dh`, `k = 1, 2, …` while `h_k < max x`: `Σ_{k: x_v > h_k} e_k(v)^E h_k^H dh`. This
//! is the sum of MNE-Python (`mne.stats`, TFCE with `threshold=dict(start=dh, step=dh)`,
//! since its version with pull request #14286) and of FSL's `fslmaths -tfce` with a fixed
//! `dh`. The 2-D surface setting of FSL and PALM is `H = 2`, `E = 1`. The extent is the sum
//! of the set's vertex areas ([`Extent::Area`], the default, as PALM on surfaces) or its
//! vertex count ([`Extent::Count`], MNE's).
//!
//! The sets come from one union-find over the vertices sorted once by value, highest first:
//! going down the thresholds, the vertices above each are joined to their neighbours above
//! it, and every live set receives its `e^E h^H dh` in O(1) at its root. Each vertex keeps
//! what it received relative to its parent (a root's amount is the set's), so a vertex's TFCE
//! is the sum along its path to the root; union by size keeps the paths short.
use crate::graph::Graph;

/// How a set's extent is measured.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum Extent {
    /// The sum of its vertex areas (mm²).
    #[default]
    Area,
    /// Its number of vertices.
    Count,
}

spdeshape_names::named!(Extent, "TFCE extent" {
    Extent::Area => "area": "The sum of a cluster's vertex areas (mm²)",
    Extent::Count => "count": "Its number of vertices (as MNE-Python counts)",
});

/// TFCE settings.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct TfceParams {
    /// Height power `H` (2).
    pub h: f64,
    /// Extent power `E` (1, the 2-D setting).
    pub e: f64,
    /// Integration step `dh`.
    pub dh: f64,
    /// Extent measure.
    pub extent: Extent,
}

/// Union-find with per-node relative amounts (module docs).
struct Sets {
    parent: Vec<u32>,
    size: Vec<u32>,
    extent: Vec<f64>,
    add: Vec<f64>,
    roots: Vec<u32>,
    slot: Vec<u32>,
}

impl Sets {
    fn new(n: usize) -> Self {
        Sets {
            parent: (0..n as u32).collect(),
            size: vec![1; n],
            extent: vec![0.0; n],
            add: vec![0.0; n],
            roots: Vec::new(),
            slot: vec![u32::MAX; n],
        }
    }
    fn find(&self, mut v: u32) -> u32 {
        while self.parent[v as usize] != v {
            v = self.parent[v as usize];
        }
        v
    }
    fn insert(&mut self, v: u32, extent: f64) {
        self.extent[v as usize] = extent;
        self.slot[v as usize] = self.roots.len() as u32;
        self.roots.push(v);
    }
    fn union(&mut self, a: u32, b: u32) {
        let (mut a, mut b) = (self.find(a), self.find(b));
        if a == b {
            return;
        }
        if self.size[a as usize] > self.size[b as usize] {
            std::mem::swap(&mut a, &mut b);
        }
        // a goes under b; what a received so far stays its own.
        self.parent[a as usize] = b;
        self.add[a as usize] -= self.add[b as usize];
        self.size[b as usize] += self.size[a as usize];
        self.extent[b as usize] += self.extent[a as usize];
        let s = self.slot[a as usize] as usize;
        let last = *self.roots.last().expect("a root");
        self.roots.swap_remove(s);
        if last != a {
            self.slot[last as usize] = s as u32;
        }
        self.slot[a as usize] = u32::MAX;
    }
    fn value(&self, mut v: u32) -> f64 {
        let mut s = self.add[v as usize];
        while self.parent[v as usize] != v {
            v = self.parent[v as usize];
            s += self.add[v as usize];
        }
        s
    }
}

/// The TFCE of the positive part of `x` on `graph` (module docs); 0 where `x <= dh` or
/// the vertex is not live, NaN where `x` is NaN.
pub fn tfce_positive(x: &[f64], graph: &Graph, p: &TfceParams) -> Vec<f64> {
    let n = x.len();
    let mut out = vec![0.0; n];
    let mut order: Vec<u32> = (0..n as u32)
        .filter(|&v| graph.live[v as usize] && x[v as usize] > p.dh)
        .collect();
    for (v, o) in out.iter_mut().enumerate() {
        if x[v].is_nan() {
            *o = f64::NAN;
        }
    }
    if order.is_empty() || !(p.dh > 0.0) {
        return out;
    }
    order.sort_unstable_by(|&a, &b| x[b as usize].total_cmp(&x[a as usize]).then(a.cmp(&b)));
    let max = x[order[0] as usize];
    // Thresholds h_k = k dh < max, k >= 1 (the largest first).
    let mut k = (max / p.dh).ceil() as usize;
    while k > 1 && (k as f64) * p.dh >= max {
        k -= 1;
    }
    let mut sets = Sets::new(n);
    let mut added = vec![false; n];
    let mut next = 0;
    while k >= 1 {
        let h = k as f64 * p.dh;
        while next < order.len() && x[order[next] as usize] > h {
            let v = order[next];
            let e = match p.extent {
                Extent::Area => graph.area[v as usize],
                Extent::Count => 1.0,
            };
            sets.insert(v, e);
            added[v as usize] = true;
            for &u in graph.of(v as usize) {
                if added[u as usize] {
                    sets.union(v, u);
                }
            }
            next += 1;
        }
        let hh = h.powf(p.h) * p.dh;
        for i in 0..sets.roots.len() {
            let r = sets.roots[i] as usize;
            sets.add[r] += sets.extent[r].powf(p.e) * hh;
        }
        k -= 1;
    }
    for &v in &order {
        out[v as usize] = sets.value(v);
    }
    out
}

/// The signed TFCE of `x`: the positive part's TFCE minus that of `−x`.
pub fn tfce(x: &[f64], graph: &Graph, p: &TfceParams) -> Vec<f64> {
    let pos = tfce_positive(x, graph, p);
    let neg: Vec<f64> = x.iter().map(|&v| -v).collect();
    let neg = tfce_positive(&neg, graph, p);
    pos.iter()
        .zip(&neg)
        .map(|(&a, &b)| if a.is_nan() { a } else { a - b })
        .collect()
}

/// A connected set of vertices with `x > threshold` (or `x < −threshold`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RawCluster {
    /// +1 or −1.
    pub sign: i8,
    /// Its vertices, ascending.
    pub vertices: Vec<u32>,
    /// `Σ |x|` over them.
    pub mass: f64,
    /// Its area.
    pub area: f64,
    /// The vertex of largest `|x|` (the lowest index among equal ones).
    pub peak: u32,
}

/// The clusters of `x` above `threshold` and below `−threshold` on `graph`, positive ones
/// first, each sign in order of its lowest vertex.
pub fn clusters(x: &[f64], graph: &Graph, threshold: f64) -> Vec<RawCluster> {
    let mut out = Vec::new();
    for sign in [1i8, -1] {
        let s = f64::from(sign);
        let inside = |v: usize| graph.live[v] && s * x[v] > threshold;
        let mut seen = vec![false; x.len()];
        for start in 0..x.len() {
            if seen[start] || !inside(start) {
                continue;
            }
            let mut stack = vec![start as u32];
            seen[start] = true;
            let mut vs = Vec::new();
            while let Some(v) = stack.pop() {
                vs.push(v);
                for &u in graph.of(v as usize) {
                    if !seen[u as usize] && inside(u as usize) {
                        seen[u as usize] = true;
                        stack.push(u);
                    }
                }
            }
            vs.sort_unstable();
            let mass = vs.iter().map(|&v| x[v as usize].abs()).sum();
            let area = vs.iter().map(|&v| graph.area[v as usize]).sum();
            let peak = *vs
                .iter()
                .max_by(|&&a, &&b| {
                    x[a as usize]
                        .abs()
                        .total_cmp(&x[b as usize].abs())
                        .then(b.cmp(&a))
                })
                .expect("a vertex");
            out.push(RawCluster {
                sign,
                vertices: vs,
                mass,
                area,
                peak,
            });
        }
    }
    out
}

/// The largest cluster mass of [`clusters`] (0 without clusters), without building them.
pub fn max_cluster_mass(x: &[f64], graph: &Graph, threshold: f64, seen: &mut Vec<bool>) -> f64 {
    seen.clear();
    seen.resize(x.len(), false);
    let mut best: f64 = 0.0;
    let mut stack = Vec::new();
    for sign in [1.0f64, -1.0] {
        seen.iter_mut().for_each(|s| *s = false);
        for start in 0..x.len() {
            if seen[start] || !(graph.live[start] && sign * x[start] > threshold) {
                continue;
            }
            seen[start] = true;
            stack.push(start as u32);
            let mut mass = 0.0;
            while let Some(v) = stack.pop() {
                mass += x[v as usize].abs();
                for &u in graph.of(v as usize) {
                    let u = u as usize;
                    if !seen[u] && graph.live[u] && sign * x[u] > threshold {
                        seen[u] = true;
                        stack.push(u as u32);
                    }
                }
            }
            best = best.max(mass);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A path of `n` vertices (triangles of a strip give it; here the graph directly).
    fn path(n: usize) -> Graph {
        let mut offsets = vec![0];
        let mut neighbours = Vec::new();
        for v in 0..n {
            if v > 0 {
                neighbours.push(v as u32 - 1);
            }
            if v + 1 < n {
                neighbours.push(v as u32 + 1);
            }
            offsets.push(neighbours.len());
        }
        Graph {
            offsets,
            neighbours,
            area: vec![1.0; n],
            live: vec![true; n],
        }
    }

    /// The definition, literally: at every threshold, the component of each vertex by a
    /// search from it.
    fn brute(x: &[f64], g: &Graph, p: &TfceParams) -> Vec<f64> {
        let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut out = vec![0.0; x.len()];
        let mut k = 1;
        while (k as f64) * p.dh < max {
            let h = k as f64 * p.dh;
            for v in 0..x.len() {
                if x[v] > h {
                    let c = clusters(x, g, h)
                        .into_iter()
                        .find(|c| c.sign == 1 && c.vertices.contains(&(v as u32)))
                        .unwrap();
                    let e = match p.extent {
                        Extent::Area => c.area,
                        Extent::Count => c.vertices.len() as f64,
                    };
                    out[v] += e.powf(p.e) * h.powf(p.h) * p.dh;
                }
            }
            k += 1;
        }
        out
    }

    #[test]
    fn the_union_find_sum_is_the_definition() {
        let x = [0.3, 1.7, 2.9, 0.1, 2.2, 3.4, 3.3, 0.0, 1.1, 1.05];
        let g = path(x.len());
        for extent in [Extent::Area, Extent::Count] {
            for (h, e) in [(2.0, 1.0), (2.0, 0.5), (1.0, 2.0)] {
                let p = TfceParams {
                    h,
                    e,
                    dh: 0.1,
                    extent,
                };
                let fast = tfce_positive(&x, &g, &p);
                let slow = brute(&x, &g, &p);
                for (a, b) in fast.iter().zip(&slow) {
                    assert!(
                        (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                        "{fast:?}\n{slow:?}"
                    );
                }
            }
        }
        // A single isolated vertex of height x: Σ_{k: k dh < x} (k dh)² dh.
        let g = path(1);
        let p = TfceParams {
            h: 2.0,
            e: 1.0,
            dh: 0.5,
            extent: Extent::Count,
        };
        let t = tfce_positive(&[2.2], &g, &p)[0];
        let want: f64 = (1..=4).map(|k| (k as f64 * 0.5).powi(2) * 0.5).sum();
        assert!((t - want).abs() < 1e-12, "{t} {want}");
    }

    #[test]
    fn clusters_and_their_largest_mass() {
        let x = [3.0, 4.0, 0.0, -5.0, -3.5, 0.5, 2.6];
        let g = path(x.len());
        let c = clusters(&x, &g, 2.5);
        let got: Vec<(i8, Vec<u32>, u32)> = c
            .iter()
            .map(|c| (c.sign, c.vertices.clone(), c.peak))
            .collect();
        assert_eq!(
            got,
            [(1, vec![0, 1], 1), (1, vec![6], 6), (-1, vec![3, 4], 3)]
        );
        assert_eq!(c[2].mass, 8.5);
        let mut seen = Vec::new();
        assert_eq!(max_cluster_mass(&x, &g, 2.5, &mut seen), 8.5);
    }
}
