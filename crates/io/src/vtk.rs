//! VTK legacy files (`# vtk DataFile Version 2.0 .. 5.1`), ASCII and BINARY (big-endian),
//! datasets UNSTRUCTURED_GRID and POLYDATA; POINT_DATA / CELL_DATA as SCALARS, VECTORS,
//! NORMALS and FIELD arrays. Written as ASCII version 4.2 unstructured grids with all
//! fields as FIELD arrays.
use crate::cells::{convert, Cells};
use crate::cursor::{
    quote, read_f32, read_f64, read_i16, read_i32, read_i64, read_u16, read_u32, read_u64, Bytes,
    Endian, Text,
};
use crate::error::{Error, ErrorKind, Location, Result};
use crate::{element_fields, fmt_f64, fmt_point, need_vertices, parts, Data, Raw};
use spdeshape_mesh::Field;

struct Reader<'a> {
    t: Text<'a>,
    bytes: &'a [u8],
    binary: bool,
}

fn type_size(ty: &str) -> Option<usize> {
    Some(match ty {
        "bit" => return None,
        "unsigned_char" | "char" | "vtktypeint8" | "vtktypeuint8" => 1,
        "unsigned_short" | "short" | "vtktypeint16" | "vtktypeuint16" => 2,
        "unsigned_int" | "int" | "float" | "vtktypeint32" | "vtktypeuint32" | "vtktypefloat32" => 4,
        "unsigned_long" | "long" | "double" | "vtktypeint64" | "vtktypeuint64"
        | "vtktypefloat64" | "vtkIdType" => 8,
        _ => return None,
    })
}

fn is_int_type(ty: &str) -> bool {
    !matches!(ty, "float" | "double" | "vtktypefloat32" | "vtktypefloat64")
}

impl<'a> Reader<'a> {
    /// Reads `n` values of VTK type `ty`.
    fn values(&mut self, n: usize, ty: &str, what: &str) -> Result<Vec<f64>> {
        let size = type_size(ty).ok_or_else(|| {
            Error::at(
                ErrorKind::UnknownEncoding(format!("VTK data type \"{ty}\"")),
                self.t.loc(),
            )
        })?;
        if !self.binary {
            self.t.check_count(n, 1, what)?;
            let mut out = Vec::with_capacity(n);
            for i in 0..n {
                out.push(self.t.f64(&format!("{what} value {i}"))?);
            }
            return Ok(out);
        }
        // Binary data start after the end of the keyword line.
        self.t.rest_of_line();
        let mut c = Bytes::at(self.bytes, self.t.position());
        c.check_count(n as u64, size as u64, what)?;
        let mut out = Vec::with_capacity(n);
        let e = Endian::Big;
        for _ in 0..n {
            let x = match (ty, size) {
                ("float" | "vtktypefloat32", _) => read_f32(&mut c, e, what)? as f64,
                ("double" | "vtktypefloat64", _) => read_f64(&mut c, e, what)?,
                (_, 1) if ty.starts_with("unsigned") || ty.ends_with("uint8") => c.u8(what)? as f64,
                (_, 1) => c.u8(what)? as i8 as f64,
                (_, 2) if ty.starts_with("unsigned") || ty.ends_with("uint16") => {
                    read_u16(&mut c, e, what)? as f64
                }
                (_, 2) => read_i16(&mut c, e, what)? as f64,
                (_, 4) if ty.starts_with("unsigned") || ty.ends_with("uint32") => {
                    read_u32(&mut c, e, what)? as f64
                }
                (_, 4) => read_i32(&mut c, e, what)? as f64,
                (_, _) if ty.starts_with("unsigned") || ty.ends_with("uint64") => {
                    read_u64(&mut c, e, what)? as f64
                }
                _ => read_i64(&mut c, e, what)? as f64,
            };
            out.push(x);
        }
        self.t.seek(c.pos());
        Ok(out)
    }
}

/// `a * b` as a value count, or an error when it overflows.
fn mul(a: usize, b: usize, what: &str, loc: Location) -> Result<usize> {
    a.checked_mul(b).ok_or_else(|| {
        Error::at(
            ErrorKind::CountTooLarge {
                what: what.to_string(),
                count: u64::MAX,
                max: 0,
            },
            loc,
        )
    })
}

fn ints(v: &[f64], n_points: usize, what: &str, loc: Location) -> Result<Vec<u32>> {
    v.iter()
        .enumerate()
        .map(|(k, &x)| {
            if x.fract() != 0.0 || x < 0.0 || x >= n_points as f64 {
                Err(Error::at(
                    ErrorKind::IndexOutOfRange {
                        what: format!("{what} entry {k}"),
                        index: x as i64,
                        n_vertices: n_points,
                    },
                    loc,
                ))
            } else {
                Ok(x as u32)
            }
        })
        .collect()
}

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    // Line 1: version, line 2: title, line 3: ASCII|BINARY.
    let mut lines = bytes.splitn(4, |&c| c == b'\n');
    let l1 = lines.next().unwrap_or(b"");
    if !l1.starts_with(b"# vtk DataFile") {
        return Err(Error::syntax(
            Location::Line(1),
            "\"# vtk DataFile Version x.x\"",
            quote(&String::from_utf8_lossy(l1)),
        ));
    }
    let title = String::from_utf8_lossy(lines.next().unwrap_or(b""))
        .trim()
        .to_string();
    let l3 = String::from_utf8_lossy(lines.next().unwrap_or(b""))
        .trim()
        .to_ascii_uppercase();
    let binary = match l3.as_str() {
        "ASCII" => false,
        "BINARY" => true,
        other => {
            return Err(Error::at(
                ErrorKind::UnknownEncoding(format!(
                    "VTK file type {other:?}; expected ASCII or BINARY"
                )),
                Location::Line(3),
            ))
        }
    };
    let mut t = Text::new(bytes, false);
    // Skip the three header lines.
    for _ in 0..3 {
        t.skip_line();
    }
    let mut r = Reader { t, bytes, binary };
    let mut raw = Raw::default();
    if !title.is_empty() {
        raw.metadata.insert("vtk:title".into(), title);
    }
    let mut cells = Cells {
        types: Vec::new(),
        offsets: vec![0],
        conn: Vec::new(),
    };
    let mut poly_cells: Vec<(u8, Vec<u32>)> = Vec::new();
    let mut cell_fields: Vec<Field> = Vec::new();
    let mut section: Option<bool> = None; // Some(true) point data, Some(false) cell data
    let mut n_points = 0usize;
    let mut dataset = String::new();
    while let Some(tok) = r.t.next_bytes() {
        let kw = String::from_utf8_lossy(tok).to_ascii_uppercase();
        let loc = r.t.loc();
        match kw.as_str() {
            "DATASET" => {
                dataset = r.t.token("the dataset type")?.to_ascii_uppercase();
                if dataset != "UNSTRUCTURED_GRID" && dataset != "POLYDATA" {
                    return Err(Error::at(
                        ErrorKind::Unsupported(format!(
                            "VTK dataset {dataset}; spdeshape reads UNSTRUCTURED_GRID and POLYDATA"
                        )),
                        loc,
                    ));
                }
            }
            "POINTS" => {
                n_points = r.t.count("the point count")?;
                let ty = r.t.token("the point data type")?.to_string();
                let v = r.values(mul(3, n_points, "POINTS", loc)?, &ty, "POINTS")?;
                raw.vertices = v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
                if let Some(i) = raw
                    .vertices
                    .iter()
                    .position(|p| !p.iter().all(|x| x.is_finite()))
                {
                    return Err(Error::at(
                        ErrorKind::NonFinite {
                            what: format!("point {i}"),
                        },
                        loc,
                    ));
                }
            }
            "CELLS" => {
                let a = r.t.count("the cell count")?;
                let b = r.t.count("the cell list size")?;
                if r.t
                    .peek()
                    .map(|p| p.eq_ignore_ascii_case(b"OFFSETS"))
                    .unwrap_or(false)
                {
                    // Version 5.x: OFFSETS (a values) and CONNECTIVITY (b values).
                    r.t.next_bytes();
                    let ty = r.t.token("the offsets type")?.to_string();
                    let off = r.values(a, &ty, "OFFSETS")?;
                    let kw2 = r.t.token("CONNECTIVITY")?;
                    if !kw2.eq_ignore_ascii_case("CONNECTIVITY") {
                        return Err(Error::syntax(r.t.loc(), "CONNECTIVITY", quote(kw2)));
                    }
                    let ty = r.t.token("the connectivity type")?.to_string();
                    let conn = r.values(b, &ty, "CONNECTIVITY")?;
                    cells.conn = ints(&conn, n_points, "CONNECTIVITY", loc)?;
                    cells.offsets = ints(&off, b + 1, "OFFSETS", loc)?
                        .into_iter()
                        .map(|x| x as usize)
                        .collect();
                    if cells.offsets.first() != Some(&0)
                        || cells.offsets.windows(2).any(|w| w[0] > w[1])
                        || cells.offsets.last() != Some(&b)
                    {
                        return Err(Error::syntax(
                            loc,
                            "increasing OFFSETS from 0 to the connectivity size",
                            "others",
                        ));
                    }
                } else {
                    let v = r.values(b, if binary { "int" } else { "double" }, "CELLS")?;
                    let mut k = 0usize;
                    for c in 0..a {
                        let n = *v.get(k).ok_or_else(|| {
                            Error::at(
                                ErrorKind::Truncated {
                                    what: format!("cell {c}"),
                                },
                                loc,
                            )
                        })? as usize;
                        let ids = v.get(k + 1..(k + 1).saturating_add(n)).ok_or_else(|| {
                            Error::at(
                                ErrorKind::Truncated {
                                    what: format!("cell {c}"),
                                },
                                loc,
                            )
                        })?;
                        cells
                            .conn
                            .extend(ints(ids, n_points, &format!("cell {c}"), loc)?);
                        cells.offsets.push(cells.conn.len());
                        k += 1 + n;
                    }
                }
            }
            "CELL_TYPES" => {
                let n = r.t.count("the cell type count")?;
                let v = r.values(n, "int", "CELL_TYPES")?;
                cells.types = v
                    .iter()
                    .enumerate()
                    .map(|(c, &x)| {
                        if x.fract() == 0.0 && (0.0..=255.0).contains(&x) {
                            Ok(x as u8)
                        } else {
                            Err(Error::at(
                                ErrorKind::Syntax {
                                    expected: format!("a VTK cell type (0-255) for cell {c}"),
                                    found: format!("{x}"),
                                },
                                loc,
                            ))
                        }
                    })
                    .collect::<Result<_>>()?;
            }
            "POLYGONS" | "TRIANGLE_STRIPS" | "VERTICES" | "LINES" => {
                let a = r.t.count("the cell count")?;
                let b = r.t.count("the cell list size")?;
                let ty = match kw.as_str() {
                    "POLYGONS" => 7,
                    "TRIANGLE_STRIPS" => 6,
                    "VERTICES" => 2,
                    _ => 4,
                };
                let v = r.values(b, if binary { "int" } else { "double" }, &kw)?;
                let mut k = 0usize;
                for c in 0..a {
                    let n = *v.get(k).ok_or_else(|| {
                        Error::at(
                            ErrorKind::Truncated {
                                what: format!("{kw} cell {c}"),
                            },
                            loc,
                        )
                    })? as usize;
                    let ids = v.get(k + 1..(k + 1).saturating_add(n)).ok_or_else(|| {
                        Error::at(
                            ErrorKind::Truncated {
                                what: format!("{kw} cell {c}"),
                            },
                            loc,
                        )
                    })?;
                    poly_cells.push((ty, ints(ids, n_points, &format!("{kw} cell {c}"), loc)?));
                    k += 1 + n;
                }
            }
            "POINT_DATA" | "CELL_DATA" => {
                r.t.count("the data count")?;
                section = Some(kw == "POINT_DATA");
            }
            "SCALARS"
            | "VECTORS"
            | "NORMALS"
            | "FIELD"
            | "COLOR_SCALARS"
            | "TEXTURE_COORDINATES"
            | "TENSORS" => {
                let Some(point) = section else {
                    return Err(Error::syntax(
                        loc,
                        "POINT_DATA or CELL_DATA before data arrays",
                        quote(&kw),
                    ));
                };
                let rows = if point {
                    n_points
                } else {
                    cells.types.len() + poly_cells.len()
                };
                let mut arrays = Vec::new();
                match kw.as_str() {
                    "SCALARS" => {
                        let name = r.t.token("the array name")?.to_string();
                        let ty = r.t.token("the data type")?.to_string();
                        let rest = String::from_utf8_lossy(r.t.rest_of_line())
                            .trim()
                            .to_string();
                        let ncomp = if rest.is_empty() {
                            1
                        } else {
                            rest.parse::<usize>().map_err(|_| {
                                Error::syntax(loc, "a component count", quote(&rest))
                            })?
                        };
                        if r.t.peek() == Some(b"LOOKUP_TABLE") {
                            r.t.next_bytes();
                            r.t.token("the lookup table name")?;
                        }
                        let v = r.values(mul(rows, ncomp, &name, loc)?, &ty, &name)?;
                        arrays.push((name, ncomp, v, is_int_type(&ty)));
                    }
                    "VECTORS" | "NORMALS" => {
                        let name = r.t.token("the array name")?.to_string();
                        let ty = r.t.token("the data type")?.to_string();
                        let v = r.values(mul(rows, 3, &name, loc)?, &ty, &name)?;
                        arrays.push((name, 3, v, is_int_type(&ty)));
                    }
                    "FIELD" => {
                        r.t.token("the field name")?;
                        let k = r.t.count("the array count")?;
                        for _ in 0..k {
                            let name = r.t.token("the array name")?.to_string();
                            let ncomp = r.t.count("the component count")?;
                            let ntup = r.t.count("the tuple count")?;
                            let ty = r.t.token("the data type")?.to_string();
                            let v = r.values(ncomp.saturating_mul(ntup), &ty, &name)?;
                            if ntup == rows && ncomp > 0 {
                                arrays.push((name, ncomp, v, is_int_type(&ty)));
                            } else {
                                raw.notes.push(format!("FIELD array \"{name}\" has {ntup} tuples, not one per {}; not kept", if point { "point" } else { "cell" }));
                            }
                        }
                    }
                    _ => {
                        // COLOR_SCALARS name n | TEXTURE_COORDINATES name dim type | TENSORS name type
                        let name = r.t.token("the array name")?.to_string();
                        let (ncomp, ty) = match kw.as_str() {
                            "COLOR_SCALARS" => (
                                r.t.count("the component count")?,
                                if binary {
                                    "unsigned_char".to_string()
                                } else {
                                    "float".to_string()
                                },
                            ),
                            "TEXTURE_COORDINATES" => (
                                r.t.count("the dimension")?,
                                r.t.token("the data type")?.to_string(),
                            ),
                            _ => (9, r.t.token("the data type")?.to_string()),
                        };
                        let v = r.values(mul(rows, ncomp, &name, loc)?, &ty, &name)?;
                        arrays.push((name, ncomp, v, false));
                    }
                }
                for (name, ncomp, v, int) in arrays {
                    let mut f = if ncomp == 1 {
                        Field::scalar(name, v)
                    } else {
                        Field::vector(name, ncomp, v)
                    };
                    f.integer = int;
                    if point {
                        raw.point_fields.push(f);
                    } else {
                        cell_fields.push(f);
                    }
                }
            }
            "METADATA" => {
                // Skip the block: lines up to the next blank one.
                r.t.rest_of_line();
                while r.t.position() < bytes.len() {
                    let line = r.t.rest_of_line();
                    if line.iter().all(|c| c.is_ascii_whitespace()) {
                        break;
                    }
                }
            }
            "LOOKUP_TABLE" => {
                r.t.token("the table name")?;
                let n = r.t.count("the table size")?;
                r.values(
                    mul(4, n, "LOOKUP_TABLE", r.t.loc())?,
                    if binary { "unsigned_char" } else { "float" },
                    "LOOKUP_TABLE",
                )?;
            }
            _ => return Err(Error::syntax(loc, "a VTK keyword", quote(&kw))),
        }
    }
    if dataset.is_empty() {
        return Err(Error::syntax(Location::Line(4), "a DATASET line", "none"));
    }
    if cells.types.len() + 1 != cells.offsets.len() {
        return Err(Error::syntax(
            Location::Line(4),
            format!("{} CELL_TYPES (one per cell)", cells.offsets.len() - 1),
            format!("{}", cells.types.len()),
        ));
    }
    for (ty, ids) in poly_cells {
        cells.types.push(ty);
        cells.conn.extend(ids);
        cells.offsets.push(cells.conn.len());
    }
    for f in &raw.point_fields {
        if f.values.rows() != n_points {
            return Err(Error::syntax(
                Location::Line(4),
                format!("{n_points} rows in point array \"{}\"", f.name),
                format!("{}", f.values.rows()),
            ));
        }
    }
    convert(&mut raw, &cells, cell_fields)?;
    Ok(raw)
}

fn write_fields(s: &mut String, fields: &spdeshape_mesh::Fields) {
    s.push_str(&format!("FIELD FieldData {}\n", fields.len()));
    for f in fields {
        let d = f.values.dim();
        let ty = if f.integer { "int" } else { "double" };
        s.push_str(&format!(
            "{} {d} {} {ty}\n",
            crate::no_whitespace(&f.name),
            f.values.rows()
        ));
        for (i, x) in f.values.as_slice().iter().enumerate() {
            if f.integer {
                s.push_str(&format!("{}", *x as i64));
            } else {
                fmt_f64(*x, s);
            }
            s.push(if (i + 1) % d == 0 { '\n' } else { ' ' });
        }
    }
}

pub(crate) fn write(data: &Data) -> Result<Vec<u8>> {
    need_vertices(data, "VTK")?;
    let (v, f, t) = parts(data);
    let mut s = String::with_capacity(v.len() * 60 + (f.len() + t.len()) * 30);
    s.push_str("# vtk DataFile Version 4.2\nspdeshape\nASCII\nDATASET UNSTRUCTURED_GRID\n");
    s.push_str(&format!("POINTS {} double\n", v.len()));
    for p in v {
        fmt_point(p, &mut s);
        s.push('\n');
    }
    let (nc, size, ty) = if !t.is_empty() {
        (t.len(), 5 * t.len(), 10)
    } else if !f.is_empty() {
        (f.len(), 4 * f.len(), 5)
    } else {
        (v.len(), 2 * v.len(), 1)
    };
    s.push_str(&format!("CELLS {nc} {size}\n"));
    if !t.is_empty() {
        for c in t {
            s.push_str(&format!("4 {} {} {} {}\n", c[0], c[1], c[2], c[3]));
        }
    } else if !f.is_empty() {
        for c in f {
            s.push_str(&format!("3 {} {} {}\n", c[0], c[1], c[2]));
        }
    } else {
        for i in 0..v.len() {
            s.push_str(&format!("1 {i}\n"));
        }
    }
    s.push_str(&format!("CELL_TYPES {nc}\n"));
    for _ in 0..nc {
        s.push_str(&format!("{ty}\n"));
    }
    let pf = data.point_fields();
    if !pf.is_empty() {
        s.push_str(&format!("POINT_DATA {}\n", v.len()));
        write_fields(&mut s, pf);
    }
    if let Some(cf) = element_fields(data) {
        if !cf.is_empty() {
            s.push_str(&format!("CELL_DATA {nc}\n"));
            write_fields(&mut s, cf);
        }
    }
    Ok(s.into_bytes())
}
