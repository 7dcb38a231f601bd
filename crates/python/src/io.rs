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
