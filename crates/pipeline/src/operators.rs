//! Per-mesh solvers of a file's contents, whatever mesh kind it holds: one place for the
//! dispatch on [`Data`] that the command line, Python and the benchmarks share.
use spdeshape_descriptors::{GeodesicParams, HeatGeodesics};
use spdeshape_fem::{assemble_tet, assemble_tri, FemOperators, FemParams};
use spdeshape_io::Data;

use crate::PipelineError;

/// The P1 stiffness and mass of a triangle or tet mesh (docs/math.md §1). `name` (a file
/// name) goes into the error for any other contents.
///
/// # Errors
/// [`PipelineError::Setting`] for a point cloud or fields; assembly errors.
pub fn operators(
    data: &Data,
    name: &str,
    params: &FemParams,
) -> Result<FemOperators, PipelineError> {
    Ok(match data {
        Data::Tri(m) => assemble_tri(m, params)?,
        Data::Tet(m) => assemble_tet(m, params)?,
        other => {
            return Err(PipelineError::Setting(format!(
                "the operators need a triangle or tetrahedral mesh, but {name} holds a {}",
                other.kind_name()
            )))
        }
    })
}

/// The heat-method geodesic solver (docs/math.md §5) of a triangle or tet mesh.
///
/// # Errors
/// [`PipelineError::Setting`] for a point cloud or fields; the solver's errors.
pub fn heat_geodesics(
    data: &Data,
    name: &str,
    params: &GeodesicParams,
) -> Result<HeatGeodesics, PipelineError> {
    Ok(match data {
        Data::Tri(mesh) => HeatGeodesics::for_tri_with(mesh, params)?,
        Data::Tet(mesh) => HeatGeodesics::for_tet_with(mesh, params)?,
        other => {
            return Err(PipelineError::Setting(format!(
                "geodesic distances need a triangle or tetrahedral mesh, but {name} holds a {}",
                other.kind_name()
            )))
        }
    })
}
