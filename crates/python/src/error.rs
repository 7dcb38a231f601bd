//! Rust errors as the typed Python exceptions of `spdeshape.errors` (docs/python.md):
//! `FileError` (a file that cannot be read or written), `MeshError` (a mesh that breaks an
//! invariant), `ParameterError` (an argument out of range), `SolverError` (a numerical step
//! that failed), `MeshingError` (gray-matter meshing, TetGen). Each carries the Rust message,
//! which names the file, element or setting and how to fix it.
use pyo3::prelude::*;
use pyo3::types::PyString;

use spdeshape_descriptors::DescriptorError;
use spdeshape_fem::FemError;
use spdeshape_landmarks::LandmarkError;
use spdeshape_learn::LearnError;
use spdeshape_pipeline::PipelineError;
use spdeshape_sparse::SparseError;
use spdeshape_spectrum::SpectrumError;
use spdeshape_thickness::ThicknessError;

/// The exception classes, by their name in `spdeshape.errors`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A file that cannot be read or written (a `ValueError` too).
    File,
    /// A mesh that breaks an invariant (a `ValueError` too).
    Mesh,
    /// An argument out of range (a `ValueError` too).
    Parameter,
    /// A numerical step that failed (a `RuntimeError` too).
    Solver,
    /// Gray-matter meshing or TetGen failed (a `RuntimeError` too).
    Meshing,
}

impl Kind {
    fn class(self) -> &'static str {
        match self {
            Kind::File => "FileError",
            Kind::Mesh => "MeshError",
            Kind::Parameter => "ParameterError",
            Kind::Solver => "SolverError",
            Kind::Meshing => "MeshingError",
        }
    }
}

/// A Python exception of class `kind` with `message`. Falls back to `RuntimeError` if the
/// Python half of the package cannot be imported (never in an installed package).
pub fn py_err(kind: Kind, message: impl Into<String>) -> PyErr {
    let message = message.into();
    Python::attach(|py| {
        let class = py
            .import("spdeshape.errors")
            .and_then(|m| m.getattr(kind.class()));
        match class {
            Ok(c) => match c.call1((PyString::new(py, &message),)) {
                Ok(v) => PyErr::from_value(v),
                Err(e) => e,
            },
            Err(_) => pyo3::exceptions::PyRuntimeError::new_err(message),
        }
    })
}

/// Shorthand for a [`Kind::Parameter`] error.
pub fn parameter(message: impl Into<String>) -> PyErr {
    py_err(Kind::Parameter, message)
}

/// The exception class of each library error.
pub trait Classify: std::fmt::Display {
    /// Which exception class the error belongs to.
    fn kind(&self) -> Kind;
}

impl Classify for spdeshape_io::Error {
    fn kind(&self) -> Kind {
        Kind::File
    }
}

impl Classify for spdeshape_mesh::MeshError {
    fn kind(&self) -> Kind {
        Kind::Mesh
    }
}

impl Classify for FemError {
    fn kind(&self) -> Kind {
        match self {
            FemError::Parameter(_) | FemError::TetOnlyMass(_) => Kind::Parameter,
            FemError::Empty => Kind::Mesh,
            _ => Kind::Solver,
        }
    }
}

impl Classify for SparseError {
    fn kind(&self) -> Kind {
        match self {
            SparseError::Parameter(_) | SparseError::Shape(_) | SparseError::Memory { .. } => {
                Kind::Parameter
            }
            SparseError::ZeroMass(_) => Kind::Mesh,
            _ => Kind::Solver,
        }
    }
}

impl Classify for SpectrumError {
    fn kind(&self) -> Kind {
        match self {
            SpectrumError::Parameter(_)
            | SpectrumError::TooManyEigenpairs { .. }
            | SpectrumError::Shape(_) => Kind::Parameter,
            SpectrumError::Sparse(e) => e.kind(),
            _ => Kind::Solver,
        }
    }
}

impl Classify for DescriptorError {
    fn kind(&self) -> Kind {
        match self {
            DescriptorError::Parameter(_) | DescriptorError::TooFewEigenpairs(_) => Kind::Parameter,
            DescriptorError::Fem(e) => e.kind(),
            DescriptorError::Solve(e) => e.kind(),
            // the enum is non-exhaustive
            _ => Kind::Solver,
        }
    }
}

impl Classify for ThicknessError {
    fn kind(&self) -> Kind {
        match self {
            ThicknessError::Labels(_) => Kind::Mesh,
            ThicknessError::Parameter(_) => Kind::Parameter,
            ThicknessError::Fem(e) => e.kind(),
            ThicknessError::Spectrum(e) => e.kind(),
            ThicknessError::Sparse(e) => e.kind(),
            // the enum is non-exhaustive
            _ => Kind::Solver,
        }
    }
}

impl Classify for LandmarkError {
    fn kind(&self) -> Kind {
        match self {
            LandmarkError::Parameter(_) => Kind::Parameter,
            LandmarkError::Descriptor(e) => e.kind(),
            // the enum is non-exhaustive
            _ => Kind::Solver,
        }
    }
}

impl Classify for LearnError {
    fn kind(&self) -> Kind {
        match self {
            LearnError::Parameter(_) => Kind::Parameter,
            _ => Kind::Solver,
        }
    }
}

impl Classify for spdeshape_names::UnknownName {
    fn kind(&self) -> Kind {
        Kind::Parameter
    }
}

impl Classify for spdeshape_gp::GpError {
    fn kind(&self) -> Kind {
        match self {
            spdeshape_gp::GpError::Parameter(_) | spdeshape_gp::GpError::Model(_) => {
                Kind::Parameter
            }
            _ => Kind::Solver,
        }
    }
}

impl Classify for spdeshape_meshgen::MeshgenError {
    fn kind(&self) -> Kind {
        match self {
            spdeshape_meshgen::MeshgenError::Parameter(_) => Kind::Parameter,
            spdeshape_meshgen::MeshgenError::Mesh(_) => Kind::Mesh,
            _ => Kind::Meshing,
        }
    }
}

impl Classify for spdeshape_cohort::CohortError {
    fn kind(&self) -> Kind {
        use spdeshape_cohort::CohortError as E;
        match self {
            E::Manifest { .. } | E::File { .. } => Kind::File,
            E::Setting(_) => Kind::Parameter,
            E::Learn(e) => e.kind(),
            E::Io(e) => e.kind(),
            E::Pipeline(e) => e.kind(),
            _ => Kind::Solver,
        }
    }
}

impl Classify for spdeshape_render::RenderError {
    fn kind(&self) -> Kind {
        match self {
            spdeshape_render::RenderError::File { .. } => Kind::File,
            _ => Kind::Parameter,
        }
    }
}

impl Classify for PipelineError {
    fn kind(&self) -> Kind {
        match self {
            PipelineError::Input { .. } | PipelineError::File { .. } => Kind::File,
            PipelineError::Setting(_) => Kind::Parameter,
            PipelineError::Stage { error, .. } => error.kind(),
            PipelineError::Io(e) => e.kind(),
            PipelineError::Mesh(e) => e.kind(),
            PipelineError::Fem(e) => e.kind(),
            PipelineError::Spectrum(e) => e.kind(),
            PipelineError::Sparse(e) => e.kind(),
            PipelineError::Descriptor(e) => e.kind(),
            PipelineError::Thickness(e) => e.kind(),
            PipelineError::Landmark(e) => e.kind(),
            PipelineError::Meshgen(e) => e.kind(),
            _ => Kind::Solver,
        }
    }
}

/// `result` with its error as the Python exception of its class.
pub trait IntoPy<T> {
    /// Converts the error, keeping its message.
    fn py(self) -> PyResult<T>;
}

impl<T, E: Classify> IntoPy<T> for Result<T, E> {
    fn py(self) -> PyResult<T> {
        self.map_err(|e| py_err(e.kind(), e.to_string()))
    }
}
