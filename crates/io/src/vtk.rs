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

/// Lines 1-3: the version line, the title and ASCII|BINARY. Returns `(title, binary)`.
fn header(bytes: &[u8]) -> Result<(String, bool)> {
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
    Ok((title, binary))
}

/// `a` lists of the legacy form `n id_1 .. id_n` packed in `v`, each id checked against
/// `n_points`; `what` names them in errors (`cell 3`, `POLYGONS cell 3`).
fn counted_lists(
    v: &[f64],
    a: usize,
    n_points: usize,
    what: &str,
    loc: Location,
) -> Result<Vec<Vec<u32>>> {
    let truncated = |c: usize| {
        Error::at(
            ErrorKind::Truncated {
                what: format!("{what}{c}"),
            },
            loc,
        )
    };
    let mut out = Vec::with_capacity(a.min(v.len()));
    let mut k = 0usize;
    for c in 0..a {
        let n = *v.get(k).ok_or_else(|| truncated(c))? as usize;
        let ids = v
            .get(k + 1..(k + 1).saturating_add(n))
            .ok_or_else(|| truncated(c))?;
        out.push(ints(ids, n_points, &format!("{what}{c}"), loc)?);
        k += 1 + n;
    }
    Ok(out)
}

/// The state of a parse: what the sections read so far hold.
struct Parser<'a> {
    r: Reader<'a>,
    raw: Raw,
    cells: Cells,
    poly_cells: Vec<(u8, Vec<u32>)>,
    cell_fields: Vec<Field>,
    /// `Some(true)` inside POINT_DATA, `Some(false)` inside CELL_DATA.
    section: Option<bool>,
    n_points: usize,
    dataset: String,
}

impl Parser<'_> {
    fn dataset(&mut self, loc: Location) -> Result<()> {
        self.dataset = self.r.t.token("the dataset type")?.to_ascii_uppercase();
        if self.dataset != "UNSTRUCTURED_GRID" && self.dataset != "POLYDATA" {
            return Err(Error::at(
                ErrorKind::Unsupported(format!(
                    "VTK dataset {}; spdeshape reads UNSTRUCTURED_GRID and POLYDATA",
                    self.dataset
                )),
                loc,
            ));
        }
        Ok(())
    }

    fn points(&mut self, loc: Location) -> Result<()> {
        let r = &mut self.r;
        self.n_points = r.t.count("the point count")?;
        let ty = r.t.token("the point data type")?.to_string();
        let v = r.values(mul(3, self.n_points, "POINTS", loc)?, &ty, "POINTS")?;
        self.raw.vertices = v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        if let Some(i) = self
            .raw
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
        Ok(())
    }

    /// CELLS: the legacy counted lists, or version 5's OFFSETS and CONNECTIVITY.
    fn cells(&mut self, loc: Location) -> Result<()> {
        let (r, n_points) = (&mut self.r, self.n_points);
        let a = r.t.count("the cell count")?;
        let b = r.t.count("the cell list size")?;
        let v5 =
            r.t.peek()
                .map(|p| p.eq_ignore_ascii_case(b"OFFSETS"))
                .unwrap_or(false);
        if !v5 {
            let ty = if r.binary { "int" } else { "double" };
            let v = r.values(b, ty, "CELLS")?;
            for ids in counted_lists(&v, a, n_points, "cell ", loc)? {
                self.cells.conn.extend(ids);
                self.cells.offsets.push(self.cells.conn.len());
            }
            return Ok(());
        }
        r.t.next_bytes();
        let ty = r.t.token("the offsets type")?.to_string();
        let off = r.values(a, &ty, "OFFSETS")?;
        let kw2 = r.t.token("CONNECTIVITY")?;
        if !kw2.eq_ignore_ascii_case("CONNECTIVITY") {
            return Err(Error::syntax(r.t.loc(), "CONNECTIVITY", quote(kw2)));
        }
        let ty = r.t.token("the connectivity type")?.to_string();
        let conn = r.values(b, &ty, "CONNECTIVITY")?;
        self.cells.conn = ints(&conn, n_points, "CONNECTIVITY", loc)?;
        self.cells.offsets = ints(&off, b + 1, "OFFSETS", loc)?
            .into_iter()
            .map(|x| x as usize)
            .collect();
        let o = &self.cells.offsets;
        if o.first() != Some(&0) || o.windows(2).any(|w| w[0] > w[1]) || o.last() != Some(&b) {
            return Err(Error::syntax(
                loc,
                "increasing OFFSETS from 0 to the connectivity size",
                "others",
            ));
        }
        Ok(())
    }

    fn cell_types(&mut self, loc: Location) -> Result<()> {
        let n = self.r.t.count("the cell type count")?;
        let v = self.r.values(n, "int", "CELL_TYPES")?;
        self.cells.types = v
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
        Ok(())
    }

    /// POLYGONS, TRIANGLE_STRIPS, VERTICES, LINES (POLYDATA).
    fn poly(&mut self, kw: &str, loc: Location) -> Result<()> {
        let a = self.r.t.count("the cell count")?;
        let b = self.r.t.count("the cell list size")?;
        let ty = match kw {
            "POLYGONS" => 7,
            "TRIANGLE_STRIPS" => 6,
            "VERTICES" => 2,
            _ => 4,
        };
        let vt = if self.r.binary { "int" } else { "double" };
        let v = self.r.values(b, vt, kw)?;
        for ids in counted_lists(&v, a, self.n_points, &format!("{kw} cell "), loc)? {
            self.poly_cells.push((ty, ids));
        }
        Ok(())
    }

    /// SCALARS, VECTORS, NORMALS, FIELD, COLOR_SCALARS, TEXTURE_COORDINATES, TENSORS.
    fn arrays(&mut self, kw: &str, loc: Location) -> Result<()> {
        let Some(point) = self.section else {
            return Err(Error::syntax(
                loc,
                "POINT_DATA or CELL_DATA before data arrays",
                quote(kw),
            ));
        };
        let rows = if point {
            self.n_points
        } else {
            self.cells.types.len() + self.poly_cells.len()
        };
        let r = &mut self.r;
        let mut arrays = Vec::new();
        match kw {
            "SCALARS" => {
                let name = r.t.token("the array name")?.to_string();
                let ty = r.t.token("the data type")?.to_string();
                let rest = String::from_utf8_lossy(r.t.rest_of_line())
                    .trim()
                    .to_string();
                let ncomp = if rest.is_empty() {
                    1
                } else {
                    rest.parse::<usize>()
                        .map_err(|_| Error::syntax(loc, "a component count", quote(&rest)))?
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
                        self.raw.notes.push(format!(
                            "FIELD array \"{name}\" has {ntup} tuples, not one per {}; not kept",
                            if point { "point" } else { "cell" }
                        ));
                    }
                }
            }
            _ => {
                // COLOR_SCALARS name n | TEXTURE_COORDINATES name dim type | TENSORS name type
                let name = r.t.token("the array name")?.to_string();
                let (ncomp, ty) = match kw {
                    "COLOR_SCALARS" => (
                        r.t.count("the component count")?,
                        if r.binary { "unsigned_char" } else { "float" }.to_string(),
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
                self.raw.point_fields.push(f);
            } else {
                self.cell_fields.push(f);
            }
        }
        Ok(())
    }

    /// METADATA: skipped, up to the next blank line.
    fn skip_metadata(&mut self) {
        self.r.t.rest_of_line();
        while self.r.t.position() < self.r.bytes.len() {
            let line = self.r.t.rest_of_line();
            if line.iter().all(|c| c.is_ascii_whitespace()) {
                break;
            }
        }
    }

    /// LOOKUP_TABLE name n: read and dropped.
    fn lookup_table(&mut self) -> Result<()> {
        self.r.t.token("the table name")?;
        let n = self.r.t.count("the table size")?;
        let ty = if self.r.binary {
            "unsigned_char"
        } else {
            "float"
        };
        let count = mul(4, n, "LOOKUP_TABLE", self.r.t.loc())?;
        self.r.values(count, ty, "LOOKUP_TABLE")?;
        Ok(())
    }

    /// The checks that need the whole file, then the cells as triangles or tets.
    fn finish(mut self) -> Result<Raw> {
        if self.dataset.is_empty() {
            return Err(Error::syntax(Location::Line(4), "a DATASET line", "none"));
        }
        let cells = &mut self.cells;
        if cells.types.len() + 1 != cells.offsets.len() {
            return Err(Error::syntax(
                Location::Line(4),
                format!("{} CELL_TYPES (one per cell)", cells.offsets.len() - 1),
                format!("{}", cells.types.len()),
            ));
        }
        for (ty, ids) in self.poly_cells {
            cells.types.push(ty);
            cells.conn.extend(ids);
            cells.offsets.push(cells.conn.len());
        }
        for f in &self.raw.point_fields {
            if f.values.rows() != self.n_points {
                return Err(Error::syntax(
                    Location::Line(4),
                    format!("{} rows in point array \"{}\"", self.n_points, f.name),
                    format!("{}", f.values.rows()),
                ));
            }
        }
        convert(&mut self.raw, &self.cells, self.cell_fields)?;
        Ok(self.raw)
    }
}

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    let (title, binary) = header(bytes)?;
    let mut t = Text::new(bytes, false);
    for _ in 0..3 {
        t.skip_line();
    }
    let mut p = Parser {
        r: Reader { t, bytes, binary },
        raw: Raw::default(),
        cells: Cells {
            types: Vec::new(),
            offsets: vec![0],
            conn: Vec::new(),
        },
        poly_cells: Vec::new(),
        cell_fields: Vec::new(),
        section: None,
        n_points: 0,
        dataset: String::new(),
    };
    if !title.is_empty() {
        p.raw.metadata.insert("vtk:title".into(), title);
    }
    while let Some(tok) = p.r.t.next_bytes() {
        let kw = String::from_utf8_lossy(tok).to_ascii_uppercase();
        let loc = p.r.t.loc();
        match kw.as_str() {
            "DATASET" => p.dataset(loc)?,
            "POINTS" => p.points(loc)?,
            "CELLS" => p.cells(loc)?,
            "CELL_TYPES" => p.cell_types(loc)?,
            "POLYGONS" | "TRIANGLE_STRIPS" | "VERTICES" | "LINES" => p.poly(&kw, loc)?,
            "POINT_DATA" | "CELL_DATA" => {
                p.r.t.count("the data count")?;
                p.section = Some(kw == "POINT_DATA");
            }
            "SCALARS"
            | "VECTORS"
            | "NORMALS"
            | "FIELD"
            | "COLOR_SCALARS"
            | "TEXTURE_COORDINATES"
            | "TENSORS" => p.arrays(&kw, loc)?,
            "METADATA" => p.skip_metadata(),
            "LOOKUP_TABLE" => p.lookup_table()?,
            _ => return Err(Error::syntax(loc, "a VTK keyword", quote(&kw))),
        }
    }
    p.finish()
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
