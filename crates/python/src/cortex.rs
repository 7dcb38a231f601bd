//! The gray-matter side: meshing, the heat field, thickness, tHFS and the whole subject
//! pipeline (docs/math.md §2-§3).
use std::path::PathBuf;

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use spdeshape_io::Data;
use spdeshape_meshgen::CortexMask;
use spdeshape_pipeline::{
    gray_matter_of, read_mask, run_subject, GmSettings, SubjectSettings, ThicknessMethod,
};
use spdeshape_spectrum::{eigenpairs, EigenRequest};
use spdeshape_thickness::thfs::{thfs as thfs_of, vector_form, ThfsParams};
use spdeshape_thickness::trace::{trace_all, Method, Score};
use spdeshape_thickness::{heat_field as heat_of, GrayMatter, Label};

use crate::convert::{array2, data_dict, json, mat, points, tet_mesh, tri_mesh};
use crate::error::{parameter, IntoPy};
use crate::progress;
use crate::spectral::fem_params;

fn score(name: &str) -> PyResult<Score> {
    name.parse::<Score>().py()
}

fn sides(name: &str) -> PyResult<Vec<Label>> {
    Ok(name.parse::<spdeshape_pipeline::Sides>().py()?.labels())
}

fn points_array<'py>(py: Python<'py>, p: &[[f64; 3]]) -> PyResult<Bound<'py, PyAny>> {
    array2(py, p.len(), 3, p.iter().flatten().copied().collect())
}

/// The Dirichlet heat field of a gray-matter mesh: a dict with `h` (n,), `tet_gradient`
/// (m, 3), `vertex_gradient` (n, 3), `flux` (m, 3).
#[pyfunction]
pub fn heat_field<'py>(py: Python<'py>, mesh: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    let m = tet_mesh(mesh, "heat_field")?;
    let heat = py.detach(|| {
        let gm = GrayMatter::new(&m).py()?;
        heat_of(&gm).py()
    })?;
    let d = PyDict::new(py);
    d.set_item("flux", points_array(py, &heat.flux())?)?;
    d.set_item("tet_gradient", points_array(py, &heat.tet_gradient)?)?;
    d.set_item("vertex_gradient", points_array(py, &heat.vertex_gradient)?)?;
    d.set_item("h", PyArray1::from_vec(py, heat.h))?;
    Ok(d)
}

/// Thickness of a gray-matter mesh: a dict with `per_vertex` (n,), `per_input` (input
/// vertices,; NaN on the medial wall) or None, `located` (input vertices without a mesh
/// vertex, interpolated at their place on the mesh from `pial` and `white`, the input
/// surfaces' (input vertices, 3) positions), `outcome` (n,), `end` (n, 3), `fallback`,
/// `failed`, `heat` (n,).
#[pyfunction]
#[pyo3(signature = (mesh, method="streamline", score="drop", sides="both", cap=5.0, pial=None, white=None))]
#[allow(clippy::too_many_arguments)]
pub fn thickness<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    method: &str,
    score: &str,
    sides: &str,
    cap: f64,
    pial: Option<&Bound<'py, PyAny>>,
    white: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let surfaces = match (pial, white) {
        (Some(p), Some(w)) => Some((points(p, "pial")?, points(w, "white")?)),
        (None, None) => None,
        _ => {
            return Err(parameter(
                "pial and white go together: give both input surfaces' positions or neither",
            ))
        }
    };
    let method = ThicknessMethod::new(
        method
            .parse::<spdeshape_pipeline::ThicknessEstimator>()
            .py()?,
        self::score(score)?,
    );
    let from = self::sides(sides)?;
    if !(cap > 0.0) {
        return Err(parameter(format!("cap must be positive, got {cap}")));
    }
    let m = tet_mesh(mesh, "thickness")?;
    let n = m.n_vertices();
    let (t, per_input, h, outcome, ends) = py.detach(|| {
        let gm = GrayMatter::new(&m).py()?;
        let heat = heat_of(&gm).py()?;
        let t = spdeshape_pipeline::thickness::thickness(&gm, &heat, method, &from).py()?;
        // Not given: the files the mesh records, when it needs them.
        let recorded = match &surfaces {
            Some(_) => None,
            None => spdeshape_pipeline::input_surfaces(
                std::path::Path::new("the gray-matter mesh"),
                &m,
                !gm.missing_cortex().is_empty(),
                None,
                None,
            )
            .py()?,
        };
        let inputs = match (&surfaces, &recorded) {
            (Some((p, w)), _) => Some(spdeshape_thickness::InputSurfaces { pial: p, white: w }),
            (None, Some((p, w))) => Some(spdeshape_thickness::InputSurfaces::of(p, w)),
            (None, None) => None,
        };
        let per_input = if gm.input_vertices > 0 {
            Some(t.per_input_vertex(&gm, method, cap, inputs).py()?)
        } else {
            None
        };
        let mut outcome = vec![f64::NAN; n];
        let mut ends = vec![[f64::NAN; 3]; n];
        for &(v, o) in &t.outcomes {
            outcome[v as usize] = o.code();
        }
        for &(v, e) in &t.ends {
            ends[v as usize] = e;
        }
        PyResult::Ok((t, per_input, heat.h, outcome, ends))
    })?;
    let d = PyDict::new(py);
    d.set_item(
        "per_vertex",
        PyArray1::from_vec(py, t.per_mesh_vertex(n, method, cap)),
    )?;
    d.set_item("located", per_input.as_ref().map_or(0, |p| p.located))?;
    d.set_item(
        "per_input",
        per_input.map(|p| PyArray1::from_vec(py, p.values)),
    )?;
    d.set_item("outcome", PyArray1::from_vec(py, outcome))?;
    d.set_item("end", points_array(py, &ends)?)?;
    d.set_item("fallback", t.fallback)?;
    d.set_item("failed", t.failed)?;
    d.set_item("heat", PyArray1::from_vec(py, h))?;
    d.set_item("method", method.name())?;
    Ok(d)
}

/// The single tHFS from the pial starts: `(F (pairs, steps), times (steps,), starts
/// (pairs,))`, and the vector form (PCA axes, flattened) when `vector` is true.
#[pyfunction]
#[pyo3(signature = (mesh, k=50, steps=25, t0=0.0, dt_factor=2.5, trajectories="streamline", mass="consistent", stiffness_scale=1.0, vector=false, progress=false))]
#[allow(clippy::too_many_arguments)]
pub fn thfs<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    k: usize,
    steps: usize,
    t0: f64,
    dt_factor: f64,
    trajectories: &str,
    mass: &str,
    stiffness_scale: f64,
    vector: bool,
    progress: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let method: Method = trajectories
        .parse::<spdeshape_thickness::trace::TrajectoryKind>()
        .py()?
        .into();
    let fem = fem_params(mass, stiffness_scale)?;
    let m = tet_mesh(mesh, "thfs")?;
    let params = ThfsParams {
        steps,
        t0,
        dt_factor,
        ..ThfsParams::default()
    };
    let (f, times, starts, vec) = py.detach(|| {
        let gm = GrayMatter::new(&m).py()?;
        let ops = spdeshape_fem::assemble_tet(&m, &fem).py()?;
        let heat = spdeshape_thickness::heat_field_with(&gm, &ops.stiffness).py()?;
        let pairs = trace_all(&gm, &heat, Label::Pial, method);
        let pb = progress::bar(progress, k as u64, "eigenpairs");
        let (spec, _) = eigenpairs(&ops, &EigenRequest::beyond_null(k), &mut |d, _| {
            pb.set_position(d as u64)
        })
        .py()?;
        pb.finish_and_clear();
        let (f, times) = thfs_of(&spec, &m, &pairs, &params).py()?;
        let starts: Vec<i64> = pairs
            .iter()
            .filter(|p| p.length.is_finite())
            .map(|p| p.start as i64)
            .collect();
        let v = if vector {
            Some(vector_form(&f, 2).py()?)
        } else {
            None
        };
        PyResult::Ok((f, times, starts, v))
    })?;
    let fm = mat(py, f.as_ref())?;
    let out = (
        fm,
        PyArray1::from_vec(py, times),
        PyArray1::from_vec(py, starts),
        vec.map(|v| PyArray1::from_vec(py, v)),
    );
    Ok(out.into_pyobject(py)?.into_any())
}

/// `(mesh dict, report)`: the gray-matter tet mesh of a pial/white pair (TetGen in a child
/// process). `mask` is None (automatic medial wall), a path (FreeSurfer `.label` or a
/// per-vertex file) or a boolean array (true = cortex).
#[pyfunction]
#[pyo3(signature = (pial, white, mask=None, wall_tol=None, faces=None, max_volume=Some(0.8), radius_edge=1.2, rounds=3, push=0.5, escalate=8, max_move=2.0, remesh=4, time_limit=1800.0, tetgen=None, progress=false))]
#[allow(clippy::too_many_arguments)]
pub fn gm_mesh<'py>(
    py: Python<'py>,
    pial: &Bound<'py, PyAny>,
    white: &Bound<'py, PyAny>,
    mask: Option<&Bound<'py, PyAny>>,
    wall_tol: Option<f64>,
    faces: Option<usize>,
    max_volume: Option<f64>,
    radius_edge: f64,
    rounds: usize,
    push: f64,
    escalate: usize,
    max_move: f64,
    remesh: usize,
    time_limit: f64,
    tetgen: Option<PathBuf>,
    progress: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let p = tri_mesh(pial, "gm_mesh (pial)")?;
    let w = tri_mesh(white, "gm_mesh (white)")?;
    let cortex = match mask {
        None => CortexMask::Auto { wall_tol },
        Some(m) => {
            match m.extract::<PathBuf>() {
                Ok(path) => read_mask(&path, p.n_vertices()).py()?,
                Err(_) => {
                    let v: Vec<bool> = m
                    .py()
                    .import("numpy")?
                    .getattr("asarray")?
                    .call1((m, "bool"))?
                    .call_method0("tolist")?
                    .extract()
                    .map_err(|_| parameter("mask must be a path or a boolean array with one value per pial vertex"))?;
                    CortexMask::Given(v, "a boolean array".into())
                }
            }
        }
    };
    let s = GmSettings {
        mask: None, // the mask is `cortex`, read above
        wall_tol,
        faces,
        max_volume,
        radius_edge,
        rounds,
        push,
        escalate,
        max_move,
        remesh,
        time_limit,
        tetgen,
    };
    let (mesh, report) = py.detach(|| {
        let pb = progress::spinner(progress, "gray-matter mesh");
        let r = gray_matter_of(&p, &w, &cortex, &s, &mut |stage| {
            pb.set_message(stage.to_string())
        })
        .py();
        pb.finish_and_clear();
        r
    })?;
    let d = data_dict(py, &Data::Tet(mesh))?;
    Ok((d, json(py, &report)?).into_pyobject(py)?.into_any())
}

/// `s` with the pipeline's counts (eigenpairs, tHFS steps, SIWKS energies, landmarks), the
/// landmark method and the meshing settings (faces, maximum volume, TetGen) from Python.
pub fn subject_settings(
    mut s: SubjectSettings,
    counts: (usize, usize, usize, usize),
    method: &str,
    gm: (Option<usize>, Option<f64>, Option<PathBuf>),
) -> PyResult<SubjectSettings> {
    let m = method.parse::<spdeshape_landmarks::Method>().py()?;
    (s.eigenpairs, s.thfs_steps, s.siwks_energies, s.landmarks) = counts;
    s.kernel = spdeshape_landmarks::KernelSpec::new(m);
    (s.gm.faces, s.gm.max_volume, s.gm.tetgen) = gm;
    Ok(s)
}

/// The whole subject pipeline into `outdir` (resumable); the summary as a dict.
#[pyfunction]
#[pyo3(signature = (pial, white, outdir, eigenpairs=50, thfs_steps=25, siwks_energies=100, landmarks=200, method="ppd", mask=None, faces=None, max_volume=Some(0.8), tetgen=None, progress=false, mass="consistent"))]
#[allow(clippy::too_many_arguments)]
pub fn subject<'py>(
    py: Python<'py>,
    pial: PathBuf,
    white: PathBuf,
    outdir: PathBuf,
    eigenpairs: usize,
    thfs_steps: usize,
    siwks_energies: usize,
    landmarks: usize,
    method: &str,
    mask: Option<PathBuf>,
    faces: Option<usize>,
    max_volume: Option<f64>,
    tetgen: Option<PathBuf>,
    progress: bool,
    mass: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let mut s = subject_settings(
        SubjectSettings::new(pial, white, outdir),
        (eigenpairs, thfs_steps, siwks_energies, landmarks),
        method,
        (faces, max_volume, tetgen),
    )?;
    s.gm.mask = mask;
    s.mass = fem_params(mass, 1.0)?.mass;
    let summary = py.detach(|| {
        let pb = progress::spinner(progress, "subject");
        let r = run_subject(&s, &mut |rec| pb.set_message(rec.stage.to_string())).py();
        pb.finish_and_clear();
        r
    })?;
    json(py, &summary)
}
