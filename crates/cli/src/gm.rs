//! `spdeshape gm-mesh` and `spdeshape bench gm-mesh`: options parsed into
//! [`spdeshape_pipeline::GmSettings`]; the work is `spdeshape_pipeline::gray_matter`.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::Result;
use clap::Args;
use indicatif::ProgressBar;
use spdeshape_meshgen::{CortexMask, GmParams, TetParams};
use spdeshape_pipeline::gm::{report_path, write_gray_matter};
use spdeshape_pipeline::{gray_matter, read_surface, GmSettings};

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
    #[arg(long, default_value_t = 0.8)]
    max_volume: f64,
    /// Radius-edge ratio bound of TetGen's quality refinement.
    #[arg(long, default_value_t = 1.2)]
    radius_edge: f64,
    /// Repair rounds.
    #[arg(long, default_value_t = 3)]
    rounds: usize,
    /// Distance a marked vertex moves along its normal per round (white in, pial out).
    #[arg(long, default_value_t = 0.5)]
    push: f64,
    /// Escalation rounds of each kind when the push rounds leave defects: capped Taubin
    /// smoothing of the faces still involved, then moving folds towards the other surface
    /// (0: none).
    #[arg(long, default_value_t = 8)]
    escalate: usize,
    /// The most a push round or a smoothing step moves a vertex from where it started (mm
    /// for FreeSurfer input; moving a fold towards the other surface may go further).
    #[arg(long, default_value_t = 2.0)]
    max_move: f64,
    /// Rounds of local remeshing when the moves leave defects: an edge of each smallest
    /// triangle still involved is collapsed on both surfaces (the vertices taken out are
    /// listed in the report), then the repair runs again (0: none).
    #[arg(long, default_value_t = 4)]
    remesh: usize,
    /// Seconds TetGen may run before it is stopped, its retries included.
    #[arg(long, default_value_t = 1800.0)]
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

/// Options of `spdeshape bench gm-mesh`.
#[derive(Args)]
pub struct BenchGmArgs {
    /// Pial surface.
    #[arg(long, default_value = "bench-data/pycortex_S1/pia_lh.gii")]
    pial: PathBuf,
    /// White surface.
    #[arg(long, default_value = "bench-data/pycortex_S1/wm_lh.gii")]
    white: PathBuf,
    /// Maximum tet volume.
    #[arg(long, default_value_t = 0.8)]
    max_volume: f64,
    /// Decimate to this many faces per surface first.
    #[arg(long)]
    faces: Option<usize>,
    /// The stress corpus instead: every hemisphere found (fsaverage5 left and right from
    /// tests/data, pycortex S1 left from bench-data at full resolution and at 120k faces)
    /// as it is and perturbed (jitter along the normals, folds pushed through each other,
    /// nearly coincident sheets, pial vertices moved past a neighbour); per case the
    /// rounds, escalation and remeshing steps, moves, time and success.
    #[arg(long)]
    corpus: bool,
    /// With --corpus: only the cases whose name contains this text.
    #[arg(long)]
    only: Option<String>,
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

/// `spdeshape bench gm-mesh`: one meshing run with each stage's time.
pub fn bench(a: BenchGmArgs) -> Result<()> {
    if a.corpus {
        return corpus(&a);
    }
    let (pial, white, max_volume, faces): (&Path, &Path, f64, Option<usize>) =
        (&a.pial, &a.white, a.max_volume, a.faces);
    let tet = GmSettings::default().tetgen()?;
    let t = std::time::Instant::now();
    let (p, w) = (read_surface(pial)?, read_surface(white)?);
    let read = t.elapsed().as_secs_f64();
    let params = GmParams {
        target_faces: faces,
        tet: TetParams {
            max_volume: (max_volume > 0.0).then_some(max_volume),
            ..TetParams::default()
        },
        ..GmParams::default()
    };
    let t = std::time::Instant::now();
    let (mesh, r) = spdeshape_meshgen::generate(
        &p,
        &w,
        &CortexMask::Auto { wall_tol: None },
        &params,
        &tet,
        &mut |_| {},
    )?;
    let total = t.elapsed().as_secs_f64();
    println!(
        "{} + {}: {} vertices, {} faces per surface; read in {read:.2} s",
        pial.display(),
        white.display(),
        r.input_vertices,
        r.input_faces
    );
    println!(
        "  medial wall {} vertices, {} band loops, {} cortex vertices left out",
        r.mask.medial, r.band_loops, r.dropped_cortex
    );
    for (i, round) in r.rounds.iter().enumerate() {
        println!(
            "  round {}: {} intersecting pairs (pial-pial {}, white-white {}, pial-white {}, band {}), moved {} pial and {} white vertices",
            i + 1,
            round.found.pairs,
            round.found.pial_pial,
            round.found.white_white,
            round.found.pial_white,
            round.found.band,
            round.pial_moved,
            round.white_moved
        );
    }
    println!(
        "  largest move: pial {:.3}, white {:.3}",
        r.pial_moved.1, r.white_moved.1
    );
    for (stage, s) in &r.seconds {
        println!("  {stage:<16} {s:8.2} s");
    }
    println!(
        "  total            {total:8.2} s: {} vertices ({} added), {} tets, volume {:.1}",
        mesh.n_vertices(),
        r.steiner_points,
        mesh.n_tets(),
        r.volume
    );
    Ok(())
}

/// The stress corpus's cases: (name, pial, white, decimate to, perturbation, seed).
type Case = (
    String,
    PathBuf,
    PathBuf,
    Option<usize>,
    Option<spdeshape_meshgen::stress::Perturbation>,
    u64,
);

fn corpus_cases(a: &BenchGmArgs) -> Vec<Case> {
    use spdeshape_meshgen::stress::{Perturbation, Surfaces};
    let mut bases: Vec<(String, PathBuf, PathBuf, Option<usize>)> = Vec::new();
    for side in ["left", "right"] {
        bases.push((
            format!("fsaverage5 {side}"),
            PathBuf::from(format!("tests/data/fsaverage5/pial_{side}.gii.gz")),
            PathBuf::from(format!("tests/data/fsaverage5/white_{side}.gii.gz")),
            None,
        ));
    }
    if a.pial.exists() && a.white.exists() {
        bases.push(("S1 left".into(), a.pial.clone(), a.white.clone(), None));
        bases.push((
            "S1 left 120k".into(),
            a.pial.clone(),
            a.white.clone(),
            Some(120_000),
        ));
        // The right hemisphere beside the default left one, when it is there.
        let right = |p: &Path| {
            let name = p.file_name()?.to_str()?.replace("_lh", "_rh");
            Some(p.with_file_name(name)).filter(|q| q.exists() && q.as_path() != p)
        };
        if let (Some(p), Some(w)) = (right(&a.pial), right(&a.white)) {
            bases.push(("S1 right".into(), p, w, None));
        }
    }
    let kinds: Vec<(&str, Option<Perturbation>)> = vec![
        ("as is", None),
        (
            "jitter pial 0.2-0.5",
            Some(Perturbation::Jitter {
                patches: 20,
                radius: 10.0,
                amplitude: (0.2, 0.5),
                surfaces: Surfaces::Pial,
            }),
        ),
        (
            "jitter both 0.2-0.5",
            Some(Perturbation::Jitter {
                patches: 20,
                radius: 10.0,
                amplitude: (0.2, 0.5),
                surfaces: Surfaces::Both,
            }),
        ),
        (
            "folds 2 mm",
            Some(Perturbation::Fold {
                patches: 10,
                radius: 8.0,
                height: 2.0,
            }),
        ),
        (
            "sheets 0.05 mm",
            Some(Perturbation::Sheets {
                patches: 10,
                radius: 8.0,
                gap: 0.05,
            }),
        ),
        (
            "spikes",
            Some(Perturbation::Spikes {
                count: 50,
                past: 0.6,
            }),
        ),
    ];
    let mut out = Vec::new();
    for (i, (b, p, w, f)) in bases.iter().enumerate() {
        for (k, (kind, pert)) in kinds.iter().enumerate() {
            // The seed depends on the case alone, not on which cases run (the first five
            // kinds keep the seeds they had before the spikes were added).
            let seed = if k < 5 {
                1000 + (i * 5 + k) as u64
            } else {
                2000 + (i * kinds.len() + k) as u64
            };
            out.push((
                format!("{b}, {kind}"),
                p.clone(),
                w.clone(),
                *f,
                pert.clone(),
                seed,
            ));
        }
    }
    match &a.only {
        Some(t) => out
            .into_iter()
            .filter(|c| c.0.contains(t.as_str()))
            .collect(),
        None => out,
    }
}

/// `bench gm-mesh --corpus`.
fn corpus(a: &BenchGmArgs) -> Result<()> {
    use spdeshape_meshgen::{stress, SurfacePair};
    let tet = GmSettings::default().tetgen()?;
    let params = GmParams {
        tet: TetParams {
            max_volume: (a.max_volume > 0.0).then_some(a.max_volume),
            ..TetParams::default()
        },
        repair: spdeshape_meshgen::RepairParams {
            count_near: true,
            ..Default::default()
        },
        ..GmParams::default()
    };
    let cases = corpus_cases(a);
    println!("{} cases; repair {:?}", cases.len(), params.repair);
    let (mut ok, mut all) = (0, 0);
    for (name, pial, white, faces, pert, seed) in &cases {
        all += 1;
        let (p, w) = (read_surface(pial)?, read_surface(white)?);
        let (p, w) = match pert {
            None => (p, w),
            Some(pert) => {
                let pair = SurfacePair::new(&p, &w)?;
                let cortex = pair.auto_cortex(pair.default_wall_tol());
                let q = stress::perturb(&pair, &cortex, pert, *seed);
                (
                    spdeshape_mesh::TriMesh::new(q.pial, q.faces.clone())?,
                    spdeshape_mesh::TriMesh::new(q.white, q.faces)?,
                )
            }
        };
        let params = GmParams {
            target_faces: *faces,
            ..params.clone()
        };
        let t = std::time::Instant::now();
        let res = spdeshape_meshgen::generate(
            &p,
            &w,
            &CortexMask::Auto { wall_tol: None },
            &params,
            &tet,
            &mut |_| {},
        );
        let secs = t.elapsed().as_secs_f64();
        match res {
            Ok((mesh, r)) => {
                ok += 1;
                let steps = |s| spdeshape_meshgen::repair::rounds_of(&r.rounds, s);
                let mv = |m: &spdeshape_meshgen::MoveStats| {
                    format!(
                        "{} moved, >0.5/1/2 mm {}/{}/{}, p99 {:.2}, max {:.2}",
                        m.moved, m.over[0], m.over[1], m.over[2], m.p99, m.max
                    )
                };
                let near = format!(
                    "{}: pial-pial {}, white-white {}, pial-white {}, band {}",
                    r.near_contacts.pairs,
                    r.near_contacts.pial_pial,
                    r.near_contacts.white_white,
                    r.near_contacts.pial_white,
                    r.near_contacts.band
                );
                println!(
                    "{name}: ok in {secs:.1} s; {} defects; rounds push {} smooth {} towards {} remesh {} ({} vertices out); near contacts {}; tetgen runs {}{}; pial {}; white {}; {} tets",
                    r.defects_initial.pairs,
                    steps(spdeshape_meshgen::Step::Push),
                    steps(spdeshape_meshgen::Step::Smooth),
                    steps(spdeshape_meshgen::Step::Towards),
                    steps(spdeshape_meshgen::Step::Remesh),
                    r.remeshed.len(),
                    near,
                    r.tet_attempts.len(),
                    if r.boundary_steiner_points > 0 {
                        format!(" ({} points added on the surface)", r.boundary_steiner_points)
                    } else {
                        String::new()
                    },
                    mv(&r.pial_moves),
                    mv(&r.white_moves),
                    mesh.n_tets()
                );
            }
            Err(e) => println!("{name}: FAILED in {secs:.1} s: {e}"),
        }
    }
    println!("{ok} of {all} cases meshed");
    Ok(())
}
