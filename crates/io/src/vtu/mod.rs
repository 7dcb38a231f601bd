//! VTK XML unstructured grid (`.vtu`): DataArrays in `ascii`, inline `binary` (base64,
//! header and data encoded together or apart) or `appended` (raw or base64) form, with
//! UInt32 or UInt64 headers, either byte order, optionally zlib-compressed
//! (`vtkZLibDataCompressor`); several pieces are concatenated. Cells go through the same
//! conversion as legacy VTK. Written as inline base64 (UInt64 header, uncompressed) or ascii,
//! with every field as a point or cell DataArray.
use std::io::Read;

use base64::Engine;

use crate::cells::{convert, Cells};
use crate::cursor::{parse_f64, quote, Bytes, Endian};
use crate::error::{Error, ErrorKind, Location, Result};
use crate::xml::{escape, parse as parse_xml, Node};
use crate::{element_fields, need_vertices, parts, Data, Encoding, Raw};
use spdeshape_mesh::{Field, Fields};

struct Ctx<'a> {
    header64: bool,
    endian: Endian,
    zlib: bool,
    /// Appended data after the `_` marker, and whether it is base64.
    appended: Option<(&'a [u8], bool)>,
}

/// The XML part of a VTU file (a copy when appended data had to be cut out).
type XmlPart<'a> = std::borrow::Cow<'a, [u8]>;

/// Cuts appended raw data (which is not XML) out of the file: the XML part, closed again,
/// and the appended bytes after the `_` marker with whether they are base64.
fn split_appended(bytes: &[u8]) -> Result<(XmlPart<'_>, Appended<'_>)> {
    Ok(match find(bytes, b"<AppendedData") {
        Some(start) => {
            let tag_end = start
                + bytes[start..]
                    .iter()
                    .position(|&c| c == b'>')
                    .ok_or_else(|| {
                        Error::byte(
                            start as u64,
                            ErrorKind::Truncated {
                                what: "the AppendedData tag".into(),
                            },
                        )
                    })?;
            let tag = String::from_utf8_lossy(&bytes[start..tag_end]);
            let base64 = !tag.contains("\"raw\"");
            let us = tag_end
                + 1
                + bytes[tag_end + 1..]
                    .iter()
                    .position(|&c| c == b'_')
                    .ok_or_else(|| {
                        Error::byte(
                            tag_end as u64,
                            ErrorKind::Truncated {
                                what: "the appended data marker '_'".into(),
                            },
                        )
                    })?;
            let mut x = bytes[..start].to_vec();
            x.extend_from_slice(b"</VTKFile>");
            (x.into(), Some((&bytes[us + 1..], base64)))
        }
        None => (bytes.into(), None),
    })
}

/// Appended data: the bytes after the `_` marker, and whether they are base64.
type Appended<'a> = Option<(&'a [u8], bool)>;

/// The decoding context of the root element's attributes.
fn context<'a>(root: &Node, appended: Appended<'a>) -> Result<Ctx<'a>> {
    Ok(Ctx {
        header64: root.attr("header_type") == Some("UInt64"),
        endian: if root.attr("byte_order") == Some("BigEndian") {
            Endian::Big
        } else {
            Endian::Little
        },
        zlib: match root.attr("compressor") {
            None | Some("") => false,
            Some("vtkZLibDataCompressor") => true,
            Some(other) => {
                return Err(Error::at(
                    ErrorKind::UnknownEncoding(format!(
                        "compressor {other:?}; only vtkZLibDataCompressor is read"
                    )),
                    root.loc(),
                ))
            }
        },
        appended,
    })
}

/// What the pieces read so far hold.
struct Grid {
    raw: Raw,
    cells: Cells,
    cell_fields: Vec<Field>,
}

impl Ctx<'_> {
    /// One `<Piece>`: its points, cells and fields appended to `g` (cell corners offset by
    /// the points before it). `limit` bounds every count read from the file.
    fn piece(&self, piece: &Node, limit: usize, g: &mut Grid) -> Result<()> {
        let ctx = self;
        let loc = piece.loc();
        let count = |k: &str| -> Result<usize> {
            piece.attr(k).unwrap_or("0").trim().parse().map_err(|_| {
                Error::syntax(loc, format!("an integer {k}"), piece.attr(k).unwrap_or(""))
            })
        };
        let (np, nc) = (count("NumberOfPoints")?, count("NumberOfCells")?);
        if np > limit || nc > limit {
            return Err(Error::at(
                ErrorKind::CountTooLarge {
                    what: "points or cells".into(),
                    count: np.max(nc) as u64,
                    max: limit as u64,
                },
                loc,
            ));
        }
        let base = g.raw.vertices.len();
        let pts = piece
            .child("Points")
            .and_then(|p| p.child("DataArray"))
            .ok_or_else(|| Error::syntax(loc, "a <Points> DataArray", "none"))?;
        let v = ctx.array(pts, 3 * np)?;
        for (i, c) in v.chunks_exact(3).enumerate() {
            if !c.iter().all(|x| x.is_finite()) {
                return Err(Error::at(
                    ErrorKind::NonFinite {
                        what: format!("point {}", base + i),
                    },
                    pts.loc(),
                ));
            }
            g.raw.vertices.push([c[0], c[1], c[2]]);
        }
        self.cells(piece, np, nc, base, limit, &mut g.cells)?;
        merge(
            &mut g.raw.point_fields,
            ctx.fields(piece.child("PointData"), np)?,
            base,
        );
        merge(
            &mut g.cell_fields,
            ctx.fields(piece.child("CellData"), nc)?,
            g.cells.types.len() - nc,
        );
        Ok(())
    }

    /// A piece's `<Cells>` (offsets, types, connectivity), appended to `cells`.
    fn cells(
        &self,
        piece: &Node,
        np: usize,
        nc: usize,
        base: usize,
        limit: usize,
        cells: &mut Cells,
    ) -> Result<()> {
        let (ctx, loc) = (self, piece.loc());
        if nc == 0 {
            return Ok(());
        }
        {
            let cn = piece
                .child("Cells")
                .ok_or_else(|| Error::syntax(loc, "a <Cells> element", "none"))?;
            let get = |name: &str| {
                cn.children_named("DataArray")
                    .find(|a| a.attr("Name") == Some(name))
                    .ok_or_else(|| {
                        Error::syntax(cn.loc(), format!("a \"{name}\" DataArray"), "none")
                    })
            };
            let offs = ctx.array(get("offsets")?, nc)?;
            let types = ctx.array(get("types")?, nc)?;
            let total = offs.last().copied().unwrap_or(0.0);
            if !(0.0..=limit as f64).contains(&total) {
                return Err(Error::at(
                    ErrorKind::CountTooLarge {
                        what: "connectivity entries".into(),
                        count: total as u64,
                        max: limit as u64,
                    },
                    cn.loc(),
                ));
            }
            let conn = ctx.array(get("connectivity")?, total as usize)?;
            let mut prev = 0usize;
            for (c, (&o, &t)) in offs.iter().zip(&types).enumerate() {
                let o = o as usize;
                if o < prev || o > conn.len() {
                    return Err(Error::at(
                        ErrorKind::Syntax {
                            expected: "non-decreasing cell offsets".into(),
                            found: format!("offset {o} for cell {c}"),
                        },
                        cn.loc(),
                    ));
                }
                for (k, &i) in conn[prev..o].iter().enumerate() {
                    if i < 0.0 || i as usize >= np || i.fract() != 0.0 {
                        return Err(Error::at(
                            ErrorKind::IndexOutOfRange {
                                what: format!("cell {c} corner {k}"),
                                index: i as i64,
                                n_vertices: np,
                            },
                            cn.loc(),
                        ));
                    }
                    cells.conn.push((i as usize + base) as u32);
                }
                cells.offsets.push(cells.conn.len());
                cells.types.push(t as u8);
                prev = o;
            }
        }
        Ok(())
    }

    /// `<FieldData>` arrays as metadata: ours are UInt8 arrays of the value's UTF-8 bytes;
    /// other arrays (a TimeValue, say) are kept as their numbers separated by spaces.
    fn field_data(&self, grid: &Node, file_len: usize, raw: &mut Raw) -> Result<()> {
        let (ctx, bytes_len) = (self, file_len);
        if let Some(fd) = grid.child("FieldData") {
            for a in fd.children_named("DataArray") {
                let Some(name) = a.attr("Name") else { continue };
                let n: usize = a
                    .attr("NumberOfTuples")
                    .and_then(|t| t.trim().parse().ok())
                    .unwrap_or(0)
                    * a.attr("NumberOfComponents")
                        .and_then(|t| t.trim().parse::<usize>().ok())
                        .unwrap_or(1);
                if n > bytes_len {
                    return Err(Error::at(
                        ErrorKind::CountTooLarge {
                            what: format!("values of field-data array {name:?}"),
                            count: n as u64,
                            max: bytes_len as u64,
                        },
                        a.loc(),
                    ));
                }
                let vals = ctx.array(a, n)?;
                let value = if a.attr("type") == Some("UInt8") {
                    let b: Vec<u8> = vals.iter().map(|&x| x as u8).collect();
                    String::from_utf8_lossy(&b).into_owned()
                } else {
                    vals.iter()
                        .map(|x| x.to_string())
                        .collect::<Vec<_>>()
                        .join(" ")
                };
                raw.metadata.insert(name.to_string(), value);
            }
        }
        Ok(())
    }
}

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    let (xml_bytes, appended) = split_appended(bytes)?;
    let root = parse_xml(&xml_bytes)?;
    if root.name != "VTKFile" {
        return Err(Error::syntax(
            root.loc(),
            "a <VTKFile> root element",
            format!("<{}>", root.name),
        ));
    }
    if root.attr("type") != Some("UnstructuredGrid") {
        return Err(Error::unsupported(format!(
            "VTK XML type {:?}; spdeshape reads UnstructuredGrid (.vtu)",
            root.attr("type").unwrap_or("")
        )));
    }
    let ctx = context(&root, appended)?;
    let grid = root
        .child("UnstructuredGrid")
        .ok_or_else(|| Error::syntax(root.loc(), "an <UnstructuredGrid> element", "none"))?;
    let mut g = Grid {
        raw: Raw::default(),
        cells: Cells {
            types: Vec::new(),
            offsets: vec![0],
            conn: Vec::new(),
        },
        cell_fields: Vec::new(),
    };
    for piece in grid.children_named("Piece") {
        ctx.piece(piece, bytes.len() + 1, &mut g)?;
    }
    ctx.field_data(grid, bytes.len(), &mut g.raw)?;
    convert(&mut g.raw, &g.cells, g.cell_fields)?;
    Ok(g.raw)
}

/// Appends a piece's fields to the fields so far (by name, in order).
fn merge(into: &mut Vec<Field>, new: Vec<Field>, rows_before: usize) {
    if rows_before == 0 {
        into.extend(new);
        return;
    }
    for f in new {
        if let Some(g) = into
            .iter_mut()
            .find(|g| g.name == f.name && g.values.dim() == f.values.dim())
        {
            match &mut g.values {
                spdeshape_mesh::FieldValues::Scalar(v) => v.extend_from_slice(f.values.as_slice()),
                spdeshape_mesh::FieldValues::Vector { data, .. } => {
                    data.extend_from_slice(f.values.as_slice())
                }
            }
        }
    }
}

fn find(h: &[u8], n: &[u8]) -> Option<usize> {
    h.windows(n.len()).position(|w| w == n)
}

mod decode;
mod write;
pub(crate) use write::write;
