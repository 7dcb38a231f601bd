//! Wavefront OBJ: `v x y z` and `f a b c ...` lines (indices 1-based, negative = relative,
//! `a/t/n` forms accepted). Other statements (`vt`, `vn`, `g`, `usemtl`, ...) are ignored.
use crate::cursor::{parse_f64, quote, to_index};
use crate::error::Location;
use crate::error::{Error, ErrorKind, Result};
use crate::off::{fan, note_polygons};
use crate::{fmt_point, no_tets, parts, Data, Raw};

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    let mut raw = Raw::default();
    let (mut polygons, mut skipped) = (0usize, 0usize);
    let mut face: Vec<i64> = Vec::new();
    let mut idx = Vec::new();
    let mut faces_raw: Vec<(usize, Vec<i64>, usize)> = Vec::new(); // (line, indices, verts so far)
    for (ln, line) in bytes.split(|&c| c == b'\n').enumerate() {
        let ln = ln + 1;
        let line = std::str::from_utf8(line)
            .map_err(|_| Error::syntax(Location::Line(ln), "text", "bytes that are not UTF-8"))?;
        let line = line.split('#').next().unwrap_or("");
        let mut it = line.split_ascii_whitespace();
        match it.next() {
            Some("v") => {
                let mut p = [0.0; 3];
                for (k, c) in p.iter_mut().enumerate() {
                    let tok = it.next().ok_or_else(|| {
                        Error::line(
                            ln,
                            ErrorKind::Truncated {
                                what: format!("vertex {} coordinate {k}", raw.vertices.len()),
                            },
                        )
                    })?;
                    *c = parse_f64(tok).ok_or_else(|| {
                        Error::syntax(Location::Line(ln), "a vertex coordinate", quote(tok))
                    })?;
                    if !c.is_finite() {
                        return Err(Error::line(
                            ln,
                            ErrorKind::NonFinite {
                                what: format!("vertex {} coordinate {k}", raw.vertices.len()),
                            },
                        ));
                    }
                }
                raw.vertices.push(p);
            }
            Some("f") => {
                face.clear();
                for tok in it {
                    let first = tok.split('/').next().unwrap_or("");
                    let i: i64 = first.parse().map_err(|_| {
                        Error::syntax(Location::Line(ln), "a face index", quote(tok))
                    })?;
                    face.push(i);
                }
                faces_raw.push((ln, face.clone(), raw.vertices.len()));
            }
            _ => {}
        }
    }
    let nv = raw.vertices.len();
    for (fi, (ln, f, seen)) in faces_raw.into_iter().enumerate() {
        idx.clear();
        for (c, &i) in f.iter().enumerate() {
            // 1-based; negative counts back from the vertices defined so far.
            let z = if i > 0 {
                i - 1
            } else if i < 0 {
                seen as i64 + i
            } else {
                -1
            };
            idx.push(to_index(
                z,
                nv,
                || format!("face {fi} corner {c} (OBJ index {i})"),
                Location::Line(ln),
            )?);
        }
        fan(&idx, &mut raw.tris, &mut polygons, &mut skipped);
    }
    note_polygons(&mut raw, polygons, skipped);
    Ok(raw)
}

pub(crate) fn write(data: &Data) -> Result<Vec<u8>> {
    no_tets(data, "OBJ")?;
    let (v, f, _) = parts(data);
    let mut s = String::with_capacity(v.len() * 60 + f.len() * 24);
    s.push_str("# written by spdeshape\n");
    for p in v {
        s.push_str("v ");
        fmt_point(p, &mut s);
        s.push('\n');
    }
    for t in f {
        s.push_str(&format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1));
    }
    Ok(s.into_bytes())
}
