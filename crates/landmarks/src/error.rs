/// Why landmarking failed; each says what to change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LandmarkError {
    /// A parameter is out of range.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// Building a neighbourhood or descriptor failed.
    #[error(transparent)]
    Descriptor(#[from] spdeshape_descriptors::DescriptorError),
}
