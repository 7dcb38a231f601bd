//! The cohort classification report (docs/cohorts.md): for each feature kind, landmark
//! count and classifier, repeated stratified k-fold CV of the finished subjects of the chosen
//! groups (SPEC §11.1 conventions), one row of ACC/SEN/SPE/AUC (mean ± std), both class
//! recalls, the MATLAB-default swapped figures, the pooled confusion matrix and the ROC curve.
use std::path::Path;

use faer::Mat;
use spdeshape_learn::{
    one_vs_one, Classifier, CvParams, GroupedParams, Mode, Pooling, Recipe, Tune,
};

use spdeshape_spectrum::store::path_with;

use crate::features::{read_thickness, subject_features, template_vertices, FeatureKind};
use crate::run::CohortSummary;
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
    pub classifiers: Vec<Classifier>,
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
}

impl ClassifySettings {
    /// The defaults for `groups`: 10 × 10-fold stratified CV, seed 0, `pca_axes`, thesis
    /// classifiers, 200 landmarks.
    pub fn new(features: Vec<FeatureKind>, groups: Vec<String>) -> Self {
        ClassifySettings {
            features,
            landmarks: vec![200],
            classifiers: Vec::new(),
            mode: Mode::PcaAxes,
            groups,
            cv: CvParams::default(),
            standardize: false,
            pca: None,
            tune: false,
            pooling: Pooling::Concat,
            field: None,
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

    /// Writes `BASE.tsv` and `BASE.json`.
    ///
    /// # Errors
    /// Write errors.
    pub fn write(&self, base: &Path) -> Result<(), CohortError> {
        crate::write_atomic(&path_with(base, "tsv"), self.tsv().as_bytes())?;
        crate::write_atomic(
            &path_with(base, "json"),
            &serde_json::to_vec_pretty(self).unwrap_or_default(),
        )
    }
}

/// A subject id and its group index.
type Member = (String, usize);

/// The finished subjects of `summary` in `groups`: (ids, group index), and the excluded ones.
fn members(summary: &CohortSummary, groups: &[String]) -> (Vec<Member>, Vec<(String, String)>) {
    let mut keep = Vec::new();
    let mut excluded = Vec::new();
    for r in &summary.rows {
        let g = r
            .label
            .as_ref()
            .and_then(|l| groups.iter().position(|g| g == l));
        match (r.status.as_str(), g) {
            ("done", Some(g)) => keep.push((r.id.clone(), g)),
            ("done", None) => excluded.push((
                r.id.clone(),
                format!(
                    "label {:?} is not one of the groups",
                    r.label.clone().unwrap_or_default()
                ),
            )),
            (s, _) => excluded.push((r.id.clone(), format!("status {s}"))),
        }
    }
    (keep, excluded)
}

/// One feature table of a cohort: every finished subject of the chosen groups, in the order
/// of `cohort.json`.
#[derive(Clone, Debug)]
pub struct FeatureTable {
    /// Feature kind.
    pub kind: FeatureKind,
    /// Landmarks (or template vertices; 0 = all; `thfs`: 0).
    pub landmarks: usize,
    /// `subjects × features`.
    pub x: Mat<f64>,
}

/// The feature tables of a cohort folder with the subjects they describe.
#[derive(Clone, Debug)]
pub struct CohortTables {
    /// Subject ids, one per table row.
    pub ids: Vec<String>,
    /// Each row's group (an index into `groups`).
    pub labels: Vec<usize>,
    /// The groups, as given.
    pub groups: Vec<String>,
    /// Subjects left out, with the reason.
    pub excluded: Vec<(String, String)>,
    /// One table per feature kind and landmark count, in that order.
    pub tables: Vec<FeatureTable>,
}

/// The feature tables that [`classify`] evaluates: for each feature kind of `s` and each
/// landmark count, the finished subjects of `s.groups` by their features (read from the
/// subject folders under the folder given, not the one recorded). Only `features`,
/// `landmarks`, `mode`, `groups` and `field` of `s` are used.
///
/// # Errors
/// Fewer than two groups, a group with fewer than 2 finished subjects, unreadable subject
/// files, subjects whose features differ in length (thickness not on a common template).
pub fn feature_tables(dir: &Path, s: &ClassifySettings) -> Result<CohortTables, CohortError> {
    if s.groups.len() < 2 {
        return Err(CohortError::Setting(format!(
            "--groups needs at least two labels (got {:?}); name the positive (more impaired) group first, e.g. AD,CU",
            s.groups
        )));
    }
    let summary = CohortSummary::read(dir)?;
    let (members, excluded) = members(&summary, &s.groups);
    for (gi, g) in s.groups.iter().enumerate() {
        let n = members.iter().filter(|m| m.1 == gi).count();
        if n < 2 {
            return Err(CohortError::Setting(format!(
                "group {g} has {n} finished subjects in {}; classification needs at least 2 per group (check the label column and cohort.tsv)",
                dir.display()
            )));
        }
    }
    let labels: Vec<usize> = members.iter().map(|m| m.1).collect();
    // The folder given, not the one recorded: the cohort may have moved or been run elsewhere.
    let dirs: Vec<std::path::PathBuf> = members
        .iter()
        .map(|m| crate::subject_dir(dir, &m.0))
        .collect();
    let mut tables = Vec::new();
    for &kind in &s.features {
        let counts: Vec<usize> = if kind == FeatureKind::Thfs {
            vec![0]
        } else {
            s.landmarks.clone()
        };
        // Each subject's files are read once for all landmark counts; the template (a
        // farthest-point order, whose prefixes are the smaller samples) is made once.
        let on_template = matches!(kind, FeatureKind::Thickness | FeatureKind::Field);
        let longest = counts.iter().copied().max().unwrap_or(0);
        let template = if on_template && longest > 0 {
            Some(thickness_template(
                &summary,
                &dirs[0],
                &members[0].0,
                longest,
            )?)
        } else {
            None
        };
        let per_subject: Vec<Vec<Vec<f64>>> = dirs
            .iter()
            .map(|d| {
                subject_features(
                    d,
                    kind,
                    &counts,
                    s.mode,
                    template.as_deref(),
                    s.field.as_deref(),
                )
            })
            .collect::<Result<_, _>>()?;
        for (ci, &n_lm) in counts.iter().enumerate() {
            let feats: Vec<&Vec<f64>> = per_subject.iter().map(|f| &f[ci]).collect();
            let len = feats[0].len();
            if let Some((i, f)) = feats.iter().enumerate().find(|(_, f)| f.len() != len) {
                return Err(CohortError::Setting(format!(
                    "{} features of subject {} have length {} but those of {} have {len}; {}",
                    kind.name(),
                    members[i].0,
                    f.len(),
                    members[0].0,
                    if on_template {
                        "per-vertex features need subjects on a common template (resample to fsaverage first)"
                    } else {
                        "recompute the subjects with the same settings"
                    }
                )));
            }
            let x = Mat::<f64>::from_fn(feats.len(), len, |i, j| feats[i][j]);
            tables.push(FeatureTable {
                kind,
                landmarks: n_lm,
                x,
            });
        }
    }
    Ok(CohortTables {
        ids: members.into_iter().map(|m| m.0).collect(),
        labels,
        groups: s.groups.clone(),
        excluded,
        tables,
    })
}

/// Evaluates every (feature kind, landmark count, classifier) of `s` on the cohort folder
/// `dir` (its `cohort.json` lists subjects, labels and status).
///
/// # Errors
/// Fewer than two groups, a group with fewer than 2 finished subjects, unreadable subject
/// files, subjects not on a common template (thickness), learning errors.
pub fn classify(dir: &Path, s: &ClassifySettings) -> Result<ClassifyReport, CohortError> {
    let CohortTables {
        labels,
        excluded,
        tables,
        ..
    } = feature_tables(dir, s)?;
    let mut rows = Vec::new();
    for FeatureTable {
        kind,
        landmarks: n_lm,
        x,
    } in tables
    {
        let len = x.ncols();
        let classifiers = if s.classifiers.is_empty() {
            vec![if kind == FeatureKind::Thfs {
                Classifier::ADABOOST
            } else {
                Classifier::LINEAR_SVM
            }]
        } else {
            s.classifiers.clone()
        };
        for c in classifiers {
            let recipe = Recipe {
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
                let r = &p.report;
                let ys: Vec<bool> = labels
                    .iter()
                    .filter(|&&l| l == p.positive || l == p.negative)
                    .map(|&l| l == p.positive)
                    .collect();
                rows.push(ResultRow {
                    features: kind.name(),
                    landmarks: n_lm,
                    recipe: r.recipe.clone(),
                    positive: s.groups[p.positive].clone(),
                    negative: s.groups[p.negative].clone(),
                    n: r.n,
                    positives: r.positives,
                    feature_len: len,
                    acc: (r.mean.acc, r.std.acc),
                    sen: (r.mean.sen, r.std.sen),
                    spe: (r.mean.spe, r.std.spe),
                    auc: (r.mean.auc, r.std.auc),
                    matlab_sen_spe: r.mean.matlab(),
                    pooled: [r.pooled.tp, r.pooled.fn_, r.pooled.tn, r.pooled.fp],
                    roc: spdeshape_learn::roc(&ys, &r.repeats[0].scores),
                });
            }
            if pairs.len() > 1 {
                // The mean over the one-vs-one problems (SPEC §11.1, Table 6).
                let pooled = rows[first_row..].iter().fold([0; 4], |a, r| {
                    [
                        a[0] + r.pooled[0],
                        a[1] + r.pooled[1],
                        a[2] + r.pooled[2],
                        a[3] + r.pooled[3],
                    ]
                });
                rows.push(ResultRow {
                    features: kind.name(),
                    landmarks: n_lm,
                    recipe: recipe.describe(),
                    positive: "mean".into(),
                    negative: format!("{} pairs", pairs.len()),
                    n: labels.len(),
                    positives: 0,
                    feature_len: len,
                    acc: (mean.acc, f64::NAN),
                    sen: (mean.sen, f64::NAN),
                    spe: (mean.spe, f64::NAN),
                    auc: (mean.auc, f64::NAN),
                    matlab_sen_spe: mean.matlab(),
                    pooled,
                    roc: Vec::new(),
                });
            }
        }
    }
    let settings = serde_json::json!({
        "folds": s.cv.folds, "repeats": s.cv.repeats, "seed": s.cv.seed, "stratified": s.cv.stratified,
        "mode": s.mode.name(), "groups": s.groups, "standardize": s.standardize, "tune": s.tune,
        "pooling": format!("{:?}", s.pooling), "field": s.field, "pca": s.pca,
        "positive_class": "the first group of each pair; SEN is its recall, SPE the other group's",
        "matlab_convention": "matlab_sen_spe swaps them (classperf's first label, the control group labelled 0, positive)",
        "fitted_inside_folds": "grouped tHFS dictionary, scaling, PCA, hyperparameters",
        "landmarks_for_thickness": "template vertices by farthest-point sampling on the first finished subject's pial surface (label-free); 0 = all vertices",
    });
    Ok(ClassifyReport {
        rows,
        excluded,
        settings,
    })
}

/// `n` template vertices for thickness: farthest-point sampling on the pial surface of the
/// first finished subject (its manifest path) over its cortex (thickness > 0).
fn thickness_template(
    summary: &CohortSummary,
    dir: &Path,
    id: &str,
    n: usize,
) -> Result<Vec<usize>, CohortError> {
    let manifest = crate::Manifest::read(&summary.manifest)?;
    let subj = manifest
        .subjects
        .iter()
        .find(|s| s.id == id)
        .ok_or_else(|| {
            CohortError::Setting(format!(
                "subject {id} is not in {}",
                summary.manifest.display()
            ))
        })?;
    let pial = spdeshape_pipeline::read_surface(&subj.pial)?;
    let t = read_thickness(dir)?;
    if t.len() != pial.n_vertices() {
        return Err(CohortError::Setting(format!(
            "{} has {} vertices but the subject's thickness has {}",
            subj.pial.display(),
            pial.n_vertices(),
            t.len()
        )));
    }
    let cortex: Vec<bool> = t.iter().map(|&x| x > 0.0).collect();
    Ok(template_vertices(pial.vertices(), &cortex, n))
}

/// Per-vertex Welch t statistic of thickness between two groups (`positive` minus
/// `negative`) over the finished subjects of the cohort folder `dir`; NaN where both groups
/// have zero variance. Negative values: thinner in the positive group.
///
/// # Errors
/// As [`classify`] for reading; subjects not on a common template.
pub fn thickness_t(dir: &Path, positive: &str, negative: &str) -> Result<Vec<f64>, CohortError> {
    let summary = CohortSummary::read(dir)?;
    let groups = [positive.to_string(), negative.to_string()];
    let (members, _) = members(&summary, &groups);
    let mut data: [Vec<Vec<f64>>; 2] = [Vec::new(), Vec::new()];
    for (id, g) in &members {
        data[*g].push(read_thickness(&crate::subject_dir(dir, id))?);
    }
    let n = data[0].first().or(data[1].first()).map_or(0, |v| v.len());
    if data.iter().flatten().any(|v| v.len() != n) || data.iter().any(|d| d.len() < 2) {
        return Err(CohortError::Setting(
            "a thickness t-map needs at least 2 finished subjects per group on a common template"
                .into(),
        ));
    }
    Ok((0..n)
        .map(|v| {
            let stat = |d: &Vec<Vec<f64>>| {
                let m = d.iter().map(|s| s[v]).sum::<f64>() / d.len() as f64;
                let var = d.iter().map(|s| (s[v] - m).powi(2)).sum::<f64>() / (d.len() - 1) as f64;
                (m, var / d.len() as f64)
            };
            let ((m1, s1), (m2, s2)) = (stat(&data[0]), stat(&data[1]));
            let se = (s1 + s2).sqrt();
            if se > 0.0 {
                (m1 - m2) / se
            } else {
                f64::NAN
            }
        })
        .collect())
}
