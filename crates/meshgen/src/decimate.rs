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
use crate::queue::Queue;
use crate::MeshgenError;
use spdeshape_mesh::{bounding_box, vec3, Point};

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

/// A uniform grid of face boxes, one per surface: the neighbourhood query of the
/// no-intersection test. Each entry holds a live all-cortex face's box at its current
/// geometry (a face is taken out of its old cells when it moves or goes), so a query reads
/// the boxes without touching the faces, and a box met in several cells is tested once: in
/// the first cell, per axis, of the overlap of its cell range and the query's. The cells
/// are one dense array over the box of both surfaces (vertices never move in a half-edge
/// collapse, so every face stays inside it); which faces a query returns does not depend
/// on the cell size.
#[derive(Clone)]
struct Grid {
    origin: Point,
    cell: f64,
    dims: [i32; 3],
    cells: Vec<Vec<Entry>>,
}

/// One face in one grid cell: its box, rounded outward to `f32` (a query may return a
/// face a little beyond its box, never miss one; the exact test decides), its index and
/// its first cell. 36 bytes: the query streams through the cells' entries.
#[derive(Clone, Copy)]
struct Entry {
    lo: [f32; 3],
    hi: [f32; 3],
    face: u32,
    first: [u16; 3],
}

impl Entry {
    fn overlaps(&self, (lo, hi): &(Point, Point)) -> bool {
        (0..3).all(|k| self.lo[k] as f64 <= hi[k] && lo[k] <= self.hi[k] as f64)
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

/// The largest `f32` at most `x` and the smallest at least `x` (`f32::next_down` and
/// `next_up` are newer than the workspace's minimum Rust).
fn f32_below(x: f64) -> f32 {
    let y = x as f32;
    if y as f64 > x {
        -f32_step_up(-y)
    } else {
        y
    }
}
fn f32_above(x: f64) -> f32 {
    let y = x as f32;
    if (y as f64) < x {
        f32_step_up(y)
    } else {
        y
    }
}
/// The next `f32` above a finite `y`.
fn f32_step_up(y: f32) -> f32 {
    if y == 0.0 {
        f32::from_bits(1)
    } else if y > 0.0 {
        f32::from_bits(y.to_bits() + 1)
    } else {
        f32::from_bits(y.to_bits() - 1)
    }
}

impl Grid {
    /// An empty grid over the box of `points` with cells of about `cell` (larger when
    /// that would make more than `max_cells` cells).
    fn new(points: &[&[Point]], cell: f64, max_cells: usize) -> Grid {
        let (mut lo, mut hi) = ([0.0; 3], [0.0; 3]);
        for (i, b) in points.iter().filter_map(|x| bounding_box(x)).enumerate() {
            for k in 0..3 {
                lo[k] = if i == 0 {
                    b.min[k]
                } else {
                    lo[k].min(b.min[k])
                };
                hi[k] = if i == 0 {
                    b.max[k]
                } else {
                    hi[k].max(b.max[k])
                };
            }
        }
        let count = |c: f64| {
            (0..3)
                .map(|k| ((hi[k] - lo[k]) / c).floor().min(1e6) + 1.0)
                .product::<f64>()
        };
        let widest = |c: f64| (0..3).map(|k| (hi[k] - lo[k]) / c).fold(0.0, f64::max);
        let mut cell = cell;
        let max = max_cells.max(1) as f64;
        while count(cell) > max || widest(cell) >= u16::MAX as f64 {
            cell *= (count(cell) / max).cbrt().max(1.01);
        }
        let dims = [0, 1, 2].map(|k| ((hi[k] - lo[k]) / cell).floor() as i32 + 1);
        let total = dims.iter().map(|&d| d as usize).product();
        Grid {
            origin: lo,
            cell,
            dims,
            cells: vec![Vec::new(); total],
        }
    }
    /// The first and last cell of a box, per axis.
    fn range(&self, lo: &Point, hi: &Point) -> ([i32; 3], [i32; 3]) {
        let c = |x: f64, k: usize| {
            (((x - self.origin[k]) / self.cell).floor() as i32).clamp(0, self.dims[k] - 1)
        };
        (
            [c(lo[0], 0), c(lo[1], 1), c(lo[2], 2)],
            [c(hi[0], 0), c(hi[1], 1), c(hi[2], 2)],
        )
    }
    fn index(&self, x: i32, y: i32, z: i32) -> usize {
        ((x as usize * self.dims[1] as usize) + y as usize) * self.dims[2] as usize + z as usize
    }
    fn insert(&mut self, f: u32, t: [&Point; 3]) {
        let (lo, hi) = bbox(t);
        let (a, b) = self.range(&lo, &hi);
        let e = Entry {
            lo: lo.map(f32_below),
            hi: hi.map(f32_above),
            face: f,
            first: a.map(|i| i as u16),
        };
        for x in a[0]..=b[0] {
            for y in a[1]..=b[1] {
                for z in a[2]..=b[2] {
                    let i = self.index(x, y, z);
                    self.cells[i].push(e);
                }
            }
        }
    }
    /// Takes face `f`, whose box is that of `t`, out of its cells.
    fn remove(&mut self, f: u32, t: [&Point; 3]) {
        let (lo, hi) = bbox(t);
        let (a, b) = self.range(&lo, &hi);
        for x in a[0]..=b[0] {
            for y in a[1]..=b[1] {
                for z in a[2]..=b[2] {
                    let i = self.index(x, y, z);
                    let v = &mut self.cells[i];
                    if let Some(j) = v.iter().position(|e| e.face == f) {
                        v.swap_remove(j);
                    }
                }
            }
        }
    }
    /// The faces whose boxes overlap the box `(lo, hi)` (closed boxes), each once, in no
    /// set order.
    fn near(&self, (lo, hi): &(Point, Point), out: &mut Vec<Entry>) {
        out.clear();
        let (a, b) = self.range(lo, hi);
        for x in a[0]..=b[0] {
            for y in a[1]..=b[1] {
                for z in a[2]..=b[2] {
                    let cc = [x, y, z];
                    for e in &self.cells[self.index(x, y, z)] {
                        if (0..3).all(|k| (e.first[k] as i32).max(a[k]) == cc[k])
                            && e.overlaps(&(*lo, *hi))
                        {
                            out.push(*e);
                        }
                    }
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
    // At most 8 cells per face: the cell size only changes how fast a query is.
    let grid = Grid::new(&[&pair.pial, &pair.white], cell, 8 * fans.faces.len());
    let mut grids = [grid.clone(), grid];
    for (i, f) in fans.faces.iter().enumerate() {
        if all_cortex(f) {
            for s in 0..2 {
                grids[s].insert(i as u32, tri(xs[s], f));
            }
        }
    }
    let cost = |q: &[Vec<Quadric>; 2], u: usize, v: usize| -> f64 {
        let mut c = 0.0;
        for s in 0..2 {
            let mut m = q[s][u];
            m.add(&q[s][v]);
            c += m.eval(&xs[s][v]).max(0.0);
        }
        c
    };
    // Buffers reused by every candidate: neighbours of u, v, a ring vertex and v after
    // the collapse; the faces a collapse changes, their boxes and what the grid returns.
    let (mut nu, mut nv, mut nw, mut ring) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut changed: Vec<(u32, [u32; 3])> = Vec::new();
    let mut boxes: Vec<(Point, Point)> = Vec::new();
    let mut cand = Vec::new();
    let mut queue = Queue::new(n);
    let mut blocked = vec![false; n];
    for u in 0..n {
        if !alive[u] {
            continue;
        }
        fans.neighbours_into(u, &mut nu);
        for &v in &nu {
            if cortex[u] == cortex[v as usize] {
                queue.set(u, v, cost(&q, u, v as usize));
            }
        }
        queue.refresh(u);
    }
    let mut nfaces = fans.faces.len();
    let mut removed = 0usize;
    let mut max_cost: f64 = 0.0;
    while nfaces > target {
        let Some((c_cost, u, v)) = queue.pop() else {
            break;
        };
        let (u, v) = (u as usize, v as usize);
        // The queue holds only live edges: a collapse clears u's candidates and those
        // into u, and renews v's.
        debug_assert!(alive[u] && alive[v]);
        // Link condition: u and v share exactly the two vertices opposite their edge.
        fans.neighbours_into(u, &mut nu);
        fans.neighbours_into(v, &mut nv);
        debug_assert!(nu.binary_search(&(v as u32)).is_ok());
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
            changed.clear();
            changed.extend(
                fans.vf[u]
                    .iter()
                    .filter(|&&f| !fans.faces[f as usize].contains(&(v as u32)))
                    .map(|&f| {
                        let m =
                            fans.faces[f as usize]
                                .map(|w| if w as usize == u { v as u32 } else { w });
                        (f, m)
                    })
                    .filter(|(_, m)| all_cortex(m)),
            );
            // The changed faces are tested against each other directly (the grid holds
            // them at their geometry before the collapse), and against every other face
            // whose box overlaps theirs: one grid query per pair of surfaces, with the box
            // around all of them.
            'check: for s in 0..2 {
                boxes.clear();
                boxes.extend(changed.iter().map(|(_, m)| bbox(tri(xs[s], m))));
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
                            if !e.overlaps(bm)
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
        max_cost = max_cost.max(c_cost);
        // Only v's quadric changed: the candidates on v's edges are renewed, u's go (and
        // those into u); other edges keep their cost, and those of ring vertices whose
        // collapses were refused (their neighbourhood has just changed) are offered again.
        queue.clear(u);
        queue.refresh(u);
        queue.clear(v);
        fans.neighbours_into(v, &mut ring);
        for &w in &ring {
            let w = w as usize;
            queue.remove(w, u as u32);
            if cortex[v] == cortex[w] {
                queue.set(v, w as u32, cost(&q, v, w));
                queue.set(w, v as u32, cost(&q, w, v));
            }
            if blocked[w] {
                blocked[w] = false;
                fans.neighbours_into(w, &mut nw);
                for &x in &nw {
                    if x as usize != v && cortex[w] == cortex[x as usize] {
                        queue.set(w, x, cost(&q, w, x as usize));
                    }
                }
            }
            queue.refresh(w);
        }
        queue.refresh(v);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f32_bounds_enclose_the_f64_value() {
        for x in [
            0.0,
            1e-45,
            -1e-45,
            0.1,
            -0.1,
            1.0 / 3.0,
            -7.25,
            1e30,
            -3e-39,
        ] {
            let (lo, hi) = (f32_below(x), f32_above(x));
            assert!(lo as f64 <= x && x <= hi as f64, "{x}");
            assert!(hi as f64 - lo as f64 <= (x.abs() * 2e-7).max(3e-45), "{x}");
        }
    }

    /// The grid returns every live face whose box overlaps the query, once, whatever the
    /// cell size, after insertions and removals.
    #[test]
    fn the_grid_finds_each_overlapping_box_once() {
        let mut s = 99u64;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s % 10_000) as f64 / 1000.0
        };
        let pts: Vec<Point> = (0..300).map(|_| [rnd(), rnd(), rnd()]).collect();
        let faces: Vec<[u32; 3]> = (0..200u32)
            .map(|i| [i, (i * 7 + 1) % 300, (i * 13 + 2) % 300])
            .collect();
        for (cell, max_cells) in [(0.7, 1_000_000), (2.0, 1_000_000), (0.01, 50)] {
            let mut g = Grid::new(&[&pts], cell, max_cells);
            assert!(g.cells.len() <= max_cells.max(1));
            let mut live = vec![false; faces.len()];
            for (i, f) in faces.iter().enumerate() {
                g.insert(i as u32, tri(&pts, f));
                live[i] = true;
            }
            for i in (0..faces.len()).step_by(3) {
                g.remove(i as u32, tri(&pts, &faces[i]));
                live[i] = false;
            }
            let mut out = Vec::new();
            for q in 0..60 {
                let c = [rnd(), rnd(), rnd()];
                let r = 0.3 * (q % 7) as f64;
                let query = (
                    [c[0] - r, c[1] - r, c[2] - r],
                    [c[0] + r, c[1] + r, c[2] + r],
                );
                g.near(&query, &mut out);
                let mut got: Vec<u32> = out.iter().map(|e| e.face).collect();
                got.sort_unstable();
                assert!(
                    got.windows(2).all(|w| w[0] != w[1]),
                    "a face returned twice"
                );
                let exact: Vec<u32> = (0..faces.len() as u32)
                    .filter(|&i| live[i as usize])
                    .filter(|&i| overlap(&bbox(tri(&pts, &faces[i as usize])), &query))
                    .collect();
                // Every overlapping face is found; any other one found is within f32
                // rounding of the query, and live.
                assert!(exact.iter().all(|i| got.binary_search(i).is_ok()));
                for i in got {
                    assert!(live[i as usize]);
                    let (lo, hi) = bbox(tri(&pts, &faces[i as usize]));
                    let grown = (lo.map(|x| x - 1e-5), hi.map(|x| x + 1e-5));
                    assert!(overlap(&grown, &query));
                }
            }
        }
    }
}
