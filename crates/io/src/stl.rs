//! STL, ASCII and binary. Binary is recognised by its size (84 + 50 n bytes for n facets).
//! Each facet corner becomes its own vertex unless welding is asked for, in which case
//! corners with bit-identical coordinates share one vertex (numbered in first-seen order).
//! Binary STL stores float32: writing rounds coordinates to single precision.
use std::collections::HashMap;

use crate::cursor::{quote, read_f32, read_u32, Bytes, Endian, Text};
use crate::error::{Error, ErrorKind, Location, Result};
use crate::{fmt_point, no_tets, parts, Data, Encoding, Raw};
use spdeshape_mesh::Point;

pub(crate) fn parse(bytes: &[u8], weld: bool) -> Result<Raw> {
    let binary_size = bytes.len() >= 84 && {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        84 + 50 * n == bytes.len() as u64
    };
    let text_start = bytes
        .iter()
        .position(|c| !c.is_ascii_whitespace())
        .unwrap_or(0);
    let corners = if binary_size {
        parse_binary(bytes)?
    } else if bytes[text_start..].starts_with(b"solid") {
        parse_ascii(bytes)?
    } else if bytes.len() >= 84 {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        return Err(Error::byte(
            80,
            ErrorKind::CountTooLarge {
                what: "binary STL facets".into(),
                count: n,
                max: (bytes.len() as u64 - 84) / 50,
            },
        ));
    } else {
        return Err(Error::byte(
            0,
            ErrorKind::Truncated {
                what: "the binary STL header (84 bytes)".into(),
            },
        ));
    };
    let mut raw = Raw::default();
    if weld {
        let mut seen: HashMap<[u64; 3], u32> = HashMap::with_capacity(corners.len() / 4);
        let mut tri = [0u32; 3];
        for (k, p) in corners.iter().enumerate() {
            let key = [p[0].to_bits(), p[1].to_bits(), p[2].to_bits()];
            let id = *seen.entry(key).or_insert_with(|| {
                raw.vertices.push(*p);
                (raw.vertices.len() - 1) as u32
            });
            tri[k % 3] = id;
            if k % 3 == 2 {
                if tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] {
                    return Err(Error::unsupported(format!(
                        "facet {} has two identical corners, so it collapses when welded; read without welding or remove the facet",
                        k / 3
                    )));
                }
                raw.tris.push(tri);
            }
        }
        raw.notes.push(format!(
            "welded {} facet corners into {} vertices",
            corners.len(),
            raw.vertices.len()
        ));
    } else {
        raw.tris = (0..corners.len() as u32 / 3)
            .map(|f| [3 * f, 3 * f + 1, 3 * f + 2])
            .collect();
        raw.vertices = corners;
    }
    Ok(raw)
}

fn parse_binary(bytes: &[u8]) -> Result<Vec<Point>> {
    let mut c = Bytes::at(bytes, 80);
    let n = read_u32(&mut c, Endian::Little, "the facet count")? as usize;
    c.check_count(n as u64, 50, "binary STL facets")?;
    let mut out = Vec::with_capacity(3 * n);
    for f in 0..n {
        c.take(12, "a facet normal")?;
        for k in 0..3 {
            let at = c.pos() as u64;
            let mut p = [0.0; 3];
            for x in p.iter_mut() {
                *x = read_f32(&mut c, Endian::Little, "a facet corner")? as f64;
            }
            if !p.iter().all(|x| x.is_finite()) {
                return Err(Error::byte(
                    at,
                    ErrorKind::NonFinite {
                        what: format!("facet {f} corner {k}"),
                    },
                ));
            }
            out.push(p);
        }
        c.take(2, "a facet attribute")?;
    }
    Ok(out)
}

fn parse_ascii(bytes: &[u8]) -> Result<Vec<Point>> {
    let mut t = Text::new(bytes, false);
    t.token("solid")?;
    t.rest_of_line();
    let mut out = Vec::new();
    let mut f = 0usize;
    loop {
        let Some(tok) = t.next_bytes() else {
            return Err(Error::line(
                t.last_line(),
                ErrorKind::Truncated {
                    what: "the STL solid (no endsolid)".into(),
                },
            ));
        };
        match tok {
            b"endsolid" => break,
            b"facet" => {
                t.rest_of_line(); // normal nx ny nz
                expect(&mut t, "outer")?;
                expect(&mut t, "loop")?;
                for k in 0..3 {
                    expect(&mut t, "vertex")?;
                    out.push(t.point(&format!("facet {f} corner {k}"))?);
                }
                expect(&mut t, "endloop")?;
                expect(&mut t, "endfacet")?;
                f += 1;
            }
            other => {
                return Err(Error::syntax(
                    t.loc(),
                    "\"facet\" or \"endsolid\"",
                    quote(&String::from_utf8_lossy(other)),
                ))
            }
        }
    }
    Ok(out)
}

fn expect(t: &mut Text<'_>, word: &str) -> Result<()> {
    let tok = t.token(word)?;
    if tok != word {
        return Err(Error::syntax(
            Location::Line(t.last_line()),
            format!("\"{word}\""),
            quote(tok),
        ));
    }
    Ok(())
}

fn normal(a: &Point, b: &Point, c: &Point) -> Point {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if l > 0.0 {
        [n[0] / l, n[1] / l, n[2] / l]
    } else {
        [0.0; 3]
    }
}

pub(crate) fn write(data: &Data, encoding: Encoding) -> Result<Vec<u8>> {
    no_tets(data, "STL")?;
    let (v, f, _) = parts(data);
    if f.is_empty() {
        return Err(Error::cannot_hold(
            "STL stores triangles only and this data has none; write points as .xyz or .ply",
        ));
    }
    if encoding == Encoding::Ascii {
        let mut s = String::from("solid spdeshape\n");
        for t in f {
            let (a, b, c) = (&v[t[0] as usize], &v[t[1] as usize], &v[t[2] as usize]);
            let n = normal(a, b, c);
            s.push_str(&format!(
                "facet normal {:?} {:?} {:?}\n outer loop\n",
                n[0], n[1], n[2]
            ));
            for p in [a, b, c] {
                s.push_str("  vertex ");
                fmt_point(p, &mut s);
                s.push('\n');
            }
            s.push_str(" endloop\nendfacet\n");
        }
        s.push_str("endsolid spdeshape\n");
        return Ok(s.into_bytes());
    }
    let mut out = vec![0u8; 80];
    out[..22].copy_from_slice(b"binary STL, spdeshape ");
    out.extend_from_slice(&(f.len() as u32).to_le_bytes());
    for t in f {
        let (a, b, c) = (&v[t[0] as usize], &v[t[1] as usize], &v[t[2] as usize]);
        for x in normal(a, b, c).iter().chain(a).chain(b).chain(c) {
            out.extend_from_slice(&(*x as f32).to_le_bytes());
        }
        out.extend_from_slice(&[0, 0]);
    }
    Ok(out)
}
