//! VTK cell types to triangles and tets, shared by the legacy and XML VTK readers.
//!
//! Triangles and tets are kept as they are. Quads, pixels, polygons and triangle strips are
//! split into triangles without new vertices. Hexahedra, voxels, wedges and pyramids are
//! split conformingly: each quadrilateral face gets a vertex at its centroid (shared by the
//! two cells on that face) and each cell one at its centroid; every boundary triangle of
//! the cell then forms a tet with the cell centroid. The added vertices are appended after
//! the file's vertices (whose numbering is untouched), their point-field values are the
//! means of the corners they come from, and a note says how many were added.
use std::collections::HashMap;

use crate::error::{Error, Result};
use crate::Raw;
use spdeshape_mesh::{Field, FieldValues, Point};

/// Cells as read: VTK type per cell and its connectivity.
pub(crate) struct Cells {
    pub types: Vec<u8>,
    /// `#cells + 1` offsets into `conn`.
    pub offsets: Vec<usize>,
    pub conn: Vec<u32>,
}

const HEX_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [1, 2, 6, 5],
    [2, 3, 7, 6],
    [3, 0, 4, 7],
];

fn type_name(t: u8) -> &'static str {
    match t {
        1 => "vertex",
        2 => "poly-vertex",
        3 => "line",
        4 => "poly-line",
        15 => "pentagonal prism",
        16 => "hexagonal prism",
        21..=29 => "quadratic cell",
        _ => "unknown",
    }
}

/// Converts `cells` into `raw.tris` / `raw.tets`; `cell_fields` (one row per cell) are
/// carried to the elements made from each cell.
pub(crate) fn convert(raw: &mut Raw, cells: &Cells, cell_fields: Vec<Field>) -> Result<()> {
    let n_in = raw.vertices.len();
    let mut tri_src: Vec<u32> = Vec::new();
    let mut tet_src: Vec<u32> = Vec::new();
    // Added vertices: each is the mean of a corner list.
    let mut added: Vec<Vec<u32>> = Vec::new();
    let mut face_centre: HashMap<[u32; 4], u32> = HashMap::new();
    let (mut split_polys, mut split_volumes, mut ignored) = (0usize, 0usize, 0usize);
    let n_cells = cells.types.len();
    for c in 0..n_cells {
        let v = &cells.conn[cells.offsets[c]..cells.offsets[c + 1]];
        let t = cells.types[c];
        let need = |k: usize| -> Result<()> {
            if v.len() != k {
                return Err(Error::unsupported(format!(
                    "cell {c} (VTK type {t}) has {} points, but this type needs {k}; fix the cell",
                    v.len()
                )));
            }
            Ok(())
        };
        match t {
            5 => {
                need(3)?;
                raw.tris.push([v[0], v[1], v[2]]);
                tri_src.push(c as u32);
            }
            6 => {
                if v.len() < 3 {
                    return Err(Error::unsupported(format!(
                        "cell {c} is a triangle strip with fewer than 3 points"
                    )));
                }
                for i in 0..v.len() - 2 {
                    raw.tris.push(if i % 2 == 0 {
                        [v[i], v[i + 1], v[i + 2]]
                    } else {
                        [v[i + 1], v[i], v[i + 2]]
                    });
                    tri_src.push(c as u32);
                }
                split_polys += 1;
            }
            7..=9 => {
                let poly: Vec<u32> = match t {
                    8 => {
                        need(4)?;
                        vec![v[0], v[1], v[3], v[2]]
                    }
                    9 => {
                        need(4)?;
                        v.to_vec()
                    }
                    _ => v.to_vec(),
                };
                if poly.len() < 3 {
                    return Err(Error::unsupported(format!(
                        "cell {c} is a polygon with fewer than 3 points"
                    )));
                }
                for i in 1..poly.len() - 1 {
                    raw.tris.push([poly[0], poly[i], poly[i + 1]]);
                    tri_src.push(c as u32);
                }
                if poly.len() > 3 {
                    split_polys += 1;
                }
            }
            10 => {
                need(4)?;
                raw.tets.push([v[0], v[1], v[2], v[3]]);
                tet_src.push(c as u32);
            }
            11..=14 => {
                let (corners, faces): (Vec<u32>, Vec<Vec<usize>>) = match t {
                    11 => {
                        need(8)?;
                        (
                            vec![v[0], v[1], v[3], v[2], v[4], v[5], v[7], v[6]],
                            HEX_FACES.iter().map(|f| f.to_vec()).collect(),
                        )
                    }
                    12 => {
                        need(8)?;
                        (v.to_vec(), HEX_FACES.iter().map(|f| f.to_vec()).collect())
                    }
                    13 => {
                        need(6)?;
                        (
                            v.to_vec(),
                            vec![
                                vec![0, 1, 2],
                                vec![3, 5, 4],
                                vec![0, 3, 4, 1],
                                vec![1, 4, 5, 2],
                                vec![2, 5, 3, 0],
                            ],
                        )
                    }
                    _ => {
                        need(5)?;
                        (
                            v.to_vec(),
                            vec![
                                vec![0, 3, 2, 1],
                                vec![0, 1, 4],
                                vec![1, 2, 4],
                                vec![2, 3, 4],
                                vec![3, 0, 4],
                            ],
                        )
                    }
                };
                if corners.iter().any(|&i| i as usize >= n_in) {
                    return Err(Error::unsupported(format!(
                        "cell {c} refers to a vertex beyond the {n_in} points"
                    )));
                }
                let centre = (n_in + added.len()) as u32;
                added.push(corners.clone());
                for f in faces {
                    let g: Vec<u32> = f.iter().map(|&k| corners[k]).collect();
                    if g.len() == 3 {
                        raw.tets.push([g[0], g[1], g[2], centre]);
                        tet_src.push(c as u32);
                    } else {
                        let mut key = [g[0], g[1], g[2], g[3]];
                        key.sort_unstable();
                        let next = (n_in + added.len()) as u32;
                        let fc = *face_centre.entry(key).or_insert(next);
                        if fc == next {
                            added.push(g.clone());
                        }
                        for k in 0..4 {
                            raw.tets.push([g[k], g[(k + 1) % 4], fc, centre]);
                            tet_src.push(c as u32);
                        }
                    }
                }
                split_volumes += 1;
            }
            1..=4 => ignored += 1,
            other => {
                return Err(Error::unsupported(format!(
                "cell {c} has VTK type {other} ({}), which spdeshape does not read; convert it to \
                     triangles or tetrahedra first",
                type_name(other)
            )))
            }
        }
    }
    // Append the added vertices and extend the point fields.
    if !added.is_empty() {
        let mean = |ids: &[u32], x: &dyn Fn(usize) -> f64| {
            ids.iter().map(|&i| x(i as usize)).sum::<f64>() / ids.len() as f64
        };
        let verts = raw.vertices.clone();
        for ids in &added {
            let p: Point = [0, 1, 2].map(|k| mean(ids, &|i| verts[i][k]));
            raw.vertices.push(p);
        }
        for f in raw.point_fields.iter_mut() {
            let d = f.values.dim();
            let data: &mut Vec<f64> = match &mut f.values {
                FieldValues::Scalar(v) => v,
                FieldValues::Vector { data, .. } => data,
            };
            let old = data.clone();
            for ids in &added {
                for k in 0..d {
                    data.push(mean(ids, &|i| old[i * d + k]));
                }
            }
            f.integer = false;
        }
        // Orient the tets made here positively.
        for t in raw.tets.iter_mut() {
            let x = |i: u32| raw.vertices[i as usize];
            let (a, b, cc, d) = (x(t[0]), x(t[1]), x(t[2]), x(t[3]));
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let w = [cc[0] - a[0], cc[1] - a[1], cc[2] - a[2]];
            let z = [d[0] - a[0], d[1] - a[1], d[2] - a[2]];
            let det = u[0] * (w[1] * z[2] - w[2] * z[1]) - u[1] * (w[0] * z[2] - w[2] * z[0])
                + u[2] * (w[0] * z[1] - w[1] * z[0]);
            if det < 0.0 && (t[3] as usize) >= n_in {
                t.swap(0, 1);
            }
        }
        raw.notes.push(format!(
            "{split_volumes} hexahedra/wedges/pyramids were split into tetrahedra; {} vertices (face \
             and cell centroids) were appended after the file's {n_in} vertices",
            added.len()
        ));
    }
    if split_polys > 0 {
        raw.notes.push(format!(
            "{split_polys} quads/polygons/strips were split into triangles"
        ));
    }
    if ignored > 0 {
        raw.notes
            .push(format!("{ignored} vertex or line cells were not kept"));
    }
    for f in cell_fields {
        if f.values.rows() != n_cells {
            return Err(Error::unsupported(format!(
                "cell field \"{}\" has {} rows but there are {n_cells} cells",
                f.name,
                f.values.rows()
            )));
        }
        let gather = |src: &[u32]| {
            let d = f.values.dim();
            let s = f.values.as_slice();
            let data: Vec<f64> = src
                .iter()
                .flat_map(|&c| s[c as usize * d..(c as usize + 1) * d].iter().copied())
                .collect();
            Field {
                name: f.name.clone(),
                values: if d == 1 {
                    FieldValues::Scalar(data)
                } else {
                    FieldValues::Vector { dim: d, data }
                },
                integer: f.integer,
            }
        };
        if !tri_src.is_empty() {
            raw.tri_fields.push(gather(&tri_src));
        }
        if !tet_src.is_empty() {
            raw.tet_fields.push(gather(&tet_src));
        }
    }
    Ok(())
}
