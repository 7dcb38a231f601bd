//! Discrete curvatures of a triangle surface (Meyer, Desbrun, Schröder, Barr 2003; docs/math.md §8).
use spdeshape_mesh::vec3::{cross, dot, sub};
use spdeshape_mesh::TriMesh;

/// Per-vertex curvatures, `#V` each. Vertices that no face uses get NaN.
#[derive(Clone, Debug)]
pub struct Curvatures {
    /// Mixed (Voronoi / obtuse-safe) area `A_mix`.
    pub mixed_area: Vec<f64>,
    /// Gaussian curvature `κ = (2π − Σθ) / A_mix` (`π` on border vertices).
    pub gaussian: Vec<f64>,
    /// Mean curvature `H = ½‖𝐇‖`, signed by `𝐇 · n` (positive on a sphere with outward
    /// normals), `𝐇 = (1/(2A_mix)) Σ_j (cot α_ij + cot β_ij)(x_i − x_j)`.
    pub mean: Vec<f64>,
    /// Principal curvatures `k1 >= k2`, `H ± sqrt(max(H² − κ, 0))`.
    pub k1: Vec<f64>,
    /// See `k1`.
    pub k2: Vec<f64>,
}

/// Computes the curvatures of `mesh` (orientation taken from its faces).
pub fn curvatures(mesh: &TriMesh) -> Curvatures {
    let n = mesh.n_vertices();
    let x = mesh.vertices();
    let mut area = vec![0.0; n];
    let mut angle = vec![0.0; n];
    let mut hn = vec![[0.0; 3]; n];
    let mut normal = vec![[0.0; 3]; n];
    let mut used = vec![false; n];
    for f in mesh.faces() {
        let p = [&x[f[0] as usize], &x[f[1] as usize], &x[f[2] as usize]];
        let nf = cross(&sub(p[1], p[0]), &sub(p[2], p[0]));
        let twice = dot(&nf, &nf).sqrt();
        if twice == 0.0 {
            continue;
        }
        let a = 0.5 * twice;
        // Corner angles and their cotangents.
        let mut theta = [0.0; 3];
        let mut cot = [0.0; 3];
        for c in 0..3 {
            let (u, v) = (sub(p[(c + 1) % 3], p[c]), sub(p[(c + 2) % 3], p[c]));
            let d = dot(&u, &v);
            theta[c] = twice.atan2(d);
            cot[c] = d / twice;
        }
        let obtuse = (0..3).find(|&c| theta[c] > std::f64::consts::FRAC_PI_2);
        for c in 0..3 {
            let vi = f[c] as usize;
            used[vi] = true;
            let (j, k) = ((c + 1) % 3, (c + 2) % 3);
            angle[vi] += theta[c];
            area[vi] += match obtuse {
                None => {
                    let (eij, eik) = (sub(p[c], p[j]), sub(p[c], p[k]));
                    (dot(&eij, &eij) * cot[k] + dot(&eik, &eik) * cot[j]) / 8.0
                }
                Some(o) if o == c => a / 2.0,
                Some(_) => a / 4.0,
            };
            // Edge (c, j) is opposite corner k; edge (c, k) opposite corner j.
            for (other, w) in [(j, cot[k]), (k, cot[j])] {
                let d = sub(p[c], p[other]);
                for q in 0..3 {
                    hn[vi][q] += w * d[q];
                }
            }
            for q in 0..3 {
                normal[vi][q] += nf[q];
            }
        }
    }
    let border: std::collections::HashSet<u32> = mesh
        .topology()
        .boundary_halfedges
        .iter()
        .flat_map(|h| [h[0], h[1]])
        .collect();
    let mut out = Curvatures {
        mixed_area: area.clone(),
        gaussian: vec![f64::NAN; n],
        mean: vec![f64::NAN; n],
        k1: vec![f64::NAN; n],
        k2: vec![f64::NAN; n],
    };
    for i in 0..n {
        if !used[i] || area[i] <= 0.0 {
            continue;
        }
        let full = if border.contains(&(i as u32)) {
            std::f64::consts::PI
        } else {
            2.0 * std::f64::consts::PI
        };
        let kg = (full - angle[i]) / area[i];
        let h = hn[i].map(|v| v / (2.0 * area[i]));
        let mut hm = 0.5 * dot(&h, &h).sqrt();
        if dot(&h, &normal[i]) < 0.0 {
            hm = -hm;
        }
        let disc = (hm * hm - kg).max(0.0).sqrt();
        out.gaussian[i] = kg;
        out.mean[i] = hm;
        out.k1[i] = hm + disc;
        out.k2[i] = hm - disc;
    }
    out
}

/// Z-scores `v` over its finite entries (the normalization of docs/math.md §8); non-finite
/// entries stay as they are.
pub fn z_score(v: &[f64]) -> Vec<f64> {
    let f: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if f.len() < 2 {
        return v.to_vec();
    }
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    let sd = (f.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (f.len() - 1) as f64).sqrt();
    v.iter()
        .map(|x| {
            if x.is_finite() && sd > 0.0 {
                (x - mean) / sd
            } else {
                *x
            }
        })
        .collect()
}
