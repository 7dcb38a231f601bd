//! TetGen `.node` / `.ele` / `.face` (ASCII, `#` comments, first index 0 or 1 as the file
//! says). Reading any of the three finds its siblings by the shared base name: `.node` is
//! required, `.ele` gives tets, `.face` (without `.ele`) gives triangles. Node attributes
//! and boundary markers become the point fields `tetgen:attr<k>` and `tetgen:marker`; tet
//! attributes (regions) become `tetgen:attr<k>` on the tets, face markers `tetgen:marker`.
use std::path::{Path, PathBuf};

use crate::cursor::{to_index, Text};
use crate::error::{Error, ErrorKind, Result};
use crate::{element_fields, fmt_f64, need_vertices, parts, Data, Raw};
use spdeshape_mesh::Field;

fn sibling(path: &Path, ext: &str) -> PathBuf {
    path.with_extension(ext)
}

pub(crate) fn parse(bytes: &[u8], path: Option<&Path>) -> Result<Raw> {
    let ext = path
        .and_then(|p| p.extension())
        .and_then(|e| e.to_str())
        .unwrap_or("node")
        .to_ascii_lowercase();
    let load = |e: &str| -> Result<Option<Vec<u8>>> {
        match path {
            Some(p) if e != ext => {
                let s = sibling(p, e);
                match std::fs::read(&s) {
                    Ok(b) => Ok(Some(b)),
                    Err(err) if err.kind() == std::io::ErrorKind::NotFound => Ok(None),
                    Err(err) => Err(Error::io(err).with_path(s)),
                }
            }
            _ if e == ext => Ok(Some(bytes.to_vec())),
            _ => Ok(None),
        }
    };
    let node = load("node")?.ok_or_else(|| {
        Error::new(ErrorKind::Io(format!(
            "the TetGen node file {} is missing; .ele and .face files need it",
            path.map(|p| sibling(p, "node").display().to_string())
                .unwrap_or_default()
        )))
    })?;
    fn with<T>(path: Option<&Path>, e: &str, r: Result<T>) -> Result<T> {
        r.map_err(|err| match path {
            Some(p) => err.with_path(sibling(p, e)),
            None => err,
        })
    }
    let (mut raw, base) = with(path, "node", parse_node(&node))?;
    if let Some(ele) = load("ele")? {
        with(path, "ele", parse_ele(&ele, base, &mut raw))?;
    } else if let Some(face) = load("face")? {
        with(path, "face", parse_face(&face, base, &mut raw))?;
    }
    Ok(raw)
}

/// An attribute count must fit the bytes left (each attribute is a token of the first row).
fn check_attrs(t: &Text<'_>, na: usize) -> Result<()> {
    t.check_count(na, 1, "attributes per row")
}

fn parse_node(b: &[u8]) -> Result<(Raw, i64)> {
    let mut t = Text::new(b, true);
    let n = t.count("the node count")?;
    let dim = t.int("the dimension")?;
    if dim != 3 {
        return Err(Error::unsupported(format!(
            "TetGen node dimension {dim}; only 3 is read"
        )));
    }
    let na = t.count("the attribute count")?;
    let nb = t.count("the boundary-marker flag")?;
    check_attrs(&t, na)?;
    t.check_count(n, 4 + na + nb.min(1), "nodes")?;
    let mut raw = Raw::default();
    let mut attrs = vec![Vec::with_capacity(n); na];
    let mut markers = Vec::new();
    let mut base = 0;
    for i in 0..n {
        let id = t.int(&format!("node {i} index"))?;
        if i == 0 {
            base = id;
            if id != 0 && id != 1 {
                return Err(Error::line(
                    t.last_line(),
                    ErrorKind::Syntax {
                        expected: "a first node index of 0 or 1".into(),
                        found: id.to_string(),
                    },
                ));
            }
        } else if id != base + i as i64 {
            return Err(Error::line(
                t.last_line(),
                ErrorKind::Syntax {
                    expected: format!("node index {}", base + i as i64),
                    found: id.to_string(),
                },
            ));
        }
        raw.vertices.push(t.point(&format!("node {i} coordinate"))?);
        for a in attrs.iter_mut() {
            a.push(t.f64(&format!("node {i} attribute"))?);
        }
        if nb > 0 {
            markers.push(t.int(&format!("node {i} boundary marker"))? as f64);
        }
    }
    for (k, a) in attrs.into_iter().enumerate() {
        raw.point_fields
            .push(Field::scalar(format!("tetgen:attr{k}"), a));
    }
    if nb > 0 {
        raw.point_fields
            .push(Field::scalar("tetgen:marker", markers).integer());
    }
    raw.metadata
        .insert("tetgen:first_index".into(), base.to_string());
    Ok((raw, base))
}

fn parse_ele(b: &[u8], base: i64, raw: &mut Raw) -> Result<()> {
    let mut t = Text::new(b, true);
    let n = t.count("the tet count")?;
    let npt = t.count("the nodes per tet")?;
    if npt != 4 && npt != 10 {
        return Err(Error::line(
            t.last_line(),
            ErrorKind::Syntax {
                expected: "4 or 10 nodes per tetrahedron".into(),
                found: npt.to_string(),
            },
        ));
    }
    let na = t.count("the attribute count")?;
    check_attrs(&t, na)?;
    t.check_count(n, 1 + npt + na, "tetrahedra")?;
    let nv = raw.vertices.len();
    let mut attrs = vec![Vec::with_capacity(n); na];
    for e in 0..n {
        t.int(&format!("tet {e} index"))?;
        let mut idx = [0u32; 4];
        #[allow(clippy::needless_range_loop)] // corners past the 4th are read and dropped
        for c in 0..npt {
            let i = t.int(&format!("tet {e} corner {c}"))?;
            let z = to_index(
                i.saturating_sub(base),
                nv,
                || format!("tet {e} corner {c} (file index {i})"),
                t.loc(),
            )?;
            if c < 4 {
                idx[c] = z;
            }
        }
        raw.tets.push(idx);
        for a in attrs.iter_mut() {
            a.push(t.f64(&format!("tet {e} attribute"))?);
        }
    }
    if npt == 10 {
        raw.notes
            .push("quadratic (10-node) tets were read as linear tets on their corners".into());
    }
    for (k, a) in attrs.into_iter().enumerate() {
        raw.tet_fields
            .push(Field::scalar(format!("tetgen:attr{k}"), a));
    }
    Ok(())
}

fn parse_face(b: &[u8], base: i64, raw: &mut Raw) -> Result<()> {
    let mut t = Text::new(b, true);
    let n = t.count("the face count")?;
    let nb = t.count("the boundary-marker flag")?;
    t.check_count(n, 4 + nb.min(1), "faces")?;
    let nv = raw.vertices.len();
    let mut markers = Vec::new();
    for f in 0..n {
        t.int(&format!("face {f} index"))?;
        let mut idx = [0u32; 3];
        for (c, slot) in idx.iter_mut().enumerate() {
            let i = t.int(&format!("face {f} corner {c}"))?;
            *slot = to_index(
                i.saturating_sub(base),
                nv,
                || format!("face {f} corner {c} (file index {i})"),
                t.loc(),
            )?;
        }
        raw.tris.push(idx);
        if nb > 0 {
            markers.push(t.int(&format!("face {f} marker"))? as f64);
        }
    }
    if nb > 0 {
        raw.tri_fields
            .push(Field::scalar("tetgen:marker", markers).integer());
    }
    Ok(())
}

pub(crate) fn write(path: &Path, data: &Data) -> Result<Vec<(PathBuf, Vec<u8>)>> {
    need_vertices(data, "TetGen")?;
    let (v, f, t) = parts(data);
    let pf = data.point_fields();
    let attrs: Vec<&Field> = pf
        .iter()
        .filter(|x| x.name.starts_with("tetgen:attr") && x.values.dim() == 1)
        .collect();
    let marker = pf.get("tetgen:marker").filter(|x| x.values.dim() == 1);
    let mut s = format!(
        "# written by spdeshape\n{} 3 {} {}\n",
        v.len(),
        attrs.len(),
        marker.is_some() as u8
    );
    for (i, p) in v.iter().enumerate() {
        s.push_str(&i.to_string());
        for x in p {
            s.push(' ');
            fmt_f64(*x, &mut s);
        }
        for a in &attrs {
            s.push(' ');
            fmt_f64(a.values.as_slice()[i], &mut s);
        }
        if let Some(m) = marker {
            s.push_str(&format!(" {}", m.values.as_slice()[i] as i64));
        }
        s.push('\n');
    }
    let mut out = vec![(path.with_extension("node"), s.into_bytes())];
    let ef = element_fields(data);
    if !t.is_empty() {
        let ta: Vec<&Field> = ef
            .map(|e| {
                e.iter()
                    .filter(|x| x.name.starts_with("tetgen:attr") && x.values.dim() == 1)
                    .collect()
            })
            .unwrap_or_default();
        let mut s = format!("# written by spdeshape\n{} 4 {}\n", t.len(), ta.len());
        for (i, e) in t.iter().enumerate() {
            s.push_str(&format!("{i} {} {} {} {}", e[0], e[1], e[2], e[3]));
            for a in &ta {
                s.push(' ');
                fmt_f64(a.values.as_slice()[i], &mut s);
            }
            s.push('\n');
        }
        out.push((path.with_extension("ele"), s.into_bytes()));
    } else if !f.is_empty() {
        let m = ef.and_then(|e| e.get("tetgen:marker"));
        let mut s = format!(
            "# written by spdeshape\n{} {}\n",
            f.len(),
            m.is_some() as u8
        );
        for (i, e) in f.iter().enumerate() {
            s.push_str(&format!("{i} {} {} {}", e[0], e[1], e[2]));
            if let Some(m) = m {
                s.push_str(&format!(" {}", m.values.as_slice()[i] as i64));
            }
            s.push('\n');
        }
        out.push((path.with_extension("face"), s.into_bytes()));
    }
    Ok(out)
}
