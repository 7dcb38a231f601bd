//! Spectrum files: the one reader and writer of a stored [`Spectrum`].
//!
//! A spectrum with base name `BASE` is three files:
//! * `BASE.tsv`: columns `index`, `eigenvalue`, `residual` (`‖Kφ − λMφ‖ / (max(λ,u) ‖Mφ‖), u = |Ω|^(−2/d)`),
//!   one row per pair, ascending;
//! * `BASE.npy`: the `#V by k` eigenvectors (`f64`, row-major), `M`-orthonormal;
//! * `BASE.json`: the header ([`SpectrumHeader`]): format name and version, the mass
//!   matrix, stiffness scale, shift, counts, and the fingerprint of the mesh
//!   ([`spdeshape_mesh::MeshRef::fingerprint`]), so a stored spectrum is never used with
//!   another mesh or other operators by mistake.
//!
//! The TSV and the NPY stay plain tables for numpy, pandas and MATLAB; the header is a
//! separate file so they need no comment syntax.

use spdeshape_names::Named;
use std::path::{Path, PathBuf};

use faer::Mat;
use serde::{Deserialize, Serialize};
use spdeshape_fem::FemParams;
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_mesh::{Field, Fields, MeshRef};

use crate::{EigenReport, Spectrum, SpectrumError};

/// The `format` value of every header.
pub const FORMAT_NAME: &str = "spdeshape-spectrum";
/// The header version this build writes and reads.
pub const FORMAT_VERSION: u32 = 1;

/// What a stored spectrum was computed from (`BASE.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpectrumHeader {
    /// Always [`FORMAT_NAME`].
    pub format: String,
    /// [`FORMAT_VERSION`] when written.
    pub version: u32,
    /// Mass matrix name (`consistent`, `lumped`, `thesis-eq4.5`, `thesis-eq4.14`).
    pub mass: String,
    /// Stiffness scale (1 is the P1 stiffness).
    pub stiffness_scale: f64,
    /// The shift used by the solver.
    pub sigma: f64,
    /// Eigenpairs stored (including the null pairs).
    pub k: usize,
    /// Vertices (rows of the eigenvectors).
    pub vertices: usize,
    /// Eigenvalues found to be zero (one per connected component).
    pub zero_eigenvalues: usize,
    /// Largest residual.
    pub max_residual: f64,
    /// Fingerprint of the mesh.
    pub mesh_fingerprint: String,
    /// The inertia certificates of the solve ([`crate::Certificate`]), one per connected
    /// component solved by Lanczos; absent when none was made (dense solve, or
    /// `--certify false`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub certificates: Vec<crate::Certificate>,
}

impl SpectrumHeader {
    /// The header of `spec`, computed on `mesh` with `fem` by a solve that reported `report`.
    pub fn new(mesh: MeshRef<'_>, fem: &FemParams, spec: &Spectrum, report: &EigenReport) -> Self {
        SpectrumHeader {
            format: FORMAT_NAME.into(),
            version: FORMAT_VERSION,
            mass: fem.mass.name().into(),
            stiffness_scale: fem.stiffness_scale,
            sigma: report.diagnostics.sigma,
            k: spec.values.len(),
            vertices: spec.vectors.nrows(),
            zero_eigenvalues: report.diagnostics.zero_eigenvalues,
            max_residual: report.diagnostics.max_residual,
            mesh_fingerprint: mesh.fingerprint(),
            certificates: report.diagnostics.certificates.clone(),
        }
    }
}

/// `BASE.ext`, appended (so `lh.pial.spectrum` gives `lh.pial.spectrum.tsv`).
pub fn path_with(base: &Path, ext: &str) -> PathBuf {
    PathBuf::from(format!("{}.{ext}", base.display()))
}

/// The base name of a spectrum output: `OUT` without a `.tsv`, `.npy` or `.json`
/// extension.
pub fn base_of(out: &Path) -> PathBuf {
    match out.extension().and_then(|e| e.to_str()) {
        Some("tsv") | Some("npy") | Some("json") => out.with_extension(""),
        _ => out.to_path_buf(),
    }
}

/// The eigenvectors as per-vertex fields `phi_00`, `phi_01`, ... (zero-padded to the
/// width of the largest index), one per pair.
pub fn eigenvector_fields(spec: &Spectrum) -> Vec<Field> {
    let k = spec.values.len();
    let width = format!("{}", k.saturating_sub(1)).len();
    (0..k)
        .map(|j| {
            let col: Vec<f64> = (0..spec.vectors.nrows())
                .map(|i| spec.vectors[(i, j)])
                .collect();
            Field::scalar(format!("phi_{j:0width$}"), col)
        })
        .collect()
}

/// A dense `n by t` matrix as one per-vertex field (a scalar field when `t = 1`), rows
/// the vertices.
pub fn matrix_field(name: &str, m: &Mat<f64>) -> Field {
    let (n, t) = (m.nrows(), m.ncols());
    let data: Vec<f64> = (0..n)
        .flat_map(|i| (0..t).map(move |j| m[(i, j)]))
        .collect();
    if t == 1 {
        Field::scalar(name, data)
    } else {
        Field::vector(name, t, data)
    }
}

fn file_err(path: &Path, what: impl std::fmt::Display) -> SpectrumError {
    SpectrumError::File(format!("{}: {what}", path.display()))
}

/// Writes `BASE.tsv`, `BASE.npy` and `BASE.json`, atomically as a set.
///
/// # Errors
/// [`SpectrumError::File`] when a file cannot be written, or when `header` does not
/// describe `spec` (counts differ) or the residuals are missing.
pub fn write_spectrum(
    base: &Path,
    spec: &Spectrum,
    residuals: &[f64],
    header: &SpectrumHeader,
) -> Result<(), SpectrumError> {
    let k = spec.values.len();
    if header.k != k || header.vertices != spec.vectors.nrows() || residuals.len() != k {
        return Err(file_err(
            base,
            format!(
                "the header says {} pairs of {} rows, the spectrum has {k} of {} and {} residuals",
                header.k,
                header.vertices,
                spec.vectors.nrows(),
                residuals.len()
            ),
        ));
    }
    let mut table = Fields::new(k, false);
    let ins = |t: &mut Fields, f: Field| t.insert(f).map_err(|e| file_err(base, e));
    ins(
        &mut table,
        Field::scalar("index", (0..k).map(|i| i as f64).collect()).integer(),
    )?;
    ins(&mut table, Field::scalar("eigenvalue", spec.values.clone()))?;
    ins(&mut table, Field::scalar("residual", residuals.to_vec()))?;
    let mut vecs = Fields::new(spec.vectors.nrows(), true);
    ins(&mut vecs, matrix_field("eigenvectors", &spec.vectors))?;
    let w = WriteOptions::default();
    let tsv = path_with(base, "tsv");
    let mut files =
        spdeshape_io::files_of(&tsv, &Data::Fields(table), &w).map_err(|e| file_err(&tsv, e))?;
    let npy = path_with(base, "npy");
    files.extend(
        spdeshape_io::files_of(&npy, &Data::Fields(vecs), &w).map_err(|e| file_err(&npy, e))?,
    );
    let json = path_with(base, "json");
    let body = serde_json::to_vec_pretty(header).map_err(|e| file_err(&json, e))?;
    files.push((json, body));
    // One output: the three files appear together or not at all.
    spdeshape_io::write_all(&files).map_err(|e| file_err(base, e))
}

/// Reads a spectrum written by [`write_spectrum`]. With `mesh`, also checks that it was
/// computed on that mesh (same fingerprint).
///
/// # Errors
/// [`SpectrumError::File`] naming the file: missing or unreadable files, another format
/// or version, counts that disagree between the three files, or another mesh.
pub fn read_spectrum(
    base: &Path,
    mesh: Option<MeshRef<'_>>,
) -> Result<(Spectrum, SpectrumHeader), SpectrumError> {
    let json = path_with(base, "json");
    let text = std::fs::read(&json).map_err(|e| file_err(&json, e))?;
    let v: serde_json::Value = serde_json::from_slice(&text).map_err(|e| file_err(&json, e))?;
    if v.get("format").and_then(|f| f.as_str()) != Some(FORMAT_NAME) {
        return Err(file_err(
            &json,
            format!("not a spectrum header (no \"format\": \"{FORMAT_NAME}\")"),
        ));
    }
    match v.get("version").and_then(|f| f.as_u64()) {
        Some(x) if x == FORMAT_VERSION as u64 => {}
        other => {
            return Err(file_err(
                &json,
                format!(
                    "spectrum header version {other:?}; this spdeshape reads version {FORMAT_VERSION}: recompute the spectrum"
                ),
            ))
        }
    }
    let header: SpectrumHeader = serde_json::from_value(v).map_err(|e| file_err(&json, e))?;
    if let Some(m) = mesh {
        let fp = m.fingerprint();
        if fp != header.mesh_fingerprint {
            return Err(file_err(
                &json,
                format!(
                    "computed on another mesh (fingerprint {}, this mesh {fp}); recompute the spectrum",
                    header.mesh_fingerprint
                ),
            ));
        }
    }
    let tsv = path_with(base, "tsv");
    let values = match spdeshape_io::read(&tsv, &ReadOptions::default())
        .map_err(|e| file_err(&tsv, e))?
        .data
    {
        Data::Fields(f) => f
            .get("eigenvalue")
            .ok_or_else(|| file_err(&tsv, "no eigenvalue column"))?
            .values
            .as_slice()
            .to_vec(),
        other => return Err(file_err(&tsv, format!("holds a {}", other.kind_name()))),
    };
    let npy = path_with(base, "npy");
    let vecs = match spdeshape_io::read(&npy, &ReadOptions::default())
        .map_err(|e| file_err(&npy, e))?
        .data
    {
        Data::Fields(f) => f
            .iter()
            .next()
            .ok_or_else(|| file_err(&npy, "no array"))?
            .clone(),
        other => return Err(file_err(&npy, format!("holds a {}", other.kind_name()))),
    };
    let (rows, k) = (vecs.values.rows(), vecs.values.dim());
    if k != values.len() || k != header.k || rows != header.vertices {
        return Err(file_err(
            base,
            format!(
                "the files disagree: {rows} by {k} eigenvectors, {} eigenvalues, header {} by {}",
                values.len(),
                header.vertices,
                header.k
            ),
        ));
    }
    let d = vecs.values.as_slice();
    Ok((
        Spectrum {
            values,
            vectors: Mat::<f64>::from_fn(rows, k, |i, j| d[i * k + j]),
        },
        header,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use spdeshape_mesh::shapes;

    #[test]
    fn round_trip_and_refusals() {
        let mesh = shapes::icosphere(1, 1.0);
        let ops = spdeshape_fem::assemble_tri(&mesh, &FemParams::default()).unwrap();
        let (spec, info) =
            crate::eigenpairs(&ops, &crate::EigenRequest::smallest(6), &mut |_, _| {}).unwrap();
        let header = SpectrumHeader::new(MeshRef::Tri(&mesh), &FemParams::default(), &spec, &info);
        let d = tempfile::tempdir().unwrap();
        let base = d.path().join("s.spectrum");
        write_spectrum(&base, &spec, &info.diagnostics.residuals, &header).unwrap();
        let (back, h) = read_spectrum(&base, Some(MeshRef::Tri(&mesh))).unwrap();
        assert_eq!(h, header);
        assert_eq!(back.values, spec.values);
        assert_eq!(back.vectors, spec.vectors);
        assert_eq!(h.mass, "consistent");
        // Another mesh: refused.
        let other = shapes::icosphere(1, 2.0);
        let e = read_spectrum(&base, Some(MeshRef::Tri(&other))).unwrap_err();
        assert!(e.to_string().contains("another mesh"), "{e}");
        // Another version: refused, naming the file.
        let json = path_with(&base, "json");
        let t = std::fs::read_to_string(&json).unwrap();
        std::fs::write(&json, t.replace("\"version\": 1", "\"version\": 99")).unwrap();
        let e = read_spectrum(&base, None).unwrap_err().to_string();
        assert!(
            e.contains("version") && e.contains("s.spectrum.json"),
            "{e}"
        );
        // A truncated eigenvector file.
        std::fs::write(&json, &t).unwrap();
        let npy = path_with(&base, "npy");
        let b = std::fs::read(&npy).unwrap();
        std::fs::write(&npy, &b[..b.len() / 2]).unwrap();
        assert!(read_spectrum(&base, None).is_err());
    }

    #[test]
    fn base_names() {
        assert_eq!(base_of("a/x.tsv".as_ref()), PathBuf::from("a/x"));
        assert_eq!(
            base_of("a/lh.spectrum".as_ref()),
            PathBuf::from("a/lh.spectrum")
        );
        assert_eq!(
            path_with("lh.pial.spectrum".as_ref(), "npy"),
            PathBuf::from("lh.pial.spectrum.npy")
        );
    }
}
