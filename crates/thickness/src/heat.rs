use crate::{GrayMatter, Label, ThicknessError};
use faer::Par;
use spdeshape_fem::{assemble_tet, tet_gradients, FemParams};
use spdeshape_mesh::Point;
use spdeshape_sparse::DirichletSolver;

/// The steady heat field of a gray-matter mesh (docs/math.md §2).
#[derive(Clone, Debug)]
pub struct HeatField {
    /// `#V`: 1 on the pial surface, 0 on the white, harmonic inside (`K_II h_I = −K_IP·1`).
    pub h: Vec<f64>,
    /// `#T`: the constant gradient `∇h` in each tet.
    pub tet_gradient: Vec<Point>,
    /// `#V`: the volume-weighted mean of the incident tets' gradients.
    pub vertex_gradient: Vec<Point>,
    /// Gradients below this are round-off (1e-9 times the mean tet gradient).
    pub tiny_gradient: f64,
    /// Seconds to assemble `K`.
    pub assemble_seconds: f64,
    /// Seconds to restrict and factor `K_II`.
    pub factor_seconds: f64,
    /// Seconds to solve and compute the gradients.
    pub solve_seconds: f64,
}

impl HeatField {
    /// `#T`: the heat flux `−∇h` (unit conductivity).
    pub fn flux(&self) -> Vec<Point> {
        self.tet_gradient
            .iter()
            .map(|g| [-g[0], -g[1], -g[2]])
            .collect()
    }
}

/// Solves the Dirichlet problem: pial vertices 1, white vertices 0, natural boundary on the
/// rest (the medial band), with the P1 stiffness `K` (docs/math.md §1) and a sparse Cholesky of
/// `K_II`.
///
/// # Errors
/// FEM or factorization errors (a component of the mesh that touches neither surface
/// makes `K_II` singular).
pub fn heat_field(gm: &GrayMatter<'_>) -> Result<HeatField, ThicknessError> {
    let t0 = std::time::Instant::now();
    let ops = assemble_tet(gm.mesh, &FemParams::default())?;
    let assemble_seconds = t0.elapsed().as_secs_f64();
    let mut heat = heat_field_with(gm, &ops.stiffness)?;
    heat.assemble_seconds = assemble_seconds;
    Ok(heat)
}

/// [`heat_field`] with the P1 stiffness `K` (`#V by #V`) already assembled, for callers
/// that need the operators for something else too (a spectrum, say).
///
/// # Errors
/// As [`heat_field`]; [`ThicknessError::Parameter`] when `K` does not fit the mesh.
pub fn heat_field_with(
    gm: &GrayMatter<'_>,
    stiffness: &faer::sparse::SparseColMat<usize, f64>,
) -> Result<HeatField, ThicknessError> {
    if stiffness.nrows() != gm.labels.len() {
        return Err(ThicknessError::Parameter(format!(
            "the stiffness matrix has {} rows for {} vertices",
            stiffness.nrows(),
            gm.labels.len()
        )));
    }
    let assemble_seconds = 0.0; // the caller assembled K
    let fixed: Vec<usize> = (0..gm.labels.len())
        .filter(|&v| gm.labels[v] != Label::Interior)
        .collect();
    let values: Vec<f64> = fixed
        .iter()
        .map(|&v| {
            if gm.labels[v] == Label::Pial {
                1.0
            } else {
                0.0
            }
        })
        .collect();
    let t1 = std::time::Instant::now();
    let solver = DirichletSolver::new(stiffness, &fixed, Par::rayon(0))?;
    let factor_seconds = t1.elapsed().as_secs_f64();
    let t2 = std::time::Instant::now();
    let h = solver.solve(&values)?;
    let v = gm.mesh.vertices();
    let n = v.len();
    let mut tet_gradient = Vec::with_capacity(gm.mesh.n_tets());
    let mut vg = vec![[0.0; 3]; n];
    let mut w = vec![0.0; n];
    for tet in gm.mesh.tets() {
        let x = tet.map(|i| &v[i as usize]);
        let (g, vol) = match tet_gradients(x) {
            Some(gv) => gv,
            None => {
                tet_gradient.push([0.0; 3]);
                continue;
            }
        };
        let mut grad = [0.0; 3];
        for a in 0..4 {
            for k in 0..3 {
                grad[k] += h[tet[a] as usize] * g[a][k];
            }
        }
        for &i in tet {
            for k in 0..3 {
                vg[i as usize][k] += vol * grad[k];
            }
            w[i as usize] += vol;
        }
        tet_gradient.push(grad);
    }
    for i in 0..n {
        if w[i] > 0.0 {
            for k in 0..3 {
                vg[i][k] /= w[i];
            }
        }
    }
    // A vertex whose tets all lie on one surface (a flat cap of boundary vertices) has no
    // gradient of its own: it takes the mean of its neighbours' (up to 3 rings).
    let norm = |g: &[f64; 3]| (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
    let mean = tet_gradient.iter().map(norm).sum::<f64>() / tet_gradient.len().max(1) as f64;
    // "No gradient" is round-off: far below the mean gradient.
    let tiny = 1e-9 * mean;
    for _ in 0..3 {
        let zero: Vec<usize> = (0..n).filter(|&i| norm(&vg[i]) <= tiny).collect();
        if zero.is_empty() {
            break;
        }
        let fill: Vec<(usize, [f64; 3])> = zero
            .iter()
            .map(|&i| {
                let mut m = [0.0; 3];
                for &t in gm.vertex_tets.neighbours(i) {
                    for &j in &gm.mesh.tets()[t as usize] {
                        for k in 0..3 {
                            m[k] += vg[j as usize][k];
                        }
                    }
                }
                (i, m)
            })
            .collect();
        for (i, m) in fill {
            vg[i] = m;
        }
    }
    Ok(HeatField {
        h,
        tet_gradient,
        vertex_gradient: vg,
        tiny_gradient: tiny,
        assemble_seconds,
        factor_seconds,
        solve_seconds: t2.elapsed().as_secs_f64(),
    })
}
