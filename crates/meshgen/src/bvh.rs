//! A static bounding-box tree over triangles, for all pairs of faces whose boxes overlap.
//!
//! Written here rather than taken from parry3d: the one query we need (all overlapping
//! pairs of one soup, filtered by our exact test at the leaves) is 100 lines, while parry3d
//! adds minutes of build and a large dependency tree (measured: about 225 s of build with the rest) and its exact
//! triangle-triangle test, the part that matters, is not public.

use spdeshape_mesh::Point;

#[derive(Clone, Copy, Debug)]
struct Aabb {
    lo: Point,
    hi: Point,
}

impl Aabb {
    fn empty() -> Self {
        Aabb {
            lo: [f64::INFINITY; 3],
            hi: [f64::NEG_INFINITY; 3],
        }
    }
    fn grow(&mut self, o: &Aabb) {
        for k in 0..3 {
            self.lo[k] = self.lo[k].min(o.lo[k]);
            self.hi[k] = self.hi[k].max(o.hi[k]);
        }
    }
    /// Closed overlap: boxes that touch overlap (the exact test decides).
    fn overlaps(&self, o: &Aabb) -> bool {
        (0..3).all(|k| self.lo[k] <= o.hi[k] && o.lo[k] <= self.hi[k])
    }
}

enum Node {
    Leaf { bbox: Aabb, start: u32, end: u32 },
    Inner { bbox: Aabb, left: u32, right: u32 },
}

impl Node {
    fn bbox(&self) -> &Aabb {
        match self {
            Node::Leaf { bbox, .. } | Node::Inner { bbox, .. } => bbox,
        }
    }
}

/// The tree: faces are referred to by their index in the soup it was built from.
pub struct Bvh {
    nodes: Vec<Node>,
    order: Vec<u32>,
    boxes: Vec<Aabb>,
}

const LEAF: usize = 8;

impl Bvh {
    /// Builds the tree over `faces` (indices into `vertices`), splitting at the median
    /// centroid along the longest axis.
    pub fn new(vertices: &[Point], faces: &[[u32; 3]]) -> Self {
        Self::with_margins(vertices, faces, |_| 0.0)
    }

    /// The tree with each face's box grown by `margin(face)` on every side: pairs of faces
    /// closer than the sum of their margins have overlapping boxes.
    pub fn with_margins(
        vertices: &[Point],
        faces: &[[u32; 3]],
        margin: impl Fn(usize) -> f64,
    ) -> Self {
        let boxes: Vec<Aabb> = faces
            .iter()
            .enumerate()
            .map(|(i, f)| {
                let mut b = Aabb::empty();
                for &v in f {
                    let p = vertices[v as usize];
                    b.grow(&Aabb { lo: p, hi: p });
                }
                let m = margin(i);
                for k in 0..3 {
                    b.lo[k] -= m;
                    b.hi[k] += m;
                }
                b
            })
            .collect();
        let mut order: Vec<u32> = (0..faces.len() as u32).collect();
        let mut nodes = Vec::with_capacity(2 * faces.len() / LEAF + 2);
        if !faces.is_empty() {
            build(&boxes, &mut order, 0, &mut nodes);
        }
        Bvh {
            nodes,
            order,
            boxes,
        }
    }

    /// Every pair `(a, b)`, `a < b`, of faces whose boxes overlap and for which
    /// `test(a, b)` holds; sorted. Runs on rayon's threads.
    pub fn self_pairs<F>(&self, test: F) -> Vec<(u32, u32)>
    where
        F: Fn(u32, u32) -> bool + Sync,
    {
        if self.nodes.is_empty() {
            return Vec::new();
        }
        let mut out = self.pairs_within(0, &test, 0);
        for p in &mut out {
            if p.0 > p.1 {
                *p = (p.1, p.0);
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    fn pairs_within<F>(&self, n: u32, test: &F, depth: usize) -> Vec<(u32, u32)>
    where
        F: Fn(u32, u32) -> bool + Sync,
    {
        match &self.nodes[n as usize] {
            Node::Leaf { start, end, .. } => {
                let mut out = Vec::new();
                let items = &self.order[*start as usize..*end as usize];
                for (i, &a) in items.iter().enumerate() {
                    for &b in &items[i + 1..] {
                        if self.boxes[a as usize].overlaps(&self.boxes[b as usize]) && test(a, b) {
                            out.push((a, b));
                        }
                    }
                }
                out
            }
            Node::Inner { left, right, .. } => {
                let (l, r) = (*left, *right);
                if depth < 10 {
                    let ((mut a, b), c) = rayon::join(
                        || {
                            rayon::join(
                                || self.pairs_within(l, test, depth + 1),
                                || self.pairs_within(r, test, depth + 1),
                            )
                        },
                        || self.pairs_between(l, r, test, depth + 1),
                    );
                    a.extend(b);
                    a.extend(c);
                    a
                } else {
                    let mut a = self.pairs_within(l, test, depth + 1);
                    a.extend(self.pairs_within(r, test, depth + 1));
                    a.extend(self.pairs_between(l, r, test, depth + 1));
                    a
                }
            }
        }
    }

    fn pairs_between<F>(&self, x: u32, y: u32, test: &F, depth: usize) -> Vec<(u32, u32)>
    where
        F: Fn(u32, u32) -> bool + Sync,
    {
        let (nx, ny) = (&self.nodes[x as usize], &self.nodes[y as usize]);
        if !nx.bbox().overlaps(ny.bbox()) {
            return Vec::new();
        }
        match (nx, ny) {
            (
                Node::Leaf {
                    start: s0, end: e0, ..
                },
                Node::Leaf {
                    start: s1, end: e1, ..
                },
            ) => {
                let mut out = Vec::new();
                for &a in &self.order[*s0 as usize..*e0 as usize] {
                    let ba = &self.boxes[a as usize];
                    for &b in &self.order[*s1 as usize..*e1 as usize] {
                        if ba.overlaps(&self.boxes[b as usize]) && test(a, b) {
                            out.push((a, b));
                        }
                    }
                }
                out
            }
            (Node::Inner { left, right, .. }, Node::Leaf { .. }) => {
                let mut a = self.pairs_between(*left, y, test, depth + 1);
                a.extend(self.pairs_between(*right, y, test, depth + 1));
                a
            }
            (_, Node::Inner { left, right, .. }) => {
                let (l, r) = (*left, *right);
                if depth < 10 {
                    let (mut a, b) = rayon::join(
                        || self.pairs_between(x, l, test, depth + 1),
                        || self.pairs_between(x, r, test, depth + 1),
                    );
                    a.extend(b);
                    a
                } else {
                    let mut a = self.pairs_between(x, l, test, depth + 1);
                    a.extend(self.pairs_between(x, r, test, depth + 1));
                    a
                }
            }
        }
    }
}

fn build(boxes: &[Aabb], order: &mut [u32], offset: usize, nodes: &mut Vec<Node>) -> u32 {
    let mut bbox = Aabb::empty();
    let mut cbox = Aabb::empty();
    for &i in order.iter() {
        let b = &boxes[i as usize];
        bbox.grow(b);
        let c = [
            0.5 * (b.lo[0] + b.hi[0]),
            0.5 * (b.lo[1] + b.hi[1]),
            0.5 * (b.lo[2] + b.hi[2]),
        ];
        cbox.grow(&Aabb { lo: c, hi: c });
    }
    let id = nodes.len() as u32;
    if order.len() <= LEAF {
        nodes.push(Node::Leaf {
            bbox,
            start: offset as u32,
            end: (offset + order.len()) as u32,
        });
        return id;
    }
    let ext = [
        cbox.hi[0] - cbox.lo[0],
        cbox.hi[1] - cbox.lo[1],
        cbox.hi[2] - cbox.lo[2],
    ];
    let axis = if ext[0] >= ext[1] && ext[0] >= ext[2] {
        0
    } else if ext[1] >= ext[2] {
        1
    } else {
        2
    };
    let mid = order.len() / 2;
    let key = |i: &u32| {
        let b = &boxes[*i as usize];
        b.lo[axis] + b.hi[axis]
    };
    order.select_nth_unstable_by(mid, |a, b| key(a).total_cmp(&key(b)));
    nodes.push(Node::Inner {
        bbox,
        left: 0,
        right: 0,
    });
    let (lo, hi) = order.split_at_mut(mid);
    let l = build(boxes, lo, offset, nodes);
    let r = build(boxes, hi, offset + mid, nodes);
    if let Node::Inner { left, right, .. } = &mut nodes[id as usize] {
        *left = l;
        *right = r;
    }
    id
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_match_brute_force() {
        let m = spdeshape_mesh::shapes::icosphere(3, 1.0);
        let (v, f) = (m.vertices(), m.faces());
        let bvh = Bvh::new(v, f);
        let got = bvh.self_pairs(|_, _| true);
        let mut want = Vec::new();
        for a in 0..f.len() {
            for b in a + 1..f.len() {
                if bvh.boxes[a].overlaps(&bvh.boxes[b]) {
                    want.push((a as u32, b as u32));
                }
            }
        }
        assert_eq!(got, want);
        assert!(!got.is_empty());
    }
}
