//! NumPy `.npy` (versions 1-3): one per-vertex field, shape `(#V,)` or `(#V, d)`, dtypes
//! `f4 f8 i1 i2 i4 i8 u1 u2 u4 u8 b1`, either byte order, C or Fortran order. Written as
//! `<f8`, or `<i8` for integer fields, in C order. A hand parser: the header is a tiny
//! Python literal, and the shape must be checked against the file size before allocating.
use crate::cursor::{
    read_f32, read_f64, read_i16, read_i32, read_i64, read_u16, read_u32, read_u64, Bytes, Endian,
};
use crate::error::{Error, ErrorKind, Location, Result};
use crate::Data;
use spdeshape_mesh::{Field, FieldValues};

pub(crate) fn parse(bytes: &[u8]) -> Result<Field> {
    if !bytes.starts_with(b"\x93NUMPY") {
        return Err(Error::byte(
            0,
            ErrorKind::Syntax {
                expected: "the .npy magic \\x93NUMPY".into(),
                found: "other bytes".into(),
            },
        ));
    }
    let mut c = Bytes::at(bytes, 6);
    let major = c.u8("the version")?;
    c.u8("the version")?;
    let hlen = match major {
        1 => read_u16(&mut c, Endian::Little, "the header length")? as usize,
        2 | 3 => read_u32(&mut c, Endian::Little, "the header length")? as usize,
        v => {
            return Err(Error::byte(
                6,
                ErrorKind::UnknownEncoding(format!(".npy version {v}")),
            ))
        }
    };
    let hstart = c.pos();
    let header = c.take(hlen, "the header")?;
    let header = std::str::from_utf8(header).map_err(|_| {
        Error::syntax(
            Location::Byte(hstart as u64),
            "a text header",
            "other bytes",
        )
    })?;
    let get = |key: &str| -> Option<&str> {
        let k = header.find(&format!("'{key}'"))?;
        Some(
            header[k + key.len() + 2..]
                .trim_start()
                .strip_prefix(':')?
                .trim_start(),
        )
    };
    let loc = Location::Byte(hstart as u64);
    let descr = get("descr")
        .and_then(|s| s.strip_prefix('\''))
        .and_then(|s| s.split('\'').next())
        .ok_or_else(|| Error::syntax(loc, "a 'descr' entry", crate::cursor::quote(header)))?;
    let fortran = get("fortran_order")
        .map(|s| s.starts_with("True"))
        .unwrap_or(false);
    let shape_s = get("shape")
        .and_then(|s| s.strip_prefix('('))
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| Error::syntax(loc, "a 'shape' entry", crate::cursor::quote(header)))?;
    let shape: Vec<usize> = shape_s
        .split(',')
        .map(|x| x.trim())
        .filter(|x| !x.is_empty())
        .map(|x| {
            x.trim_end_matches('L')
                .parse::<usize>()
                .map_err(|_| Error::syntax(loc, "an integer shape", crate::cursor::quote(x)))
        })
        .collect::<Result<_>>()?;
    let (rows, dim) = match shape.as_slice() {
        [n] => (*n, 1),
        [n, d] => (*n, *d),
        other => {
            return Err(Error::unsupported(format!(
                "a .npy field must be 1-D (#V) or 2-D (#V by d), but the shape is {other:?}"
            )))
        }
    };
    let (endian, kind, size) = {
        let b = descr.as_bytes();
        let (e, rest) = match b.first() {
            Some(b'<') | Some(b'|') | Some(b'=') => (Endian::Little, &descr[1..]),
            Some(b'>') => (Endian::Big, &descr[1..]),
            _ => (Endian::Little, descr),
        };
        let kind = rest.chars().next().unwrap_or('?');
        let size: usize = rest
            .get(kind.len_utf8()..)
            .and_then(|s| s.parse().ok())
            .unwrap_or(0);
        (e, kind, size)
    };
    let supported = matches!(
        (kind, size),
        ('f', 4 | 8) | ('i', 1 | 2 | 4 | 8) | ('u', 1 | 2 | 4 | 8) | ('b', 1)
    );
    if !supported {
        return Err(Error::at(
            ErrorKind::UnknownEncoding(format!(
                ".npy dtype {descr:?}; use float32/64 or an integer type"
            )),
            loc,
        ));
    }
    let count = rows.checked_mul(dim).ok_or_else(|| {
        Error::at(
            ErrorKind::CountTooLarge {
                what: "values".into(),
                count: u64::MAX,
                max: 0,
            },
            loc,
        )
    })?;
    c.check_count(count as u64, size as u64, "values")?;
    let mut v = Vec::with_capacity(count);
    for _ in 0..count {
        let w = "a value";
        v.push(match (kind, size) {
            ('f', 4) => read_f32(&mut c, endian, w)? as f64,
            ('f', _) => read_f64(&mut c, endian, w)?,
            ('i', 1) => c.u8(w)? as i8 as f64,
            ('i', 2) => read_i16(&mut c, endian, w)? as f64,
            ('i', 4) => read_i32(&mut c, endian, w)? as f64,
            ('i', _) => read_i64(&mut c, endian, w)? as f64,
            ('u', 1) | ('b', _) => c.u8(w)? as f64,
            ('u', 2) => read_u16(&mut c, endian, w)? as f64,
            ('u', 4) => read_u32(&mut c, endian, w)? as f64,
            _ => read_u64(&mut c, endian, w)? as f64,
        });
    }
    if fortran && dim > 1 {
        let mut t = vec![0.0; count];
        for i in 0..rows {
            for j in 0..dim {
                t[i * dim + j] = v[j * rows + i];
            }
        }
        v = t;
    }
    let mut f = if shape.len() == 1 {
        Field::scalar("values", v)
    } else {
        Field::vector("values", dim, v)
    };
    f.integer = kind != 'f';
    Ok(f)
}

pub(crate) fn write(data: &Data) -> Result<Vec<u8>> {
    let fields = data.point_fields();
    let [field] = fields.iter().collect::<Vec<_>>()[..] else {
        return Err(Error::cannot_hold(format!(
            "a .npy file holds one per-vertex field, but this data has {}; write several as .tsv or .vtu",
            fields.len()
        )));
    };
    let rows = field.values.rows();
    let shape = match &field.values {
        FieldValues::Scalar(_) => format!("({rows},)"),
        FieldValues::Vector { dim, .. } => format!("({rows}, {dim})"),
    };
    let int = field.integer && field.values.as_slice().iter().all(|x| x.fract() == 0.0);
    let descr = if int { "<i8" } else { "<f8" };
    let mut header = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape}, }}");
    // Pad so that data start on a 64-byte boundary; the header ends with a newline.
    let total = 10 + header.len() + 1;
    header.push_str(&" ".repeat((64 - total % 64) % 64));
    header.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    for x in field.values.as_slice() {
        if int {
            out.extend_from_slice(&(*x as i64).to_le_bytes());
        } else {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    Ok(out)
}
