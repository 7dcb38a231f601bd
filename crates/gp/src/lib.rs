//! Gaussian processes on shape features (thesis chapter 6; docs/math.md §14).
//!
//! * [`linalg`]: Cholesky factorization and triangular solves as candle operations with their
//!   backward passes, in `f64`.
//! * [`kernel`]: RBF and Matérn (ARD), spectral mixture, the GAC kernel and (for ablations)
//!   the plain GAC base kernel, differentiable in their hyperparameters.
//! * [`layer`]: the whitened sparse variational GP layer; [`model`]: deep GPs by doubly
//!   stochastic variational inference (one layer is the SVGP), Adam training on minibatches,
//!   predictions, model files.
//! * [`likelihood`]: Gaussian and Monte-Carlo softmax likelihoods.
//! * [`nn`]: NN + GP, a point-set network (shared perceptron, max pooling) feeding GP layers,
//!   trained jointly.
//! * [`exact`]: closed-form references (exact GP regression, the optimal sparse `q(u)`).
//! * [`fit`]: a trained model with its standardization and class names, and k-fold
//!   cross-validation.
//!
//! Arrays cross the API as row-major `f64` slices: inputs `n × d` (rows are samples).
//! Every random draw comes from a ChaCha8 generator seeded by the caller, so the same seed
//! gives the same model.

pub mod exact;
pub mod fit;
pub mod gac;
pub mod kernel;
pub mod kmeans;
pub mod layer;
pub mod likelihood;
pub mod linalg;
pub mod model;
pub mod nn;
pub mod param;
pub mod pointnet2;
pub mod problem;
pub mod setabs;

pub use fit::{class_indices, GpClassifier, Standardize, Trained, TrainedFile};
pub use kernel::{Kernel, KernelName};
pub use layer::{Layer, Mean};
pub use likelihood::Likelihood;
pub use model::{
    format_layers, parse_layers, DeepGp, History, LayerSpec, ModelFile, ModelSpec, Prediction,
    Targets, Task, TrainOptions, Validation, VALIDATION_SAMPLES,
};
pub use nn::{Network, NetworkFile, NetworkKind, NetworkSpec, NnGp, PointNet};
pub use pointnet2::{ball_query, farthest_points, Groups, PointNet2};
pub use problem::{parse_lr_drop, ModelKind, Problem, ProblemSettings, TaskKind};

/// What can go wrong in this crate.
#[derive(Debug, thiserror::Error)]
pub enum GpError {
    /// A parameter, shape or input value is out of range; the message names it.
    #[error("{0}")]
    Parameter(String),
    /// A covariance matrix is not positive definite even with the largest jitter.
    #[error("{0}")]
    NotPositiveDefinite(String),
    /// A numerical failure (an SVD that did not converge, an ELBO that became NaN).
    #[error("{0}")]
    Numerical(String),
    /// A model file does not describe a model this crate can rebuild.
    #[error("{0}")]
    Model(String),
    /// An error of the tensor library.
    #[error("tensor computation: {0}")]
    Tensor(#[from] candle_core::Error),
}
