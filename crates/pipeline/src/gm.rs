//! The gray-matter tet mesh of a pial and a white surface, from files: read the surfaces
//! and the cortex mask, check TetGen first, run [`spdeshape_meshgen::generate`], write the
//! mesh and its report.

use std::path::{Path, PathBuf};

use serde::Serialize;
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_mesh::{TetMesh, TriMesh};
use spdeshape_meshgen::{CortexMask, GmParams, GmReport, RepairParams, TetParams};
use spdeshape_tetgen::TetgenExe;

use crate::PipelineError;

/// Settings of the gray-matter mesh. `Default` gives the documented defaults.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GmSettings {
    /// Cortex mask: a FreeSurfer `.label` (listed vertices are cortex) or a per-vertex file
    /// (non-zero is cortex); `None`: vertices where pial and white coincide are the wall.
    pub mask: Option<PathBuf>,
    /// Distance at or below which pial and white coincide (`None`: a quarter of the mean
    /// pial edge length).
    pub wall_tol: Option<f64>,
    /// Decimate both surfaces to this many faces each first (the thesis: 120000).
    pub faces: Option<usize>,
    /// Maximum tet volume (mm³ for FreeSurfer input); `None` for no bound. Default 0.8.
    pub max_volume: Option<f64>,
    /// Radius-edge ratio bound of TetGen's quality refinement (1.2).
    pub radius_edge: f64,
    /// Repair rounds (3).
    pub rounds: usize,
    /// Distance a marked vertex moves along its normal per round (0.5).
    pub push: f64,
    /// Escalation rounds of each kind when the push rounds leave defects (8; 0: none).
    pub escalate: usize,
    /// The most a push round or a smoothing step moves a vertex from where it started (2.0).
    pub max_move: f64,
    /// Rounds of local remeshing when the moves leave defects (4; 0: none): collapses of
    /// the smallest triangles still involved, on both surfaces, then the repair again.
    pub remesh: usize,
    /// Seconds TetGen may run, its retries included (1800).
    pub time_limit: f64,
    /// TetGen executable; `None`: `$SPDESHAPE_TETGEN`, else `tetgen` on the `PATH`.
    pub tetgen: Option<PathBuf>,
}

impl Default for GmSettings {
    fn default() -> Self {
        GmSettings {
            mask: None,
            wall_tol: None,
            faces: None,
            max_volume: Some(0.8),
            radius_edge: 1.2,
            rounds: 3,
            push: 0.5,
            escalate: 8,
            max_move: 2.0,
            remesh: 4,
            time_limit: 1800.0,
            tetgen: None,
        }
    }
}

impl GmSettings {
    /// The TetGen executable these settings name, checked to exist.
    ///
    /// # Errors
    /// [`PipelineError::Meshgen`] saying how to install TetGen when it is missing.
    pub fn tetgen(&self) -> Result<TetgenExe, PipelineError> {
        let mut t = TetgenExe::default();
        if let Some(p) = &self.tetgen {
            t.program = p.clone();
        }
        t.program = t.locate()?;
        Ok(t)
    }

    /// The meshing parameters.
    ///
    /// # Errors
    /// [`PipelineError::Setting`] for a push or a move cap that is not a finite distance
    /// `>= 0`.
    pub fn params(&self) -> Result<GmParams, PipelineError> {
        if !(self.push.is_finite() && self.push >= 0.0) {
            return Err(PipelineError::Setting(format!(
                "the push must be a finite distance >= 0, got {}",
                self.push
            )));
        }
        if !(self.max_move.is_finite() && self.max_move >= 0.0) {
            return Err(PipelineError::Setting(format!(
                "the largest escalation move must be a finite distance >= 0, got {}",
                self.max_move
            )));
        }
        Ok(GmParams {
            target_faces: self.faces,
            repair: RepairParams {
                rounds: self.rounds,
                push: self.push,
                escalate: self.escalate,
                max_move: self.max_move,
                remesh: self.remesh,
                ..RepairParams::default()
            },
            tet: TetParams {
                radius_edge: self.radius_edge,
                max_volume: self.max_volume.filter(|&v| v > 0.0),
                time_limit: self.time_limit,
                ..TetParams::default()
            },
        })
    }
}

/// Reads `path` and takes what `pick` accepts; anything else is an [`PipelineError::Input`]
/// saying `want` and what the file holds.
fn read_as<T>(
    path: &Path,
    want: &str,
    pick: impl FnOnce(Data) -> Option<T>,
) -> Result<T, PipelineError> {
    let data = spdeshape_io::read(path, &ReadOptions::default())?.data;
    let kind = data.kind_name();
    pick(data).ok_or_else(|| PipelineError::Input {
        path: path.into(),
        message: format!("expected {want}, found a {kind}"),
    })
}

/// Reads a triangle surface.
///
/// # Errors
/// The reader's error, or [`PipelineError::Input`] when the file holds something else.
pub fn read_surface(path: &Path) -> Result<TriMesh, PipelineError> {
    read_as(path, "a triangle surface", |d| match d {
        Data::Tri(m) => Some(m),
        _ => None,
    })
}

/// Reads a tet mesh (a gray-matter one as `gm-mesh` writes it, for the thickness, tHFS and
/// M-GP).
///
/// # Errors
/// The reader's error, or [`PipelineError::Input`] when the file holds something else.
pub fn read_tet(path: &Path) -> Result<TetMesh, PipelineError> {
    read_as(
        path,
        "a tet mesh (make a gray-matter one with `spdeshape gm-mesh`)",
        |d| match d {
            Data::Tet(m) => Some(m),
            _ => None,
        },
    )
}

/// The cortex mask of `n` vertices from a FreeSurfer label (the vertices listed are
/// cortex) or from any per-vertex file (non-zero is cortex).
///
/// # Errors
/// [`PipelineError::Input`] for an index out of range or a file of another length.
pub fn read_mask(path: &Path, n: usize) -> Result<CortexMask, PipelineError> {
    Ok(CortexMask::Given(
        read_cortex(path, n)?,
        path.display().to_string(),
    ))
}

/// The cortex of `n` vertices (`true` = cortex) from a FreeSurfer label or a per-vertex
/// file, as [`read_mask`].
///
/// # Errors
/// As [`read_mask`].
pub fn read_cortex(path: &Path, n: usize) -> Result<Vec<bool>, PipelineError> {
    let input = |message: String| PipelineError::Input {
        path: path.into(),
        message,
    };
    let is_label = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("label"));
    let m = if is_label {
        let ids = spdeshape_io::read_label(path)?;
        let mut m = vec![false; n];
        for (i, &v) in ids.iter().enumerate() {
            if v as usize >= n {
                return Err(input(format!(
                    "entry {} names vertex {v}, but the surfaces have {n} vertices; is the label of this subject and hemisphere?",
                    i + 1
                )));
            }
            m[v as usize] = true;
        }
        m
    } else {
        let data = spdeshape_io::read(path, &ReadOptions::default())?.data;
        let f = data
            .point_fields()
            .iter()
            .next()
            .ok_or_else(|| input("holds no per-vertex values to use as a mask".into()))?;
        if f.values.rows() != n || f.values.dim() != 1 {
            return Err(input(format!(
                "the mask has {} rows of {} values; it needs one value for each of the {n} vertices",
                f.values.rows(),
                f.values.dim()
            )));
        }
        f.values.as_slice().iter().map(|&x| x != 0.0).collect()
    };
    Ok(m)
}

/// The gray-matter mesh of the surfaces in `pial` and `white`. TetGen is located before
/// anything is read, so a missing TetGen fails at once. `progress` hears each stage's name.
///
/// # Errors
/// TetGen missing, unreadable inputs, a bad setting, or a failed meshing stage (the
/// message names the surfaces).
pub fn gray_matter(
    pial: &Path,
    white: &Path,
    settings: &GmSettings,
    progress: &mut dyn FnMut(&str),
) -> Result<(TetMesh, GmReport), PipelineError> {
    let tet = settings.tetgen()?;
    let params = settings.params()?;
    let p = read_surface(pial)?;
    let w = read_surface(white)?;
    let cortex = match &settings.mask {
        Some(m) => read_mask(m, p.n_vertices())?,
        None => CortexMask::Auto {
            wall_tol: settings.wall_tol,
        },
    };
    let (mut mesh, report) = spdeshape_meshgen::generate(&p, &w, &cortex, &params, &tet, progress)
        .map_err(|e| PipelineError::Input {
            path: pial.into(),
            message: format!("gray-matter mesh with {}: {e}", white.display()),
        })?;
    // Where the input surfaces are, for locating the input vertices the mesh does not keep
    // (docs/math.md §2.5) when the thickness is measured later from the mesh alone.
    for (key, path) in [
        ("spdeshape:input_pial", pial),
        ("spdeshape:input_white", white),
    ] {
        let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
        mesh.metadata.insert(key.into(), abs.display().to_string());
    }
    Ok((mesh, report))
}

/// The input surfaces of the gray-matter mesh `mesh` for locating the input vertices it does
/// not keep: `pial` and `white` when given, else the files the mesh records
/// (`spdeshape:input_pial`, `spdeshape:input_white`, which `gm-mesh` and `subject` write);
/// `None` when the mesh keeps every cortex input vertex and none is given.
///
/// # Errors
/// An unreadable surface; a decimated mesh whose input surfaces are neither given nor
/// recorded ([`PipelineError::Input`] naming the mesh and how to give them).
pub fn input_surfaces(
    mesh_path: &Path,
    mesh: &TetMesh,
    needed: bool,
    pial: Option<&Path>,
    white: Option<&Path>,
) -> Result<Option<(TriMesh, TriMesh)>, PipelineError> {
    let recorded = |key: &str| mesh.metadata.get(key).map(PathBuf::from);
    let (p, w) = match (pial, white) {
        (Some(p), Some(w)) => (p.to_path_buf(), w.to_path_buf()),
        _ if !needed => return Ok(None),
        _ => match (recorded("spdeshape:input_pial"), recorded("spdeshape:input_white")) {
            (Some(p), Some(w)) if p.exists() && w.exists() => (p, w),
            (Some(p), Some(_)) => {
                return Err(PipelineError::Input {
                    path: mesh_path.into(),
                    message: format!(
                        "the mesh does not keep every cortex vertex of its input surfaces, and the surfaces it was made from ({} and its white surface) are not there any more; give them with --pial and --white (in Python pial= and white=)",
                        p.display()
                    ),
                })
            }
            _ => {
                return Err(PipelineError::Input {
                    path: mesh_path.into(),
                    message: "the mesh does not keep every cortex vertex of its input surfaces and does not say which files they were; give them with --pial and --white (in Python pial= and white=), or write the mesh with its fields (.vtu) instead".into(),
                })
            }
        },
    };
    Ok(Some((read_surface(&p)?, read_surface(&w)?)))
}

/// [`gray_matter`] of surfaces already in memory (the Python package's entry), with the
/// cortex mask given directly; `settings.mask` is not read.
///
/// # Errors
/// TetGen missing, a bad setting, or a failed meshing stage ([`PipelineError::Meshgen`]).
pub fn gray_matter_of(
    pial: &TriMesh,
    white: &TriMesh,
    cortex: &CortexMask,
    settings: &GmSettings,
    progress: &mut dyn FnMut(&str),
) -> Result<(TetMesh, GmReport), PipelineError> {
    let tet = settings.tetgen()?;
    let params = settings.params()?;
    Ok(spdeshape_meshgen::generate(
        pial, white, cortex, &params, &tet, progress,
    )?)
}

/// The default report path of a mesh output: the output with its last extension replaced
/// by `.json` (`lh.gm.vtu` gives `lh.gm.json`, `gm.vtu` gives `gm.json`).
pub fn report_path(output: &Path) -> PathBuf {
    let name = output
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let stem = name
        .rsplit_once('.')
        .map(|(s, _)| s.to_string())
        .unwrap_or(name);
    let stem = if stem.is_empty() { "gm".into() } else { stem };
    output.with_file_name(format!("{stem}.json"))
}

/// Writes the mesh and its JSON report (each atomically) and gives the mesh back, so a
/// caller that goes on with it need not read it again.
///
/// # Errors
/// The writer's error.
pub fn write_gray_matter(
    mesh: TetMesh,
    report: &GmReport,
    output: &Path,
    report_file: &Path,
) -> Result<TetMesh, PipelineError> {
    let json =
        serde_json::to_vec_pretty(report).map_err(|e| crate::error::file_err(report_file, e))?;
    let data = Data::Tet(mesh);
    spdeshape_io::write(output, &data, &WriteOptions::default())?;
    spdeshape_io::write_bytes(report_file, &json)?;
    let Data::Tet(mesh) = data else {
        unreachable!("built as a tet mesh above")
    };
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn report_paths() {
        assert_eq!(
            report_path("a/lh.gm.vtu".as_ref()),
            PathBuf::from("a/lh.gm.json")
        );
        assert_eq!(report_path("gm.vtu".as_ref()), PathBuf::from("gm.json"));
        assert_eq!(report_path("a/mesh".as_ref()), PathBuf::from("a/mesh.json"));
    }

    #[test]
    fn missing_tetgen_fails_before_reading_anything() {
        let s = GmSettings {
            tetgen: Some("/nonexistent/tetgen".into()),
            ..Default::default()
        };
        let e = gray_matter(
            "/nonexistent/pial.gii".as_ref(),
            "/nonexistent/white.gii".as_ref(),
            &s,
            &mut |_| {},
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("apt-get install tetgen"), "{e}");
    }

    #[test]
    fn bad_push_is_a_setting_error() {
        let s = GmSettings {
            push: f64::NAN,
            ..Default::default()
        };
        assert!(matches!(s.params(), Err(PipelineError::Setting(_))));
    }
}
