//! Learning on shape features (thesis §4.1.3; docs/math.md §3): stochastic coordinate
//! coding ([`scc`]) and the grouped tHFS built on it ([`grouped`]). Classifiers and
//! cross-validation come here next.

pub mod grouped;
pub mod scc;

pub use grouped::{grouped, GroupedParams};
pub use scc::{scc, Hessian, Rates, SccParams, SccResult};

/// Why a learning step failed; each says what to change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LearnError {
    /// A parameter is out of range, or the data have the wrong shape.
    #[error("invalid parameter: {0}")]
    Parameter(String),
}
