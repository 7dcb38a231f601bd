//! OFF: `OFF` (or `COFF`, `NOFF`, `CNOFF`, ...) header, `#V #F #E`, vertex rows, face rows
//! `k i_1 .. i_k`. Extra columns (colours, normals) are skipped; polygons are fan-split.
use crate::cursor::{quote, to_index, Text};
use crate::error::{Error, Result};
use crate::{fmt_point, no_tets, parts, Data, Raw};

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    let mut t = Text::new(bytes, true);
    let first = t.token("the OFF header")?;
    let (nv_tok_consumed, nv) = if first.ends_with("OFF") {
        if first.contains('4') || first.contains('n') {
            return Err(Error::unsupported(format!(
                "OFF variant {first} (dimension other than 3) is not supported"
            )));
        }
        (false, 0)
    } else {
        // Header keyword omitted: the first token is already the vertex count.
        let n = first
            .parse::<usize>()
            .map_err(|_| Error::syntax(t.loc(), "\"OFF\" or a vertex count", quote(first)))?;
        (true, n)
    };
    let nv = if nv_tok_consumed {
        nv
    } else {
        t.count("the vertex count")?
    };
    let nf = t.count("the face count")?;
    let _ne = t.count("the edge count")?;
    t.skip_line();
    t.check_count(nv, 3, "vertices")?;
    let mut raw = Raw::default();
    raw.vertices.reserve(nv);
    for i in 0..nv {
        let p = t.point(&format!("vertex {i} coordinate"))?;
        raw.vertices.push(p);
        t.skip_line();
    }
    t.check_count(nf, 4, "faces")?;
    raw.tris.reserve(nf);
    let (mut polygons, mut skipped) = (0usize, 0usize);
    let mut idx = Vec::new();
    for f in 0..nf {
        let k = t.count(&format!("the corner count of face {f}"))?;
        t.check_count(k, 1, "corners")?;
        idx.clear();
        for c in 0..k {
            let i = t.int(&format!("face {f} corner {c}"))?;
            idx.push(to_index(i, nv, || format!("face {f} corner {c}"), t.loc())?);
        }
        t.skip_line();
        fan(&idx, &mut raw.tris, &mut polygons, &mut skipped);
    }
    note_polygons(&mut raw, polygons, skipped);
    Ok(raw)
}

/// Fan-splits a polygon (k >= 3) into triangles `(v0, v_i, v_i+1)`.
pub(crate) fn fan(idx: &[u32], out: &mut Vec<[u32; 3]>, polygons: &mut usize, skipped: &mut usize) {
    if idx.len() < 3 {
        *skipped += 1;
        return;
    }
    if idx.len() > 3 {
        *polygons += 1;
    }
    for i in 1..idx.len() - 1 {
        out.push([idx[0], idx[i], idx[i + 1]]);
    }
}

pub(crate) fn note_polygons(raw: &mut Raw, polygons: usize, skipped: usize) {
    if polygons > 0 {
        raw.notes.push(format!(
            "{polygons} polygons with more than 3 corners were split into triangles (fan from \
             their first corner)"
        ));
    }
    if skipped > 0 {
        raw.notes.push(format!(
            "{skipped} faces with fewer than 3 corners (points or edges) were not kept"
        ));
    }
}

pub(crate) fn write(data: &Data) -> Result<Vec<u8>> {
    no_tets(data, "OFF")?;
    let (v, f, _) = parts(data);
    let mut s = String::with_capacity(v.len() * 60 + f.len() * 24);
    s.push_str(&format!("OFF\n{} {} 0\n", v.len(), f.len()));
    for p in v {
        fmt_point(p, &mut s);
        s.push('\n');
    }
    for t in f {
        s.push_str(&format!("3 {} {} {}\n", t[0], t[1], t[2]));
    }
    Ok(s.into_bytes())
}
