//! Whole tasks on feature tables: a trained model with its input standardization and class
//! names (what `spdeshape gp train` writes and `gp predict` reads), and k-fold
//! cross-validation with pooled confusion matrices (`gp cv`).

use crate::model::{DeepGp, ModelFile, ModelSpec, Prediction, Targets, Task, TrainOptions};
use crate::nn::{NetworkFile, NetworkSpec, NnGp, PointNet};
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
    /// The model (on standardized inputs when `standardize` is set, on the network's
    /// features when `network` is).
    pub model: DeepGp,
    /// NN + GP: the point network before the GP layers and its shape (inputs are then clouds,
    /// `3P` values per row).
    pub network: Option<(NetworkSpec, PointNet)>,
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
    /// NN + GP: the point network.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub network: Option<NetworkFile>,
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
            network: None,
            standardize: st,
            labels,
            training: training.clone(),
            elbo: history.elbo,
            seconds: history.seconds,
        })
    }

    /// Trains an NN + GP classifier (the point network `net`, then the GP layers of `spec`)
    /// on `n` clouds of `net.points` points (`n × 3P` values) with classes `y`, jointly as
    /// [`NnGp::train`] does. `progress(epoch, elbo)` after each epoch.
    #[allow(clippy::too_many_arguments)]
    pub fn fit_clouds(
        spec: ModelSpec,
        net: NetworkSpec,
        clouds: &[f64],
        y: &[usize],
        labels: Vec<String>,
        training: &TrainOptions,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<Self, GpError> {
        let mut model = NnGp::build(spec, clouds, net.points, net.hidden, net.features)?;
        let mut seconds = Vec::with_capacity(training.epochs);
        let mut last = std::time::Instant::now();
        let elbo = model.train(clouds, y, training, &mut |e, v| {
            seconds.push(last.elapsed().as_secs_f64());
            last = std::time::Instant::now();
            progress(e, v);
        })?;
        let (net_params, gp, _) = model.into_parts();
        Ok(Self {
            model: gp,
            network: Some((net, net_params)),
            standardize: None,
            labels,
            training: training.clone(),
            elbo,
            seconds,
        })
    }

    /// Values per input row: the model's features, or `3P` for an NN + GP model's clouds.
    pub fn input_dim(&self) -> usize {
        match &self.network {
            Some((spec, _)) => 3 * spec.points,
            None => self.model.input_dim(),
        }
    }

    /// Predictions at `n × d` rows (standardized as in training), or at `n` clouds of an
    /// NN + GP model.
    pub fn predict(
        &self,
        x: &[f64],
        samples: usize,
        likelihood_samples: usize,
        seed: u64,
    ) -> Result<Prediction, GpError> {
        if let Some((spec, net)) = &self.network {
            let f = net.features_of(x, spec.points)?;
            return self.model.predict(&f, samples, likelihood_samples, seed);
        }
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
            network: match &self.network {
                Some((spec, net)) => Some(net.to_file(spec.points)?),
                None => None,
            },
        })
    }

    /// From file contents.
    pub fn from_file(file: &TrainedFile) -> Result<Self, GpError> {
        let model = DeepGp::from_file(&file.model)?;
        let network = match &file.network {
            Some(nf) => {
                if nf.spec.features != model.input_dim() {
                    return Err(GpError::Model(format!(
                        "the network gives {} features but the GP layers take {}",
                        nf.spec.features,
                        model.input_dim()
                    )));
                }
                if file.standardize.is_some() {
                    return Err(GpError::Model(
                        "an NN + GP model has no input standardization".into(),
                    ));
                }
                Some((nf.spec, PointNet::from_file(nf)?))
            }
            None => None,
        };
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
            network,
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
    /// Standardize features on each training split (not with `network`).
    pub standardize: bool,
    /// NN + GP: rows are clouds and each fold trains this network with the GP layers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub network: Option<NetworkSpec>,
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
            network: None,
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
    if let Some(net) = settings.network {
        if d != 3 * net.points {
            return Err(GpError::Parameter(format!(
                "rows of {d} values are not clouds of {} points (3 × points values each)",
                net.points
            )));
        }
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
            let trained = match settings.network {
                Some(net) => Trained::fit_clouds(
                    spec.clone(),
                    net,
                    &rows(&tr),
                    &ytr,
                    labels.to_vec(),
                    &opts,
                    &mut |_, _| {},
                )?,
                None => Trained::fit(
                    spec.clone(),
                    &rows(&tr),
                    d,
                    &Targets::Classes(&ytr),
                    labels.to_vec(),
                    settings.standardize,
                    &opts,
                    &mut |_, _| {},
                )?,
            };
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
