//! Operators, eigenpairs, spectral descriptors, geodesics and curvatures (docs/math.md §1,
//! §4, §10). The Python wrappers in `python/spdeshape/__init__.py` document the arguments.
use std::time::Instant;

use faer::sparse::SparseColMat;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use spdeshape_descriptors::{
    curvatures as curv, hks_normalized, sihks as sihks_of, siwks as siwks_of, siwks_distance_map,
    wks as wks_of, Descriptor, GeodesicParams, GeodesicPrecision, HeatBoundary, HeatGeodesics,
    HksNorm, HksNormName, SihksParams, SiwksNorm, WksParams,
};
use spdeshape_fem::{FemOperators, FemParams, MassKind};
use spdeshape_io::Data;
use spdeshape_spectrum::{EigenRequest, Pairs, Spectrum};

use crate::convert::{fem_mesh, indices, mat, mat_in, points, tri_mesh, vector};
use crate::error::{parameter, IntoPy};
use crate::progress;

/// The FEM parameters named by Python arguments.
pub fn fem_params(mass: &str, stiffness_scale: f64) -> PyResult<FemParams> {
    let mass = mass.parse::<MassKind>().py()?;
    if !(stiffness_scale > 0.0 && stiffness_scale.is_finite()) {
        return Err(parameter(format!(
            "stiffness_scale must be positive, got {stiffness_scale}"
        )));
    }
    Ok(FemParams {
        mass,
        stiffness_scale,
        ..FemParams::default()
    })
}

/// The operators of a triangle or tet mesh.
pub fn assemble(data: &Data, params: &FemParams) -> PyResult<FemOperators> {
    spdeshape_pipeline::operators(data, "the mesh", params).py()
}

/// A sparse matrix as the `(data, indices, indptr)` of `scipy.sparse.csc_matrix`.
fn csc<'py>(py: Python<'py>, a: &SparseColMat<usize, f64>) -> PyResult<Bound<'py, PyAny>> {
    let s = a.symbolic();
    let indptr: Vec<i64> = s.col_ptr().iter().map(|&i| i as i64).collect();
    let idx: Vec<i64> = s.row_idx().iter().map(|&i| i as i64).collect();
    let t = (
        PyArray1::from_slice(py, a.val()),
        PyArray1::from_vec(py, idx),
        PyArray1::from_vec(py, indptr),
    );
    Ok(t.into_pyobject(py)?.into_any())
}

/// `(K, M, info)`: stiffness and mass as CSC triples, and what assembly found.
#[pyfunction]
#[pyo3(signature = (mesh, mass="consistent", stiffness_scale=1.0))]
pub fn operators<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    mass: &str,
    stiffness_scale: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let data = fem_mesh(mesh, "operators")?;
    let params = fem_params(mass, stiffness_scale)?;
    let ops = py.detach(|| assemble(&data, &params))?;
    let info = PyDict::new(py);
    info.set_item("degenerate_elements", ops.info.degenerate_elements)?;
    info.set_item("first_degenerate", ops.info.first_degenerate)?;
    Ok((csc(py, &ops.stiffness)?, csc(py, &ops.mass)?, info)
        .into_pyobject(py)?
        .into_any())
}

/// `(values (k,), vectors (n, k), info)`: the `k` smallest eigenpairs of `K φ = λ M φ`.
#[pyfunction]
#[pyo3(signature = (mesh, k, mass="consistent", stiffness_scale=1.0, sigma=None, tol=1e-10, seed=42, progress=false))]
#[allow(clippy::too_many_arguments)]
pub fn eigenpairs<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    k: usize,
    mass: &str,
    stiffness_scale: f64,
    sigma: Option<f64>,
    tol: f64,
    seed: u64,
    progress: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let t0 = Instant::now();
    let data = fem_mesh(mesh, "eigenpairs")?;
    let convert_in = t0.elapsed().as_secs_f64();
    let params = fem_params(mass, stiffness_scale)?;
    if !(tol > 0.0) {
        return Err(parameter(format!("tol must be positive, got {tol}")));
    }
    let (spec, info, rust_seconds) = py.detach(|| {
        let t = Instant::now();
        let ops = assemble(&data, &params)?;
        let pb = progress::bar(progress, k as u64, "eigenpairs");
        let ep = EigenRequest {
            pairs: Pairs::Smallest(k),
            sigma,
            tol,
            seed,
            ..EigenRequest::default()
        };
        let r =
            spdeshape_spectrum::eigenpairs(&ops, &ep, &mut |done, _| pb.set_position(done as u64))
                .py();
        pb.finish_and_clear();
        r.map(|(s, i)| (s, i, t.elapsed().as_secs_f64()))
    })?;
    let t1 = Instant::now();
    let values = PyArray1::from_slice(py, &spec.values);
    let vectors = mat(py, spec.vectors.as_ref())?;
    let d = PyDict::new(py);
    d.set_item("method", info.diagnostics.method)?;
    d.set_item("sigma", info.diagnostics.sigma)?;
    d.set_item(
        "residuals",
        PyArray1::from_slice(py, &info.diagnostics.residuals),
    )?;
    d.set_item("max_residual", info.diagnostics.max_residual)?;
    d.set_item(
        "orthonormality_error",
        info.diagnostics.orthonormality_error,
    )?;
    d.set_item("zero_eigenvalues", info.diagnostics.zero_eigenvalues)?;
    d.set_item("converged", info.diagnostics.converged)?;
    d.set_item("restarts", info.diagnostics.restarts)?;
    d.set_item("solves", info.profile.solves)?;
    let certs = pyo3::types::PyList::empty(py);
    for c in &info.diagnostics.certificates {
        let e = PyDict::new(py);
        e.set_item("shift", c.shift)?;
        e.set_item("count", c.count)?;
        e.set_item("computed", c.computed)?;
        e.set_item("recovered", c.recovered)?;
        e.set_item("seconds", c.seconds)?;
        e.set_item("holds", c.holds())?;
        certs.append(e)?;
    }
    d.set_item("certificates", certs)?;
    d.set_item("rust_seconds", rust_seconds)?;
    d.set_item("convert_seconds", convert_in + t1.elapsed().as_secs_f64())?;
    Ok((values, vectors, d).into_pyobject(py)?.into_any())
}

/// A spectrum from Python's `(values (k,), vectors (n, k))`.
fn spectrum(values: &Bound<'_, PyAny>, vectors: &Bound<'_, PyAny>) -> PyResult<Spectrum> {
    let v = vector(values, "evals")?;
    let vectors = mat_in(vectors, "evecs")?;
    if vectors.ncols() != v.len() {
        return Err(parameter(format!(
            "evecs has {} columns for {} eigenvalues",
            vectors.ncols(),
            v.len()
        )));
    }
    let finite = (0..vectors.ncols()).all(|j| vectors.col(j).iter().all(|x| x.is_finite()));
    if !finite || v.iter().any(|x| !x.is_finite()) {
        return Err(parameter("evals and evecs must be finite"));
    }
    Ok(Spectrum { values: v, vectors })
}

fn descriptor<'py>(py: Python<'py>, d: &Descriptor) -> PyResult<Bound<'py, PyAny>> {
    Ok((
        mat(py, d.values.as_ref())?,
        PyArray1::from_slice(py, &d.grid),
    )
        .into_pyobject(py)?
        .into_any())
}

/// `(values (n, T), times (T,))`: the heat kernel signature.
#[pyfunction]
#[pyo3(signature = (evals, evecs, times=100, norm="none", masses=None))]
pub fn hks<'py>(
    py: Python<'py>,
    evals: &Bound<'py, PyAny>,
    evecs: &Bound<'py, PyAny>,
    times: usize,
    norm: &str,
    masses: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let spec = spectrum(evals, evecs)?;
    let norm = match (norm.parse::<HksNormName>().py()?, masses) {
        (HksNormName::Mass, None) => return Err(parameter("norm=\"mass\" needs masses (the lumped vertex masses, e.g. operators(mesh)[1].sum(axis=0))")),
        (name, m) => {
            let m = m.map(|m| vector(m, "masses")).transpose()?;
            HksNorm::of(name, || m.unwrap_or_default())
        }
    };
    let d = py.detach(|| hks_normalized(&spec, times, &norm).py())?;
    descriptor(py, &d)
}

/// `(values (n, F), frequencies (F,))`: the scale-invariant HKS.
#[pyfunction]
#[pyo3(signature = (evals, evecs, alpha=2.0, dtau=0.0625, n_freq=6, extend=2.0))]
pub fn sihks<'py>(
    py: Python<'py>,
    evals: &Bound<'py, PyAny>,
    evecs: &Bound<'py, PyAny>,
    alpha: f64,
    dtau: f64,
    n_freq: usize,
    extend: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let spec = spectrum(evals, evecs)?;
    let p = SihksParams {
        alpha,
        dtau,
        n_freq,
        extend,
    };
    let d = py.detach(|| sihks_of(&spec, &p).py())?;
    descriptor(py, &d)
}

/// `(values (n, E), log_energies (E,))`: the wave kernel signature.
#[pyfunction]
#[pyo3(signature = (evals, evecs, energies=100, variance=6.0))]
pub fn wks<'py>(
    py: Python<'py>,
    evals: &Bound<'py, PyAny>,
    evecs: &Bound<'py, PyAny>,
    energies: usize,
    variance: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let spec = spectrum(evals, evecs)?;
    let p = WksParams {
        n_energies: energies,
        variance,
    };
    let d = py.detach(|| wks_of(&spec, &p).py())?;
    descriptor(py, &d)
}

/// `(values (n, E), log_energies (E,))`: the scale-invariant WKS.
#[pyfunction]
#[pyo3(signature = (evals, evecs, dim, total_mass=f64::NAN, norm="lambda", energies=100, variance=6.0))]
#[allow(clippy::too_many_arguments)]
pub fn siwks<'py>(
    py: Python<'py>,
    evals: &Bound<'py, PyAny>,
    evecs: &Bound<'py, PyAny>,
    dim: usize,
    total_mass: f64,
    norm: &str,
    energies: usize,
    variance: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let spec = spectrum(evals, evecs)?;
    let norm = norm.parse::<SiwksNorm>().py()?;
    if norm == SiwksNorm::Volume && !(total_mass > 0.0) {
        return Err(parameter(
            "norm=\"volume\" needs the total mass (area or volume) of the mesh, positive",
        ));
    }
    let p = WksParams {
        n_energies: energies,
        variance,
    };
    let d = py.detach(|| siwks_of(&spec, dim, total_mass, norm, &p).py())?;
    descriptor(py, &d)
}

/// The SIWKS distance map on the union k-NN graph, as a CSC triple.
#[pyfunction]
#[pyo3(signature = (vertices, values, knn=20))]
pub fn siwks_distance<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    values: &Bound<'py, PyAny>,
    knn: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let pts = points(vertices, "vertices")?;
    let values = mat_in(values, "siwks")?;
    let d = Descriptor {
        grid: (0..values.ncols()).map(|j| j as f64).collect(),
        values,
    };
    let s = py.detach(|| siwks_distance_map(&pts, &d, knn).py())?;
    csc(py, &s)
}

/// Geodesic distance from the sources by the heat method, one value per vertex.
#[pyfunction]
#[pyo3(signature = (mesh, sources, time_factor=1.0, boundary="neumann", precision="auto"))]
pub fn geodesic<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    sources: Vec<i64>,
    time_factor: f64,
    boundary: &str,
    precision: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let data = fem_mesh(mesh, "geodesic")?;
    let n = data.vertices().map_or(0, |v| v.len());
    let src = indices(&sources, n, "source")?;
    if src.is_empty() {
        return Err(parameter("geodesic needs at least one source vertex"));
    }
    let params = GeodesicParams {
        m: time_factor,
        boundary: boundary.parse::<HeatBoundary>().py()?,
        precision: precision.parse::<GeodesicPrecision>().py()?,
    };
    let d = py.detach(|| {
        let g = match &data {
            Data::Tri(m) => HeatGeodesics::for_tri_with(m, &params),
            Data::Tet(m) => HeatGeodesics::for_tet_with(m, &params),
            other => {
                return Err(parameter(format!(
                    "geodesic needs a triangle or tetrahedral mesh, got a {}",
                    other.kind_name()
                )))
            }
        }
        .py()?;
        g.distance(&src).py()
    })?;
    Ok(PyArray1::from_vec(py, d).into_any())
}

/// Meyer et al.'s discrete curvatures of a triangle mesh: a dict of `(n,)` arrays.
#[pyfunction]
pub fn curvatures<'py>(py: Python<'py>, mesh: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    let m = tri_mesh(mesh, "curvatures")?;
    let c = py.detach(|| curv(&m));
    let d = PyDict::new(py);
    d.set_item("gaussian", PyArray1::from_vec(py, c.gaussian))?;
    d.set_item("mean", PyArray1::from_vec(py, c.mean))?;
    d.set_item("k1", PyArray1::from_vec(py, c.k1))?;
    d.set_item("k2", PyArray1::from_vec(py, c.k2))?;
    d.set_item("mixed_area", PyArray1::from_vec(py, c.mixed_area))?;
    Ok(d)
}
