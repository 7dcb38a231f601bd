//! Thickness from heat-flow trajectories (docs/math.md §2): streamlines through the tets and the
//! thesis's edge walk on the vertex graph.

use crate::{GrayMatter, HeatField, Label};
use rayon::prelude::*;
use spdeshape_mesh::{vec3, Point};

/// How a trajectory is traced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// RK4 on `u = ∓∇h/|∇h|` (∇h interpolated from the vertex gradients), step `0.1 h̄`,
    /// walking tet to tet, ending where the path leaves through a face of the other surface
    /// (Jones et al. 2000). A failed streamline falls back to the edge walk.
    Streamline,
    /// The thesis's edge walk: from vertex to the neighbour of best `score` with a lower
    /// (ascending: higher) temperature, summing edge lengths. A stuck walk falls back to the
    /// streamline.
    EdgeWalk(Score),
}

/// Edge-walk scores (docs/math.md §2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Score {
    /// `h_m − h_n` (the thesis's flux with k = 1; default).
    Drop,
    /// `(h_m − h_n)/ℓ_mn`.
    Gradient,
    /// `w_mn (h_m − h_n)`, `w_mn = −K_mn` the cotangent weight of the edge: the heat that
    /// flows through it in the P1 discretization (docs/math.md §2).
    Flux,
}

/// How trajectories are traced, by name ([`Method`] without the edge walk's score, which
/// is then the thesis's drop).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TrajectoryKind {
    /// RK4 streamlines of the heat gradient.
    #[default]
    Streamline,
    /// The thesis's edge walk (drop score).
    EdgeWalk,
}

spdeshape_names::named!(TrajectoryKind, "trajectory method" {
    TrajectoryKind::Streamline => "streamline": "RK4 streamlines of the heat gradient",
    TrajectoryKind::EdgeWalk => "edge-walk": "The thesis's edge walk (drop score)",
});

impl From<TrajectoryKind> for Method {
    fn from(k: TrajectoryKind) -> Self {
        match k {
            TrajectoryKind::Streamline => Method::Streamline,
            TrajectoryKind::EdgeWalk => Method::EdgeWalk(Score::Drop),
        }
    }
}

spdeshape_names::named!(Score, "edge-walk score" {
    Score::Drop => "drop": "`h_m − h_n` (the thesis)",
    Score::Gradient => "gradient": "`(h_m − h_n) / length`",
    Score::Flux => "flux": "`w_mn (h_m − h_n)`, the cotangent-weighted flux through the edge",
});

/// The cotangent weight `w_mn = −K_mn = −Σ_{t ∋ m,n} V_t ∇λ_m·∇λ_n` of the edge `mn` (0
/// when `m` and `n` share no tet): the score of [`Score::Flux`].
pub fn cotangent_weight(gm: &GrayMatter<'_>, m: usize, n: usize) -> f64 {
    edge_weight(gm, gm.vertex_tets.neighbours(m), m, n)
}

/// [`cotangent_weight`] with the tets around `m` (`tets_of_m`) given.
fn edge_weight(gm: &GrayMatter<'_>, tets_of_m: &[u32], m: usize, n: usize) -> f64 {
    let v = gm.mesh.vertices();
    let mut k = 0.0;
    for &t in tets_of_m {
        let tet = gm.mesh.tets()[t as usize];
        let (Some(a), Some(b)) = (
            tet.iter().position(|&x| x as usize == m),
            tet.iter().position(|&x| x as usize == n),
        ) else {
            continue;
        };
        if let Some((g, vol)) = spdeshape_fem::tet_gradients(tet.map(|i| &v[i as usize])) {
            k += vol * vec3::dot(&g[a], &g[b]);
        }
    }
    -k
}

/// How a trajectory ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Traced by the requested method.
    Ok,
    /// The requested method failed and the other one succeeded.
    Fallback,
    /// Both failed; the length is NaN.
    Failed,
}

impl Outcome {
    /// The code written to the `trajectory_outcome` point field: 0 traced by the requested
    /// method, 1 by the fallback method, 2 failed (so no output mixes the two estimators
    /// without saying where).
    pub fn code(&self) -> f64 {
        match self {
            Outcome::Ok => 0.0,
            Outcome::Fallback => 1.0,
            Outcome::Failed => 2.0,
        }
    }
}

/// One trajectory from a boundary vertex to the other surface.
#[derive(Clone, Copy, Debug)]
pub struct Trajectory {
    /// Start vertex.
    pub start: u32,
    /// Path length (the thickness at the start vertex); NaN when it failed.
    pub length: f64,
    /// End point on the other surface.
    pub end: Point,
    /// The tet holding the end point and its barycentric coordinates there (so any P1
    /// field, an eigenvector say, can be evaluated at the end point).
    pub end_tet: u32,
    /// Barycentric coordinates of `end` in `end_tet`.
    pub end_bary: [f64; 4],
    /// Which method produced it.
    pub outcome: Outcome,
}

/// Traces from every vertex of `from` (pial: descending to white; white: ascending to
/// pial), in parallel.
pub fn trace_all(
    gm: &GrayMatter<'_>,
    heat: &HeatField,
    from: Label,
    method: Method,
) -> Vec<Trajectory> {
    let starts = gm.vertices_of(from);
    starts
        .par_iter()
        .map(|&s| trace(gm, heat, s, method))
        .collect()
}

/// Traces one trajectory from boundary vertex `s`.
pub fn trace(gm: &GrayMatter<'_>, heat: &HeatField, s: usize, method: Method) -> Trajectory {
    let first = match method {
        Method::Streamline => streamline(gm, heat, s),
        Method::EdgeWalk(score) => edge_walk(gm, heat, s, score),
    };
    if let Some(t) = first {
        return t;
    }
    let second = match method {
        Method::Streamline => edge_walk(gm, heat, s, Score::Drop),
        Method::EdgeWalk(_) => streamline(gm, heat, s),
    };
    match second {
        Some(mut t) => {
            t.outcome = Outcome::Fallback;
            t
        }
        None => Trajectory {
            start: s as u32,
            length: f64::NAN,
            end: gm.mesh.vertices()[s],
            end_tet: u32::MAX,
            end_bary: [f64::NAN; 4],
            outcome: Outcome::Failed,
        },
    }
}

fn target_of(gm: &GrayMatter<'_>, s: usize) -> (Label, f64) {
    match gm.labels[s] {
        Label::Pial => (Label::White, -1.0),
        _ => (Label::Pial, 1.0),
    }
}

/// A tet holding vertex `v` at corner index.
fn corner(gm: &GrayMatter<'_>, t: usize, v: usize) -> [f64; 4] {
    let tet = gm.mesh.tets()[t];
    let mut b = [0.0; 4];
    for k in 0..4 {
        if tet[k] as usize == v {
            b[k] = 1.0;
        }
    }
    b
}

fn edge_walk(gm: &GrayMatter<'_>, heat: &HeatField, s: usize, score: Score) -> Option<Trajectory> {
    let (target, sign) = target_of(gm, s);
    let v = gm.mesh.vertices();
    let adj = &gm.vertex_tets;
    let h = &heat.h;
    let mut m = s;
    let mut length = 0.0;
    for _ in 0..100_000 {
        if gm.labels[m] == target {
            let t = adj.neighbours(m)[0] as usize;
            return Some(Trajectory {
                start: s as u32,
                length,
                end: v[m],
                end_tet: t as u32,
                end_bary: corner(gm, t, m),
                outcome: Outcome::Ok,
            });
        }
        // Neighbours through the incident tets.
        let mut best: Option<(f64, usize)> = None;
        for &t in adj.neighbours(m) {
            for &n in &gm.mesh.tets()[t as usize] {
                let n = n as usize;
                if n == m {
                    continue;
                }
                let d = sign * (h[n] - h[m]);
                if d <= 0.0 {
                    continue;
                }
                let sc = match score {
                    Score::Drop => d,
                    Score::Gradient => d / vec3::dist(&v[m], &v[n]),
                    Score::Flux => d * edge_weight(gm, adj.neighbours(m), m, n),
                };
                if best.is_none_or(|(b, j)| sc > b || (sc == b && n < j)) {
                    best = Some((sc, n));
                }
            }
        }
        let (_, n) = best?;
        length += vec3::dist(&v[m], &v[n]);
        m = n;
    }
    None
}

/// Walks from tet `t` (holding `x`) along the segment to `y`: `Ok(tet holding y)`, or the
/// boundary face crossed first with the crossing point.
enum Walk {
    Inside(usize),
    Exit { tet: usize, face: usize, s: f64 },
    Lost,
}

fn walk(gm: &GrayMatter<'_>, mut t: usize, x: &Point, y: &Point) -> Walk {
    let mut prev = usize::MAX;
    for _ in 0..1000 {
        let bx = gm.barycentric(t, x);
        let by = gm.barycentric(t, y);
        if by.iter().all(|&b| b >= -1e-12) {
            return Walk::Inside(t);
        }
        // Leave through the face whose coordinate reaches 0 first along x -> y.
        let mut best = (f64::INFINITY, usize::MAX);
        for i in 0..4 {
            if by[i] < -1e-12 {
                // Already outside through this face (round-off at x): leave at once.
                let s = if bx[i] > by[i] {
                    (bx[i] / (bx[i] - by[i])).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                if s < best.0 {
                    best = (s, i);
                }
            }
        }
        let (s, face) = best;
        if face == usize::MAX {
            return Walk::Lost;
        }
        let next = gm.neighbours[t][face];
        if next == u32::MAX {
            return Walk::Exit { tet: t, face, s };
        }
        let next = next as usize;
        if next == prev {
            // Numerical ping-pong across a face: accept the point in this tet.
            return Walk::Inside(t);
        }
        prev = t;
        t = next;
    }
    Walk::Lost
}

/// The unit direction field at `x` in tet `t` (sign +1 ascends h, -1 descends).
fn direction(
    gm: &GrayMatter<'_>,
    heat: &HeatField,
    t: usize,
    x: &Point,
    sign: f64,
) -> Option<Point> {
    let b = gm.barycentric(t, x);
    let tet = gm.mesh.tets()[t];
    let mut g = [0.0; 3];
    for k in 0..4 {
        let vg = heat.vertex_gradient[tet[k] as usize];
        for c in 0..3 {
            g[c] += b[k] * vg[c];
        }
    }
    let mut l = vec3::norm(&g);
    if !(l > 0.0) {
        g = heat.tet_gradient[t];
        l = vec3::norm(&g);
        if !(l > 0.0) {
            return None;
        }
    }
    if l < heat.tiny_gradient {
        return None;
    }
    Some([sign * g[0] / l, sign * g[1] / l, sign * g[2] / l])
}

fn add(x: &Point, d: &Point, s: f64) -> Point {
    [x[0] + s * d[0], x[1] + s * d[1], x[2] + s * d[2]]
}

/// The length of the streamline from the point `x` of a boundary face of tet `t` on side
/// `from` (pial descends to white, white ascends to pial) to the other surface: thickness
/// at a place of the surface that is no mesh vertex (docs/math.md §2.5), by the same RK4
/// streamline as from a vertex, started along the direction field at `x`. `None` when the
/// path is lost or the field vanishes there.
pub fn streamline_from_point(
    gm: &GrayMatter<'_>,
    heat: &HeatField,
    t: usize,
    x: &Point,
    from: Label,
) -> Option<f64> {
    let (target, sign) = if from == Label::Pial {
        (Label::White, -1.0)
    } else {
        (Label::Pial, 1.0)
    };
    let d0 = direction(gm, heat, t, x, sign)?;
    follow(gm, heat, u32::MAX, t, *x, d0, target, sign).map(|tr| tr.length)
}

fn streamline(gm: &GrayMatter<'_>, heat: &HeatField, s: usize) -> Option<Trajectory> {
    let (target, sign) = target_of(gm, s);
    let v = gm.mesh.vertices();
    let step = 0.1 * gm.mean_edge;
    // Start: the vertex gradient points into the domain; find the incident tet holding a
    // point a little along it.
    let g = heat.vertex_gradient[s];
    let gl = vec3::norm(&g);
    if !(gl > heat.tiny_gradient) {
        return None;
    }
    let d0 = [sign * g[0] / gl, sign * g[1] / gl, sign * g[2] / gl];
    let x = v[s];
    let probe = add(&x, &d0, 1e-3 * step);
    let mut t = usize::MAX;
    for &c in gm.vertex_tets.neighbours(s) {
        if gm
            .barycentric(c as usize, &probe)
            .iter()
            .all(|&b| b >= -1e-9)
        {
            t = c as usize;
            break;
        }
    }
    if t == usize::MAX {
        // A thin cap of tets around the vertex that the gradient direction misses: start
        // in the incident tet whose centroid lies most along it.
        let tets = gm.mesh.tets();
        let mut best = f64::NEG_INFINITY;
        for &c in gm.vertex_tets.neighbours(s) {
            let tet = tets[c as usize];
            let mut m = [0.0; 3];
            for &i in &tet {
                for k in 0..3 {
                    m[k] += 0.25 * v[i as usize][k];
                }
            }
            let dir = vec3::sub(&m, &x);
            let cos = vec3::dot(&dir, &d0) / vec3::norm(&dir).max(f64::MIN_POSITIVE);
            if cos > best {
                best = cos;
                t = c as usize;
            }
        }
        if t == usize::MAX {
            return None;
        }
    }
    follow(gm, heat, s as u32, t, x, d0, target, sign)
}

/// The RK4 streamline from `x` in tet `t`, first along `d0`, to the `target` surface
/// (`sign` −1 descends the heat, +1 ascends); `start` names the start vertex in the result.
#[allow(clippy::too_many_arguments)]
fn follow(
    gm: &GrayMatter<'_>,
    heat: &HeatField,
    start: u32,
    t: usize,
    x: Point,
    d0: Point,
    target: Label,
    sign: f64,
) -> Option<Trajectory> {
    let step = 0.1 * gm.mean_edge;
    let mut t = t;
    let mut x = x;
    let mut length = 0.0;
    // The outward normal of a boundary face (not the target) the path last ran into: the
    // flux is tangent to a natural boundary, so the path slides along it.
    let mut wall: Option<Point> = None;
    let mut last = d0;
    for _ in 0..10_000 {
        // RK4 stages, each located by walking from the current tet. Where the field
        // vanishes (a tet with all corners on one surface) the path keeps its direction.
        let k1 = direction(gm, heat, t, &x, sign).unwrap_or(last);
        last = k1;
        let stage = |y: Point| -> Option<Point> {
            match walk(gm, t, &x, &y) {
                Walk::Inside(u) => Some(direction(gm, heat, u, &y, sign).unwrap_or(k1)),
                _ => None,
            }
        };
        let y = match (|| {
            let k2 = stage(add(&x, &k1, 0.5 * step))?;
            let k3 = stage(add(&x, &k2, 0.5 * step))?;
            let k4 = stage(add(&x, &k3, step))?;
            let mut d = [0.0; 3];
            for c in 0..3 {
                d[c] = (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]) / 6.0;
            }
            Some(add(&x, &d, step))
        })() {
            Some(y) => y,
            // Near the boundary a stage can fall outside: an Euler step instead.
            None => add(&x, &k1, step),
        };
        let y = match wall {
            Some(n) => {
                let d = vec3::sub(&y, &x);
                let out = vec3::dot(&d, &n);
                if out > 0.0 {
                    add(&y, &n, -out)
                } else {
                    y
                }
            }
            None => y,
        };
        match walk(gm, t, &x, &y) {
            Walk::Inside(u) => {
                length += vec3::dist(&x, &y);
                x = y;
                t = u;
                wall = None;
            }
            Walk::Exit { tet, face, s: f } => {
                let p = [
                    x[0] + f * (y[0] - x[0]),
                    x[1] + f * (y[1] - x[1]),
                    x[2] + f * (y[2] - x[2]),
                ];
                if gm.face_label(tet, face) != target {
                    // Reached the target anyway (at an edge shared with a target face)?
                    let hp = interpolate(gm, &heat.h, tet, &p);
                    let reached = if sign < 0.0 {
                        hp <= 1e-9
                    } else {
                        hp >= 1.0 - 1e-9
                    };
                    if !reached {
                        length += vec3::dist(&x, &p);
                        x = p;
                        t = tet;
                        wall = Some(outward_normal(gm, tet, face)?);
                        continue;
                    }
                }
                length += vec3::dist(&x, &p);
                let mut b = gm.barycentric(tet, &p);
                b[face] = 0.0;
                let sum: f64 = b.iter().map(|z| z.max(0.0)).sum();
                let b = b.map(|z| z.max(0.0) / sum);
                return Some(Trajectory {
                    start,
                    length,
                    end: p,
                    end_tet: tet as u32,
                    end_bary: b,
                    outcome: Outcome::Ok,
                });
            }
            Walk::Lost => return None,
        }
    }
    None
}

fn interpolate(gm: &GrayMatter<'_>, f: &[f64], t: usize, x: &Point) -> f64 {
    let b = gm.barycentric(t, x);
    let tet = gm.mesh.tets()[t];
    (0..4).map(|k| b[k] * f[tet[k] as usize]).sum()
}

/// Unit outward normal of face `face` (opposite corner `face`) of tet `t`.
fn outward_normal(gm: &GrayMatter<'_>, t: usize, face: usize) -> Option<Point> {
    let tet = gm.mesh.tets()[t];
    let v = gm.mesh.vertices();
    let (g, _) = spdeshape_fem::tet_gradients(tet.map(|i| &v[i as usize]))?;
    let l = vec3::norm(&g[face]);
    (l > 0.0).then(|| [-g[face][0] / l, -g[face][1] / l, -g[face][2] / l])
}
