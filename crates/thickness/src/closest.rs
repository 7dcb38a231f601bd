//! The FreeSurfer-style thickness baseline (Fischl and Dale 2000; docs/math.md §2): at each
//! vertex, the distance to the closest point of the *other* surface, and per input vertex
//! the mean of its pial-to-white and white-to-pial distances, capped (5 mm by default).

use crate::{GrayMatter, Label, ThicknessError};
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;
use spdeshape_mesh::{vec3, Point, TET_FACES};
use std::num::NonZero;

/// A triangle soup with exact closest-point queries.
pub struct Soup {
    vertices: Vec<Point>,
    faces: Vec<[u32; 3]>,
    vertex_faces: Vec<Vec<u32>>,
    tree: ImmutableKdTree<f64, 3>,
    ids: Vec<u32>,
    max_edge: f64,
}

impl Soup {
    /// A soup of `faces` on `vertices` (unused vertices are fine).
    ///
    /// # Errors
    /// [`ThicknessError::Labels`] for a soup without faces.
    pub fn new(vertices: Vec<Point>, faces: Vec<[u32; 3]>) -> Result<Self, ThicknessError> {
        let mut vertex_faces = vec![Vec::new(); vertices.len()];
        let mut max_edge: f64 = 0.0;
        for (i, f) in faces.iter().enumerate() {
            for k in 0..3 {
                vertex_faces[f[k] as usize].push(i as u32);
                max_edge = max_edge.max(vec3::dist(
                    &vertices[f[k] as usize],
                    &vertices[f[(k + 1) % 3] as usize],
                ));
            }
        }
        // Only vertices of the soup go into the tree (others would answer queries).
        let ids: Vec<u32> = (0..vertices.len() as u32)
            .filter(|&i| !vertex_faces[i as usize].is_empty())
            .collect();
        if ids.is_empty() {
            return Err(ThicknessError::Labels(
                "a surface of the gray-matter mesh has no boundary triangle".into(),
            ));
        }
        let pts: Vec<Point> = ids.iter().map(|&i| vertices[i as usize]).collect();
        let tree = ImmutableKdTree::new_from_slice(&pts).map_err(|e| {
            ThicknessError::Parameter(format!("cannot build the k-d tree of the surface: {e}"))
        })?;
        Ok(Soup {
            vertices,
            faces,
            vertex_faces,
            tree,
            ids,
            max_edge,
        })
    }

    /// Distance from `q` to the closest point of the soup (see [`Soup::closest`]).
    pub fn distance(&self, q: &Point) -> f64 {
        self.closest(q).distance
    }

    /// The closest point of the soup to `q`: its face, barycentric coordinates on that
    /// face's corners and the distance. Exact: candidate triangles are those around the
    /// nearest vertices, and the candidate set grows until the farthest vertex examined is
    /// beyond the best distance plus the longest edge (no triangle further away can be
    /// closer). Ties go to the face met first (nearest vertex first, then face order).
    pub fn closest(&self, q: &Point) -> Closest {
        let mut k = 16usize;
        loop {
            let near = self
                .tree
                .query(q)
                .nearest_n::<SquaredEuclidean<f64>>(NonZero::new(k).expect("k > 0"))
                .execute();
            let mut best = Closest {
                index: 0,
                face: [0; 3],
                weights: [1.0, 0.0, 0.0],
                distance: f64::INFINITY,
            };
            let mut far: f64 = 0.0;
            for nn in &near {
                far = far.max(nn.distance.sqrt());
                for &f in &self.vertex_faces[self.ids[nn.item as usize] as usize] {
                    let t = self.faces[f as usize];
                    let (p, w) = vec3::closest_on_triangle(
                        q,
                        &self.vertices[t[0] as usize],
                        &self.vertices[t[1] as usize],
                        &self.vertices[t[2] as usize],
                    );
                    let d = vec3::dist(q, &p);
                    if d < best.distance {
                        best = Closest {
                            index: f,
                            face: t,
                            weights: w,
                            distance: d,
                        };
                    }
                }
            }
            if far >= best.distance + self.max_edge || k >= self.ids.len() {
                return best;
            }
            k *= 4;
        }
    }
}

/// The answer of [`Soup::closest`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    /// The face's index in the soup.
    pub index: u32,
    /// The face's three vertices.
    pub face: [u32; 3],
    /// Barycentric coordinates of the closest point on `face` (non-negative, sum 1).
    pub weights: [f64; 3],
    /// Distance from the query.
    pub distance: f64,
}

pub use spdeshape_mesh::vec3::point_triangle;

/// The boundary triangles of one side of a gray-matter mesh (all three corners on it).
pub fn side_faces(gm: &GrayMatter<'_>, side: Label) -> Vec<[u32; 3]> {
    side_faces_of_tets(gm, side).0
}

/// [`side_faces`] and, for each, the tet it bounds.
pub fn side_faces_of_tets(gm: &GrayMatter<'_>, side: Label) -> (Vec<[u32; 3]>, Vec<u32>) {
    let tets = gm.mesh.tets();
    let (mut faces, mut of) = (Vec::new(), Vec::new());
    for (t, nb) in gm.neighbours.iter().enumerate() {
        for i in 0..4 {
            if nb[i] == u32::MAX && gm.face_label(t, i) == side {
                faces.push(TET_FACES[i].map(|c| tets[t][c]));
                of.push(t as u32);
            }
        }
    }
    (faces, of)
}

/// Per vertex of `from`: the distance to the other surface (capped at `cap`), as
/// `(vertex, distance)` in vertex order.
///
/// # Errors
/// [`ThicknessError::Labels`] when the other surface has no boundary triangle.
pub fn closest_point(
    gm: &GrayMatter<'_>,
    from: Label,
    cap: f64,
) -> Result<Vec<(u32, f64)>, ThicknessError> {
    let other = if from == Label::Pial {
        Label::White
    } else {
        Label::Pial
    };
    let soup = Soup::new(gm.mesh.vertices().to_vec(), side_faces(gm, other))?;
    let v = gm.mesh.vertices();
    Ok(gm
        .vertices_of(from)
        .par_iter()
        .map(|&i| (i as u32, soup.distance(&v[i]).min(cap)))
        .collect())
}

/// The FreeSurfer-style thickness per input-surface vertex (docs/math.md §2):
/// `min(cap, ½[dist(w_v, Pial) + dist(p_v, White)])`, the cap applied to the mean of the
/// two directions (as `mris_thickness` truncates the thickness), not to each direction;
/// NaN where the vertex has no copy in the mesh (the medial wall).
///
/// # Errors
/// As [`closest_point`]; [`ThicknessError::Parameter`] for a cap that is not positive.
pub fn closest_point_thickness(gm: &GrayMatter<'_>, cap: f64) -> Result<Vec<f64>, ThicknessError> {
    if !(cap > 0.0) {
        return Err(ThicknessError::Parameter(format!(
            "the thickness cap must be positive, got {cap}"
        )));
    }
    let mut values = closest_point(gm, Label::Pial, f64::INFINITY)?;
    values.extend(closest_point(gm, Label::White, f64::INFINITY)?);
    Ok(capped_mean(gm, &values, cap))
}

/// The per-input mean of uncapped one-direction distances `values` (from
/// [`closest_point`] with an infinite cap), then truncated at `cap`: the rule of
/// [`closest_point_thickness`], for a caller that has the distances already.
pub fn capped_mean(gm: &GrayMatter<'_>, values: &[(u32, f64)], cap: f64) -> Vec<f64> {
    gm.per_input(values)
        .into_iter()
        .map(|x| if x.is_nan() { x } else { x.min(cap) })
        .collect()
}
