//! PLY (ASCII, binary little- and big-endian). Vertex `x y z` plus every other scalar vertex
//! property as a per-vertex field; faces from the `vertex_indices` (or `vertex_index`) list,
//! fan-split; other scalar face properties as per-face fields. Other elements are skipped.
use crate::cursor::{
    quote, read_f32, read_f64, read_i16, read_i32, read_u16, read_u32, to_index, Bytes, Endian,
    Text,
};
use crate::error::{Error, ErrorKind, Location, Result};
use crate::off::{fan, note_polygons};
use crate::{element_fields, need_vertices, parts, Data, Encoding, Raw};
use spdeshape_mesh::{Field, FieldValues};

#[derive(Copy, Clone, Debug, PartialEq)]
enum Ty {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Ty {
    fn parse(s: &str) -> Option<Ty> {
        Some(match s {
            "char" | "int8" => Ty::I8,
            "uchar" | "uint8" => Ty::U8,
            "short" | "int16" => Ty::I16,
            "ushort" | "uint16" => Ty::U16,
            "int" | "int32" => Ty::I32,
            "uint" | "uint32" => Ty::U32,
            "float" | "float32" => Ty::F32,
            "double" | "float64" => Ty::F64,
            _ => return None,
        })
    }
    fn size(self) -> usize {
        match self {
            Ty::I8 | Ty::U8 => 1,
            Ty::I16 | Ty::U16 => 2,
            Ty::I32 | Ty::U32 | Ty::F32 => 4,
            Ty::F64 => 8,
        }
    }
    fn is_int(self) -> bool {
        !matches!(self, Ty::F32 | Ty::F64)
    }
    fn read(self, c: &mut Bytes<'_>, e: Endian, what: &str) -> Result<f64> {
        Ok(match self {
            Ty::I8 => c.u8(what)? as i8 as f64,
            Ty::U8 => c.u8(what)? as f64,
            Ty::I16 => read_i16(c, e, what)? as f64,
            Ty::U16 => read_u16(c, e, what)? as f64,
            Ty::I32 => read_i32(c, e, what)? as f64,
            Ty::U32 => read_u32(c, e, what)? as f64,
            Ty::F32 => read_f32(c, e, what)? as f64,
            Ty::F64 => read_f64(c, e, what)?,
        })
    }
}

struct Prop {
    name: String,
    ty: Ty,
    list: Option<Ty>, // count type for lists
}

struct Element {
    name: String,
    count: usize,
    props: Vec<Prop>,
    line: usize,
}

enum Enc {
    Ascii,
    Bin(Endian),
}

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    // Header: lines up to "end_header".
    let mut pos = 0usize;
    let mut ln = 0usize;
    let mut enc = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut metadata_comments = Vec::new();
    loop {
        let end = bytes[pos..]
            .iter()
            .position(|&c| c == b'\n')
            .map(|e| pos + e)
            .ok_or_else(|| {
                Error::line(
                    ln + 1,
                    ErrorKind::Truncated {
                        what: "the PLY header (no end_header line)".into(),
                    },
                )
            })?;
        ln += 1;
        let line = std::str::from_utf8(&bytes[pos..end])
            .map_err(|_| {
                Error::syntax(
                    Location::Line(ln),
                    "a header line",
                    "bytes that are not text",
                )
            })?
            .trim_end_matches('\r');
        pos = end + 1;
        let toks: Vec<&str> = line.split_ascii_whitespace().collect();
        let loc = Location::Line(ln);
        if ln == 1 {
            if toks.first() != Some(&"ply") {
                return Err(Error::syntax(loc, "\"ply\" on the first line", quote(line)));
            }
            continue;
        }
        match toks.first().copied() {
            Some("format") => {
                enc = Some(match toks.get(1).copied() {
                    Some("ascii") => Enc::Ascii,
                    Some("binary_little_endian") => Enc::Bin(Endian::Little),
                    Some("binary_big_endian") => Enc::Bin(Endian::Big),
                    other => {
                        return Err(Error::at(
                            ErrorKind::UnknownEncoding(format!(
                                "PLY format {:?}; expected ascii, binary_little_endian or binary_big_endian",
                                other.unwrap_or("")
                            )),
                            loc,
                        ))
                    }
                })
            }
            Some("comment") | Some("obj_info") => metadata_comments.push(line.to_string()),
            Some("element") => {
                let (Some(name), Some(count)) = (toks.get(1), toks.get(2)) else {
                    return Err(Error::syntax(loc, "element NAME COUNT", quote(line)));
                };
                let count = count
                    .parse::<usize>()
                    .map_err(|_| Error::syntax(loc, "an element count", quote(count)))?;
                elements.push(Element { name: name.to_string(), count, props: Vec::new(), line: ln });
            }
            Some("property") => {
                let el = elements
                    .last_mut()
                    .ok_or_else(|| Error::syntax(loc, "an element line before properties", quote(line)))?;
                let p = if toks.get(1) == Some(&"list") {
                    let (Some(ct), Some(it), Some(name)) = (toks.get(2), toks.get(3), toks.get(4)) else {
                        return Err(Error::syntax(loc, "property list COUNT_TYPE ITEM_TYPE NAME", quote(line)));
                    };
                    let ct = Ty::parse(ct).ok_or_else(|| Error::syntax(loc, "a PLY type", quote(ct)))?;
                    let it = Ty::parse(it).ok_or_else(|| Error::syntax(loc, "a PLY type", quote(it)))?;
                    if !ct.is_int() {
                        return Err(Error::syntax(loc, "an integer list count type", quote(line)));
                    }
                    Prop { name: name.to_string(), ty: it, list: Some(ct) }
                } else {
                    let (Some(ty), Some(name)) = (toks.get(1), toks.get(2)) else {
                        return Err(Error::syntax(loc, "property TYPE NAME", quote(line)));
                    };
                    let ty = Ty::parse(ty).ok_or_else(|| Error::syntax(loc, "a PLY type", quote(ty)))?;
                    Prop { name: name.to_string(), ty, list: None }
                };
                el.props.push(p);
            }
            Some("end_header") => break,
            None => {}
            Some(other) => return Err(Error::syntax(loc, "a PLY header keyword", quote(other))),
        }
    }
    let enc = enc.ok_or_else(|| Error::syntax(Location::Line(2), "a format line", "none"))?;
    let mut raw = Raw::default();
    if !metadata_comments.is_empty() {
        raw.metadata
            .insert("ply:comments".into(), metadata_comments.join("\n"));
    }
    let body = &bytes[pos..];
    let mut reader = match enc {
        Enc::Ascii => Reader::Ascii(Text::new(body, false), ln),
        Enc::Bin(e) => Reader::Bin(Bytes::new(body), e, pos),
    };
    let mut nv = 0usize;
    let (mut polygons, mut skipped) = (0, 0);
    let mut corners: Vec<u32> = Vec::new();
    let mut list: Vec<f64> = Vec::new();
    for el in &elements {
        // Smallest record: one byte (binary) or two bytes (text) per scalar and list count.
        let min: usize = el.props.iter().map(|p| p.list.unwrap_or(p.ty).size()).sum();
        reader.check(
            el.count,
            el.props.len(),
            min,
            &format!("\"{}\" elements", el.name),
            el.line,
        )?;
        let is_vertex = el.name == "vertex";
        let is_face = el.name == "face";
        let index_prop = el.props.iter().position(|p| {
            p.list.is_some() && (p.name == "vertex_indices" || p.name == "vertex_index")
        });
        let mut cols: Vec<Vec<f64>> = el
            .props
            .iter()
            .map(|p| {
                if p.list.is_none() && (is_vertex || is_face) {
                    Vec::with_capacity(el.count)
                } else {
                    Vec::new()
                }
            })
            .collect();
        if is_vertex {
            nv = el.count;
            for xyz in ["x", "y", "z"] {
                if !el.props.iter().any(|p| p.name == xyz && p.list.is_none()) {
                    return Err(Error::syntax(
                        Location::Line(el.line),
                        format!("a vertex property \"{xyz}\""),
                        "none",
                    ));
                }
            }
        }
        for r in 0..el.count {
            for (k, p) in el.props.iter().enumerate() {
                match p.list {
                    None => {
                        let x = reader.value(p.ty, &el.name, r, &p.name)?;
                        if is_vertex || is_face {
                            cols[k].push(x);
                        }
                    }
                    Some(ct) => {
                        let n = reader.value(ct, &el.name, r, &p.name)?;
                        if !(0.0..=1e9).contains(&n) {
                            return Err(Error::at(
                                ErrorKind::Syntax {
                                    expected: "a list length".into(),
                                    found: format!("{n}"),
                                },
                                reader.loc(),
                            ));
                        }
                        let n = n as usize;
                        // No pre-check: values are read one by one (a short file stops
                        // with a truncation error) into a reused buffer.
                        list.clear();
                        for _ in 0..n {
                            list.push(reader.value(p.ty, &el.name, r, &p.name)?);
                        }
                        if is_face && Some(k) == index_prop {
                            corners.clear();
                            for (c, &i) in list.iter().enumerate() {
                                if i.fract() != 0.0 {
                                    return Err(Error::at(
                                        ErrorKind::Syntax {
                                            expected: "an integer vertex index".into(),
                                            found: format!("{i}"),
                                        },
                                        reader.loc(),
                                    ));
                                }
                                corners.push(to_index(
                                    i as i64,
                                    nv,
                                    || format!("face {r} corner {c}"),
                                    reader.loc(),
                                )?);
                            }
                            fan(&corners, &mut raw.tris, &mut polygons, &mut skipped);
                        }
                    }
                }
            }
        }
        if is_vertex {
            let col = |n: &str| {
                el.props
                    .iter()
                    .position(|p| p.name == n && p.list.is_none())
                    .unwrap_or(0)
            };
            let (ix, iy, iz) = (col("x"), col("y"), col("z"));
            raw.vertices = (0..el.count)
                .map(|r| [cols[ix][r], cols[iy][r], cols[iz][r]])
                .collect();
            for (r, v) in raw.vertices.iter().enumerate() {
                if !v.iter().all(|c| c.is_finite()) {
                    return Err(Error::new(ErrorKind::NonFinite {
                        what: format!("vertex {r} coordinate"),
                    }));
                }
            }
            for (k, p) in el.props.iter().enumerate() {
                if p.list.is_none() && k != ix && k != iy && k != iz {
                    let mut f = Field::scalar(p.name.clone(), std::mem::take(&mut cols[k]));
                    f.integer = p.ty.is_int();
                    raw.point_fields.push(f);
                }
            }
        } else if is_face && polygons == 0 && skipped == 0 {
            // Per-face fields only when faces map one to one onto triangles.
            for (k, p) in el.props.iter().enumerate() {
                if p.list.is_none() {
                    let mut f = Field::scalar(p.name.clone(), std::mem::take(&mut cols[k]));
                    f.integer = p.ty.is_int();
                    raw.tri_fields.push(f);
                }
            }
        }
    }
    note_polygons(&mut raw, polygons, skipped);
    Ok(raw)
}

enum Reader<'a> {
    Ascii(Text<'a>, usize),
    Bin(Bytes<'a>, Endian, usize),
}

impl Reader<'_> {
    fn loc(&self) -> Location {
        match self {
            Reader::Ascii(t, l0) => Location::Line(t.last_line() + l0),
            Reader::Bin(b, _, off) => Location::Byte((b.pos() + off) as u64),
        }
    }
    fn check(
        &self,
        count: usize,
        tokens: usize,
        min_bytes: usize,
        what: &str,
        line: usize,
    ) -> Result<()> {
        let r = match self {
            Reader::Ascii(t, _) => t.check_count(count, tokens.max(1), what),
            Reader::Bin(b, _, _) => b.check_count(count as u64, min_bytes as u64, what),
        };
        r.map_err(|mut e| {
            if line > 0 {
                e.location = Some(Location::Line(line));
            }
            e
        })
    }
    fn value(&mut self, ty: Ty, el: &str, row: usize, prop: &str) -> Result<f64> {
        match self {
            Reader::Ascii(t, l0) => {
                let what = format!("{el} {row} property {prop}");
                t.f64(&what).map_err(|mut e| {
                    if let Some(Location::Line(l)) = e.location {
                        e.location = Some(Location::Line(l + *l0));
                    }
                    e
                })
            }
            Reader::Bin(b, e, off) => {
                let at = b.pos() + *off;
                ty.read(b, *e, &format!("{el} {row} property {prop}"))
                    .map_err(|mut err| {
                        err.location = Some(Location::Byte(at as u64));
                        err
                    })
            }
        }
    }
}

pub(crate) fn write(data: &Data, encoding: Encoding) -> Result<Vec<u8>> {
    need_vertices(data, "PLY")?;
    if let Data::Tet(_) = data {
        return Err(Error::cannot_hold("PLY cannot store tetrahedra; write a tetrahedral mesh as .vtu, .vtk, .mesh or TetGen .node/.ele"));
    }
    let (v, f, _) = parts(data);
    let endian = match encoding {
        Encoding::Ascii => None,
        Encoding::BinaryBigEndian => Some(Endian::Big),
        _ => Some(Endian::Little),
    };
    // Columns: scalar fields as one property, vector fields as NAME_0..NAME_{d-1}
    // (normals as nx ny nz).
    let mut vcols: Vec<(String, &[f64], usize, usize, bool)> = Vec::new(); // name, data, dim, comp, int
    for fld in data.point_fields() {
        let d = fld.values.dim();
        for c in 0..d {
            let name = match &fld.values {
                FieldValues::Scalar(_) => fld.name.clone(),
                FieldValues::Vector { .. } if fld.name == "normals" && d == 3 => {
                    ["nx", "ny", "nz"][c].to_string()
                }
                FieldValues::Vector { .. } => format!("{}_{c}", fld.name),
            };
            vcols.push((
                crate::no_whitespace(&name),
                fld.values.as_slice(),
                d,
                c,
                fld.integer,
            ));
        }
    }
    let fcols: Vec<&Field> = element_fields(data)
        .map(|e| e.iter().filter(|f| f.values.dim() == 1).collect())
        .unwrap_or_default();
    let mut h = String::from("ply\n");
    h.push_str(match endian {
        None => "format ascii 1.0\n",
        Some(Endian::Little) => "format binary_little_endian 1.0\n",
        Some(Endian::Big) => "format binary_big_endian 1.0\n",
    });
    h.push_str("comment written by spdeshape\n");
    h.push_str(&format!(
        "element vertex {}\nproperty double x\nproperty double y\nproperty double z\n",
        v.len()
    ));
    for (name, _, _, _, int) in &vcols {
        h.push_str(&format!(
            "property {} {name}\n",
            if *int { "int" } else { "double" }
        ));
    }
    if !f.is_empty() {
        h.push_str(&format!(
            "element face {}\nproperty list uchar int vertex_indices\n",
            f.len()
        ));
        for fld in &fcols {
            h.push_str(&format!(
                "property {} {}\n",
                if fld.integer { "int" } else { "double" },
                crate::no_whitespace(&fld.name)
            ));
        }
    }
    h.push_str("end_header\n");
    let mut out = h.into_bytes();
    match endian {
        None => {
            let mut s = String::new();
            for (i, p) in v.iter().enumerate() {
                for (k, x) in p.iter().enumerate() {
                    if k > 0 {
                        s.push(' ');
                    }
                    crate::fmt_f64(*x, &mut s);
                }
                for (_, d, dim, c, int) in &vcols {
                    s.push(' ');
                    let x = d[i * dim + c];
                    if *int {
                        s.push_str(&format!("{}", x as i64));
                    } else {
                        crate::fmt_f64(x, &mut s);
                    }
                }
                s.push('\n');
            }
            for (i, t) in f.iter().enumerate() {
                s.push_str(&format!("3 {} {} {}", t[0], t[1], t[2]));
                for fld in &fcols {
                    s.push(' ');
                    let x = fld.values.as_slice()[i];
                    if fld.integer {
                        s.push_str(&format!("{}", x as i64));
                    } else {
                        crate::fmt_f64(x, &mut s);
                    }
                }
                s.push('\n');
            }
            out.extend_from_slice(s.as_bytes());
        }
        Some(e) => {
            let f64b = |x: f64| {
                if e == Endian::Little {
                    x.to_le_bytes()
                } else {
                    x.to_be_bytes()
                }
            };
            let i32b = |x: i32| {
                if e == Endian::Little {
                    x.to_le_bytes()
                } else {
                    x.to_be_bytes()
                }
            };
            for (i, p) in v.iter().enumerate() {
                for x in p {
                    out.extend_from_slice(&f64b(*x));
                }
                for (_, d, dim, c, int) in &vcols {
                    let x = d[i * dim + c];
                    if *int {
                        out.extend_from_slice(&i32b(x as i32));
                    } else {
                        out.extend_from_slice(&f64b(x));
                    }
                }
            }
            for (i, t) in f.iter().enumerate() {
                out.push(3);
                for &k in t {
                    out.extend_from_slice(&i32b(k as i32));
                }
                for fld in &fcols {
                    let x = fld.values.as_slice()[i];
                    if fld.integer {
                        out.extend_from_slice(&i32b(x as i32));
                    } else {
                        out.extend_from_slice(&f64b(x));
                    }
                }
            }
        }
    }
    Ok(out)
}
