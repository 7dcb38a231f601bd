//! `spdeshape gm-mesh`: the gray-matter tet mesh of a pial and a white surface.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::{bail, Context, Result};
use indicatif::ProgressBar;
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_meshgen::{CortexMask, GmParams, RepairParams, TetParams, Tetrahedralizer};

/// Options of `spdeshape gm-mesh`.
pub struct GmArgs {
    pub pial: PathBuf,
    pub white: PathBuf,
    pub mask: Option<PathBuf>,
    pub wall_tol: Option<f64>,
    pub faces: Option<usize>,
    pub max_volume: f64,
    pub radius_edge: f64,
    pub rounds: usize,
    pub push: f64,
    pub time_limit: f64,
    pub tetgen: Option<PathBuf>,
    pub output: PathBuf,
    pub report: Option<PathBuf>,
    pub quiet: bool,
}

fn surface(path: &Path) -> Result<spdeshape_mesh::TriMesh> {
    match spdeshape_io::read(path, &ReadOptions::default())?.data {
        Data::Tri(m) => Ok(m),
        other => bail!(
            "{}: expected a triangle surface, found a {}",
            path.display(),
            other.kind_name()
        ),
    }
}

/// The cortex mask from a FreeSurfer label (the vertices listed are cortex) or from any
/// per-vertex file (non-zero is cortex).
fn mask(path: &Path, n: usize) -> Result<CortexMask> {
    let name = path.display().to_string();
    let is_label = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("label"));
    let m = if is_label {
        let ids = spdeshape_io::read_label(path)?;
        let mut m = vec![false; n];
        for (i, &v) in ids.iter().enumerate() {
            if v as usize >= n {
                bail!(
                    "{name}: entry {} names vertex {v}, but the surfaces have {n} vertices; is the label of this subject and hemisphere?",
                    i + 1
                );
            }
            m[v as usize] = true;
        }
        m
    } else {
        let data = spdeshape_io::read(path, &ReadOptions::default())?.data;
        let f = data
            .point_fields()
            .iter()
            .next()
            .with_context(|| format!("{name} holds no per-vertex values to use as a mask"))?;
        let vals = f.values.as_slice();
        if f.values.rows() != n || f.values.dim() != 1 {
            bail!(
                "{name}: the mask has {} rows of {} values; it needs one value for each of the {n} vertices",
                f.values.rows(),
                f.values.dim()
            );
        }
        vals.iter().map(|&x| x != 0.0).collect()
    };
    Ok(CortexMask::Given(m, name))
}

#[cfg(feature = "tetgen")]
fn tetrahedralizer(program: Option<PathBuf>) -> Result<Box<dyn Tetrahedralizer>> {
    let mut t = spdeshape_tetgen::TetgenExe::default();
    if let Some(p) = program {
        t.program = p;
    }
    Ok(Box::new(t))
}

#[cfg(not(feature = "tetgen"))]
fn tetrahedralizer(_program: Option<PathBuf>) -> Result<Box<dyn Tetrahedralizer>> {
    bail!(
        "this spdeshape was built without TetGen; rebuild with `cargo build --release --features tetgen` (TetGen is AGPL-3.0, so that binary is too), or mesh elsewhere and pass the tet mesh (VTU, MEDIT, TetGen files) to the other commands"
    )
}

/// The report path: `--report`, or the output with its extension replaced by `.json`.
fn report_path(a: &GmArgs) -> PathBuf {
    a.report.clone().unwrap_or_else(|| {
        let name = a
            .output
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let stem = name.split('.').next().unwrap_or("gm").to_string();
        let stem = if name.split('.').count() > 2 {
            // lh.gm.vtu -> lh.gm.json
            name.rsplit_once('.')
                .map(|(s, _)| s.to_string())
                .unwrap_or(stem)
        } else {
            stem
        };
        a.output.with_file_name(format!("{stem}.json"))
    })
}

pub fn gm_mesh(a: GmArgs) -> Result<()> {
    let tet = tetrahedralizer(a.tetgen.clone())?;
    let pial = surface(&a.pial)?;
    let white = surface(&a.white)?;
    let cortex = match &a.mask {
        Some(p) => mask(p, pial.n_vertices())?,
        None => CortexMask::Auto {
            wall_tol: a.wall_tol,
        },
    };
    let params = GmParams {
        target_faces: a.faces,
        repair: RepairParams {
            rounds: a.rounds,
            push: a.push,
            ..RepairParams::default()
        },
        tet: TetParams {
            radius_edge: a.radius_edge,
            max_volume: (a.max_volume > 0.0).then_some(a.max_volume),
            preserve_boundary: true,
            time_limit: a.time_limit,
        },
    };
    if !(a.push.is_finite() && a.push >= 0.0) {
        bail!("--push must be a finite distance >= 0, got {}", a.push);
    }
    let pb = if a.quiet || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        ProgressBar::hidden()
    } else {
        let pb = ProgressBar::new_spinner();
        pb.enable_steady_tick(Duration::from_millis(120));
        pb
    };
    let res =
        spdeshape_meshgen::generate(&pial, &white, &cortex, &params, tet.as_ref(), &mut |s| {
            pb.set_message(s.to_string())
        });
    pb.finish_and_clear();
    let (mesh, report) = res.with_context(|| {
        format!(
            "gray-matter mesh of {} and {}",
            a.pial.display(),
            a.white.display()
        )
    })?;
    let json = serde_json::to_vec_pretty(&report)?;
    let rpath = report_path(&a);
    spdeshape_io::write(&a.output, &Data::Tet(mesh), &WriteOptions::default())?;
    spdeshape_io::write_bytes(&rpath, &json)?;
    if !a.quiet {
        println!(
            "{}: {} vertices ({} added inside), {} tets, volume {:.6}; {} repair rounds, {} pial and {} white vertices moved; report {}",
            a.output.display(),
            report.vertices,
            report.steiner_points,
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
pub fn bench(pial: &Path, white: &Path, max_volume: f64, faces: Option<usize>) -> Result<()> {
    let tet = tetrahedralizer(None)?;
    let t = std::time::Instant::now();
    let (p, w) = (surface(pial)?, surface(white)?);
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
        tet.as_ref(),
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
