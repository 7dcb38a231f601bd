//! Whole cohorts: run every subject of a manifest in this process, summarize, classify
//! (docs/cohorts.md).
use spdeshape_names::Named;
use std::path::PathBuf;

use pyo3::prelude::*;

use spdeshape_cohort::{
    classify, run_cohort, summarize, ClassifierName, ClassifySettings, FeatureKind, InProcess,
    Manifest,
};
use spdeshape_learn::{CvParams, Pooling};
use spdeshape_pipeline::SubjectSettings;

use crate::convert::json;
use crate::error::{parameter, IntoPy};
use crate::progress;
use crate::shape::mode_of;

/// Runs every subject of the manifest into `outdir` (`jobs` at a time, finished subjects
/// skipped) with the subject pipeline's settings; the cohort summary as a dict.
#[pyfunction]
#[pyo3(signature = (manifest, outdir, jobs=1, eigenpairs=50, thfs_steps=25, siwks_energies=100, landmarks=200, method="ppd", faces=None, max_volume=Some(0.8), tetgen=None, progress=false))]
#[allow(clippy::too_many_arguments)]
pub fn cohort_run<'py>(
    py: Python<'py>,
    manifest: PathBuf,
    outdir: PathBuf,
    jobs: usize,
    eigenpairs: usize,
    thfs_steps: usize,
    siwks_energies: usize,
    landmarks: usize,
    method: &str,
    faces: Option<usize>,
    max_volume: Option<f64>,
    tetgen: Option<PathBuf>,
    progress: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let t = crate::cortex::subject_settings(
        SubjectSettings::new(PathBuf::new(), PathBuf::new(), PathBuf::new()),
        (eigenpairs, thfs_steps, siwks_energies, landmarks),
        method,
        (faces, max_volume, tetgen),
    )?;
    let mf = Manifest::read(&manifest).py()?;
    let runner = InProcess { template: t };
    let n = mf.subjects.len() as u64;
    let summary = py.detach(|| {
        let pb = progress::bar(progress, n, "subjects");
        let r = run_cohort(&mf, &outdir, &runner, jobs, &|e| {
            if let spdeshape_cohort::Event::Done { .. } = e {
                pb.inc(1)
            }
        })
        .py();
        pb.finish_and_clear();
        r
    })?;
    json(py, &summary)
}

/// The cohort summary of a cohort folder (status, times, errors and QC of every subject).
#[pyfunction]
pub fn cohort_summary<'py>(
    py: Python<'py>,
    manifest: PathBuf,
    outdir: PathBuf,
) -> PyResult<Bound<'py, PyAny>> {
    let mf = Manifest::read(&manifest).py()?;
    let s = py.detach(|| summarize(&mf, &outdir).py())?;
    json(py, &s)
}

/// A Python `UserWarning` with `message`.
fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    let cat = py.get_type::<pyo3::exceptions::PyUserWarning>();
    let msg = std::ffi::CString::new(message.replace('\0', " ")).unwrap_or_default();
    PyErr::warn(py, &cat, &msg, 1)
}

fn feature(name: &str) -> PyResult<FeatureKind> {
    name.parse::<FeatureKind>().py()
}

/// How per-vertex features are compared: the template (a sphere file or a FreeSurfer subject
/// folder), its cortex mask, the resampling (`"barycentric"` or `"nearest"`) and the FWHM.
type Correspondence = (
    Option<PathBuf>,
    Option<PathBuf>,
    String,
    f64,
    String,
    Option<PathBuf>,
);

/// The settings that choose a cohort's feature tables (features, landmarks, mode, field,
/// correspondence).
fn table_settings(
    groups: Vec<String>,
    features: &[String],
    landmarks: Vec<usize>,
    mode: &str,
    field: Option<String>,
    (template, template_mask, resample, fwhm, descriptors_at, annot): Correspondence,
) -> PyResult<ClassifySettings> {
    let mut s = ClassifySettings::new(
        features
            .iter()
            .map(|f| feature(f))
            .collect::<PyResult<_>>()?,
        groups,
    );
    s.landmarks = landmarks;
    s.mode = mode_of(mode)?;
    s.field = field;
    if template_mask.is_some() && template.is_none() {
        return Err(parameter("template_mask needs template"));
    }
    s.template = template.map(|path| spdeshape_cohort::TemplateSource {
        path,
        mask: template_mask,
    });
    s.resample = resample
        .as_str()
        .parse::<spdeshape_cohort::Resample>()
        .py()?;
    s.fwhm = fwhm;
    s.annot = annot;
    s.descriptors_at = descriptors_at
        .as_str()
        .parse::<spdeshape_cohort::Sites>()
        .py()?;
    Ok(s)
}

/// Writes a cohort manifest from a FreeSurfer SUBJECTS_DIR (`hemi` `"lh"`, `"rh"` or
/// `"both"`; `labels` a TSV with `id`, `label` and covariate columns) to `output`; returns
/// the subject folders left out with the reason, as `(id, reason)` pairs.
#[pyfunction]
#[pyo3(signature = (subjects_dir, output, subjects=None, hemi="lh", labels=None))]
pub fn cohort_manifest(
    subjects_dir: PathBuf,
    output: PathBuf,
    subjects: Option<Vec<String>>,
    hemi: &str,
    labels: Option<PathBuf>,
) -> PyResult<Vec<(String, String)>> {
    let hemis = hemi
        .parse::<spdeshape_cohort::freesurfer::Hemis>()
        .py()?
        .prefixes();
    let m = spdeshape_cohort::freesurfer::manifest_from_subjects_dir(
        &subjects_dir,
        subjects.as_deref(),
        hemis,
        labels.as_deref(),
    )
    .py()?;
    spdeshape_io::write_bytes(&output, m.text.as_bytes()).py()?;
    Ok(m.left_out)
}

/// Classifies the subjects of a cohort folder by group: the report (every feature, landmark
/// count and classifier; mean ± std of ACC, SEN, SPE, AUC) as a dict.
#[pyfunction]
#[pyo3(signature = (outdir, groups, features=vec!["siwks".to_string()], landmarks=vec![200], classifiers=Vec::new(), mode="pca_axes", folds=10, repeats=10, seed=0, standardize=false, pca=None, tune=false, pooling="concat", field=None, template=None, template_mask=None, resample="barycentric".to_string(), fwhm=0.0, covariates=Vec::new(), descriptors_at="landmarks".to_string(), annot=None, layers=None, inducing=None, epochs=None, batch_size=None, lr=None, predict_samples=None))]
#[allow(clippy::too_many_arguments)]
pub fn cohort_classify<'py>(
    py: Python<'py>,
    outdir: PathBuf,
    groups: Vec<String>,
    features: Vec<String>,
    landmarks: Vec<usize>,
    classifiers: Vec<String>,
    mode: &str,
    folds: usize,
    repeats: usize,
    seed: u64,
    standardize: bool,
    pca: Option<usize>,
    tune: bool,
    pooling: &str,
    field: Option<String>,
    template: Option<PathBuf>,
    template_mask: Option<PathBuf>,
    resample: String,
    fwhm: f64,
    covariates: Vec<String>,
    descriptors_at: String,
    annot: Option<PathBuf>,
    layers: Option<String>,
    inducing: Option<usize>,
    epochs: Option<usize>,
    batch_size: Option<usize>,
    lr: Option<f64>,
    predict_samples: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let mut s = table_settings(
        groups,
        &features,
        landmarks,
        mode,
        field,
        (
            template,
            template_mask,
            resample,
            fwhm,
            descriptors_at,
            annot,
        ),
    )?;
    s.covariates = covariates;
    s.classifiers = classifiers
        .iter()
        .map(|c| c.parse::<ClassifierName>().py())
        .collect::<PyResult<_>>()?;
    // The deep GP of `dgp`: the library's defaults where an argument is None.
    if let Some(l) = layers {
        s.gp.spec.layers = spdeshape_gp::parse_layers(&l).py()?;
    }
    let g = &mut s.gp;
    g.spec.inducing = inducing.unwrap_or(g.spec.inducing);
    g.training.epochs = epochs.unwrap_or(g.training.epochs);
    g.training.batch_size = batch_size.unwrap_or(g.training.batch_size);
    g.training.lr = lr.unwrap_or(g.training.lr);
    g.predict_samples = predict_samples.unwrap_or(g.predict_samples);
    s.cv = CvParams {
        folds,
        repeats,
        seed,
        ..CvParams::default()
    };
    s.standardize = standardize;
    s.pca = pca;
    s.tune = tune;
    s.pooling = pooling.parse::<Pooling>().py()?;
    let r = py.detach(|| {
        let r = classify(&outdir, &s).py()?;
        // The page is a view of the report: a failure to redraw it is a warning.
        let page = spdeshape_cohort::report::refresh(&outdir, Some(&r)).err();
        PyResult::Ok((r, page))
    })?;
    let (r, page) = r;
    if let Some(e) = page {
        warn(py, &format!("report.html was not updated: {e}"))?;
    }
    json(py, &r)
}

/// The feature tables `cohort_classify` evaluates: a dict with `ids` and `labels` (each
/// row's subject and group), `tables`, one `subjects × features` array per `KIND_L{N}` (as
/// `spdeshape cohort features` names its files), `vertices` (per per-vertex table, the
/// template vertex of each column) and `pairing` (how vertices were put in correspondence).
#[pyfunction]
#[pyo3(signature = (outdir, groups, features=vec!["siwks".to_string()], landmarks=vec![200], mode="pca_axes", field=None, template=None, template_mask=None, resample="barycentric".to_string(), fwhm=0.0, descriptors_at="landmarks".to_string(), annot=None))]
#[allow(clippy::too_many_arguments)]
pub fn cohort_features<'py>(
    py: Python<'py>,
    outdir: PathBuf,
    groups: Vec<String>,
    features: Vec<String>,
    landmarks: Vec<usize>,
    mode: &str,
    field: Option<String>,
    template: Option<PathBuf>,
    template_mask: Option<PathBuf>,
    resample: String,
    fwhm: f64,
    descriptors_at: String,
    annot: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let s = table_settings(
        groups,
        &features,
        landmarks,
        mode,
        field,
        (
            template,
            template_mask,
            resample,
            fwhm,
            descriptors_at,
            annot,
        ),
    )?;
    let t = py.detach(|| spdeshape_cohort::feature_tables(&outdir, &s).py())?;
    let out = pyo3::types::PyDict::new(py);
    out.set_item("ids", &t.ids)?;
    let labels: Vec<&str> = t.labels.iter().map(|&g| t.groups[g].as_str()).collect();
    out.set_item("labels", labels)?;
    let tables = pyo3::types::PyDict::new(py);
    let vertices = pyo3::types::PyDict::new(py);
    for table in &t.tables {
        let key = format!("{}_L{}", table.kind.name(), table.landmarks);
        tables.set_item(&key, crate::convert::mat(py, table.x.as_ref())?)?;
        if !table.vertices.is_empty() {
            vertices.set_item(&key, &table.vertices)?;
        }
    }
    out.set_item("tables", tables)?;
    out.set_item("vertices", vertices)?;
    out.set_item("pairing", &t.pairing)?;
    Ok(out.into_any())
}

/// Writes a simulated cohort (deformed copies of a template pair, the positive group thinned
/// by `effect` in a region); returns the manifest's path. With `sphere` (the template's
/// registered sphere) every subject gets a triangulation of its own in a FreeSurfer
/// SUBJECTS_DIR (`outdir/subjects`), the template folder is `outdir/template`, and the
/// labels table's path is returned.
#[pyfunction]
#[pyo3(signature = (pial, white, outdir, groups=vec!["AD".to_string(), "CU".to_string()], per_group=20, effect=0.3, seed=0, sphere=None, hemi="lh".to_string(), keep=(0.6, 0.9)))]
#[allow(clippy::too_many_arguments)]
pub fn simulate_cohort(
    py: Python<'_>,
    pial: PathBuf,
    white: PathBuf,
    outdir: PathBuf,
    groups: Vec<String>,
    per_group: usize,
    effect: f64,
    seed: u64,
    sphere: Option<PathBuf>,
    hemi: String,
    keep: (f64, f64),
) -> PyResult<PathBuf> {
    let mut s = spdeshape_cohort::SimulateSettings::new(pial, white, outdir);
    s.groups = groups;
    s.per_group = per_group;
    s.effect = effect;
    s.seed = seed;
    s.native = sphere.map(|sphere| spdeshape_cohort::simulate::Native { sphere, hemi, keep });
    py.detach(|| spdeshape_cohort::simulate_cohort(&s).py())
}

/// Where the groups differ (`spdeshape cohort stats`): a dict with the maps `t`, `p`,
/// `p_fwe`, `tfce`, `tfce_p_fwe`, `d` (arrays over the template's vertices, lh then rh, NaN
/// off the analysis), `clusters` (peak, peak t, size, area, mass, FWE p), `df`,
/// `permutations`, `exhaustive`, `cluster_t`, `tfce_dh`, `maxima` (per permutation: max |t|,
/// max |TFCE|, max cluster mass); with `output`, the files of the command as well.
#[pyfunction]
#[pyo3(signature = (outdir, groups, feature="thickness", field=None, covariates=Vec::new(), template=None, template_mask=None, resample="barycentric".to_string(), fwhm=0.0, permutations=5000, seed=0, cluster_threshold=0.001, tfce_extent="area", tfce_h=2.0, tfce_e=1.0, tfce_steps=100, blocks=None, output=None, annot=None, column=0))]
#[allow(clippy::too_many_arguments)]
pub fn cohort_stats<'py>(
    py: Python<'py>,
    outdir: PathBuf,
    groups: Vec<String>,
    feature: &str,
    field: Option<String>,
    covariates: Vec<String>,
    template: Option<PathBuf>,
    template_mask: Option<PathBuf>,
    resample: String,
    fwhm: f64,
    permutations: usize,
    seed: u64,
    cluster_threshold: f64,
    tfce_extent: &str,
    tfce_h: f64,
    tfce_e: f64,
    tfce_steps: usize,
    blocks: Option<String>,
    output: Option<PathBuf>,
    annot: Option<PathBuf>,
    column: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let c = table_settings(
        groups.clone(),
        &[feature.to_string()],
        vec![0],
        "pca_axes",
        field.clone(),
        (
            template,
            template_mask,
            resample,
            fwhm,
            "landmarks".into(),
            annot.clone(),
        ),
    )?;
    let mut s = spdeshape_cohort::StatsSettings::new(c.features[0], groups);
    s.field = field;
    s.covariates = covariates;
    (s.template, s.resample, s.fwhm) = (c.template, c.resample, c.fwhm);
    s.blocks = blocks;
    s.annot = annot;
    s.column = column;
    s.inference = spdeshape_stats::InferenceSettings {
        permutations,
        seed,
        cluster_p: cluster_threshold,
        tfce_h,
        tfce_e,
        tfce_steps,
        tfce_extent: tfce_extent.parse::<spdeshape_stats::Extent>().py()?,
    };
    let r = py.detach(|| {
        let r = spdeshape_cohort::group_stats(&outdir, &s, &|_| {}).py()?;
        let warnings = match &output {
            Some(base) => {
                spdeshape_cohort::write_stats(base, &s, &r, Some(&outdir))
                    .py()?
                    .warnings
            }
            None => Vec::new(),
        };
        PyResult::Ok((r, warnings))
    })?;
    let (r, warnings) = r;
    for w in &warnings {
        warn(py, w)?;
    }
    let inf = &r.inference;
    let d = pyo3::types::PyDict::new(py);
    for (k, v) in [
        ("t", &inf.maps.t),
        ("p", &inf.maps.p),
        ("p_fwe", &inf.p_fwe),
        ("tfce", &inf.tfce),
        ("tfce_p_fwe", &inf.tfce_p_fwe),
        ("d", &inf.maps.d),
    ] {
        d.set_item(k, numpy::PyArray1::from_vec(py, v.clone()))?;
    }
    d.set_item("clusters", json(py, &inf.clusters)?)?;
    d.set_item("df", inf.maps.df)?;
    d.set_item("permutations", inf.permutations)?;
    d.set_item("exhaustive", inf.exhaustive)?;
    d.set_item("cluster_t", inf.cluster_t)?;
    d.set_item("tfce_dh", inf.tfce_dh)?;
    d.set_item("maxima", inf.maxima.clone())?;
    d.set_item("columns", r.columns.clone())?;
    d.set_item("pairing", r.pairing.clone())?;
    Ok(d.into_any())
}
