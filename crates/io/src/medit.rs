//! MEDIT / INRIA ASCII `.mesh` (`MeshVersionFormatted`, `Dimension 3`, `Vertices`,
//! `Triangles`, `Tetrahedra`, ... `End`). Indices are 1-based; the reference number of each
//! vertex, triangle and tet is kept as the integer field `medit:ref`. Sections spdeshape
//! does not use (edges, corners, quadrilaterals, normals, ...) are skipped with a note.
use crate::cursor::{quote, to_index, Text};
use crate::error::{Error, Result};
use crate::{element_fields, fmt_f64, need_vertices, parts, Data, Raw};
use spdeshape_mesh::Field;

/// Sections that are skipped: keyword and numbers per record.
const SKIP: &[(&str, usize)] = &[
    ("Edges", 3),
    ("Corners", 1),
    ("RequiredVertices", 1),
    ("Ridges", 1),
    ("RequiredEdges", 1),
    ("RequiredTriangles", 1),
    ("Quadrilaterals", 5),
    ("Hexahedra", 9),
    ("Prisms", 7),
    ("Normals", 3),
    ("NormalAtVertices", 2),
    ("Tangents", 3),
    ("TangentAtVertices", 2),
    ("Identifier", 0),
    ("Geometry", 0),
];

pub(crate) fn parse(bytes: &[u8]) -> Result<Raw> {
    let mut t = Text::new(bytes, true);
    let mut raw = Raw::default();
    let (mut vref, mut tref, mut eref) = (Vec::new(), Vec::new(), Vec::new());
    let mut seen_version = false;
    while let Some(kw) = t.next_bytes() {
        let kw = String::from_utf8_lossy(kw).to_string();
        match kw.as_str() {
            "MeshVersionFormatted" => {
                t.int("the mesh version")?;
                seen_version = true;
            }
            "Dimension" => {
                let d = t.int("the dimension")?;
                if d != 3 {
                    return Err(Error::unsupported(format!(
                        "MEDIT dimension {d} at line {}; only 3-D meshes are read",
                        t.last_line()
                    )));
                }
            }
            "Vertices" => {
                let n = t.count("the vertex count")?;
                t.check_count(n, 4, "vertices")?;
                raw.vertices.reserve(n);
                for i in 0..n {
                    raw.vertices
                        .push(t.point(&format!("vertex {i} coordinate"))?);
                    vref.push(t.int(&format!("vertex {i} reference"))? as f64);
                }
            }
            "Triangles" | "Tetrahedra" => {
                let k = if kw == "Triangles" { 3 } else { 4 };
                let n = t.count("the element count")?;
                t.check_count(n, k + 1, &kw)?;
                let nv = raw.vertices.len();
                for e in 0..n {
                    let mut idx = [0u32; 4];
                    for (c, slot) in idx.iter_mut().take(k).enumerate() {
                        let i = t.int(&format!("{kw} {e} corner {c}"))?;
                        *slot = to_index(
                            i.saturating_sub(1),
                            nv,
                            || format!("{kw} {e} corner {c} (1-based {i})"),
                            t.loc(),
                        )?;
                    }
                    let r = t.int(&format!("{kw} {e} reference"))? as f64;
                    if k == 3 {
                        raw.tris.push([idx[0], idx[1], idx[2]]);
                        tref.push(r);
                    } else {
                        raw.tets.push(idx);
                        eref.push(r);
                    }
                }
            }
            "End" => break,
            other => {
                let Some((_, per)) = SKIP.iter().find(|(k, _)| *k == other) else {
                    return Err(Error::syntax(
                        t.loc(),
                        "a MEDIT keyword (Vertices, Triangles, Tetrahedra, End, ...)",
                        quote(other),
                    ));
                };
                if *per == 0 {
                    t.rest_of_line();
                    continue;
                }
                let n = t.count(&format!("the {other} count"))?;
                t.check_count(n, *per, other)?;
                for _ in 0..n * per {
                    t.f64(other)?;
                }
                raw.notes
                    .push(format!("MEDIT section {other} ({n} records) was not kept"));
            }
        }
    }
    if !seen_version {
        return Err(Error::syntax(
            crate::error::Location::Line(1),
            "MeshVersionFormatted",
            "none",
        ));
    }
    raw.point_fields
        .push(Field::scalar("medit:ref", vref).integer());
    raw.tri_fields
        .push(Field::scalar("medit:ref", tref).integer());
    raw.tet_fields
        .push(Field::scalar("medit:ref", eref).integer());
    Ok(raw)
}

pub(crate) fn write(data: &Data) -> Result<Vec<u8>> {
    need_vertices(data, "MEDIT")?;
    let (v, f, t) = parts(data);
    let refs = |fs: Option<&spdeshape_mesh::Fields>, i: usize| -> i64 {
        fs.and_then(|x| x.get("medit:ref"))
            .map(|x| x.values.as_slice()[i] as i64)
            .unwrap_or(0)
    };
    let pf = Some(data.point_fields());
    let ef = element_fields(data);
    let mut s = String::from("MeshVersionFormatted 2\nDimension 3\n");
    s.push_str(&format!("Vertices\n{}\n", v.len()));
    for (i, p) in v.iter().enumerate() {
        for x in p {
            fmt_f64(*x, &mut s);
            s.push(' ');
        }
        s.push_str(&format!("{}\n", refs(pf, i)));
    }
    if !f.is_empty() {
        s.push_str(&format!("Triangles\n{}\n", f.len()));
        for (i, e) in f.iter().enumerate() {
            s.push_str(&format!(
                "{} {} {} {}\n",
                e[0] + 1,
                e[1] + 1,
                e[2] + 1,
                refs(ef, i)
            ));
        }
    }
    if !t.is_empty() {
        s.push_str(&format!("Tetrahedra\n{}\n", t.len()));
        for (i, e) in t.iter().enumerate() {
            s.push_str(&format!(
                "{} {} {} {} {}\n",
                e[0] + 1,
                e[1] + 1,
                e[2] + 1,
                e[3] + 1,
                refs(ef, i)
            ));
        }
    }
    s.push_str("End\n");
    Ok(s.into_bytes())
}
