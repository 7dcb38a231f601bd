//! Deep GPs by doubly stochastic variational inference (Salimbeni & Deisenroth 2017; docs/math.md §14.5;
//! docs/math.md §14.5). One layer is the sparse variational GP.
//!
//! For a minibatch `B` of the `N` training rows and `S` samples, every row is pushed through
//! the inner layers by reparameterized draws `f̂ˡ = μ̃ˡ(f̂ˡ⁻¹) + εˡ ⊙ √σ̃²ˡ(f̂ˡ⁻¹)`, and the last
//! layer's marginals enter the likelihood's expectation:
//!
//! ```text
//! ELBO ≈ (N/|B|) (1/S) Σ_s Σ_{i∈B} E_{q(f_i^L)}[log p(y_i | f_i^L)] − Σ_l KL[q(Vˡ) ‖ N(0, I)]
//! ```
//!
//! Inner layers have the identity mean when their widths agree and otherwise the fixed
//! projection onto the top principal directions of their training inputs (uncentred SVD, as
//! Salimbeni's code; with more outputs than inputs, the identity padded with zeros); the last
//! layer has the zero mean. Inducing inputs start at k-means centres of the training inputs and
//! are projected the same way layer by layer. Inner `S` starts at 1e-5·I, the last at I.

use crate::kernel::{median_distance, Kernel, KernelName};
use crate::layer::{Layer, Mean};
use crate::likelihood::{normal, one_hot, Likelihood};
use crate::param::{restore, store, Adam, Named, StoredParam};
use crate::{kmeans::kmeans, GpError};
use candle_core::{DType, Device, Tensor, Var};
use faer::Mat;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The most samples through the layers per row (training or prediction): each multiplies the
/// rows every layer works on.
pub const MAX_SAMPLES: usize = 10_000;

/// One layer of an architecture: its kernel and, for inner layers, its width.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct LayerSpec {
    /// The covariance function.
    pub kernel: KernelName,
    /// Output width; `None` for the last layer (one output per class, or one for regression)
    /// and, for inner layers, `min(30, input width)` (Salimbeni's default).
    pub width: Option<usize>,
}

impl std::fmt::Display for LayerSpec {
    /// As [`parse_layers`] reads it: `kernel` or `kernel:width`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.width {
            Some(w) => write!(f, "{}:{w}", self.kernel),
            None => write!(f, "{}", self.kernel),
        }
    }
}

/// The text [`parse_layers`] reads for `layers`, e.g. `gac:10,rbf`.
pub fn format_layers(layers: &[LayerSpec]) -> String {
    let v: Vec<String> = layers.iter().map(|l| l.to_string()).collect();
    v.join(",")
}

/// Parses an architecture such as `gac:10,rbf` (the thesis's 1GAC(10)+1RBF): comma-separated
/// layers from the input to the output, each `kernel` or `kernel:width`.
pub fn parse_layers(s: &str) -> Result<Vec<LayerSpec>, GpError> {
    let mut out = Vec::new();
    for (i, item) in s.split(',').enumerate() {
        let item = item.trim();
        let (name, width) = match item.split_once(':') {
            Some((n, w)) => {
                let w: usize = w.trim().parse().ok().filter(|&w| w > 0).ok_or_else(|| {
                    GpError::Parameter(format!(
                        "layer {} of `{s}`: the width `{w}` is not a positive integer",
                        i + 1
                    ))
                })?;
                (n.trim(), Some(w))
            }
            None => (item, None),
        };
        let kernel = KernelName::parse(name).ok_or_else(|| {
            GpError::Parameter(format!(
                "layer {} of `{s}`: unknown kernel `{name}` (rbf, matern12, matern32, matern52, gac, gac-kmeans, gac-plain, sm, sm1 to sm{})",
                i + 1,
                crate::kernel::MAX_SM_COMPONENTS
            ))
        })?;
        out.push(LayerSpec { kernel, width });
    }
    Ok(out)
}

/// What the model predicts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Task {
    /// Real targets with `outputs` columns and a Gaussian likelihood.
    Regression {
        /// Number of target columns.
        outputs: usize,
        /// Initial noise variance.
        noise: f64,
    },
    /// Labels `0..classes` with the Monte-Carlo softmax likelihood.
    Classification {
        /// Number of classes.
        classes: usize,
        /// Likelihood draws per expectation in training (GPyTorch's default 10).
        likelihood_samples: usize,
    },
}

/// A deep GP's architecture and initialization.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelSpec {
    /// Layers from the input to the output.
    pub layers: Vec<LayerSpec>,
    /// Inducing points per layer (docs/math.md §14.5: 50 in Table 7, 64 in Table 9).
    pub inducing: usize,
    /// The task and its likelihood.
    pub task: Task,
    /// Seed of k-means and of the mixing weights.
    pub seed: u64,
}

/// Training targets.
#[derive(Clone, Debug)]
pub enum Targets<'a> {
    /// `n × outputs`, row-major.
    Real(&'a [f64]),
    /// One label per row.
    Classes(&'a [usize]),
}

/// A deep GP (one layer: the SVGP).
pub struct DeepGp {
    spec: ModelSpec,
    input_dim: usize,
    layers: Vec<Layer>,
    likelihood: Likelihood,
    device: Device,
}

/// Training settings (docs/math.md §14.5 and §9.4 for the thesis's values).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainOptions {
    /// Passes over the training set.
    pub epochs: usize,
    /// Minibatch size (the whole set when larger).
    pub batch_size: usize,
    /// Adam's learning rate.
    pub lr: f64,
    /// `(epoch, lr)`: the learning rate from that epoch on (the thesis drops 1e-3 to 1e-4 after
    /// 200 epochs).
    pub lr_drop: Option<(usize, f64)>,
    /// Samples `S` through the layers per row in training (1 in the paper).
    pub samples: usize,
    /// Seed of the minibatch order and of every draw.
    pub seed: u64,
    /// With validation rows (early stopping, docs/shapes.md "The split protocol"): stop
    /// after this many epochs without a better validation score, and keep the parameters
    /// of the best epoch (20). Unused without validation rows.
    #[serde(default = "default_patience")]
    pub patience: usize,
}

fn default_patience() -> usize {
    20
}

/// Validation rows for early stopping: `m × d` inputs (row-major, as the training rows) and
/// their classes. The score of an epoch is the mean log predictive probability of the true
/// classes, `(1/m) Σ ln p(yᵢ | xᵢ)`, predicted with [`VALIDATION_SAMPLES`] samples through
/// the layers and 16 likelihood draws each, from a fixed seed.
#[derive(Clone, Copy, Debug)]
pub struct Validation<'a> {
    /// Inputs, row-major.
    pub x: &'a [f64],
    /// Classes.
    pub y: &'a [usize],
}

/// Samples through the layers for a validation score.
pub const VALIDATION_SAMPLES: usize = 10;

impl Validation<'_> {
    /// The mean log probability of the true classes under `prediction`.
    pub(crate) fn score(&self, prediction: &Prediction) -> Result<f64, GpError> {
        let Prediction::Classes { probs, .. } = prediction else {
            return Err(GpError::Parameter(
                "early stopping needs a classification model".into(),
            ));
        };
        let c = probs.len() / self.y.len().max(1);
        let m = self.y.len().max(1) as f64;
        Ok(self
            .y
            .iter()
            .enumerate()
            .map(|(i, &k)| probs[i * c + k].max(1e-300).ln())
            .sum::<f64>()
            / m)
    }
}

/// The best epoch so far of an early-stopped training: its score and its parameters.
pub(crate) struct Best {
    pub score: f64,
    pub epoch: usize,
    pub values: Vec<Tensor>,
}

impl Best {
    pub(crate) fn new() -> Self {
        Best {
            score: f64::NEG_INFINITY,
            epoch: 0,
            values: Vec::new(),
        }
    }

    /// Records epoch `epoch`'s `score`; returns whether training should stop (`patience`
    /// epochs without improvement).
    pub(crate) fn update(
        &mut self,
        epoch: usize,
        score: f64,
        vars: &[Var],
        patience: usize,
    ) -> Result<bool, GpError> {
        if score > self.score {
            self.score = score;
            self.epoch = epoch;
            self.values = vars
                .iter()
                .map(|v| v.as_tensor().copy())
                .collect::<Result<_, _>>()?;
            return Ok(false);
        }
        Ok(epoch - self.epoch >= patience.max(1))
    }

    /// Puts the best epoch's parameters back.
    pub(crate) fn restore(&self, vars: &[Var]) -> Result<(), GpError> {
        for (v, t) in vars.iter().zip(&self.values) {
            v.set(t)?;
        }
        Ok(())
    }
}

impl Default for TrainOptions {
    fn default() -> Self {
        Self {
            epochs: 100,
            batch_size: 256,
            lr: 0.01,
            lr_drop: None,
            samples: 1,
            seed: 0,
            patience: default_patience(),
        }
    }
}

/// What training did, per epoch.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct History {
    /// The ELBO per training row, averaged over the epoch's minibatches.
    pub elbo: Vec<f64>,
    /// Wall-clock seconds of each epoch.
    pub seconds: Vec<f64>,
    /// With validation rows: each epoch's validation score ([`Validation`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub validation: Vec<f64>,
    /// With validation rows: the epoch (from 0) whose parameters were kept.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub best_epoch: Option<usize>,
}

/// Predictions at test rows.
#[derive(Clone, Debug)]
pub enum Prediction {
    /// Regression: `n × outputs` predictive means and variances (latent variance plus noise),
    /// moments of the mixture over the samples.
    Real {
        /// Predictive means.
        mean: Vec<f64>,
        /// Predictive variances.
        var: Vec<f64>,
    },
    /// Classification: `n × classes` probabilities averaged over samples, and the argmax.
    Classes {
        /// Class probabilities, row-major.
        probs: Vec<f64>,
        /// The most probable class of each row.
        labels: Vec<usize>,
    },
}

impl Prediction {
    /// The predictions as a TSV table, one row per sample: `row`, `label` and `p_NAME` for
    /// each class of `class_names` (classification), or `row`, `mean`, `variance` (one
    /// regression output).
    pub fn tsv(&self, class_names: &[String]) -> String {
        let mut out = String::new();
        match self {
            Prediction::Classes { probs, labels } => {
                let c = class_names.len();
                out.push_str("row\tlabel");
                for name in class_names {
                    out.push_str(&format!("\tp_{name}"));
                }
                out.push('\n');
                for (i, &l) in labels.iter().enumerate() {
                    out.push_str(&format!("{i}\t{}", class_names[l]));
                    for j in 0..c {
                        out.push_str(&format!("\t{}", probs[i * c + j]));
                    }
                    out.push('\n');
                }
            }
            Prediction::Real { mean, var } => {
                out.push_str("row\tmean\tvariance\n");
                for (i, (m, v)) in mean.iter().zip(var).enumerate() {
                    out.push_str(&format!("{i}\t{m}\t{v}\n"));
                }
            }
        }
        out
    }
}

/// A trained model as stored in a file.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ModelFile {
    /// Always `spdeshape-gp`.
    pub format: String,
    /// File format version (1).
    pub version: u32,
    /// The architecture.
    pub spec: ModelSpec,
    /// Input width.
    pub input_dim: usize,
    /// Each layer's mean function.
    pub means: Vec<Mean>,
    /// Each layer's relative jitter.
    pub jitters: Vec<f64>,
    /// Every trainable value.
    pub params: Vec<StoredParam>,
    /// Each layer's fixed GAC anchors (`gac-kmeans`; row-major, `C × d_in`), else `None`.
    #[serde(default)]
    pub anchors: Vec<Option<Vec<f64>>>,
}

fn check_inputs(x: &[f64], d: usize, what: &str) -> Result<usize, GpError> {
    if d == 0 || x.len() % d != 0 || x.is_empty() {
        return Err(GpError::Parameter(format!(
            "{what}: {} values do not make rows of {d} features",
            x.len()
        )));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(GpError::Parameter(format!(
            "{what}: row {} feature {} is {}",
            i / d,
            i % d,
            x[i]
        )));
    }
    Ok(x.len() / d)
}

/// The `d_in × d_out` projection of an inner layer's mean: the top right singular vectors of
/// the `n × d_in` inputs `h` (or the identity padded with zeros when `d_out > d_in`).
fn projection(h: &[f64], n: usize, d_in: usize, d_out: usize) -> Result<Vec<f64>, GpError> {
    let mut p = vec![0.0; d_in * d_out];
    if d_out > d_in {
        for i in 0..d_in {
            p[i * d_out + i] = 1.0;
        }
        return Ok(p);
    }
    let m = Mat::<f64>::from_fn(n, d_in, |i, j| h[i * d_in + j]);
    let svd = m.thin_svd().map_err(|_| {
        GpError::Numerical(format!(
            "the SVD of the {n} × {d_in} inputs of an inner layer did not converge"
        ))
    })?;
    let v = svd.V();
    for j in 0..d_out.min(v.ncols()) {
        // Sign-fix each direction (largest entry positive) so the model does not depend on
        // the SVD's sign choice.
        let big = (0..d_in)
            .map(|i| v[(i, j)])
            .fold(0.0f64, |b, x| if x.abs() > b.abs() { x } else { b });
        let sign = if big < 0.0 { -1.0 } else { 1.0 };
        for i in 0..d_in {
            p[i * d_out + j] = sign * v[(i, j)];
        }
    }
    Ok(p)
}

fn matmul(a: &[f64], n: usize, k: usize, b: &[f64], m: usize) -> Vec<f64> {
    let mut c = vec![0.0; n * m];
    for i in 0..n {
        for t in 0..k {
            let x = a[i * k + t];
            if x != 0.0 {
                for j in 0..m {
                    c[i * m + j] += x * b[t * m + j];
                }
            }
        }
    }
    c
}

impl DeepGp {
    /// Builds a model for `n × d` row-major training inputs `x` (inducing points by k-means,
    /// lengthscales at the median pairwise distance of each layer's inputs, docs/math.md §14.2, §14.5).
    pub fn build(spec: ModelSpec, x: &[f64], d: usize) -> Result<Self, GpError> {
        let n = check_inputs(x, d, "training inputs")?;
        if spec.layers.is_empty() {
            return Err(GpError::Parameter(
                "a model needs at least one layer".into(),
            ));
        }
        if spec.inducing == 0 {
            return Err(GpError::Parameter(
                "a model needs at least one inducing point".into(),
            ));
        }
        let device = Device::Cpu;
        let outputs = match spec.task {
            Task::Regression { outputs, .. } => outputs,
            Task::Classification { classes, .. } => classes,
        };
        if outputs == 0 || matches!(spec.task, Task::Classification { classes: 1, .. }) {
            return Err(GpError::Parameter(format!(
                "a model needs at least {} outputs",
                if matches!(spec.task, Task::Classification { .. }) {
                    2
                } else {
                    1
                }
            )));
        }
        let last = spec.layers.len() - 1;
        let m = spec.inducing;
        let mut z = kmeans(x, d, m, spec.seed);
        let mut h = x.to_vec();
        let mut d_in = d;
        let mut layers = Vec::with_capacity(spec.layers.len());
        for (l, ls) in spec.layers.iter().enumerate() {
            let d_out = if l == last {
                ls.width.unwrap_or(outputs)
            } else {
                ls.width.unwrap_or(d_in.min(30))
            };
            let ell = median_distance(&h, d_in);
            let kernel = Kernel::new(ls.kernel, d_in, ell, 1.0, &device)?;
            // gac-kmeans: anchors fixed at C = 64 k-means centres of this layer's inputs.
            let anchors = (ls.kernel == KernelName::GacKmeans)
                .then(|| kmeans(&h, d_in, 64.min(n), spec.seed ^ (0xa5 + l as u64)));
            let (mean, scale) = if l == last {
                (Mean::Zero, 1.0)
            } else if d_out == d_in {
                (Mean::Identity, 1e-5)
            } else {
                let p = projection(&h, n, d_in, d_out)?;
                (
                    Mean::Linear {
                        rows: d_in,
                        cols: d_out,
                        values: p,
                    },
                    1e-5,
                )
            };
            let mut layer = Layer::new(
                kernel,
                z.clone(),
                m,
                d_in,
                d_out,
                mean.clone(),
                scale,
                &device,
            )?;
            if let Some(c) = anchors {
                layer.set_anchors(c)?;
            }
            layers.push(layer);
            if l < last {
                if let Mean::Linear { values, .. } = &mean {
                    h = matmul(&h, n, d_in, values, d_out);
                    z = matmul(&z, m, d_in, values, d_out);
                }
                d_in = d_out;
            }
        }
        let likelihood = match spec.task {
            Task::Regression { outputs, noise } => {
                if layers[last].d_out() != outputs {
                    return Err(GpError::Parameter(format!(
                        "the last layer has {} outputs but the targets have {outputs} columns",
                        layers[last].d_out()
                    )));
                }
                Likelihood::gaussian(noise, &device)?
            }
            Task::Classification {
                classes,
                likelihood_samples,
            } => {
                let width = layers[last].d_out();
                let mixing = if width == classes {
                    None
                } else {
                    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed ^ 0x006d_6978);
                    Some(Var::from_tensor(&normal(
                        &[classes, width],
                        &mut rng,
                        &device,
                    )?)?)
                };
                Likelihood::Softmax {
                    classes,
                    mixing,
                    samples: likelihood_samples.max(1),
                }
            }
        };
        Ok(Self {
            spec,
            input_dim: d,
            layers,
            likelihood,
            device,
        })
    }

    /// The layers, input first.
    pub fn layers(&self) -> &[Layer] {
        &self.layers
    }

    /// Mutable layers (to set jitter or variational parameters).
    pub fn layers_mut(&mut self) -> &mut [Layer] {
        &mut self.layers
    }

    /// The likelihood.
    pub fn likelihood(&self) -> &Likelihood {
        &self.likelihood
    }

    /// The architecture.
    pub fn spec(&self) -> &ModelSpec {
        &self.spec
    }

    /// Input width.
    pub fn input_dim(&self) -> usize {
        self.input_dim
    }

    /// Every trainable variable with its name.
    pub fn named_vars(&self) -> Vec<(String, Var)> {
        let mut out = Vec::new();
        for (l, layer) in self.layers.iter().enumerate() {
            layer.named(&format!("layer{l}."), &mut out);
        }
        self.likelihood.named("likelihood.", &mut out);
        out
    }

    fn tensor(&self, x: &[f64], n: usize) -> Result<Tensor, GpError> {
        Ok(Tensor::from_vec(
            x.to_vec(),
            (n, self.input_dim),
            &self.device,
        )?)
    }

    /// The last layer's marginals at `S` samples of each row of `x` (`B × d`): `S·B × D_L`
    /// means and variances, sample-major (rows `s·B + i`).
    pub fn propagate(
        &self,
        x: &Tensor,
        samples: usize,
        rng: &mut ChaCha8Rng,
    ) -> Result<(Tensor, Tensor), GpError> {
        if samples == 0 || samples > MAX_SAMPLES {
            return Err(GpError::Parameter(format!(
                "{samples} samples through the layers; use 1 to {MAX_SAMPLES}"
            )));
        }
        let mut f = if samples == 1 {
            x.clone()
        } else {
            x.repeat((samples, 1))?
        };
        let Some((top, inner)) = self.layers.split_last() else {
            return Err(GpError::Parameter(
                "a model needs at least one layer".into(),
            ));
        };
        for layer in inner {
            let marg = layer.marginals(&f)?;
            let eps = normal(marg.mean.dims(), rng, &self.device)?;
            f = (marg.mean + (eps * marg.var.sqrt()?)?)?;
        }
        let marg = top.marginals(&f)?;
        Ok((marg.mean, marg.var))
    }

    pub(crate) fn targets_tensor(&self, y: &Targets, n: usize) -> Result<Tensor, GpError> {
        match (y, &self.spec.task) {
            (Targets::Real(v), Task::Regression { outputs, .. }) => {
                if v.len() != n * outputs {
                    return Err(GpError::Parameter(format!(
                        "{} target values for {n} rows of {outputs} outputs",
                        v.len()
                    )));
                }
                if let Some(i) = v.iter().position(|t| !t.is_finite()) {
                    return Err(GpError::Parameter(format!("target {i} is {}", v[i])));
                }
                Ok(Tensor::from_vec(v.to_vec(), (n, *outputs), &self.device)?)
            }
            (Targets::Classes(c), Task::Classification { classes, .. }) => {
                if c.len() != n {
                    return Err(GpError::Parameter(format!("{} labels for {n} rows", c.len())));
                }
                one_hot(c, *classes, &self.device)
            }
            _ => Err(GpError::Parameter(
                "the targets do not match the model's task (real values for regression, labels for classification)".into(),
            )),
        }
    }

    /// The ELBO estimate on a minibatch `x` (`B × d`) with targets `y` (as from
    /// `targets_tensor`) of a training set of `num_data` rows.
    pub fn elbo(
        &self,
        x: &Tensor,
        y: &Tensor,
        num_data: usize,
        samples: usize,
        rng: &mut ChaCha8Rng,
    ) -> Result<Tensor, GpError> {
        let b = x.dim(0)?;
        let (mean, var) = self.propagate(x, samples, rng)?;
        let yy = if samples == 1 {
            y.clone()
        } else {
            y.repeat((samples, 1))?
        };
        let ell = self.likelihood.expected_log_lik(&mean, &var, &yy, rng)?;
        let mut kl = Tensor::zeros((), DType::F64, &self.device)?;
        for layer in &self.layers {
            kl = (kl + layer.kl()?)?;
        }
        let scale = num_data as f64 / (b as f64 * samples as f64);
        Ok(((ell * scale)? - kl)?)
    }

    /// The ELBO of the whole training set `x` (`n × d`) with `samples` samples and draws
    /// seeded by `seed`, as a tensor (differentiable in every variable of
    /// [`DeepGp::named_vars`]).
    pub fn elbo_tensor(
        &self,
        x: &[f64],
        y: &Targets,
        samples: usize,
        seed: u64,
    ) -> Result<Tensor, GpError> {
        let n = check_inputs(x, self.input_dim, "inputs")?;
        let xt = self.tensor(x, n)?;
        let yt = self.targets_tensor(y, n)?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        self.elbo(&xt, &yt, n, samples.max(1), &mut rng)
    }

    /// The ELBO of the whole training set `x` (`n × d`) with `samples` samples, as a number.
    pub fn elbo_value(
        &self,
        x: &[f64],
        y: &Targets,
        samples: usize,
        seed: u64,
    ) -> Result<f64, GpError> {
        Ok(self.elbo_tensor(x, y, samples, seed)?.to_scalar::<f64>()?)
    }

    /// Trains every parameter by Adam on the negative ELBO. `progress(epoch, elbo per row)` is
    /// called after each epoch.
    pub fn train(
        &mut self,
        x: &[f64],
        y: &Targets,
        opts: &TrainOptions,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<History, GpError> {
        self.train_with(x, y, opts, None, progress)
    }

    /// [`DeepGp::train`], stopped early on `validation` when given: after each epoch the
    /// validation score; training stops after [`TrainOptions::patience`] epochs without a
    /// better one, and the parameters of the best epoch are kept.
    pub fn train_with(
        &mut self,
        x: &[f64],
        y: &Targets,
        opts: &TrainOptions,
        validation: Option<Validation<'_>>,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<History, GpError> {
        let n = check_inputs(x, self.input_dim, "training inputs")?;
        let yt = self.targets_tensor(y, n)?;
        let xt = self.tensor(x, n)?;
        if opts.batch_size == 0 || opts.samples == 0 || !(opts.lr > 0.0) {
            return Err(GpError::Parameter(format!(
                "training needs a positive batch size, sample count and learning rate (got {}, {}, {})",
                opts.batch_size, opts.samples, opts.lr
            )));
        }
        let vars: Vec<Var> = self.named_vars().into_iter().map(|(_, v)| v).collect();
        let mut best = Best::new();
        let mut adam = Adam::new(vars.clone(), opts.lr)?;
        let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
        let mut order: Vec<u32> = (0..n as u32).collect();
        let batch = opts.batch_size.min(n);
        let mut history = History::default();
        for epoch in 0..opts.epochs {
            if let Some((at, lr)) = opts.lr_drop {
                if epoch >= at {
                    adam.lr = lr;
                }
            }
            let start = std::time::Instant::now();
            order.shuffle(&mut rng);
            let mut total = 0.0;
            let mut batches = 0;
            for chunk in order.chunks(batch) {
                let idx = Tensor::from_slice(chunk, chunk.len(), &self.device)?;
                let xb = xt.index_select(&idx, 0)?;
                let yb = yt.index_select(&idx, 0)?;
                let elbo = self.elbo(&xb, &yb, n, opts.samples, &mut rng)?;
                let value = elbo.to_scalar::<f64>()?;
                if !value.is_finite() {
                    return Err(GpError::Numerical(format!(
                        "the ELBO became {value} in epoch {} (batch {}); lower the learning rate",
                        epoch + 1,
                        batches + 1
                    )));
                }
                adam.minimize(&elbo.neg()?)?;
                total += value / n as f64;
                batches += 1;
            }
            let e = total / batches as f64;
            history.elbo.push(e);
            history.seconds.push(start.elapsed().as_secs_f64());
            progress(epoch, e);
            if let Some(v) = validation {
                let score = self.validation_score(v, opts)?;
                history.validation.push(score);
                if best.update(epoch, score, &vars, opts.patience)? {
                    break;
                }
            }
        }
        if validation.is_some() && !best.values.is_empty() {
            best.restore(&vars)?;
            history.best_epoch = Some(best.epoch);
        }
        Ok(history)
    }

    /// The validation score of `v` ([`Validation`]) that [`DeepGp::train_with`] with `opts`
    /// stops on: its predictions from the seed `opts.seed ^ 0x7661_6c69`.
    pub fn validation_score(&self, v: Validation<'_>, opts: &TrainOptions) -> Result<f64, GpError> {
        v.score(&self.predict(v.x, VALIDATION_SAMPLES, 16, opts.seed ^ 0x7661_6c69)?)
    }

    /// Predictions at `n × d` rows with `samples` samples through the layers (docs/math.md §14.5: 100
    /// at test); classification draws `likelihood_samples` per sample from the last layer.
    pub fn predict(
        &self,
        x: &[f64],
        samples: usize,
        likelihood_samples: usize,
        seed: u64,
    ) -> Result<Prediction, GpError> {
        let n = check_inputs(x, self.input_dim, "inputs")?;
        let s = samples.max(1);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        // Rows in chunks so that S·chunk stays near 8,192.
        let chunk = (8192 / s).max(1);
        let mut out_a = Vec::new();
        let mut out_b = Vec::new();
        for c0 in (0..n).step_by(chunk) {
            let c1 = (c0 + chunk).min(n);
            let b = c1 - c0;
            let xt = self.tensor(&x[c0 * self.input_dim..c1 * self.input_dim], b)?;
            let (mean, var) = self.propagate(&xt, s, &mut rng)?;
            let dl = mean.dim(1)?;
            match &self.likelihood {
                Likelihood::Gaussian { .. } => {
                    let noise = self.likelihood.noise()?.unwrap_or(0.0);
                    let m = mean.reshape((s, b, dl))?;
                    let v = var.reshape((s, b, dl))?;
                    let mu = m.mean(0)?;
                    let second = (v + m.sqr()?)?.mean(0)?;
                    let total = ((second - mu.sqr()?)? + noise)?;
                    out_a.extend(mu.flatten_all()?.to_vec1::<f64>()?);
                    out_b.extend(total.flatten_all()?.to_vec1::<f64>()?);
                }
                Likelihood::Softmax { classes, .. } => {
                    let p = self.likelihood.class_probs(
                        &mean,
                        &var,
                        likelihood_samples.max(1),
                        &mut rng,
                    )?;
                    let p = p.reshape((s, b, *classes))?.mean(0)?;
                    out_a.extend(p.flatten_all()?.to_vec1::<f64>()?);
                }
            }
        }
        Ok(match &self.likelihood {
            Likelihood::Gaussian { .. } => Prediction::Real {
                mean: out_a,
                var: out_b,
            },
            Likelihood::Softmax { classes, .. } => {
                let labels = out_a
                    .chunks(*classes)
                    .map(|r| {
                        (0..r.len())
                            .max_by(|&a, &b| r[a].total_cmp(&r[b]).then(b.cmp(&a)))
                            .unwrap_or(0)
                    })
                    .collect();
                Prediction::Classes {
                    probs: out_a,
                    labels,
                }
            }
        })
    }

    /// The model as a file's contents.
    pub fn to_file(&self) -> Result<ModelFile, GpError> {
        Ok(ModelFile {
            format: "spdeshape-gp".into(),
            version: 1,
            spec: self.spec.clone(),
            input_dim: self.input_dim,
            means: self.layers.iter().map(|l| l.mean().clone()).collect(),
            jitters: self.layers.iter().map(|l| l.jitter()).collect(),
            anchors: self
                .layers
                .iter()
                .map(|l| match l.anchors() {
                    Some(a) => a.flatten_all()?.to_vec1::<f64>().map(Some),
                    None => Ok(None),
                })
                .collect::<Result<_, _>>()?,
            params: store(&self.named_vars())?,
        })
    }

    /// A model from a file's contents, checked against its own architecture.
    pub fn from_file(file: &ModelFile) -> Result<Self, GpError> {
        if file.format != "spdeshape-gp" || file.version != 1 {
            return Err(GpError::Model(format!(
                "not an spdeshape-gp model of version 1 (format `{}`, version {})",
                file.format, file.version
            )));
        }
        let spec = &file.spec;
        if file.means.len() != spec.layers.len() || file.jitters.len() != spec.layers.len() {
            return Err(GpError::Model(format!(
                "{} layers but {} mean functions and {} jitters",
                spec.layers.len(),
                file.means.len(),
                file.jitters.len()
            )));
        }
        if spec.layers.is_empty() {
            return Err(GpError::Model("the model has no layers".into()));
        }
        // Every size is checked against the stored values before anything is allocated, so
        // that a damaged file cannot ask for more memory than its own size.
        let shape = |name: &str| -> Result<&[usize], GpError> {
            let p = file
                .params
                .iter()
                .find(|p| p.name == name)
                .ok_or_else(|| GpError::Model(format!("the model file has no `{name}`")))?;
            if p.values.len() != p.shape.iter().product::<usize>() {
                return Err(GpError::Model(format!(
                    "`{name}` has {} values for the shape {:?}",
                    p.values.len(),
                    p.shape
                )));
            }
            Ok(&p.shape)
        };
        let device = Device::Cpu;
        let m = spec.inducing;
        let mut d_in = file.input_dim;
        let mut layers = Vec::new();
        let last = spec.layers.len() - 1;
        for (l, ls) in spec.layers.iter().enumerate() {
            if shape(&format!("layer{l}.inducing"))? != [m, d_in] {
                return Err(GpError::Model(format!(
                    "layer {l}'s inducing points are not {m} × {d_in}, as the architecture says"
                )));
            }
            let d_out = match shape(&format!("layer{l}.q_mu"))? {
                [rows, d] if *rows == m => *d,
                s => {
                    return Err(GpError::Model(format!(
                        "layer {l}'s `q_mu` has the shape {s:?}, not {m} × outputs"
                    )))
                }
            };
            if shape(&format!("layer{l}.q_sqrt"))? != [d_out, m, m] {
                return Err(GpError::Model(format!(
                    "layer {l}'s `q_sqrt` is not {d_out} × {m} × {m}"
                )));
            }
            let kernel = Kernel::new(ls.kernel, d_in, 1.0, 1.0, &device)?;
            let mut layer = Layer::new(
                kernel,
                vec![0.0; m * d_in],
                m,
                d_in,
                d_out,
                file.means[l].clone(),
                1.0,
                &device,
            )
            .map_err(|e| GpError::Model(format!("layer {l}: {e}")))?;
            layer.set_jitter(file.jitters[l]);
            match (
                ls.kernel == KernelName::GacKmeans,
                file.anchors.get(l).cloned().flatten(),
            ) {
                (true, Some(c)) => layer
                    .set_anchors(c)
                    .map_err(|e| GpError::Model(format!("layer {l}'s anchors: {e}")))?,
                (true, None) => {
                    return Err(GpError::Model(format!(
                        "layer {l} is gac-kmeans but the file has no anchors for it"
                    )))
                }
                (false, _) => {}
            }
            layers.push(layer);
            if l < last {
                d_in = d_out;
            }
        }
        let likelihood = match spec.task {
            Task::Regression { noise, .. } => Likelihood::gaussian(noise, &device)?,
            Task::Classification {
                classes,
                likelihood_samples,
            } => {
                let width = layers[last].d_out();
                let mixing = if width == classes {
                    None
                } else {
                    if shape("likelihood.mixing")? != [classes, width] {
                        return Err(GpError::Model(format!(
                            "the mixing weights are not {classes} × {width}"
                        )));
                    }
                    Some(Var::zeros((classes, width), DType::F64, &device)?)
                };
                Likelihood::Softmax {
                    classes,
                    mixing,
                    samples: likelihood_samples.max(1),
                }
            }
        };
        let model = Self {
            spec: spec.clone(),
            input_dim: file.input_dim,
            layers,
            likelihood,
            device,
        };
        restore(&model.named_vars(), &file.params).map_err(GpError::Model)?;
        Ok(model)
    }
}
