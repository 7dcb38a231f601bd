//! Geodesic distance by the heat method (Crane, Weischedel, Wardetzky 2013; docs/math.md §10) on
//! triangle and tetrahedral meshes, with both factorizations kept for any number of sources.
use faer::sparse::SparseColMat;
use faer::Par;
use spdeshape_fem::{
    assemble_tet, assemble_tri, tet_gradients, tri_gradients, FemParams, MassKind,
};
use spdeshape_mesh::vec3::dot;
use spdeshape_mesh::{Point, TetMesh, TriMesh};
use spdeshape_sparse::{
    DirichletSolver, Precision, RefineInfo, RefineParams, RefinedSolver, Refinement,
};

use crate::DescriptorError;

/// Every non-degenerate element, flat: `arity` vertex ids, one measure and `arity`
/// barycentric gradients each (one allocation per array, not per element).
struct Elements {
    arity: usize,
    v: Vec<usize>,
    measure: Vec<f64>,
    grad: Vec<Point>,
}

/// A heat-method distance solver: the heat matrix `(M_L + tK)` and the Poisson matrix
/// `(K + εM_L)` factored once, with one ordering and symbolic analysis and the two numeric
/// factorizations side by side (`ε = 1e-10 tr(K)/tr(M_L)` only perturbs the near-constant
/// mode, which the final shift removes); each source set then costs a few solves.
///
/// Both `t` and `ε` are set per connected component, from that component's own edge
/// lengths and traces (`M_L + T K` and `K + E M_L` with `T`, `E` constant on each
/// component: still symmetric, since `K` and `M_L` couple no two components), so parts of
/// very different sizes are each solved at their own scale.
///
/// Both steps use direct factorizations on purpose. The heat step's solution decays like
/// `exp(−d/√t)`, and the method needs the *direction* of its gradient far from the source,
/// where `u` is 1e-20 and below. A Cholesky solve keeps those values to relative accuracy;
/// conjugate gradients with a Jacobi preconditioner (tried, relative residual 1e-12) only
/// to absolute accuracy, and the distance error then grew under refinement on the sphere
/// (mean error 0.023 → 0.052) instead of shrinking.
///
/// With [`GeodesicPrecision::Mixed`] (chosen by the default `Auto` on solid 3D meshes,
/// whose factorizations are dominated by large dense blocks) the factorizations are computed in
/// `f32` (1.6-1.8x faster) and every solve is refined against the `f64` matrices until its
/// componentwise backward error is 1e-14 ([`RefinedSolver`]): iterative refinement for the
/// heat step, conjugate gradients for the Poisson step (whose `f32` factor is of
/// `K + 1e-6 tr(K)/tr(M_L)·M_L`, positive definite in `f32`). Componentwise means each
/// vertex's `u` to relative accuracy, far field included; a solve that does not converge
/// falls back to an `f64` factorization.
pub struct HeatGeodesics {
    n: usize,
    heat: RefinedSolver,
    /// `(M_L + tK)_II` with `u = 0` on the boundary, for [`HeatBoundary::Average`].
    heat_dirichlet: Option<DirichletSolver>,
    poisson: RefinedSolver,
    elements: Elements,
    component: Vec<usize>,
    /// Heat time of each connected component, `t_c = m · h̄_c²` (`h̄_c` the mean edge
    /// length of component `c`, numbered as `TriMesh::components`).
    pub times: Vec<f64>,
}

/// How [`HeatGeodesics`] factors its two matrices.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GeodesicPrecision {
    /// `Mixed` when the factorization is dominated by large dense supernodes (operation
    /// count per factor entry `flops / nnz(L)` of at least [`MIXED_MIN_DENSITY`], as on
    /// solid 3D meshes: 1,550 on the 52³ cube), `Double` otherwise (thin or folded meshes,
    /// surfaces: the `f32` factorization is then no faster, measured on pycortex S1's gray
    /// matter, and mixed precision only adds factor applications per source).
    #[default]
    Auto,
    /// `f32` factorizations refined to `f64` backward error 1e-14 per solve: the faster
    /// set-up on solid meshes (7 to 9 factor applications per source).
    Mixed,
    /// `f64` factorizations, one direct solve per step: slower set-up, cheaper sources
    /// (two factor applications per source).
    Double,
}

spdeshape_names::named!(GeodesicPrecision, "geodesic precision" {
    GeodesicPrecision::Auto => "auto": "Mixed where the factorization is dominated by large dense blocks",
    GeodesicPrecision::Mixed => "mixed": "`f32` factors refined to an `f64` componentwise backward error of 1e-14",
    GeodesicPrecision::Double => "double": "`f64` factors",
});

/// Operation count per factor entry from which [`GeodesicPrecision::Auto`] chooses mixed
/// precision: where `f32` pays, the dense supernodes dominate. 52³ Kuhn cube: 1,550
/// (`f32` numeric 2.3-2.6 s against 4.4-5.0 s for `f64`, side by side); pycortex S1 gray
/// matter (156,528 vertices): 236, and `f32` numeric 0.41-0.64 s against 0.44-0.60 s (no
/// gain, while each source needed 9 factor applications instead of 2).
pub const MIXED_MIN_DENSITY: f64 = 500.0;

/// What to check when a heat-method matrix is not positive definite.
const HEAT_HINT: &str =
    "look for degenerate or repeated elements at that vertex (`spdeshape info` lists them)";

/// Parameters of [`HeatGeodesics`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeodesicParams {
    /// Heat time factor: `t = m · h̄²` with `h̄` the mean edge length (default 1, docs/math.md).
    pub m: f64,
    /// Heat-step boundary condition.
    pub boundary: HeatBoundary,
    /// Factorization precision.
    pub precision: GeodesicPrecision,
}

impl Default for GeodesicParams {
    fn default() -> Self {
        GeodesicParams {
            m: 1.0,
            boundary: HeatBoundary::Neumann,
            precision: GeodesicPrecision::Auto,
        }
    }
}

/// What the last [`HeatGeodesics::distance_with_info`] call's solves did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GeodesicInfo {
    /// The heat step.
    pub heat: RefineInfo,
    /// The Poisson step.
    pub poisson: RefineInfo,
}

/// Boundary condition of the heat step (docs/math.md §10).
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

spdeshape_names::named!(HeatBoundary, "heat boundary condition" {
    HeatBoundary::Neumann => "neumann": "Neumann (default)",
    HeatBoundary::Average => "average": "Mean of the Neumann and Dirichlet solutions (Crane et al.)",
});

fn lumped() -> FemParams {
    FemParams {
        mass: MassKind::Lumped,
        ..Default::default()
    }
}

/// What [`HeatGeodesics::build`] gathers beside the ordering: operators, elements, edges
/// (first vertex, length), component labels.
type Side = (
    spdeshape_fem::FemOperators,
    Elements,
    Vec<(usize, f64)>,
    Vec<Option<u32>>,
);

/// Each edge's first vertex and length.
fn edge_list(x: &[Point], edges: &[[u32; 2]]) -> Vec<(usize, f64)> {
    edges
        .iter()
        .map(|e| {
            let (a, b) = (&x[e[0] as usize], &x[e[1] as usize]);
            let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
            (e[0] as usize, dot(&d, &d).sqrt())
        })
        .collect()
}

/// The diagonal of a sparse matrix (`#V`).
fn diagonal(a: &SparseColMat<usize, f64>) -> Vec<f64> {
    let s = a.symbolic();
    (0..a.ncols())
        .map(|j| {
            (s.col_ptr()[j]..s.col_ptr()[j + 1])
                .find(|&p| s.row_idx()[p] == j)
                .map_or(0.0, |p| a.val()[p])
        })
        .collect()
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
    /// (default 1, docs/math.md).
    ///
    /// # Errors
    /// Assembly or factorization failures ([`DescriptorError`]).
    pub fn for_tri(mesh: &TriMesh, m: f64) -> Result<Self, DescriptorError> {
        Self::for_tri_with(
            mesh,
            &GeodesicParams {
                m,
                ..Default::default()
            },
        )
    }

    /// As [`HeatGeodesics::for_tri`], with every parameter (boundary condition, precision).
    ///
    /// # Errors
    /// As [`HeatGeodesics::for_tri`].
    pub fn for_tri_with(mesh: &TriMesh, params: &GeodesicParams) -> Result<Self, DescriptorError> {
        let fixed = match params.boundary {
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
        Self::build(
            mesh.n_vertices(),
            mesh.vertex_adjacency(),
            params,
            &fixed,
            || {
                Ok((
                    assemble_tri(mesh, &lumped())?,
                    elements(mesh.vertices(), mesh.faces(), tri_gradients),
                    edge_list(mesh.vertices(), &mesh.edges()),
                    mesh.components().labels,
                ))
            },
        )
    }

    /// Prepares distances inside a tetrahedral mesh.
    ///
    /// # Errors
    /// As [`HeatGeodesics::for_tri`].
    pub fn for_tet(mesh: &TetMesh, m: f64) -> Result<Self, DescriptorError> {
        Self::for_tet_with(
            mesh,
            &GeodesicParams {
                m,
                ..Default::default()
            },
        )
    }

    /// As [`HeatGeodesics::for_tet`], with every parameter (the boundary of the heat step
    /// is the mesh's boundary surface).
    ///
    /// # Errors
    /// As [`HeatGeodesics::for_tri`].
    pub fn for_tet_with(mesh: &TetMesh, params: &GeodesicParams) -> Result<Self, DescriptorError> {
        let fixed = match params.boundary {
            HeatBoundary::Neumann => Vec::new(),
            HeatBoundary::Average => mesh
                .topology()
                .boundary
                .vertices
                .iter()
                .map(|&v| v as usize)
                .collect(),
        };
        Self::build(
            mesh.n_vertices(),
            mesh.vertex_adjacency(),
            params,
            &fixed,
            || {
                Ok((
                    assemble_tet(mesh, &lumped())?,
                    elements(mesh.vertices(), mesh.tets(), tet_gradients),
                    edge_list(mesh.vertices(), &mesh.edges()),
                    mesh.components().labels,
                ))
            },
        )
    }

    /// Orders the mesh graph while `side` assembles the operators and gathers the
    /// elements, edge lengths and component labels, then factors both matrices.
    fn build(
        n: usize,
        adjacency: spdeshape_mesh::Adjacency,
        params: &GeodesicParams,
        fixed: &[usize],
        side: impl FnOnce() -> Result<Side, DescriptorError> + Send,
    ) -> Result<Self, DescriptorError> {
        let m = params.m;
        if !(m > 0.0 && m.is_finite()) {
            return Err(DescriptorError::Parameter(format!(
                "the heat time factor must be positive, got {m}"
            )));
        }
        // METIS (single-threaded, on the mesh graph: the matrices' off-diagonal pattern)
        // runs while the other core assembles and gathers the elements, edge lengths (for
        // t) and components; then both numeric factorizations side by side.
        let (ordering, side) = rayon::join(
            || spdeshape_sparse::Ordering::of_graph(&adjacency.offsets, &adjacency.indices),
            side,
        );
        let (ops, elements, edges, labels) = side?;
        let analysis = spdeshape_sparse::Analysis::with_ordering(&ops.stiffness, ordering?)?;
        let mass_diag = diagonal(&ops.mass);
        // A vertex that only degenerate elements use has no mass: name it before the
        // factorization fails on it.
        if let Some(v) = mass_diag.iter().position(|&m| !(m > 0.0)) {
            return Err(spdeshape_sparse::SparseError::ZeroMass(v).into());
        }
        let stiff_diag = diagonal(&ops.stiffness);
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
        let count = component.iter().map(|&c| c + 1).max().unwrap_or(0);
        // Per component: tr(K_c)/tr(M_c) for ε, and the mean edge length for t (each edge
        // belongs to its first vertex's component).
        let (mut tk, mut tm) = (vec![0.0; count], vec![0.0; count]);
        for v in 0..n {
            tk[component[v]] += stiff_diag[v];
            tm[component[v]] += mass_diag[v];
        }
        let ratio: Vec<f64> = tk.iter().zip(&tm).map(|(k, m)| k / m).collect();
        let (mut len, mut edges_of) = (vec![0.0; count], vec![0usize; count]);
        for &(e, l) in &edges {
            len[component[e]] += l;
            edges_of[component[e]] += 1;
        }
        let times: Vec<f64> = len
            .iter()
            .zip(&edges_of)
            .map(|(&l, &c)| {
                let h = l / c.max(1) as f64;
                m * h * h
            })
            .collect();
        let eps: Vec<f64> = ratio.iter().map(|r| 1e-10 * r).collect();
        let range = |x: &[f64]| {
            let (lo, hi) = x
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
            if count > 1 && lo != hi {
                format!("{lo:.4e} to {hi:.4e} over {count} components")
            } else {
                format!("{hi:.4e}")
            }
        };
        let matrices = format!(
            "the heat method's matrix M + tK (t = {}) or its Poisson matrix K + εM (ε = {})",
            range(&times),
            range(&eps)
        );
        // a_v M + b_v K, the weights constant per component (so the result is symmetric).
        let comb = |a: &dyn Fn(usize) -> f64, b: &dyn Fn(usize) -> f64| {
            let mut out = spdeshape_sparse::combine(&ops.mass, &ops.stiffness, 1.0, 1.0)?;
            let sym = ops.stiffness.symbolic();
            let (kv, mv) = (ops.stiffness.val(), ops.mass.val());
            let vals = out.val_mut();
            for j in 0..n {
                let (wa, wb) = (a(component[j]), b(component[j]));
                for p in sym.col_ptr()[j]..sym.col_ptr()[j + 1] {
                    vals[p] = wa * mv[p] + wb * kv[p];
                }
            }
            Ok::<_, spdeshape_sparse::SparseError>(out)
        };
        let heat_a = comb(&|_| 1.0, &|c| times[c])?;
        let poisson_a = comb(&|c| eps[c], &|_| 1.0)?;
        // A closed mesh has no boundary: Average is Neumann. With every vertex on the
        // boundary u_D = 0, and ½u_N has the same gradient directions as u_N.
        let heat_dirichlet = if fixed.is_empty() || fixed.len() == n {
            None
        } else {
            Some(
                DirichletSolver::new(&heat_a, fixed, Par::rayon(0)).map_err(|e| {
                    e.in_matrix(
                        "the heat method's Dirichlet matrix M + tK (boundary fixed)",
                        HEAT_HINT,
                    )
                })?,
            )
        };
        let exact = |heat_a, poisson_a| -> Result<_, DescriptorError> {
            let mut f = analysis
                .factor_many(&[&heat_a, &poisson_a], Par::rayon(0))
                .map_err(|e| e.in_matrix(&matrices, HEAT_HINT))?;
            let direct = RefineParams::direct();
            let fp = f.pop().expect("two factors");
            let fh = f.pop().expect("two factors");
            Ok((
                RefinedSolver::new(heat_a, fh, Refinement::Iterative, analysis.clone(), direct)?,
                RefinedSolver::new(
                    poisson_a,
                    fp,
                    Refinement::Iterative,
                    analysis.clone(),
                    direct,
                )?,
            ))
        };
        let precision = match params.precision {
            GeodesicPrecision::Auto
                if analysis.flops() >= MIXED_MIN_DENSITY * analysis.nnz_l() as f64 =>
            {
                GeodesicPrecision::Mixed
            }
            GeodesicPrecision::Auto => GeodesicPrecision::Double,
            p => p,
        };
        let (heat, poisson) = match precision {
            GeodesicPrecision::Double | GeodesicPrecision::Auto => exact(heat_a, poisson_a)?,
            GeodesicPrecision::Mixed => {
                // 1e-6 tr(K)/tr(M) keeps K + ε'M positive definite under f32 rounding of K
                // (whose row sums are 0 only to ~6e-8 |K_ii|); ε = 1e-10 relative fails.
                let poisson_32 = comb(&|c| 1e-6 * ratio[c], &|_| 1.0)?;
                match analysis.factor_many_with(
                    &[&heat_a, &poisson_32],
                    Par::rayon(0),
                    Precision::Single,
                ) {
                    Ok(mut f) => {
                        let fp = f.pop().expect("two factors");
                        let fh = f.pop().expect("two factors");
                        let p = RefineParams::default();
                        (
                            RefinedSolver::new(
                                heat_a,
                                fh,
                                Refinement::Iterative,
                                analysis.clone(),
                                p,
                            )?,
                            RefinedSolver::new(
                                poisson_a,
                                fp,
                                Refinement::ConjugateGradient,
                                analysis.clone(),
                                p,
                            )?
                            .with_deflation(component.clone(), mass_diag)?,
                        )
                    }
                    // Not positive definite in f32 (a badly shaped mesh): f64 after all.
                    Err(e) if e.is_not_positive_definite() => exact(heat_a, poisson_a)?,
                    Err(e) => return Err(e.into()),
                }
            }
        };
        Ok(HeatGeodesics {
            n,
            heat,
            heat_dirichlet,
            poisson,
            elements,
            component,
            times,
        })
    }

    /// The factorizations of the heat step `(M_L + tK)` and of the Poisson step `(K + εM)`:
    /// sizes and timings (the ordering and symbolic analysis are counted in the first).
    pub fn factor_infos(&self) -> [&spdeshape_sparse::FactorInfo; 2] {
        [self.heat.factor_info(), self.poisson.factor_info()]
    }

    /// Distance from the vertex set `sources` to every vertex (`#V`); vertices in components
    /// without a source get `+∞`.
    ///
    /// # Errors
    /// [`DescriptorError::Parameter`] for an empty or out-of-range source set.
    pub fn distance(&self, sources: &[usize]) -> Result<Vec<f64>, DescriptorError> {
        self.distance_with_info(sources).map(|d| d.0)
    }

    /// How many solves fell back to an `f64` factorization (heat, Poisson) so far: 0 unless
    /// mixed-precision refinement failed to converge.
    pub fn fallbacks(&self) -> [usize; 2] {
        [self.heat.fallbacks(), self.poisson.fallbacks()]
    }

    /// As [`HeatGeodesics::distance`], with what the two solves did.
    ///
    /// # Errors
    /// As [`HeatGeodesics::distance`].
    pub fn distance_with_info(
        &self,
        sources: &[usize],
    ) -> Result<(Vec<f64>, GeodesicInfo), DescriptorError> {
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
        let (mut u, heat_info) = self.heat.solve(&delta)?;
        if let Some(dir) = &self.heat_dirichlet {
            let ud = dir.solve_zero_boundary(&delta)?;
            for (a, b) in u.iter_mut().zip(&ud) {
                *a = 0.5 * (*a + b);
            }
        }
        // 2-3. Normalized negative gradient per element, integrated divergence.
        let mut b = vec![0.0; self.n];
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
                b[v] += measure * dot(&xe, ga);
            }
        }
        // 4. Poisson step (K + εM) φ = b, then shift each component so that its smallest
        //    value over the sources is 0 (which also removes the ε-sized constant mode).
        let (phi, poisson_info) = self.poisson.solve(&b)?;
        let mut shift = std::collections::HashMap::new();
        for &s in sources {
            let c = self.component[s];
            let e = shift.entry(c).or_insert(f64::INFINITY);
            *e = f64::min(*e, phi[s]);
        }
        let d = (0..self.n)
            .map(|v| match shift.get(&self.component[v]) {
                Some(m) => phi[v] - m,
                None => f64::INFINITY,
            })
            .collect();
        Ok((
            d,
            GeodesicInfo {
                heat: heat_info,
                poisson: poisson_info,
            },
        ))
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
