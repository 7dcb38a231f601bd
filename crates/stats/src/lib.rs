//! Vertex-wise group statistics on a surface (docs/math.md §15, docs/cohorts.md "Where do
//! the groups differ?"), as FreeSurfer's `mri_glmfit`/`mri_glmfit-sim`, PALM and BrainStat
//! compute them:
//!
//! * [`glm`]: the general linear model at every vertex, `y_v = X β_v + ε_v` with one
//!   contrast, its t statistic, two-sided parametric p and Cohen's d, for all vertices at
//!   once (`Y` is `n subjects by V vertices`);
//! * [`graph`]: the surface's vertex adjacency and vertex areas;
//! * [`tfce`]: threshold-free cluster enhancement (Smith and Nichols 2009) and supra-threshold
//!   clusters with their mass;
//! * [`perm`]: permutations of the subjects, seeded, within exchangeability blocks, all of
//!   them when there are fewer distinct ones than asked for;
//! * [`inference`]: Freedman–Lane permutation inference (Winkler et al. 2014) of the
//!   maximum |t|, the maximum |TFCE| and the largest cluster mass, FWE-corrected.
//!
//! Sign convention: the contrast is `+1` on the group column, so with the group column 1 for
//! the first group and 0 for the second, a negative t means lower values in the first group.

pub mod glm;
pub mod graph;
pub mod inference;
pub mod perm;
pub mod tfce;

pub use glm::{Design, GlmMaps};
pub use graph::Graph;
pub use inference::{permutation_inference, Cluster, Inference, InferenceSettings};
pub use perm::Permutations;
pub use tfce::{Extent, TfceParams};

/// Why a statistics step failed; each says what to change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StatsError {
    /// The design or the data do not allow the model.
    #[error("{0}")]
    Design(String),
    /// A setting is out of range.
    #[error("invalid setting: {0}")]
    Setting(String),
}
