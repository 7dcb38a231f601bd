//! numpy arrays and the Python `Mesh` to and from the Rust types.
//!
//! The Python half (`python/spdeshape/mesh.py`) hands over C-contiguous `float64` vertices,
//! `int64` cells and fields of `float64` or `int64`; everything here checks shapes and
//! index ranges again and names the offending row, because a user can build a `Mesh` by hand.
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use spdeshape_io::Data;
use spdeshape_mesh::{Field, FieldValues, Fields, Metadata, Point, PointCloud, TetMesh, TriMesh};

use crate::error::{parameter, py_err, IntoPy, Kind};

/// The rows of an `(n, 3)` float64 array as points.
pub fn points(a: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Point>> {
    let arr: PyReadonlyArray2<'_, f64> = a.extract().map_err(|_| {
        parameter(format!(
            "{what} must be a float64 array of shape (n, 3); convert it with numpy.asarray(x, dtype=float)"
        ))
    })?;
    let shape = arr.shape();
    if shape[1] != 3 {
        return Err(parameter(format!(
            "{what} has shape ({}, {}); it must be (n, 3)",
            shape[0], shape[1]
        )));
    }
    let view = arr.as_array();
    Ok(view
        .rows()
        .into_iter()
        .map(|r| [r[0], r[1], r[2]])
        .collect())
}

/// A float64 matrix as `(rows, cols, row-major values)`.
pub fn matrix(a: &Bound<'_, PyAny>, what: &str) -> PyResult<(usize, usize, Vec<f64>)> {
    let arr: PyReadonlyArray2<'_, f64> = a
        .extract()
        .map_err(|_| parameter(format!("{what} must be a 2-D float64 array")))?;
    let (r, c) = (arr.shape()[0], arr.shape()[1]);
    Ok((r, c, arr.as_array().iter().copied().collect()))
}

/// A 2-D float64 array as a faer matrix, in one copy (any memory layout).
pub fn mat_in(a: &Bound<'_, PyAny>, what: &str) -> PyResult<faer::Mat<f64>> {
    let arr: PyReadonlyArray2<'_, f64> = a
        .extract()
        .map_err(|_| parameter(format!("{what} must be a 2-D float64 array")))?;
    let v = arr.as_array();
    let (r, c) = v.dim();
    Ok(faer::Mat::from_fn(r, c, |i, j| v[[i, j]]))
}

/// A float64 vector.
pub fn vector(a: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let arr: PyReadonlyArray1<'_, f64> = a
        .extract()
        .map_err(|_| parameter(format!("{what} must be a 1-D float64 array")))?;
    Ok(arr.as_array().iter().copied().collect())
}

/// An `(m, N)` int64 array as cells, each index checked against `n` vertices.
pub fn cells<const N: usize>(
    a: &Bound<'_, PyAny>,
    n: usize,
    what: &str,
) -> PyResult<Vec<[u32; N]>> {
    let arr: PyReadonlyArray2<'_, i64> = a.extract().map_err(|_| {
        parameter(format!(
            "{what} must be an integer array of shape (m, {N}); convert it with numpy.asarray(x, dtype=numpy.int64)"
        ))
    })?;
    let shape = arr.shape();
    if shape[1] != N {
        return Err(parameter(format!(
            "{what} has shape ({}, {}); it must be (m, {N})",
            shape[0], shape[1]
        )));
    }
    let view = arr.as_array();
    let mut out = Vec::with_capacity(shape[0]);
    for (i, r) in view.rows().into_iter().enumerate() {
        let mut c = [0u32; N];
        for (j, &v) in r.iter().enumerate() {
            if v < 0 || v as u64 >= n as u64 {
                return Err(py_err(
                    Kind::Mesh,
                    format!(
                        "{what} row {i} refers to vertex {v}, but the mesh has {n} vertices (indices are 0-based)"
                    ),
                ));
            }
            c[j] = v as u32;
        }
        out.push(c);
    }
    Ok(out)
}

/// Vertex indices (sources, landmarks) checked against `n`.
pub fn indices(v: &[i64], n: usize, what: &str) -> PyResult<Vec<usize>> {
    v.iter()
        .map(|&i| {
            if i < 0 || i as u64 >= n as u64 {
                Err(parameter(format!(
                    "{what} {i} is not a vertex of a mesh with {n} vertices (0-based)"
                )))
            } else {
                Ok(i as usize)
            }
        })
        .collect()
}

/// A dict of arrays (`(rows,)` or `(rows, dim)`, float64 or int64) as [`Fields`].
fn fields(d: &Bound<'_, PyAny>, rows: usize, per_vertex: bool, what: &str) -> PyResult<Fields> {
    let mut out = Fields::new(rows, per_vertex);
    if d.is_none() {
        return Ok(out);
    }
    let d = d
        .cast::<PyDict>()
        .map_err(|_| parameter(format!("{what} must be a dict of arrays")))?;
    for (k, v) in d.iter() {
        let name: String = k
            .extract()
            .map_err(|_| parameter(format!("{what}: field names must be strings")))?;
        let np = v.py().import("numpy")?;
        let integer = np
            .getattr("issubdtype")?
            .call1((v.getattr("dtype")?, np.getattr("integer")?))?
            .extract::<bool>()?;
        let arr = np
            .getattr("ascontiguousarray")?
            .call1((&v, np.getattr("float64")?))
            .map_err(|_| parameter(format!("{what}[{name:?}] must hold numbers")))?;
        let ndim: usize = arr.getattr("ndim")?.extract()?;
        let field = match ndim {
            1 => Field::scalar(name.clone(), vector(&arr, &format!("{what}[{name:?}]"))?),
            2 => {
                let (r, c, data) = matrix(&arr, &format!("{what}[{name:?}]"))?;
                if r != rows {
                    return Err(parameter(format!(
                        "{what}[{name:?}] has {r} rows for {rows} {}",
                        if per_vertex { "vertices" } else { "cells" }
                    )));
                }
                Field::vector(name.clone(), c, data)
            }
            _ => {
                return Err(parameter(format!(
                    "{what}[{name:?}] must be 1-D or 2-D, not {ndim}-D"
                )))
            }
        };
        let field = if integer { field.integer() } else { field };
        out.insert(field).py()?;
    }
    Ok(out)
}

fn metadata(d: &Bound<'_, PyAny>) -> PyResult<Metadata> {
    let mut out = Metadata::new();
    if d.is_none() {
        return Ok(out);
    }
    let d = d
        .cast::<PyDict>()
        .map_err(|_| parameter("metadata must be a dict of strings"))?;
    for (k, v) in d.iter() {
        out.insert(k.str()?.to_string(), v.str()?.to_string());
    }
    Ok(out)
}

/// The Rust data of a Python `Mesh` (attributes `kind`, `vertices`, `faces` or `tets`,
/// `point_fields`, `cell_fields`, `metadata`).
pub fn mesh_of(m: &Bound<'_, PyAny>) -> PyResult<Data> {
    let kind: String = m.getattr("kind").and_then(|k| k.extract()).map_err(|_| {
        parameter(
            "expected a spdeshape.Mesh (use spdeshape.Mesh(vertices, faces=...) or spdeshape.read)",
        )
    })?;
    let v = points(&m.getattr("vertices")?, "vertices")?;
    let n = v.len();
    let md = metadata(&m.getattr("metadata")?)?;
    let pf = fields(&m.getattr("point_fields")?, n, true, "point_fields")?;
    let data = match kind.as_str() {
        "triangle" => {
            let f = cells::<3>(&m.getattr("faces")?, n, "faces")?;
            let nf = f.len();
            let mut t = TriMesh::new(v, f).py()?;
            *t.point_fields_mut() = pf;
            *t.face_fields_mut() = fields(&m.getattr("cell_fields")?, nf, false, "cell_fields")?;
            t.metadata = md;
            Data::Tri(t)
        }
        "tetrahedral" => {
            let c = cells::<4>(&m.getattr("tets")?, n, "tets")?;
            let nc = c.len();
            let mut t = TetMesh::new(v, c).py()?;
            *t.point_fields_mut() = pf;
            *t.cell_fields_mut() = fields(&m.getattr("cell_fields")?, nc, false, "cell_fields")?;
            t.metadata = md;
            Data::Tet(t)
        }
        "points" => {
            let mut p = PointCloud::new(v).py()?;
            *p.point_fields_mut() = pf;
            Data::Points(p)
        }
        other => {
            return Err(parameter(format!(
                "Mesh.kind is {other:?}; it must be \"triangle\", \"tetrahedral\" or \"points\""
            )))
        }
    };
    Ok(data)
}

/// A triangle mesh or a tet mesh (the operators, spectra and geodesics).
pub fn fem_mesh(m: &Bound<'_, PyAny>, what: &str) -> PyResult<Data> {
    let d = mesh_of(m)?;
    match d {
        Data::Tri(_) | Data::Tet(_) => Ok(d),
        other => Err(parameter(format!(
            "{what} needs a triangle or tetrahedral mesh, got a {}",
            other.kind_name()
        ))),
    }
}

/// A tet mesh.
pub fn tet_mesh(m: &Bound<'_, PyAny>, what: &str) -> PyResult<TetMesh> {
    match mesh_of(m)? {
        Data::Tet(t) => Ok(t),
        other => Err(parameter(format!(
            "{what} needs a tetrahedral mesh (a gray-matter mesh from spdeshape.gm_mesh), got a {}",
            other.kind_name()
        ))),
    }
}

/// A triangle mesh.
pub fn tri_mesh(m: &Bound<'_, PyAny>, what: &str) -> PyResult<TriMesh> {
    match mesh_of(m)? {
        Data::Tri(t) => Ok(t),
        other => Err(parameter(format!(
            "{what} needs a triangle mesh, got a {}",
            other.kind_name()
        ))),
    }
}

/// A row-major `(rows, cols)` float64 array, the data moved into numpy (no copy).
pub fn array2<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    data: Vec<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_vec(py, data)
        .reshape([rows, cols])?
        .into_any())
}

/// A faer matrix as a `(rows, cols)` float64 array: one copy, column by column, into a
/// Fortran-ordered array (the layout faer and LAPACK use).
pub fn mat<'py>(py: Python<'py>, m: faer::MatRef<'_, f64>) -> PyResult<Bound<'py, PyAny>> {
    let (r, c) = (m.nrows(), m.ncols());
    let mut data = Vec::with_capacity(r * c);
    for j in 0..c {
        data.extend(m.col(j).iter().copied());
    }
    Ok(PyArray1::from_vec(py, data)
        .reshape_with_order([r, c], numpy::npyffi::NPY_ORDER::NPY_FORTRANORDER)?
        .into_any())
}

fn int_array<'py, const N: usize>(py: Python<'py>, c: &[[u32; N]]) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<i64> = c.iter().flatten().map(|&i| i as i64).collect();
    Ok(PyArray1::from_vec(py, flat)
        .reshape([c.len(), N])?
        .into_any())
}

fn fields_dict<'py>(py: Python<'py>, f: &Fields) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for field in f.iter() {
        let rows = field.values.rows();
        let arr = match &field.values {
            FieldValues::Scalar(v) if field.integer => {
                PyArray1::from_vec(py, v.iter().map(|&x| x as i64).collect()).into_any()
            }
            FieldValues::Scalar(v) => PyArray1::from_slice(py, v).into_any(),
            FieldValues::Vector { dim, data } if field.integer => {
                PyArray1::from_vec(py, data.iter().map(|&x| x as i64).collect())
                    .reshape([rows, *dim])?
                    .into_any()
            }
            FieldValues::Vector { dim, data } => array2(py, rows, *dim, data.clone())?,
        };
        d.set_item(PyString::new(py, &field.name), arr)?;
    }
    Ok(d)
}

/// Rust data as the dict the Python `Mesh` is built from: `kind`, `vertices`, `faces`
/// or `tets`, `point_fields`, `cell_fields`, `metadata` (a field-only file gives kind
/// `"fields"` and its `point_fields`).
pub fn data_dict<'py>(py: Python<'py>, data: &Data) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let verts = |v: &[Point]| array2(py, v.len(), 3, v.iter().flatten().copied().collect());
    match data {
        Data::Tri(m) => {
            d.set_item("kind", "triangle")?;
            d.set_item("vertices", verts(m.vertices())?)?;
            d.set_item("faces", int_array(py, m.faces())?)?;
            d.set_item("point_fields", fields_dict(py, m.point_fields())?)?;
            d.set_item("cell_fields", fields_dict(py, m.face_fields())?)?;
        }
        Data::Tet(m) => {
            d.set_item("kind", "tetrahedral")?;
            d.set_item("vertices", verts(m.vertices())?)?;
            d.set_item("tets", int_array(py, m.tets())?)?;
            d.set_item("point_fields", fields_dict(py, m.point_fields())?)?;
            d.set_item("cell_fields", fields_dict(py, m.cell_fields())?)?;
        }
        Data::Points(p) => {
            d.set_item("kind", "points")?;
            d.set_item("vertices", verts(p.points())?)?;
            d.set_item("point_fields", fields_dict(py, p.point_fields())?)?;
        }
        Data::Fields(f) => {
            d.set_item("kind", "fields")?;
            d.set_item("point_fields", fields_dict(py, f)?)?;
        }
    }
    let md = PyDict::new(py);
    if let Some(m) = data.metadata() {
        for (k, v) in m {
            md.set_item(k, v)?;
        }
    }
    d.set_item("metadata", md)?;
    Ok(d)
}

/// A JSON value (a serde-serialized report) as Python objects, through `json.loads`.
pub fn json<'py>(py: Python<'py>, v: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let s = serde_json::to_string(v).map_err(|e| py_err(Kind::Solver, e.to_string()))?;
    py.import("json")?.getattr("loads")?.call1((s,))
}
