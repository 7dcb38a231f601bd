//! Gaussian-process landmarking (thesis chapter 5; docs/math.md §5-§8).
//!
//! * [`greedy`]: selection by maximal posterior variance, which is partial pivoted
//!   Cholesky (docs/math.md §6): it touches only `diag(K)` and the selected columns, keeps `L`
//!   as sparse columns with a row index, and keeps the residual variances in an indexed
//!   max-heap, so a step costs what its neighbourhood costs.
//! * [`FeatureMap`]: every kernel here is `K = Ψᵀ diag(ω) Ψ` with a sparse, local `Ψ`
//!   (docs/math.md §6), PSD whenever `ω >= 0`; [`kernels`] builds Ψ and ω for PPD (variants A, B,
//!   C of docs/math.md §7), the baselines RBF, Matérn, periodic and spectral mixture in
//!   feature-map mode, and Gao et al.'s heat-kernel `ΦΛΦ` (HK-GP, W-GP), and M-GP.
//! * [`spec`]: kernels by name ([`KernelSpec`], [`build_kernel`], [`select`]), with the
//!   documented defaults, for the CLI, the pipeline and the Python package.
//! * [`saliency`]: mesh saliency (the classical baseline) and the accumulated-curvature
//!   (AC) curve that compares selections.

mod engine;
mod error;
mod feature;
pub mod kernels;
mod neighbours;
pub mod saliency;
pub mod spec;

pub use engine::{dense_greedy, greedy, GreedyParams, Selection};
pub use error::LandmarkError;
pub use feature::{dense, FeatureMap, Kernel};
pub use spec::{
    build_kernel, select, BuiltKernel, KernelSpec, Landmarks, Method, PpdVariant, WgpWeight,
};
