//! Shared topology building blocks: compressed adjacency lists and connected components.

/// A compressed adjacency list (CSR): the neighbours of item `i` are
/// `indices[offsets[i]..offsets[i + 1]]`, sorted increasingly, without repeats.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Adjacency {
    /// `#items + 1` offsets into `indices`.
    pub offsets: Vec<usize>,
    /// Concatenated neighbour lists.
    pub indices: Vec<u32>,
}

impl Adjacency {
    /// Number of items.
    pub fn len(&self) -> usize {
        self.offsets.len().saturating_sub(1)
    }
    /// No items.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Neighbours of item `i`.
    pub fn neighbours(&self, i: usize) -> &[u32] {
        &self.indices[self.offsets[i]..self.offsets[i + 1]]
    }

    /// Elements sharing a key (an edge of triangles, a face of tets), from `(key, element)`
    /// for every side of every element: each element of a key is linked to the others of
    /// it, `O(k²)` for a key held by `k` elements. `n` is the element count.
    pub(crate) fn of_shared_keys<K: Ord + Copy>(n: usize, mut sides: Vec<(K, u32)>) -> Self {
        sides.sort_unstable();
        let mut pairs = Vec::new();
        let mut i = 0;
        while i < sides.len() {
            let mut j = i;
            while j < sides.len() && sides[j].0 == sides[i].0 {
                j += 1;
            }
            for a in i..j {
                for b in a + 1..j {
                    pairs.push((sides[a].1, sides[b].1));
                }
            }
            i = j;
        }
        Adjacency::from_pairs(n, pairs.iter().copied())
    }

    /// The vertex adjacency of elements of `N` vertices on `n` vertices: two vertices are
    /// neighbours when an element holds both (the same lists as [`Adjacency::from_pairs`]
    /// of every element's vertex pairs). Each vertex's list is gathered from its elements
    /// with a last-seen mark, so only the distinct neighbours are sorted (about 14 for a
    /// tet mesh's vertex, against about 70 pairs with their repeats).
    pub(crate) fn of_elements<const N: usize>(n: usize, elements: &[[u32; N]]) -> Self {
        let ve = vertex_elements(n, elements);
        let mut mark = vec![u32::MAX; n];
        let mut offsets = Vec::with_capacity(n + 1);
        offsets.push(0);
        let mut indices = Vec::with_capacity(ve.indices.len());
        for v in 0..n {
            let start = indices.len();
            for &e in ve.neighbours(v) {
                for &w in &elements[e as usize] {
                    if w as usize != v && mark[w as usize] != v as u32 {
                        mark[w as usize] = v as u32;
                        indices.push(w);
                    }
                }
            }
            indices[start..].sort_unstable();
            offsets.push(indices.len());
        }
        Adjacency { offsets, indices }
    }

    /// Builds the symmetric adjacency of `n` items from undirected pairs (each pair given once
    /// or more; self pairs ignored).
    pub(crate) fn from_pairs(n: usize, pairs: impl Iterator<Item = (u32, u32)> + Clone) -> Self {
        let mut count = vec![0usize; n + 1];
        for (a, b) in pairs.clone() {
            if a != b {
                count[a as usize + 1] += 1;
                count[b as usize + 1] += 1;
            }
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let mut fill = count.clone();
        let mut indices = vec![0u32; count[n]];
        for (a, b) in pairs {
            if a != b {
                indices[fill[a as usize]] = b;
                fill[a as usize] += 1;
                indices[fill[b as usize]] = a;
                fill[b as usize] += 1;
            }
        }
        // Sort and deduplicate each list, then compact.
        let mut offsets = Vec::with_capacity(n + 1);
        offsets.push(0);
        let mut out = 0usize;
        for i in 0..n {
            let (s, e) = (count[i], count[i + 1]);
            indices[s..e].sort_unstable();
            let mut last = None;
            for k in s..e {
                let v = indices[k];
                if last != Some(v) {
                    indices[out] = v;
                    out += 1;
                    last = Some(v);
                }
            }
            offsets.push(out);
        }
        indices.truncate(out);
        Adjacency { offsets, indices }
    }
}

/// Connected components of the vertices that elements reference.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Components {
    /// Per vertex: its component (`0..count`), or `None` for a vertex no element uses.
    pub labels: Vec<Option<u32>>,
    /// Number of components (unreferenced vertices are not counted).
    pub count: usize,
    /// Number of vertices no element uses.
    pub unreferenced: usize,
}

/// Disjoint-set forest with path halving and union by size.
pub(crate) struct UnionFind {
    parent: Vec<u32>,
    size: Vec<u32>,
}

impl UnionFind {
    pub(crate) fn new(n: usize) -> Self {
        UnionFind {
            parent: (0..n as u32).collect(),
            size: vec![1; n],
        }
    }
    pub(crate) fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let p = self.parent[x as usize];
            self.parent[x as usize] = self.parent[p as usize];
            x = self.parent[x as usize];
        }
        x
    }
    pub(crate) fn union(&mut self, a: u32, b: u32) {
        let (mut ra, mut rb) = (self.find(a), self.find(b));
        if ra == rb {
            return;
        }
        if self.size[ra as usize] < self.size[rb as usize] {
            std::mem::swap(&mut ra, &mut rb);
        }
        self.parent[rb as usize] = ra;
        self.size[ra as usize] += self.size[rb as usize];
    }
}

/// Components of `n` vertices joined by elements (each element's vertices are connected).
/// Labels are numbered in order of each component's lowest vertex.
pub(crate) fn vertex_components<const N: usize>(n: usize, elements: &[[u32; N]]) -> Components {
    let mut uf = UnionFind::new(n);
    let mut used = vec![false; n];
    for e in elements {
        for &v in e {
            used[v as usize] = true;
        }
        for k in 1..N {
            uf.union(e[0], e[k]);
        }
    }
    let mut root_label = vec![u32::MAX; n];
    let mut labels = vec![None; n];
    let mut count = 0usize;
    let mut unreferenced = 0usize;
    for v in 0..n {
        if !used[v] {
            unreferenced += 1;
            continue;
        }
        let r = uf.find(v as u32) as usize;
        if root_label[r] == u32::MAX {
            root_label[r] = count as u32;
            count += 1;
        }
        labels[v] = Some(root_label[r]);
    }
    Components {
        labels,
        count,
        unreferenced,
    }
}

/// Key of an undirected edge.
#[inline]
pub(crate) fn edge_key(a: u32, b: u32) -> u64 {
    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
    ((lo as u64) << 32) | hi as u64
}

#[inline]
pub(crate) fn key_edge(k: u64) -> [u32; 2] {
    [(k >> 32) as u32, k as u32]
}

/// Unique undirected edges of a set of elements, sorted by `(lo, hi)`.
pub(crate) fn unique_edges<const N: usize>(elements: &[[u32; N]]) -> Vec<[u32; 2]> {
    let mut keys = Vec::with_capacity(elements.len() * N * (N - 1) / 2);
    for e in elements {
        for a in 0..N {
            for b in a + 1..N {
                keys.push(edge_key(e[a], e[b]));
            }
        }
    }
    keys.sort_unstable();
    keys.dedup();
    keys.into_iter().map(key_edge).collect()
}

/// Vertex -> incident elements, as CSR (`offsets` of length `n + 1`).
pub(crate) fn vertex_elements<const N: usize>(n: usize, elements: &[[u32; N]]) -> Adjacency {
    let mut offsets = vec![0usize; n + 1];
    for e in elements {
        for &v in e {
            offsets[v as usize + 1] += 1;
        }
    }
    for i in 0..n {
        offsets[i + 1] += offsets[i];
    }
    let mut fill = offsets.clone();
    let mut indices = vec![0u32; offsets[n]];
    for (t, e) in elements.iter().enumerate() {
        for &v in e {
            indices[fill[v as usize]] = t as u32;
            fill[v as usize] += 1;
        }
    }
    Adjacency { offsets, indices }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The element gather gives the lists of the pair construction, repeated and
    /// degenerate elements and unused vertices included.
    #[test]
    fn the_element_gather_equals_the_pairs() {
        let mut s = 7u64;
        let mut rnd = |m: u32| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s % m as u64) as u32
        };
        let n = 60;
        let mut tets: Vec<[u32; 4]> = (0..300).map(|_| [0; 4].map(|_| rnd(n - 5))).collect();
        tets.push(tets[3]);
        let pairs = tets.iter().flat_map(|t| {
            [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)].map(|(a, b)| (t[a], t[b]))
        });
        assert_eq!(
            Adjacency::of_elements(n as usize, &tets),
            Adjacency::from_pairs(n as usize, pairs)
        );
        let tris: Vec<[u32; 3]> = tets.iter().map(|t| [t[0], t[1], t[2]]).collect();
        let pairs = tris
            .iter()
            .flat_map(|f| [(f[0], f[1]), (f[1], f[2]), (f[2], f[0])]);
        assert_eq!(
            Adjacency::of_elements(n as usize, &tris),
            Adjacency::from_pairs(n as usize, pairs)
        );
    }
}
