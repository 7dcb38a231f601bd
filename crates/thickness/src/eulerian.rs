//! Eulerian thickness (Yezzi & Prince 2003) on the steady heat field (docs/math.md §2):
//! with the unit tangent field `T = ∇h/|∇h|` (pointing from white to pial), the lengths
//! `L0` (from the white surface, `∇L0·T = 1`, `L0 = 0` on white) and `L1` (from the pial
//! surface, `−∇L1·T = 1`, `L1 = 0` on pial) solved by upwind sweeps; the thickness at any
//! point is `L0 + L1`, the length of the streamline through it, with no tracing.
//!
//! The sweep is a first-order semi-Lagrangian scheme on the tets: vertices are visited in
//! order of `h` (ascending for `L0`, descending for `L1`); at each, the characteristic
//! through the vertex is followed upwind to the opposite face of the incident tet it
//! crosses, and `L` there is interpolated from that face's vertices, all visited before.
//! Written here: no crate solves transport equations on tet meshes.

use crate::{GrayMatter, HeatField, Label};
use spdeshape_mesh::{vec3, Point};

/// The two lengths per mesh vertex (NaN where the upwind value could not be found).
#[derive(Clone, Debug)]
pub struct Eulerian {
    /// Distance from the white surface along the field lines, `#V`.
    pub l0: Vec<f64>,
    /// Distance from the pial surface along the field lines, `#V`.
    pub l1: Vec<f64>,
    /// Vertices (counted once per sweep) whose upwind characteristic hit no face with known
    /// values even in the second pass and kept the nearest known neighbour's value plus
    /// the edge length.
    pub fallbacks: usize,
}

impl Eulerian {
    /// The thickness `L0 + L1` at every vertex.
    pub fn thickness(&self) -> Vec<f64> {
        self.l0.iter().zip(&self.l1).map(|(a, b)| a + b).collect()
    }

    /// `(vertex, thickness)` for the boundary vertices of `side` (at a pial vertex `L0`,
    /// at a white vertex `L1`), ready for [`GrayMatter::per_input`].
    pub fn of_side(&self, gm: &GrayMatter<'_>, side: Label) -> Vec<(u32, f64)> {
        gm.vertices_of(side)
            .into_iter()
            .map(|v| (v as u32, self.l0[v] + self.l1[v]))
            .collect()
    }
}

/// The ray `x + s·d` (`s > 0`) against the triangle `a b c`: `(s, [α, β, γ])` with the hit
/// point `α a + β b + γ c`, when it hits (within a small tolerance of the edges).
fn ray_triangle(x: &Point, d: &Point, a: &Point, b: &Point, c: &Point) -> Option<(f64, [f64; 3])> {
    // Möller–Trumbore.
    let e1 = vec3::sub(b, a);
    let e2 = vec3::sub(c, a);
    let p = vec3::cross(d, &e2);
    let det = vec3::dot(&e1, &p);
    if det.abs() < 1e-300 {
        return None;
    }
    let t = vec3::sub(x, a);
    let u = vec3::dot(&t, &p) / det;
    let q = vec3::cross(&t, &e1);
    let v = vec3::dot(d, &q) / det;
    let s = vec3::dot(&e2, &q) / det;
    let tol = 1e-9;
    if s > 0.0 && u >= -tol && v >= -tol && u + v <= 1.0 + tol {
        Some((s, [1.0 - u - v, u, v]))
    } else {
        None
    }
}

/// The upwind estimate at `i`: along `d` to the opposite face of each incident tet, `s`
/// plus `L` interpolated there, the smallest over the tets whose face values the hit point
/// needs are `known` (a vertex of weight 0 need not be).
fn ray_estimate(gm: &GrayMatter<'_>, i: usize, d: &Point, l: &[f64], known: &[bool]) -> f64 {
    let v = gm.mesh.vertices();
    let mut best = f64::INFINITY;
    for &t in gm.vertex_tets.neighbours(i) {
        let tet = gm.mesh.tets()[t as usize];
        let others: Vec<usize> = tet
            .iter()
            .map(|&x| x as usize)
            .filter(|&x| x != i)
            .collect();
        let (a, b, c) = (&v[others[0]], &v[others[1]], &v[others[2]]);
        if let Some((s, w)) = ray_triangle(&v[i], d, a, b, c) {
            let w = w.map(|x| x.clamp(0.0, 1.0));
            if (0..3).any(|k| w[k] > 1e-9 && !known[others[k]]) {
                continue;
            }
            let val = |k: usize| {
                if w[k] > 1e-9 {
                    w[k] * l[others[k]]
                } else {
                    0.0
                }
            };
            best = best.min(s + val(0) + val(1) + val(2));
        }
    }
    best
}

/// One sweep: `L = 0` on `source`, visiting vertices by `h` in `order`, following
/// `upwind(v)` (the direction the characteristic comes from). Where no upwind face is
/// known yet (a face vertex level with `v` but visited later), the nearest known
/// neighbour plus the edge stands in, and a second pass in the same order replaces it by
/// the upwind estimate, all values then known. `fallbacks` counts the vertices left
/// without one.
fn sweep(
    gm: &GrayMatter<'_>,
    order: &[usize],
    source: Label,
    upwind: &dyn Fn(usize) -> Option<Point>,
    fallbacks: &mut usize,
) -> Vec<f64> {
    let n = gm.labels.len();
    let v = gm.mesh.vertices();
    let tets = gm.mesh.tets();
    let mut l = vec![f64::NAN; n];
    let mut done = vec![false; n];
    let mut fell_back = vec![false; n];
    for &i in order {
        if gm.labels[i] == source {
            l[i] = 0.0;
            done[i] = true;
        }
    }
    for &i in order {
        if done[i] {
            continue;
        }
        let mut best = upwind(i).map_or(f64::INFINITY, |d| ray_estimate(gm, i, &d, &l, &done));
        if !best.is_finite() {
            for &t in gm.vertex_tets.neighbours(i) {
                for &x in &tets[t as usize] {
                    let x = x as usize;
                    if x != i && done[x] {
                        best = best.min(l[x] + vec3::dist(&v[i], &v[x]));
                    }
                }
            }
            fell_back[i] = best.is_finite();
        }
        if best.is_finite() {
            l[i] = best;
            done[i] = true;
        }
    }
    for &i in order {
        if fell_back[i] {
            if let Some(d) = upwind(i) {
                let est = ray_estimate(gm, i, &d, &l, &done);
                if est.is_finite() {
                    l[i] = est;
                    fell_back[i] = false;
                }
            }
        }
    }
    *fallbacks += fell_back.iter().filter(|&&f| f).count();
    l
}

/// The Eulerian lengths on the heat field `heat` of `gm`.
pub fn eulerian(gm: &GrayMatter<'_>, heat: &HeatField) -> Eulerian {
    let n = gm.labels.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| heat.h[a].total_cmp(&heat.h[b]).then(a.cmp(&b)));
    let unit = |i: usize, sign: f64| -> Option<Point> {
        let g = heat.vertex_gradient[i];
        let l = vec3::norm(&g);
        (l > heat.tiny_gradient).then(|| [sign * g[0] / l, sign * g[1] / l, sign * g[2] / l])
    };
    let mut fallbacks = 0;
    // L0 comes from the white side: upwind is against T.
    let l0 = sweep(gm, &order, Label::White, &|i| unit(i, -1.0), &mut fallbacks);
    order.reverse();
    // L1 comes from the pial side: upwind is along T.
    let l1 = sweep(gm, &order, Label::Pial, &|i| unit(i, 1.0), &mut fallbacks);
    Eulerian { l0, l1, fallbacks }
}
