//! Mesh saliency (Lee, Varshney, Jacobs, SIGGRAPH 2005; docs/math.md §8) and the
//! accumulated-curvature curve (thesis §5.3.2.1; docs/math.md §8).

use crate::LandmarkError;
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;
use spdeshape_descriptors::{curvatures, z_score};
use spdeshape_mesh::{vec3, TriMesh};

/// Mesh saliency settings.
#[derive(Clone, Debug)]
pub struct SaliencyParams {
    /// `ε` as a fraction of the bounding-box diagonal (0.3 %).
    pub eps_fraction: f64,
    /// Scales `σ_i = s ε` (2, 3, 4, 5, 6).
    pub scales: Vec<f64>,
    /// The local-maximum window of the suppression, in rings (1: a vertex greater than
    /// all its one-ring neighbours, the paper's and the default).
    pub window_rings: usize,
}

impl Default for SaliencyParams {
    fn default() -> Self {
        SaliencyParams {
            eps_fraction: 0.003,
            scales: vec![2.0, 3.0, 4.0, 5.0, 6.0],
            window_rings: 1,
        }
    }
}

/// The vertices within `rings` rings of `v` (itself excluded), sorted.
fn ring_window(adj: &spdeshape_mesh::Adjacency, v: usize, rings: usize) -> Vec<u32> {
    let mut seen = vec![v as u32];
    let mut front = vec![v as u32];
    for _ in 0..rings {
        let mut next = Vec::new();
        for &u in &front {
            for &w in adj.neighbours(u as usize) {
                if !seen.contains(&w) {
                    seen.push(w);
                    next.push(w);
                }
            }
        }
        front = next;
    }
    seen.retain(|&u| u as usize != v);
    seen.sort_unstable();
    seen
}

/// Per-vertex mesh saliency: the Meyer mean curvature `C`, its Gaussian-weighted averages
/// `G(v,σ)` over the Euclidean ball of radius `2σ`, per scale `S_i = |G(v,σ_i) −
/// G(v,2σ_i)|` divided by its maximum (so in [0,1], the maximum 1) and multiplied by
/// `(1 − m̄_i)²` (`m̄_i` the mean of the local maxima over a window of
/// [`SaliencyParams::window_rings`] rings, the global one excluded), summed over the scales.
///
/// # Errors
/// [`LandmarkError::Parameter`] for an empty mesh or bad parameters.
pub fn mesh_saliency(mesh: &TriMesh, params: &SaliencyParams) -> Result<Vec<f64>, LandmarkError> {
    let n = mesh.n_vertices();
    let bb = mesh
        .bounding_box()
        .ok_or_else(|| LandmarkError::Parameter("saliency of an empty mesh".into()))?;
    if !(params.eps_fraction > 0.0) || params.scales.is_empty() || params.window_rings == 0 {
        return Err(LandmarkError::Parameter(
            "saliency needs eps_fraction > 0, at least one scale and a window of at least one ring"
                .into(),
        ));
    }
    let eps = params.eps_fraction * bb.diagonal();
    let c = curvatures(mesh).mean;
    let pts = mesh.vertices();
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(pts).map_err(|e| {
        LandmarkError::Parameter(format!("cannot build the k-d tree of the vertices: {e}"))
    })?;
    // All the sigmas needed: σ_i and 2σ_i.
    let mut sigmas: Vec<f64> = Vec::new();
    for &s in &params.scales {
        sigmas.push(s * eps);
        sigmas.push(2.0 * s * eps);
    }
    let rmax = 2.0 * sigmas.iter().copied().fold(0.0, f64::max);
    // For each vertex, one radius query at the largest radius, then every sigma from it.
    let g: Vec<Vec<f64>> = pts
        .par_iter()
        .map(|p| {
            let near = tree
                .query(p)
                .within::<SquaredEuclidean<f64>>(rmax * rmax)
                .unsorted()
                .execute();
            sigmas
                .iter()
                .map(|&s| {
                    let (mut num, mut den) = (0.0, 0.0);
                    for r in &near {
                        let d2 = r.distance;
                        if d2 < 4.0 * s * s {
                            let w = (-d2 / (2.0 * s * s)).exp();
                            num += w * c[r.item as usize];
                            den += w;
                        }
                    }
                    if den > 0.0 {
                        num / den
                    } else {
                        0.0
                    }
                })
                .collect()
        })
        .collect();
    let adj = mesh.vertex_adjacency();
    let mut total = vec![0.0; n];
    for i in 0..params.scales.len() {
        // A difference at rounding level (a vertex alone within both radii, whose two
        // weighted means are its own curvature) is zero: normalised by the maximum below,
        // rounding noise would otherwise become saliency, and differ with the mesh's scale.
        let mut s: Vec<f64> = (0..n)
            .map(|v| {
                let (a, b) = (g[v][2 * i], g[v][2 * i + 1]);
                let d = (a - b).abs();
                if d > 1e-12 * a.abs().max(b.abs()) {
                    d
                } else {
                    0.0
                }
            })
            .collect();
        // S_i ≥ 0: dividing by the maximum puts it in [0, 1] with the maximum at 1.
        let hi = s.iter().copied().fold(0.0, f64::max);
        for x in &mut s {
            *x = if hi > 0.0 { *x / hi } else { 0.0 };
        }
        // Local maxima over the window, the global maximum excluded. Values within a
        // relative 1e-12 of each other are ties (vertices that see only each other get the
        // same value up to rounding), so neither beats the other and the global maximum is
        // the lowest index among the tied: the choice must not depend on rounding.
        let above = |a: f64, b: f64| a > b + 1e-12 * a.abs().max(b.abs());
        let top = s.iter().copied().fold(0.0, f64::max);
        let gmax = (0..n).find(|&v| !above(top, s[v])).unwrap_or(0);
        let locals: Vec<f64> = (0..n)
            .filter(|&v| v != gmax)
            .filter(|&v| {
                let wider;
                let nb: &[u32] = if params.window_rings == 1 {
                    adj.neighbours(v)
                } else {
                    wider = ring_window(&adj, v, params.window_rings);
                    &wider
                };
                !nb.is_empty() && nb.iter().all(|&u| above(s[v], s[u as usize]))
            })
            .map(|v| s[v])
            .collect();
        let mbar = if locals.is_empty() {
            0.0
        } else {
            locals.iter().sum::<f64>() / locals.len() as f64
        };
        let f = (1.0 - mbar) * (1.0 - mbar);
        for v in 0..n {
            total[v] += f * s[v];
        }
    }
    Ok(total)
}

/// The mesh-saliency landmarks: the `count` most salient vertices, most salient first
/// (ties: lowest index); no update after a selection (docs/math.md §8).
pub fn saliency_landmarks(saliency: &[f64], count: usize) -> Vec<u32> {
    let mut idx: Vec<u32> = (0..saliency.len() as u32).collect();
    idx.sort_by(|&a, &b| {
        saliency[b as usize]
            .total_cmp(&saliency[a as usize])
            .then(a.cmp(&b))
    });
    idx.truncate(count);
    idx
}

/// The per-vertex AC score `|z(GC)| + |z(MC)|` (Meyer Gaussian and mean curvature, each
/// z-scored over the mesh).
pub fn ac_score(mesh: &TriMesh) -> Vec<f64> {
    let c = curvatures(mesh);
    let zg = z_score(&c.gaussian);
    let zm = z_score(&c.mean);
    zg.iter().zip(&zm).map(|(a, b)| a.abs() + b.abs()).collect()
}

/// The AC curve of an ordered selection: `AC_κ = ln Σ_{k<=κ} score(v^k)`, κ = 1..m.
pub fn ac_curve(score: &[f64], landmarks: &[u32]) -> Vec<f64> {
    let mut s = 0.0;
    landmarks
        .iter()
        .map(|&v| {
            s += score[v as usize];
            s.ln()
        })
        .collect()
}

/// The reference ("max") selection: vertices by decreasing score.
pub fn ac_reference(score: &[f64], count: usize) -> Vec<u32> {
    saliency_landmarks(score, count)
}

/// AC curves ([`ac_curves`]) as one table: a `k` column (1, 2, ...) and one column per
/// curve (its name with spaces as underscores), shorter curves padded with NaN.
///
/// # Errors
/// Two curves whose names differ only in spaces and underscores.
pub fn ac_table(
    curves: &[(String, Vec<f64>)],
) -> Result<spdeshape_mesh::Fields, spdeshape_mesh::MeshError> {
    use spdeshape_mesh::{Field, Fields};
    let rows = curves.iter().map(|c| c.1.len()).max().unwrap_or(0);
    let mut fs = Fields::new(rows, false);
    fs.insert(Field::scalar("k", (1..=rows).map(|k| k as f64).collect()).integer())?;
    for (name, c) in curves {
        let mut v = c.clone();
        v.resize(rows, f64::NAN);
        fs.insert(Field::scalar(name.replace(' ', "_"), v))?;
    }
    Ok(fs)
}

/// The AC curves of `spdeshape ac` (docs/math.md §8): first the reference `"max (by
/// curvature)"`, then each method's selection of `count` landmarks (capped at the vertex
/// count) with its default kernel and `neighbours` when given; each curve is
/// [`ac_curve`] of the selection, named by the method.
///
/// # Errors
/// A selection's errors ([`crate::select`]).
pub fn ac_curves(
    mesh: &TriMesh,
    methods: &[crate::Method],
    count: usize,
    neighbours: Option<usize>,
) -> Result<Vec<(String, Vec<f64>)>, LandmarkError> {
    use spdeshape_names::Named;
    let score = ac_score(mesh);
    let count = count.min(mesh.n_vertices());
    let mut curves = vec![(
        "max (by curvature)".to_string(),
        ac_curve(&score, &ac_reference(&score, count)),
    )];
    for &method in methods {
        let lm = crate::select(
            spdeshape_mesh::ShapeRef::Tri(mesh),
            &crate::KernelSpec::new(method).with_neighbours(neighbours),
            &crate::GreedyParams {
                count,
                ..Default::default()
            },
        )?;
        curves.push((
            method.name().to_string(),
            ac_curve(&score, &lm.selection.landmarks),
        ));
    }
    Ok(curves)
}

/// The mean distance from each landmark to its nearest other landmark (how well a
/// selection scatters), or 0 for fewer than two.
pub fn mean_spacing(mesh: &TriMesh, landmarks: &[u32]) -> f64 {
    if landmarks.len() < 2 {
        return 0.0;
    }
    let p = mesh.vertices();
    let s: f64 = landmarks
        .iter()
        .map(|&a| {
            landmarks
                .iter()
                .filter(|&&b| b != a)
                .map(|&b| vec3::dist(&p[a as usize], &p[b as usize]))
                .fold(f64::INFINITY, f64::min)
        })
        .sum();
    s / landmarks.len() as f64
}
