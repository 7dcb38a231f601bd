//! GIFTI (`.gii`, `.surf.gii`, `.shape.gii`, `.func.gii`, `.label.gii`; `.gii.gz` is looked
//! through). Encodings ASCII, Base64Binary, GZipBase64Binary (a zlib stream, as the standard
//! says; a gzip stream is accepted too) and ExternalFileBinary; row- and column-major;
//! FLOAT32, FLOAT64, INT8/16/32/64, UINT8/16/32.
//!
//! A POINTSET array gives the vertices, a TRIANGLE array the faces, every other array with
//! one row per vertex a per-vertex field (named by its `Name` metadata). Without a POINTSET
//! the file is read as fields only. Metadata are kept under `gifti:` keys.
//!
//! Writing: coordinates and fields as FLOAT32 when every value is exactly a float32 (so a
//! file read from float32 data is written back bit for bit), FLOAT64 otherwise; faces and
//! integer fields as INT32.
use std::io::Read;
use std::path::Path;

use base64::Engine;

use crate::cursor::{parse_f64, Bytes, Endian};
use crate::error::{Error, ErrorKind, Location, Result};
use crate::xml::{escape, parse as parse_xml, Node};
use crate::{parts, Data, Encoding, Raw};
use spdeshape_mesh::{Field, FieldValues, Fields, Metadata};

pub(crate) enum Parsed {
    Mesh(Raw),
    Fields(Vec<Field>),
}

#[derive(Copy, Clone, PartialEq)]
enum Ty {
    U8,
    I8,
    I16,
    U16,
    I32,
    U32,
    I64,
    F32,
    F64,
}

impl Ty {
    fn parse(s: &str) -> Option<Ty> {
        Some(match s {
            "NIFTI_TYPE_UINT8" => Ty::U8,
            "NIFTI_TYPE_INT8" => Ty::I8,
            "NIFTI_TYPE_INT16" => Ty::I16,
            "NIFTI_TYPE_UINT16" => Ty::U16,
            "NIFTI_TYPE_INT32" => Ty::I32,
            "NIFTI_TYPE_UINT32" => Ty::U32,
            "NIFTI_TYPE_INT64" => Ty::I64,
            "NIFTI_TYPE_FLOAT32" => Ty::F32,
            "NIFTI_TYPE_FLOAT64" => Ty::F64,
            _ => return None,
        })
    }
    fn size(self) -> usize {
        match self {
            Ty::U8 | Ty::I8 => 1,
            Ty::I16 | Ty::U16 => 2,
            Ty::I32 | Ty::U32 | Ty::F32 => 4,
            Ty::I64 | Ty::F64 => 8,
        }
    }
    fn is_int(self) -> bool {
        !matches!(self, Ty::F32 | Ty::F64)
    }
}

struct Array {
    intent: String,
    dims: Vec<usize>,
    values: Vec<f64>,
    ty: Ty,
    meta: Vec<(String, String)>,
    node_offset: u64,
}

fn metadata(node: Option<&Node>) -> Vec<(String, String)> {
    let mut out = Vec::new();
    if let Some(md) = node {
        for e in md.children_named("MD") {
            let n = e
                .child("Name")
                .map(|n| n.text.trim().to_string())
                .unwrap_or_default();
            let v = e
                .child("Value")
                .map(|n| n.text.trim().to_string())
                .unwrap_or_default();
            if !n.is_empty() {
                out.push((n, v));
            }
        }
    }
    out
}

fn attr<'a>(n: &'a Node, key: &str) -> Result<&'a str> {
    n.attr(key)
        .ok_or_else(|| Error::syntax(n.loc(), format!("a DataArray attribute {key}"), "none"))
}

fn read_array(n: &Node, path: Option<&Path>) -> Result<Array> {
    let loc = n.loc();
    let intent = n.attr("Intent").unwrap_or("NIFTI_INTENT_NONE").to_string();
    let ty_s = attr(n, "DataType")?;
    let ty = Ty::parse(ty_s).ok_or_else(|| {
        Error::at(
            ErrorKind::UnknownEncoding(format!("GIFTI DataType {ty_s:?}")),
            loc,
        )
    })?;
    let ndim: usize = attr(n, "Dimensionality")?.trim().parse().map_err(|_| {
        Error::syntax(
            loc,
            "a Dimensionality",
            n.attr("Dimensionality").unwrap_or(""),
        )
    })?;
    if !(1..=6).contains(&ndim) {
        return Err(Error::syntax(
            loc,
            "Dimensionality between 1 and 6",
            format!("{ndim}"),
        ));
    }
    let mut dims = Vec::new();
    for k in 0..ndim {
        let s = attr(n, &format!("Dim{k}"))?;
        dims.push(
            s.trim()
                .parse::<usize>()
                .map_err(|_| Error::syntax(loc, format!("a size Dim{k}"), s))?,
        );
    }
    let count = dims
        .iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .ok_or_else(|| {
            Error::at(
                ErrorKind::CountTooLarge {
                    what: "array values".into(),
                    count: u64::MAX,
                    max: 0,
                },
                loc,
            )
        })?;
    let encoding = match attr(n, "Encoding")? {
        // Aliases written by some older gifticlib versions.
        "GIFTI_ENCODING_ASCII" => "ASCII",
        "GIFTI_ENCODING_B64BIN" => "Base64Binary",
        "GIFTI_ENCODING_B64GZ" => "GZipBase64Binary",
        "GIFTI_ENCODING_EXTBIN" => "ExternalFileBinary",
        other => other,
    };
    let endian = match n.attr("Endian").unwrap_or("LittleEndian") {
        "BigEndian" | "GIFTI_ENDIAN_BIG" => Endian::Big,
        "LittleEndian" | "GIFTI_ENDIAN_LITTLE" => Endian::Little,
        other => {
            return Err(Error::at(
                ErrorKind::UnknownEncoding(format!("GIFTI Endian {other:?}")),
                loc,
            ))
        }
    };
    let text = n.child("Data").map(|d| d.text.as_str()).unwrap_or("");
    let dloc = n.child("Data").map(|d| d.loc()).unwrap_or(loc);
    let values: Vec<f64> = match encoding {
        "ASCII" => {
            let toks: Vec<&str> = text.split_ascii_whitespace().collect();
            if toks.len() != count {
                return Err(Error::at(ErrorKind::Syntax { expected: format!("{count} values (the product of the Dims)"), found: format!("{} values", toks.len()) }, dloc));
            }
            // Text of a FLOAT32 array is rounded to float32, as every GIFTI reader does.
            toks.iter()
                .map(|t| {
                    parse_f64(t)
                        .map(|x| if ty == Ty::F32 { x as f32 as f64 } else { x })
                        .ok_or_else(|| Error::syntax(dloc, "a number", crate::cursor::quote(t)))
                })
                .collect::<Result<_>>()?
        }
        "Base64Binary" | "GZipBase64Binary" | "ExternalFileBinary" => {
            let bytes: Vec<u8> = if encoding == "ExternalFileBinary" {
                let name = attr(n, "ExternalFileName")?;
                let offset: u64 = n.attr("ExternalFileOffset").unwrap_or("0").trim().parse().unwrap_or(0);
                let Some(p) = path else {
                    return Err(Error::at(ErrorKind::Unsupported("ExternalFileBinary data can only be read from a file on disk".into()), loc));
                };
                let ext = p.parent().unwrap_or(Path::new(".")).join(name);
                let all = std::fs::read(&ext).map_err(|e| Error::at(ErrorKind::Io(format!("the external data file {}: {e}", ext.display())), loc))?;
                let start = usize::try_from(offset).unwrap_or(usize::MAX).min(all.len());
                let want = count.saturating_mul(ty.size());
                if all.len() - start < want {
                    return Err(Error::at(ErrorKind::Truncated { what: format!("the external data in {} ({want} bytes from offset {offset})", ext.display()) }, loc));
                }
                all[start..start + want].to_vec()
            } else {
                let clean: Vec<u8> = text.bytes().filter(|c| !c.is_ascii_whitespace()).collect();
                let decoded = base64::engine::general_purpose::STANDARD
                    .decode(&clean)
                    .map_err(|e| Error::at(ErrorKind::UnknownEncoding(format!("the base64 data is damaged ({e})")), dloc))?;
                if encoding == "GZipBase64Binary" {
                    let mut out = Vec::new();
                    let limit = (count as u64).saturating_mul(ty.size() as u64) + 1;
                    let r: std::io::Result<usize> = if decoded.starts_with(&[0x1f, 0x8b]) {
                        flate2::read::GzDecoder::new(&decoded[..]).take(limit).read_to_end(&mut out)
                    } else {
                        flate2::read::ZlibDecoder::new(&decoded[..]).take(limit).read_to_end(&mut out)
                    };
                    r.map_err(|e| Error::at(ErrorKind::UnknownEncoding(format!("the zlib data is damaged ({e})")), dloc))?;
                    out
                } else {
                    decoded
                }
            };
            let mut c = Bytes::new(&bytes);
            if bytes.len() != count.saturating_mul(ty.size()) {
                return Err(Error::at(
                    ErrorKind::Syntax { expected: format!("{count} values of {} bytes (the product of the Dims)", ty.size()), found: format!("{} bytes of data", bytes.len()) },
                    dloc,
                ));
            }
            let mut v = Vec::with_capacity(count);
            for _ in 0..count {
                let w = "array data";
                v.push(match ty {
                    Ty::U8 => c.u8(w)? as f64,
                    Ty::I8 => c.u8(w)? as i8 as f64,
                    Ty::I16 => crate::cursor::read_i16(&mut c, endian, w)? as f64,
                    Ty::U16 => crate::cursor::read_u16(&mut c, endian, w)? as f64,
                    Ty::I32 => crate::cursor::read_i32(&mut c, endian, w)? as f64,
                    Ty::U32 => crate::cursor::read_u32(&mut c, endian, w)? as f64,
                    Ty::I64 => crate::cursor::read_i64(&mut c, endian, w)? as f64,
                    Ty::F32 => crate::cursor::read_f32(&mut c, endian, w)? as f64,
                    Ty::F64 => crate::cursor::read_f64(&mut c, endian, w)?,
                });
            }
            v
        }
        other => return Err(Error::at(ErrorKind::UnknownEncoding(format!("GIFTI Encoding {other:?}; expected ASCII, Base64Binary, GZipBase64Binary or ExternalFileBinary")), loc)),
    };
    // Column-major 2-D arrays are transposed to row-major.
    let values = match n.attr("ArrayIndexingOrder").unwrap_or("RowMajorOrder") {
        "RowMajorOrder" | "GIFTI_IND_ORD_ROW_MAJOR" => values,
        "ColumnMajorOrder" | "GIFTI_IND_ORD_COL_MAJOR" if dims.len() == 2 => {
            let (r, c) = (dims[0], dims[1]);
            let mut out = vec![0.0; values.len()];
            for i in 0..r {
                for j in 0..c {
                    out[i * c + j] = values[j * r + i];
                }
            }
            out
        }
        "ColumnMajorOrder" | "GIFTI_IND_ORD_COL_MAJOR" if dims.len() == 1 => values,
        other => {
            return Err(Error::at(
                ErrorKind::UnknownEncoding(format!(
                    "ArrayIndexingOrder {other:?} for {} dimensions",
                    dims.len()
                )),
                loc,
            ))
        }
    };
    let mut meta = metadata(n.child("MetaData"));
    if let Some(cs) = n.child("CoordinateSystemTransformMatrix") {
        for k in ["DataSpace", "TransformedSpace", "MatrixData"] {
            if let Some(x) = cs.child(k) {
                meta.push((
                    format!("transform:{k}"),
                    x.text
                        .split_ascii_whitespace()
                        .collect::<Vec<_>>()
                        .join(" "),
                ));
            }
        }
    }
    Ok(Array {
        intent,
        dims,
        values,
        ty,
        meta,
        node_offset: n.offset,
    })
}

pub(crate) fn parse(bytes: &[u8], path: Option<&Path>) -> Result<Parsed> {
    let root = parse_xml(bytes)?;
    if root.name != "GIFTI" {
        return Err(Error::syntax(
            root.loc(),
            "a <GIFTI> root element",
            format!("<{}>", root.name),
        ));
    }
    let mut md = Metadata::new();
    for (k, v) in metadata(root.child("MetaData")) {
        md.insert(format!("gifti:{k}"), v);
    }
    let arrays: Vec<Array> = root
        .children_named("DataArray")
        .map(|n| read_array(n, path))
        .collect::<Result<_>>()?;
    let mut raw = Raw::default();
    let points = arrays
        .iter()
        .position(|a| a.intent == "NIFTI_INTENT_POINTSET");
    if let Some(p) = points {
        let a = &arrays[p];
        if a.dims.len() != 2 || a.dims[1] != 3 {
            return Err(Error::at(
                ErrorKind::Syntax {
                    expected: "a POINTSET of #V by 3".into(),
                    found: format!("dims {:?}", a.dims),
                },
                Location::Byte(a.node_offset),
            ));
        }
        raw.vertices = a
            .values
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect();
        if let Some(i) = raw
            .vertices
            .iter()
            .position(|v| !v.iter().all(|x| x.is_finite()))
        {
            return Err(Error::at(
                ErrorKind::NonFinite {
                    what: format!("vertex {i}"),
                },
                Location::Byte(a.node_offset),
            ));
        }
        for (k, v) in &a.meta {
            md.insert(format!("gifti:pointset:{k}"), v.clone());
        }
        volgeom_to_freesurfer(&a.meta, &mut md);
    }
    let nv = raw.vertices.len();
    let mut fields = Vec::new();
    for (i, a) in arrays.iter().enumerate() {
        if Some(i) == points {
            continue;
        }
        let loc = Location::Byte(a.node_offset);
        if a.intent == "NIFTI_INTENT_TRIANGLE" {
            if a.dims.len() != 2 || a.dims[1] != 3 {
                return Err(Error::at(
                    ErrorKind::Syntax {
                        expected: "a TRIANGLE array of #F by 3".into(),
                        found: format!("dims {:?}", a.dims),
                    },
                    loc,
                ));
            }
            for (f, c) in a.values.chunks_exact(3).enumerate() {
                let mut t = [0u32; 3];
                for k in 0..3 {
                    t[k] = crate::cursor::to_index(
                        if c[k].fract() == 0.0 { c[k] as i64 } else { -1 },
                        nv,
                        || format!("triangle {f} corner {k}"),
                        loc,
                    )?;
                }
                raw.tris.push(t);
            }
            continue;
        }
        let name = a
            .meta
            .iter()
            .find(|(k, _)| k == "Name")
            .map(|(_, v)| v.clone())
            .unwrap_or_else(|| format!("array{i}"));
        let rows = a.dims[0];
        let dim = a.dims[1..].iter().product::<usize>();
        let mut f = if dim == 1 {
            Field::scalar(name, a.values.clone())
        } else {
            Field::vector(name, dim, a.values.clone())
        };
        f.integer = a.ty.is_int() || a.intent == "NIFTI_INTENT_LABEL";
        if points.is_some() && rows != nv {
            raw.notes.push(format!(
                "array {i} ({}) has {rows} rows, not one per vertex ({nv}); not kept",
                a.intent
            ));
            continue;
        }
        fields.push(f);
    }
    if points.is_none() {
        if !raw.tris.is_empty() {
            return Err(Error::unsupported(
                "the GIFTI file has triangles but no POINTSET array; give the coordinates too",
            ));
        }
        return Ok(Parsed::Fields(fields));
    }
    raw.point_fields = fields;
    raw.metadata = md;
    Ok(Parsed::Mesh(raw))
}

fn volgeom_to_freesurfer(meta: &[(String, String)], md: &mut Metadata) {
    let get = |k: &str| {
        meta.iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| v.trim().to_string())
    };
    let triple = |keys: &[&str; 3]| -> Option<String> {
        let v: Option<Vec<String>> = keys.iter().map(|k| get(k)).collect();
        v.map(|v| v.join(" "))
    };
    if md.contains_key("freesurfer:cras") || get("VolGeomC_R").is_none() {
        return;
    }
    for (key, names) in VOLGEOM {
        if let Some(t) = triple(&names) {
            md.insert(format!("freesurfer:{key}"), t);
        }
    }
    if let Some(t) = triple(&VOLUME) {
        md.insert("freesurfer:volume".into(), t);
    }
    md.insert("freesurfer:valid".into(), "1  # volume info valid".into());
}

/// FreeSurfer's `mris_convert` stores the surface's volume geometry in the POINTSET metadata
/// as `VolGeom*` entries; these map onto the `freesurfer:*` footer keys (groups of three
/// numbers), so a GIFTI from FreeSurfer converts to `lh.pial` with its `cras`, and back.
const VOLGEOM: [(&str, [&str; 3]); 5] = [
    (
        "voxelsize",
        ["VolGeomXsize", "VolGeomYsize", "VolGeomZsize"],
    ),
    ("xras", ["VolGeomX_R", "VolGeomX_A", "VolGeomX_S"]),
    ("yras", ["VolGeomY_R", "VolGeomY_A", "VolGeomY_S"]),
    ("zras", ["VolGeomZ_R", "VolGeomZ_A", "VolGeomZ_S"]),
    ("cras", ["VolGeomC_R", "VolGeomC_A", "VolGeomC_S"]),
];
const VOLUME: [&str; 3] = ["VolGeomWidth", "VolGeomHeight", "VolGeomDepth"];

mod write;
pub(crate) use write::write;

/// The label table and the first `NIFTI_INTENT_LABEL` array of a GIFTI label file
/// (`lh.aparc.label.gii`), as an annotation: per vertex the index of its key's label in the
/// table (`-1` for keys not in it, and for key 0 when the table names it `???` or `Unknown`,
/// FreeSurfer's no-region entry), the labels' names and colours (0-255, transparency
/// `255 − alpha`).
pub(crate) fn parse_labels(
    bytes: &[u8],
    path: Option<&Path>,
) -> Result<crate::freesurfer::Annotation> {
    let root = parse_xml(bytes)?;
    let table = root
        .child("LabelTable")
        .ok_or_else(|| Error::syntax(root.loc(), "a <LabelTable> (a GIFTI label file)", "none"))?;
    let mut keys = Vec::new();
    let mut names = Vec::new();
    let mut colors = Vec::new();
    for l in table.children_named("Label") {
        let key: i64 = l
            .attr("Key")
            .and_then(|k| k.trim().parse().ok())
            .ok_or_else(|| Error::syntax(l.loc(), "a Label with an integer Key", "none"))?;
        let c = |k: &str| {
            l.attr(k)
                .and_then(|v| v.trim().parse::<f64>().ok())
                .map_or(0, |v| (v * 255.0).round() as i32)
        };
        keys.push(key);
        names.push(l.text.trim().to_string());
        colors.push([c("Red"), c("Green"), c("Blue"), 255 - c("Alpha")]);
    }
    let array = root
        .children_named("DataArray")
        .find(|n| n.attr("Intent") == Some("NIFTI_INTENT_LABEL"))
        .ok_or_else(|| {
            Error::syntax(
                root.loc(),
                "a DataArray with Intent NIFTI_INTENT_LABEL",
                "none",
            )
        })?;
    let a = read_array(array, path)?;
    let labels = a
        .values
        .iter()
        .map(|&v| {
            let k = v as i64;
            match keys.iter().position(|&x| x == k) {
                Some(i)
                    if k == 0
                        && (names[i] == "???" || names[i].eq_ignore_ascii_case("unknown")) =>
                {
                    -1
                }
                Some(i) => i as i32,
                None => -1,
            }
        })
        .collect();
    Ok(crate::freesurfer::Annotation {
        labels,
        names,
        colors,
    })
}
