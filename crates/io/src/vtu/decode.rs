//! Decoding `DataArray`s: ASCII, base64 (with or without zlib), appended raw or base64,
//! with the header of 32- or 64-bit sizes, into `f64` values and fields.
use super::*;

pub(super) fn b64(s: &[u8], loc: Location) -> Result<Vec<u8>> {
    base64::engine::general_purpose::STANDARD
        .decode(s)
        .map_err(|e| {
            Error::at(
                ErrorKind::UnknownEncoding(format!("the base64 data is damaged ({e})")),
                loc,
            )
        })
}

pub(super) fn size_of(ty: &str) -> Option<usize> {
    Some(match ty {
        "Int8" | "UInt8" | "Char" => 1,
        "Int16" | "UInt16" => 2,
        "Int32" | "UInt32" | "Float32" => 4,
        "Int64" | "UInt64" | "Float64" => 8,
        _ => return None,
    })
}

pub(super) fn decode_values(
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
    pub(super) fn header_size(&self) -> usize {
        if self.header64 {
            8
        } else {
            4
        }
    }
    pub(super) fn read_uint(&self, c: &mut Bytes<'_>) -> Result<u64> {
        Ok(if self.header64 {
            crate::cursor::read_u64(c, self.endian, "a block header")?
        } else {
            crate::cursor::read_u32(c, self.endian, "a block header")? as u64
        })
    }
    /// Decodes a binary block (header + data) from raw bytes starting at `c`; returns the data.
    pub(super) fn raw_block(
        &self,
        c: &mut Bytes<'_>,
        want: usize,
        loc: Location,
    ) -> Result<Vec<u8>> {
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
    pub(super) fn base64_block(&self, text: &[u8], want: usize, loc: Location) -> Result<Vec<u8>> {
        // Writers put whitespace around the base64 run, rarely inside it: a copy only then.
        let trimmed = text.trim_ascii();
        let clean: std::borrow::Cow<[u8]> = if trimmed.iter().any(|c| c.is_ascii_whitespace()) {
            trimmed
                .iter()
                .copied()
                .filter(|c| !c.is_ascii_whitespace())
                .collect::<Vec<u8>>()
                .into()
        } else {
            trimmed.into()
        };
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
                let mut data = b64(&clean[hlen..], loc)?;
                if (data.len() as u64) < n {
                    return Err(Error::at(
                        ErrorKind::Truncated {
                            what: "inline binary data".into(),
                        },
                        loc,
                    ));
                }
                data.truncate(n as usize);
                return Ok(data);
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
    pub(super) fn base64_len(&self, text: &[u8], loc: Location) -> Result<usize> {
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

    pub(super) fn array(&self, n: &Node, count: usize) -> Result<Vec<f64>> {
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

    pub(super) fn fields(&self, section: Option<&Node>, rows: usize) -> Result<Vec<Field>> {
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
