//! `spdeshape gm-mesh` and `spdeshape bench gm-mesh`: options parsed into
//! [`spdeshape_pipeline::GmSettings`]; the work is `spdeshape_pipeline::gray_matter`.

use std::path::PathBuf;
use std::time::Duration;

use anyhow::Result;
use clap::Args;
use indicatif::ProgressBar;
use spdeshape_pipeline::gm::{report_path, write_gray_matter};
use spdeshape_pipeline::{gray_matter, GmSettings};

/// A pial and a white surface (`gm-mesh`, `subject`).
#[derive(Args)]
pub struct SurfacePair {
    /// Pial surface (FreeSurfer, GIFTI, any surface format).
    #[arg(long)]
    pub pial: PathBuf,
    /// White surface, vertex-corresponding to the pial one.
    #[arg(long)]
    pub white: PathBuf,
}

/// Options of `spdeshape gm-mesh`.
#[derive(Args)]
pub struct GmMeshArgs {
    #[command(flatten)]
    surfaces: SurfacePair,
    #[command(flatten)]
    mesh: GmOptions,
    /// Output tet mesh (.vtu keeps every field).
    #[arg(short, long)]
    output: PathBuf,
    /// JSON report (default: the output name with .json).
    #[arg(long)]
    report: Option<PathBuf>,
}

/// The meshing options `gm-mesh` and `subject` share.
#[derive(Args)]
pub struct GmOptions {
    /// Cortex mask: a FreeSurfer .label (listed vertices are cortex) or a per-vertex
    /// file (non-zero is cortex). Default: vertices where pial and white coincide are
    /// the medial wall.
    #[arg(long)]
    mask: Option<PathBuf>,
    /// Distance at or below which pial and white count as coinciding (default 0.25
    /// times the mean pial edge length; groups under a tenth of the largest stay cortex).
    #[arg(long)]
    wall_tol: Option<f64>,
    /// Decimate both surfaces to this many faces each first (the thesis: 120000).
    #[arg(long)]
    faces: Option<usize>,
    /// Maximum tet volume (mm^3 for FreeSurfer input); 0 for no bound.
    #[arg(long, default_value_t = spdeshape_pipeline::GmSettings::default().max_volume.unwrap_or(0.0))]
    max_volume: f64,
    /// Radius-edge ratio bound of TetGen's quality refinement.
    #[arg(long, default_value_t = spdeshape_pipeline::GmSettings::default().radius_edge)]
    radius_edge: f64,
    /// Repair rounds.
    #[arg(long, default_value_t = spdeshape_pipeline::GmSettings::default().rounds)]
    rounds: usize,
    /// Distance a marked vertex moves along its normal per round (white in, pial out).
    #[arg(long, default_value_t = spdeshape_pipeline::GmSettings::default().push)]
    push: f64,
    /// Escalation rounds of each kind when the push rounds leave defects: capped Taubin
    /// smoothing of the faces still involved, then moving folds towards the other surface
    /// (0: none).
    #[arg(long, default_value_t = spdeshape_pipeline::GmSettings::default().escalate)]
    escalate: usize,
    /// The most a push round or a smoothing step moves a vertex from where it started (mm
    /// for FreeSurfer input; moving a fold towards the other surface may go further).
    #[arg(long, default_value_t = spdeshape_pipeline::GmSettings::default().max_move)]
    max_move: f64,
    /// Rounds of local remeshing when the moves leave defects: an edge of each smallest
    /// triangle still involved is collapsed on both surfaces (the vertices taken out are
    /// listed in the report), then the repair runs again (0: none).
    #[arg(long, default_value_t = spdeshape_pipeline::GmSettings::default().remesh)]
    remesh: usize,
    /// Seconds TetGen may run before it is stopped, its retries included.
    #[arg(long, default_value_t = spdeshape_pipeline::GmSettings::default().time_limit)]
    time_limit: f64,
    /// TetGen executable (default: $SPDESHAPE_TETGEN, else `tetgen` on the PATH; Debian:
    /// `apt-get install tetgen`).
    #[arg(long)]
    tetgen: Option<PathBuf>,
}

impl GmOptions {
    /// The pipeline's settings.
    pub fn settings(&self) -> GmSettings {
        GmSettings {
            mask: self.mask.clone(),
            wall_tol: self.wall_tol,
            faces: self.faces,
            max_volume: (self.max_volume > 0.0).then_some(self.max_volume),
            radius_edge: self.radius_edge,
            rounds: self.rounds,
            push: self.push,
            escalate: self.escalate,
            max_move: self.max_move,
            remesh: self.remesh,
            time_limit: self.time_limit,
            tetgen: self.tetgen.clone(),
        }
    }
}

/// `spdeshape gm-mesh`.
pub fn run(a: GmMeshArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let settings = a.mesh.settings();
    let pb = if quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        ProgressBar::hidden()
    } else {
        let pb = ProgressBar::new_spinner();
        pb.enable_steady_tick(Duration::from_millis(120));
        pb
    };
    let res = gray_matter(&a.surfaces.pial, &a.surfaces.white, &settings, &mut |s| {
        pb.set_message(s.to_string())
    });
    pb.finish_and_clear();
    let (mesh, report) = res?;
    let rpath = a.report.clone().unwrap_or_else(|| report_path(&a.output));
    write_gray_matter(mesh, &report, &a.output, &rpath)?;
    if !quiet {
        println!(
            "{}: {} vertices ({} added, {} of them on the surface), {} tets, volume {:.6}; {} repair rounds, {} pial and {} white vertices moved; report {}",
            a.output.display(),
            report.vertices,
            report.steiner_points,
            report.boundary_steiner_points,
            report.tets,
            report.volume,
            report.rounds.len(),
            report.pial_moved.0,
            report.white_moved.0,
            rpath.display()
        );
        for w in &report.warnings {
            eprintln!("warning: {w}");
        }
    }
    Ok(())
}
