//! The cohort summary (`DIR/cohort.json`, `DIR/cohort.tsv`): one row per manifest subject
//! with its status and QC figures, as [`crate::run_cohort`] and [`crate::summarize`] write it
//! and every later step reads it.
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::qc::Qc;
use crate::{file_err, CohortError};

/// One subject in the cohort summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CohortRow {
    /// Id.
    pub id: String,
    /// Group label from the manifest.
    pub label: Option<String>,
    /// The subject the row belongs to (the manifest's `subject` column, else the id): the
    /// rows of one subject (its hemispheres) join their features.
    #[serde(default)]
    pub subject: String,
    /// Hemisphere (`lh` or `rh`).
    #[serde(default = "default_hemi")]
    pub hemi: String,
    /// `done`, `failed` or `missing` (never run).
    pub status: String,
    /// Seconds of its last run.
    pub seconds: f64,
    /// The error of a failed subject.
    pub error: Option<String>,
    /// QC figures of a finished subject.
    pub qc: Qc,
    /// The manifest's other columns.
    pub extra: Vec<(String, String)>,
}

fn default_hemi() -> String {
    "lh".into()
}

/// The cohort summary, also written as `DIR/cohort.tsv` and `DIR/cohort.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CohortSummary {
    /// The manifest.
    pub manifest: PathBuf,
    /// The cohort folder when the summary was written.
    pub outdir: PathBuf,
    /// One row per manifest subject, in manifest order.
    pub rows: Vec<CohortRow>,
    /// What went wrong without failing the step (a report page that could not be drawn).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

impl CohortSummary {
    /// Subjects that did not finish (failed or never run).
    pub fn unfinished(&self) -> Vec<&CohortRow> {
        self.rows.iter().filter(|r| r.status != "done").collect()
    }
    /// Reads `DIR/cohort.json`.
    ///
    /// # Errors
    /// [`CohortError::File`] if it is missing or not a cohort summary.
    pub fn read(outdir: &Path) -> Result<Self, CohortError> {
        let p = outdir.join("cohort.json");
        let bytes = std::fs::read(&p).map_err(|e| {
            file_err(
                &p,
                format!(
                    "{e}; run `spdeshape cohort run` (or `cohort summarize`) on this folder first"
                ),
            )
        })?;
        serde_json::from_slice(&bytes)
            .map_err(|e| file_err(&p, format!("not a cohort summary: {e}")))
    }
}

/// `DIR/subjects/ID`.
pub fn subject_dir(outdir: &Path, id: &str) -> PathBuf {
    outdir.join("subjects").join(id)
}
