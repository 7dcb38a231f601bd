//! Tab-separated per-vertex fields: a header row of names, then one row per vertex. Each
//! column is read as a scalar field; vector fields are written one column per component
//! (`name_0`, `name_1`, ...). Integer columns (no decimal point or exponent anywhere) are
//! marked as integer fields.
use crate::cursor::{parse_f64, quote};
use crate::error::{Error, Location, Result};
use crate::Data;
use spdeshape_mesh::Field;

pub(crate) fn parse(bytes: &[u8]) -> Result<Vec<Field>> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        Error::syntax(
            Location::Byte(e.valid_up_to() as u64),
            "UTF-8 text",
            "other bytes",
        )
    })?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, head)) = lines.next() else {
        return Ok(Vec::new());
    };
    let names: Vec<&str> = head.split('\t').map(|s| s.trim()).collect();
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut int = vec![true; names.len()];
    for (ln, line) in lines {
        let vals: Vec<&str> = line.split('\t').collect();
        if vals.len() != names.len() {
            return Err(Error::syntax(
                Location::Line(ln + 1),
                format!("{} tab-separated values (one per header name)", names.len()),
                format!("{}", vals.len()),
            ));
        }
        for (k, v) in vals.iter().enumerate() {
            let v = v.trim();
            let x = parse_f64(v).ok_or_else(|| {
                Error::syntax(
                    Location::Line(ln + 1),
                    format!("a number in column \"{}\"", names[k]),
                    quote(v),
                )
            })?;
            if v.contains(['.', 'e', 'E', 'n', 'N', 'i', 'I']) {
                int[k] = false;
            }
            cols[k].push(x);
        }
    }
    Ok(names
        .iter()
        .zip(cols)
        .zip(int)
        .map(|((n, c), i)| {
            let mut f = Field::scalar(n.to_string(), c);
            f.integer = i;
            f
        })
        .collect())
}

pub(crate) fn write(data: &Data) -> Result<Vec<u8>> {
    let fields = data.point_fields();
    if fields.is_empty() {
        return Err(Error::cannot_hold(
            "TSV holds per-vertex fields and this data has none",
        ));
    }
    let mut cols: Vec<(String, &[f64], usize, usize, bool)> = Vec::new();
    for f in fields {
        let d = f.values.dim();
        for c in 0..d {
            let name = if d == 1 {
                f.name.clone()
            } else {
                format!("{}_{c}", f.name)
            };
            cols.push((
                name.replace(['\t', '\n'], " "),
                f.values.as_slice(),
                d,
                c,
                f.integer,
            ));
        }
    }
    let mut s = cols
        .iter()
        .map(|c| c.0.as_str())
        .collect::<Vec<_>>()
        .join("\t");
    s.push('\n');
    for i in 0..fields.rows() {
        for (k, (_, v, d, c, int)) in cols.iter().enumerate() {
            if k > 0 {
                s.push('\t');
            }
            let x = v[i * d + c];
            if *int && x.fract() == 0.0 {
                s.push_str(&(x as i64).to_string());
            } else {
                crate::fmt_f64(x, &mut s);
            }
        }
        s.push('\n');
    }
    Ok(s.into_bytes())
}
