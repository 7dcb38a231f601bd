//! The one owner of a subject folder's layout: the file of every output of
//! [`crate::run_subject`] ([`SubjectOutputs`]), what a finished subject is, and the summary
//! it writes last ([`Summary`]). The cohort reads subject folders through these names only.
use std::path::{Path, PathBuf};

use serde::Serialize;
use serde_json::Value;

/// Where [`crate::run_subject`] writes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SubjectOutputs {
    /// Gray-matter tet mesh with its labels.
    pub gm: PathBuf,
    /// Meshing report.
    pub gm_report: PathBuf,
    /// Spectrum base name: `spectrum.tsv`, `spectrum.npy`, `spectrum.json`.
    pub spectrum: PathBuf,
    /// Thickness per input-surface vertex (NaN on the medial wall; docs/math.md §2.5).
    pub thickness: PathBuf,
    /// The tet mesh with `heat` and `thickness` point fields.
    pub thickness_mesh: PathBuf,
    /// tHFS, pairs by steps.
    pub thfs: PathBuf,
    /// tHFS vector form (2 principal axes).
    pub thfs_vector: PathBuf,
    /// SIWKS, vertices by energies.
    pub siwks: PathBuf,
    /// Landmarks: order, vertex, variance.
    pub landmarks: PathBuf,
    /// The mesh with the saliency fields.
    pub saliency: PathBuf,
    /// The summary.
    pub summary: PathBuf,
    /// The report page (stages, warnings, pictures), redrawn when a stage ran.
    pub report: PathBuf,
}

/// One stage in the summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StageRecord {
    /// Stage name.
    pub stage: &'static str,
    /// Whether it ran now (`false`: done before with the same key, skipped).
    pub ran: bool,
    /// `"ran"` or `"skipped (done before)"`.
    pub status: &'static str,
    /// Seconds it took, when it ran.
    pub seconds: Option<f64>,
    /// What it reported (counts, residuals, means).
    pub details: Value,
}

/// What [`crate::run_subject`] did (also written as `summary.json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// Pial input.
    pub pial: PathBuf,
    /// White input.
    pub white: PathBuf,
    /// Output folder.
    pub outdir: PathBuf,
    /// The stages in order.
    pub stages: Vec<StageRecord>,
    /// Every setting the outputs depend on: the mesh settings, the operators (mass,
    /// stiffness scale), the non-null eigenpairs K, the tHFS steps, the SIWKS normalization
    /// and energies, the landmark kernel (method, neighbourhood size B, PPD variant, weight
    /// rule, normalization, direct and geodesic modes).
    pub settings: Value,
    /// Seconds in all.
    pub seconds: f64,
    /// Every warning, prefixed by its stage.
    pub warnings: Vec<String>,
}

/// The file names of a subject folder, as [`SubjectOutputs::in_folder`] joins them.
/// File name: The gray-matter tet mesh.
pub const GM: &str = "gm.vtu";
/// File name: The meshing report.
pub const GM_REPORT: &str = "gm.json";
/// File name: The spectrum base name (`.tsv`, `.npy`, `.json`).
pub const SPECTRUM: &str = "spectrum";
/// File name: Thickness per input-surface vertex.
pub const THICKNESS: &str = "thickness.shape.gii";
/// File name: The tet mesh with `heat` and `thickness`.
pub const THICKNESS_MESH: &str = "thickness.vtu";
/// File name: tHFS.
pub const THFS: &str = "thfs.npy";
/// File name: tHFS vector form.
pub const THFS_VECTOR: &str = "thfs.vector.npy";
/// File name: SIWKS.
pub const SIWKS: &str = "siwks.npy";
/// File name: Landmarks.
pub const LANDMARKS: &str = "landmarks.tsv";
/// File name: The mesh with the saliency fields.
pub const SALIENCY: &str = "saliency.vtu";
/// File name: The summary, written last.
pub const SUMMARY: &str = "summary.json";
/// File name: The report page.
pub const REPORT: &str = "report.html";

impl SubjectOutputs {
    /// The files of a subject folder `dir`.
    pub fn in_folder(dir: &Path) -> SubjectOutputs {
        let o = |n: &str| dir.join(n);
        SubjectOutputs {
            gm: o(GM),
            gm_report: o(GM_REPORT),
            spectrum: o(SPECTRUM),
            thickness: o(THICKNESS),
            thickness_mesh: o(THICKNESS_MESH),
            thfs: o(THFS),
            thfs_vector: o(THFS_VECTOR),
            siwks: o(SIWKS),
            landmarks: o(LANDMARKS),
            saliency: o(SALIENCY),
            summary: o(SUMMARY),
            report: o(REPORT),
        }
    }

    /// Whether the pipeline finished in this folder: its summary, written after every
    /// stage, exists.
    pub fn is_finished(&self) -> bool {
        self.summary.is_file()
    }
}
