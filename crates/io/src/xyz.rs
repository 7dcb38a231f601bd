//! Point cloud text: one point per line, `x y z` or `x y z nx ny nz`; `#` comments.
use crate::cursor::{parse_f64, quote};
use crate::error::Location;
use crate::error::{Error, ErrorKind, Result};
use crate::{fmt_f64, fmt_point, need_vertices, parts, Data, Raw};
use spdeshape_mesh::{Field, FieldValues};

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    let mut raw = Raw::default();
    let mut normals: Vec<f64> = Vec::new();
    let mut cols = None;
    for (ln, line) in bytes.split(|&c| c == b'\n').enumerate() {
        let ln = ln + 1;
        let line = std::str::from_utf8(line)
            .map_err(|_| Error::syntax(Location::Line(ln), "text", "bytes that are not UTF-8"))?;
        let line = line.split('#').next().unwrap_or("");
        let toks: Vec<&str> = line.split_ascii_whitespace().collect();
        if toks.is_empty() {
            continue;
        }
        if toks.len() != 3 && toks.len() != 6 {
            return Err(Error::syntax(
                Location::Line(ln),
                "3 (x y z) or 6 (x y z nx ny nz) numbers",
                format!("{} values", toks.len()),
            ));
        }
        match cols {
            None => cols = Some(toks.len()),
            Some(c) if c != toks.len() => {
                return Err(Error::syntax(
                    Location::Line(ln),
                    format!("{c} values like the lines before"),
                    format!("{} values", toks.len()),
                ))
            }
            _ => {}
        }
        let mut vals = [0.0; 6];
        for (k, tok) in toks.iter().enumerate() {
            vals[k] = parse_f64(tok)
                .ok_or_else(|| Error::syntax(Location::Line(ln), "a number", quote(tok)))?;
            if !vals[k].is_finite() {
                return Err(Error::line(
                    ln,
                    ErrorKind::NonFinite {
                        what: format!("point {} value {k}", raw.vertices.len()),
                    },
                ));
            }
        }
        raw.vertices.push([vals[0], vals[1], vals[2]]);
        if toks.len() == 6 {
            normals.extend_from_slice(&vals[3..6]);
        }
    }
    if cols == Some(6) {
        raw.point_fields.push(Field::vector("normals", 3, normals));
    }
    Ok(raw)
}

pub(crate) fn write(data: &Data) -> Result<Vec<u8>> {
    need_vertices(data, "XYZ")?;
    let (v, _, _) = parts(data);
    let normals = data
        .point_fields()
        .get("normals")
        .and_then(|f| match &f.values {
            FieldValues::Vector { dim: 3, data } => Some(data),
            _ => None,
        });
    let mut s = String::with_capacity(v.len() * 60);
    for (i, p) in v.iter().enumerate() {
        fmt_point(p, &mut s);
        if let Some(n) = normals {
            for k in 0..3 {
                s.push(' ');
                fmt_f64(n[3 * i + k], &mut s);
            }
        }
        s.push('\n');
    }
    Ok(s.into_bytes())
}
