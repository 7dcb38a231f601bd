//! The interface to a constrained tetrahedralizer (TetGen lives in its own crate, behind a
//! feature, because it is AGPL) and the checks every result must pass.

use crate::predicates::orient;
use crate::MeshgenError;
use rayon::slice::ParallelSliceMut;
use spdeshape_mesh::{vec3, Point, TET_FACES};
use std::collections::HashMap;

/// A piecewise linear complex: a closed triangle surface to fill with tetrahedra.
#[derive(Clone, Debug)]
pub struct Plc {
    /// Surface points (`#P by 3`); every one must come back as an output vertex.
    pub points: Vec<Point>,
    /// Boundary triangles on `points`, outward oriented.
    pub faces: Vec<[u32; 3]>,
    /// A marker per triangle (1 pial, 2 white, 3 medial band).
    pub markers: Vec<u8>,
    /// One point inside each cavity (a region bounded by an inward-facing component).
    pub holes: Vec<Point>,
}

/// Meshing switches, in the surfaces' units.
#[derive(Clone, Debug, serde::Serialize)]
pub struct TetParams {
    /// Radius-edge ratio bound of the quality refinement (TetGen `-q`; the authors: 1.2).
    pub radius_edge: f64,
    /// Maximum tetrahedron volume (TetGen `-a`; the authors: 0.8 mm³). `None`: no bound.
    pub max_volume: Option<f64>,
    /// Keep every boundary triangle as it is: no points added on the surface (TetGen `-Y`).
    pub preserve_boundary: bool,
    /// With `preserve_boundary`, TetGen's Steiner-point suppression level (the `n` of
    /// `-Y/n`; TetGen's default 2). Its boundary recovery takes another path at another
    /// level: on a pycortex S1 surface where `-pYzQ` aborts in `recoverfacebyflips`, `-pY/4zQ`
    /// and `-pY/0zQ` succeed (docs/math.md §12).
    pub suppress_level: u8,
    /// Seconds the tetrahedralizer may run before it is stopped ([`crate::generate`]: all
    /// its runs together, retries included).
    pub time_limit: f64,
}

impl Default for TetParams {
    fn default() -> Self {
        TetParams {
            radius_edge: 1.2,
            max_volume: Some(0.8),
            preserve_boundary: true,
            suppress_level: 2,
            time_limit: 1800.0,
        }
    }
}

/// A tetrahedralizer's raw result: points (the PLC's points first, in order, then any it
/// added) and tetrahedra.
#[derive(Clone, Debug)]
pub struct Tetrahedralization {
    /// Output points.
    pub points: Vec<Point>,
    /// Tetrahedra on `points`.
    pub tets: Vec<[u32; 4]>,
    /// The boundary triangles on `points` with the marker of the PLC triangle each lies in,
    /// when the boundary was not preserved (the tool split PLC triangles); empty otherwise.
    pub boundary: Vec<([u32; 3], u8)>,
}

/// Something that fills a [`Plc`] with tetrahedra.
pub trait Tetrahedralizer {
    /// A short description for reports ("TetGen 1.5.0 executable /usr/bin/tetgen").
    fn name(&self) -> String;
    /// Tetrahedralizes `plc` under `params`.
    ///
    /// # Errors
    /// [`MeshgenError::Tetrahedralize`] with the tool's own message.
    fn tetrahedralize(
        &self,
        plc: &Plc,
        params: &TetParams,
    ) -> Result<Tetrahedralization, MeshgenError>;
}

/// The checked result: tets positively oriented, input points exact, boundary labelled.
#[derive(Clone, Debug)]
pub struct CheckedTets {
    /// Points: the PLC's (bitwise the input), then added interior points.
    pub points: Vec<Point>,
    /// Positively oriented tets.
    pub tets: Vec<[u32; 4]>,
    /// Per tet, the label of each face (face `i` opposite corner `i`, corners as in
    /// [`TET_FACES`]): 0 interior, else the PLC marker of the boundary triangle.
    pub face_labels: Vec<[u8; 4]>,
    /// Sum of the tet volumes.
    pub volume: f64,
    /// Volume enclosed by the PLC surface.
    pub enclosed_volume: f64,
}

/// Checks a tetrahedralization against its PLC: the PLC points come back first and
/// unchanged (to 1e-12 of the bounding box; they are then set bitwise to the input), no tet
/// is inverted or flat (exact orientation), the boundary faces of the tets are exactly the
/// PLC triangles (when `preserve_boundary`; otherwise exactly the tool's
/// [`Tetrahedralization::boundary`], whose area per marker must equal the PLC's, relative
/// 1e-9), and the tet volume equals the enclosed volume (relative 1e-9).
///
/// # Errors
/// [`MeshgenError::Tetrahedralize`] naming the first point, tet or face at fault.
pub fn check(
    plc: &Plc,
    out: Tetrahedralization,
    preserve_boundary: bool,
) -> Result<CheckedTets, MeshgenError> {
    let bad = |s: String| MeshgenError::Tetrahedralize(s);
    let np = plc.points.len();
    let Tetrahedralization {
        mut points,
        tets,
        boundary: tool_boundary,
    } = out;
    if !preserve_boundary && tool_boundary.is_empty() {
        return Err(bad(
            "the tetrahedralizer added points on the surface but did not say which boundary triangle each piece lies in"
                .into(),
        ));
    }
    if tets.is_empty() {
        return Err(bad(
            "no tetrahedra came back (TetGen returns none for a self-intersecting or open surface)"
                .into(),
        ));
    }
    if points.len() < np {
        return Err(bad(format!(
            "{} points came back for {np} surface points: surface points were lost",
            points.len()
        )));
    }
    let scale = spdeshape_mesh::bounding_box(&plc.points)
        .map(|b| b.diagonal())
        .unwrap_or(1.0);
    for i in 0..np {
        if vec3::dist(&points[i], &plc.points[i]) > 1e-12 * scale {
            return Err(bad(format!(
                "surface point {i} at {:?} is not output point {i} (at {:?}): the tetrahedralizer dropped or moved surface points; TetGen drops the points of a surface piece outside the meshed region, so check that the white surface lies inside the pial one",
                plc.points[i], points[i]
            )));
        }
        points[i] = plc.points[i];
    }
    let n = points.len() as u32;
    let mut tets = tets;
    for (t, tet) in tets.iter_mut().enumerate() {
        if let Some(&v) = tet.iter().find(|&&v| v >= n) {
            return Err(bad(format!("tet {t} refers to point {v} of {n}")));
        }
        let p = |k: usize| &points[tet[k] as usize];
        match orient(p(0), p(1), p(2), p(3)) {
            0 => return Err(bad(format!("tet {t} ({:?}) has zero volume", tet))),
            // robust's orient3d is positive when d is below the plane a b c, i.e. when
            // det[b-a, c-a, d-a] < 0.
            1 => tet.swap(2, 3),
            _ => {}
        }
    }
    // Boundary faces of the tets: faces seen once (sorted, so the scan is linear).
    let key = |a: u32, b: u32, c: u32| {
        let mut k = [a, b, c];
        k.sort_unstable();
        k
    };
    let mut all: Vec<([u32; 3], u32, u8)> = Vec::with_capacity(4 * tets.len());
    for (t, tet) in tets.iter().enumerate() {
        for (i, fc) in TET_FACES.iter().enumerate() {
            all.push((key(tet[fc[0]], tet[fc[1]], tet[fc[2]]), t as u32, i as u8));
        }
    }
    all.par_sort_unstable();
    let mut want: Vec<([u32; 3], u8)> = if preserve_boundary {
        plc.faces
            .iter()
            .zip(&plc.markers)
            .map(|(f, &m)| (key(f[0], f[1], f[2]), m))
            .collect()
    } else {
        if let Some((f, _)) = tool_boundary
            .iter()
            .find(|(f, _)| f.iter().any(|&v| v >= n))
        {
            return Err(bad(format!(
                "the tetrahedralizer's boundary triangle {f:?} refers to a point beyond its {n}"
            )));
        }
        tool_boundary
            .iter()
            .map(|&(f, m)| (key(f[0], f[1], f[2]), m))
            .collect()
    };
    want.par_sort_unstable();
    let mut face_labels = vec![[0u8; 4]; tets.len()];
    let mut boundary = 0usize;
    let mut i = 0;
    while i < all.len() {
        let mut j = i + 1;
        while j < all.len() && all[j].0 == all[i].0 {
            j += 1;
        }
        if j - i > 2 {
            return Err(bad(format!(
                "face {:?} belongs to {} tets",
                all[i].0,
                j - i
            )));
        }
        if j - i == 1 {
            let (k, t, f) = all[i];
            boundary += 1;
            match want.binary_search_by(|w| w.0.cmp(&k)) {
                Ok(p) => face_labels[t as usize][f as usize] = want[p].1,
                Err(_) if preserve_boundary => {
                    return Err(bad(format!(
                        "boundary face {k:?} of tet {t} is not a surface triangle: the boundary was not preserved"
                    )))
                }
                Err(_) => {
                    return Err(bad(format!(
                        "boundary face {k:?} of tet {t} is not among the tetrahedralizer's boundary triangles"
                    )))
                }
            }
        }
        i = j;
    }
    if preserve_boundary && boundary != plc.faces.len() {
        return Err(bad(format!(
            "the tets have {boundary} boundary faces for {} surface triangles",
            plc.faces.len()
        )));
    }
    if !preserve_boundary {
        // Split triangles cover their PLC triangle: the area per marker is unchanged.
        let area = |p: &[Point], f: &[u32; 3]| {
            let c = f.map(|v| &p[v as usize]);
            vec3::triangle_area(c[0], c[1], c[2])
        };
        let mut per = [[0.0f64; 2]; 256];
        for (f, &m) in plc.faces.iter().zip(&plc.markers) {
            per[m as usize][0] += area(&plc.points, f);
        }
        for fl in face_labels.iter().zip(&tets) {
            for (i, &l) in fl.0.iter().enumerate() {
                if l > 0 {
                    let c = TET_FACES[i].map(|k| fl.1[k]);
                    per[l as usize][1] += area(&points, &c);
                }
            }
        }
        for (m, [want, got]) in per.iter().enumerate() {
            if (want - got).abs() > 1e-9 * want.max(*got) {
                return Err(bad(format!(
                    "the boundary triangles with marker {m} cover {got} but the surface's cover {want}: the tetrahedralizer moved the boundary"
                )));
            }
        }
    }
    let volume: f64 = tets
        .iter()
        .map(|t| {
            let p = |k: usize| &points[t[k] as usize];
            vec3::dot(
                &vec3::sub(p(1), p(0)),
                &vec3::cross(&vec3::sub(p(2), p(0)), &vec3::sub(p(3), p(0))),
            ) / 6.0
        })
        .sum();
    let enclosed_volume = crate::pair::signed_volume(&plc.points, &plc.faces);
    if (volume - enclosed_volume).abs() > 1e-9 * enclosed_volume.abs() {
        return Err(bad(format!(
            "the tets fill {volume} but the surface encloses {enclosed_volume}: a cavity was filled or part of the region is missing"
        )));
    }
    Ok(CheckedTets {
        points,
        tets,
        face_labels,
        volume,
        enclosed_volume,
    })
}

/// One point inside each cavity of a closed, outward-oriented surface: for every connected
/// component enclosing a negative volume (it faces inwards, like the white surface of a
/// shell without a medial cut), a point half-way along the ray from its largest face's
/// centroid, into the cavity, to the next surface hit.
pub fn hole_points(points: &[Point], faces: &[[u32; 3]]) -> Vec<Point> {
    let comps = face_components(points.len(), faces);
    let mut holes = Vec::new();
    for comp in comps {
        let sub: Vec<[u32; 3]> = comp.iter().map(|&f| faces[f]).collect();
        if crate::pair::signed_volume(points, &sub) >= 0.0 {
            continue;
        }
        let area = |f: &[u32; 3]| {
            let (a, b, c) = (
                &points[f[0] as usize],
                &points[f[1] as usize],
                &points[f[2] as usize],
            );
            vec3::cross(&vec3::sub(b, a), &vec3::sub(c, a))
        };
        let &best = comp
            .iter()
            .max_by(|&&a, &&b| {
                vec3::norm(&area(&faces[a])).total_cmp(&vec3::norm(&area(&faces[b])))
            })
            .expect("a component has faces");
        let f = faces[best];
        let nrm = area(&f);
        let l = vec3::norm(&nrm);
        if l == 0.0 {
            continue;
        }
        // The outward normal of the shell points into the cavity for an inward component.
        let d = [nrm[0] / l, nrm[1] / l, nrm[2] / l];
        let c = {
            let (a, b, e) = (
                &points[f[0] as usize],
                &points[f[1] as usize],
                &points[f[2] as usize],
            );
            [
                (a[0] + b[0] + e[0]) / 3.0,
                (a[1] + b[1] + e[1]) / 3.0,
                (a[2] + b[2] + e[2]) / 3.0,
            ]
        };
        let mut tmin = f64::INFINITY;
        for (g, tri) in faces.iter().enumerate() {
            if g == best {
                continue;
            }
            if let Some(t) = ray_triangle(&c, &d, tri.map(|v| points[v as usize])) {
                if t > 0.0 && t < tmin {
                    tmin = t;
                }
            }
        }
        if tmin.is_finite() {
            holes.push([
                c[0] + 0.5 * tmin * d[0],
                c[1] + 0.5 * tmin * d[1],
                c[2] + 0.5 * tmin * d[2],
            ]);
        }
    }
    holes
}

/// Möller-Trumbore ray-triangle intersection: the ray parameter of the hit, if any.
fn ray_triangle(o: &Point, d: &Point, t: [Point; 3]) -> Option<f64> {
    let e1 = vec3::sub(&t[1], &t[0]);
    let e2 = vec3::sub(&t[2], &t[0]);
    let p = vec3::cross(d, &e2);
    let det = vec3::dot(&e1, &p);
    if det.abs() < 1e-300 {
        return None;
    }
    let s = vec3::sub(o, &t[0]);
    let u = vec3::dot(&s, &p) / det;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = vec3::cross(&s, &e1);
    let v = vec3::dot(d, &q) / det;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    Some(vec3::dot(&e2, &q) / det)
}

/// Edge-connected components of a triangle set, as lists of face indices.
fn face_components(n: usize, faces: &[[u32; 3]]) -> Vec<Vec<usize>> {
    // Union-find on vertices; faces follow their first vertex.
    let mut parent: Vec<u32> = (0..n as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    for f in faces {
        for k in 1..3 {
            let (a, b) = (find(&mut parent, f[0]), find(&mut parent, f[k]));
            if a != b {
                parent[a as usize] = b;
            }
        }
    }
    let mut by_root: HashMap<u32, Vec<usize>> = HashMap::new();
    for (i, f) in faces.iter().enumerate() {
        let r = find(&mut parent, f[0]);
        by_root.entry(r).or_default().push(i);
    }
    let mut comps: Vec<Vec<usize>> = by_root.into_values().collect();
    comps.sort_by_key(|c| c[0]);
    comps
}
