//! Landmarks and learning: GP landmarks and saliency (docs/math.md §5-§8), PCA, per-shape
//! features, classifiers and cross-validation (docs/math.md §11).
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use spdeshape_cohort::ClassifierName;
use spdeshape_landmarks::{select, GreedyParams, KernelSpec, Method, PpdVariant, WgpWeight};
use spdeshape_learn::{
    cross_validate as cv_of, pca as pca_of, shape_feature as feature_of, Classifier, CvParams,
    Mode, Recipe, SvmKernel, Tune,
};

use crate::convert::{json, mat, mat_in, mesh_of};
use crate::error::{parameter, IntoPy};
use crate::spectral::fem_params;

/// Greedy GP landmarks (or mesh saliency): a dict with `landmarks` (m,), `variances` (m,),
/// `stopped`, `prior` (n,) or None, `saliency` (n,) or None, `residual` (n,), `notes`.
#[pyfunction]
#[pyo3(signature = (mesh, method="ppd", n=200, neighbours=None, ppd_variant="code", weight="abs", normalize=None, direct=false, geodesic=false, wgp_weight="curvature", drop=1e-9, mass="consistent"))]
#[allow(clippy::too_many_arguments)]
pub fn landmarks<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    method: &str,
    n: usize,
    neighbours: Option<usize>,
    ppd_variant: &str,
    weight: &str,
    normalize: Option<bool>,
    direct: bool,
    geodesic: bool,
    wgp_weight: &str,
    drop: f64,
    mass: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let m = method.parse::<Method>().py()?;
    let spec = KernelSpec {
        neighbours,
        ppd_variant: ppd_variant.parse::<PpdVariant>().py()?,
        weight: weight
            .parse::<spdeshape_landmarks::kernels::Weight>()
            .py()?,
        normalize,
        direct,
        geodesic,
        wgp_weight: wgp_weight.parse::<WgpWeight>().py()?,
        mgp_fem: fem_params(mass, 1.0)?,
        ..KernelSpec::new(m)
    };
    if !(drop >= 0.0) {
        return Err(parameter(format!("drop must be >= 0, got {drop}")));
    }
    let data = mesh_of(mesh)?;
    let lm = py.detach(|| {
        let shape = data
            .shape()
            .ok_or_else(|| parameter("landmarks need a mesh or a point cloud"))?;
        select(
            shape,
            &spec,
            &GreedyParams {
                count: n,
                drop,
                ..Default::default()
            },
        )
        .py()
    })?;
    let d = PyDict::new(py);
    let sel = lm.selection;
    d.set_item(
        "landmarks",
        PyArray1::from_vec(py, sel.landmarks.iter().map(|&i| i as i64).collect()),
    )?;
    d.set_item("variances", PyArray1::from_vec(py, sel.variances))?;
    d.set_item("residual", PyArray1::from_vec(py, sel.residual))?;
    d.set_item("stopped", sel.stopped)?;
    d.set_item("prior", lm.prior.map(|p| PyArray1::from_vec(py, p)))?;
    d.set_item(
        "saliency",
        lm.mesh_saliency.map(|p| PyArray1::from_vec(py, p)),
    )?;
    d.set_item("notes", lm.notes)?;
    Ok(d)
}

/// PCA of the rows: `(mean (p,), axes (p, r), explained_variance (r,), explained_ratio (r,))`.
#[pyfunction]
pub fn pca<'py>(py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let x = mat_in(x, "x")?;
    let p = py.detach(|| pca_of(x.as_ref()).py())?;
    Ok((
        PyArray1::from_vec(py, p.mean),
        mat(py, p.axes.as_ref())?,
        PyArray1::from_vec(py, p.explained_variance),
        PyArray1::from_vec(py, p.explained_ratio),
    )
        .into_pyobject(py)?
        .into_any())
}

/// The per-shape feature mode of a name.
pub fn mode_of(name: &str) -> PyResult<Mode> {
    name.parse::<Mode>().py()
}

/// One shape's feature vector from its `(landmarks, descriptor)` matrix.
#[pyfunction]
#[pyo3(signature = (f, mode="pca_axes"))]
pub fn shape_feature<'py>(
    py: Python<'py>,
    f: &Bound<'py, PyAny>,
    mode: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let mode = mode_of(mode)?;
    let f = mat_in(f, "f")?;
    let v = feature_of(f.as_ref(), mode).py()?;
    Ok(PyArray1::from_vec(py, v).into_any())
}

/// The accumulated-curvature curves of `spdeshape ac` (docs/math.md §8): a dict from the
/// curve's name (`"max (by curvature)"`, then each method's) to its `(n,)` curve.
#[pyfunction]
#[pyo3(signature = (mesh, methods=vec!["ppd".to_string(), "wgp".to_string(), "hk".to_string(), "sm".to_string(), "periodic".to_string(), "saliency".to_string()], n=200, neighbours=None))]
pub fn ac_curves<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    methods: Vec<String>,
    n: usize,
    neighbours: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let m = crate::convert::tri_mesh(mesh, "mesh")?;
    let methods: Vec<Method> = methods
        .iter()
        .map(|s| s.parse::<Method>().py())
        .collect::<PyResult<_>>()?;
    let curves =
        py.detach(|| spdeshape_landmarks::saliency::ac_curves(&m, &methods, n, neighbours).py())?;
    let d = PyDict::new(py);
    for (name, c) in curves {
        d.set_item(name, PyArray1::from_vec(py, c))?;
    }
    Ok(d)
}

/// The classifier named by the Python arguments: a name of
/// `spdeshape_cohort::ClassifierName` (the command line's), with `c`, `gamma` and `rounds`.
pub fn classifier(name: &str, c: f64, gamma: Option<f64>, rounds: usize) -> PyResult<Classifier> {
    let named = name.parse::<ClassifierName>().py()?;
    match named.classifier() {
        Some(Classifier::Svm { kernel, .. }) => Ok(Classifier::Svm {
            kernel: match kernel {
                SvmKernel::Rbf { .. } => SvmKernel::Rbf { gamma },
                k => k,
            },
            c,
        }),
        Some(Classifier::AdaBoost {
            learning_rate,
            split,
            ..
        }) => Ok(Classifier::AdaBoost {
            rounds,
            learning_rate,
            split,
        }),
        None => Err(parameter(format!(
            "classifier {name:?} is a deep GP: use cohort_classify(classifiers=[\"dgp\"]) or the gp command"
        ))),
    }
}

fn labels(y: &Bound<'_, PyAny>) -> PyResult<Vec<bool>> {
    y.py()
        .import("numpy")?
        .getattr("asarray")?
        .call1((y, "bool"))?
        .call_method0("tolist")?
        .extract()
        .map_err(|_| parameter("y must be a 1-D array of labels (true or 1 = the positive class)"))
}

/// Repeated stratified k-fold cross-validation: the report as a dict (per-repeat metrics,
/// mean and std of ACC, SEN, SPE and AUC, the pooled confusion matrix, out-of-fold scores).
#[pyfunction]
#[pyo3(signature = (x, y, classifier="svm", c=1.0, gamma=None, rounds=100, standardize=false, pca=None, tune=false, folds=10, repeats=10, seed=0, stratified=true))]
#[allow(clippy::too_many_arguments)]
pub fn cross_validate<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    classifier: &str,
    c: f64,
    gamma: Option<f64>,
    rounds: usize,
    standardize: bool,
    pca: Option<usize>,
    tune: bool,
    folds: usize,
    repeats: usize,
    seed: u64,
    stratified: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let x = mat_in(x, "x")?;
    let y = labels(y)?;
    let recipe = Recipe {
        standardize,
        pca,
        tune: tune.then(Tune::default),
        ..Recipe::new(self::classifier(classifier, c, gamma, rounds)?)
    };
    let params = CvParams {
        folds,
        repeats,
        seed,
        stratified,
        validation_folds: 0,
    };
    let report = py.detach(|| cv_of(x.as_ref(), &y, &recipe, &params).py())?;
    json(py, &report)
}

/// Fits a classifier on `(x, y)` and returns the scores of `x_test` (positive: the
/// positive class).
#[pyfunction]
#[pyo3(signature = (x, y, x_test, classifier="svm", c=1.0, gamma=None, rounds=100))]
#[allow(clippy::too_many_arguments)]
pub fn fit_scores<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    x_test: &Bound<'py, PyAny>,
    classifier: &str,
    c: f64,
    gamma: Option<f64>,
    rounds: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let x = mat_in(x, "x")?;
    let t = mat_in(x_test, "x_test")?;
    if t.ncols() != x.ncols() {
        return Err(parameter(format!(
            "x_test has {} columns, x has {}",
            t.ncols(),
            x.ncols()
        )));
    }
    let y = labels(y)?;
    let cl = self::classifier(classifier, c, gamma, rounds)?;
    let s = py.detach(|| cl.fit(x.as_ref(), &y).py().map(|m| m.scores(t.as_ref())))?;
    Ok(PyArray1::from_vec(py, s).into_any())
}
