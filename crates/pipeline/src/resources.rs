//! What one subject will need from a cluster, estimated from its surfaces before it runs:
//! the memory and the time a scheduler job asks for (docs/cohorts.md, "Running on a Slurm
//! cluster"; the model and its calibration are in docs/reference.md, "Resources of a
//! subject").
//!
//! The gray-matter mesh decides both. Its tet count is estimated from the shell's surface
//! vertices `B` (both surfaces after the decimation to `faces` per surface):
//! `T = TETS_PER_BOUNDARY_VERTEX · B`. The peak memory is
//! `BASE_BYTES + BYTES_PER_TET · T · (1 + (k − 50)⁺ / 100)` (the spectrum's factor and
//! Lanczos basis hold the peak; more pairs mean a larger basis), the time
//! `SECONDS_BASE + SECONDS_PER_TET · T + SECONDS_PER_COLLAPSE · D` on 2 cores, `D` the vertices
//! the decimation removes. The constants are fitted to measured runs so that the estimate is
//! above every one of them.
use std::path::Path;

use serde::Serialize;

use crate::gm::read_surface;
use crate::{PipelineError, SubjectSettings};

/// Tets per shell surface vertex: the mesh grows faster than its boundary as the boundary
/// triangles shrink against the thickness (measured 3.2 on fsaverage5, 3.9 / 5.4 / 7.7 on
/// pycortex S1 at 40k / 120k faces / full resolution), so this is the largest, and a
/// little more.
pub const TETS_PER_BOUNDARY_VERTEX: f64 = 9.0;
/// Memory every run holds whatever the mesh (the executable, the surfaces, the buffers;
/// the measured intercept is 84 MiB).
pub const BASE_BYTES: f64 = 100.0 * 1024.0 * 1024.0;
/// Peak bytes per tet at 50 eigenpairs (measured 1.67 KiB per tet from 156k to 2.34M tets).
pub const BYTES_PER_TET: f64 = 1.7 * 1024.0;
/// Seconds of a run beyond the mesh-dependent part.
pub const SECONDS_BASE: f64 = 10.0;
/// Seconds per tet on 2 cores (measured 57 µs per tet at full resolution).
pub const SECONDS_PER_TET: f64 = 50e-6;
/// Seconds per vertex the decimation removes (measured about 90 µs per collapse, half of
/// them on each core's surface).
pub const SECONDS_PER_COLLAPSE: f64 = 60e-6;

/// The estimate of one subject's needs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SubjectResources {
    /// Vertices of the pial surface as read.
    pub surface_vertices: usize,
    /// Shell surface vertices after the decimation (`B`, both surfaces).
    pub boundary_vertices: usize,
    /// Estimated tets of the gray-matter mesh (`T`).
    pub tets: usize,
    /// Estimated peak resident memory of the whole run, bytes (TetGen's child process
    /// included: it runs before the spectrum and needs less).
    pub peak_bytes: u64,
    /// Estimated wall time on 2 cores, seconds.
    pub seconds: f64,
}

impl SubjectResources {
    /// The memory a scheduler job should ask for, MB (10⁶ bytes as Slurm's `--mem` counts
    /// them): the estimate with a quarter more for what it does not model.
    pub fn request_mem_mb(&self) -> u64 {
        (self.peak_bytes as f64 * 1.25 / 1e6).ceil() as u64
    }

    /// The time limit a scheduler job should ask for, minutes, with `threads` cores: the
    /// estimate scaled from 2 cores (the stages that bound it use at most 2), three times
    /// over for slower machines (run times vary up to 3× between days and nodes), at
    /// least 10 minutes.
    pub fn request_runtime_min(&self, threads: usize) -> u64 {
        let scale = if threads >= 2 { 1.0 } else { 2.0 };
        ((self.seconds * scale * 3.0 / 60.0).ceil() as u64).max(10)
    }
}

/// Estimates the needs of the subject of `s` (its pial and white surfaces, with its
/// decimation target and eigenpair count) by reading the two surfaces; see
/// the module's documentation for the model.
///
/// # Errors
/// A surface that cannot be read, or surfaces of different vertex counts
/// ([`PipelineError::Input`], naming the white surface).
pub fn estimate_resources(s: &SubjectSettings) -> Result<SubjectResources, PipelineError> {
    let pial = read_surface(&s.pial)?;
    let white = read_surface(&s.white)?;
    estimate_from(&pial, &white, &s.white, s)
}

fn estimate_from(
    pial: &spdeshape_mesh::TriMesh,
    white: &spdeshape_mesh::TriMesh,
    white_path: &Path,
    s: &SubjectSettings,
) -> Result<SubjectResources, PipelineError> {
    if pial.n_vertices() != white.n_vertices() {
        return Err(PipelineError::Input {
            path: white_path.into(),
            message: format!(
                "has {} vertices where the pial surface has {}; the surfaces of a subject must correspond vertex by vertex",
                white.n_vertices(),
                pial.n_vertices()
            ),
        });
    }
    let faces = pial.n_faces();
    // A closed surface of F triangles has F/2 + 2 vertices (genus 0).
    let kept = s.gm.faces.map_or(faces, |f| f.min(faces));
    let boundary = 2 * (kept.div_ceil(2) + 2).min(pial.n_vertices());
    let removed = (2 * pial.n_vertices()).saturating_sub(boundary) as f64;
    let tets = TETS_PER_BOUNDARY_VERTEX * boundary as f64;
    let extra_pairs = s.eigenpairs.saturating_sub(50) as f64;
    let peak = BASE_BYTES + BYTES_PER_TET * tets * (1.0 + extra_pairs / 100.0);
    Ok(SubjectResources {
        surface_vertices: pial.n_vertices(),
        boundary_vertices: boundary,
        tets: tets.round() as usize,
        peak_bytes: peak.round() as u64,
        seconds: SECONDS_BASE + SECONDS_PER_TET * tets + SECONDS_PER_COLLAPSE * removed,
    })
}
