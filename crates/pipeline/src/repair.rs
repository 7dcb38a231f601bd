//! `--repair` on whatever mesh a file holds (`spdeshape_mesh::repair`), and the two tables
//! it leaves beside an output: `OUT.vertex_map.tsv` (input vertex, output vertex or -1)
//! and `OUT.repair.tsv` (each change).
use std::path::{Path, PathBuf};

use spdeshape_io::Data;
use spdeshape_mesh::repair::{repair_tet, repair_tri, RepairOptions, RepairReport};

use crate::PipelineError;

/// What a repair changed, and the element kind it names in its tables.
#[derive(Clone, Debug)]
pub struct Repair {
    /// Every change, and the vertex map.
    pub report: RepairReport,
    /// `triangle` or `tetrahedron`.
    pub element: &'static str,
}

/// Repairs a triangle or tet mesh ([`repair_tri`], [`repair_tet`]).
///
/// # Errors
/// [`spdeshape_mesh::MeshError::Repair`] for data that is not a triangle or tet mesh; the
/// repair's errors.
pub fn repair(data: Data, options: &RepairOptions) -> Result<(Data, Repair), PipelineError> {
    let (data, report, element) = match data {
        Data::Tri(m) => {
            let (r, rep) = repair_tri(&m, options)?;
            (Data::Tri(r), rep, "triangle")
        }
        Data::Tet(m) => {
            let (r, rep) = repair_tet(&m, options)?;
            (Data::Tet(r), rep, "tetrahedron")
        }
        other => {
            return Err(spdeshape_mesh::MeshError::Repair(format!(
                "it works on triangle and tet meshes, not on point clouds or per-vertex fields; this input is a {}",
                other.kind_name()
            ))
            .into())
        }
    };
    Ok((data, Repair { report, element }))
}

impl Repair {
    /// The repaired mesh's vertex of input vertex `v`.
    ///
    /// # Errors
    /// [`PipelineError::Setting`] when `v` was dropped by the repair or is out of range.
    pub fn vertex(&self, v: usize) -> Result<usize, PipelineError> {
        match self.report.vertex_map.get(v) {
            Some(Some(j)) => Ok(*j as usize),
            Some(None) => Err(PipelineError::Setting(format!(
                "vertex {v} was dropped by --repair (no kept element uses it); choose another vertex"
            ))),
            None => Err(PipelineError::Setting(format!(
                "vertex {v} is out of range: the mesh has {} vertices",
                self.report.vertex_map.len()
            ))),
        }
    }

    /// Writes `OUT.vertex_map.tsv` and `OUT.repair.tsv` beside `out` (its extension
    /// replaced), each atomically, and returns their paths.
    ///
    /// # Errors
    /// Write errors, naming the file.
    pub fn write_beside(&self, out: &Path) -> Result<(PathBuf, PathBuf), PipelineError> {
        let stem = out.with_extension("");
        let name = |suffix: &str| {
            let mut s = stem.clone().into_os_string();
            s.push(suffix);
            PathBuf::from(s)
        };
        let (map, changes) = (name(".vertex_map.tsv"), name(".repair.tsv"));
        spdeshape_io::write_bytes(&map, self.report.vertex_map_tsv().as_bytes())?;
        spdeshape_io::write_bytes(&changes, self.report.to_tsv(self.element).as_bytes())?;
        Ok((map, changes))
    }
}
