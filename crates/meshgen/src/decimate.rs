//! Paired decimation: the same half-edge collapses on the pial and the white surface, so
//! they keep one triangulation and vertex `i` of one still matches vertex `i` of the other.
//!
//! A half-edge collapse `u -> v` removes `u` and keeps `v` where it is, so every vertex
//! that survives is an input vertex at its input position (its index does not change; the
//! removed ones are simply no longer used). The cost is the sum over both surfaces of the
//! quadric error (Garland and Heckbert 1997) of `u`'s and `v`'s accumulated planes at `v`.
//! A collapse is refused when it would join cortex to medial wall, break the link
//! condition (the surface stays a closed manifold), flip or nearly flatten a triangle on
//! either surface, or make a cortex triangle intersect another (of its own surface or of the
//! other one; exact test, faces found through a grid): decimating an intersection-free pair
//! leaves it intersection-free.

use crate::fans::Fans;
use crate::pair::SurfacePair;
use crate::predicates::triangles_intersect;
use crate::MeshgenError;
use dary_heap::OctonaryHeap as BinaryHeap;
use spdeshape_mesh::{vec3, Point};
use std::cmp::Ordering;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// What decimation did.
#[derive(Clone, Debug, serde::Serialize)]
pub struct DecimateReport {
    /// Faces before.
    pub faces_before: usize,
    /// Faces after.
    pub faces_after: usize,
    /// Vertices removed (collapsed into a neighbour).
    pub vertices_removed: usize,
    /// Largest collapse cost accepted (sum of both surfaces' quadric errors, length²).
    pub max_cost: f64,
}

#[derive(Clone, Copy, Default)]
struct Quadric([f64; 10]);

impl Quadric {
    fn plane(a: &Point, b: &Point, c: &Point) -> Quadric {
        let n = vec3::cross(&vec3::sub(b, a), &vec3::sub(c, a));
        let l = vec3::norm(&n);
        if l == 0.0 {
            return Quadric::default();
        }
        let w = 0.5 * l; // area weight
        let u = [n[0] / l, n[1] / l, n[2] / l];
        let d = -vec3::dot(&u, a);
        Quadric([
            w * u[0] * u[0],
            w * u[0] * u[1],
            w * u[0] * u[2],
            w * u[0] * d,
            w * u[1] * u[1],
            w * u[1] * u[2],
            w * u[1] * d,
            w * u[2] * u[2],
            w * u[2] * d,
            w * d * d,
        ])
    }
    fn add(&mut self, o: &Quadric) {
        for k in 0..10 {
            self.0[k] += o.0[k];
        }
    }
    fn eval(&self, x: &Point) -> f64 {
        let q = &self.0;
        let (a, b, c) = (x[0], x[1], x[2]);
        (q[0] * a * a + q[4] * b * b + q[7] * c * c)
            + 2.0 * (q[1] * a * b + q[2] * a * c + q[5] * b * c)
            + 2.0 * (q[3] * a + q[6] * b + q[8] * c)
            + q[9]
    }
}

struct Candidate {
    cost: f64,
    u: u32,
    v: u32,
    stamp: (u32, u32),
}
impl PartialEq for Candidate {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Candidate {}
impl PartialOrd for Candidate {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Candidate {
    fn cmp(&self, o: &Self) -> Ordering {
        // Min-heap on cost, ties by the lower (u, v).
        o.cost
            .total_cmp(&self.cost)
            .then_with(|| (o.u, o.v).cmp(&(self.u, self.v)))
    }
}

/// A uniform grid of face boxes, one per surface: the neighbourhood query of the
/// no-intersection test. Each entry holds a live all-cortex face's box at its current
/// geometry (a face is taken out of its old cells when it moves or goes), so a query reads
/// the boxes without touching the faces, and a box met in several cells is tested once: in
/// the first cell, per axis, of the overlap of its cell range and the query's.
struct Grid {
    cell: f64,
    map: HashMap<(i32, i32, i32), Vec<Entry>, BuildHasherDefault<CellHasher>>,
}

/// One face in one grid cell: its index, box and first cell.
#[derive(Clone, Copy)]
struct Entry {
    face: u32,
    first: [i32; 3],
    lo: Point,
    hi: Point,
}

/// A multiply-rotate hash for grid cells (std's SipHash costs more than the rest of the
/// lookup; the keys are not attacker-controlled).
#[derive(Default)]
struct CellHasher(u64);

impl Hasher for CellHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_i32(&mut self, i: i32) {
        self.write_u64(i as u32 as u64);
    }
    fn write_u64(&mut self, i: u64) {
        self.0 = (self.0.rotate_left(5) ^ i).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

/// A triangle's box: (lower corner, upper corner).
fn bbox(t: [&Point; 3]) -> (Point, Point) {
    let mut lo = *t[0];
    let mut hi = *t[0];
    for p in &t[1..] {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

impl Grid {
    /// The first and last cell of a box, per axis.
    fn range(&self, lo: &Point, hi: &Point) -> ([i32; 3], [i32; 3]) {
        let c = |x: f64| (x / self.cell).floor() as i32;
        (
            [c(lo[0]), c(lo[1]), c(lo[2])],
            [c(hi[0]), c(hi[1]), c(hi[2])],
        )
    }
    fn cells(a: [i32; 3], b: [i32; 3]) -> impl Iterator<Item = (i32, i32, i32)> {
        (a[0]..=b[0]).flat_map(move |x| {
            (a[1]..=b[1]).flat_map(move |y| (a[2]..=b[2]).map(move |z| (x, y, z)))
        })
    }
    fn insert(&mut self, f: u32, t: [&Point; 3]) {
        let (lo, hi) = bbox(t);
        let (a, b) = self.range(&lo, &hi);
        let e = Entry {
            face: f,
            first: a,
            lo,
            hi,
        };
        for c in Self::cells(a, b) {
            self.map.entry(c).or_default().push(e);
        }
    }
    /// Takes face `f`, whose box is that of `t`, out of its cells.
    fn remove(&mut self, f: u32, t: [&Point; 3]) {
        let (lo, hi) = bbox(t);
        let (a, b) = self.range(&lo, &hi);
        for c in Self::cells(a, b) {
            if let Some(v) = self.map.get_mut(&c) {
                if let Some(i) = v.iter().position(|e| e.face == f) {
                    v.swap_remove(i);
                }
            }
        }
    }
    /// The faces whose boxes overlap the box `(lo, hi)` (closed boxes), each once, in no
    /// set order.
    fn near(&self, (lo, hi): &(Point, Point), out: &mut Vec<Entry>) {
        out.clear();
        let (a, b) = self.range(lo, hi);
        for c in Self::cells(a, b) {
            let Some(v) = self.map.get(&c) else { continue };
            let cc = [c.0, c.1, c.2];
            for e in v {
                if (0..3).all(|k| e.first[k].max(a[k]) == cc[k])
                    && overlap(&(e.lo, e.hi), &(*lo, *hi))
                {
                    out.push(*e);
                }
            }
        }
    }
}

/// Whether two closed boxes overlap.
fn overlap(a: &(Point, Point), b: &(Point, Point)) -> bool {
    (0..3).all(|k| a.0[k] <= b.1[k] && b.0[k] <= a.1[k])
}

fn tri<'a>(x: &'a [Point], f: &[u32; 3]) -> [&'a Point; 3] {
    [&x[f[0] as usize], &x[f[1] as usize], &x[f[2] as usize]]
}

/// The vertices two faces share, as (position in `a`, position in `b`) pairs.
#[derive(Default)]
struct Shared {
    pairs: [(usize, usize); 3],
    len: usize,
}

impl Shared {
    fn as_slice(&self) -> &[(usize, usize)] {
        &self.pairs[..self.len]
    }
}

fn shared_of(a: &[u32; 3], b: &[u32; 3]) -> Shared {
    let mut s = Shared::default();
    for i in 0..3 {
        for j in 0..3 {
            if a[i] == b[j] && s.len < 3 {
                s.pairs[s.len] = (i, j);
                s.len += 1;
            }
        }
    }
    s
}

/// Smallest allowed triangle quality `4√3·area / Σ edge²` (1 for equilateral) after a
/// collapse, on either surface, unless the triangle was already worse.
pub(crate) const MIN_QUALITY: f64 = 0.1;

pub(crate) fn quality(a: &Point, b: &Point, c: &Point) -> (Point, f64) {
    let n = vec3::cross(&vec3::sub(b, a), &vec3::sub(c, a));
    let s = vec3::dot(&vec3::sub(b, a), &vec3::sub(b, a))
        + vec3::dot(&vec3::sub(c, b), &vec3::sub(c, b))
        + vec3::dot(&vec3::sub(a, c), &vec3::sub(a, c));
    let q = if s > 0.0 {
        2.0 * 3f64.sqrt() * vec3::norm(&n) / s
    } else {
        0.0
    };
    (n, q)
}

/// Decimates both surfaces to at most `target` faces (or as close as valid collapses
/// allow). Returns the pair (same vertex arrays, fewer faces; removed vertices are unused),
/// the cortex mask with removed vertices set to `false`, and a report.
///
/// # Errors
/// [`MeshgenError::Parameter`] for a target below 4 faces.
pub fn decimate(
    pair: &SurfacePair,
    cortex: &[bool],
    target: usize,
) -> Result<(SurfacePair, Vec<bool>, DecimateReport), MeshgenError> {
    if target < 4 {
        return Err(MeshgenError::Parameter(format!(
            "the decimation target must be at least 4 faces, got {target}"
        )));
    }
    let n = pair.n_vertices();
    let mut fans = Fans::new(n, &pair.faces);
    let mut alive: Vec<bool> = fans.vf.iter().map(|f| !f.is_empty()).collect();
    let xs = [&pair.pial, &pair.white];
    let mut q = [vec![Quadric::default(); n], vec![Quadric::default(); n]];
    for f in &fans.faces {
        for s in 0..2 {
            let x = xs[s];
            let pq = Quadric::plane(&x[f[0] as usize], &x[f[1] as usize], &x[f[2] as usize]);
            for &v in f {
                q[s][v as usize].add(&pq);
            }
        }
    }
    // Grids of the all-cortex faces (the only ones that reach the mesh), cell = 2 mean edges.
    let all_cortex = |f: &[u32; 3]| f.iter().all(|&v| cortex[v as usize]);
    let cell = 2.0 * pair.mean_edge().max(f64::MIN_POSITIVE);
    let mut grids = [
        Grid {
            cell,
            map: HashMap::default(),
        },
        Grid {
            cell,
            map: HashMap::default(),
        },
    ];
    for (i, f) in fans.faces.iter().enumerate() {
        if all_cortex(f) {
            for s in 0..2 {
                grids[s].insert(i as u32, tri(xs[s], f));
            }
        }
    }
    let mut cand = Vec::new();
    let mut stamp = vec![0u32; n];
    let cost = |q: &[Vec<Quadric>; 2], u: usize, v: usize| -> f64 {
        let mut c = 0.0;
        for s in 0..2 {
            let mut m = q[s][u];
            m.add(&q[s][v]);
            c += m.eval(&xs[s][v]).max(0.0);
        }
        c
    };
    let mut heap = BinaryHeap::new();
    let mut blocked = vec![false; n];
    for u in 0..n {
        if !alive[u] {
            continue;
        }
        for v in fans.neighbours(u) {
            if cortex[u] == cortex[v as usize] {
                heap.push(Candidate {
                    cost: cost(&q, u, v as usize),
                    u: u as u32,
                    v,
                    stamp: (0, 0),
                });
            }
        }
    }
    let mut nfaces = fans.faces.len();
    let mut removed = 0usize;
    let mut max_cost: f64 = 0.0;
    while nfaces > target {
        let Some(c) = heap.pop() else { break };
        let (u, v) = (c.u as usize, c.v as usize);
        if !alive[u] || !alive[v] || c.stamp != (stamp[u], stamp[v]) {
            continue;
        }
        // Link condition: u and v share exactly the two vertices opposite their edge.
        let nu = fans.neighbours(u);
        let nv = fans.neighbours(v);
        if nu.binary_search(&(v as u32)).is_err() {
            continue;
        }
        let Some(shared) = fans
            .link(u, v, &nu, &nv)
            .filter(|_| nu.len() >= 3 && nv.len() >= 3)
        else {
            blocked[u] = true;
            continue;
        };
        // No flipped or flattened triangle on either surface.
        let mut ok = true;
        'faces: for &f in &fans.vf[u] {
            let t = fans.faces[f as usize];
            if t.contains(&(v as u32)) {
                continue;
            }
            for x in xs {
                let p = |w: u32| x[w as usize];
                let (n0, q0) = quality(&p(t[0]), &p(t[1]), &p(t[2]));
                let m = t.map(|w| if w as usize == u { v as u32 } else { w });
                let (n1, q1) = quality(&p(m[0]), &p(m[1]), &p(m[2]));
                if vec3::dot(&n0, &n1) <= 0.0 || q1 < MIN_QUALITY.min(q0) {
                    ok = false;
                    break 'faces;
                }
            }
        }
        // No new intersection: each changed all-cortex face against the all-cortex faces
        // near it, on its own surface and on the other one.
        if ok {
            let changed: Vec<(u32, [u32; 3])> = fans.vf[u]
                .iter()
                .filter(|&&f| !fans.faces[f as usize].contains(&(v as u32)))
                .map(|&f| {
                    (
                        f,
                        fans.faces[f as usize].map(|w| if w as usize == u { v as u32 } else { w }),
                    )
                })
                .filter(|(_, m)| all_cortex(m))
                .collect();
            // The changed faces are tested against each other directly (the grid holds
            // them at their geometry before the collapse), and against every other face
            // whose box overlaps theirs: one grid query per pair of surfaces, with the box
            // around all of them.
            'check: for s in 0..2 {
                let boxes: Vec<(Point, Point)> =
                    changed.iter().map(|(_, m)| bbox(tri(xs[s], m))).collect();
                let Some(all) = boxes.iter().copied().reduce(|a, b| {
                    (
                        [a.0[0].min(b.0[0]), a.0[1].min(b.0[1]), a.0[2].min(b.0[2])],
                        [a.1[0].max(b.1[0]), a.1[1].max(b.1[1]), a.1[2].max(b.1[2])],
                    )
                }) else {
                    break;
                };
                for o in 0..2 {
                    grids[o].near(&all, &mut cand);
                    for (&(f, m), bm) in changed.iter().zip(&boxes) {
                        let tm = tri(xs[s], &m);
                        let test = |g: u32, gf: &[u32; 3]| {
                            let sh = if o == s {
                                shared_of(&m, gf)
                            } else {
                                Shared::default()
                            };
                            !(o == s && g == f)
                                && triangles_intersect(tm, tri(xs[o], gf), sh.as_slice())
                        };
                        for &(g, gf) in &changed {
                            if overlap(bm, &bbox(tri(xs[o], &gf))) && test(g, &gf) {
                                ok = false;
                                break 'check;
                            }
                        }
                        for e in &cand {
                            let g = e.face;
                            if !overlap(bm, &(e.lo, e.hi))
                                || shared.contains(&g)
                                || changed.iter().any(|c| c.0 == g)
                            {
                                continue;
                            }
                            if test(g, &fans.faces[g as usize]) {
                                ok = false;
                                break 'check;
                            }
                        }
                    }
                }
            }
            if ok {
                for (f, m) in &changed {
                    for s in 0..2 {
                        grids[s].remove(*f, tri(xs[s], &fans.faces[*f as usize]));
                        grids[s].insert(*f, tri(xs[s], m));
                    }
                }
                for &f in &shared {
                    if all_cortex(&fans.faces[f as usize]) {
                        for s in 0..2 {
                            grids[s].remove(f, tri(xs[s], &fans.faces[f as usize]));
                        }
                    }
                }
            }
        }
        if !ok {
            blocked[u] = true;
            continue;
        }
        fans.collapse(u, v, &shared);
        alive[u] = false;
        for s in 0..2 {
            let qu = q[s][u];
            q[s][v].add(&qu);
        }
        nfaces -= 2;
        removed += 1;
        max_cost = max_cost.max(c.cost);
        // Only v's quadric changed: the candidates on v's edges are renewed; other edges
        // keep their cost, and those of ring vertices whose collapses were refused (their
        // neighbourhood has just changed) are offered again.
        stamp[v] += 1;
        let ring = fans.neighbours(v);
        let push = |heap: &mut BinaryHeap<Candidate>, x: usize, y: usize, stamp: &[u32]| {
            if cortex[x] == cortex[y] {
                heap.push(Candidate {
                    cost: cost(&q, x, y),
                    u: x as u32,
                    v: y as u32,
                    stamp: (stamp[x], stamp[y]),
                });
            }
        };
        for &w in &ring {
            let w = w as usize;
            push(&mut heap, v, w, &stamp);
            push(&mut heap, w, v, &stamp);
            if blocked[w] {
                blocked[w] = false;
                for x in fans.neighbours(w) {
                    if x as usize != v {
                        push(&mut heap, w, x as usize, &stamp);
                    }
                }
            }
        }
        blocked[v] = false;
    }
    let before = fans.faces.len();
    let kept = fans.into_faces();
    let mut c2 = cortex.to_vec();
    for v in 0..n {
        if !alive[v] {
            c2[v] = false;
        }
    }
    let out = SurfacePair {
        pial: pair.pial.clone(),
        white: pair.white.clone(),
        faces: kept,
    };
    let rep = DecimateReport {
        faces_before: before,
        faces_after: out.faces.len(),
        vertices_removed: removed,
        max_cost,
    };
    Ok((out, c2, rep))
}
