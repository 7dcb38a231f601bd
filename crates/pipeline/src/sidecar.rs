//! Settings sidecars: a fields-only output (`.npy`, `.tsv`, `.shape.gii`, a FreeSurfer curv
//! file) cannot carry metadata, so the settings it depends on go into a JSON file beside it
//! (as BIDS does, with a `.settings.json` suffix so that it never replaces another JSON file
//! such as a meshing report or a spectrum header): `thfs.npy` gets `thfs.settings.json`,
//! `lh.thickness` gets `lh.thickness.settings.json`. Mesh outputs carry the same entries as
//! `spdeshape:KEY` metadata.

use std::path::{Path, PathBuf};

use spdeshape_io::{Data, Format, WriteOptions};
use spdeshape_mesh::{Field, Fields};

use crate::error::file_err;
use crate::PipelineError;

/// The sidecar of `output`: its name without a known data extension, plus
/// `.settings.json`.
pub fn path_of(output: &Path) -> PathBuf {
    let name = output
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let lower = name.to_ascii_lowercase();
    let stem = [".shape.gii", ".func.gii", ".gii", ".npy", ".tsv"]
        .iter()
        .find(|e| lower.ends_with(*e))
        .map(|e| name[..name.len() - e.len()].to_string())
        .unwrap_or(name);
    output.with_file_name(format!("{stem}.settings.json"))
}

/// Writes the sidecar of `output` (atomically) with `settings` and the command that made it.
///
/// # Errors
/// The writer's error.
pub fn write(
    output: &Path,
    command: &str,
    settings: &[(&str, String)],
) -> Result<(), PipelineError> {
    let mut m = serde_json::Map::new();
    m.insert("made_by".into(), format!("spdeshape {command}").into());
    for (k, v) in settings {
        m.insert((*k).into(), v.clone().into());
    }
    let path = path_of(output);
    let body =
        serde_json::to_vec_pretty(&serde_json::Value::Object(m)).map_err(|e| file_err(&path, e))?;
    spdeshape_io::write_bytes(&path, &body)?;
    Ok(())
}

/// Whether `path` is a fields-only output (`.npy`, `.tsv`, a FreeSurfer curv file,
/// `.shape.gii`, `.func.gii`): it gets the per-vertex fields alone; every other format
/// gets the mesh with the fields.
pub fn is_fields_only(path: &Path) -> bool {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    matches!(
        Format::from_path(path),
        Some(Format::Npy | Format::Tsv | Format::FreeSurferCurv)
    ) || name.ends_with(".shape.gii")
        || name.ends_with(".func.gii")
}

/// Writes `fields` (one row per vertex) alone to `output`, and, unless `settings` is
/// empty, its sidecar ([`write`]) naming `command`.
///
/// # Errors
/// Fields of different row counts or names used twice; the writers' errors.
pub fn write_fields(
    output: &Path,
    fields: Vec<Field>,
    command: &str,
    settings: &[(&str, String)],
) -> Result<(), PipelineError> {
    let rows = fields.first().map(|f| f.values.rows()).unwrap_or(0);
    let mut fs = Fields::new(rows, true);
    for f in fields {
        fs.insert(f)?;
    }
    spdeshape_io::write(output, &Data::Fields(fs), &WriteOptions::default())?;
    if !settings.is_empty() {
        write(output, command, settings)?;
    }
    Ok(())
}

/// Writes new per-vertex fields of `data`'s mesh: alone to a fields-only output
/// ([`is_fields_only`], with the sidecar of `settings`), else with the mesh, whose metadata
/// then records `settings` as `spdeshape:KEY` entries (what the fields depend on).
///
/// # Errors
/// [`PipelineError::Input`] when `data` is not a triangle or tet mesh; as [`write_fields`].
pub fn write_mesh_fields(
    data: &Data,
    new: Vec<Field>,
    output: &Path,
    command: &str,
    settings: &[(&str, String)],
) -> Result<(), PipelineError> {
    if is_fields_only(output) {
        return write_fields(output, new, command, settings);
    }
    let mut d = data.clone();
    let fs = match &mut d {
        Data::Tri(m) => m.point_fields_mut(),
        Data::Tet(m) => m.point_fields_mut(),
        other => {
            return Err(PipelineError::Input {
                path: output.to_path_buf(),
                message: format!(
                    "per-vertex fields need a triangle or tetrahedral mesh, not a {}",
                    other.kind_name()
                ),
            })
        }
    };
    for f in new {
        fs.insert(f)?;
    }
    record(&mut d, settings);
    spdeshape_io::write(output, &d, &WriteOptions::default())?;
    Ok(())
}

/// Records `settings` in a mesh's metadata as `spdeshape:KEY` entries (nothing for data
/// without metadata).
pub fn record(data: &mut Data, settings: &[(&str, String)]) {
    if let Some(md) = data.metadata_mut() {
        for (k, v) in settings {
            md.insert(format!("spdeshape:{k}"), v.clone());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sidecar_names() {
        for (out, want) in [
            ("a/thfs.npy", "a/thfs.settings.json"),
            ("a/thfs.vector.npy", "a/thfs.vector.settings.json"),
            ("lh.thick.shape.gii", "lh.thick.settings.json"),
            ("lh.thickness", "lh.thickness.settings.json"),
            ("x.TSV", "x.settings.json"),
        ] {
            assert_eq!(path_of(Path::new(out)), PathBuf::from(want), "{out}");
        }
    }
}
