//! The cohort classification report (docs/cohorts.md): for each feature kind, landmark
//! count and classifier, repeated stratified k-fold CV of the finished subjects of the chosen
//! groups (docs/math.md §11 conventions), one row of ACC/SEN/SPE/AUC (mean ± std), both class
//! recalls, the MATLAB-default swapped figures, the pooled confusion matrix and the ROC curve.
use spdeshape_names::Named;
use spdeshape_pipeline::SubjectOutputs;
use std::path::Path;

use std::sync::Arc;

use faer::Mat;
use spdeshape_gp::GpClassifier;
use spdeshape_learn::{
    one_vs_one, Classifier, CvParams, GroupedParams, Learner, Metrics, Mode, PairReport, Pooling,
    Recipe, Split, SvmKernel, Tune,
};

use spdeshape_spectrum::store::path_with;

use crate::features::{read_field, subject_features, template_vertices, FeatureKind};
use crate::summary::CohortSummary;
use crate::template::{subject_sphere, Resample, Resampler, Template};
use crate::CohortError;

/// Settings of [`classify`].
#[derive(Clone, Debug)]
pub struct ClassifySettings {
    /// Feature kinds to evaluate.
    pub features: Vec<FeatureKind>,
    /// Landmark counts (for `thickness`, template vertices; 0 means all vertices). Ignored by
    /// `thfs`.
    pub landmarks: Vec<usize>,
    /// Classifiers; empty means the thesis's per feature: AdaBoost for `thfs` (Tables 2-3),
    /// the linear SVM otherwise (Tables 4-6).
    pub classifiers: Vec<ClassifierName>,
    /// The deep GP of [`ClassifierName::Dgp`] (its layers, inducing points and training;
    /// the thesis's GP rows of Tables 7-8 are the layers `gac` and `gac:10,rbf`).
    pub gp: GpClassifier,
    /// How a landmark matrix becomes a vector (`pca_axes`).
    pub mode: Mode,
    /// The groups, by label: with two, the first is the positive class (name the more
    /// impaired group first: `AD,CU`); with more, every pair one-vs-one.
    pub groups: Vec<String>,
    /// Cross-validation.
    pub cv: CvParams,
    /// z-score features inside the folds.
    pub standardize: bool,
    /// Keep this many principal components, fitted inside the folds.
    pub pca: Option<usize>,
    /// Hyperparameters by inner CV.
    pub tune: bool,
    /// Pooling of the grouped-tHFS codes (`thfs`).
    pub pooling: Pooling,
    /// The per-vertex file of [`FeatureKind::Field`] in each subject folder.
    pub field: Option<String>,
    /// The template that per-vertex features are compared on (docs/cohorts.md): each
    /// subject's values are resampled from its `sphere` onto the template's vertices.
    /// `None`: subjects must share one triangulation (the same vertex count), and vertices
    /// are paired by index.
    pub template: Option<TemplateSource>,
    /// How values move onto the template (barycentric).
    pub resample: Resample,
    /// Smoothing on the template surface before classification or statistics, as a FWHM in
    /// the template's millimetres (0: none; needs `template`).
    pub fwhm: f64,
    /// Implicit Euler steps of the smoothing (50: the kernel's FWHM within 2 % of the
    /// Gaussian's, docs/math.md §11.3).
    pub smoothing_steps: usize,
    /// Manifest columns regressed out of every feature inside each training fold (numeric
    /// columns as they are, other columns one-hot encoded).
    pub covariates: Vec<String>,
    /// The annotation of [`FeatureKind::Regions`] on the template's vertices (a FreeSurfer
    /// `.annot` or a GIFTI label file; with two hemispheres, a name holding `lh.` is read
    /// with `rh.` for the right one).
    pub annot: Option<std::path::PathBuf>,
    /// Where the descriptor features (`siwks`, `wks`, `sihks`) are sampled: at each
    /// subject's own landmarks (the default, the thesis's), or at common template vertices
    /// (through each subject's sphere, docs/cohorts.md).
    pub descriptors_at: Sites,
}

/// A classifier by name: one spelling for the command line, Python and reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum ClassifierName {
    /// Linear SVM, `C = 1` (the thesis's, MATLAB `fitcsvm`'s defaults).
    Svm,
    /// RBF SVM, `C = 1`, `γ = 1 / (p Var X)`.
    SvmRbf,
    /// AdaBoost, 100 decision stumps split by Gini impurity (MATLAB's and scikit-learn's
    /// default), learning rate 1.
    Adaboost,
    /// AdaBoost with stumps of least weighted error (the textbook weak learner).
    AdaboostError,
    /// The deep GP of [`ClassifySettings::gp`] (docs/math.md §9), standardized features.
    Dgp,
}

spdeshape_names::named!(ClassifierName, "classifier" {
    ClassifierName::Svm => "svm": "Linear SVM, C = 1 (the thesis's, MATLAB fitcsvm's defaults)",
    ClassifierName::SvmRbf => "svm-rbf": "RBF SVM, C = 1, gamma = 1 / (p Var X)",
    ClassifierName::Adaboost => "adaboost": "AdaBoost, 100 decision stumps split by Gini impurity (MATLAB's and scikit-learn's default), learning rate 1",
    ClassifierName::AdaboostError => "adaboost-error": "AdaBoost with stumps of least weighted error (the textbook weak learner)",
    ClassifierName::Dgp => "dgp": "The deep GP of --layers (DSVI, standardized features; the thesis's GP rows of Tables 7-8)",
});

impl ClassifierName {
    /// The SVM or AdaBoost it names (`None` for the deep GP).
    pub fn classifier(self) -> Option<Classifier> {
        match self {
            ClassifierName::Svm => Some(Classifier::LINEAR_SVM),
            ClassifierName::SvmRbf => Some(Classifier::Svm {
                kernel: SvmKernel::Rbf { gamma: None },
                c: 1.0,
            }),
            ClassifierName::Adaboost => Some(Classifier::ADABOOST),
            ClassifierName::AdaboostError => Some(Classifier::AdaBoost {
                rounds: 100,
                learning_rate: 1.0,
                split: Split::Error,
            }),
            ClassifierName::Dgp => None,
        }
    }

    /// The last step of a recipe: the classifier, or the deep GP `gp`.
    pub fn learner(self, gp: &GpClassifier) -> Learner {
        match self.classifier() {
            Some(c) => Learner::Classifier(c),
            None => Learner::Estimator(Arc::new(gp.clone())),
        }
    }
}

/// Where descriptor features are sampled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum Sites {
    /// Each subject's own first `N` landmarks (no correspondence needed; `--mode` makes
    /// the landmark rows one order-invariant vector).
    #[default]
    Landmarks,
    /// `N` template vertices (farthest-point order on the template surface), each
    /// subject's descriptor resampled there; row `k` of every subject is the same place.
    Template,
}

spdeshape_names::named!(Sites, "descriptor sites" {
    Sites::Landmarks => "landmarks": "Each subject's own landmarks",
    Sites::Template => "template": "Template vertices, through each subject's sphere",
});

impl Sites {}

/// Where the template comes from: a sphere file with an optional cortex `mask`, or a
/// FreeSurfer subject folder such as `$SUBJECTS_DIR/fsaverage` (its `surf/?h.sphere.reg`,
/// `label/?h.cortex.label` and `surf/?h.white` serve each hemisphere).
#[derive(Clone, Debug, PartialEq)]
pub struct TemplateSource {
    /// Sphere file or subject folder.
    pub path: std::path::PathBuf,
    /// Cortex label or per-vertex file of the template (with a sphere file).
    pub mask: Option<std::path::PathBuf>,
}

impl ClassifySettings {
    /// The defaults for `groups`: 10 × 10-fold stratified CV, seed 0, `pca_axes`, thesis
    /// classifiers, 200 landmarks.
    pub fn new(features: Vec<FeatureKind>, groups: Vec<String>) -> Self {
        ClassifySettings {
            features,
            landmarks: vec![200],
            classifiers: Vec::new(),
            gp: GpClassifier::default(),
            mode: Mode::PcaAxes,
            groups,
            cv: CvParams::default(),
            standardize: false,
            pca: None,
            tune: false,
            pooling: Pooling::Concat,
            field: None,
            template: None,
            resample: Resample::Barycentric,
            fwhm: 0.0,
            smoothing_steps: 50,
            covariates: Vec::new(),
            annot: None,
            descriptors_at: Sites::Landmarks,
        }
    }
}

/// One evaluated setting: a pair of groups, or (with three or more groups) the mean over all
/// pairs (`positive = "mean"`, standard deviations NaN, no ROC).
#[derive(Clone, Debug, serde::Serialize)]
pub struct ResultRow {
    /// Feature kind.
    pub features: &'static str,
    /// Landmarks (or template vertices; 0 = all; `thfs`: 0).
    pub landmarks: usize,
    /// The whole recipe.
    pub recipe: String,
    /// Positive group (the pair's first).
    pub positive: String,
    /// Negative group.
    pub negative: String,
    /// Subjects and positives.
    pub n: usize,
    /// Positive subjects.
    pub positives: usize,
    /// Feature length.
    pub feature_len: usize,
    /// Mean and std over repetitions.
    pub acc: (f64, f64),
    /// Positive-class recall (mean, std).
    pub sen: (f64, f64),
    /// Negative-class recall (mean, std).
    pub spe: (f64, f64),
    /// AUC (mean, std).
    pub auc: (f64, f64),
    /// MATLAB `classperf` defaults (first label positive): (sensitivity, specificity) =
    /// (our SPE, our SEN), means.
    pub matlab_sen_spe: (f64, f64),
    /// Confusion matrix summed over repetitions: TP, FN, TN, FP.
    pub pooled: [usize; 4],
    /// ROC curve of the first repetition's out-of-fold scores.
    pub roc: Vec<(f64, f64)>,
}

impl ResultRow {
    /// The row of one pair `p` of a one-vs-one evaluation of `kind` at `landmarks` with
    /// `len` features; `labels` are the classes of all rows, `names` the pair's.
    pub fn of_pair(
        kind: &'static str,
        landmarks: usize,
        len: usize,
        labels: &[usize],
        p: &PairReport,
        names: (&str, &str),
    ) -> Self {
        let r = &p.report;
        let ys: Vec<bool> = labels
            .iter()
            .filter(|&&l| l == p.positive || l == p.negative)
            .map(|&l| l == p.positive)
            .collect();
        ResultRow {
            features: kind,
            landmarks,
            recipe: r.recipe.clone(),
            positive: names.0.to_string(),
            negative: names.1.to_string(),
            n: r.n,
            positives: r.positives,
            feature_len: len,
            acc: (r.mean.acc, r.std.acc),
            sen: (r.mean.sen, r.std.sen),
            spe: (r.mean.spe, r.std.spe),
            auc: (r.mean.auc, r.std.auc),
            matlab_sen_spe: r.mean.other_class_positive(),
            pooled: r.pooled.map_or([0; 4], |p| [p.tp, p.fn_, p.tn, p.fp]),
            roc: spdeshape_learn::roc(&ys, &r.repeats[0].scores),
        }
    }

    /// The mean row over the one-vs-one problems `pairs` (docs/math.md §11, Table 6): the
    /// mean metrics `mean`, the confusion matrices summed, `n` rows in all.
    pub fn mean_of(pairs: &[ResultRow], mean: &Metrics, n: usize, recipe: &str) -> Self {
        let pooled = pairs.iter().fold([0; 4], |a, r| {
            [
                a[0] + r.pooled[0],
                a[1] + r.pooled[1],
                a[2] + r.pooled[2],
                a[3] + r.pooled[3],
            ]
        });
        let first = &pairs[0];
        ResultRow {
            features: first.features,
            landmarks: first.landmarks,
            recipe: recipe.to_string(),
            positive: "mean".into(),
            negative: format!("{} pairs", pairs.len()),
            n,
            positives: 0,
            feature_len: first.feature_len,
            acc: (mean.acc, f64::NAN),
            sen: (mean.sen, f64::NAN),
            spe: (mean.spe, f64::NAN),
            auc: (mean.auc, f64::NAN),
            matlab_sen_spe: mean.other_class_positive(),
            pooled,
            roc: Vec::new(),
        }
    }
}

/// The whole report.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ClassifyReport {
    /// The rows, in order: feature kind, landmark count, classifier, pair.
    pub rows: Vec<ResultRow>,
    /// Subjects left out (not finished, or not in the groups), with the reason.
    pub excluded: Vec<(String, String)>,
    /// The settings, as text: CV, seed, stratification, conventions.
    pub settings: serde_json::Value,
}

impl ClassifyReport {
    /// The rows as a TSV table.
    pub fn tsv(&self) -> String {
        let mut s = String::from("features\tlandmarks\trecipe\tpositive\tnegative\tn\tpositives\tfeature_len\tacc_mean\tacc_std\tsen_mean\tsen_std\tspe_mean\tspe_std\tauc_mean\tauc_std\tmatlab_sen\tmatlab_spe\ttp\tfn\ttn\tfp\n");
        for r in &self.rows {
            s.push_str(&format!(
                "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{:.4}\t{}\t{}\t{}\t{}\n",
                r.features, r.landmarks, r.recipe, r.positive, r.negative, r.n, r.positives, r.feature_len,
                r.acc.0, r.acc.1, r.sen.0, r.sen.1, r.spe.0, r.spe.1, r.auc.0, r.auc.1,
                r.matlab_sen_spe.0, r.matlab_sen_spe.1, r.pooled[0], r.pooled[1], r.pooled[2], r.pooled[3]
            ));
        }
        s
    }

    /// The picture (1400 × 600): the ROC curve of each row (first repetition), and the
    /// accuracy (mean ± std) against the landmark count, one line per feature kind,
    /// classifier and pair.
    ///
    /// # Errors
    /// [`CohortError::Setting`] when the chart cannot be drawn.
    pub fn picture(&self) -> Result<spdeshape_render::Frame, CohortError> {
        let rocs: Vec<(String, Vec<(f64, f64)>)> = self
            .rows
            .iter()
            .map(|row| {
                (
                    format!(
                        "{} {} {}-{} AUC {:.2}",
                        row.features, row.landmarks, row.positive, row.negative, row.auc.0
                    ),
                    row.roc.clone(),
                )
            })
            .collect();
        let key = |row: &ResultRow| {
            (
                row.features.to_string(),
                format!("{} {}-{}", row.recipe, row.positive, row.negative),
            )
        };
        let mut keys: Vec<(String, String)> = Vec::new();
        for row in &self.rows {
            if !keys.contains(&key(row)) {
                keys.push(key(row));
            }
        }
        let accuracy: Vec<spdeshape_render::chart::AccuracyLine> = keys
            .iter()
            .map(|k| {
                (
                    format!("{}: {}", k.0, k.1),
                    self.rows
                        .iter()
                        .filter(|row| key(row) == *k)
                        .map(|row| (row.landmarks as f64, row.acc.0, row.acc.1))
                        .collect(),
                )
            })
            .collect();
        spdeshape_render::chart::classification(&rocs, &accuracy)
            .map_err(|e| CohortError::Setting(format!("the classification picture: {e}")))
    }

    /// Writes `BASE.tsv`, `BASE.json` and the picture `BASE.png`, all or none, and returns
    /// their paths.
    ///
    /// # Errors
    /// Write errors; the picture's.
    pub fn write(&self, base: &Path) -> Result<Vec<std::path::PathBuf>, CohortError> {
        let json = serde_json::to_vec_pretty(self).map_err(|e| {
            crate::file_err(&path_with(base, "json"), format!("cannot encode: {e}"))
        })?;
        let png = spdeshape_render::encode_png(&self.picture()?)
            .map_err(|e| crate::file_err(&path_with(base, "png"), e))?;
        spdeshape_io::write_all(&[
            (path_with(base, "tsv"), self.tsv().into_bytes()),
            (path_with(base, "json"), json),
            (path_with(base, "png"), png),
        ])?;
        Ok(["tsv", "json", "png"]
            .iter()
            .map(|e| path_with(base, e))
            .collect())
    }
}

/// One sample of the classification: a subject, its group and its finished rows (one per
/// hemisphere, in the order lh, rh).
#[derive(Clone, Debug)]
pub(crate) struct Sample {
    pub(crate) subject: String,
    pub(crate) group: usize,
    /// `(hemi, row id)`.
    pub(crate) rows: Vec<(String, String)>,
    /// The manifest's other columns (of its first row).
    pub(crate) extra: Vec<(String, String)>,
}

impl Sample {
    /// The id of its row of hemisphere `hemi` (every sample has every hemisphere).
    fn row(&self, hemi: &str) -> &str {
        self.rows
            .iter()
            .find(|r| r.0 == hemi)
            .map_or("", |r| r.1.as_str())
    }
}

/// The manifest row `id` of the cohort's manifest `m` (read from `path`).
fn manifest_row(m: &crate::Manifest, path: &Path, id: &str) -> Result<crate::Subject, CohortError> {
    m.subjects
        .iter()
        .find(|x| x.id == id)
        .cloned()
        .ok_or_else(|| CohortError::Setting(format!("subject {id} is not in {}", path.display())))
}

/// The sphere locator of manifest row `sub` (its `sphere` column, checked against its pial
/// surface) and its pial surface.
fn sphere_of(
    sub: &crate::Subject,
    manifest: &Path,
    hemi: &str,
) -> Result<(crate::SphereLocator, spdeshape_mesh::TriMesh), CohortError> {
    let sphere = sub.sphere.as_ref().ok_or_else(|| {
        CohortError::Setting(format!(
            "subject {} has no sphere in {} (the column sphere: its surf/{hemi}.sphere.reg); `cohort manifest --subjects-dir` writes it",
            sub.id,
            manifest.display()
        ))
    })?;
    let pial = spdeshape_pipeline::read_surface(&sub.pial)?;
    Ok((subject_sphere(sphere, &sub.pial, pial.n_vertices())?, pial))
}

/// A subject or row left out, with the reason.
type Excluded = (String, String);

/// The samples of `summary` in `groups` (rows joined by subject), and the excluded ones.
pub(crate) fn samples(
    summary: &CohortSummary,
    groups: &[String],
) -> Result<(Vec<Sample>, Vec<Excluded>), CohortError> {
    let mut keep: Vec<Sample> = Vec::new();
    let mut excluded = Vec::new();
    let mut failed: Vec<String> = Vec::new();
    for r in &summary.rows {
        let subject = if r.subject.is_empty() {
            &r.id
        } else {
            &r.subject
        };
        let g = r
            .label
            .as_ref()
            .and_then(|l| groups.iter().position(|g| g == l));
        match (r.status.as_str(), g) {
            ("done", Some(g)) => match keep.iter_mut().find(|s| &s.subject == subject) {
                Some(s) if s.group != g => {
                    return Err(CohortError::Setting(format!(
                        "subject {subject} has rows labelled {} and {}; the rows of one subject must share its label",
                        groups[s.group], groups[g]
                    )))
                }
                Some(s) => {
                    if s.rows.iter().any(|(h, _)| h == &r.hemi) {
                        return Err(CohortError::Setting(format!(
                            "subject {subject} has two {} rows ({} and {}); give each hemisphere one row",
                            r.hemi, s.rows[0].1, r.id
                        )));
                    }
                    s.rows.push((r.hemi.clone(), r.id.clone()));
                    s.rows.sort();
                }
                None => keep.push(Sample {
                    subject: subject.clone(),
                    group: g,
                    rows: vec![(r.hemi.clone(), r.id.clone())],
                    extra: r.extra.clone(),
                }),
            },
            ("done", None) => excluded.push((
                r.id.clone(),
                format!(
                    "label {:?} is not one of the groups",
                    r.label.clone().unwrap_or_default()
                ),
            )),
            (st, _) => {
                excluded.push((r.id.clone(), format!("status {st}")));
                failed.push(subject.clone());
            }
        }
    }
    // A subject with a hemisphere that did not finish is left out whole.
    let hemis: Vec<String> = {
        let mut h: Vec<String> = keep
            .iter()
            .flat_map(|s| s.rows.iter().map(|r| r.0.clone()))
            .collect();
        h.sort();
        h.dedup();
        h
    };
    keep.retain(|s| {
        let whole = s.rows.len() == hemis.len() && !failed.contains(&s.subject);
        if !whole {
            excluded.push((
                s.subject.clone(),
                format!(
                    "has finished rows for {} of the hemispheres {}",
                    s.rows
                        .iter()
                        .map(|r| r.0.as_str())
                        .collect::<Vec<_>>()
                        .join(","),
                    hemis.join(",")
                ),
            ));
        }
        whole
    });
    Ok((keep, excluded))
}

/// The cohort summary of `dir`, its samples in `groups` and the excluded ones; an error
/// naming the step (`what`) when a group has fewer than 2 finished subjects.
pub(crate) fn finished_samples(
    dir: &Path,
    groups: &[String],
    what: &str,
) -> Result<(CohortSummary, Vec<Sample>, Vec<Excluded>), CohortError> {
    let summary = CohortSummary::read(dir)?;
    let (samples, excluded) = samples(&summary, groups)?;
    for (gi, g) in groups.iter().enumerate() {
        let n = samples.iter().filter(|m| m.group == gi).count();
        if n < 2 {
            return Err(CohortError::Setting(format!(
                "group {g} has {n} finished subjects in {}; {what} needs at least 2 per group (check the label column and cohort.tsv)",
                dir.display()
            )));
        }
    }
    Ok((summary, samples, excluded))
}

/// How subjects' vertices were put in correspondence, for reports.
pub(crate) fn pairing_of(s: &ClassifySettings) -> String {
    match &s.template {
        Some(t) => format!(
            "resampled from each subject's sphere onto the template {} ({}){}",
            t.path.display(),
            s.resample.name(),
            if s.fwhm > 0.0 {
                format!(", smoothed at FWHM {} mm", s.fwhm)
            } else {
                String::new()
            }
        ),
        None => {
            "paired by index (every subject has the same vertex count: one shared triangulation)"
                .into()
        }
    }
}

/// Per-vertex values of one hemisphere of every sample on common vertices.
pub(crate) struct VertexTable {
    /// Per sample, one value per common vertex (NaN on the medial wall).
    pub(crate) values: Vec<Vec<f64>>,
    /// Positions of the common vertices for choosing template vertices (the template
    /// surface, or the first subject's pial surface for a shared triangulation).
    pub(crate) points: Vec<spdeshape_mesh::Point>,
    /// The triangles of that surface.
    pub(crate) faces: Vec<[u32; 3]>,
    /// Cortex of the common vertices.
    pub(crate) cortex: Vec<bool>,
}

/// The per-vertex file `name` of hemisphere `hemi` of every sample, on the template of `s`
/// (resampled through each subject's sphere and smoothed) or, without one, paired by index.
pub(crate) fn vertex_table(
    dir: &Path,
    summary: &CohortSummary,
    samples: &[Sample],
    hemi: &str,
    name: &str,
    s: &ClassifySettings,
) -> Result<VertexTable, CohortError> {
    let manifest = || crate::Manifest::read(&summary.manifest);
    let raw: Vec<Vec<f64>> = samples
        .iter()
        .map(|sm| read_field(&crate::subject_dir(dir, sm.row(hemi)), name))
        .collect::<Result<_, _>>()?;
    let Some(src) = &s.template else {
        let n = raw[0].len();
        if let Some((i, v)) = raw.iter().enumerate().find(|(_, v)| v.len() != n) {
            return Err(CohortError::Setting(format!(
                "the subjects' meshes differ ({} of {} has {} vertices, {} of {} has {n}) and no template was given; pass --template (a sphere such as $SUBJECTS_DIR/fsaverage/surf/{hemi}.sphere.reg, or the fsaverage folder) so that every subject is resampled through its own sphere (the manifest's sphere column, which `cohort manifest` writes)",
                name,
                samples[i].row(hemi),
                v.len(),
                name,
                samples[0].row(hemi)
            )));
        }
        if s.fwhm > 0.0 {
            return Err(CohortError::Setting(
                "--fwhm smooths on the template surface: pass --template as well".into(),
            ));
        }
        let m = manifest()?;
        let first = manifest_row(&m, &summary.manifest, samples[0].row(hemi))?;
        let pial = spdeshape_pipeline::read_surface(&first.pial)?;
        if pial.n_vertices() != n {
            return Err(CohortError::Setting(format!(
                "{} has {} vertices but the subject's {name} has {n}",
                first.pial.display(),
                pial.n_vertices(),
            )));
        }
        let cortex = (0..n)
            .map(|i| raw.iter().all(|v| v[i].is_finite()))
            .collect();
        return Ok(VertexTable {
            values: raw,
            points: pial.vertices().to_vec(),
            faces: pial.faces().to_vec(),
            cortex,
        });
    };
    let template = Template::read(&src.path, src.mask.as_deref(), hemi)?;
    let m = manifest()?;
    let mut values = Vec::with_capacity(samples.len());
    for (sm, v) in samples.iter().zip(raw) {
        let sub = manifest_row(&m, &summary.manifest, sm.row(hemi))?;
        let (locator, _) = sphere_of(&sub, &summary.manifest, hemi)?;
        let r = Resampler::new(&locator, template.sphere.vertices(), s.resample);
        let mut t = r.apply(&v, &crate::subject_dir(dir, &sub.id).join(name))?;
        for (x, &c) in t.iter_mut().zip(&template.cortex) {
            if !c {
                *x = f64::NAN;
            }
        }
        values.push(t);
    }
    template.smooth(&mut values, s.fwhm, s.smoothing_steps)?;
    Ok(VertexTable {
        values,
        points: template.surface.vertices().to_vec(),
        faces: template.surface.faces().to_vec(),
        cortex: template.cortex.clone(),
    })
}

/// The descriptor `kind` of hemisphere `hemi` of every sample at the first `longest`
/// template vertices (every cortex vertex, ascending, with `None`) (a farthest-point order on the template surface over its cortex; for
/// subjects sharing one triangulation, on the first one's pial surface): per sample an
/// `N by E` matrix whose row `k` is the same template vertex in every subject (NaN where it
/// falls on a subject's medial wall), and the template vertices. Each template vertex takes
/// the subject's input vertices through the sphere (`s.resample`), each input vertex its
/// gray-matter mesh vertices (its copies, or where the decimation removed it its place on
/// the mesh: `GrayMatter::input_weights`), so the descriptor is read at mesh vertices only.
pub(crate) fn descriptor_table(
    dir: &Path,
    summary: &CohortSummary,
    samples: &[Sample],
    hemi: &str,
    kind: FeatureKind,
    longest: Option<usize>,
    s: &ClassifySettings,
) -> Result<(Vec<Mat<f64>>, Vec<usize>), CohortError> {
    let manifest = crate::Manifest::read(&summary.manifest)?;
    let subject = |sm: &Sample| manifest_row(&manifest, &summary.manifest, sm.row(hemi));
    let template = match &s.template {
        Some(src) => Some(Template::read(&src.path, src.mask.as_deref(), hemi)?),
        None => None,
    };
    let first_pial = match &template {
        Some(_) => None,
        None => Some(spdeshape_pipeline::read_surface(
            &subject(&samples[0])?.pial,
        )?),
    };
    let (points, cortex) = match (&template, &first_pial) {
        (Some(t), _) => (t.surface.vertices(), t.cortex.clone()),
        (None, Some(p)) => (p.vertices(), vec![true; p.n_vertices()]),
        _ => unreachable!("a template or a first subject"),
    };
    let order = match longest {
        Some(n) => template_vertices(points, &cortex, n),
        None => (0..points.len()).filter(|&v| cortex[v]).collect(),
    };
    let mut mats = Vec::with_capacity(samples.len());
    for sm in samples {
        let sub = subject(sm)?;
        let sdir = crate::subject_dir(dir, &sub.id);
        // Per template vertex, the subject's input vertices and weights.
        let rows: Vec<Vec<(usize, f64)>> = match &template {
            Some(t) => {
                let (locator, _) = sphere_of(&sub, &summary.manifest, hemi)?;
                let at: Vec<spdeshape_mesh::Point> =
                    order.iter().map(|&v| t.sphere.vertices()[v]).collect();
                Resampler::new(&locator, &at, s.resample)
                    .rows
                    .iter()
                    .map(|r| {
                        r.iter()
                            .filter(|x| x.1 > 0.0)
                            .map(|&(v, w)| (v as usize, w))
                            .collect()
                    })
                    .collect()
            }
            None => {
                let pial = spdeshape_pipeline::read_surface(&sub.pial)?;
                if pial.n_vertices() != points.len() {
                    return Err(CohortError::Setting(format!(
                        "the subjects' meshes differ ({} has {} vertices, the first subject {}) and no template was given; pass --template so that every subject is resampled through its own sphere",
                        sub.pial.display(),
                        pial.n_vertices(),
                        points.len()
                    )));
                }
                order.iter().map(|&v| vec![(v, 1.0)]).collect()
            }
        };
        let mut inputs: Vec<usize> = rows.iter().flatten().map(|x| x.0).collect();
        inputs.sort_unstable();
        inputs.dedup();
        let gm_path = SubjectOutputs::in_folder(&sdir).gm;
        let mesh = spdeshape_pipeline::read_tet(&gm_path)?;
        let gm = spdeshape_thickness::GrayMatter::new(&mesh)
            .map_err(|e| CohortError::Pipeline(e.into()))?;
        let surfaces = spdeshape_pipeline::input_surfaces(
            &gm_path,
            &mesh,
            !gm.missing_cortex().is_empty(),
            Some(&sub.pial),
            Some(&sub.white),
        )?;
        let weights = gm
            .input_weights(
                &inputs,
                surfaces
                    .as_ref()
                    .map(|(p, w)| spdeshape_thickness::InputSurfaces {
                        pial: p.vertices(),
                        white: w.vertices(),
                    }),
            )
            .map_err(|e| CohortError::Pipeline(e.into()))?;
        let mut mesh_rows: Vec<usize> = weights.iter().flatten().map(|x| x.0 as usize).collect();
        mesh_rows.sort_unstable();
        mesh_rows.dedup();
        let d = crate::features::descriptor_rows(&sdir, kind, Some(&mesh_rows))?;
        let row_of = |g: u32| mesh_rows.binary_search(&(g as usize)).expect("a row of it");
        let input_of = |i: usize| inputs.binary_search(&i).expect("an input of it");
        let e = d.ncols();
        let mut m = Mat::<f64>::zeros(order.len(), e);
        for (k, r) in rows.iter().enumerate() {
            for &(i, wi) in r {
                let ws = &weights[input_of(i)];
                if ws.is_empty() {
                    // The medial wall of the subject.
                    (0..e).for_each(|j| m[(k, j)] = f64::NAN);
                    continue;
                }
                for &(g, wg) in ws {
                    let rg = row_of(g);
                    for j in 0..e {
                        m[(k, j)] += wi * wg * d[(rg, j)];
                    }
                }
            }
        }
        mats.push(m);
    }
    Ok((mats, order))
}

/// The annotation for hemisphere `hemi` from `path` (a name holding `lh.` read with `rh.`
/// for the right hemisphere when there are two), checked to have `n` vertices.
pub(crate) fn annot_for(
    path: Option<&Path>,
    hemi: &str,
    n: usize,
    hemis: usize,
) -> Result<spdeshape_io::Annotation, CohortError> {
    let path = path.ok_or_else(|| {
        CohortError::Setting(
            "region features and region names need an annotation on the template (--annot lh.aparc.annot)".into(),
        )
    })?;
    let path = if hemis > 1 && hemi == "rh" {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().replacen("lh.", "rh.", 1))
            .unwrap_or_default();
        path.with_file_name(name)
    } else {
        path.to_path_buf()
    };
    let a = spdeshape_io::read_annot(&path)?;
    if a.labels.len() != n {
        return Err(CohortError::File {
            path,
            message: format!(
                "the annotation has {} vertices but the template has {n}; give the template's own annotation (e.g. $SUBJECTS_DIR/fsaverage/label/{hemi}.aparc.annot)",
                a.labels.len()
            ),
        });
    }
    Ok(a)
}

/// Per sample, the mean of each region's finite values (NaN for a region without one), and
/// the region names (the annotation's regions that label some cortex vertex, in table
/// order).
fn region_means(vt: &VertexTable, a: &spdeshape_io::Annotation) -> (Vec<Vec<f64>>, Vec<String>) {
    let regions: Vec<usize> = (0..a.names.len())
        .filter(|&r| (0..a.labels.len()).any(|v| vt.cortex[v] && a.labels[v] == r as i32))
        .collect();
    let means = vt
        .values
        .iter()
        .map(|vals| {
            regions
                .iter()
                .map(|&r| {
                    let (s, c) = (0..vals.len())
                        .filter(|&v| vt.cortex[v] && a.labels[v] == r as i32 && vals[v].is_finite())
                        .fold((0.0, 0usize), |(s, c), v| (s + vals[v], c + 1));
                    if c > 0 {
                        s / c as f64
                    } else {
                        f64::NAN
                    }
                })
                .collect()
        })
        .collect();
    (means, regions.iter().map(|&r| a.names[r].clone()).collect())
}

/// Column `column` of the descriptor `kind` (an energy of SIWKS or WKS, a frequency of
/// SIHKS) of hemisphere `hemi` at every cortex vertex of the template, as a vertex table
/// (smoothed on the template at `s.fwhm` like thickness): the per-vertex descriptor maps of
/// `cohort stats`.
pub(crate) fn descriptor_vertex_table(
    dir: &Path,
    summary: &CohortSummary,
    samples: &[Sample],
    hemi: &str,
    kind: FeatureKind,
    column: usize,
    s: &ClassifySettings,
) -> Result<VertexTable, CohortError> {
    let (mats, order) = descriptor_table(dir, summary, samples, hemi, kind, None, s)?;
    if let Some(m) = mats.iter().find(|m| column >= m.ncols()) {
        return Err(CohortError::Setting(format!(
            "{} has {} columns; --column {column} is beyond them",
            kind.name(),
            m.ncols()
        )));
    }
    let (points, faces, cortex, template) = match &s.template {
        Some(src) => {
            let t = Template::read(&src.path, src.mask.as_deref(), hemi)?;
            (
                t.surface.vertices().to_vec(),
                t.surface.faces().to_vec(),
                t.cortex.clone(),
                Some(t),
            )
        }
        None => {
            let manifest = crate::Manifest::read(&summary.manifest)?;
            let first = manifest_row(&manifest, &summary.manifest, samples[0].row(hemi))?;
            let p = spdeshape_pipeline::read_surface(&first.pial)?;
            let n = p.n_vertices();
            (
                p.vertices().to_vec(),
                p.faces().to_vec(),
                vec![true; n],
                None,
            )
        }
    };
    let mut values: Vec<Vec<f64>> = mats
        .iter()
        .map(|m| {
            let mut v = vec![f64::NAN; points.len()];
            for (k, &t) in order.iter().enumerate() {
                v[t] = m[(k, column)];
            }
            v
        })
        .collect();
    if let Some(t) = &template {
        t.smooth(&mut values, s.fwhm, s.smoothing_steps)?;
    } else if s.fwhm > 0.0 {
        return Err(CohortError::Setting(
            "--fwhm smooths on the template surface: pass --template as well".into(),
        ));
    }
    Ok(VertexTable {
        values,
        points,
        faces,
        cortex,
    })
}

/// The hemispheres of the samples, in order.
pub(crate) fn hemispheres(samples: &[Sample]) -> Vec<String> {
    samples
        .first()
        .map(|s| s.rows.iter().map(|r| r.0.clone()).collect())
        .unwrap_or_default()
}

/// The covariate columns `names` of the samples: numeric columns as they are, others one-hot
/// (a column per level but the first, levels sorted); `(matrix, column names)`.
pub(crate) fn covariate_matrix(
    samples: &[Sample],
    names: &[String],
) -> Result<(Mat<f64>, Vec<String>), CohortError> {
    let mut cols: Vec<(String, Vec<f64>)> = Vec::new();
    for name in names {
        let vals: Vec<&str> = samples
            .iter()
            .map(|sm| {
                sm.extra
                    .iter()
                    .find(|(k, _)| k == name)
                    .map(|(_, v)| v.as_str())
                    .filter(|v| !v.is_empty())
                    .ok_or_else(|| {
                        CohortError::Setting(format!(
                            "subject {} has no value in the manifest column {name:?} named by --covariates",
                            sm.subject
                        ))
                    })
            })
            .collect::<Result<_, _>>()?;
        let nums: Option<Vec<f64>> = vals
            .iter()
            .map(|v| v.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        match nums {
            Some(x) => cols.push((name.clone(), x)),
            None => {
                let mut levels: Vec<&str> = vals.clone();
                levels.sort_unstable();
                levels.dedup();
                for l in levels.iter().skip(1) {
                    cols.push((
                        format!("{name}={l}"),
                        vals.iter().map(|v| f64::from(u8::from(v == l))).collect(),
                    ));
                }
            }
        }
    }
    let m = Mat::from_fn(samples.len(), cols.len(), |i, j| cols[j].1[i]);
    Ok((m, cols.into_iter().map(|c| c.0).collect()))
}

/// One feature table of a cohort: every finished subject of the chosen groups, in the order
/// of `cohort.json`.
#[derive(Clone, Debug)]
pub struct FeatureTable {
    /// Feature kind.
    pub kind: FeatureKind,
    /// Landmarks (or template vertices; 0 = all; `thfs`: 0).
    pub landmarks: usize,
    /// `subjects × features` (the hemispheres of a subject one after the other, lh first).
    pub x: Mat<f64>,
    /// Per-vertex features: vertices left out because they are NaN (the medial wall) in
    /// some subject.
    pub dropped: usize,
    /// Per-vertex features: the template vertex of each column (with two hemispheres, rh
    /// vertices numbered after the lh ones); empty for the other features.
    pub vertices: Vec<usize>,
}

/// The feature tables of a cohort folder with the subjects they describe.
#[derive(Clone, Debug)]
pub struct CohortTables {
    /// Subject ids, one per table row (the manifest's `subject` column, else the row id).
    pub ids: Vec<String>,
    /// Each row's group (an index into `groups`).
    pub labels: Vec<usize>,
    /// The groups, as given.
    pub groups: Vec<String>,
    /// Subjects left out, with the reason.
    pub excluded: Vec<(String, String)>,
    /// One table per feature kind and landmark count, in that order.
    pub tables: Vec<FeatureTable>,
    /// The covariates of [`ClassifySettings::covariates`], one row per subject (one-hot
    /// columns for categorical ones), with their column names.
    pub covariates: (Mat<f64>, Vec<String>),
    /// How per-vertex features were put in correspondence.
    pub pairing: String,
}

impl CohortTables {
    /// Writes the tables into the folder `dir` (created), all files renamed into place
    /// together (docs/cohorts.md, `cohort features`): `features_KIND_L{N}.npy` (rows by
    /// features), for per-vertex tables `vertices_KIND_L{N}.txt` (the template vertex of each
    /// column), `labels.txt` (each row's group) and `subjects.txt` (each row's id). Returns
    /// the paths.
    ///
    /// # Errors
    /// The folder or a file cannot be written.
    pub fn write(&self, dir: &Path) -> Result<Vec<std::path::PathBuf>, CohortError> {
        let mut files: Vec<(std::path::PathBuf, Vec<u8>)> = Vec::new();
        for table in &self.tables {
            let (n, d) = (table.x.nrows(), table.x.ncols());
            let values: Vec<f64> = (0..n)
                .flat_map(|i| (0..d).map(move |j| (i, j)))
                .map(|(i, j)| table.x[(i, j)])
                .collect();
            let stem = format!("{}_L{}", table.kind.name(), table.landmarks);
            let path = dir.join(format!("features_{stem}.npy"));
            files.extend(spdeshape_io::table_files(&path, "features", d, values)?);
            if !table.vertices.is_empty() {
                let list: String = table.vertices.iter().map(|v| format!("{v}\n")).collect();
                files.push((dir.join(format!("vertices_{stem}.txt")), list.into_bytes()));
            }
        }
        let labels: String = self
            .labels
            .iter()
            .map(|&g| format!("{}\n", self.groups[g]))
            .collect();
        files.push((dir.join("labels.txt"), labels.into_bytes()));
        let ids: String = self.ids.iter().map(|id| format!("{id}\n")).collect();
        files.push((dir.join("subjects.txt"), ids.into_bytes()));
        spdeshape_io::write_folder(dir, &files)?;
        Ok(files.into_iter().map(|f| f.0).collect())
    }
}

/// The feature tables that [`classify`] evaluates: for each feature kind of `s` and each
/// landmark count, the finished subjects of `s.groups` by their features (read from the
/// subject folders under the folder given, not the one recorded). Per-vertex features
/// (thickness, fields) are on the template of `s` (resampled through each subject's sphere,
/// smoothed at `s.fwhm`), or paired by index when the subjects share one triangulation;
/// template vertices for a landmark count are chosen on the template surface (or the shared
/// triangulation), and vertices that are NaN in any subject are left out. The rows of one
/// subject (its hemispheres) are joined.
///
/// # Errors
/// Fewer than two groups, a group with fewer than 2 finished subjects, unreadable subject
/// files, subjects whose meshes differ without a template, a subject without a sphere, a
/// sphere of another size than its pial surface, a missing covariate.
pub fn feature_tables(dir: &Path, s: &ClassifySettings) -> Result<CohortTables, CohortError> {
    if s.groups.len() < 2 {
        return Err(CohortError::Setting(format!(
            "--groups needs at least two labels (got {:?}); name the positive (more impaired) group first, e.g. AD,CU",
            s.groups
        )));
    }
    let (summary, samples, excluded) = finished_samples(dir, &s.groups, "classification")?;
    let covariates = covariate_matrix(&samples, &s.covariates)?;
    let labels: Vec<usize> = samples.iter().map(|m| m.group).collect();
    let hemis = hemispheres(&samples);
    let mut tables = Vec::new();
    for &kind in &s.features {
        let counts: Vec<usize> = if kind == FeatureKind::Thfs {
            vec![0]
        } else {
            s.landmarks.clone()
        };
        let on_template = matches!(kind, FeatureKind::Thickness | FeatureKind::Field);
        if kind == FeatureKind::Regions {
            let mut per: Vec<Vec<f64>> = vec![Vec::new(); samples.len()];
            let mut names_all = Vec::new();
            for hemi in &hemis {
                let vt = vertex_table(
                    dir,
                    &summary,
                    &samples,
                    hemi,
                    spdeshape_pipeline::layout::THICKNESS,
                    s,
                )?;
                let a = annot_for(s.annot.as_deref(), hemi, vt.points.len(), hemis.len())?;
                let (means, names) = region_means(&vt, &a);
                for (p, m) in per.iter_mut().zip(means) {
                    p.extend(m);
                }
                names_all.extend(names.into_iter().map(|n| format!("{hemi}.{n}")));
            }
            // Regions NaN in a subject (no vertex of it in the analysis) are left out.
            let keep: Vec<usize> = (0..names_all.len())
                .filter(|&j| per.iter().all(|p| p[j].is_finite()))
                .collect();
            let x = Mat::<f64>::from_fn(per.len(), keep.len(), |i, j| per[i][keep[j]]);
            tables.push(FeatureTable {
                kind,
                landmarks: 0,
                x,
                dropped: names_all.len() - keep.len(),
                vertices: Vec::new(),
            });
            continue;
        }
        // Per count, per sample, the joined feature vector; per count the vertices dropped.
        let mut joined: Vec<Vec<Vec<f64>>> = vec![vec![Vec::new(); samples.len()]; counts.len()];
        let mut dropped = vec![0usize; counts.len()];
        let mut columns: Vec<Vec<usize>> = vec![Vec::new(); counts.len()];
        let mut offset = 0;
        for hemi in &hemis {
            if on_template {
                let name = match (kind, s.field.as_deref()) {
                    (FeatureKind::Thickness, _) => spdeshape_pipeline::layout::THICKNESS,
                    (_, Some(f)) => f,
                    (_, None) => {
                        return Err(CohortError::Setting(
                            "the field feature needs the name of a per-vertex file in the subject folders (--field)".into(),
                        ))
                    }
                };
                let vt = vertex_table(dir, &summary, &samples, hemi, name, s)?;
                // Template vertices: a farthest-point order on the template surface, whose
                // prefixes are the smaller samples (label-free, so choosing them before
                // cross-validation leaks nothing).
                let longest = counts.iter().copied().max().unwrap_or(0);
                let order = template_vertices(&vt.points, &vt.cortex, longest);
                for (ci, &n) in counts.iter().enumerate() {
                    let cand: Vec<usize> = if n == 0 {
                        (0..vt.points.len()).filter(|&i| vt.cortex[i]).collect()
                    } else {
                        order[..n.min(order.len())].to_vec()
                    };
                    let keep: Vec<usize> = cand
                        .iter()
                        .copied()
                        .filter(|&i| vt.values.iter().all(|v| v[i].is_finite()))
                        .collect();
                    dropped[ci] += cand.len() - keep.len();
                    for (si, v) in vt.values.iter().enumerate() {
                        joined[ci][si].extend(keep.iter().map(|&i| v[i]));
                    }
                    columns[ci].extend(keep.iter().map(|&i| offset + i));
                }
                offset += vt.points.len();
            } else if kind.uses_landmarks() && s.descriptors_at == Sites::Template {
                if counts.contains(&0) {
                    return Err(CohortError::Setting(format!(
                        "{} at template vertices needs a number of them (--landmarks N, not 0: every vertex would make a feature of #V by energies values)",
                        kind.name()
                    )));
                }
                let longest = counts.iter().copied().max().unwrap_or(0);
                let (mats, _) =
                    descriptor_table(dir, &summary, &samples, hemi, kind, Some(longest), s)?;
                for (ci, &n) in counts.iter().enumerate() {
                    let rows = n.min(mats[0].nrows());
                    let finite =
                        |m: &Mat<f64>, k: usize| (0..m.ncols()).all(|j| m[(k, j)].is_finite());
                    let keep: Vec<usize> = (0..rows)
                        .filter(|&k| mats.iter().all(|m| finite(m, k)))
                        .collect();
                    dropped[ci] += rows - keep.len();
                    for (si, m) in mats.iter().enumerate() {
                        let sub =
                            Mat::<f64>::from_fn(keep.len(), m.ncols(), |i, j| m[(keep[i], j)]);
                        joined[ci][si]
                            .extend(spdeshape_learn::shape_feature(sub.as_ref(), s.mode)?);
                    }
                }
            } else {
                for (si, sm) in samples.iter().enumerate() {
                    let f = subject_features(
                        &crate::subject_dir(dir, sm.row(hemi)),
                        kind,
                        &counts,
                        s.mode,
                    )?;
                    for (ci, v) in f.into_iter().enumerate() {
                        joined[ci][si].extend(v);
                    }
                }
            }
        }
        for (ci, &n_lm) in counts.iter().enumerate() {
            let feats = &joined[ci];
            let len = feats[0].len();
            if let Some((i, f)) = feats.iter().enumerate().find(|(_, f)| f.len() != len) {
                return Err(CohortError::Setting(format!(
                    "{} features of subject {} have length {} but those of {} have {len}; recompute the subjects with the same settings",
                    kind.name(),
                    samples[i].subject,
                    f.len(),
                    samples[0].subject,
                )));
            }
            if len == 0 {
                return Err(CohortError::Setting(format!(
                    "no {} feature is left: every vertex is NaN (medial wall) in some subject; check the masks and the template's cortex",
                    kind.name()
                )));
            }
            let x = Mat::<f64>::from_fn(feats.len(), len, |i, j| feats[i][j]);
            tables.push(FeatureTable {
                kind,
                landmarks: n_lm,
                x,
                dropped: dropped[ci],
                vertices: std::mem::take(&mut columns[ci]),
            });
        }
    }
    Ok(CohortTables {
        ids: samples.into_iter().map(|m| m.subject).collect(),
        labels,
        groups: s.groups.clone(),
        excluded,
        tables,
        covariates,
        pairing: pairing_of(s),
    })
}

/// Evaluates every (feature kind, landmark count, classifier) of `s` on the cohort folder
/// `dir` (its `cohort.json` lists subjects, labels and status).
///
/// # Errors
/// Fewer than two groups, a group with fewer than 2 finished subjects, unreadable subject
/// files, subjects whose meshes differ without a template (per-vertex features), learning
/// errors.
pub fn classify(dir: &Path, s: &ClassifySettings) -> Result<ClassifyReport, CohortError> {
    let CohortTables {
        labels,
        excluded,
        tables,
        covariates: (cov, cov_names),
        pairing,
        ..
    } = feature_tables(dir, s)?;
    let mut rows = Vec::new();
    let mut dropped_vertices = Vec::new();
    for FeatureTable {
        kind,
        landmarks: n_lm,
        x,
        dropped,
        ..
    } in tables
    {
        let len = x.ncols();
        dropped_vertices.push(
            serde_json::json!({ "features": kind.name(), "landmarks": n_lm, "dropped": dropped }),
        );
        // Covariates go after the features; the recipe regresses them out inside the folds.
        let x = if cov.ncols() > 0 {
            Mat::<f64>::from_fn(x.nrows(), len + cov.ncols(), |i, j| {
                if j < len {
                    x[(i, j)]
                } else {
                    cov[(i, j - len)]
                }
            })
        } else {
            x
        };
        let classifiers = if s.classifiers.is_empty() {
            vec![if kind == FeatureKind::Thfs {
                ClassifierName::Adaboost
            } else {
                ClassifierName::Svm
            }]
        } else {
            s.classifiers.clone()
        };
        for name in classifiers {
            let c = name.learner(&s.gp);
            let recipe = Recipe {
                covariates: cov.ncols(),
                grouped: (kind == FeatureKind::Thfs).then(|| GroupedParams {
                    pooling: s.pooling,
                    ..Default::default()
                }),
                standardize: s.standardize,
                pca: s.pca,
                classifier: c,
                tune: s.tune.then(Tune::default),
            };
            let (pairs, mean) = one_vs_one(x.as_ref(), &labels, &recipe, &s.cv)?;
            let first_row = rows.len();
            for p in &pairs {
                rows.push(ResultRow::of_pair(
                    kind.name(),
                    n_lm,
                    len,
                    &labels,
                    p,
                    (&s.groups[p.positive], &s.groups[p.negative]),
                ));
            }
            if pairs.len() > 1 {
                let mean =
                    ResultRow::mean_of(&rows[first_row..], &mean, labels.len(), &recipe.describe());
                rows.push(mean);
            }
        }
    }
    let mut settings = serde_json::json!({
        "folds": s.cv.folds, "repeats": s.cv.repeats, "seed": s.cv.seed, "stratified": s.cv.stratified,
        "mode": s.mode.name(), "groups": s.groups, "standardize": s.standardize, "tune": s.tune,
        "pooling": format!("{:?}", s.pooling), "field": s.field, "pca": s.pca,
        "positive_class": "the first group of each pair; SEN is its recall, SPE the other group's",
        "matlab_convention": "matlab_sen_spe swaps them (classperf's first label, the control group labelled 0, positive)",
        "fitted_inside_folds": "grouped tHFS dictionary, scaling, PCA, hyperparameters",
        "landmarks_for_thickness": "template vertices by farthest-point sampling on the template surface (or, for subjects sharing one triangulation, the first subject's pial surface) over the cortex (label-free); 0 = all cortex vertices",
        "correspondence": pairing,
        "dropped_vertices": dropped_vertices,
        "covariates": cov_names,
        "covariate_rule": "regressed out of every feature on the training rows of each fold (least squares with an intercept), the fitted regression applied to the test rows",
        "fwhm": s.fwhm,
        "descriptors_at": s.descriptors_at.name(),
    });
    if s.classifiers.contains(&ClassifierName::Dgp) {
        settings["gp"] = serde_json::to_value(&s.gp)
            .map_err(|e| CohortError::Setting(format!("the GP settings: {e}")))?;
    }
    Ok(ClassifyReport {
        rows,
        excluded,
        settings,
    })
}

/// Writes `BASE.thickness_t.npy`, the [`thickness_t`] map of the report's first two
/// groups, with its sidecar, and returns the two paths (sidecar first). Nothing is written
/// unless `s.features` holds [`FeatureKind::Thickness`]; then the list is empty.
///
/// # Errors
/// As [`thickness_t`]; a file that cannot be written.
pub fn write_thickness_t(
    dir: &Path,
    s: &ClassifySettings,
    report: &ClassifyReport,
    base: &Path,
) -> Result<Vec<std::path::PathBuf>, CohortError> {
    if !s.features.contains(&FeatureKind::Thickness) {
        return Ok(Vec::new());
    }
    let t = thickness_t(dir, s, &s.groups[0], &s.groups[1])?;
    let path = path_with(base, "thickness_t.npy");
    let mut fs = spdeshape_mesh::Fields::new(t.len(), false);
    fs.insert(spdeshape_mesh::Field::scalar("thickness_t", t))
        .map_err(|e| crate::file_err(&path, e))?;
    spdeshape_io::write(&path, &spdeshape_io::Data::Fields(fs), &Default::default())?;
    spdeshape_pipeline::sidecar::write(
        &path,
        "cohort classify",
        &[
            (
                "vertices",
                report.settings["correspondence"]
                    .as_str()
                    .unwrap_or_default()
                    .to_string(),
            ),
            ("statistic", "Welch t, first group minus second".into()),
            (
                "medial_wall",
                "NaN (and every vertex that is NaN in some subject)".into(),
            ),
        ],
    )?;
    Ok(vec![spdeshape_pipeline::sidecar::path_of(&path), path])
}

/// Per-vertex Welch t statistic of thickness between two groups (`positive` minus
/// `negative`) over the finished subjects of the cohort folder `dir`, on the template of `s`
/// (its vertices, in its order; with `s.template` unset, subjects sharing one triangulation,
/// paired by index). NaN where a subject is NaN (the medial wall) or both groups have zero
/// variance. Negative values: thinner in the positive group. With both hemispheres, the
/// values of lh then rh.
///
/// # Errors
/// As [`feature_tables`].
pub fn thickness_t(
    dir: &Path,
    s: &ClassifySettings,
    positive: &str,
    negative: &str,
) -> Result<Vec<f64>, CohortError> {
    let summary = CohortSummary::read(dir)?;
    let groups = [positive.to_string(), negative.to_string()];
    let (samples, _) = samples(&summary, &groups)?;
    if (0..2).any(|g| samples.iter().filter(|m| m.group == g).count() < 2) {
        return Err(CohortError::Setting(
            "a thickness t-map needs at least 2 finished subjects per group".into(),
        ));
    }
    let mut out = Vec::new();
    for hemi in hemispheres(&samples) {
        let vt = vertex_table(
            dir,
            &summary,
            &samples,
            &hemi,
            spdeshape_pipeline::layout::THICKNESS,
            s,
        )?;
        let n = vt.points.len();
        out.extend((0..n).map(|v| {
            let stat = |g: usize| {
                let d: Vec<f64> = samples
                    .iter()
                    .zip(&vt.values)
                    .filter(|(m, _)| m.group == g)
                    .map(|(_, x)| x[v])
                    .collect();
                let m = d.iter().sum::<f64>() / d.len() as f64;
                let var = d.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (d.len() - 1) as f64;
                (m, var / d.len() as f64)
            };
            let ((m1, s1), (m2, s2)) = (stat(0), stat(1));
            let se = (s1 + s2).sqrt();
            if se > 0.0 {
                (m1 - m2) / se
            } else {
                f64::NAN
            }
        }));
    }
    Ok(out)
}
