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

fn b64(s: &[u8], loc: Location) -> Result<Vec<u8>> {
    base64::engine::general_purpose::STANDARD
        .decode(s)
        .map_err(|e| {
            Error::at(
                ErrorKind::UnknownEncoding(format!("the base64 data is damaged ({e})")),
                loc,
            )
        })
}

fn size_of(ty: &str) -> Option<usize> {
    Some(match ty {
        "Int8" | "UInt8" | "Char" => 1,
        "Int16" | "UInt16" => 2,
        "Int32" | "UInt32" | "Float32" => 4,
        "Int64" | "UInt64" | "Float64" => 8,
        _ => return None,
    })
}

fn decode_values(
    bytes: &[u8],
    ty: &str,
    e: Endian,
    count: usize,
    loc: Location,
) -> Result<Vec<f64>> {
    let size = size_of(ty).ok_or_else(|| {
        Error::at(
            ErrorKind::UnknownEncoding(format!("VTU data type {ty:?}")),
            loc,
        )
    })?;
    if bytes.len() < count * size {
        return Err(Error::at(
            ErrorKind::Truncated {
                what: format!("a {ty} array of {count} values"),
            },
            loc,
        ));
    }
    let mut c = Bytes::new(bytes);
    let mut v = Vec::with_capacity(count);
    use crate::cursor::*;
    for _ in 0..count {
        let w = "array data";
        v.push(match ty {
            "Int8" | "Char" => c.u8(w)? as i8 as f64,
            "UInt8" => c.u8(w)? as f64,
            "Int16" => read_i16(&mut c, e, w)? as f64,
            "UInt16" => read_u16(&mut c, e, w)? as f64,
            "Int32" => read_i32(&mut c, e, w)? as f64,
            "UInt32" => read_u32(&mut c, e, w)? as f64,
            "Int64" => read_i64(&mut c, e, w)? as f64,
            "UInt64" => read_u64(&mut c, e, w)? as f64,
            "Float32" => read_f32(&mut c, e, w)? as f64,
            _ => read_f64(&mut c, e, w)?,
        });
    }
    Ok(v)
}

impl Ctx<'_> {
    fn header_size(&self) -> usize {
        if self.header64 {
            8
        } else {
            4
        }
    }
    fn read_uint(&self, c: &mut Bytes<'_>) -> Result<u64> {
        Ok(if self.header64 {
            crate::cursor::read_u64(c, self.endian, "a block header")?
        } else {
            crate::cursor::read_u32(c, self.endian, "a block header")? as u64
        })
    }
    /// Decodes a binary block (header + data) from raw bytes starting at `c`; returns the data.
    fn raw_block(&self, c: &mut Bytes<'_>, want: usize, loc: Location) -> Result<Vec<u8>> {
        if !self.zlib {
            let n = self.read_uint(c)?;
            c.check_count(n, 1, "bytes of array data")
                .map_err(|e| Error {
                    location: Some(loc),
                    ..e
                })?;
            return Ok(c.take(n as usize, "array data")?.to_vec());
        }
        let nblocks = self.read_uint(c)?;
        let block = self.read_uint(c)?;
        let last = self.read_uint(c)?;
        c.check_count(nblocks, self.header_size() as u64, "compressed blocks")
            .map_err(|e| Error {
                location: Some(loc),
                ..e
            })?;
        let sizes: Vec<u64> = (0..nblocks)
            .map(|_| self.read_uint(c))
            .collect::<Result<_>>()?;
        let total: u64 = if nblocks == 0 {
            0
        } else {
            block
                .saturating_mul(nblocks - 1)
                .saturating_add(if last == 0 { block } else { last })
        };
        if total > (want as u64).saturating_mul(2) + 64 {
            return Err(Error::at(
                ErrorKind::CountTooLarge {
                    what: "uncompressed bytes".into(),
                    count: total,
                    max: want as u64,
                },
                loc,
            ));
        }
        let mut out = Vec::with_capacity(total as usize);
        for s in sizes {
            let comp = c.take(
                usize::try_from(s).unwrap_or(usize::MAX),
                "a compressed block",
            )?;
            flate2::read::ZlibDecoder::new(comp)
                .take(block.max(1))
                .read_to_end(&mut out)
                .map_err(|e| {
                    Error::at(
                        ErrorKind::UnknownEncoding(format!("the zlib data is damaged ({e})")),
                        loc,
                    )
                })?;
        }
        Ok(out)
    }
    /// Decodes inline base64 binary: header and data encoded apart (VTK's way) or together.
    fn base64_block(&self, text: &[u8], want: usize, loc: Location) -> Result<Vec<u8>> {
        let clean: Vec<u8> = text
            .iter()
            .copied()
            .filter(|c| !c.is_ascii_whitespace())
            .collect();
        if !self.zlib {
            let hlen = 4 * self.header_size().div_ceil(3);
            // Header and data encoded apart: the header's base64 is padded. (A tiny array
            // encoded together with its header fits the same padded length: then the
            // decoded bytes hold exactly header + data.)
            let tiny_joint = |h: &[u8]| -> bool {
                let hs = self.header_size();
                h.len() > hs
                    && self
                        .read_uint(&mut Bytes::new(h))
                        .map(|n| h.len() as u64 == hs as u64 + n)
                        .unwrap_or(false)
            };
            if clean.len() >= hlen
                && clean[..hlen].contains(&b'=')
                && !tiny_joint(&b64(&clean[..hlen], loc)?)
            {
                let h = b64(&clean[..hlen], loc)?;
                let n = self.read_uint(&mut Bytes::new(&h))?;
                let data = b64(&clean[hlen..], loc)?;
                if (data.len() as u64) < n {
                    return Err(Error::at(
                        ErrorKind::Truncated {
                            what: "inline binary data".into(),
                        },
                        loc,
                    ));
                }
                return Ok(data[..n as usize].to_vec());
            }
            let all = b64(&clean, loc)?;
            return self.raw_block(&mut Bytes::new(&all), want, loc);
        }
        // Compressed: the header (3 + nblocks integers) is one base64 run.
        let hs = self.header_size();
        let first = b64(&clean[..(4 * (3 * hs).div_ceil(3)).min(clean.len())], loc)?;
        let nblocks = self.read_uint(&mut Bytes::new(&first))? as usize;
        if nblocks > clean.len() {
            return Err(Error::at(
                ErrorKind::CountTooLarge {
                    what: "compressed blocks".into(),
                    count: nblocks as u64,
                    max: clean.len() as u64,
                },
                loc,
            ));
        }
        let hlen = 4 * ((3 + nblocks) * hs).div_ceil(3);
        if clean.len() < hlen {
            return Err(Error::at(
                ErrorKind::Truncated {
                    what: "a compression header".into(),
                },
                loc,
            ));
        }
        let mut joined = b64(&clean[..hlen], loc)?;
        joined.truncate((3 + nblocks) * hs);
        joined.extend(b64(&clean[hlen..], loc)?);
        self.raw_block(&mut Bytes::new(&joined), want, loc)
    }

    /// Length in characters of the base64 block (header and data) at the start of `text`.
    fn base64_len(&self, text: &[u8], loc: Location) -> Result<usize> {
        let hs = self.header_size();
        let enc = |bytes: usize| 4 * bytes.div_ceil(3);
        let short = || {
            Error::at(
                ErrorKind::Truncated {
                    what: "appended base64 data".into(),
                },
                loc,
            )
        };
        let len = if !self.zlib {
            let hlen = enc(hs);
            let head = text.get(..hlen).ok_or_else(short)?;
            let decoded = b64(head, loc)?;
            let n = self.read_uint(&mut Bytes::new(&decoded))? as usize;
            if head.contains(&b'=') && decoded.len() == hs + n {
                hlen // a tiny array encoded together with its header
            } else if head.contains(&b'=') {
                hlen.saturating_add(enc(n))
            } else {
                let n = self.read_uint(&mut Bytes::new(&b64(head, loc)?))? as usize;
                enc(hs.saturating_add(n))
            }
        } else {
            let first = b64(text.get(..enc(3 * hs)).ok_or_else(short)?, loc)?;
            let nblocks = self.read_uint(&mut Bytes::new(&first))? as usize;
            if nblocks > text.len() {
                return Err(short());
            }
            let hlen = enc((3 + nblocks) * hs);
            let head = b64(text.get(..hlen).ok_or_else(short)?, loc)?;
            let mut c = Bytes::new(&head);
            let mut total = 0usize;
            for i in 0..3 + nblocks {
                let v = self.read_uint(&mut c)? as usize;
                if i >= 3 {
                    total = total.saturating_add(v);
                }
            }
            hlen.saturating_add(enc(total))
        };
        if len > text.len() {
            return Err(short());
        }
        Ok(len)
    }

    fn array(&self, n: &Node, count: usize) -> Result<Vec<f64>> {
        let loc = n.loc();
        let ty = n.attr("type").unwrap_or("Float32");
        let size = size_of(ty).ok_or_else(|| {
            Error::at(
                ErrorKind::UnknownEncoding(format!("VTU data type {ty:?}")),
                loc,
            )
        })?;
        match n.attr("format").unwrap_or("ascii") {
            "ascii" => {
                let toks: Vec<&str> = n.text.split_ascii_whitespace().collect();
                if toks.len() < count {
                    return Err(Error::at(
                        ErrorKind::Truncated {
                            what: format!(
                                "an ascii array of {count} values (found {})",
                                toks.len()
                            ),
                        },
                        loc,
                    ));
                }
                toks[..count]
                    .iter()
                    .map(|t| parse_f64(t).ok_or_else(|| Error::syntax(loc, "a number", quote(t))))
                    .collect()
            }
            "binary" => {
                let data = self.base64_block(n.text.as_bytes(), count * size, loc)?;
                decode_values(&data, ty, self.endian, count, loc)
            }
            "appended" => {
                let (app, base64) = self
                    .appended
                    .ok_or_else(|| Error::syntax(loc, "an <AppendedData> section", "none"))?;
                let off: usize = n
                    .attr("offset")
                    .unwrap_or("0")
                    .trim()
                    .parse()
                    .map_err(|_| {
                        Error::syntax(loc, "an integer offset", n.attr("offset").unwrap_or(""))
                    })?;
                if off > app.len() {
                    return Err(Error::at(
                        ErrorKind::Truncated {
                            what: format!("appended data at offset {off}"),
                        },
                        loc,
                    ));
                }
                let data = if base64 {
                    // Arrays follow each other without a separator: take exactly this one.
                    let rest: Vec<u8> = app[off..]
                        .iter()
                        .copied()
                        .take_while(|&c| c != b'<')
                        .filter(|c| !c.is_ascii_whitespace())
                        .collect();
                    let len = self.base64_len(&rest, loc)?;
                    self.base64_block(&rest[..len], count * size, loc)?
                } else {
                    self.raw_block(&mut Bytes::at(app, off), count * size, loc)?
                };
                decode_values(&data, ty, self.endian, count, loc)
            }
            other => Err(Error::at(
                ErrorKind::UnknownEncoding(format!("DataArray format {other:?}")),
                loc,
            )),
        }
    }

    fn fields(&self, section: Option<&Node>, rows: usize) -> Result<Vec<Field>> {
        let mut out = Vec::new();
        if let Some(s) = section {
            for (k, a) in s.children_named("DataArray").enumerate() {
                let nc: usize = a
                    .attr("NumberOfComponents")
                    .unwrap_or("1")
                    .trim()
                    .parse()
                    .unwrap_or(1)
                    .max(1);
                let name = a
                    .attr("Name")
                    .map(|s| s.to_string())
                    .unwrap_or_else(|| format!("array{k}"));
                let v = self.array(
                    a,
                    rows.checked_mul(nc)
                        .ok_or_else(|| Error::unsupported("array too large"))?,
                )?;
                let ty = a.attr("type").unwrap_or("Float32");
                let mut f = if nc == 1 {
                    Field::scalar(name, v)
                } else {
                    Field::vector(name, nc, v)
                };
                f.integer = ty.contains("Int");
                out.push(f);
            }
        }
        Ok(out)
    }
}

/// The XML part of a VTU file (a copy when appended data had to be cut out).
type XmlPart<'a> = std::borrow::Cow<'a, [u8]>;

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    // Appended raw data is not XML: cut it out before parsing.
    let (xml_bytes, appended): (XmlPart<'_>, Option<(&[u8], bool)>) =
        match find(bytes, b"<AppendedData") {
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
        };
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
    let ctx = Ctx {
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
    };
    let grid = root
        .child("UnstructuredGrid")
        .ok_or_else(|| Error::syntax(root.loc(), "an <UnstructuredGrid> element", "none"))?;
    let mut raw = Raw::default();
    let mut cells = Cells {
        types: Vec::new(),
        offsets: vec![0],
        conn: Vec::new(),
    };
    let mut cell_fields: Vec<Field> = Vec::new();
    for piece in grid.children_named("Piece") {
        let loc = piece.loc();
        let count = |k: &str| -> Result<usize> {
            piece.attr(k).unwrap_or("0").trim().parse().map_err(|_| {
                Error::syntax(loc, format!("an integer {k}"), piece.attr(k).unwrap_or(""))
            })
        };
        let (np, nc) = (count("NumberOfPoints")?, count("NumberOfCells")?);
        let limit = bytes.len() + 1;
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
        let base = raw.vertices.len();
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
            raw.vertices.push([c[0], c[1], c[2]]);
        }
        if nc > 0 {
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
        merge(
            &mut raw.point_fields,
            ctx.fields(piece.child("PointData"), np)?,
            base,
        );
        merge(
            &mut cell_fields,
            ctx.fields(piece.child("CellData"), nc)?,
            cells.types.len() - nc,
        );
    }
    // Metadata: FieldData arrays. Ours are UInt8 arrays of the value's UTF-8 bytes; other
    // arrays (a TimeValue, say) are kept as their numbers separated by spaces.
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
            if n > bytes.len() {
                return Err(Error::at(
                    ErrorKind::CountTooLarge {
                        what: format!("values of field-data array {name:?}"),
                        count: n as u64,
                        max: bytes.len() as u64,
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
    convert(&mut raw, &cells, cell_fields)?;
    Ok(raw)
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

fn data_array(
    s: &mut String,
    name: &str,
    ty: &str,
    nc: usize,
    vals: &[f64],
    int: bool,
    encoding: Encoding,
) {
    let fmt = if encoding == Encoding::Ascii {
        "ascii"
    } else {
        "binary"
    };
    // Scalars carry no NumberOfComponents, as VTK writes them (meshio then reads a 1-D array).
    let comps = if nc == 1 {
        String::new()
    } else {
        format!(" NumberOfComponents=\"{nc}\"")
    };
    s.push_str(&format!(
        "        <DataArray type=\"{ty}\" Name=\"{}\"{comps} format=\"{fmt}\">\n",
        escape(name)
    ));
    if fmt == "ascii" {
        s.push_str("          ");
        for (i, x) in vals.iter().enumerate() {
            if i > 0 {
                s.push(' ');
            }
            if int {
                s.push_str(&(*x as i64).to_string());
            } else {
                crate::fmt_f64(*x, s);
            }
        }
    } else {
        let mut bytes = Vec::with_capacity(vals.len() * 8);
        for x in vals {
            match ty {
                "UInt8" => bytes.push(*x as u8),
                "Int32" => bytes.extend_from_slice(&(*x as i32).to_le_bytes()),
                "Int64" => bytes.extend_from_slice(&(*x as i64).to_le_bytes()),
                _ => bytes.extend_from_slice(&x.to_le_bytes()),
            }
        }
        let e = base64::engine::general_purpose::STANDARD;
        s.push_str("          ");
        s.push_str(&e.encode((bytes.len() as u64).to_le_bytes()));
        s.push_str(&e.encode(&bytes));
    }
    s.push_str("\n        </DataArray>\n");
}

fn write_fields(s: &mut String, tag: &str, fields: &Fields, encoding: Encoding) {
    s.push_str(&format!("      <{tag}>\n"));
    for f in fields {
        let int = f.integer
            && f.values
                .as_slice()
                .iter()
                .all(|x| x.fract() == 0.0 && x.abs() < 2.1e9);
        data_array(
            s,
            &f.name,
            if int { "Int32" } else { "Float64" },
            f.values.dim(),
            f.values.as_slice(),
            int,
            encoding,
        );
    }
    s.push_str(&format!("      </{tag}>\n"));
}

pub(crate) fn write(data: &Data, encoding: Encoding) -> Result<Vec<u8>> {
    need_vertices(data, "VTU")?;
    let (v, f, t) = parts(data);
    let (conn, k, ty): (Vec<f64>, usize, f64) = if !t.is_empty() {
        (t.iter().flatten().map(|&i| i as f64).collect(), 4, 10.0)
    } else if !f.is_empty() {
        (f.iter().flatten().map(|&i| i as f64).collect(), 3, 5.0)
    } else {
        ((0..v.len()).map(|i| i as f64).collect(), 1, 1.0)
    };
    let nc = conn.len() / k;
    let mut s = String::from("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n");
    if let Some(md) = data.metadata().filter(|m| !m.is_empty()) {
        s.push_str("    <FieldData>\n");
        for (k, v) in md {
            let codes: Vec<String> = v.bytes().map(|b| b.to_string()).collect();
            s.push_str(&format!(
                "      <DataArray type=\"UInt8\" Name=\"{}\" NumberOfTuples=\"{}\" format=\"ascii\">{}</DataArray>\n",
                crate::xml::escape(k),
                codes.len(),
                codes.join(" ")
            ));
        }
        s.push_str("    </FieldData>\n");
    }
    s.push_str(&format!(
        "    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{nc}\">\n",
        v.len()
    ));
    write_fields(&mut s, "PointData", data.point_fields(), encoding);
    if let Some(cf) = element_fields(data) {
        write_fields(&mut s, "CellData", cf, encoding);
    }
    s.push_str("      <Points>\n");
    let coords: Vec<f64> = v.iter().flatten().copied().collect();
    data_array(&mut s, "Points", "Float64", 3, &coords, false, encoding);
    s.push_str("      </Points>\n      <Cells>\n");
    data_array(&mut s, "connectivity", "Int64", 1, &conn, true, encoding);
    let offsets: Vec<f64> = (1..=nc).map(|c| (c * k) as f64).collect();
    data_array(&mut s, "offsets", "Int64", 1, &offsets, true, encoding);
    data_array(&mut s, "types", "UInt8", 1, &vec![ty; nc], true, encoding);
    s.push_str("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
    Ok(s.into_bytes())
}
