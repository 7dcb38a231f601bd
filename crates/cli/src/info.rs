//! The `info` report: what a file holds, measured by the mesh crate.
use std::io::Write;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use spdeshape_io::Data;
use spdeshape_mesh::Policy;
use spdeshape_pipeline::info::{FileInfo, LIST};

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
        default_value_t = spdeshape_mesh::repair::RepairOptions::default().weld_tolerance,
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
        let mut report = FileInfo::new(f, &loaded);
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

/// The printed form of a [`FileInfo`].
trait Print {
    fn print(&self, o: &mut impl Write) -> std::io::Result<()>;
}

impl Print for FileInfo {
    fn print(&self, o: &mut impl Write) -> std::io::Result<()> {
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
