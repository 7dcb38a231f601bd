//! Reading and writing every format of `spdeshape formats` (docs/formats.md).
use std::path::PathBuf;

use pyo3::prelude::*;
use pyo3::types::PyDict;

use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_mesh::{Field, Fields};

use crate::convert::{data_dict, mesh_of, vector};
use crate::error::{parameter, IntoPy};

/// Reads a file: the dict the Python `Mesh` is built from, plus `notes`
/// (what reading changed: polygons split, cells converted).
#[pyfunction]
pub fn read<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyDict>> {
    let loaded = py.detach(|| spdeshape_io::read(&path, &ReadOptions::default()).py())?;
    let d = data_dict(py, &loaded.data)?;
    d.set_item("notes", loaded.info.notes)?;
    Ok(d)
}

/// What a file holds (`spdeshape info --json`): counts, size, topology and defects, fields,
/// metadata and the reader's notes, as a dict. A mesh with defects is described, not
/// refused.
#[pyfunction]
pub fn info<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyAny>> {
    let opts = ReadOptions {
        build: spdeshape_mesh::BuildOptions::with_policy(spdeshape_mesh::Policy::Report),
        ..ReadOptions::default()
    };
    let loaded = py.detach(|| spdeshape_io::read(&path, &opts).py())?;
    crate::convert::json(py, &spdeshape_pipeline::info::FileInfo::new(&path, &loaded))
}

/// Repairs a mesh (`spdeshape --repair`, `spdeshape_mesh::repair`): the repaired mesh's
/// dict and a report: `vertex_map` (input vertex → output vertex, -1 for dropped), the
/// welds, dropped elements and vertices, flipped elements and orientation conflicts, and
/// `summary` (one line per kind of change).
#[pyfunction]
#[pyo3(signature = (mesh, weld_tolerance = 1e-9, orient = true))]
pub fn repair<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    weld_tolerance: f64,
    orient: bool,
) -> PyResult<(Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    use spdeshape_mesh::repair::RepairOptions;
    let data = mesh_of(mesh)?;
    let options = RepairOptions {
        weld_tolerance,
        orient,
    };
    let (data, spdeshape_pipeline::repair::Repair { report, element }) = py
        .detach(|| spdeshape_pipeline::repair::repair(data, &options))
        .py()?;
    let r = PyDict::new(py);
    let map: Vec<i64> = report
        .vertex_map
        .iter()
        .map(|m| m.map_or(-1, i64::from))
        .collect();
    r.set_item("vertex_map", numpy::PyArray1::from_vec(py, map))?;
    r.set_item(
        "welded",
        report
            .welded
            .iter()
            .map(|w| (w.0, w.1, w.2))
            .collect::<Vec<_>>(),
    )?;
    r.set_item(
        "dropped_elements",
        report
            .dropped_elements
            .iter()
            .map(|(e, why)| (*e, why.to_string()))
            .collect::<Vec<_>>(),
    )?;
    r.set_item("dropped_vertices", report.dropped_vertices.clone())?;
    r.set_item("flipped", report.flipped.clone())?;
    r.set_item(
        "orientation_conflicts",
        report.orientation_conflicts.clone(),
    )?;
    r.set_item("summary", report.summary(element))?;
    Ok((data_dict(py, &data)?, r))
}

/// The limit of every large allocation (`spdeshape --max-memory`): bytes, or text such
/// as `"8G"`; `None` restores the default, the memory the machine has available.
#[pyfunction]
#[pyo3(signature = (size = None))]
pub fn set_max_memory(size: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
    let bytes = match size {
        None => None,
        Some(s) => match s.extract::<u64>() {
            Ok(n) if n > 0 => Some(n),
            _ => {
                let t: String = s.extract().map_err(|_| {
                    parameter("the size must be a positive number of bytes or text such as \"8G\"")
                })?;
                Some(spdeshape_sparse::memory::parse_size(&t).py()?)
            }
        },
    };
    spdeshape_sparse::memory::set_limit(bytes);
    Ok(())
}

/// Writes a `Mesh` (with its fields) to `path`, the format told by the file name; written to
/// a temporary file and renamed, so a failure leaves no partial file.
#[pyfunction]
pub fn write(py: Python<'_>, path: PathBuf, mesh: &Bound<'_, PyAny>) -> PyResult<()> {
    let data = mesh_of(mesh)?;
    py.detach(|| spdeshape_io::write(&path, &data, &WriteOptions::default()).py())
}

/// Writes per-vertex fields alone (`.npy`, `.tsv`, `.curv`, `.shape.gii`): `fields` is a
/// dict of 1-D float arrays of one length.
#[pyfunction]
pub fn write_fields(py: Python<'_>, path: PathBuf, fields: &Bound<'_, PyDict>) -> PyResult<()> {
    let mut rows = None;
    let mut items = Vec::new();
    for (k, v) in fields.iter() {
        let name: String = k
            .extract()
            .map_err(|_| parameter("field names must be strings"))?;
        let values = vector(&v, &format!("fields[{name:?}]"))?;
        if *rows.get_or_insert(values.len()) != values.len() {
            return Err(parameter(format!(
                "fields[{name:?}] has {} values, the first field {}",
                values.len(),
                rows.unwrap_or(0)
            )));
        }
        items.push(Field::scalar(name, values));
    }
    let mut fs = Fields::new(rows.unwrap_or(0), true);
    for f in items {
        fs.insert(f).py()?;
    }
    py.detach(|| spdeshape_io::write(&path, &Data::Fields(fs), &WriteOptions::default()).py())
}
