/// Why a thickness or tHFS computation failed; each says what to change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ThicknessError {
    /// The mesh lacks the pial/white labels, or they do not make a shell.
    #[error("{0}")]
    Labels(String),
    /// A parameter is out of range.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// The FEM assembly failed.
    #[error(transparent)]
    Fem(#[from] spdeshape_fem::FemError),
    /// A solve or eigensolve failed.
    #[error(transparent)]
    Spectrum(#[from] spdeshape_spectrum::SpectrumError),
    /// A factorization, a linear solve or a memory estimate failed.
    #[error(transparent)]
    Sparse(#[from] spdeshape_sparse::SparseError),
}
