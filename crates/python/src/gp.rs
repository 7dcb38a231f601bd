//! Deep GPs on feature tables (docs/math.md §14): cross-validation, training and prediction,
//! the functions of `spdeshape gp cv|train|predict` on numpy arrays. `None` takes the
//! library's default (`GpClassifier::default()`, `TrainOptions::default()`), which the
//! command line shows.

use pyo3::prelude::*;
use spdeshape_gp::{
    class_indices, parse_layers, GpClassifier, ModelSpec, Prediction, Targets, Task, Trained,
    TrainedFile,
};
use spdeshape_learn::{cross_validate_classes, CvParams};

use crate::convert::{json, mat, mat_in};
use crate::error::{parameter, IntoPy};

/// Text labels of a sequence (numbers and strings alike become their text).
fn label_texts(y: &Bound<'_, PyAny>) -> PyResult<Vec<String>> {
    let items: Vec<Bound<'_, PyAny>> = y
        .try_iter()
        .map_err(|_| parameter("labels must be a sequence, one label per row"))?
        .collect::<PyResult<_>>()?;
    items.iter().map(|v| Ok(v.str()?.to_string())).collect()
}

/// The rows, the class names and each row's class, checked: one label per row, two classes
/// at least.
fn problem(
    x: &Bound<'_, PyAny>,
    labels: &Bound<'_, PyAny>,
) -> PyResult<(faer::Mat<f64>, Vec<String>, Vec<usize>)> {
    let x = mat_in(x, "x")?;
    let texts = label_texts(labels)?;
    if texts.len() != x.nrows() {
        return Err(parameter(format!(
            "{} labels for {} rows of x",
            texts.len(),
            x.nrows()
        )));
    }
    let (names, y) = class_indices(&texts);
    if names.len() < 2 {
        return Err(parameter("classification needs at least two classes"));
    }
    Ok((x, names, y))
}

/// The GP classifier of the Python arguments, on the library's defaults.
#[allow(clippy::too_many_arguments)]
fn classifier(
    classes: usize,
    layers: Option<&str>,
    inducing: Option<usize>,
    epochs: Option<usize>,
    batch_size: Option<usize>,
    lr: Option<f64>,
    standardize: bool,
    predict_samples: Option<usize>,
    seed: u64,
) -> PyResult<GpClassifier> {
    let mut g = GpClassifier::default();
    if let Some(l) = layers {
        g.spec.layers = parse_layers(l).py()?;
    }
    if let Task::Classification {
        likelihood_samples, ..
    } = g.spec.task
    {
        g.spec.task = Task::Classification {
            classes,
            likelihood_samples,
        };
    }
    g.spec.inducing = inducing.unwrap_or(g.spec.inducing);
    g.spec.seed = seed;
    g.training.epochs = epochs.unwrap_or(g.training.epochs);
    g.training.batch_size = batch_size.unwrap_or(g.training.batch_size);
    g.training.lr = lr.unwrap_or(g.training.lr);
    g.training.seed = seed;
    g.standardize = standardize;
    g.predict_samples = predict_samples.unwrap_or(g.predict_samples);
    Ok(g)
}

fn rows(x: &faer::Mat<f64>) -> Vec<f64> {
    (0..x.nrows())
        .flat_map(|i| (0..x.ncols()).map(move |j| x[(i, j)]))
        .collect()
}

/// k-fold cross-validation of a deep-GP classifier (or, with `split` as `"90/5/5"`, the
/// thesis's split protocol with early stopping after `patience` epochs), the common
/// cross-validation of `gp cv` and `cohort classify`: the report as a dict (`mean`, `std` of ACC, the recalls,
/// AUC; `pooled_matrix`; per repetition the out-of-fold scores) with the class `labels`.
#[pyfunction]
#[pyo3(signature = (x, labels, layers=None, inducing=None, epochs=None, batch_size=None, lr=None, standardize=true, predict_samples=None, seed=0, folds=10, repeats=1, cv_seed=0, stratified=true, split=None, patience=None))]
#[allow(clippy::too_many_arguments)]
pub fn gp_cross_validate<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    labels: &Bound<'py, PyAny>,
    layers: Option<&str>,
    inducing: Option<usize>,
    epochs: Option<usize>,
    batch_size: Option<usize>,
    lr: Option<f64>,
    standardize: bool,
    predict_samples: Option<usize>,
    seed: u64,
    folds: usize,
    repeats: usize,
    cv_seed: u64,
    stratified: bool,
    split: Option<&str>,
    patience: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let (x, names, y) = problem(x, labels)?;
    let mut gp = classifier(
        names.len(),
        layers,
        inducing,
        epochs,
        batch_size,
        lr,
        standardize,
        predict_samples,
        seed,
    )?;
    gp.training.patience = patience.unwrap_or(gp.training.patience);
    let cv = match split {
        Some(t) => CvParams {
            stratified,
            ..CvParams::parse_split(t, repeats, cv_seed).py()?
        },
        None => CvParams {
            folds,
            repeats,
            seed: cv_seed,
            stratified,
            validation_folds: 0,
        },
    };
    let report = py.detach(|| {
        cross_validate_classes(x.as_ref(), &y, names.len(), &gp, &cv, &|_, _| {}).py()
    })?;
    let mut v = serde_json::to_value(&report).map_err(|e| parameter(e.to_string()))?;
    v["labels"] = serde_json::Value::from(names);
    v["estimator"] = serde_json::to_value(&gp).map_err(|e| parameter(e.to_string()))?;
    json(py, &v)
}

/// Trains a deep-GP classifier on `x` (`n × d`) and `labels`: the model file's text (JSON,
/// as `spdeshape gp train` writes it; `gp_predict` and `spdeshape gp predict` read it).
#[pyfunction]
#[pyo3(signature = (x, labels, layers=None, inducing=None, epochs=None, batch_size=None, lr=None, standardize=true, seed=0))]
#[allow(clippy::too_many_arguments)]
pub fn gp_train(
    py: Python<'_>,
    x: &Bound<'_, PyAny>,
    labels: &Bound<'_, PyAny>,
    layers: Option<&str>,
    inducing: Option<usize>,
    epochs: Option<usize>,
    batch_size: Option<usize>,
    lr: Option<f64>,
    standardize: bool,
    seed: u64,
) -> PyResult<String> {
    let (x, names, y) = problem(x, labels)?;
    let g = classifier(
        names.len(),
        layers,
        inducing,
        epochs,
        batch_size,
        lr,
        standardize,
        None,
        seed,
    )?;
    let d = x.ncols();
    let data = rows(&x);
    let file = py.detach(|| {
        let spec: ModelSpec = g.spec.clone();
        let t = Trained::fit(
            spec,
            &data,
            d,
            &Targets::Classes(&y),
            names,
            g.standardize,
            &g.training,
            &mut |_, _| {},
        )
        .py()?;
        t.to_file().py()
    })?;
    serde_json::to_string_pretty(&file).map_err(|e| parameter(e.to_string()))
}

/// Predictions of a model from `gp_train` (its JSON text) at the rows of `x`: each row's
/// label and the `n × classes` class probabilities (`samples` draws through the layers).
#[pyfunction]
#[pyo3(signature = (model, x, samples=100, likelihood_samples=16, seed=0))]
pub fn gp_predict<'py>(
    py: Python<'py>,
    model: &str,
    x: &Bound<'py, PyAny>,
    samples: usize,
    likelihood_samples: usize,
    seed: u64,
) -> PyResult<(Vec<String>, Bound<'py, PyAny>)> {
    let file: TrainedFile = serde_json::from_str(model)
        .map_err(|e| parameter(format!("not a model from gp_train: {e}")))?;
    let trained = Trained::from_file(&file).py()?;
    let x = mat_in(x, "x")?;
    let data = rows(&x);
    let pred = py.detach(|| {
        trained
            .predict(&data, samples, likelihood_samples, seed)
            .py()
    })?;
    let Prediction::Classes { probs, labels } = pred else {
        return Err(parameter("the model is a regression, not a classifier"));
    };
    let names = labels.iter().map(|&k| trained.labels[k].clone()).collect();
    let c = trained.labels.len();
    let p = faer::Mat::from_fn(x.nrows(), c, |i, j| probs[i * c + j]);
    Ok((names, mat(py, p.as_ref())?))
}
