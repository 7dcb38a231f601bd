//! Geodesic distance by the heat method (Crane, Weischedel, Wardetzky 2013; SPEC §10) on
//! triangle and tetrahedral meshes, with both factorizations kept for any number of sources.
use faer::sparse::SparseColMat;
use faer::{Mat, Par};
use spdeshape_fem::{
    assemble_tet, assemble_tri, tet_gradients, tri_gradients, FemParams, MassKind,
};
use spdeshape_mesh::vec3::dot;
use spdeshape_mesh::{Point, TetMesh, TriMesh};
use spdeshape_spectrum::{DirichletSolver, ShiftedSolver};

use crate::DescriptorError;

/// Every non-degenerate element, flat: `arity` vertex ids, one measure and `arity`
/// barycentric gradients each (one allocation per array, not per element).
struct Elements {
    arity: usize,
    v: Vec<usize>,
    measure: Vec<f64>,
    grad: Vec<Point>,
}

/// A heat-method distance solver: `(M_L + tK)` and `(K + εM_L)` factored once, with one
/// ordering and symbolic analysis and the two numeric factorizations side by side
/// (`ε = 1e-10 tr(K)/tr(M_L)` only perturbs the near-constant mode, which the final shift
/// removes); each source set then costs two solves.
///
/// Both steps are direct solves on purpose. The heat step's solution decays like
/// `exp(−d/√t)`, and the method needs the *direction* of its gradient far from the source,
/// where `u` is 1e-20 and below. A Cholesky solve of this M-matrix keeps those values to
/// relative accuracy; conjugate gradients (tried: Jacobi-preconditioned, relative residual
/// 1e-12) only to absolute accuracy, and the distance error then grew under refinement on
/// the sphere (mean error 0.023 → 0.052) instead of shrinking.
pub struct HeatGeodesics {
    n: usize,
    heat: ShiftedSolver,
    /// `(M_L + tK)_II` with `u = 0` on the boundary, for [`HeatBoundary::Average`].
    heat_dirichlet: Option<DirichletSolver>,
    poisson: ShiftedSolver,
    elements: Elements,
    component: Vec<usize>,
    /// Heat time `t = m · h̄²`.
    pub time: f64,
}

/// Boundary condition of the heat step (SPEC §10).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum HeatBoundary {
    /// Natural (zero-flux) boundary: the default.
    #[default]
    Neumann,
    /// Crane et al.'s recommendation for meshes with boundary: `u = ½(u_N + u_D)`, the mean
    /// of the Neumann solution and the Dirichlet one (`u_D = 0` on boundary vertices). Costs
    /// a third factorization, of the interior block; on a closed mesh it equals `Neumann`,
    /// and so does it for sources on the boundary (there `u_D = 0`).
    Average,
}

fn lumped() -> FemParams {
    FemParams {
        mass: MassKind::Lumped,
        ..Default::default()
    }
}

/// `fem::tri_gradients` or `fem::tet_gradients`.
type GradientsFn<const N: usize> = fn([&Point; N]) -> Option<([Point; N], f64)>;

/// Vertex ids, measure and barycentric gradients of every non-degenerate element.
fn elements<const N: usize>(x: &[Point], cells: &[[u32; N]], grad: GradientsFn<N>) -> Elements {
    let mut e = Elements {
        arity: N,
        v: Vec::with_capacity(N * cells.len()),
        measure: Vec::with_capacity(cells.len()),
        grad: Vec::with_capacity(N * cells.len()),
    };
    for c in cells {
        if let Some((g, measure)) = grad(std::array::from_fn(|a| &x[c[a] as usize])) {
            e.v.extend(c.iter().map(|&i| i as usize));
            e.measure.push(measure);
            e.grad.extend_from_slice(&g);
        }
    }
    e
}

impl HeatGeodesics {
    /// Prepares distances on a triangle surface; `m` scales the heat time `t = m h̄²`
    /// (SPEC default 1).
    ///
    /// # Errors
    /// Assembly or factorization failures ([`DescriptorError`]).
    pub fn for_tri(mesh: &TriMesh, m: f64) -> Result<Self, DescriptorError> {
        Self::for_tri_with(mesh, m, HeatBoundary::Neumann)
    }

    /// As [`HeatGeodesics::for_tri`], with a choice of heat-step boundary condition.
    ///
    /// # Errors
    /// As [`HeatGeodesics::for_tri`].
    pub fn for_tri_with(
        mesh: &TriMesh,
        m: f64,
        boundary: HeatBoundary,
    ) -> Result<Self, DescriptorError> {
        let ops = assemble_tri(mesh, &lumped())?;
        let fixed = match boundary {
            HeatBoundary::Neumann => Vec::new(),
            HeatBoundary::Average => {
                let mut b: Vec<usize> = mesh
                    .topology()
                    .boundary_halfedges
                    .iter()
                    .flat_map(|e| [e[0] as usize, e[1] as usize])
                    .collect();
                b.sort_unstable();
                b.dedup();
                b
            }
        };
        Self::build(mesh.n_vertices(), ops, m, &fixed, || {
            (
                elements(mesh.vertices(), mesh.faces(), tri_gradients),
                mesh.edge_lengths(),
                mesh.components().labels,
            )
        })
    }

    /// Prepares distances inside a tetrahedral mesh.
    ///
    /// # Errors
    /// As [`HeatGeodesics::for_tri`].
    pub fn for_tet(mesh: &TetMesh, m: f64) -> Result<Self, DescriptorError> {
        Self::for_tet_with(mesh, m, HeatBoundary::Neumann)
    }

    /// As [`HeatGeodesics::for_tet`], with a choice of heat-step boundary condition (the
    /// boundary is the mesh's boundary surface).
    ///
    /// # Errors
    /// As [`HeatGeodesics::for_tri`].
    pub fn for_tet_with(
        mesh: &TetMesh,
        m: f64,
        boundary: HeatBoundary,
    ) -> Result<Self, DescriptorError> {
        let ops = assemble_tet(mesh, &lumped())?;
        let fixed = match boundary {
            HeatBoundary::Neumann => Vec::new(),
            HeatBoundary::Average => mesh
                .topology()
                .boundary
                .vertices
                .iter()
                .map(|&v| v as usize)
                .collect(),
        };
        Self::build(mesh.n_vertices(), ops, m, &fixed, || {
            (
                elements(mesh.vertices(), mesh.tets(), tet_gradients),
                mesh.edge_lengths(),
                mesh.components().labels,
            )
        })
    }

    /// Orders the pattern while `side` gathers the elements, edge lengths and component
    /// labels, then factors both matrices.
    fn build(
        n: usize,
        ops: spdeshape_fem::FemOperators,
        m: f64,
        fixed: &[usize],
        side: impl FnOnce() -> (Elements, Vec<f64>, Vec<Option<u32>>) + Send,
    ) -> Result<Self, DescriptorError> {
        if !(m > 0.0 && m.is_finite()) {
            return Err(DescriptorError::Parameter(format!(
                "the heat time factor must be positive, got {m}"
            )));
        }
        let trace = |a: &SparseColMat<usize, f64>| -> f64 {
            let s = a.symbolic();
            let mut t = 0.0;
            for j in 0..a.ncols() {
                for p in s.col_ptr()[j]..s.col_ptr()[j + 1] {
                    if s.row_idx()[p] == j {
                        t += a.val()[p];
                    }
                }
            }
            t
        };
        let eps = 1e-10 * trace(&ops.stiffness) / trace(&ops.mass);
        // METIS is single-threaded: gather the elements, edge lengths (for t) and
        // components on the other core meanwhile; then both numeric factorizations side by
        // side.
        let (analysis, (elements, edges, labels)) =
            rayon::join(|| spdeshape_spectrum::Analysis::new(&ops.stiffness), side);
        let analysis = analysis?;
        let hbar = edges.iter().sum::<f64>() / edges.len().max(1) as f64;
        let time = m * hbar * hbar;
        let mut component = vec![usize::MAX; n];
        for (v, l) in labels.iter().enumerate() {
            match l {
                Some(c) => component[v] = *c as usize,
                None => {
                    return Err(DescriptorError::Parameter(format!(
                        "vertex {v} is used by no element; remove unreferenced vertices"
                    )))
                }
            }
        }
        let mut solvers = ShiftedSolver::new_many_on(
            &analysis,
            &ops.mass,
            &ops.stiffness,
            &[(1.0, time), (eps, 1.0)],
            Par::rayon(0),
        )?;
        let poisson = solvers.pop().expect("two solvers");
        let heat = solvers.pop().expect("two solvers");
        // A closed mesh has no boundary: Average is Neumann. With every vertex on the
        // boundary u_D = 0, and ½u_N has the same gradient directions as u_N.
        let heat_dirichlet = if fixed.is_empty() || fixed.len() == n {
            None
        } else {
            let a = spdeshape_spectrum::combine(&ops.mass, &ops.stiffness, 1.0, time)?;
            Some(DirichletSolver::new(&a, fixed, Par::rayon(0))?)
        };
        Ok(HeatGeodesics {
            n,
            heat,
            heat_dirichlet,
            poisson,
            elements,
            component,
            time,
        })
    }

    /// The factorizations of the heat step `(M_L + tK)` and of the Poisson step `(K + εM)`:
    /// sizes and timings (the ordering and symbolic analysis are counted in the first).
    pub fn factor_infos(&self) -> [&spdeshape_spectrum::FactorInfo; 2] {
        [self.heat.factor_info(), self.poisson.factor_info()]
    }

    /// Distance from the vertex set `sources` to every vertex (`#V`); vertices in components
    /// without a source get `+∞`.
    ///
    /// # Errors
    /// [`DescriptorError::Parameter`] for an empty or out-of-range source set.
    pub fn distance(&self, sources: &[usize]) -> Result<Vec<f64>, DescriptorError> {
        if sources.is_empty() || sources.iter().any(|&s| s >= self.n) {
            return Err(DescriptorError::Parameter(format!(
                "sources must be non-empty vertex ids below {}",
                self.n
            )));
        }
        // 1. Heat step (M_L + tK) u = δ.
        let mut delta = vec![0.0; self.n];
        for &s in sources {
            delta[s] = 1.0;
        }
        let mut u = self.heat.solve(&delta)?;
        if let Some(dir) = &self.heat_dirichlet {
            let ud = dir.solve_zero_boundary(&delta)?;
            for (a, b) in u.iter_mut().zip(&ud) {
                *a = 0.5 * (*a + b);
            }
        }
        // 2-3. Normalized negative gradient per element, integrated divergence.
        let mut b = Mat::<f64>::zeros(self.n, 1);
        let e = &self.elements;
        let na = e.arity;
        for (i, &measure) in e.measure.iter().enumerate() {
            let (vs, gs) = (&e.v[na * i..na * (i + 1)], &e.grad[na * i..na * (i + 1)]);
            let mut g = [0.0; 3];
            for (&v, ga) in vs.iter().zip(gs) {
                for q in 0..3 {
                    g[q] += u[v] * ga[q];
                }
            }
            let norm = dot(&g, &g).sqrt();
            if norm == 0.0 {
                continue;
            }
            let xe = g.map(|c| -c / norm);
            for (&v, ga) in vs.iter().zip(gs) {
                b[(v, 0)] += measure * dot(&xe, ga);
            }
        }
        // 4. Poisson step (K + εM) φ = b, then shift each component so that its smallest
        //    value over the sources is 0 (which also removes the ε-sized constant mode).
        let phi = self.poisson.solve_many(b.as_ref())?;
        let mut shift = std::collections::HashMap::new();
        for &s in sources {
            let c = self.component[s];
            let e = shift.entry(c).or_insert(f64::INFINITY);
            *e = f64::min(*e, phi[(s, 0)]);
        }
        Ok((0..self.n)
            .map(|v| match shift.get(&self.component[v]) {
                Some(m) => phi[(v, 0)] - m,
                None => f64::INFINITY,
            })
            .collect())
    }

    /// The vertices within geodesic distance `radius` of `source` (including it), sorted.
    ///
    /// # Errors
    /// As [`HeatGeodesics::distance`].
    pub fn ball(&self, source: usize, radius: f64) -> Result<Vec<usize>, DescriptorError> {
        let d = self.distance(&[source])?;
        Ok((0..self.n).filter(|&v| d[v] <= radius).collect())
    }
}
