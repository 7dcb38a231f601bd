//! The `info` report: what a file holds, measured by the mesh crate.
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;
use spdeshape_io::{Data, Loaded};
use spdeshape_mesh::{Fields, Policy};

use crate::args::{ReadArgs, RepairArgs};

/// Options of `spdeshape info`.
#[derive(Args)]
pub struct InfoArgs {
    /// Files to describe.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// One JSON object per file (a JSON array), for machines.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    read: ReadArgs,
    /// Also say what `--repair` would change in each mesh (nothing is written).
    #[arg(long)]
    repair: bool,
    /// With --repair: the weld distance as a fraction of the bounding-box diagonal.
    #[arg(
        long,
        value_name = "FRACTION",
        default_value_t = 1e-9,
        requires = "repair"
    )]
    weld_tolerance: f64,
}

/// `spdeshape info`: the report of each file on stdout.
pub fn run(a: InfoArgs) -> Result<()> {
    let opts = a.read.options(Policy::Report);
    let mut reports = Vec::new();
    for f in &a.files {
        let loaded = spdeshape_io::read(f, &opts)?;
        let mut report = Report::new(f, &loaded);
        if a.repair && matches!(loaded.data, Data::Tri(_) | Data::Tet(_)) {
            let repair = RepairArgs {
                repair: true,
                weld_tolerance: a.weld_tolerance,
            };
            let (_, done) = repair
                .apply(loaded.data)
                .with_context(|| f.display().to_string())?;
            report.repair = Some(done.summary());
        }
        reports.push(report);
    }
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    if a.json {
        serde_json::to_writer_pretty(&mut out, &reports)?;
        writeln!(out)?;
    } else {
        for r in &reports {
            r.print(&mut out)?;
        }
    }
    Ok(())
}

/// How many element ids to list for each kind of defect.
const LIST: usize = 10;

#[derive(Serialize)]
pub struct FieldInfo {
    name: String,
    components: usize,
    integer: bool,
    min: Option<f64>,
    max: Option<f64>,
}

#[derive(Serialize, Default)]
pub struct Topology {
    components: usize,
    unreferenced_vertices: usize,
    euler_characteristic: i64,
    #[serde(skip_serializing_if = "Option::is_none")]
    genus: Option<i64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    closed: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    boundary_edges: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    boundary_loops: Option<Vec<usize>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    non_manifold_edges: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    non_manifold_vertices: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    consistently_oriented: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    inconsistent_edges: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    boundary_triangles: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    boundary_vertices: Option<usize>,
    /// Enclosed volume of each boundary piece (positive: outer, negative: cavity).
    #[serde(skip_serializing_if = "Option::is_none")]
    boundary_components: Option<Vec<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    non_manifold_faces: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    inconsistent_faces: Option<usize>,
}

#[derive(Serialize)]
pub struct Report {
    file: String,
    format: String,
    kind: &'static str,
    vertices: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    triangles: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    tetrahedra: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    bounding_box: Option<[[f64; 3]; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    area: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    volume: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    topology: Option<Topology>,
    degenerate_elements: usize,
    degenerate_first: Vec<usize>,
    inverted_tetrahedra: usize,
    inverted_first: Vec<usize>,
    point_fields: Vec<FieldInfo>,
    element_fields: Vec<FieldInfo>,
    metadata: std::collections::BTreeMap<String, String>,
    notes: Vec<String>,
    /// With `--repair`: what it would change, one line per kind (nothing is written).
    #[serde(skip_serializing_if = "Option::is_none")]
    repair: Option<Vec<String>>,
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

impl Report {
    pub fn new(path: &Path, loaded: &Loaded) -> Self {
        let info = &loaded.info;
        let mut r = Report {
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

    pub fn print(&self, o: &mut impl Write) -> std::io::Result<()> {
        writeln!(o, "{}", self.file)?;
        writeln!(o, "  format        {}", self.format)?;
        writeln!(o, "  kind          {}", self.kind)?;
        let rows = if self.kind == "per-vertex fields" {
            "rows"
        } else {
            "vertices"
        };
        writeln!(o, "  {rows:<13} {}", self.vertices)?;
        if let Some(n) = self.triangles {
            writeln!(o, "  triangles     {n}")?;
        }
        if let Some(n) = self.tetrahedra {
            writeln!(o, "  tetrahedra    {n}")?;
        }
        if let Some([lo, hi]) = self.bounding_box {
            writeln!(
                o,
                "  bounding box  [{:.6}, {:.6}, {:.6}] .. [{:.6}, {:.6}, {:.6}]",
                lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]
            )?;
        }
        if let Some(a) = self.area {
            writeln!(o, "  area          {a:.10}")?;
        }
        if let Some(v) = self.volume {
            writeln!(o, "  volume        {v:.10}")?;
        }
        if let Some(t) = &self.topology {
            writeln!(o, "  components    {}", t.components)?;
            if t.unreferenced_vertices > 0 {
                writeln!(
                    o,
                    "  unreferenced  {} vertices used by no element",
                    t.unreferenced_vertices
                )?;
            }
            writeln!(o, "  euler         {}", t.euler_characteristic)?;
            if let Some(g) = t.genus {
                writeln!(o, "  genus         {g}")?;
            }
            if let Some(l) = &t.boundary_loops {
                if l.is_empty() {
                    writeln!(o, "  boundary      closed")?;
                } else {
                    let shown: Vec<String> = l.iter().take(LIST).map(|x| x.to_string()).collect();
                    let edges = t
                        .boundary_edges
                        .map(|e| format!("{e} edges, "))
                        .unwrap_or_default();
                    writeln!(
                        o,
                        "  boundary      {edges}{} loops (lengths {}{})",
                        l.len(),
                        shown.join(", "),
                        if l.len() > LIST { ", ..." } else { "" }
                    )?;
                }
            }
            if let (Some(e), Some(v)) = (t.non_manifold_edges, t.non_manifold_vertices) {
                writeln!(o, "  non-manifold  {e} edges, {v} vertices")?;
            }
            if let (Some(c), Some(e)) = (t.consistently_oriented, t.inconsistent_edges) {
                writeln!(
                    o,
                    "  orientation   {}",
                    if c {
                        "consistent".to_string()
                    } else {
                        format!("inconsistent ({e} edges)")
                    }
                )?;
            }
            if let (Some(bt), Some(bv)) = (t.boundary_triangles, t.boundary_vertices) {
                writeln!(o, "  boundary      {bt} triangles, {bv} vertices")?;
            }
            if let Some(c) = &t.boundary_components {
                let s: Vec<String> = c
                    .iter()
                    .take(LIST)
                    .map(|v| {
                        format!(
                            "{}{:.6}",
                            if *v > 0.0 { "outer " } else { "cavity " },
                            v.abs()
                        )
                    })
                    .collect();
                writeln!(o, "  surfaces      {} ({})", c.len(), s.join(", "))?;
            }
            if let (Some(n), Some(i)) = (t.non_manifold_faces, t.inconsistent_faces) {
                writeln!(
                    o,
                    "  faces         {n} shared by 3+ tets, {i} inconsistently oriented"
                )?;
            }
        }
        if self.degenerate_elements > 0 {
            writeln!(
                o,
                "  degenerate    {} elements (first: {:?})",
                self.degenerate_elements, self.degenerate_first
            )?;
        }
        if self.inverted_tetrahedra > 0 {
            writeln!(
                o,
                "  inverted      {} tetrahedra (first: {:?})",
                self.inverted_tetrahedra, self.inverted_first
            )?;
        }
        for (label, fs) in [
            ("point field", &self.point_fields),
            ("element field", &self.element_fields),
        ] {
            for f in fs {
                let range = match (f.min, f.max) {
                    (Some(a), Some(b)) => format!(" range [{a}, {b}]"),
                    _ => String::new(),
                };
                writeln!(
                    o,
                    "  {label:<13} {} ({} component{}{}){range}",
                    f.name,
                    f.components,
                    if f.components == 1 { "" } else { "s" },
                    if f.integer { ", integer" } else { "" }
                )?;
            }
        }
        for (k, v) in &self.metadata {
            let v: String = v.chars().take(80).collect();
            writeln!(o, "  metadata      {k} = {}", v.replace('\n', " | "))?;
        }
        for n in &self.notes {
            writeln!(o, "  note          {n}")?;
        }
        if let Some(r) = &self.repair {
            if r.is_empty() {
                writeln!(o, "  repair        nothing to repair")?;
            }
            for l in r {
                writeln!(o, "  repair        {l}")?;
            }
        }
        Ok(())
    }
}
