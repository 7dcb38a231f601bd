//! The pial/white pair: two closed surfaces with one triangulation, vertex `i` of one
//! matching vertex `i` of the other; and the cortex mask.

use crate::MeshgenError;
use spdeshape_mesh::{vec3, Point, TriMesh};

/// Which surface a vertex or face comes from. Numbered as in the output fields.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The outer (pial) surface: label 1.
    Pial = 1,
    /// The inner (white) surface: label 2.
    White = 2,
}

/// Vertex-corresponding pial and white surfaces (`#V by 3` each) on one triangulation
/// (`#F by 3`, counter-clockwise seen from outside, so both enclose a positive volume).
#[derive(Clone, Debug)]
pub struct SurfacePair {
    /// Pial coordinates.
    pub pial: Vec<Point>,
    /// White coordinates.
    pub white: Vec<Point>,
    /// The shared triangles.
    pub faces: Vec<[u32; 3]>,
}

impl SurfacePair {
    /// Checks the pair: the same vertex count and the very same triangles; each surface
    /// closed, manifold, consistently oriented and enclosing a positive volume (outward
    /// normals, as FreeSurfer writes them).
    ///
    /// # Errors
    /// [`MeshgenError::Mismatch`] or [`MeshgenError::NotClosed`], naming the first face or
    /// edge at fault.
    pub fn new(pial: &TriMesh, white: &TriMesh) -> Result<Self, MeshgenError> {
        if pial.n_vertices() != white.n_vertices() {
            return Err(MeshgenError::Mismatch(format!(
                "pial has {} vertices, white {}",
                pial.n_vertices(),
                white.n_vertices()
            )));
        }
        if pial.n_faces() != white.n_faces() {
            return Err(MeshgenError::Mismatch(format!(
                "pial has {} triangles, white {}",
                pial.n_faces(),
                white.n_faces()
            )));
        }
        if let Some(i) = (0..pial.n_faces()).find(|&i| pial.faces()[i] != white.faces()[i]) {
            return Err(MeshgenError::Mismatch(format!(
                "triangle {i} is {:?} on the pial and {:?} on the white surface",
                pial.faces()[i],
                white.faces()[i]
            )));
        }
        for (name, m) in [("pial", pial), ("white", white)] {
            check_closed(name, m)?;
        }
        // Corresponding vertices lie a cortical thickness apart; surfaces of different
        // hemispheres or subjects put them far apart.
        let mut d: Vec<f64> = pial
            .vertices()
            .iter()
            .zip(white.vertices())
            .map(|(p, w)| vec3::dist(p, w))
            .collect();
        let mid = d.len() / 2;
        d.select_nth_unstable_by(mid, f64::total_cmp);
        let size = pial.bounding_box().map(|b| b.diagonal()).unwrap_or(0.0);
        if d[mid] > 0.25 * size {
            return Err(MeshgenError::Mismatch(format!(
                "corresponding vertices are {:.4} apart (median), more than a quarter of the surface's size {size:.4}",
                d[mid]
            )));
        }
        Ok(SurfacePair {
            pial: pial.vertices().to_vec(),
            white: white.vertices().to_vec(),
            faces: pial.faces().to_vec(),
        })
    }

    /// Number of vertices of each surface.
    pub fn n_vertices(&self) -> usize {
        self.pial.len()
    }

    /// The coordinates of one side.
    pub fn side(&self, s: Side) -> &[Point] {
        match s {
            Side::Pial => &self.pial,
            Side::White => &self.white,
        }
    }

    /// Mean edge length of the pial surface (the length scale of the defaults).
    pub fn mean_edge(&self) -> f64 {
        let mut s = 0.0;
        for f in &self.faces {
            for k in 0..3 {
                s += vec3::dist(
                    &self.pial[f[k] as usize],
                    &self.pial[f[(k + 1) % 3] as usize],
                );
            }
        }
        s / (3 * self.faces.len()).max(1) as f64
    }

    /// The default cortex mask (`true` = cortex). The medial wall is where pial and white
    /// coincide or nearly so: the edge-connected groups of vertices at most `tol` apart,
    /// keeping only groups of at least a tenth of the largest one's size, so that an
    /// isolated spot of thin cortex elsewhere stays cortex.
    pub fn auto_cortex(&self, tol: f64) -> Vec<bool> {
        let n = self.n_vertices();
        let near: Vec<bool> = self
            .pial
            .iter()
            .zip(&self.white)
            .map(|(p, w)| vec3::dist(p, w) <= tol)
            .collect();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(p: &mut [usize], mut x: usize) -> usize {
            while p[x] != x {
                p[x] = p[p[x]];
                x = p[x];
            }
            x
        }
        for f in &self.faces {
            for k in 0..3 {
                let (a, b) = (f[k] as usize, f[(k + 1) % 3] as usize);
                if near[a] && near[b] {
                    let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
                    if ra != rb {
                        parent[ra.max(rb)] = ra.min(rb);
                    }
                }
            }
        }
        let mut size = vec![0usize; n];
        for v in 0..n {
            if near[v] {
                let r = find(&mut parent, v);
                size[r] += 1;
            }
        }
        let largest = size.iter().copied().max().unwrap_or(0);
        (0..n)
            .map(|v| !(near[v] && 10 * size[find(&mut parent, v)] >= largest))
            .collect()
    }

    /// The default medial-wall tolerance: a quarter of the mean pial edge length (on
    /// fsaverage5 and pycortex S1 this finds the medial wall as one group of vertices).
    pub fn default_wall_tol(&self) -> f64 {
        0.25 * self.mean_edge()
    }
}

fn check_closed(name: &'static str, m: &TriMesh) -> Result<(), MeshgenError> {
    let t = m.topology();
    let err = |problem: String| MeshgenError::NotClosed {
        surface: name,
        problem,
    };
    if let Some(h) = t.boundary_halfedges.first() {
        return Err(err(format!(
            "it is open: {} border edges, the first between vertices {} and {}",
            t.boundary_halfedges.len(),
            h[0],
            h[1]
        )));
    }
    if let Some(e) = t.non_manifold_edges.first() {
        return Err(err(format!(
            "edge {}-{} has three or more triangles",
            e[0], e[1]
        )));
    }
    if let Some(v) = t.non_manifold_vertices.first() {
        return Err(err(format!("vertex {v} is non-manifold (a pinch)")));
    }
    if let Some(e) = t.inconsistent_edges.first() {
        return Err(err(format!(
            "triangles are inconsistently oriented at edge {}-{}",
            e[0], e[1]
        )));
    }
    let vol = signed_volume(m.vertices(), m.faces());
    if vol.is_nan() || vol <= 0.0 {
        return Err(err(format!(
            "it encloses a non-positive volume ({vol:e}): its normals point inwards; reverse the triangles"
        )));
    }
    Ok(())
}

/// Signed volume enclosed by a closed triangle surface (divergence theorem; positive for
/// outward normals).
pub fn signed_volume(v: &[Point], faces: &[[u32; 3]]) -> f64 {
    faces
        .iter()
        .map(|f| {
            let (a, b, c) = (&v[f[0] as usize], &v[f[1] as usize], &v[f[2] as usize]);
            vec3::dot(a, &vec3::cross(b, c)) / 6.0
        })
        .sum()
}

/// Area-weighted unit vertex normals (`#V by 3`); a vertex with no area gets zero.
pub fn vertex_normals(v: &[Point], faces: &[[u32; 3]]) -> Vec<Point> {
    let mut n = vec![[0.0; 3]; v.len()];
    for f in faces {
        let (a, b, c) = (&v[f[0] as usize], &v[f[1] as usize], &v[f[2] as usize]);
        let fnrm = vec3::cross(&vec3::sub(b, a), &vec3::sub(c, a));
        for &i in f {
            for k in 0..3 {
                n[i as usize][k] += fnrm[k];
            }
        }
    }
    for x in &mut n {
        let l = vec3::norm(x);
        if l > 0.0 {
            for k in 0..3 {
                x[k] /= l;
            }
        }
    }
    n
}
