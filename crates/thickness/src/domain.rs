use crate::ThicknessError;
use spdeshape_mesh::{vec3, Adjacency, FieldValues, TetMesh, TET_FACES};

/// The label of a vertex of a gray-matter mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Label {
    /// Not on the pial or white surface.
    Interior,
    /// On the pial (outer) surface: heat 1.
    Pial,
    /// On the white (inner) surface: heat 0.
    White,
}

/// A tet mesh between a pial and a white surface, with what tracing needs: labels,
/// tet-face neighbours, vertex-to-tet incidence and the mean edge length.
pub struct GrayMatter<'a> {
    /// The mesh.
    pub mesh: &'a TetMesh,
    /// Per vertex.
    pub labels: Vec<Label>,
    /// Per vertex, its index in the input surfaces (`source_vertex`), or -1.
    pub source: Vec<i64>,
    /// Vertex count of the input surfaces (metadata `spdeshape:input_vertices`, else one
    /// more than the largest `source_vertex`).
    pub input_vertices: usize,
    /// Per input-surface vertex, whether it is cortex (metadata `spdeshape:input_cortex`,
    /// the mask before decimation); `None` for meshes that do not say, where the input
    /// vertices with a copy in the mesh are taken as the cortex.
    pub input_cortex: Option<Vec<bool>>,
    /// Per tet, the tet across face `i` (opposite corner `i`, [`TET_FACES`] order), or
    /// `u32::MAX` on the boundary.
    pub neighbours: Vec<[u32; 4]>,
    /// Tets around each vertex.
    pub vertex_tets: Adjacency,
    /// Mean length of the mesh's edges, each edge once (`h̄`).
    pub mean_edge: f64,
    /// Tets with a pial and a white vertex (an edge straight across the gray matter, as in
    /// thin cortex meshed without interior points). Allowed: the heat problem is well
    /// posed with them; the count is for reports.
    pub bridging_tets: usize,
}

fn field<'m>(mesh: &'m TetMesh, name: &str) -> Option<&'m [f64]> {
    match &mesh.point_fields().get(name)?.values {
        FieldValues::Scalar(v) => Some(v),
        FieldValues::Vector { .. } => None,
    }
}

impl<'a> GrayMatter<'a> {
    /// Reads the labels from the point field `source_surface` (1 pial, 2 white, else
    /// interior), as `spdeshape gm-mesh` writes it; `source_vertex` when present.
    ///
    /// # Errors
    /// [`ThicknessError::Labels`] when the field is missing, or there are no pial or no
    /// white vertices. Tets that join the two surfaces directly are allowed and counted in
    /// [`GrayMatter::bridging_tets`].
    pub fn new(mesh: &'a TetMesh) -> Result<Self, ThicknessError> {
        let s = field(mesh, "source_surface").ok_or_else(|| {
            ThicknessError::Labels(
                "the tet mesh has no point field \"source_surface\" (1 pial, 2 white); make it with `spdeshape gm-mesh`, or add the field".into(),
            )
        })?;
        let labels = s
            .iter()
            .map(|&x| match x as i64 {
                1 => Label::Pial,
                2 => Label::White,
                _ => Label::Interior,
            })
            .collect();
        let source = field(mesh, "source_vertex")
            .map(|v| v.iter().map(|&x| x as i64).collect())
            .unwrap_or_else(|| vec![-1; mesh.n_vertices()]);
        let mut g = Self::with_labels(mesh, labels)?;
        g.source = source;
        g.input_vertices = mesh
            .metadata
            .get("spdeshape:input_vertices")
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| {
                g.source
                    .iter()
                    .copied()
                    .max()
                    .map_or(0, |m| (m + 1).max(0) as usize)
            });
        if let Some(text) = mesh.metadata.get("spdeshape:input_cortex") {
            g.input_cortex = Some(spdeshape_mesh::decode_ranges(text, g.input_vertices).map_err(|e| {
                ThicknessError::Labels(format!(
                    "the mesh's metadata spdeshape:input_cortex does not fit its {} input vertices: {e}; remake the mesh with `spdeshape gm-mesh`",
                    g.input_vertices
                ))
            })?);
        }
        Ok(g)
    }

    /// Uses the given labels (`#V`).
    ///
    /// # Errors
    /// [`ThicknessError::Labels`] for a wrong length or a side without vertices.
    pub fn with_labels(mesh: &'a TetMesh, labels: Vec<Label>) -> Result<Self, ThicknessError> {
        let n = mesh.n_vertices();
        if labels.len() != n {
            return Err(ThicknessError::Labels(format!(
                "{} labels for {n} vertices",
                labels.len()
            )));
        }
        for (side, name) in [(Label::Pial, "pial"), (Label::White, "white")] {
            if !labels.contains(&side) {
                return Err(ThicknessError::Labels(format!(
                    "no vertex is labelled {name}; the heat problem needs both surfaces"
                )));
            }
        }
        let tets = mesh.tets();
        let mut faces: Vec<([u32; 3], u32, u8)> = Vec::with_capacity(4 * tets.len());
        for (t, tet) in tets.iter().enumerate() {
            for (i, fc) in TET_FACES.iter().enumerate() {
                let mut k = [tet[fc[0]], tet[fc[1]], tet[fc[2]]];
                k.sort_unstable();
                faces.push((k, t as u32, i as u8));
            }
        }
        rayon::slice::ParallelSliceMut::par_sort_unstable(&mut faces[..]);
        let mut neighbours = vec![[u32::MAX; 4]; tets.len()];
        let mut i = 0;
        while i < faces.len() {
            if i + 1 < faces.len() && faces[i + 1].0 == faces[i].0 {
                let (a, b) = (faces[i], faces[i + 1]);
                neighbours[a.1 as usize][a.2 as usize] = b.1;
                neighbours[b.1 as usize][b.2 as usize] = a.1;
                i += 2;
            } else {
                i += 1;
            }
        }
        // The length scale h̄: the mean over the unique edges (counting an edge once per tet
        // would weight interior edges by their valence).
        let lengths = mesh.edge_lengths();
        let mean_edge = lengths.iter().sum::<f64>() / lengths.len().max(1) as f64;
        let bridging_tets = tets
            .iter()
            .filter(|t| {
                let has = |l: Label| t.iter().any(|&v| labels[v as usize] == l);
                has(Label::Pial) && has(Label::White)
            })
            .count();
        Ok(GrayMatter {
            mesh,
            labels,
            source: vec![-1; n],
            input_vertices: 0,
            input_cortex: None,
            neighbours,
            vertex_tets: mesh.vertex_tets(),
            mean_edge,
            bridging_tets,
        })
    }

    /// Per input-surface vertex (`input_vertices` values): the mean of the values given for
    /// the mesh vertices that come from it (its pial and its white copy), NaN values
    /// skipped; NaN where there is none (the medial wall, and input vertices that the
    /// decimation removed: [`GrayMatter::per_input_located`] gives those their value).
    pub fn per_input(&self, values: &[(u32, f64)]) -> Vec<f64> {
        let mut sum = vec![0.0; self.input_vertices];
        let mut count = vec![0u32; self.input_vertices];
        for &(v, x) in values {
            let s = self.source[v as usize];
            if s >= 0 && (s as usize) < self.input_vertices && x.is_finite() {
                sum[s as usize] += x;
                count[s as usize] += 1;
            }
        }
        sum.iter()
            .zip(&count)
            .map(|(&s, &c)| if c > 0 { s / c as f64 } else { f64::NAN })
            .collect()
    }

    /// Vertices with label `side`, ascending.
    pub fn vertices_of(&self, side: Label) -> Vec<usize> {
        (0..self.labels.len())
            .filter(|&v| self.labels[v] == side)
            .collect()
    }

    /// The label of a boundary face: the side when all three corners are on it, else
    /// `Interior` (a medial-band face joins the two sides).
    pub fn face_label(&self, t: usize, face: usize) -> Label {
        let tet = self.mesh.tets()[t];
        let l = TET_FACES[face].map(|c| self.labels[tet[c] as usize]);
        if l[0] == l[1] && l[1] == l[2] {
            l[0]
        } else {
            Label::Interior
        }
    }

    /// Barycentric coordinates of `x` in tet `t`.
    pub fn barycentric(&self, t: usize, x: &[f64; 3]) -> [f64; 4] {
        let tet = self.mesh.tets()[t];
        let v = self.mesh.vertices();
        let p = tet.map(|i| &v[i as usize]);
        let (a, b, c) = (
            vec3::sub(p[1], p[0]),
            vec3::sub(p[2], p[0]),
            vec3::sub(p[3], p[0]),
        );
        let r = vec3::sub(x, p[0]);
        let det = vec3::dot(&a, &vec3::cross(&b, &c));
        let l1 = vec3::dot(&r, &vec3::cross(&b, &c)) / det;
        let l2 = vec3::dot(&a, &vec3::cross(&r, &c)) / det;
        let l3 = vec3::dot(&a, &vec3::cross(&b, &r)) / det;
        [1.0 - l1 - l2 - l3, l1, l2, l3]
    }
}
