use crate::geometry::{bounding_box, dist, longest_edge, triangle_area, BoundingBox};
use crate::topology::{
    edge_key, key_edge, unique_edges, vertex_components, vertex_elements, Adjacency, Components,
};
use crate::{
    check_element, check_vertices, BuildInfo, BuildOptions, Fields, MeshError, Metadata, Point,
    Policy,
};

/// A triangle surface mesh: `#V by 3` vertex coordinates and `#F by 3` vertex indices
/// (0-based, counter-clockwise seen from the side the normal points to), with per-vertex
/// and per-face fields and free-form metadata. Non-manifold and open meshes are allowed;
/// [`TriTopology`] reports what they are.
#[derive(Clone, Debug, PartialEq)]
pub struct TriMesh {
    vertices: Vec<Point>,
    faces: Vec<[u32; 3]>,
    point_fields: Fields,
    face_fields: Fields,
    /// Free-form metadata (FreeSurfer footer, GIFTI metadata, ...).
    pub metadata: Metadata,
}

impl TriMesh {
    /// Builds a mesh with [`Policy::Report`]; degenerate faces are kept (see
    /// [`TriMesh::with_options`] to learn which they are).
    ///
    /// # Errors
    /// Non-finite coordinates, out-of-range or repeated indices ([`MeshError`]).
    ///
    /// # Example
    /// ```
    /// use spdeshape_mesh::TriMesh;
    /// let v = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    /// let m = TriMesh::new(v, vec![[0, 1, 2]]).unwrap();
    /// assert_eq!(m.total_area(), 0.5);
    /// assert!(TriMesh::new(vec![[0.0; 3]], vec![[0, 1, 2]]).is_err());
    /// ```
    pub fn new(vertices: Vec<Point>, faces: Vec<[u32; 3]>) -> Result<Self, MeshError> {
        Self::with_options(vertices, faces, &BuildOptions::default()).map(|(m, _)| m)
    }

    /// Checked construction with an explicit policy for degenerate faces; returns what was
    /// found. Triangles have no orientation to repair, so `Repair` acts like `Report`.
    ///
    /// # Errors
    /// As [`TriMesh::new`], plus [`MeshError::Degenerate`] under [`Policy::Strict`].
    pub fn with_options(
        vertices: Vec<Point>,
        faces: Vec<[u32; 3]>,
        options: &BuildOptions,
    ) -> Result<(Self, BuildInfo), MeshError> {
        check_vertices(&vertices)?;
        let n = vertices.len();
        let mut info = BuildInfo::default();
        let rel = options.tolerances.degenerate_relative;
        for (i, f) in faces.iter().enumerate() {
            check_element("triangle", i, f, n)?;
            let p = [
                &vertices[f[0] as usize],
                &vertices[f[1] as usize],
                &vertices[f[2] as usize],
            ];
            let area = triangle_area(p[0], p[1], p[2]);
            let h = longest_edge(&p);
            if h == 0.0 || area <= rel * h * h {
                if options.policy == Policy::Strict {
                    return Err(MeshError::Degenerate {
                        kind: "triangle",
                        element: i,
                        measure: area,
                    });
                }
                info.degenerate.push(i);
            }
        }
        let nf = faces.len();
        Ok((
            TriMesh {
                vertices,
                faces,
                point_fields: Fields::new(n, true),
                face_fields: Fields::new(nf, false),
                metadata: Metadata::new(),
            },
            info,
        ))
    }

    /// Vertex coordinates, `#V by 3`.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }
    /// Faces, `#F by 3`.
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }
    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.vertices.len()
    }
    /// Number of faces.
    pub fn n_faces(&self) -> usize {
        self.faces.len()
    }
    /// Per-vertex fields.
    pub fn point_fields(&self) -> &Fields {
        &self.point_fields
    }
    /// Per-vertex fields, mutable (row count stays checked by [`Fields::insert`]).
    pub fn point_fields_mut(&mut self) -> &mut Fields {
        &mut self.point_fields
    }
    /// Per-face fields.
    pub fn face_fields(&self) -> &Fields {
        &self.face_fields
    }
    /// Per-face fields, mutable.
    pub fn face_fields_mut(&mut self) -> &mut Fields {
        &mut self.face_fields
    }

    /// Area of each face, `#F`.
    pub fn face_areas(&self) -> Vec<f64> {
        self.faces
            .iter()
            .map(|f| {
                triangle_area(
                    &self.vertices[f[0] as usize],
                    &self.vertices[f[1] as usize],
                    &self.vertices[f[2] as usize],
                )
            })
            .collect()
    }
    /// Sum of face areas.
    pub fn total_area(&self) -> f64 {
        self.face_areas().iter().sum()
    }
    /// Unique undirected edges `(lo, hi)`, sorted.
    pub fn edges(&self) -> Vec<[u32; 2]> {
        unique_edges(&self.faces)
    }
    /// Length of each edge of [`TriMesh::edges`], in the same order.
    pub fn edge_lengths(&self) -> Vec<f64> {
        self.edges()
            .iter()
            .map(|e| dist(&self.vertices[e[0] as usize], &self.vertices[e[1] as usize]))
            .collect()
    }
    /// Bounding box of all vertices (`None` for an empty mesh).
    pub fn bounding_box(&self) -> Option<BoundingBox> {
        bounding_box(&self.vertices)
    }
    /// Vertex adjacency through edges (CSR, `#V` lists).
    pub fn vertex_adjacency(&self) -> Adjacency {
        Adjacency::of_elements(self.vertices.len(), &self.faces)
    }
    /// Faces incident to each vertex (CSR, `#V` lists).
    pub fn vertex_faces(&self) -> Adjacency {
        vertex_elements(self.vertices.len(), &self.faces)
    }
    /// Connected components of the referenced vertices.
    pub fn components(&self) -> Components {
        vertex_components(self.vertices.len(), &self.faces)
    }
    /// Faces sharing an edge with each face (CSR, `#F` lists). An edge with `k` faces links
    /// each to the other `k - 1`, so a non-manifold edge costs `O(k^2)`; [`TriMesh::topology`]
    /// does not build this, so reporting on a messy file stays linear.
    pub fn face_adjacency(&self) -> Adjacency {
        let mut half: Vec<(u64, u32)> = Vec::with_capacity(self.faces.len() * 3);
        for (fi, f) in self.faces.iter().enumerate() {
            for k in 0..3 {
                half.push((edge_key(f[k], f[(k + 1) % 3]), fi as u32));
            }
        }
        Adjacency::of_shared_keys(self.faces.len(), half)
    }

    /// All topological facts at once (one sort of the half-edges).
    pub fn topology(&self) -> TriTopology {
        TriTopology::new(self)
    }
}

/// Topology of a [`TriMesh`]: edges, boundary, manifoldness, orientation, components and
/// Euler characteristic `chi = V - E + F` (all vertices counted, referenced or not).
#[derive(Clone, Debug, PartialEq)]
pub struct TriTopology {
    /// Unique undirected edges `(lo, hi)`, sorted.
    pub edges: Vec<[u32; 2]>,
    /// Number of faces on each edge, parallel to `edges`.
    pub edge_face_count: Vec<u32>,
    /// Border half-edges `(a, b)` directed as they appear in their face.
    pub boundary_halfedges: Vec<[u32; 2]>,
    /// Border loops: vertex sequences, each closed (last vertex connects to the first).
    /// An open chain (possible at non-manifold border vertices) is listed as it was walked.
    pub boundary_loops: Vec<Vec<u32>>,
    /// Edges with three or more faces.
    pub non_manifold_edges: Vec<[u32; 2]>,
    /// Vertices whose faces form more than one edge-connected fan.
    pub non_manifold_vertices: Vec<u32>,
    /// Two-face edges traversed in the same direction by both faces.
    pub inconsistent_edges: Vec<[u32; 2]>,
    /// Connected components.
    pub components: Components,
    /// `V - E + F`.
    pub euler_characteristic: i64,
}

impl TriTopology {
    /// Computes the topology of `mesh`.
    pub fn new(mesh: &TriMesh) -> Self {
        let faces = mesh.faces();
        let n = mesh.n_vertices();
        // (undirected key, directed forward?, face) for every half-edge.
        let mut half: Vec<(u64, u32, bool)> = Vec::with_capacity(faces.len() * 3);
        for (fi, f) in faces.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                half.push((edge_key(a, b), fi as u32, a < b));
            }
        }
        half.sort_unstable();
        let mut edges = Vec::new();
        let mut edge_face_count = Vec::new();
        let mut boundary_halfedges = Vec::new();
        let mut non_manifold_edges = Vec::new();
        let mut inconsistent_edges = Vec::new();
        let mut i = 0;
        while i < half.len() {
            let mut j = i;
            while j < half.len() && half[j].0 == half[i].0 {
                j += 1;
            }
            let e = key_edge(half[i].0);
            edges.push(e);
            edge_face_count.push((j - i) as u32);
            match j - i {
                1 => boundary_halfedges.push(if half[i].2 { e } else { [e[1], e[0]] }),
                2 => {
                    if half[i].2 == half[i + 1].2 {
                        inconsistent_edges.push(e);
                    }
                }
                _ => non_manifold_edges.push(e),
            }
            i = j;
        }
        let boundary_loops = walk_loops(n, &boundary_halfedges);
        let non_manifold_vertices = non_manifold_vertices(mesh);
        let components = mesh.components();
        let euler_characteristic = n as i64 - edges.len() as i64 + faces.len() as i64;
        TriTopology {
            edges,
            edge_face_count,
            boundary_halfedges,
            boundary_loops,
            non_manifold_edges,
            non_manifold_vertices,
            inconsistent_edges,
            components,
            euler_characteristic,
        }
    }

    /// No border edges.
    pub fn is_closed(&self) -> bool {
        self.boundary_halfedges.is_empty()
    }
    /// No non-manifold edges or vertices.
    pub fn is_manifold(&self) -> bool {
        self.non_manifold_edges.is_empty() && self.non_manifold_vertices.is_empty()
    }
    /// Every interior manifold edge is traversed once in each direction.
    pub fn is_consistently_oriented(&self) -> bool {
        self.inconsistent_edges.is_empty()
    }
    /// Genus `g = (2c - chi - b) / 2` of a manifold, consistently oriented mesh with `c`
    /// components and `b` border loops; `None` otherwise or when there are unreferenced
    /// vertices (they would count as extra components).
    pub fn genus(&self) -> Option<i64> {
        if !self.is_manifold()
            || !self.is_consistently_oriented()
            || self.components.unreferenced > 0
        {
            return None;
        }
        let c = self.components.count as i64;
        let b = self.boundary_loops.len() as i64;
        let twice = 2 * c - self.euler_characteristic - b;
        (twice >= 0 && twice % 2 == 0).then_some(twice / 2)
    }
}

/// Follows directed border half-edges into loops.
pub(crate) fn walk_loops(n: usize, halfedges: &[[u32; 2]]) -> Vec<Vec<u32>> {
    let out = vertex_elements(n, &halfedges.iter().map(|h| [h[0]]).collect::<Vec<_>>());
    let mut used = vec![false; halfedges.len()];
    let mut cursor: Vec<usize> = out.offsets[..n].to_vec();
    let mut loops = Vec::new();
    for start in 0..halfedges.len() {
        if used[start] {
            continue;
        }
        used[start] = true;
        let origin = halfedges[start][0];
        let mut lp = vec![origin];
        let mut at = halfedges[start][1];
        while at != origin {
            lp.push(at);
            // Next unused half-edge leaving `at`.
            let a = at as usize;
            let mut next = None;
            while cursor[a] < out.offsets[a + 1] {
                let h = out.indices[cursor[a]] as usize;
                cursor[a] += 1;
                if !used[h] {
                    next = Some(h);
                    break;
                }
            }
            match next {
                Some(h) => {
                    used[h] = true;
                    at = halfedges[h][1];
                }
                None => break,
            }
        }
        loops.push(lp);
    }
    loops
}

/// Vertices whose incident faces split into more than one fan (faces joined through edges
/// at that vertex).
fn non_manifold_vertices(mesh: &TriMesh) -> Vec<u32> {
    let vf = mesh.vertex_faces();
    let faces = mesh.faces();
    let mut out = Vec::new();
    let mut pairs: Vec<(u32, u32)> = Vec::new();
    let mut parent: Vec<u32> = Vec::new();
    for v in 0..mesh.n_vertices() {
        let inc = vf.neighbours(v);
        if inc.len() < 2 {
            continue;
        }
        pairs.clear();
        for (local, &f) in inc.iter().enumerate() {
            for &w in &faces[f as usize] {
                if w as usize != v {
                    pairs.push((w, local as u32));
                }
            }
        }
        pairs.sort_unstable();
        parent.clear();
        parent.extend(0..inc.len() as u32);
        fn find(p: &mut [u32], mut x: u32) -> u32 {
            while p[x as usize] != x {
                p[x as usize] = p[p[x as usize] as usize];
                x = p[x as usize];
            }
            x
        }
        for k in 1..pairs.len() {
            if pairs[k].0 == pairs[k - 1].0 {
                let (a, b) = (
                    find(&mut parent, pairs[k].1),
                    find(&mut parent, pairs[k - 1].1),
                );
                parent[a as usize] = b;
            }
        }
        let roots = (0..inc.len() as u32)
            .filter(|&x| find(&mut parent, x) == x)
            .count();
        if roots > 1 {
            out.push(v as u32);
        }
    }
    out
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The regular octahedron with outward faces: the arrays, shared with the repair tests.
    pub(crate) fn octahedron_arrays() -> (Vec<Point>, Vec<[u32; 3]>) {
        let v = vec![
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
        let f = vec![
            [0, 2, 4],
            [2, 1, 4],
            [1, 3, 4],
            [3, 0, 4],
            [2, 0, 5],
            [1, 2, 5],
            [3, 1, 5],
            [0, 3, 5],
        ];
        (v, f)
    }

    fn octahedron() -> TriMesh {
        let (v, f) = octahedron_arrays();
        TriMesh::new(v, f).unwrap()
    }

    #[test]
    fn closed_octahedron_topology() {
        let t = octahedron().topology();
        assert_eq!(t.edges.len(), 12);
        assert_eq!(t.euler_characteristic, 2);
        assert!(t.is_closed() && t.is_manifold() && t.is_consistently_oriented());
        assert_eq!(t.genus(), Some(0));
        assert_eq!(t.components.count, 1);
        assert_eq!(octahedron().face_adjacency().neighbours(0), &[1, 3, 4]);
    }

    #[test]
    fn open_mesh_has_one_loop() {
        let mut m = octahedron();
        let faces: Vec<_> = m.faces()[..4].to_vec();
        m = TriMesh::new(m.vertices().to_vec(), faces).unwrap();
        let t = m.topology();
        assert_eq!(t.boundary_loops.len(), 1);
        assert_eq!(t.boundary_loops[0].len(), 4);
        // Vertex 5 is unused: genus undefined, one unreferenced vertex.
        assert_eq!(t.components.unreferenced, 1);
        assert_eq!(t.genus(), None);
    }

    #[test]
    fn flipped_face_is_inconsistent() {
        let m = octahedron();
        let mut f = m.faces().to_vec();
        f[0] = [f[0][1], f[0][0], f[0][2]];
        let t = TriMesh::new(m.vertices().to_vec(), f).unwrap().topology();
        assert_eq!(t.inconsistent_edges.len(), 3);
        assert!(!t.is_consistently_oriented());
    }

    #[test]
    fn bowtie_vertex_is_non_manifold() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [-1.0, -1.0, 0.0],
        ];
        let m = TriMesh::new(v, vec![[0, 1, 2], [0, 3, 4]]).unwrap();
        let t = m.topology();
        assert_eq!(t.non_manifold_vertices, vec![0]);
        assert_eq!(t.boundary_loops.len(), 2);
    }

    #[test]
    fn three_faces_on_an_edge() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let m = TriMesh::new(v, vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]]).unwrap();
        assert_eq!(m.topology().non_manifold_edges, vec![[0, 1]]);
    }

    #[test]
    fn an_edge_with_many_faces_is_reported_in_linear_time() {
        // 20000 faces on edge (0, 1): the topology report must not go quadratic.
        let n = 20000;
        let mut v = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]];
        let mut f = Vec::new();
        for i in 0..n {
            let a = i as f64 * 2.0 * std::f64::consts::PI / n as f64;
            v.push([0.5, a.cos(), a.sin()]);
            f.push([0, 1, 2 + i as u32]);
        }
        let t = TriMesh::new(v, f).unwrap().topology();
        assert_eq!(t.non_manifold_edges, vec![[0, 1]]);
        assert_eq!(t.boundary_halfedges.len(), 2 * n);
    }

    #[test]
    fn invalid_input_is_rejected_with_the_element() {
        let v = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let e = TriMesh::new(v.clone(), vec![[0, 1, 3]]).unwrap_err();
        assert!(matches!(
            e,
            MeshError::IndexOutOfRange {
                element: 0,
                corner: 2,
                index: 3,
                ..
            }
        ));
        let e = TriMesh::new(v.clone(), vec![[0, 1, 1]]).unwrap_err();
        assert!(matches!(e, MeshError::RepeatedIndex { element: 0, .. }));
        let mut bad = v.clone();
        bad[1][2] = f64::NAN;
        let e = TriMesh::new(bad, vec![]).unwrap_err();
        assert!(matches!(e, MeshError::NonFinite { vertex: 1, .. }));
        assert!(e.to_string().contains("vertex 1"));
        // Scale: 1e300 would overflow the squared areas, 1e-300 underflow them; 1e±60
        // (far beyond physical units) still builds.
        let at = |s: f64| v.iter().map(|p| p.map(|x| x * s)).collect::<Vec<_>>();
        let e = TriMesh::new(at(1e300), vec![[0, 1, 2]]).unwrap_err();
        assert!(
            matches!(e, MeshError::CoordinateOverflow { vertex: 1, .. }),
            "{e}"
        );
        assert!(e.to_string().contains("rescale"), "{e}");
        let e = TriMesh::new(at(1e-300), vec![[0, 1, 2]]).unwrap_err();
        assert!(matches!(e, MeshError::ExtentUnderflow { .. }), "{e}");
        for s in [1e60, 1e-60] {
            let m = TriMesh::new(at(s), vec![[0, 1, 2]]).unwrap();
            assert!(m.face_areas()[0] > 0.0, "{s:e}");
        }
    }

    #[test]
    fn degenerate_faces_reported_or_rejected() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let f = vec![[0, 1, 3], [0, 1, 2]];
        let (_, info) =
            TriMesh::with_options(v.clone(), f.clone(), &BuildOptions::default()).unwrap();
        assert_eq!(info.degenerate, vec![1]);
        let e =
            TriMesh::with_options(v, f, &BuildOptions::with_policy(Policy::Strict)).unwrap_err();
        assert!(matches!(e, MeshError::Degenerate { element: 1, .. }));
    }

    #[test]
    fn measures() {
        let m = octahedron();
        // Eight equilateral triangles with side sqrt(2).
        let a = 8.0 * 3f64.sqrt() / 4.0 * 2.0;
        assert!((m.total_area() - a).abs() < 1e-14);
        assert!(m
            .edge_lengths()
            .iter()
            .all(|l| (l - 2f64.sqrt()).abs() < 1e-15));
        let b = m.bounding_box().unwrap();
        assert_eq!(b.min, [-1.0; 3]);
        assert_eq!(b.max, [1.0; 3]);
        let adj = m.vertex_adjacency();
        assert_eq!(adj.neighbours(0), &[2, 3, 4, 5]);
    }
}
