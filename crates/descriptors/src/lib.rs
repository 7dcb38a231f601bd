//! Shape descriptors (docs/math.md §4, §10). Spectral ones are pure functions of a
//! [`spdeshape_spectrum::Spectrum`] (`M`-orthonormal eigenpairs); they never solve an
//! eigenproblem themselves.
//!
//! * [`hks`], [`sihks`], [`wks`], [`siwks`]: heat and wave kernel signatures, `#V by T`.
//!   The null eigenpairs (the constant mode of each component) are dropped.
//! * [`curvatures`]: Meyer et al. Gaussian, mean and principal curvatures of a triangle
//!   surface (for a tet mesh, pass `TetMesh::boundary_mesh()`).
//! * [`HeatGeodesics`]: geodesic distance by the heat method on triangles and tets, both
//!   factorizations kept for many sources; geodesic balls.
//! * [`union_knn`], [`siwks_distance_map`] (thesis Eq. 4.17, sparse, symmetric) and
//!   [`heat_flow_entropy`] (thesis Eq. 5.7).
#![doc(html_no_source)]

mod curvature;
mod geodesic;
mod neighbours;
mod spectral;

pub use curvature::{curvatures, z_score, Curvatures};
pub use geodesic::{
    GeodesicInfo, GeodesicParams, GeodesicPrecision, HeatBoundary, HeatGeodesics, MIXED_MIN_DENSITY,
};
pub use neighbours::{heat_flow_entropy, knn_graph, siwks_distance_map, union_knn, KnnGraph};
pub use spectral::{
    hks, hks_normalized, sihks, siwks, wks, Descriptor, HksNorm, HksNormName, SihksParams,
    SiwksNorm, WksParams, SIHKS_MAX_SAMPLES,
};

/// Why a descriptor could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DescriptorError {
    /// Fewer than two non-null eigenpairs.
    #[error("descriptors need at least 2 non-zero eigenpairs, the spectrum has {0}; compute more eigenpairs")]
    TooFewEigenpairs(usize),
    /// A parameter out of range.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// Assembling the operators failed.
    #[error(transparent)]
    Fem(#[from] spdeshape_fem::FemError),
    /// A solve failed.
    #[error(transparent)]
    Solve(#[from] spdeshape_sparse::SparseError),
}
