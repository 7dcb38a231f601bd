//! Kernels by name: [`KernelSpec`] says which kernel to build and how (method,
//! neighbourhood size, PPD variant, weight rule, normalization, direct mode, geodesic
//! neighbourhoods), [`build_kernel`] builds it on a shape, and [`select`] runs the greedy
//! selection (or mesh saliency) with it. The defaults here are the documented ones
//! (docs/math.md, "Landmarks"); the CLI, the pipeline and the Python package only parse into
//! a `KernelSpec`.

use crate::kernels::{
    curvature_weight, heat_kernel_map, mgp, neighbour_map, normalize, normalize_points,
    surface_variation, Base, Direct, Neighbours, Weight,
};
use crate::{greedy, GreedyParams, Kernel, LandmarkError, Selection};
use spdeshape_mesh::{MeshRef, Point, ShapeRef, TetMesh, TriMesh};

/// A landmark method: a GP kernel for the greedy selection, or mesh saliency.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Method {
    /// Periodic potential diffusion `K = T W T` (the thesis's PPD; default).
    Ppd,
    /// M-GP: SIWKS distance map and heat-flow entropy (gray-matter tet meshes).
    Mgp,
    /// HK-GP, Gao et al.'s heat-kernel map.
    Hk,
    /// The spectral heat kernel `Σ_i e^{−λ_i t} φ_i φ_iᵀ` (docs/math.md §8), triangle or
    /// tet meshes.
    HkSpectral,
    /// W-GP, Gao et al.'s map weighted by surface curvature (surfaces only).
    Wgp,
    /// Spectral mixture baseline (feature-map mode, or direct).
    Sm,
    /// Periodic baseline.
    Periodic,
    /// Squared-exponential (RBF) baseline.
    Rbf,
    /// Matérn 5/2 baseline.
    Matern,
    /// Matérn 3/2 baseline.
    Matern32,
    /// Mesh saliency (Lee et al. 2005): the most salient vertices, no GP update.
    Saliency,
}

spdeshape_names::named!(Method, "landmark method" {
    Method::Ppd => "ppd": "Periodic potential diffusion (default)",
    Method::Mgp => "mgp": "SIWKS distance map and heat-flow entropy (gray-matter tet meshes)",
    Method::Hk => "hk": "Gao et al.'s heat-kernel map",
    Method::HkSpectral => "hk-spectral": "The spectral heat kernel from 300 non-null eigenpairs (triangle or tet meshes)",
    Method::Wgp => "wgp": "Gao et al.'s curvature-weighted map (surfaces)",
    Method::Sm => "sm": "Spectral mixture baseline",
    Method::Periodic => "periodic": "Periodic baseline",
    Method::Rbf => "rbf": "RBF baseline",
    Method::Matern => "matern": "Matérn 5/2 baseline",
    Method::Matern32 => "matern32": "Matérn 3/2 baseline",
    Method::Saliency => "saliency": "Mesh saliency (Lee et al. 2005), no GP",
});

impl Method {
    /// The default neighbourhood size `B`: 100 for HK-GP and 500 for W-GP (Gao et al.'s
    /// settings), 50 otherwise (the authors' PPD code).
    pub fn default_neighbours(&self) -> usize {
        match self {
            Method::Hk => 100,
            Method::Wgp => 500,
            _ => 50,
        }
    }

    /// Whether the method is one of the radial baselines that also have a direct mode.
    pub fn is_baseline(&self) -> bool {
        matches!(
            self,
            Method::Sm | Method::Periodic | Method::Rbf | Method::Matern | Method::Matern32
        )
    }
}

/// The PPD base function (docs/math.md, "PPD variants").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum PpdVariant {
    /// The authors' MICCAI 2020 code (variant A; default).
    #[default]
    Code,
    /// The thesis's Eq. 5.30 read literally (variant B), 5 frequencies.
    Thesis,
    /// Physically consistent (variant C), `r_min` half the mean neighbour distance.
    Physical,
}

spdeshape_names::named!(PpdVariant, "PPD variant" {
    PpdVariant::Code => "code": "The authors' MICCAI 2020 code (default)",
    PpdVariant::Thesis => "thesis": "The thesis's Eq. 5.30 read literally",
    PpdVariant::Physical => "physical": "Physically consistent",
});

/// The W-GP weight (docs/math.md §6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum WgpWeight {
    /// The paper's `½|κ|/Σa|κ| + ½|H|/Σa|H|` (Meyer curvatures; default).
    #[default]
    Curvature,
    /// The released code's surface variation over 10 neighbours, `a_v c_v / Σ_u c_u`.
    SurfaceVariation,
}

spdeshape_names::named!(WgpWeight, "W-GP weight" {
    WgpWeight::Curvature => "curvature": "Half Gaussian, half mean curvature (the paper; default)",
    WgpWeight::SurfaceVariation => "surface-variation": "Surface variation over 10 neighbours (the released code)",
});

/// How to build a landmark kernel. [`KernelSpec::new`] gives the documented defaults.
#[derive(Clone, Debug, PartialEq)]
pub struct KernelSpec {
    /// The method.
    pub method: Method,
    /// Neighbourhood size `B`; `None` is [`Method::default_neighbours`]. Capped at
    /// `#V − 1`.
    pub neighbours: Option<usize>,
    /// PPD base function (PPD only).
    pub ppd_variant: PpdVariant,
    /// Weight rule of `K = T W T` (PPD and baselines in feature-map mode).
    pub weight: Weight,
    /// Centre and scale to unit area (surfaces) or volume (tet meshes), or, for point
    /// clouds, to the RMS radius `1/√(4π)` of the unit-area sphere; `None`: surfaces yes
    /// (the authors' code), tet meshes and point clouds no (raw units, as the authors use
    /// tet meshes: the PPD wavenumbers `k_n` are absolute, so PPD is scale-free only with
    /// normalisation; the radial baselines are scale-free either way, their length scale
    /// being the mean neighbour distance).
    pub normalize: Option<bool>,
    /// Baselines evaluated directly, `K_ij = k(r_ij)` on the neighbour graph, instead of
    /// `K = T W T`.
    pub direct: bool,
    /// Geodesic neighbourhoods (heat method, per vertex) instead of Euclidean k-NN.
    pub geodesic: bool,
    /// W-GP: the weight (curvature by default).
    pub wgp_weight: WgpWeight,
    /// M-GP: the non-null eigenpairs behind its SIWKS (50, docs/math.md §5).
    pub mgp_eigenpairs: usize,
    /// M-GP and the spectral heat kernel: the operators' assembly (mass, stiffness scale;
    /// the P1 defaults).
    pub mgp_fem: spdeshape_fem::FemParams,
    /// Spectral heat kernel: the non-null eigenpairs `K` (300).
    pub hk_eigenpairs: usize,
    /// Spectral heat kernel: `t = factor · 4 ln 10 / λ_K` (1; the truncation then weighs the
    /// `K`-th mode by 10⁻⁴).
    pub hk_time_factor: f64,
    /// M-GP: never select medial-wall vertices (point field `boundary` = 3, as `gm-mesh`
    /// writes it; docs/math.md §5). Default true.
    pub mgp_mask_medial_wall: bool,
}

impl KernelSpec {
    /// The defaults of `method`.
    pub fn new(method: Method) -> Self {
        KernelSpec {
            method,
            neighbours: None,
            ppd_variant: PpdVariant::Code,
            weight: Weight::AbsRowSum,
            normalize: None,
            direct: false,
            geodesic: false,
            wgp_weight: WgpWeight::Curvature,
            mgp_eigenpairs: 50,
            mgp_fem: spdeshape_fem::FemParams::default(),
            hk_eigenpairs: 300,
            hk_time_factor: 1.0,
            mgp_mask_medial_wall: true,
        }
    }

    /// The same with neighbourhood size `b` (`None` for the default).
    pub fn with_neighbours(mut self, b: Option<usize>) -> Self {
        self.neighbours = b;
        self
    }
}

/// A built kernel and what building it noticed.
pub struct BuiltKernel {
    /// The kernel.
    pub kernel: Box<dyn Kernel>,
    /// Notes for the user (for instance a diagonal raised in direct mode).
    pub notes: Vec<String>,
}

/// Lumped vertex measures: a third of the incident triangle areas, a quarter of the
/// incident tet volumes, or `1/N` for a point cloud. Length `#V`.
pub fn vertex_measure(shape: ShapeRef<'_>) -> Vec<f64> {
    match shape {
        ShapeRef::Tri(m) => {
            let mut a = vec![0.0; m.n_vertices()];
            for (f, ar) in m.faces().iter().zip(m.face_areas()) {
                for &v in f {
                    a[v as usize] += ar / 3.0;
                }
            }
            a
        }
        ShapeRef::Tet(m) => {
            let mut a = vec![0.0; m.n_vertices()];
            for (t, vol) in m.tets().iter().zip(m.signed_volumes()) {
                for &v in t {
                    a[v as usize] += vol.abs() / 4.0;
                }
            }
            a
        }
        ShapeRef::Points(p) => vec![1.0 / p.n_points().max(1) as f64; p.n_points()],
    }
}

fn param(s: impl Into<String>) -> LandmarkError {
    LandmarkError::Parameter(s.into())
}

/// Builds the kernel `spec` names on `shape`.
///
/// Surfaces are centred and scaled to unit area unless `spec.normalize` says otherwise;
/// the Gao kernels' `ε` is a fifth of the mean edge length (of the mean nearest-neighbour
/// distance on point clouds) after that scaling; M-GP runs assembly, the pial/white heat
/// field, the smallest eigenpairs, SIWKS and its distance map (docs/math.md, "M-GP").
///
/// # Errors
/// [`LandmarkError::Parameter`] for a method that does not fit the shape (saliency, W-GP
/// off surfaces, M-GP off tet meshes, geodesic neighbourhoods of a point cloud, direct mode
/// for a non-baseline) or a bad neighbourhood size; the errors of the stages M-GP runs.
pub fn build_kernel(shape: ShapeRef<'_>, spec: &KernelSpec) -> Result<BuiltKernel, LandmarkError> {
    let method = spec.method;
    if method == Method::Saliency {
        return Err(param(
            "mesh saliency has no kernel; use select() or a GP method",
        ));
    }
    if spec.direct && !method.is_baseline() {
        return Err(param(if method == Method::Ppd {
            "direct mode is for the baselines (sm, periodic, rbf, matern, matern32); the PPD base T is not PSD, use K = TWT"
        } else {
            "direct mode is for the baselines sm, periodic, rbf, matern and matern32"
        }));
    }
    if method == Method::HkSpectral {
        let mesh = shape.mesh().ok_or_else(|| {
            param("the spectral heat kernel needs a triangle or tet mesh, not a point cloud")
        })?;
        let kernel = spectral_heat_kernel(mesh, spec)?;
        return Ok(BuiltKernel {
            kernel: Box::new(kernel),
            notes: Vec::new(),
        });
    }
    let mut pts: Vec<Point> = shape.vertices().to_vec();
    let n = pts.len();
    let (measure, dim) = match shape {
        ShapeRef::Tri(m) => (m.total_area(), 2),
        ShapeRef::Tet(m) => (m.total_volume(), 3),
        ShapeRef::Points(_) => (0.0, 3),
    };
    let unit = spec.normalize.unwrap_or(matches!(shape, ShapeRef::Tri(_)));
    let scale = match shape {
        ShapeRef::Points(_) if unit => normalize_points(&mut pts),
        _ if unit && measure > 0.0 => normalize(&mut pts, measure, dim),
        _ => 1.0,
    };
    let b = spec
        .neighbours
        .unwrap_or(method.default_neighbours())
        .min(n.saturating_sub(1));
    let nb =
        if spec.geodesic {
            match shape {
                ShapeRef::Tri(m) => {
                    let scaled = TriMesh::new(pts.clone(), m.faces().to_vec())
                        .map_err(|e| param(e.to_string()))?;
                    Neighbours::geodesic(MeshRef::Tri(&scaled), b)?
                }
                ShapeRef::Tet(m) => {
                    let scaled = TetMesh::new(pts.clone(), m.tets().to_vec())
                        .map_err(|e| param(e.to_string()))?;
                    Neighbours::geodesic(MeshRef::Tet(&scaled), b)?
                }
                ShapeRef::Points(_) => return Err(param(
                    "geodesic neighbourhoods need a mesh; a point cloud has Euclidean ones only",
                )),
            }
        } else {
            Neighbours::knn(&pts, b)?
        };
    let rbar = nb.mean_distance();
    let base = match method {
        Method::Ppd => Some(match spec.ppd_variant {
            PpdVariant::Code => Base::PpdFiveWaves,
            PpdVariant::Thesis => Base::PpdThesis { frequencies: 5 },
            PpdVariant::Physical => Base::PpdPhysical { r_min: 0.5 * rbar },
        }),
        Method::Rbf => Some(Base::Rbf { ell: rbar }),
        Method::Matern => Some(Base::Matern52 { ell: rbar }),
        Method::Matern32 => Some(Base::Matern32 { ell: rbar }),
        Method::Periodic => Some(Base::Periodic),
        Method::Sm => Some(Base::SpectralMixture { r_bar: rbar }),
        _ => None,
    };
    let mut notes = Vec::new();
    if let Some(base) = base {
        let kernel: Box<dyn Kernel> = if spec.direct {
            let k = Direct::new(&nb, &base);
            if k.shift > 0.0 {
                notes.push(format!(
                    "the truncated {method} kernel is indefinite (smallest Ritz value {:.4e}); its diagonal was raised by {:.4e}, and the shifted kernel is positive definite (checked by {})",
                    k.lambda_min, k.shift, k.certified_by
                ));
            }
            Box::new(k)
        } else {
            Box::new(neighbour_map(&nb, &base, spec.weight)?)
        };
        return Ok(BuiltKernel { kernel, notes });
    }
    let area: Vec<f64> = vertex_measure(shape)
        .iter()
        .map(|a| a * scale.powi(dim as i32))
        .collect();
    let eps = {
        let e: Vec<f64> = match shape {
            ShapeRef::Tri(m) => m.edge_lengths(),
            ShapeRef::Tet(m) => m.edge_lengths(),
            ShapeRef::Points(_) => nb.directed.iter().map(|l| l[0].1 / scale).collect(),
        };
        scale * e.iter().sum::<f64>() / e.len().max(1) as f64 / 5.0
    };
    let kernel: Box<dyn Kernel> = match method {
        Method::Hk => Box::new(heat_kernel_map(&nb, &pts, eps, area)?),
        Method::Wgp => {
            let ShapeRef::Tri(m) = shape else {
                return Err(param(
                    "wgp weighs by surface curvature: it needs a triangle mesh",
                ));
            };
            let omega: Vec<f64> = match spec.wgp_weight {
                WgpWeight::Curvature => {
                    let scaled = TriMesh::new(pts.clone(), m.faces().to_vec())
                        .map_err(|e| param(e.to_string()))?;
                    let c = spdeshape_descriptors::curvatures(&scaled);
                    let w = curvature_weight(&area, &c.gaussian, &c.mean);
                    area.iter().zip(&w).map(|(a, w)| a * w).collect()
                }
                WgpWeight::SurfaceVariation => {
                    let c = surface_variation(&pts, 10.min(n.saturating_sub(1)))?;
                    let total: f64 = c.iter().sum();
                    if !(total > 0.0) {
                        return Err(param("the surface variation is zero everywhere (a flat surface): use --wgp-weight curvature or another method"));
                    }
                    area.iter().zip(&c).map(|(a, c)| a * c / total).collect()
                }
            };
            Box::new(heat_kernel_map(&nb, &pts, eps, omega)?)
        }
        Method::Mgp => {
            let ShapeRef::Tet(m) = shape else {
                return Err(param("mgp needs a gray-matter tet mesh (its heat-flow entropy comes from the pial/white heat field)"));
            };
            Box::new(mgp_kernel(m, b, spec.mgp_eigenpairs, &spec.mgp_fem)?)
        }
        _ => unreachable!("the bases, the spectral heat kernel and saliency were handled above"),
    };
    Ok(BuiltKernel { kernel, notes })
}

/// The M-GP chain on a gray-matter tet mesh: assembly, heat field, `k` non-null eigenpairs, SIWKS
/// (dimension-correct normalization), the SIWKS distance map on `b` neighbours and the
/// heat-flow entropy.
fn mgp_kernel(
    m: &TetMesh,
    b: usize,
    k: usize,
    fem: &spdeshape_fem::FemParams,
) -> Result<crate::FeatureMap, LandmarkError> {
    let up = |e: &dyn std::fmt::Display| param(format!("M-GP: {e}"));
    let gm = spdeshape_thickness::GrayMatter::new(m).map_err(|e| up(&e))?;
    let ops = spdeshape_fem::assemble_tet(m, fem).map_err(|e| up(&e))?;
    let heat = spdeshape_thickness::heat_field_with(&gm, &ops.stiffness).map_err(|e| up(&e))?;
    let hfe = spdeshape_descriptors::heat_flow_entropy(&m.vertex_adjacency(), &heat.h)?;
    let (spec, _) = spdeshape_spectrum::eigenpairs(
        &ops,
        &spdeshape_spectrum::EigenRequest::beyond_null(k),
        &mut |_, _| {},
    )
    .map_err(|e| up(&e))?;
    let w = spdeshape_descriptors::siwks(
        &spec,
        3,
        ops.info.measure,
        spdeshape_descriptors::SiwksNorm::LambdaPow,
        &Default::default(),
    )?;
    let s = spdeshape_descriptors::siwks_distance_map(m.vertices(), &w, b)?;
    let sym = s.symbolic();
    let rows: Vec<Vec<(u32, f64)>> = (0..m.n_vertices())
        .map(|j| {
            (sym.col_ptr()[j]..sym.col_ptr()[j + 1])
                .filter(|&p| sym.row_idx()[p] != j)
                .map(|p| (sym.row_idx()[p] as u32, s.val()[p]))
                .collect()
        })
        .collect();
    mgp(&rows, &hfe)
}

/// The spectral heat kernel `K = Σ_i e^{−λ_i t} φ_i φ_iᵀ` over the null and the first `K`
/// non-null eigenpairs (M-orthonormal), `t = factor · 4 ln 10 / λ_K`, as a feature map with
/// the eigenvectors as (dense) rows: PSD of rank `K + c`, `diag K = HKS(·, t)`.
fn spectral_heat_kernel(
    mesh: MeshRef<'_>,
    spec: &KernelSpec,
) -> Result<crate::FeatureMap, LandmarkError> {
    if !(spec.hk_time_factor > 0.0) || spec.hk_eigenpairs == 0 {
        return Err(param(format!(
            "the spectral heat kernel needs eigenpairs >= 1 and a positive time factor, got {} and {}",
            spec.hk_eigenpairs, spec.hk_time_factor
        )));
    }
    let up = |e: &dyn std::fmt::Display| param(format!("spectral heat kernel: {e}"));
    let ops = spdeshape_fem::assemble(mesh, &spec.mgp_fem).map_err(|e| up(&e))?;
    let n = ops.stiffness.nrows();
    let k = spec
        .hk_eigenpairs
        .min(n.saturating_sub(spdeshape_sparse::pattern_components(&ops.stiffness)));
    let (eig, _) = spdeshape_spectrum::eigenpairs(
        &ops,
        &spdeshape_spectrum::EigenRequest::beyond_null(k.max(1)),
        &mut |_, _| {},
    )
    .map_err(|e| up(&e))?;
    let lmax = eig.values.iter().copied().fold(0.0, f64::max);
    let t = spec.hk_time_factor * 4.0 * 10f64.ln() / lmax;
    spdeshape_sparse::memory::reserve(
        &format!(
            "the spectral heat kernel's {} dense rows of {n}",
            eig.values.len()
        ),
        spdeshape_sparse::memory::bytes_of(eig.values.len() as u128 * n as u128, 16),
    )
    .map_err(|e| up(&e))?;
    let rows: Vec<Vec<(u32, f64)>> = (0..eig.values.len())
        .map(|i| (0..n).map(|v| (v as u32, eig.vectors[(v, i)])).collect())
        .collect();
    let w: Vec<f64> = eig.values.iter().map(|l| (-l.max(0.0) * t).exp()).collect();
    crate::FeatureMap::new(n, rows, w)
}

/// Landmarks of one method, with what the outputs need.
pub struct Landmarks {
    /// The selection, in order.
    pub selection: Selection,
    /// The prior variances `diag(K)` (GP methods), length `#V`.
    pub prior: Option<Vec<f64>>,
    /// Mesh saliency per vertex (saliency only), length `#V`.
    pub mesh_saliency: Option<Vec<f64>>,
    /// Notes from building the kernel.
    pub notes: Vec<String>,
}

/// Selects `params.count` landmarks on `shape` by `spec`: the greedy maximal-variance
/// selection on the kernel, or the most salient vertices for [`Method::Saliency`].
///
/// # Errors
/// As [`build_kernel`] and [`greedy`]; saliency needs a triangle mesh.
pub fn select(
    shape: ShapeRef<'_>,
    spec: &KernelSpec,
    params: &GreedyParams,
) -> Result<Landmarks, LandmarkError> {
    if spec.method == Method::Saliency {
        let ShapeRef::Tri(m) = shape else {
            return Err(param("mesh saliency needs a triangle mesh"));
        };
        let s = crate::saliency::mesh_saliency(m, &Default::default())?;
        let lm = crate::saliency::saliency_landmarks(&s, params.count);
        return Ok(Landmarks {
            selection: Selection {
                variances: lm.iter().map(|&v| s[v as usize]).collect(),
                landmarks: lm,
                residual: s.clone(),
                columns: Vec::new(),
                step_seconds: Vec::new(),
                stopped: "count",
            },
            prior: None,
            mesh_saliency: Some(s),
            notes: Vec::new(),
        });
    }
    let built = build_kernel(shape, spec)?;
    let prior = built.kernel.diag();
    let mut params = params.clone();
    if let (Method::Mgp, true, ShapeRef::Tet(m)) = (spec.method, spec.mgp_mask_medial_wall, shape) {
        if let Some(b) = m.point_fields().get("boundary") {
            let wall: Vec<bool> = b.values.as_slice().iter().map(|&x| x == 3.0).collect();
            if wall.len() == m.n_vertices() && wall.iter().any(|&w| w) {
                let mut x = params
                    .exclude
                    .take()
                    .unwrap_or_else(|| vec![false; wall.len()]);
                for (e, w) in x.iter_mut().zip(&wall) {
                    *e |= *w;
                }
                params.exclude = Some(x);
            }
        }
    }
    let selection = greedy(built.kernel.as_ref(), &params)?;
    Ok(Landmarks {
        selection,
        prior: Some(prior),
        mesh_saliency: None,
        notes: built.notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use spdeshape_mesh::shapes;
    use spdeshape_names::Named;

    #[test]
    fn names_defaults_and_refusals() {
        for &m in Method::ALL {
            assert_eq!(m.name().parse::<Method>(), Ok(m));
        }
        assert!("PPD".parse::<Method>().is_err());
        assert_eq!(Method::Hk.default_neighbours(), 100);
        assert_eq!(Method::Wgp.default_neighbours(), 500);
        assert_eq!(Method::Ppd.default_neighbours(), 50);
        let box_ = shapes::kuhn_box([3, 3, 3], [1.0; 3]);
        let tet = ShapeRef::Tet(&box_);
        let mut spec = KernelSpec::new(Method::Ppd);
        spec.direct = true;
        let e = build_kernel(tet, &spec).err().unwrap().to_string();
        assert!(e.contains("not PSD"), "{e}");
        let e = build_kernel(tet, &KernelSpec::new(Method::Wgp))
            .err()
            .unwrap();
        assert!(e.to_string().contains("triangle mesh"), "{e}");
        let e = select(
            tet,
            &KernelSpec::new(Method::Saliency),
            &GreedyParams::default(),
        );
        assert!(e.err().unwrap().to_string().contains("triangle mesh"));
        let bad = GreedyParams {
            drop: 1.5,
            ..Default::default()
        };
        let e = select(tet, &KernelSpec::new(Method::Ppd), &bad)
            .err()
            .unwrap();
        assert!(e.to_string().contains("drop tolerance"), "{e}");
    }

    #[test]
    fn select_matches_the_kernel_built_by_hand() {
        // The spec's PPD on a tet box equals neighbour_map() on the same 20-neighbour graph.
        let m = shapes::kuhn_box([4, 4, 4], [1.0; 3]);
        let spec = KernelSpec::new(Method::Ppd).with_neighbours(Some(20));
        let params = GreedyParams {
            count: 10,
            ..Default::default()
        };
        let lm = select(ShapeRef::Tet(&m), &spec, &params).unwrap();
        let nb = Neighbours::knn(m.vertices(), 20).unwrap();
        let k = neighbour_map(&nb, &Base::PpdFiveWaves, Weight::AbsRowSum).unwrap();
        let by_hand = greedy(&k, &params).unwrap();
        assert_eq!(lm.selection.landmarks, by_hand.landmarks);
        assert_eq!(lm.prior.unwrap(), k.diag());
    }
}
