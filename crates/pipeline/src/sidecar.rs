//! Settings sidecars: a fields-only output (`.npy`, `.tsv`, `.shape.gii`, a FreeSurfer curv
//! file) cannot carry metadata, so the settings it depends on go into a JSON file beside it
//! (as BIDS does, with a `.settings.json` suffix so that it never replaces another JSON file
//! such as a meshing report or a spectrum header): `thfs.npy` gets `thfs.settings.json`,
//! `lh.thickness` gets `lh.thickness.settings.json`. Mesh outputs carry the same entries as
//! `spdeshape:KEY` metadata.

use std::path::{Path, PathBuf};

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
