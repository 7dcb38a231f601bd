use std::path::PathBuf;

/// Why a pipeline step failed. Every variant names the file or stage and what to change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PipelineError {
    /// An input file holds the wrong thing (a point cloud where a surface is needed, a mask
    /// of another length).
    #[error("{}: {message}", path.display())]
    Input {
        /// The file.
        path: PathBuf,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// A setting is out of range.
    #[error("invalid setting: {0}")]
    Setting(String),
    /// A file could not be written or created.
    #[error("{}: {message}", path.display())]
    File {
        /// The file or folder.
        path: PathBuf,
        /// The system's message.
        message: String,
    },
    /// A stage failed; `error` says why. (Not an error `source`: the message already holds
    /// it, and a source would print it twice in a cause chain.)
    #[error("{stage}: {error}")]
    Stage {
        /// The stage (`gm-mesh`, `spectrum`, ...).
        stage: &'static str,
        /// The failure.
        error: Box<PipelineError>,
    },
    /// Reading or writing a mesh or field file.
    #[error(transparent)]
    Io(#[from] spdeshape_io::Error),
    /// Building a mesh.
    #[error(transparent)]
    Mesh(#[from] spdeshape_mesh::MeshError),
    /// Assembling the operators.
    #[error(transparent)]
    Fem(#[from] spdeshape_fem::FemError),
    /// Eigenpairs, solves and spectrum files.
    #[error(transparent)]
    Spectrum(#[from] spdeshape_spectrum::SpectrumError),
    /// A factorization, a linear solve or a memory estimate failed.
    #[error(transparent)]
    Sparse(#[from] spdeshape_sparse::SparseError),
    /// Descriptors.
    #[error(transparent)]
    Descriptor(#[from] spdeshape_descriptors::DescriptorError),
    /// Heat field, trajectories, tHFS.
    #[error(transparent)]
    Thickness(#[from] spdeshape_thickness::ThicknessError),
    /// Landmarks.
    #[error(transparent)]
    Landmark(#[from] spdeshape_landmarks::LandmarkError),
    /// Gray-matter meshing (repair, TetGen).
    #[error(transparent)]
    Meshgen(#[from] spdeshape_meshgen::MeshgenError),
}

impl PipelineError {
    /// This error as the failure of `stage`.
    pub fn in_stage(self, stage: &'static str) -> Self {
        PipelineError::Stage {
            stage,
            error: Box::new(self),
        }
    }
}

pub(crate) fn file_err(path: &std::path::Path, e: impl std::fmt::Display) -> PipelineError {
    PipelineError::File {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}
