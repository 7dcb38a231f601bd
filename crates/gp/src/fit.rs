//! Whole tasks on feature tables: a trained model with its input standardization and class
//! names (what `spdeshape gp train` writes and `gp predict` reads), and the GP classifier as
//! an estimator of the common cross-validation (`gp cv`, `cohort classify --classifier dgp`).

use faer::{Mat, MatRef};
use spdeshape_learn::{Estimator, LearnError, Predictor};

use crate::model::{
    DeepGp, ModelFile, ModelSpec, Prediction, Targets, Task, TrainOptions, Validation,
};
use crate::nn::{Network, NetworkFile, NetworkSpec, NnGp};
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
    pub network: Option<(NetworkSpec, Network)>,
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
        Self::fit_with(spec, x, d, y, labels, standardize, training, None, progress)
    }

    /// [`Trained::fit`] stopped early on `validation` (its rows standardized as the
    /// training rows), as [`DeepGp::train_with`].
    #[allow(clippy::too_many_arguments)]
    pub fn fit_with(
        spec: ModelSpec,
        x: &[f64],
        d: usize,
        y: &Targets,
        labels: Vec<String>,
        standardize: bool,
        training: &TrainOptions,
        validation: Option<Validation<'_>>,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<Self, GpError> {
        let st = standardize.then(|| Standardize::fit(x, d));
        let xs = match &st {
            Some(s) => s.apply(x),
            None => x.to_vec(),
        };
        let vxs = match (&st, validation) {
            (Some(s), Some(v)) => Some(s.apply(v.x)),
            _ => None,
        };
        let validation = validation.map(|v| Validation {
            x: vxs.as_deref().unwrap_or(v.x),
            y: v.y,
        });
        let mut model = DeepGp::build(spec, &xs, d)?;
        let history = model.train_with(&xs, y, training, validation, progress)?;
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
        Self::fit_clouds_with(spec, net, clouds, y, labels, training, None, progress)
    }

    /// [`Trained::fit_clouds`] stopped early on validation clouds, as [`NnGp::train_with`].
    #[allow(clippy::too_many_arguments)]
    pub fn fit_clouds_with(
        spec: ModelSpec,
        net: NetworkSpec,
        clouds: &[f64],
        y: &[usize],
        labels: Vec<String>,
        training: &TrainOptions,
        validation: Option<Validation<'_>>,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<Self, GpError> {
        let mut model = NnGp::build(spec, clouds, net)?;
        let mut seconds = Vec::with_capacity(training.epochs);
        let mut last = std::time::Instant::now();
        let elbo = model
            .train_with(clouds, y, training, validation, &mut |e, v| {
                seconds.push(last.elapsed().as_secs_f64());
                last = std::time::Instant::now();
                progress(e, v);
            })?
            .elbo;
        let (net_params, _, gp) = model.into_parts();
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
                Some((spec, net)) => Some(net.to_file(spec)?),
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
                Some((nf.spec, Network::from_file(nf)?))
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

/// The classes of text labels: the distinct names sorted (numerically when every one is a
/// number, as `1, 2, 10`), and each label's class index. `gp train`, `gp cv` and Python's GP
/// functions order classes this way, so class `k` means the same everywhere.
pub fn class_indices(labels: &[String]) -> (Vec<String>, Vec<usize>) {
    let mut names: Vec<String> = labels.to_vec();
    names.sort();
    names.dedup();
    if names.iter().all(|s| s.parse::<f64>().is_ok()) {
        names.sort_by(|a, b| {
            a.parse::<f64>()
                .unwrap_or(0.0)
                .total_cmp(&b.parse::<f64>().unwrap_or(0.0))
        });
    }
    let y = labels
        .iter()
        .map(|l| names.iter().position(|n| n == l).unwrap_or(0))
        .collect();
    (names, y)
}

/// A deep-GP classifier (or, with `network`, an NN + GP one) as an [`Estimator`], so that it
/// goes through the same cross-validation, metrics and reports as the SVM and AdaBoost
/// (`spdeshape_learn::cross_validate_classes`). Each fit builds the model of `spec` for the
/// classes it is given, on standardized training rows (not with `network`), trains with
/// `training` (its seed offset by the fit's seed), and scores rows by the predicted class
/// probabilities (`n by classes`; with two, the decision value is `p₀ − p₁`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GpClassifier {
    /// The architecture; its task's class count is set by each fit.
    pub spec: ModelSpec,
    /// Training settings.
    pub training: TrainOptions,
    /// Standardize features on the training rows (true; not with `network`).
    pub standardize: bool,
    /// NN + GP: rows are clouds and each fit trains this network with the GP layers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub network: Option<NetworkSpec>,
    /// Samples through the layers at prediction (docs/math.md §9.1: 100).
    pub predict_samples: usize,
    /// Likelihood draws per sample at prediction (16, the DKL example's test value).
    pub predict_likelihood_samples: usize,
}

impl Default for GpClassifier {
    /// One GAC layer (the thesis's 1GAC) of 50 inducing points, softmax with 10 likelihood
    /// draws in training, [`TrainOptions::default`], as [`GpClassifier::new`].
    fn default() -> Self {
        let spec = ModelSpec {
            layers: vec![crate::model::LayerSpec {
                kernel: crate::KernelName::Gac,
                width: None,
            }],
            inducing: 50,
            task: Task::Classification {
                classes: 2,
                likelihood_samples: 10,
            },
            seed: 0,
        };
        GpClassifier::new(spec, TrainOptions::default())
    }
}

impl GpClassifier {
    /// A classifier of architecture `spec` trained with `training`, standardized inputs, 100
    /// prediction samples of 16 likelihood draws each.
    pub fn new(spec: ModelSpec, training: TrainOptions) -> Self {
        Self {
            spec,
            training,
            standardize: true,
            network: None,
            predict_samples: 100,
            predict_likelihood_samples: 16,
        }
    }

    fn fit_rows(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
        validation: Option<(MatRef<'_, f64>, &[usize])>,
    ) -> Result<FittedGp, GpError> {
        let (n, d) = (x.nrows(), x.ncols());
        let flat = |m: MatRef<'_, f64>| -> Vec<f64> {
            (0..m.nrows())
                .flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)]))
                .collect()
        };
        let rows = flat(x);
        debug_assert_eq!(rows.len(), n * d);
        let vrows = validation.map(|(vx, _)| flat(vx));
        let validation = validation.map(|(_, vy)| Validation {
            x: vrows.as_deref().unwrap_or(&[]),
            y: vy,
        });
        if let Some(v) = validation {
            if v.x.len() != v.y.len() * d || v.y.iter().any(|&c| c >= classes) {
                return Err(GpError::Parameter(format!(
                    "{} validation values for {} rows of {d} features of {classes} classes",
                    v.x.len(),
                    v.y.len()
                )));
            }
        }
        let validation = validation.filter(|v| !v.y.is_empty());
        let likelihood_samples = match self.spec.task {
            Task::Classification {
                likelihood_samples, ..
            } => likelihood_samples,
            Task::Regression { .. } => {
                return Err(GpError::Parameter(
                    "a GP classifier needs a classification model (a softmax likelihood)".into(),
                ))
            }
        };
        let spec = ModelSpec {
            task: Task::Classification {
                classes,
                likelihood_samples,
            },
            ..self.spec.clone()
        };
        let mut opts = self.training.clone();
        opts.seed = self.training.seed.wrapping_add(seed);
        let labels: Vec<String> = (0..classes).map(|c| c.to_string()).collect();
        let trained = match self.network {
            Some(net) => {
                if d != 3 * net.points {
                    return Err(GpError::Parameter(format!(
                        "rows of {d} values are not clouds of {} points (3 × points values each)",
                        net.points
                    )));
                }
                Trained::fit_clouds_with(
                    spec,
                    net,
                    &rows,
                    y,
                    labels,
                    &opts,
                    validation,
                    &mut |_, _| {},
                )?
            }
            None => Trained::fit_with(
                spec,
                &rows,
                d,
                &Targets::Classes(y),
                labels,
                self.standardize,
                &opts,
                validation,
                &mut |_, _| {},
            )?,
        };
        Ok(FittedGp {
            trained,
            samples: self.predict_samples,
            likelihood_samples: self.predict_likelihood_samples,
            seed: opts.seed,
            describe: self.describe(),
        })
    }
}

impl Estimator for GpClassifier {
    fn describe(&self) -> String {
        let layers = crate::model::format_layers(&self.spec.layers);
        let mut s = match self.network {
            Some(n) => format!(
                "nn-gp({} {}x{} features, layers {})",
                spdeshape_names::Named::name(n.kind),
                n.hidden,
                n.features,
                layers
            ),
            None => format!("dgp(layers {layers})"),
        };
        s.push_str(&format!(
            ", {} inducing, {} epochs",
            self.spec.inducing, self.training.epochs
        ));
        if self.standardize && self.network.is_none() {
            s = format!("standardize + {s}");
        }
        s
    }

    fn fit(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
    ) -> Result<Box<dyn Predictor>, LearnError> {
        Ok(Box::new(
            self.fit_rows(x, y, classes, seed, None)
                .map_err(|e| LearnError::Model(e.to_string()))?,
        ))
    }

    /// Trained on `x`, stopped early on the validation rows `vx` (the epoch of the best
    /// validation score kept, [`TrainOptions::patience`]).
    fn fit_validated(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
        vx: MatRef<'_, f64>,
        vy: &[usize],
    ) -> Result<Box<dyn Predictor>, LearnError> {
        Ok(Box::new(
            self.fit_rows(x, y, classes, seed, Some((vx, vy)))
                .map_err(|e| LearnError::Model(e.to_string()))?,
        ))
    }
}

/// A fitted [`GpClassifier`].
struct FittedGp {
    trained: Trained,
    samples: usize,
    likelihood_samples: usize,
    seed: u64,
    describe: String,
}

impl std::fmt::Debug for FittedGp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FittedGp")
            .field("model", &self.describe)
            .finish_non_exhaustive()
    }
}

impl Predictor for FittedGp {
    fn scores(&self, x: MatRef<'_, f64>) -> Result<Mat<f64>, LearnError> {
        let (n, d) = (x.nrows(), x.ncols());
        let rows: Vec<f64> = (0..n)
            .flat_map(|i| (0..d).map(move |j| x[(i, j)]))
            .collect();
        let pred = self
            .trained
            .predict(&rows, self.samples, self.likelihood_samples, self.seed)
            .map_err(|e| LearnError::Model(e.to_string()))?;
        let Prediction::Classes { probs, .. } = pred else {
            return Err(LearnError::Model(
                "a GP classifier predicted real values".into(),
            ));
        };
        let c = self.trained.labels.len();
        Ok(Mat::from_fn(n, c, |i, j| probs[i * c + j]))
    }

    fn describe(&self) -> String {
        self.describe.clone()
    }
}
