//! Landmark outputs: the selection table and the per-vertex fields.

use std::path::Path;

use spdeshape_io::{Data, WriteOptions};
use spdeshape_landmarks::{KernelSpec, Landmarks, Selection};
use spdeshape_mesh::{Field, Fields};
use spdeshape_names::Named;

use crate::PipelineError;

/// Writes the selection as a table (`.tsv`): `order` (0-based), `vertex`, `variance` (the
/// posterior variance at selection, or the saliency for mesh saliency).
///
/// # Errors
/// The writer's error.
pub fn write_selection(path: &Path, sel: &Selection) -> Result<(), PipelineError> {
    let m = sel.landmarks.len();
    let mut fs = Fields::new(m, false);
    fs.insert(Field::scalar("order", (0..m).map(|i| i as f64).collect()).integer())?;
    fs.insert(
        Field::scalar("vertex", sel.landmarks.iter().map(|&v| v as f64).collect()).integer(),
    )?;
    fs.insert(Field::scalar("variance", sel.variances.clone()))?;
    spdeshape_io::write(path, &Data::Fields(fs), &WriteOptions::default())?;
    Ok(())
}

/// The landmark vertices of a selection table written by [`write_selection`] (its
/// `vertex` column), in order, each checked to be a vertex index below `n`.
///
/// # Errors
/// An unreadable file, no `vertex` column, or a value that is not a vertex of the mesh
/// (the message names the row).
pub fn read_selection(path: &Path, n: usize) -> Result<Vec<usize>, PipelineError> {
    let data = spdeshape_io::read(path, &spdeshape_io::ReadOptions::default())?.data;
    let col = data
        .point_fields()
        .get("vertex")
        .ok_or_else(|| PipelineError::Input {
            path: path.into(),
            message: "no vertex column (write it with `spdeshape landmarks`)".into(),
        })?;
    col.values
        .as_slice()
        .iter()
        .enumerate()
        .map(|(row, &v)| {
            if v >= 0.0 && v.fract() == 0.0 && v < n as f64 {
                Ok(v as usize)
            } else {
                Err(PipelineError::Input {
                    path: path.into(),
                    message: format!(
                        "row {}: landmark vertex {v} is not a vertex of the mesh ({n} vertices, 0-based)",
                        row + 1
                    ),
                })
            }
        })
        .collect()
}

/// `data` with the landmark fields added: for a GP method `saliency` (the posterior
/// variance after the selection), `prior_variance` (`diag K`) and `landmark_order` (the
/// 0-based order, −1 elsewhere); for mesh saliency `mesh_saliency`.
///
/// # Errors
/// [`PipelineError::Setting`] when `data` holds no shape, or its vertex count differs.
pub fn landmark_fields(mut data: Data, lm: &Landmarks) -> Result<Data, PipelineError> {
    let n = lm.selection.residual.len();
    let pf = data.point_fields_mut().ok_or_else(|| {
        PipelineError::Setting("landmark fields need a mesh or a point cloud".into())
    })?;
    if let Some(s) = &lm.mesh_saliency {
        pf.insert(Field::scalar("mesh_saliency", s.clone()))?;
        return Ok(data);
    }
    let mut order = vec![-1.0; n];
    for (i, &v) in lm.selection.landmarks.iter().enumerate() {
        order[v as usize] = i as f64;
    }
    pf.insert(Field::scalar("saliency", lm.selection.residual.clone()))?;
    if let Some(p) = &lm.prior {
        pf.insert(Field::scalar("prior_variance", p.clone()))?;
    }
    pf.insert(Field::scalar("landmark_order", order).integer())?;
    Ok(data)
}

/// What a selection depends on, as the `spdeshape:KEY` metadata of a landmark mesh
/// (`landmarks --fields`): the method, the neighbours `B` (the method's default when not
/// given), the PPD variant, the weight, the normalization, `direct`, `geodesic` and the
/// greedy `drop`.
pub fn landmark_settings(spec: &KernelSpec, drop: f64) -> Vec<(&'static str, String)> {
    let b = spec.neighbours.unwrap_or(spec.method.default_neighbours());
    vec![
        ("landmark_method", spec.method.name().to_string()),
        ("neighbours", b.to_string()),
        ("ppd_variant", format!("{:?}", spec.ppd_variant)),
        ("weight", format!("{:?}", spec.weight)),
        ("normalize", format!("{:?}", spec.normalize)),
        ("direct", spec.direct.to_string()),
        ("geodesic", spec.geodesic.to_string()),
        ("drop", drop.to_string()),
    ]
}
