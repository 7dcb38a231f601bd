//! Gaussian-process landmarking (thesis chapter 5; SPEC §5.3-§8).
//!
//! * [`greedy`]: selection by maximal posterior variance, which is partial pivoted
//!   Cholesky (SPEC §6.3): it touches only `diag(K)` and the selected columns, keeps `L`
//!   as sparse columns with a row index, and keeps the residual variances in an indexed
//!   max-heap, so a step costs what its neighbourhood costs.
//! * [`FeatureMap`]: every kernel here is `K = Ψᵀ diag(ω) Ψ` with a sparse, local `Ψ`
//!   (SPEC §6.2), PSD whenever `ω >= 0`; [`kernels`] builds Ψ and ω for PPD (variants A, B,
//!   C of SPEC §7.2), the baselines RBF, Matérn, periodic and spectral mixture in
//!   feature-map mode, and Gao et al.'s heat-kernel `ΦΛΦ` (HK-GP, W-GP), and M-GP.
//! * [`saliency`]: mesh saliency (the classical baseline) and the accumulated-curvature
//!   (AC) curve that compares selections.

mod engine;
mod error;
mod feature;
pub mod kernels;
pub mod saliency;

pub use engine::{dense_greedy, greedy, GreedyParams, Selection};
pub use error::LandmarkError;
pub use feature::{FeatureMap, Kernel};
