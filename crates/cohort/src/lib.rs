//! Cohorts of subjects (docs/cohorts.md): a manifest ([`manifest`]), the resumable parallel
//! runner with a status record per subject and QC summaries ([`run`], [`qc`]), features of
//! whole subjects and the classification report ([`features`], [`classify`]), and simulated
//! cohorts with a known regional thinning ([`simulate`]).
//!
//! Layout of a cohort folder `DIR`: `DIR/subjects/ID/` (each subject's pipeline outputs),
//! `DIR/status/ID.json` (done or failed, the error, the time), `DIR/cohort.tsv` and
//! `DIR/cohort.json` (every subject's status, time and QC figures, and the manifest's columns).

use std::path::PathBuf;

pub mod classify;
pub mod collection;
pub mod features;
pub mod freesurfer;
pub mod manifest;
pub mod qc;
pub mod report;
pub mod run;
pub mod shapes;
pub mod simulate;
pub mod stats;
pub mod summary;
pub mod template;

pub use classify::{
    classify, feature_tables, thickness_t, write_thickness_t, ClassifierName, ClassifyReport,
    ClassifySettings, CohortTables, FeatureTable, ResultRow, Sites, TemplateSource,
};
pub use collection::{
    classify_shapes, run_shapes, shape_dir, summarize_shapes, Pairs, Shape, ShapeFeature,
    ShapeManifest, ShapesClassifySettings, ShapesSummary,
};
pub use features::FeatureKind;
pub use manifest::{Manifest, Subject};
pub use qc::Qc;
pub use run::{
    estimate_cohort, is_done, run_cohort, run_subjects, summarize, ChildProcess, Event, InProcess,
    SubjectRun, SubjectRunner,
};
pub use simulate::{read_region, simulate_cohort, SimulateSettings};
pub use stats::{group_stats, write_stats, StatsResult, StatsSettings, Written};
pub use summary::{subject_dir, CohortRow, CohortSummary};
pub use template::{Resample, Resampler, SphereLocator, Template};

/// Why a cohort step failed. Subject failures are not errors of the cohort: they are
/// recorded in its summary.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CohortError {
    /// The manifest is unreadable or malformed.
    #[error("{}: line {line}: {message}", path.display())]
    Manifest {
        /// The manifest.
        path: PathBuf,
        /// 1-based line (0: the whole file).
        line: usize,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// A file or folder of the cohort could not be read or written.
    #[error("{}: {message}", path.display())]
    File {
        /// The file or folder.
        path: PathBuf,
        /// What failed.
        message: String,
    },
    /// A setting or the data do not allow the step.
    #[error("{0}")]
    Setting(String),
    /// A learning step failed.
    #[error(transparent)]
    Learn(#[from] spdeshape_learn::LearnError),
    /// Reading or writing a mesh or field file failed.
    #[error(transparent)]
    Io(#[from] spdeshape_io::Error),
    /// A pipeline step (reading or writing a subject's files) failed.
    #[error(transparent)]
    Pipeline(#[from] spdeshape_pipeline::PipelineError),
}

pub(crate) fn file_err(path: &std::path::Path, e: impl std::fmt::Display) -> CohortError {
    CohortError::File {
        path: path.into(),
        message: e.to_string(),
    }
}

/// `value` as pretty JSON, written atomically ([`spdeshape_io::write_bytes`]); a value that
/// cannot be encoded is an error naming `path`, never an empty file.
pub(crate) fn write_json<T: serde::Serialize + ?Sized>(
    path: &std::path::Path,
    value: &T,
) -> Result<(), CohortError> {
    let bytes = serde_json::to_vec_pretty(value)
        .map_err(|e| file_err(path, format!("cannot encode the JSON: {e}")))?;
    Ok(spdeshape_io::write_bytes(path, &bytes)?)
}
