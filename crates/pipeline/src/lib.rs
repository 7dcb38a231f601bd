//! Whole analyses as a library, for the `spdeshape` binary, a cohort runner, a workflow
//! engine and the Python package alike.
//!
//! * [`gm`]: the gray-matter tet mesh of a pial/white pair from files ([`GmSettings`],
//!   [`gray_matter`]); TetGen is located before any work ([`GmSettings::tetgen`]).
//! * [`subject`]: the resumable one-subject pipeline ([`SubjectSettings`],
//!   [`run_subject`]): mesh, spectrum, heat field and thickness, tHFS, SIWKS, landmarks,
//!   each stage with a record so that a rerun skips what is done, and a [`Summary`].
//! * [`shape`]: the resumable one-shape pipeline of a shape collection ([`ShapeSettings`],
//!   [`run_shape`]): spectrum, SIWKS, WKS, SIHKS, landmarks and saliency, a point sample.
//! * [`thickness`]: thickness by any of the four estimators ([`ThicknessMethod`]).
//! * [`landmarks`]: the landmark table and fields that `landmarks` and `subject` write.
//! * [`info`]: what a file holds ([`info::FileInfo`], `spdeshape info`).
//! * [`layout`]: a subject folder's files ([`SubjectOutputs`]) and its [`Summary`].
//! * [`operators`]: the operators and the geodesic solver of whatever mesh a file holds.
//! * [`report`]: the subject's `report.html` (stages, warnings, pictures).
//! * [`sidecar`]: the settings beside a fields-only output (`thfs.npy` → `thfs.settings.json`).
//!
//! Errors are [`PipelineError`]: each names the file or stage and what to change.

mod error;
pub mod gm;
pub mod info;
pub mod landmarks;
pub mod layout;
pub mod operators;
pub mod picture;
pub mod repair;
pub mod report;
pub mod resources;
pub mod shape;
pub mod sidecar;
pub mod subject;
pub mod thickness;

pub use error::PipelineError;
pub use gm::{
    gray_matter, gray_matter_of, input_surfaces, read_cortex, read_mask, read_surface, read_tet,
    GmSettings,
};
pub use landmarks::{landmark_fields, landmark_settings, read_selection, write_selection};
pub use layout::{StageRecord, SubjectOutputs, Summary};
pub use operators::{heat_geodesics, operators};
pub use resources::{estimate_resources, SubjectResources};
pub use shape::{run_shape, ShapeOutputs, ShapeSettings, ShapeSummary};
pub use subject::{run_subject, SubjectSettings};
pub use thickness::{Sides, Thickness, ThicknessEstimator, ThicknessMethod};
