use crate::geometry::{
    bounding_box, cross, dist, dot, longest_edge, sub, tet_signed_volume, BoundingBox,
};
use crate::topology::{unique_edges, vertex_components, vertex_elements, Adjacency, Components};
use crate::tri::walk_loops;
use crate::TriMesh;
use crate::{
    check_element, check_vertices, BuildInfo, BuildOptions, Fields, MeshError, Metadata, Point,
    Policy,
};

/// Local corner indices of the four faces of a positively oriented tet `(a, b, c, d)`, each
/// oriented with its normal pointing out of the tet; face `i` is opposite corner `i`.
pub const TET_FACES: [[usize; 3]; 4] = [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]];

/// A tetrahedral mesh: `#V by 3` vertex coordinates and `#T by 4` vertex indices, with
/// per-vertex and per-tet fields and metadata. After construction with [`Policy::Repair`]
/// every non-degenerate tet is positively oriented (`det[b-a, c-a, d-a] > 0`).
#[derive(Clone, Debug, PartialEq)]
pub struct TetMesh {
    vertices: Vec<Point>,
    tets: Vec<[u32; 4]>,
    point_fields: Fields,
    cell_fields: Fields,
    /// Free-form metadata.
    pub metadata: Metadata,
}

impl TetMesh {
    /// Builds a mesh with [`Policy::Report`] (degenerate and inverted tets kept as given).
    ///
    /// # Errors
    /// Non-finite coordinates, out-of-range or repeated indices ([`MeshError`]).
    ///
    /// # Example
    /// ```
    /// use spdeshape_mesh::TetMesh;
    /// let v = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    /// let m = TetMesh::new(v, vec![[0, 1, 2, 3]]).unwrap();
    /// assert!((m.total_volume() - 1.0 / 6.0).abs() < 1e-15);
    /// ```
    pub fn new(vertices: Vec<Point>, tets: Vec<[u32; 4]>) -> Result<Self, MeshError> {
        Self::with_options(vertices, tets, &BuildOptions::default()).map(|(m, _)| m)
    }

    /// Checked construction; see [`Policy`] for what happens to degenerate and inverted tets.
    ///
    /// # Errors
    /// As [`TetMesh::new`], plus [`MeshError::Degenerate`] / [`MeshError::Inverted`] under
    /// [`Policy::Strict`].
    pub fn with_options(
        vertices: Vec<Point>,
        mut tets: Vec<[u32; 4]>,
        options: &BuildOptions,
    ) -> Result<(Self, BuildInfo), MeshError> {
        check_vertices(&vertices)?;
        let n = vertices.len();
        let rel = options.tolerances.degenerate_relative;
        let mut info = BuildInfo::default();
        for (i, t) in tets.iter_mut().enumerate() {
            check_element("tetrahedron", i, t, n)?;
            let p = [
                &vertices[t[0] as usize],
                &vertices[t[1] as usize],
                &vertices[t[2] as usize],
                &vertices[t[3] as usize],
            ];
            let vol = tet_signed_volume(p[0], p[1], p[2], p[3]);
            let h = longest_edge(&p);
            if h == 0.0 || vol.abs() <= rel * h * h * h {
                if options.policy == Policy::Strict {
                    return Err(MeshError::Degenerate {
                        kind: "tetrahedron",
                        element: i,
                        measure: vol.abs(),
                    });
                }
                info.degenerate.push(i);
            } else if vol < 0.0 {
                match options.policy {
                    Policy::Strict => {
                        return Err(MeshError::Inverted {
                            element: i,
                            volume: vol,
                        })
                    }
                    Policy::Repair => {
                        t.swap(2, 3);
                        info.inverted.push(i);
                        info.flipped.push(i);
                    }
                    Policy::Report => info.inverted.push(i),
                }
            }
        }
        let nt = tets.len();
        Ok((
            TetMesh {
                vertices,
                tets,
                point_fields: Fields::new(n, true),
                cell_fields: Fields::new(nt, false),
                metadata: Metadata::new(),
            },
            info,
        ))
    }

    /// Vertex coordinates, `#V by 3`.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }
    /// Tetrahedra, `#T by 4`.
    pub fn tets(&self) -> &[[u32; 4]] {
        &self.tets
    }
    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.vertices.len()
    }
    /// Number of tetrahedra.
    pub fn n_tets(&self) -> usize {
        self.tets.len()
    }
    /// Per-vertex fields.
    pub fn point_fields(&self) -> &Fields {
        &self.point_fields
    }
    /// Per-vertex fields, mutable.
    pub fn point_fields_mut(&mut self) -> &mut Fields {
        &mut self.point_fields
    }
    /// Per-tet fields.
    pub fn cell_fields(&self) -> &Fields {
        &self.cell_fields
    }
    /// Per-tet fields, mutable.
    pub fn cell_fields_mut(&mut self) -> &mut Fields {
        &mut self.cell_fields
    }
    /// Signed volume of each tet, `#T` (`det[b-a, c-a, d-a] / 6`).
    pub fn signed_volumes(&self) -> Vec<f64> {
        self.tets
            .iter()
            .map(|t| {
                tet_signed_volume(
                    &self.vertices[t[0] as usize],
                    &self.vertices[t[1] as usize],
                    &self.vertices[t[2] as usize],
                    &self.vertices[t[3] as usize],
                )
            })
            .collect()
    }
    /// Sum of absolute tet volumes.
    pub fn total_volume(&self) -> f64 {
        self.signed_volumes().iter().map(|v| v.abs()).sum()
    }
    /// The mean-ratio quality of each tet, `#T`: `q = 6√2 |V| / ℓ_rms³` with `ℓ_rms` the root
    /// mean square of its six edge lengths; 1 for the regular tet, 0 for a flat one, scale
    /// invariant.
    pub fn qualities(&self) -> Vec<f64> {
        self.tets
            .iter()
            .map(|t| {
                let p = t.map(|i| self.vertices[i as usize]);
                let v = tet_signed_volume(&p[0], &p[1], &p[2], &p[3]).abs();
                let pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
                let l2 = pairs
                    .iter()
                    .map(|&(a, b)| dist(&p[a], &p[b]).powi(2))
                    .sum::<f64>()
                    / 6.0;
                if l2 > 0.0 {
                    6.0 * std::f64::consts::SQRT_2 * v / l2.powf(1.5)
                } else {
                    0.0
                }
            })
            .collect()
    }
    /// Unique undirected edges `(lo, hi)`, sorted.
    pub fn edges(&self) -> Vec<[u32; 2]> {
        unique_edges(&self.tets)
    }
    /// Length of each edge of [`TetMesh::edges`], same order.
    pub fn edge_lengths(&self) -> Vec<f64> {
        self.edges()
            .iter()
            .map(|e| dist(&self.vertices[e[0] as usize], &self.vertices[e[1] as usize]))
            .collect()
    }
    /// Bounding box of all vertices.
    pub fn bounding_box(&self) -> Option<BoundingBox> {
        bounding_box(&self.vertices)
    }
    /// Vertex adjacency through edges (CSR).
    pub fn vertex_adjacency(&self) -> Adjacency {
        Adjacency::of_elements(self.vertices.len(), &self.tets)
    }
    /// Tets incident to each vertex (CSR).
    pub fn vertex_tets(&self) -> Adjacency {
        vertex_elements(self.vertices.len(), &self.tets)
    }
    /// Connected components of the referenced vertices (tets sharing a vertex are joined).
    pub fn components(&self) -> Components {
        vertex_components(self.vertices.len(), &self.tets)
    }
    /// Tets sharing a face with each tet (CSR, `#T` lists); `O(k^2)` for a face shared by
    /// `k > 2` tets (invalid, but possible in a broken file), so [`TetMesh::topology`] does
    /// not build it.
    pub fn tet_adjacency(&self) -> Adjacency {
        let mut faces: Vec<([u32; 3], u32)> = Vec::with_capacity(self.tets.len() * 4);
        for (ti, t) in self.tets.iter().enumerate() {
            for fc in TET_FACES {
                faces.push((sort3([t[fc[0]], t[fc[1]], t[fc[2]]]).0, ti as u32));
            }
        }
        Adjacency::of_shared_keys(self.tets.len(), faces)
    }

    /// The boundary surface as a triangle mesh over all of this mesh's vertices (so vertex
    /// ids are shared; interior vertices are unreferenced), outward oriented for positively
    /// oriented tets.
    ///
    /// # Errors
    /// None in practice (the triangles come from valid tets); the `Result` passes on the
    /// mesh crate's checks.
    pub fn boundary_mesh(&self) -> Result<TriMesh, MeshError> {
        let t = self.topology();
        TriMesh::new(self.vertices.clone(), t.boundary.triangles)
    }

    /// Topology: faces, boundary surface, Euler characteristic.
    pub fn topology(&self) -> TetTopology {
        TetTopology::new(self)
    }
}

/// One connected piece of a tet mesh's boundary surface.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundaryComponent {
    /// Indices into [`BoundarySurface::triangles`].
    pub triangles: Vec<usize>,
    /// Signed volume enclosed by the piece, `(1/6) sum x_a . (x_b x x_c)` over its
    /// outward-oriented triangles: positive for an outer boundary, negative for the wall of
    /// a cavity (with positively oriented tets).
    pub enclosed_volume: f64,
    /// `enclosed_volume > 0`.
    pub outer: bool,
}

/// The boundary surface of a tet mesh: faces that belong to exactly one tet, oriented by
/// that tet so their normals point out of the mesh (for positively oriented tets).
#[derive(Clone, Debug, PartialEq)]
pub struct BoundarySurface {
    /// Boundary triangles (global vertex indices).
    pub triangles: Vec<[u32; 3]>,
    /// The tet each triangle belongs to.
    pub tet_of: Vec<u32>,
    /// Vertices on the boundary, sorted.
    pub vertices: Vec<u32>,
    /// Connected pieces (triangles joined through edges).
    pub components: Vec<BoundaryComponent>,
}

/// Topology of a [`TetMesh`].
#[derive(Clone, Debug, PartialEq)]
pub struct TetTopology {
    /// Number of unique edges.
    pub n_edges: usize,
    /// Number of unique triangular faces.
    pub n_faces: usize,
    /// Faces shared by three or more tets (sorted vertex triples): invalid in a conforming mesh.
    pub non_manifold_faces: Vec<[u32; 3]>,
    /// Interior faces whose two tets induce the same orientation on them (an inverted
    /// neighbour).
    pub inconsistent_faces: Vec<[u32; 3]>,
    /// The boundary surface.
    pub boundary: BoundarySurface,
    /// Connected components.
    pub components: Components,
    /// `V - E + F - T`.
    pub euler_characteristic: i64,
}

impl TetTopology {
    /// Computes the topology of `mesh`.
    pub fn new(mesh: &TetMesh) -> Self {
        let tets = mesh.tets();
        let x = mesh.vertices();
        // (sorted triple, tet, local face, parity of the sort permutation)
        let mut faces: Vec<([u32; 3], u32, u8, bool)> = Vec::with_capacity(tets.len() * 4);
        for (ti, t) in tets.iter().enumerate() {
            for (lf, fc) in TET_FACES.iter().enumerate() {
                let tri = [t[fc[0]], t[fc[1]], t[fc[2]]];
                let (sorted, even) = sort3(tri);
                faces.push((sorted, ti as u32, lf as u8, even));
            }
        }
        faces.sort_unstable();
        let mut n_faces = 0;
        let mut non_manifold_faces = Vec::new();
        let mut inconsistent_faces = Vec::new();
        let mut triangles = Vec::new();
        let mut tet_of = Vec::new();
        let mut i = 0;
        while i < faces.len() {
            let mut j = i;
            while j < faces.len() && faces[j].0 == faces[i].0 {
                j += 1;
            }
            n_faces += 1;
            match j - i {
                1 => {
                    let (_, ti, lf, _) = faces[i];
                    let t = tets[ti as usize];
                    let fc = TET_FACES[lf as usize];
                    triangles.push([t[fc[0]], t[fc[1]], t[fc[2]]]);
                    tet_of.push(ti);
                }
                2 => {
                    if faces[i].3 == faces[i + 1].3 {
                        inconsistent_faces.push(faces[i].0);
                    }
                }
                _ => non_manifold_faces.push(faces[i].0),
            }
            i = j;
        }
        let mut bverts: Vec<u32> = triangles.iter().flatten().copied().collect();
        bverts.sort_unstable();
        bverts.dedup();
        // Pieces of the boundary: triangles joined through shared edges.
        let comps = vertex_components(mesh.n_vertices(), &triangles);
        let mut by_comp: Vec<Vec<usize>> = vec![Vec::new(); comps.count];
        for (k, tri) in triangles.iter().enumerate() {
            if let Some(c) = comps.labels[tri[0] as usize] {
                by_comp[c as usize].push(k);
            }
        }
        let components = by_comp
            .into_iter()
            .map(|tris| {
                let vol: f64 = tris
                    .iter()
                    .map(|&k| {
                        let t = triangles[k];
                        let (a, b, c) = (&x[t[0] as usize], &x[t[1] as usize], &x[t[2] as usize]);
                        // Relative to the first vertex of the piece for accuracy far from 0.
                        let o = &x[triangles[tris[0]][0] as usize];
                        dot(&sub(a, o), &cross(&sub(b, o), &sub(c, o))) / 6.0
                    })
                    .sum();
                BoundaryComponent {
                    triangles: tris,
                    enclosed_volume: vol,
                    outer: vol > 0.0,
                }
            })
            .collect();
        let n_edges = mesh.edges().len();
        let euler_characteristic =
            mesh.n_vertices() as i64 - n_edges as i64 + n_faces as i64 - tets.len() as i64;
        TetTopology {
            n_edges,
            n_faces,
            non_manifold_faces,
            inconsistent_faces,
            boundary: BoundarySurface {
                triangles,
                tet_of,
                vertices: bverts,
                components,
            },
            components: mesh.components(),
            euler_characteristic,
        }
    }

    /// Border loops of the boundary surface (empty for a closed boundary, which a valid tet
    /// mesh always has).
    pub fn boundary_loops(&self, n_vertices: usize) -> Vec<Vec<u32>> {
        let mut half: Vec<(u64, bool, [u32; 2])> = Vec::new();
        for t in &self.boundary.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                half.push((crate::topology::edge_key(a, b), a < b, [a, b]));
            }
        }
        half.sort_unstable();
        let mut open = Vec::new();
        let mut i = 0;
        while i < half.len() {
            let mut j = i;
            while j < half.len() && half[j].0 == half[i].0 {
                j += 1;
            }
            if j - i == 1 {
                open.push(half[i].2);
            }
            i = j;
        }
        walk_loops(n_vertices, &open)
    }
}

/// Sorts a triple; returns whether the permutation applied was even.
fn sort3(mut t: [u32; 3]) -> ([u32; 3], bool) {
    let mut even = true;
    if t[0] > t[1] {
        t.swap(0, 1);
        even = !even;
    }
    if t[1] > t[2] {
        t.swap(1, 2);
        even = !even;
    }
    if t[0] > t[1] {
        t.swap(0, 1);
        even = !even;
    }
    (t, even)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_ratio_quality_of_the_regular_and_the_kuhn_tet() {
        // Alternate corners of a cube: the regular tet, q = 1 at any scale.
        let reg = TetMesh::new(
            vec![
                [0.0, 0.0, 0.0],
                [3.0, 3.0, 0.0],
                [3.0, 0.0, 3.0],
                [0.0, 3.0, 3.0],
            ],
            vec![[0, 1, 2, 3]],
        )
        .unwrap();
        assert!((reg.qualities()[0] - 1.0).abs() < 1e-14);
        // A Kuhn tet: edges 1, 1, 1, √2, √2, √3, volume 1/6: q = √2 / (5/3)^{3/2}.
        let q = kuhn_cube(2).qualities();
        let want = std::f64::consts::SQRT_2 / (5.0f64 / 3.0).powf(1.5);
        assert!(q.iter().all(|x| (x - want).abs() < 1e-12), "{:?}", &q[..3]);
    }

    /// The unit cube split into 6 tets around its main diagonal (Kuhn), `n` cells a side.
    fn kuhn_cube(n: usize) -> TetMesh {
        let id = |i: usize, j: usize, k: usize| ((k * (n + 1) + j) * (n + 1) + i) as u32;
        let mut v = Vec::new();
        for k in 0..=n {
            for j in 0..=n {
                for i in 0..=n {
                    v.push([
                        i as f64 / n as f64,
                        j as f64 / n as f64,
                        k as f64 / n as f64,
                    ]);
                }
            }
        }
        let mut t = Vec::new();
        for k in 0..n {
            for j in 0..n {
                for i in 0..n {
                    let c = |a: usize, b: usize, d: usize| id(i + a, j + b, k + d);
                    let (p0, p7) = (c(0, 0, 0), c(1, 1, 1));
                    // Six monotone paths from corner 0 to corner 7.
                    let paths = [
                        [c(1, 0, 0), c(1, 1, 0)],
                        [c(1, 0, 0), c(1, 0, 1)],
                        [c(0, 1, 0), c(1, 1, 0)],
                        [c(0, 1, 0), c(0, 1, 1)],
                        [c(0, 0, 1), c(1, 0, 1)],
                        [c(0, 0, 1), c(0, 1, 1)],
                    ];
                    for p in paths {
                        t.push([p0, p[0], p[1], p7]);
                    }
                }
            }
        }
        TetMesh::with_options(v, t, &BuildOptions::with_policy(Policy::Repair))
            .unwrap()
            .0
    }

    #[test]
    fn kuhn_cube_topology_and_volume() {
        let m = kuhn_cube(3);
        assert!((m.total_volume() - 1.0).abs() < 1e-14);
        assert!(m.signed_volumes().iter().all(|&v| v > 0.0));
        let t = m.topology();
        assert_eq!(t.euler_characteristic, 1, "a ball");
        assert!(t.non_manifold_faces.is_empty() && t.inconsistent_faces.is_empty());
        // 6 faces of the cube, 3x3 squares each split in two.
        assert_eq!(t.boundary.triangles.len(), 6 * 9 * 2);
        assert_eq!(t.boundary.components.len(), 1);
        assert!((t.boundary.components[0].enclosed_volume - 1.0).abs() < 1e-14);
        assert!(t.boundary.components[0].outer);
        assert!(t.boundary_loops(m.n_vertices()).is_empty());
        // Boundary vertices: all but the 2x2x2 interior ones.
        assert_eq!(t.boundary.vertices.len(), 64 - 8);
        // Interior tets have four neighbours; the boundary is a closed manifold sphere.
        let adj = m.tet_adjacency();
        assert!((0..m.n_tets()).all(|i| adj.neighbours(i).len() <= 4));
        assert_eq!(
            adj.indices.len(),
            2 * (t.n_faces - t.boundary.triangles.len())
        );
        let b = m.boundary_mesh().unwrap().topology();
        assert!(b.is_closed() && b.is_manifold() && b.is_consistently_oriented());
        assert_eq!(
            b.euler_characteristic - 8,
            2,
            "8 interior vertices are unreferenced"
        );
    }

    #[test]
    fn repair_flips_inverted_and_reports() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let e = TetMesh::with_options(
            v.clone(),
            vec![[0, 2, 1, 3]],
            &BuildOptions::with_policy(Policy::Strict),
        )
        .unwrap_err();
        assert!(matches!(e, MeshError::Inverted { element: 0, .. }));
        let (m, info) = TetMesh::with_options(
            v.clone(),
            vec![[0, 1, 2, 3], [0, 2, 1, 3]],
            &BuildOptions::with_policy(Policy::Repair),
        )
        .unwrap();
        assert_eq!(info.flipped, vec![1]);
        assert_eq!(m.tets()[1], [0, 2, 3, 1]);
        assert!(m.signed_volumes()[1] > 0.0);
        let (_, info) =
            TetMesh::with_options(v, vec![[0, 2, 1, 3]], &BuildOptions::default()).unwrap();
        assert_eq!(info.inverted, vec![0]);
        assert!(info.flipped.is_empty());
    }

    #[test]
    fn flat_tet_is_degenerate() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ];
        let (_, info) =
            TetMesh::with_options(v, vec![[0, 1, 2, 3]], &BuildOptions::default()).unwrap();
        assert_eq!(info.degenerate, vec![0]);
    }

    #[test]
    fn inverted_tet_boundary_encloses_negative_volume() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let m = TetMesh::new(v, vec![[0, 2, 1, 3]]).unwrap();
        let t = m.topology();
        assert!((t.boundary.components[0].enclosed_volume + 1.0 / 6.0).abs() < 1e-15);
        assert!(!t.boundary.components[0].outer);
    }

    #[test]
    fn tet_faces_point_outward() {
        let x = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let c = [0.25, 0.25, 0.25];
        for f in TET_FACES {
            let (a, b, cc) = (&x[f[0]], &x[f[1]], &x[f[2]]);
            let n = cross(&sub(b, a), &sub(cc, a));
            assert!(dot(&n, &sub(a, &c)) > 0.0);
        }
    }
}
