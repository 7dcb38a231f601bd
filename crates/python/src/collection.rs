//! Shape collections: run every shape of a collection manifest in this process, and classify
//! every pair of labels (docs/shapes.md).
use std::path::PathBuf;

use pyo3::prelude::*;

use spdeshape_cohort::{
    classify_shapes, run_shapes, summarize_shapes, ClassifierName, Pairs, ShapeFeature,
    ShapeManifest, ShapesClassifySettings,
};
use spdeshape_learn::CvParams;
use spdeshape_pipeline::ShapeSettings;

use crate::convert::json;
use crate::error::{parameter, IntoPy};
use crate::progress;
use crate::shape::mode_of;

/// Runs every shape of the manifest into `outdir/shapes/ID` (`jobs` at a time, done
/// shapes skipped, failures recorded), then the collection summary as a dict. `None`
/// settings are the library's defaults.
#[pyfunction]
#[pyo3(signature = (manifest, outdir, jobs=1, eigenpairs=None, energies=None, landmarks=None, method=None, neighbours=None, points=None, seed=None, progress=false))]
#[allow(clippy::too_many_arguments)]
pub fn shapes_run<'py>(
    py: Python<'py>,
    manifest: PathBuf,
    outdir: PathBuf,
    jobs: usize,
    eigenpairs: Option<usize>,
    energies: Option<usize>,
    landmarks: Option<usize>,
    method: Option<String>,
    neighbours: Option<usize>,
    points: Option<usize>,
    seed: Option<u64>,
    progress: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let mut t = ShapeSettings::new(PathBuf::new(), PathBuf::new());
    t.eigenpairs = eigenpairs.unwrap_or(t.eigenpairs);
    t.energies = energies.unwrap_or(t.energies);
    t.landmarks = landmarks.unwrap_or(t.landmarks);
    if let Some(m) = method {
        t.kernel = spdeshape_landmarks::KernelSpec::new(m.parse().py()?);
    }
    t.kernel = t.kernel.with_neighbours(neighbours);
    t.points = points.unwrap_or(t.points);
    t.seed = seed.unwrap_or(t.seed);
    let mf = ShapeManifest::read(&manifest).py()?;
    let n = mf.shapes.len() as u64;
    let summary = py.detach(|| {
        let pb = progress::bar(progress, n, "shapes");
        let r = run_shapes(&mf, &outdir, &t, jobs, &[], &|e| {
            if let spdeshape_cohort::Event::Done { .. } = e {
                pb.inc(1)
            }
        })
        .py();
        pb.finish_and_clear();
        r?;
        summarize_shapes(&mf, &outdir).py()
    })?;
    json(py, &summary)
}

/// Classifies a collection folder: every pair of labels per feature, landmark count and
/// classifier (the rows of `spdeshape shapes classify`), as a dict. `split` is
/// `"TRAIN/VAL/TEST"` (e.g. `"90/5/5"`) or `None` for k-fold CV; `layers` a list of GP
/// architectures for the `dgp` classifier.
#[pyfunction]
#[pyo3(signature = (dir, features=vec!["siwks".to_string()], landmarks=None, classifiers=vec!["svm".to_string()], mode="pca_axes", pairs="all", split=None, folds=10, repeats=10, seed=0, standardize=true, pca=None, tune=false, layers=None, inducing=None, epochs=None, batch_size=None, lr=None, patience=None, predict_samples=None))]
#[allow(clippy::too_many_arguments)]
pub fn shapes_classify<'py>(
    py: Python<'py>,
    dir: PathBuf,
    features: Vec<String>,
    landmarks: Option<Vec<usize>>,
    classifiers: Vec<String>,
    mode: &str,
    pairs: &str,
    split: Option<String>,
    folds: usize,
    repeats: usize,
    seed: u64,
    standardize: bool,
    pca: Option<usize>,
    tune: bool,
    layers: Option<Vec<String>>,
    inducing: Option<usize>,
    epochs: Option<usize>,
    batch_size: Option<usize>,
    lr: Option<f64>,
    patience: Option<usize>,
    predict_samples: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut s = ShapesClassifySettings::default();
    s.features = features
        .iter()
        .map(|f| f.parse::<ShapeFeature>().py())
        .collect::<PyResult<_>>()?;
    s.landmarks = landmarks.unwrap_or(s.landmarks);
    s.classifiers = classifiers
        .iter()
        .map(|c| c.parse::<ClassifierName>().py())
        .collect::<PyResult<_>>()?;
    s.mode = mode_of(mode)?;
    s.pairs = if pairs == "all" {
        Pairs::All
    } else {
        Pairs::These(
            pairs
                .split(',')
                .map(|p| match p.split_once(':') {
                    Some((a, b)) if !a.is_empty() && !b.is_empty() && a != b => {
                        Ok((a.to_string(), b.to_string()))
                    }
                    _ => Err(parameter(format!(
                        "pairs {p:?}: write \"all\", or pairs of two labels as \"A:B,C:D\""
                    ))),
                })
                .collect::<PyResult<_>>()?,
        )
    };
    s.cv = match split {
        Some(t) => CvParams::parse_split(&t, repeats, seed).py()?,
        None => CvParams {
            folds,
            repeats,
            seed,
            ..CvParams::default()
        },
    };
    s.standardize = standardize;
    s.pca = pca;
    s.tune = tune;
    // The deep GPs of `dgp`: the library's defaults where an argument is None.
    let base = s.gp[0].clone();
    let archs = layers.unwrap_or_else(|| vec![spdeshape_gp::format_layers(&base.spec.layers)]);
    s.gp = archs
        .iter()
        .map(|l| {
            let mut g = base.clone();
            g.spec.layers = spdeshape_gp::parse_layers(l).py()?;
            g.spec.inducing = inducing.unwrap_or(g.spec.inducing);
            g.training.epochs = epochs.unwrap_or(g.training.epochs);
            g.training.batch_size = batch_size.unwrap_or(g.training.batch_size);
            g.training.lr = lr.unwrap_or(g.training.lr);
            g.training.patience = patience.unwrap_or(g.training.patience);
            g.predict_samples = predict_samples.unwrap_or(g.predict_samples);
            Ok(g)
        })
        .collect::<PyResult<_>>()?;
    let r = py.detach(|| classify_shapes(&dir, &s).py())?;
    json(py, &r)
}
