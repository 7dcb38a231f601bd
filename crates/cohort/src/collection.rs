//! Shape collections (docs/shapes.md): a manifest of labelled shapes, each run through the
//! one-shape pipeline ([`spdeshape_pipeline::run_shape`]) by the runner cohorts use, and
//! every pair of labels classified as its own problem (the thesis's Tables 6-8).
//!
//! Layout of a collection folder `DIR`: `DIR/shapes/ID/` (each shape's outputs),
//! `DIR/status/ID.json`, `DIR/shapes.tsv` and `DIR/shapes.json` (every shape's status,
//! kind, size and the manifest's columns), and, once every shape is done, `DIR/labels.txt`
//! and `DIR/points.npy` (the point samples, rows in manifest order) for `gp cv --model
//! nn-gp`.

use std::path::{Path, PathBuf};

use faer::Mat;
use serde::Serialize;
use spdeshape_gp::GpClassifier;
use spdeshape_learn::{cross_validate, CvParams, Metrics, Mode, PairReport, Recipe, Tune};
use spdeshape_names::Named;
use spdeshape_pipeline::{run_shape, ShapeOutputs, ShapeSettings};

use crate::classify::{ClassifierName, ClassifyReport, ResultRow};
use crate::features::read_matrix;
use crate::manifest::Table;
use crate::run::{row_status, run_items, Event, Item, SubjectRun};
use crate::{file_err, CohortError};

/// One shape of a collection manifest.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Shape {
    /// Its id (a folder name).
    pub id: String,
    /// The mesh: a triangle surface, a tet mesh or a point cloud.
    pub mesh: PathBuf,
    /// Its class.
    pub label: String,
    /// Every other column, in manifest order.
    pub extra: Vec<(String, String)>,
}

/// A collection manifest: a tab-separated table with a header row naming `id`, `mesh` and
/// `label` (any other column is kept); relative paths are relative to the manifest's folder,
/// ids unique and made of letters, digits, `-`, `_` and `.`; blank lines and `#` lines skipped.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeManifest {
    /// The file it was read from.
    pub path: PathBuf,
    /// The names of the extra columns.
    pub extra_columns: Vec<String>,
    /// The shapes, in file order.
    pub shapes: Vec<Shape>,
}

impl ShapeManifest {
    /// Reads and checks a collection manifest.
    ///
    /// # Errors
    /// [`CohortError::Manifest`] naming the file and line: no header, a missing column, a
    /// row of another column count, a bad or repeated id, an empty mesh or label.
    pub fn read(path: &Path) -> Result<Self, CohortError> {
        Self::parse(&crate::manifest::read_text(path)?, path)
    }

    /// Parses manifest text; relative paths resolve against `path`'s folder.
    ///
    /// # Errors
    /// As [`ShapeManifest::read`].
    pub fn parse(text: &str, path: &Path) -> Result<Self, CohortError> {
        let t = Table::parse(text, path, &["id", "mesh", "label"], "shapes")?;
        let [ci, cm, cl] = t.required;
        let extra_idx = t.others(&[Some(ci), Some(cm), Some(cl)]);
        let mut shapes: Vec<Shape> = Vec::new();
        for (ln, f) in &t.rows {
            let id = f[ci];
            for (name, c) in [("mesh", cm), ("label", cl)] {
                if f[c].is_empty() {
                    return Err(t.err(*ln, format!("shape {id} has an empty {name}")));
                }
            }
            shapes.push(Shape {
                id: id.to_string(),
                mesh: t.resolve(f[cm]),
                label: f[cl].to_string(),
                extra: extra_idx
                    .iter()
                    .map(|&i| (t.cols[i].clone(), f[i].to_string()))
                    .collect(),
            });
        }
        Ok(ShapeManifest {
            path: path.into(),
            extra_columns: extra_idx.iter().map(|&i| t.cols[i].clone()).collect(),
            shapes,
        })
    }

    /// The labels in order of first appearance (the class order of every report).
    pub fn labels(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for s in &self.shapes {
            if !out.contains(&s.label) {
                out.push(s.label.clone());
            }
        }
        out
    }
}

/// The folder of shape `id` in the collection folder `outdir`.
pub fn shape_dir(outdir: &Path, id: &str) -> PathBuf {
    outdir.join("shapes").join(id)
}

/// The settings a shape's status record holds (`template` without its paths).
fn settings_text(template: &ShapeSettings) -> String {
    let mut s = template.clone();
    s.mesh = PathBuf::new();
    s.outdir = PathBuf::new();
    format!("{s:?}")
}

/// Runs the shapes of `manifest` named in `only` (all when empty) into
/// `outdir/shapes/ID/` with `template`'s settings (its mesh and folder replaced by each
/// shape's), `jobs` at a time, through the runner cohorts use: a shape whose status record
/// says done with these settings and inputs, and whose folder is finished, is skipped; a
/// failure (an error or a panic) is recorded and the others go on. Writes no summary
/// ([`summarize_shapes`]).
///
/// # Errors
/// [`CohortError::Setting`] for `jobs == 0` or an unknown id in `only`;
/// [`CohortError::File`] when the folder cannot be created or a status written.
pub fn run_shapes(
    manifest: &ShapeManifest,
    outdir: &Path,
    template: &ShapeSettings,
    jobs: usize,
    only: &[String],
    observer: &(dyn Fn(&Event) + Sync),
) -> Result<Vec<SubjectRun>, CohortError> {
    if let Some(id) = only
        .iter()
        .find(|id| !manifest.shapes.iter().any(|s| &s.id == *id))
    {
        return Err(CohortError::Setting(format!(
            "shape {id} is not in {} (check the id column)",
            manifest.path.display()
        )));
    }
    let chosen: Vec<&Shape> = manifest
        .shapes
        .iter()
        .filter(|s| only.is_empty() || only.contains(&s.id))
        .collect();
    let dir = outdir.join("shapes");
    std::fs::create_dir_all(&dir)
        .map_err(|e| file_err(&dir, format!("cannot create the collection folder: {e}")))?;
    let items: Vec<Item> = chosen
        .iter()
        .map(|s| Item {
            id: &s.id,
            dir: shape_dir(outdir, &s.id),
            inputs: vec![s.mesh.as_path()],
        })
        .collect();
    run_items(
        &items,
        outdir,
        &settings_text(template),
        jobs,
        &|dir| ShapeOutputs::in_folder(dir).is_finished(),
        &|i, dir| {
            let mut s = template.clone();
            s.mesh = chosen[i].mesh.clone();
            s.outdir = dir.to_path_buf();
            run_shape(&s, &mut |_| {})
                .map(|_| ())
                .map_err(|e| e.to_string())
        },
        observer,
    )
}

/// One row of a collection summary.
#[derive(Clone, Debug, Serialize)]
pub struct ShapeRow {
    /// Id.
    pub id: String,
    /// Label.
    pub label: String,
    /// `done`, `failed` or `missing`.
    pub status: String,
    /// Seconds of its run.
    pub seconds: f64,
    /// Its error, when it failed.
    pub error: Option<String>,
    /// The shape's kind (`triangle surface`, ...), when done.
    pub kind: Option<String>,
    /// Vertices (points), when done.
    pub vertices: Option<usize>,
    /// The manifest's other columns.
    pub extra: Vec<(String, String)>,
}

/// The collection summary (`shapes.json`).
#[derive(Clone, Debug, Serialize)]
pub struct ShapesSummary {
    /// The manifest, absolute.
    pub manifest: PathBuf,
    /// The collection folder, absolute.
    pub outdir: PathBuf,
    /// One row per shape, in manifest order.
    pub rows: Vec<ShapeRow>,
    /// What could not be written beside it (the collection tables of unfinished shapes).
    pub warnings: Vec<String>,
}

impl ShapesSummary {
    /// The rows not done.
    pub fn unfinished(&self) -> Vec<&ShapeRow> {
        self.rows.iter().filter(|r| r.status != "done").collect()
    }
}

/// The collection summary of `outdir` for `manifest`: writes `shapes.tsv` and
/// `shapes.json`, and, when every shape is done and holds a point sample of one size,
/// `labels.txt` and `points.npy` (`shapes × 3P`, rows in manifest order; the input of
/// `gp cv --model nn-gp`).
///
/// # Errors
/// [`CohortError::File`] when a file cannot be written or a point sample read.
pub fn summarize_shapes(
    manifest: &ShapeManifest,
    outdir: &Path,
) -> Result<ShapesSummary, CohortError> {
    let rows: Vec<ShapeRow> = manifest
        .shapes
        .iter()
        .map(|s| {
            let dir = shape_dir(outdir, &s.id);
            let out = ShapeOutputs::in_folder(&dir);
            let info = std::fs::read(&out.summary)
                .ok()
                .and_then(|b| serde_json::from_slice::<serde_json::Value>(&b).ok());
            let (status, seconds, error) = row_status(outdir, &s.id, out.is_finished(), &|| {
                info.as_ref()
                    .and_then(|v| v["seconds"].as_f64())
                    .unwrap_or(0.0)
            });
            let done = status == "done";
            ShapeRow {
                id: s.id.clone(),
                label: s.label.clone(),
                status: status.into(),
                seconds,
                error,
                kind: info
                    .as_ref()
                    .filter(|_| done)
                    .and_then(|v| v["kind"].as_str().map(str::to_string)),
                vertices: info
                    .as_ref()
                    .filter(|_| done)
                    .and_then(|v| v["vertices"].as_u64().map(|n| n as usize)),
                extra: s.extra.clone(),
            }
        })
        .collect();
    let mut summary = ShapesSummary {
        manifest: std::path::absolute(&manifest.path).unwrap_or_else(|_| manifest.path.clone()),
        outdir: std::path::absolute(outdir).unwrap_or_else(|_| outdir.to_path_buf()),
        rows,
        warnings: Vec::new(),
    };
    let mut tsv = String::from("id\tlabel\tstatus\tseconds\terror\tkind\tvertices");
    for c in &manifest.extra_columns {
        tsv.push('\t');
        tsv.push_str(c);
    }
    tsv.push('\n');
    for r in &summary.rows {
        let mut cells = vec![
            r.id.clone(),
            r.label.clone(),
            r.status.clone(),
            format!("{:.3}", r.seconds),
            r.error.clone().unwrap_or_default().replace('\t', " "),
            r.kind.clone().unwrap_or_default(),
            r.vertices.map(|n| n.to_string()).unwrap_or_default(),
        ];
        cells.extend(r.extra.iter().map(|(_, v)| v.clone()));
        tsv.push_str(&cells.join("\t"));
        tsv.push('\n');
    }
    let mut files: Vec<(PathBuf, Vec<u8>)> = vec![(outdir.join("shapes.tsv"), tsv.into_bytes())];
    if summary.unfinished().is_empty() {
        let mut clouds = Vec::new();
        let mut width = None;
        for s in &manifest.shapes {
            let p = ShapeOutputs::in_folder(&shape_dir(outdir, &s.id)).points;
            if !p.exists() {
                width = None;
                clouds.clear();
                break;
            }
            let m = read_matrix(&p)?;
            let row: Vec<f64> = (0..m.nrows())
                .flat_map(|i| (0..m.ncols()).map(move |j| (i, j)))
                .map(|(i, j)| m[(i, j)])
                .collect();
            if width.is_some_and(|w| w != row.len()) {
                return Err(file_err(
                    &p,
                    format!(
                        "{} points where the shapes before have {}; rerun every shape with one --points",
                        row.len() / 3,
                        width.unwrap_or(0) / 3
                    ),
                ));
            }
            width = Some(row.len());
            clouds.extend(row);
        }
        let labels: String = manifest
            .shapes
            .iter()
            .map(|s| format!("{}\n", s.label))
            .collect();
        files.push((outdir.join("labels.txt"), labels.into_bytes()));
        if let Some(w) = width {
            files.extend(spdeshape_io::table_files(
                &outdir.join("points.npy"),
                "points",
                w,
                clouds,
            )?);
        }
    } else {
        summary.warnings.push(format!(
            "{} shapes are not done: labels.txt and points.npy are written when all are",
            summary.unfinished().len()
        ));
    }
    let json = serde_json::to_vec_pretty(&summary)
        .map_err(|e| file_err(&outdir.join("shapes.json"), format!("cannot encode: {e}")))?;
    files.push((outdir.join("shapes.json"), json));
    spdeshape_io::write_all(&files)?;
    Ok(summary)
}

/// A feature of a shape for [`classify_shapes`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum ShapeFeature {
    /// SIWKS at the landmarks.
    Siwks,
    /// WKS at the landmarks.
    Wks,
    /// SIHKS at the landmarks.
    Sihks,
    /// The trivial baseline: the first [`BASELINE_EIGENVALUES`] non-null eigenvalues times
    /// the measure to the power `2/d` (area for a surface, volume`^{2/3}` for a volume),
    /// scale-invariant (the normalized ShapeDNA of Reuter et al. 2006); no landmarks.
    Eigenvalues,
}

spdeshape_names::named!(ShapeFeature, "feature" {
    ShapeFeature::Siwks => "siwks": "SIWKS at the first N landmarks (N by energies, made one vector by --mode)",
    ShapeFeature::Wks => "wks": "WKS at the first N landmarks",
    ShapeFeature::Sihks => "sihks": "SIHKS at the first N landmarks",
    ShapeFeature::Eigenvalues => "eigenvalues": "The trivial baseline: the first 10 non-null eigenvalues, scale-normalized (times area, or volume^(2/3)); no landmarks",
});

/// Eigenvalues of the [`ShapeFeature::Eigenvalues`] baseline.
pub const BASELINE_EIGENVALUES: usize = 10;

/// Which pairs of labels [`classify_shapes`] evaluates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Pairs {
    /// Every pair `(p, q)`, `p` before `q` in the label order, with the mean row.
    All,
    /// These pairs, by label: the first of each positive.
    These(Vec<(String, String)>),
}

/// Settings of [`classify_shapes`].
#[derive(Clone, Debug)]
pub struct ShapesClassifySettings {
    /// Features.
    pub features: Vec<ShapeFeature>,
    /// Landmark counts (0: every vertex, with `pca_axes`).
    pub landmarks: Vec<usize>,
    /// Classifiers.
    pub classifiers: Vec<ClassifierName>,
    /// The deep GPs of [`ClassifierName::Dgp`]: each variant (layers, inducing points,
    /// training) is its own classifier, so one call gives Table 8's architectures.
    pub gp: Vec<GpClassifier>,
    /// How a landmark matrix becomes a vector (`pca_axes`, the thesis's Table 6; `concat` is
    /// Tables 7-8's rows in selection order).
    pub mode: Mode,
    /// The protocol: k-fold CV, or the thesis's split with validation folds
    /// ([`CvParams::split`]).
    pub cv: CvParams,
    /// z-score features inside the folds (true).
    pub standardize: bool,
    /// Principal components fitted inside the folds.
    pub pca: Option<usize>,
    /// Hyperparameters by inner CV.
    pub tune: bool,
    /// The pairs.
    pub pairs: Pairs,
}

impl Default for ShapesClassifySettings {
    fn default() -> Self {
        ShapesClassifySettings {
            features: vec![ShapeFeature::Siwks],
            landmarks: vec![50, 100],
            classifiers: vec![ClassifierName::Svm],
            gp: vec![GpClassifier::default()],
            mode: Mode::PcaAxes,
            cv: CvParams::default(),
            standardize: true,
            pca: None,
            tune: false,
            pairs: Pairs::All,
        }
    }
}

/// The feature vectors of one done shape for every landmark count of `s`, of `feature`.
fn shape_vectors(
    dir: &Path,
    feature: ShapeFeature,
    counts: &[usize],
    mode: Mode,
) -> Result<Vec<Vec<f64>>, CohortError> {
    let out = ShapeOutputs::in_folder(dir);
    let summary: serde_json::Value = std::fs::read(&out.summary)
        .ok()
        .and_then(|b| serde_json::from_slice(&b).ok())
        .ok_or_else(|| file_err(&out.summary, "cannot be read; rerun the shape"))?;
    if summary["spectral"] == serde_json::Value::Bool(false) {
        return Err(file_err(
            &out.summary,
            format!(
                "the shape is a point cloud, without a spectrum: {} needs a mesh (classify point clouds with gp cv --model nn-gp on points.npy)",
                feature.name()
            ),
        ));
    }
    if feature == ShapeFeature::Eigenvalues {
        let base = out.spectrum.clone();
        let (spec, _) = spdeshape_spectrum::read_spectrum(&base, None)
            .map_err(|e| CohortError::Setting(e.to_string()))?;
        let dim = if summary["kind"] == "tetrahedral mesh" {
            3.0
        } else {
            2.0
        };
        let measure = summary["measure"].as_f64().unwrap_or(f64::NAN);
        let nonnull: Vec<f64> = spec
            .values
            .iter()
            .copied()
            .filter(|&l| l > 1e-8 * spec.values.last().copied().unwrap_or(1.0).abs())
            .collect();
        if nonnull.len() < BASELINE_EIGENVALUES || !(measure > 0.0) {
            return Err(file_err(
                &base,
                format!(
                    "holds {} non-null eigenvalues (measure {measure}); the baseline needs {BASELINE_EIGENVALUES}",
                    nonnull.len()
                ),
            ));
        }
        let scale = measure.powf(2.0 / dim);
        let v: Vec<f64> = nonnull[..BASELINE_EIGENVALUES]
            .iter()
            .map(|l| l * scale)
            .collect();
        return Ok(counts.iter().map(|_| v.clone()).collect());
    }
    let path = match feature {
        ShapeFeature::Siwks => &out.siwks,
        ShapeFeature::Wks => &out.wks,
        _ => &out.sihks,
    };
    let d = read_matrix(path)?;
    let lm = if counts.iter().any(|&n| n > 0) {
        spdeshape_pipeline::read_selection(&out.landmarks, d.nrows())?
    } else {
        Vec::new()
    };
    counts
        .iter()
        .map(|&n| {
            let rows: Vec<usize> = if n == 0 {
                (0..d.nrows()).collect()
            } else if lm.len() < n {
                return Err(file_err(
                    &out.landmarks,
                    format!(
                        "holds {} landmarks but {n} were asked for; ask for at most {} or rerun the shapes with more (shapes run -- --landmarks)",
                        lm.len(),
                        lm.len()
                    ),
                ));
            } else {
                lm[..n].to_vec()
            };
            let m = Mat::from_fn(rows.len(), d.ncols(), |i, j| d[(rows[i], j)]);
            spdeshape_learn::shape_feature(m.as_ref(), mode)
                .map_err(|e| file_err(path, e.to_string()))
        })
        .collect()
}

/// Classifies the collection in `dir` (a folder [`run_shapes`] and [`summarize_shapes`]
/// wrote): for every feature, landmark count and classifier, every pair of labels of
/// `s.pairs` as its own binary problem (the first label of a pair positive), evaluated by
/// `s.cv`, and with [`Pairs::All`] and more than one pair the mean row. Shapes not done are
/// left out and listed in the report. The rows have the columns of `cohort classify`'s.
///
/// # Errors
/// [`CohortError::Setting`] for no features, landmark counts or classifiers, a pair naming
/// an unknown label, a label with fewer than 2 done shapes, shapes whose feature vectors
/// differ in length (`concat` of all vertices of different meshes); unreadable files;
/// the classifiers' errors.
pub fn classify_shapes(
    dir: &Path,
    s: &ShapesClassifySettings,
) -> Result<ClassifyReport, CohortError> {
    if s.features.is_empty() || s.landmarks.is_empty() || s.classifiers.is_empty() {
        return Err(CohortError::Setting(
            "shapes classify needs at least one feature, landmark count and classifier".into(),
        ));
    }
    if s.classifiers.contains(&ClassifierName::Dgp) && s.gp.is_empty() {
        return Err(CohortError::Setting(
            "--classifier dgp needs at least one GP architecture (--layers)".into(),
        ));
    }
    let manifest_path = dir.join("shapes.json");
    let summary: serde_json::Value = std::fs::read(&manifest_path)
        .ok()
        .and_then(|b| serde_json::from_slice(&b).ok())
        .ok_or_else(|| {
            file_err(
                &manifest_path,
                "cannot be read: run `spdeshape shapes run` on the collection first",
            )
        })?;
    let rows = summary["rows"].as_array().cloned().unwrap_or_default();
    let mut done: Vec<(String, String)> = Vec::new();
    let mut excluded = Vec::new();
    for r in &rows {
        let id = r["id"].as_str().unwrap_or_default().to_string();
        let label = r["label"].as_str().unwrap_or_default().to_string();
        match r["status"].as_str() {
            Some("done") => done.push((id, label)),
            other => excluded.push((id, format!("status {}", other.unwrap_or("unknown")))),
        }
    }
    let mut labels: Vec<String> = Vec::new();
    for (_, l) in &done {
        if !labels.contains(l) {
            labels.push(l.clone());
        }
    }
    let pairs: Vec<(usize, usize)> = match &s.pairs {
        Pairs::All => (0..labels.len())
            .flat_map(|p| (p + 1..labels.len()).map(move |q| (p, q)))
            .collect(),
        Pairs::These(list) => list
            .iter()
            .map(|(a, b)| {
                let find = |l: &str| {
                    labels.iter().position(|x| x == l).ok_or_else(|| {
                        CohortError::Setting(format!(
                            "label {l} of the pair {a}:{b} has no done shape (labels: {})",
                            labels.join(", ")
                        ))
                    })
                };
                Ok((find(a)?, find(b)?))
            })
            .collect::<Result<_, CohortError>>()?,
    };
    if pairs.is_empty() {
        return Err(CohortError::Setting(format!(
            "the collection's done shapes have {} label(s); classification needs two",
            labels.len()
        )));
    }
    let class: Vec<usize> = done
        .iter()
        .map(|(_, l)| labels.iter().position(|x| x == l).unwrap_or(0))
        .collect();
    let mut out_rows = Vec::new();
    for &feature in &s.features {
        let counts: Vec<usize> = if feature == ShapeFeature::Eigenvalues {
            vec![0]
        } else {
            s.landmarks.clone()
        };
        let per_shape: Vec<Vec<Vec<f64>>> = done
            .iter()
            .map(|(id, _)| shape_vectors(&shape_dir(dir, id), feature, &counts, s.mode))
            .collect::<Result<_, _>>()?;
        for (k, &n_lm) in counts.iter().enumerate() {
            let len = per_shape[0][k].len();
            if let Some(i) = per_shape.iter().position(|v| v[k].len() != len) {
                return Err(CohortError::Setting(format!(
                    "shape {} has {} {} features at {n_lm} landmarks, shape {} has {len} (with 0 landmarks, use --mode pca_axes for meshes of different sizes)",
                    done[i].0,
                    per_shape[i][k].len(),
                    feature.name(),
                    done[0].0
                )));
            }
            let x = Mat::from_fn(done.len(), len, |i, j| per_shape[i][k][j]);
            let learners = s.classifiers.iter().flat_map(|&name| match name {
                ClassifierName::Dgp => s.gp.iter().map(|g| name.learner(g)).collect::<Vec<_>>(),
                _ => vec![name.learner(&GpClassifier::default())],
            });
            for learner in learners {
                // A GP classifier standardizes its own inputs (docs/math.md §14.6).
                let own = matches!(learner, spdeshape_learn::Learner::Estimator(_));
                let recipe = Recipe {
                    covariates: 0,
                    grouped: None,
                    standardize: s.standardize && !own,
                    pca: s.pca,
                    classifier: learner,
                    tune: s.tune.then(Tune::default),
                };
                let first = out_rows.len();
                let mut reports = Vec::new();
                for &(p, q) in &pairs {
                    let idx: Vec<usize> = (0..done.len())
                        .filter(|&i| class[i] == p || class[i] == q)
                        .collect();
                    let y: Vec<bool> = idx.iter().map(|&i| class[i] == p).collect();
                    let xs = Mat::from_fn(idx.len(), len, |i, j| x[(idx[i], j)]);
                    let report = cross_validate(xs.as_ref(), &y, &recipe, &s.cv).map_err(|e| {
                        CohortError::Setting(format!(
                            "{} {}-{} at {n_lm} landmarks: {e}",
                            feature.name(),
                            labels[p],
                            labels[q]
                        ))
                    })?;
                    let pr = PairReport {
                        positive: p,
                        negative: q,
                        report,
                    };
                    out_rows.push(ResultRow::of_pair(
                        feature.name(),
                        n_lm,
                        len,
                        &class,
                        &pr,
                        (&labels[p], &labels[q]),
                    ));
                    reports.push(pr);
                }
                if s.pairs == Pairs::All && reports.len() > 1 {
                    let m = reports.len() as f64;
                    let avg = |f: &dyn Fn(&Metrics) -> f64| {
                        reports.iter().map(|r| f(&r.report.mean)).sum::<f64>() / m
                    };
                    let mean = Metrics {
                        acc: avg(&|x| x.acc),
                        sen: avg(&|x| x.sen),
                        spe: avg(&|x| x.spe),
                        auc: avg(&|x| x.auc),
                        recall: (0..2).map(|c| avg(&|x| x.recall[c])).collect(),
                    };
                    let row = ResultRow::mean_of(
                        &out_rows[first..],
                        &mean,
                        done.len(),
                        &recipe.describe(),
                    );
                    out_rows.push(row);
                }
            }
        }
    }
    let mut settings = serde_json::json!({
        "protocol": if s.cv.validation_folds > 0 { "split" } else { "k-fold" },
        "folds": s.cv.folds, "validation_folds": s.cv.validation_folds,
        "repeats": s.cv.repeats, "seed": s.cv.seed, "stratified": s.cv.stratified,
        "mode": s.mode.name(), "standardize": s.standardize, "pca": s.pca, "tune": s.tune,
        "labels": labels,
        "positive_class": "the first label of each pair; SEN is its recall, SPE the other label's",
        "baseline": format!("eigenvalues: the first {BASELINE_EIGENVALUES} non-null eigenvalues times area (surfaces) or volume^(2/3)"),
        "split_rule": "with validation folds: fold f tests, the next validation_folds folds validate (early stopping of GP training; other classifiers leave them out), the rest train",
    });
    if s.classifiers.contains(&ClassifierName::Dgp) {
        settings["gp"] = serde_json::to_value(&s.gp)
            .map_err(|e| CohortError::Setting(format!("the GP settings: {e}")))?;
    }
    Ok(ClassifyReport {
        rows: out_rows,
        excluded,
        settings,
    })
}
