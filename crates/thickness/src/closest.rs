//! The FreeSurfer-style thickness baseline (Fischl and Dale 2000; docs/math.md §2): at each
//! vertex, the distance to the closest point of the *other* surface, and per input vertex
//! the mean of its pial-to-white and white-to-pial distances, capped (5 mm by default).

use crate::{GrayMatter, Label, ThicknessError};
use rayon::prelude::*;
use spdeshape_mesh::{vec3, Point, TET_FACES};

/// A triangle soup with exact closest-point queries: a bounding-box tree over its faces.
///
/// Written here rather than taken from a crate: the query is a branch-and-bound descent of
/// 60 lines, while the geometry crates that have it (parry3d) add minutes of build for one
/// function (docs/math.md §2.5 records the choice).
pub struct Soup {
    vertices: Vec<Point>,
    faces: Vec<[u32; 3]>,
    /// The tree's nodes; node 0 is the root.
    nodes: Vec<BoxNode>,
    /// Face indices in leaf order: a leaf holds `order[start..start + count]`.
    order: Vec<u32>,
}

/// A node of [`Soup`]'s tree: the box of its faces; a leaf (`count > 0`) holds `count`
/// faces from `start` in the order, an inner node its children at `start` and `start + 1`.
#[derive(Clone, Copy)]
struct BoxNode {
    lo: Point,
    hi: Point,
    start: u32,
    count: u32,
}

/// Faces per leaf at most.
const LEAF: usize = 4;

impl BoxNode {
    /// Squared distance from `q` to the box (0 inside).
    fn distance2(&self, q: &Point) -> f64 {
        let mut d = 0.0;
        for k in 0..3 {
            let e = (self.lo[k] - q[k]).max(0.0).max(q[k] - self.hi[k]);
            d += e * e;
        }
        d
    }
}

impl Soup {
    /// A soup of `faces` on `vertices` (unused vertices are fine).
    ///
    /// # Errors
    /// [`ThicknessError::Labels`] for a soup without faces; [`ThicknessError::Parameter`]
    /// for a face with a corner beyond the vertices.
    pub fn new(vertices: Vec<Point>, faces: Vec<[u32; 3]>) -> Result<Self, ThicknessError> {
        if faces.is_empty() {
            return Err(ThicknessError::Labels(
                "a surface of the gray-matter mesh has no boundary triangle".into(),
            ));
        }
        if let Some((i, f)) = faces
            .iter()
            .enumerate()
            .find(|(_, f)| f.iter().any(|&v| v as usize >= vertices.len()))
        {
            return Err(ThicknessError::Parameter(format!(
                "triangle {i} of the soup ({f:?}) refers to a vertex beyond its {} vertices",
                vertices.len()
            )));
        }
        let bounds = |f: &[u32; 3]| {
            let (mut lo, mut hi) = (vertices[f[0] as usize], vertices[f[0] as usize]);
            for &v in &f[1..] {
                let p = vertices[v as usize];
                for k in 0..3 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            (lo, hi)
        };
        let boxes: Vec<(Point, Point)> = faces.iter().map(bounds).collect();
        let centre = |f: u32| {
            let (lo, hi) = boxes[f as usize];
            [lo[0] + hi[0], lo[1] + hi[1], lo[2] + hi[2]]
        };
        let mut order: Vec<u32> = (0..faces.len() as u32).collect();
        let mut nodes = vec![BoxNode {
            lo: [0.0; 3],
            hi: [0.0; 3],
            start: 0,
            count: 0,
        }];
        // Top-down median splits along the longest axis of the box centres.
        let mut todo = vec![(0usize, 0usize, faces.len())];
        while let Some((node, start, end)) = todo.pop() {
            let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
            let (mut clo, mut chi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
            for &f in &order[start..end] {
                let (l, h) = boxes[f as usize];
                let c = centre(f);
                for k in 0..3 {
                    lo[k] = lo[k].min(l[k]);
                    hi[k] = hi[k].max(h[k]);
                    clo[k] = clo[k].min(c[k]);
                    chi[k] = chi[k].max(c[k]);
                }
            }
            nodes[node].lo = lo;
            nodes[node].hi = hi;
            if end - start <= LEAF {
                nodes[node].start = start as u32;
                nodes[node].count = (end - start) as u32;
                continue;
            }
            let axis = (0..3)
                .max_by(|&a, &b| (chi[a] - clo[a]).total_cmp(&(chi[b] - clo[b])))
                .unwrap_or(0);
            let mid = start + (end - start) / 2;
            order[start..end].select_nth_unstable_by(mid - start, |&a, &b| {
                centre(a)[axis].total_cmp(&centre(b)[axis]).then(a.cmp(&b))
            });
            let left = nodes.len();
            nodes[node].start = left as u32;
            for _ in 0..2 {
                nodes.push(BoxNode {
                    lo: [0.0; 3],
                    hi: [0.0; 3],
                    start: 0,
                    count: 0,
                });
            }
            todo.push((left, start, mid));
            todo.push((left + 1, mid, end));
        }
        Ok(Soup {
            vertices,
            faces,
            nodes,
            order,
        })
    }

    /// Distance from `q` to the closest point of the soup (see [`Soup::closest`]).
    pub fn distance(&self, q: &Point) -> f64 {
        self.closest(q).distance
    }

    /// The closest point of the soup to `q`: its face, barycentric coordinates on that
    /// face's corners and the distance. Exact: the tree is descended nearer box first, and
    /// a box is left out only when it is farther than the best distance found (with a
    /// relative margin of 1e-12 for the rounding of the two distances). Of faces at the
    /// same distance, the one with the lowest index.
    pub fn closest(&self, q: &Point) -> Closest {
        let mut best = Closest {
            index: 0,
            face: [0; 3],
            weights: [1.0, 0.0, 0.0],
            distance: f64::INFINITY,
        };
        let mut stack: Vec<(u32, f64)> = Vec::with_capacity(64);
        stack.push((0, self.nodes[0].distance2(q)));
        while let Some((n, d2)) = stack.pop() {
            let limit = best.distance * best.distance * (1.0 + 1e-12);
            if d2 > limit {
                continue;
            }
            let node = self.nodes[n as usize];
            if node.count > 0 {
                let (s, c) = (node.start as usize, node.count as usize);
                for &f in &self.order[s..s + c] {
                    let t = self.faces[f as usize];
                    let (p, w) = vec3::closest_on_triangle(
                        q,
                        &self.vertices[t[0] as usize],
                        &self.vertices[t[1] as usize],
                        &self.vertices[t[2] as usize],
                    );
                    let d = vec3::dist(q, &p);
                    if d < best.distance || (d == best.distance && f < best.index) {
                        best = Closest {
                            index: f,
                            face: t,
                            weights: w,
                            distance: d,
                        };
                    }
                }
            } else {
                let (a, b) = (node.start, node.start + 1);
                let (da, db) = (
                    self.nodes[a as usize].distance2(q),
                    self.nodes[b as usize].distance2(q),
                );
                // The nearer child is popped first.
                if da <= db {
                    stack.push((b, db));
                    stack.push((a, da));
                } else {
                    stack.push((a, da));
                    stack.push((b, db));
                }
            }
        }
        best
    }
}

/// The answer of [`Soup::closest`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    /// The face's index in the soup.
    pub index: u32,
    /// The face's three vertices.
    pub face: [u32; 3],
    /// Barycentric coordinates of the closest point on `face` (non-negative, sum 1).
    pub weights: [f64; 3],
    /// Distance from the query.
    pub distance: f64,
}

pub use spdeshape_mesh::vec3::point_triangle;

/// The boundary triangles of one side of a gray-matter mesh (all three corners on it).
pub fn side_faces(gm: &GrayMatter<'_>, side: Label) -> Vec<[u32; 3]> {
    side_faces_of_tets(gm, side).0
}

/// [`side_faces`] and, for each, the tet it bounds.
pub fn side_faces_of_tets(gm: &GrayMatter<'_>, side: Label) -> (Vec<[u32; 3]>, Vec<u32>) {
    let tets = gm.mesh.tets();
    let (mut faces, mut of) = (Vec::new(), Vec::new());
    for (t, nb) in gm.neighbours.iter().enumerate() {
        for i in 0..4 {
            if nb[i] == u32::MAX && gm.face_label(t, i) == side {
                faces.push(TET_FACES[i].map(|c| tets[t][c]));
                of.push(t as u32);
            }
        }
    }
    (faces, of)
}

/// Per vertex of `from`: the distance to the other surface (capped at `cap`), as
/// `(vertex, distance)` in vertex order.
///
/// # Errors
/// [`ThicknessError::Labels`] when the other surface has no boundary triangle.
pub fn closest_point(
    gm: &GrayMatter<'_>,
    from: Label,
    cap: f64,
) -> Result<Vec<(u32, f64)>, ThicknessError> {
    let other = if from == Label::Pial {
        Label::White
    } else {
        Label::Pial
    };
    let soup = Soup::new(gm.mesh.vertices().to_vec(), side_faces(gm, other))?;
    let v = gm.mesh.vertices();
    Ok(gm
        .vertices_of(from)
        .par_iter()
        .map(|&i| (i as u32, soup.distance(&v[i]).min(cap)))
        .collect())
}

/// The FreeSurfer-style thickness per input-surface vertex (docs/math.md §2):
/// `min(cap, ½[dist(w_v, Pial) + dist(p_v, White)])`, the cap applied to the mean of the
/// two directions (as `mris_thickness` truncates the thickness), not to each direction;
/// NaN where the vertex has no copy in the mesh (the medial wall).
///
/// # Errors
/// As [`closest_point`]; [`ThicknessError::Parameter`] for a cap that is not positive.
pub fn closest_point_thickness(gm: &GrayMatter<'_>, cap: f64) -> Result<Vec<f64>, ThicknessError> {
    if !(cap > 0.0) {
        return Err(ThicknessError::Parameter(format!(
            "the thickness cap must be positive, got {cap}"
        )));
    }
    let mut values = closest_point(gm, Label::Pial, f64::INFINITY)?;
    values.extend(closest_point(gm, Label::White, f64::INFINITY)?);
    Ok(capped_mean(gm, &values, cap))
}

/// The per-input mean of uncapped one-direction distances `values` (from
/// [`closest_point`] with an infinite cap), then truncated at `cap`: the rule of
/// [`closest_point_thickness`], for a caller that has the distances already.
pub fn capped_mean(gm: &GrayMatter<'_>, values: &[(u32, f64)], cap: f64) -> Vec<f64> {
    gm.per_input(values)
        .into_iter()
        .map(|x| if x.is_nan() { x } else { x.min(cap) })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tree_finds_the_closest_face_of_a_brute_force_scan() {
        // Triangles of mixed sizes (a few 10 times the rest, as after a decimation) and
        // queries around and among them; a fixed linear congruential sequence.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut vertices = Vec::new();
        let mut faces = Vec::new();
        for i in 0..2000u32 {
            let c = [20.0 * next(), 20.0 * next(), 20.0 * next()];
            let size = if i % 50 == 0 { 10.0 } else { 1.0 };
            for _ in 0..3 {
                vertices.push([
                    c[0] + size * (next() - 0.5),
                    c[1] + size * (next() - 0.5),
                    c[2] + size * (next() - 0.5),
                ]);
            }
            faces.push([3 * i, 3 * i + 1, 3 * i + 2]);
        }
        // Two faces sharing an edge: a query beyond the edge is at one distance from both.
        let n = vertices.len() as u32;
        vertices.extend([
            [30.0, 0.0, 0.0],
            [30.0, 1.0, 0.0],
            [31.0, 0.0, 0.0],
            [29.0, 0.0, 0.0],
        ]);
        faces.extend([[n + 3, n, n + 1], [n, n + 2, n + 1]]);
        let soup = Soup::new(vertices.clone(), faces.clone()).unwrap();
        let mut queries: Vec<Point> = (0..3000)
            .map(|_| {
                [
                    24.0 * next() - 2.0,
                    24.0 * next() - 2.0,
                    24.0 * next() - 2.0,
                ]
            })
            .collect();
        queries.push([30.0, 0.5, 3.0]);
        for q in &queries {
            let got = soup.closest(q);
            let (mut best, mut at) = (f64::INFINITY, 0u32);
            for (f, t) in faces.iter().enumerate() {
                let v = t.map(|i| vertices[i as usize]);
                let d = vec3::dist(q, &vec3::closest_on_triangle(q, &v[0], &v[1], &v[2]).0);
                if d < best {
                    (best, at) = (d, f as u32);
                }
            }
            assert_eq!(got.distance, best, "{q:?}");
            assert_eq!(got.index, at, "{q:?}: the lowest face index of a tie");
            assert_eq!(got.face, faces[at as usize]);
            let w = got.weights;
            assert!(w.iter().all(|&x| x >= 0.0) && (w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        assert_eq!(soup.closest(&[30.0, 0.5, 3.0]).index, 2000);
        let bad = Soup::new(vertices.clone(), vec![[0, 1, vertices.len() as u32]]);
        assert!(matches!(bad, Err(ThicknessError::Parameter(_))));
    }
}
