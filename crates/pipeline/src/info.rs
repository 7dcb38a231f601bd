//! What a file holds, measured by the mesh crate: counts, size, topology and defects,
//! fields, metadata and the reader's notes (`spdeshape info`; Python `info`).
use std::path::Path;

use serde::Serialize;
use spdeshape_io::{Data, Loaded};
use spdeshape_mesh::Fields;

/// How many element ids to list for each kind of defect.
pub const LIST: usize = 10;

/// One field of a file: its size and range.
#[derive(Clone, Debug, Serialize)]
pub struct FieldInfo {
    /// Field name.
    pub name: String,
    /// Connected components.
    pub components: usize,
    /// Whether the values are integers (labels).
    pub integer: bool,
    /// Smallest finite value.
    pub min: Option<f64>,
    /// Largest finite value.
    pub max: Option<f64>,
}

/// The topology of a mesh and its defects (the fields that apply to its kind).
#[derive(Clone, Debug, Serialize, Default)]
pub struct Topology {
    /// Connected components.
    pub components: usize,
    /// Vertices no element uses.
    pub unreferenced_vertices: usize,
    /// V − E + F (surfaces) or V − E + F − T (tets).
    pub euler_characteristic: i64,
    /// Genus of a closed orientable surface.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub genus: Option<i64>,
    /// No boundary edge.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub closed: Option<bool>,
    /// Boundary half-edges.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boundary_edges: Option<usize>,
    /// Length of each boundary loop.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boundary_loops: Option<Vec<usize>>,
    /// Edges with more than two faces.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub non_manifold_edges: Option<usize>,
    /// Vertices whose faces are not one fan.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub non_manifold_vertices: Option<usize>,
    /// Every edge used once each way.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub consistently_oriented: Option<bool>,
    /// Edges used twice the same way.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inconsistent_edges: Option<usize>,
    /// Triangles of the tet boundary.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boundary_triangles: Option<usize>,
    /// Vertices on the tet boundary.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boundary_vertices: Option<usize>,
    /// Enclosed volume of each boundary piece (positive: outer, negative: cavity).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boundary_components: Option<Vec<f64>>,
    /// Faces with more than two tets.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub non_manifold_faces: Option<usize>,
    /// Faces used twice the same way.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inconsistent_faces: Option<usize>,
}

/// What a file holds, measured by the mesh crate (`spdeshape info`, Python `info`).
#[derive(Clone, Debug, Serialize)]
pub struct FileInfo {
    /// The file.
    pub file: String,
    /// Its format.
    pub format: String,
    /// What it holds (`Data::kind_name`).
    pub kind: &'static str,
    /// Vertices (rows for a fields file).
    pub vertices: usize,
    /// Triangles.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub triangles: Option<usize>,
    /// Tetrahedra.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tetrahedra: Option<usize>,
    /// `[min, max]` corners.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bounding_box: Option<[[f64; 3]; 2]>,
    /// Total area (surfaces).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub area: Option<f64>,
    /// Total volume (tets).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub volume: Option<f64>,
    /// Topology and defects.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub topology: Option<Topology>,
    /// Zero-area or zero-volume elements.
    pub degenerate_elements: usize,
    /// The first of them (ids).
    pub degenerate_first: Vec<usize>,
    /// Tets of negative volume.
    pub inverted_tetrahedra: usize,
    /// The first of them (ids).
    pub inverted_first: Vec<usize>,
    /// Per-vertex fields.
    pub point_fields: Vec<FieldInfo>,
    /// Per-element fields.
    pub element_fields: Vec<FieldInfo>,
    /// The file's metadata.
    pub metadata: std::collections::BTreeMap<String, String>,
    /// What the reader changed or noticed.
    pub notes: Vec<String>,
    /// With `--repair`: what it would change, one line per kind (nothing is written).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub repair: Option<Vec<String>>,
}

fn fields(f: &Fields) -> Vec<FieldInfo> {
    f.iter()
        .map(|x| {
            let v = x
                .values
                .as_slice()
                .iter()
                .copied()
                .filter(|v| v.is_finite());
            let (min, max) = v.fold((None, None), |(lo, hi): (Option<f64>, Option<f64>), y| {
                (
                    Some(lo.map_or(y, |l| l.min(y))),
                    Some(hi.map_or(y, |h| h.max(y))),
                )
            });
            FieldInfo {
                name: x.name.clone(),
                components: x.values.dim(),
                integer: x.integer,
                min,
                max,
            }
        })
        .collect()
}

impl FileInfo {
    /// The description of `loaded`, read from `path`.
    pub fn new(path: &Path, loaded: &Loaded) -> Self {
        let info = &loaded.info;
        let mut r = FileInfo {
            file: path.display().to_string(),
            format: info
                .format
                .map(|f| f.name().to_string())
                .unwrap_or_default(),
            kind: loaded.data.kind_name(),
            vertices: loaded.data.vertices().map(|v| v.len()).unwrap_or(0),
            triangles: None,
            tetrahedra: None,
            bounding_box: None,
            area: None,
            volume: None,
            topology: None,
            degenerate_elements: info.build.degenerate.len(),
            degenerate_first: info.build.degenerate.iter().take(LIST).copied().collect(),
            inverted_tetrahedra: info.build.inverted.len(),
            inverted_first: info.build.inverted.iter().take(LIST).copied().collect(),
            point_fields: fields(loaded.data.point_fields()),
            element_fields: Vec::new(),
            metadata: loaded.data.metadata().cloned().unwrap_or_default(),
            notes: info.notes.clone(),
            repair: None,
        };
        let bbox = |b: Option<spdeshape_mesh::BoundingBox>| b.map(|b| [b.min, b.max]);
        match &loaded.data {
            Data::Tri(m) => {
                let t = m.topology();
                r.triangles = Some(m.n_faces());
                r.bounding_box = bbox(m.bounding_box());
                r.area = Some(m.total_area());
                r.element_fields = fields(m.face_fields());
                r.topology = Some(Topology {
                    components: t.components.count,
                    unreferenced_vertices: t.components.unreferenced,
                    euler_characteristic: t.euler_characteristic,
                    genus: t.genus(),
                    closed: Some(t.is_closed()),
                    boundary_edges: Some(t.boundary_halfedges.len()),
                    boundary_loops: Some(t.boundary_loops.iter().map(|l| l.len()).collect()),
                    non_manifold_edges: Some(t.non_manifold_edges.len()),
                    non_manifold_vertices: Some(t.non_manifold_vertices.len()),
                    consistently_oriented: Some(t.is_consistently_oriented()),
                    inconsistent_edges: Some(t.inconsistent_edges.len()),
                    ..Default::default()
                });
            }
            Data::Tet(m) => {
                let t = m.topology();
                // Manifoldness of the boundary surface (pinched boundaries show up here).
                let b = spdeshape_mesh::TriMesh::new(
                    m.vertices().to_vec(),
                    t.boundary.triangles.clone(),
                )
                .map(|s| s.topology())
                .ok();
                r.tetrahedra = Some(m.n_tets());
                r.bounding_box = bbox(m.bounding_box());
                r.volume = Some(m.total_volume());
                r.element_fields = fields(m.cell_fields());
                r.topology = Some(Topology {
                    components: t.components.count,
                    unreferenced_vertices: t.components.unreferenced,
                    euler_characteristic: t.euler_characteristic,
                    boundary_loops: Some(
                        t.boundary_loops(m.n_vertices())
                            .iter()
                            .map(|l| l.len())
                            .collect(),
                    ),
                    non_manifold_edges: b.as_ref().map(|b| b.non_manifold_edges.len()),
                    non_manifold_vertices: b.as_ref().map(|b| b.non_manifold_vertices.len()),
                    boundary_triangles: Some(t.boundary.triangles.len()),
                    boundary_vertices: Some(t.boundary.vertices.len()),
                    boundary_components: Some(
                        t.boundary
                            .components
                            .iter()
                            .map(|c| c.enclosed_volume)
                            .collect(),
                    ),
                    non_manifold_faces: Some(t.non_manifold_faces.len()),
                    inconsistent_faces: Some(t.inconsistent_faces.len()),
                    ..Default::default()
                });
            }
            Data::Points(p) => r.bounding_box = bbox(p.bounding_box()),
            Data::Fields(f) => r.vertices = f.rows(),
        }
        r
    }
}
