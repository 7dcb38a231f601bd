//! Whole tasks on feature tables: a trained model with its input standardization and class
//! names (what `spdeshape gp train` writes and `gp predict` reads), and k-fold
//! cross-validation with pooled confusion matrices (`gp cv`).

use crate::model::{DeepGp, ModelFile, ModelSpec, Prediction, Targets, Task, TrainOptions};
use crate::GpError;
use serde::{Deserialize, Serialize};

/// Per-feature standardization `x ↦ (x − mean) / scale`, fitted on training rows. A constant
/// feature gets the scale 1 (it stays constant, at 0).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Standardize {
    /// Column means.
    pub mean: Vec<f64>,
    /// Column standard deviations (population), 1 where a column is constant.
    pub scale: Vec<f64>,
}

impl Standardize {
    /// Fits to the `n × d` row-major `x`.
    pub fn fit(x: &[f64], d: usize) -> Self {
        let n = x.len().checked_div(d).unwrap_or(0);
        let mut mean = vec![0.0; d];
        let mut scale = vec![0.0; d];
        for j in 0..d {
            mean[j] = (0..n).map(|i| x[i * d + j]).sum::<f64>() / n.max(1) as f64;
            let var = (0..n)
                .map(|i| (x[i * d + j] - mean[j]).powi(2))
                .sum::<f64>()
                / n.max(1) as f64;
            scale[j] = if var > 0.0 && var.is_finite() {
                var.sqrt()
            } else {
                1.0
            };
        }
        Self { mean, scale }
    }

    /// Applies to `n × d` rows.
    pub fn apply(&self, x: &[f64]) -> Vec<f64> {
        let d = self.mean.len();
        x.iter()
            .enumerate()
            .map(|(k, v)| (v - self.mean[k % d]) / self.scale[k % d])
            .collect()
    }
}

/// A trained model, its preprocessing and the names of its classes.
pub struct Trained {
    /// The model (on standardized inputs when `standardize` is set).
    pub model: DeepGp,
    /// Input standardization fitted on the training rows.
    pub standardize: Option<Standardize>,
    /// Class names in class order (classification), empty for regression.
    pub labels: Vec<String>,
    /// The training settings used.
    pub training: TrainOptions,
    /// ELBO per row after each epoch.
    pub elbo: Vec<f64>,
    /// Wall-clock seconds of each epoch.
    pub seconds: Vec<f64>,
}

/// The file of a [`Trained`] model (JSON).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TrainedFile {
    /// The model.
    #[serde(flatten)]
    pub model: ModelFile,
    /// Input standardization.
    #[serde(default)]
    pub standardize: Option<Standardize>,
    /// Class names.
    #[serde(default)]
    pub labels: Vec<String>,
    /// Training settings.
    pub training: TrainOptions,
    /// ELBO per row after each epoch.
    #[serde(default)]
    pub elbo: Vec<f64>,
}

impl Trained {
    /// Trains a model of architecture `spec` on `n × d` rows `x` with targets `y`.
    /// `progress(epoch, elbo)` after each epoch.
    #[allow(clippy::too_many_arguments)]
    pub fn fit(
        spec: ModelSpec,
        x: &[f64],
        d: usize,
        y: &Targets,
        labels: Vec<String>,
        standardize: bool,
        training: &TrainOptions,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<Self, GpError> {
        let st = standardize.then(|| Standardize::fit(x, d));
        let xs = match &st {
            Some(s) => s.apply(x),
            None => x.to_vec(),
        };
        let mut model = DeepGp::build(spec, &xs, d)?;
        let history = model.train(&xs, y, training, progress)?;
        Ok(Self {
            model,
            standardize: st,
            labels,
            training: training.clone(),
            elbo: history.elbo,
            seconds: history.seconds,
        })
    }

    /// Predictions at `n × d` rows (standardized as in training).
    pub fn predict(
        &self,
        x: &[f64],
        samples: usize,
        likelihood_samples: usize,
        seed: u64,
    ) -> Result<Prediction, GpError> {
        let d = self.model.input_dim();
        if d == 0 || x.len() % d != 0 {
            return Err(GpError::Parameter(format!(
                "the model takes {d} features per row, but {} values do not make such rows",
                x.len()
            )));
        }
        let xs = match &self.standardize {
            Some(s) => s.apply(x),
            None => x.to_vec(),
        };
        self.model.predict(&xs, samples, likelihood_samples, seed)
    }

    /// The file contents.
    pub fn to_file(&self) -> Result<TrainedFile, GpError> {
        Ok(TrainedFile {
            model: self.model.to_file()?,
            standardize: self.standardize.clone(),
            labels: self.labels.clone(),
            training: self.training.clone(),
            elbo: self.elbo.clone(),
        })
    }

    /// From file contents.
    pub fn from_file(file: &TrainedFile) -> Result<Self, GpError> {
        let model = DeepGp::from_file(&file.model)?;
        if let Some(s) = &file.standardize {
            if s.mean.len() != model.input_dim() || s.scale.len() != model.input_dim() {
                return Err(GpError::Model(format!(
                    "the standardization has {} means and {} scales for {} features",
                    s.mean.len(),
                    s.scale.len(),
                    model.input_dim()
                )));
            }
        }
        if let Task::Classification { classes, .. } = model.spec().task {
            if file.labels.len() != classes {
                return Err(GpError::Model(format!(
                    "{} class names for {classes} classes",
                    file.labels.len()
                )));
            }
        }
        Ok(Self {
            model,
            standardize: file.standardize.clone(),
            labels: file.labels.clone(),
            training: file.training.clone(),
            elbo: file.elbo.clone(),
            seconds: Vec::new(),
        })
    }
}

/// Cross-validation settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CvSettings {
    /// Folds (10).
    pub folds: usize,
    /// Repetitions; repetition `r` uses the fold seed `seed + r` (1).
    pub repeats: usize,
    /// Fold seed (0).
    pub seed: u64,
    /// Stratified folds (true).
    pub stratified: bool,
    /// Samples through the layers at prediction (SPEC §9.1: 100).
    pub predict_samples: usize,
    /// Likelihood draws per sample at prediction (16, the DKL example's test value).
    pub predict_likelihood_samples: usize,
    /// Standardize features on each training split.
    pub standardize: bool,
}

impl Default for CvSettings {
    fn default() -> Self {
        Self {
            folds: 10,
            repeats: 1,
            seed: 0,
            stratified: true,
            predict_samples: 100,
            predict_likelihood_samples: 16,
            standardize: true,
        }
    }
}

/// What cross-validation of a classifier measured.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CvReport {
    /// Class names in class order.
    pub labels: Vec<String>,
    /// The settings.
    pub settings: CvSettings,
    /// Accuracy of each repetition (predictions pooled over its folds).
    pub accuracy: Vec<f64>,
    /// Mean of `accuracy`.
    pub mean: f64,
    /// Sample standard deviation of `accuracy` (0 for one repetition).
    pub std: f64,
    /// Confusion matrix pooled over every fold and repetition: `confusion[true][predicted]`.
    pub confusion: Vec<Vec<usize>>,
    /// Recall of each class from `confusion` (for two classes: sensitivity and specificity).
    pub recall: Vec<f64>,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// k-fold cross-validation of a classifier of architecture `spec` on `n × d` rows with
/// labels `y` (`0..classes`). Folds from [`spdeshape_learn::cv::stratified_folds_classes`];
/// each fold trains with `training` (its seed offset by the fold) on standardized training
/// rows. `progress(done, total)` after each fold.
#[allow(clippy::too_many_arguments)]
pub fn cross_validate(
    spec: &ModelSpec,
    x: &[f64],
    d: usize,
    y: &[usize],
    labels: &[String],
    training: &TrainOptions,
    settings: &CvSettings,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<CvReport, GpError> {
    let start = std::time::Instant::now();
    let c = labels.len();
    if !matches!(spec.task, Task::Classification { classes, .. } if classes == c) {
        return Err(GpError::Parameter(format!(
            "cross-validation needs a classification model of {c} classes"
        )));
    }
    let n = y.len();
    if d == 0 || x.len() != n * d {
        return Err(GpError::Parameter(format!(
            "{} feature values for {n} labelled rows of {d} features",
            x.len()
        )));
    }
    let mut confusion = vec![vec![0usize; c]; c];
    let mut accuracy = Vec::new();
    let total = settings.folds * settings.repeats;
    let mut done = 0;
    for r in 0..settings.repeats {
        let folds = spdeshape_learn::cv::stratified_folds_classes(
            y,
            settings.folds,
            settings.stratified,
            settings.seed + r as u64,
        )
        .map_err(|e| GpError::Parameter(e.to_string()))?;
        let mut correct = 0usize;
        for f in 0..settings.folds {
            let tr: Vec<usize> = (0..n).filter(|&i| folds[i] != f).collect();
            let te: Vec<usize> = (0..n).filter(|&i| folds[i] == f).collect();
            let rows = |idx: &[usize]| -> Vec<f64> {
                idx.iter()
                    .flat_map(|&i| x[i * d..(i + 1) * d].to_vec())
                    .collect()
            };
            let ytr: Vec<usize> = tr.iter().map(|&i| y[i]).collect();
            let mut opts = training.clone();
            opts.seed = training.seed.wrapping_add((r * settings.folds + f) as u64);
            let trained = Trained::fit(
                spec.clone(),
                &rows(&tr),
                d,
                &Targets::Classes(&ytr),
                labels.to_vec(),
                settings.standardize,
                &opts,
                &mut |_, _| {},
            )?;
            let Prediction::Classes { labels: pred, .. } = trained.predict(
                &rows(&te),
                settings.predict_samples,
                settings.predict_likelihood_samples,
                opts.seed,
            )?
            else {
                return Err(GpError::Parameter(
                    "cross-validation needs a classification model".into(),
                ));
            };
            for (k, &i) in te.iter().enumerate() {
                confusion[y[i]][pred[k]] += 1;
                correct += usize::from(y[i] == pred[k]);
            }
            done += 1;
            progress(done, total);
        }
        accuracy.push(correct as f64 / n as f64);
    }
    let mean = accuracy.iter().sum::<f64>() / accuracy.len().max(1) as f64;
    let std = if accuracy.len() > 1 {
        (accuracy.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / (accuracy.len() - 1) as f64)
            .sqrt()
    } else {
        0.0
    };
    let recall = confusion
        .iter()
        .enumerate()
        .map(|(t, row)| {
            let s: usize = row.iter().sum();
            if s == 0 {
                f64::NAN
            } else {
                row[t] as f64 / s as f64
            }
        })
        .collect();
    Ok(CvReport {
        labels: labels.to_vec(),
        settings: settings.clone(),
        accuracy,
        mean,
        std,
        confusion,
        recall,
        seconds: start.elapsed().as_secs_f64(),
    })
}
