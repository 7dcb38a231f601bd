//! Learning on shape features (docs/math.md §3, §11): PCA by an exact thin SVD ([`pca`]),
//! per-shape feature vectors from per-landmark matrices ([`features`]), SVM and AdaBoost
//! ([`classify`]), cross-validated evaluation with every step fitted inside the training folds
//! ([`cv`]) of any [`Estimator`] ([`estimator`]), stochastic coordinate coding ([`scc`]) and the grouped tHFS built on it
//! ([`grouped`]).
//!
//! Arrays: samples are rows (`n by p` faer matrices); binary labels are `bool` with `true`
//! the positive class; multi-class labels are `usize` class indices.

pub mod classify;
pub mod cv;
pub mod estimator;
pub mod features;
pub mod grouped;
pub mod pca;
pub mod scc;

pub use classify::{Classifier, Model, Split, SvmKernel};
pub use cv::{
    auc, class_auc, cross_validate, cross_validate_classes, one_vs_one, roc, Confusion, CvParams,
    CvReport, Fitted, Learner, Metrics, PairReport, Recipe, Repeat, Tune,
};
pub use estimator::{Estimator, Predictor};
pub use features::{shape_feature, Mode};
pub use grouped::{GroupedModel, GroupedParams, Pooling};
pub use pca::{pca, Pca};
pub use scc::{scc, Hessian, Rates, SccParams, SccResult};

/// Why a learning step failed; each says what to change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LearnError {
    /// A parameter is out of range, or the data have the wrong shape.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// A numerical step failed (a decomposition did not converge, the solver failed).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// An estimator from another crate (a Gaussian-process classifier) failed: its message.
    #[error("{0}")]
    Model(String),
}
