//! `spdeshape-bench thickness`: the heat field and every trajectory.
use anyhow::{bail, Result};
use clap::Args;
use spdeshape_thickness::trace::{trace_all, Method, Outcome, Score};
use spdeshape_thickness::{heat_field, GrayMatter, Label};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Options of `spdeshape bench thickness`.
#[derive(Args)]
pub struct BenchThicknessArgs {
    /// The mesh (make it with gm-mesh from the fetched pycortex S1 surfaces).
    #[arg(long, default_value = "bench-data/pycortex_S1/lh.gm.vtu")]
    mesh: PathBuf,
}

/// `spdeshape bench thickness`: heat solve and trajectories from every boundary vertex.
pub fn bench(a: BenchThicknessArgs) -> Result<()> {
    let mesh_path: &Path = &a.mesh;
    if !mesh_path.exists() {
        bail!(
            "{} does not exist; make it first: spdeshape gm-mesh --pial bench-data/pycortex_S1/pia_lh.gii --white bench-data/pycortex_S1/wm_lh.gii -o {}",
            mesh_path.display(),
            mesh_path.display()
        );
    }
    let t = Instant::now();
    let mesh = spdeshape_pipeline::read_tet(mesh_path)?;
    println!(
        "{}: {} vertices, {} tets (read in {:.2} s)",
        mesh_path.display(),
        mesh.n_vertices(),
        mesh.n_tets(),
        t.elapsed().as_secs_f64()
    );
    let t0 = Instant::now();
    let gm = GrayMatter::new(&mesh)?;
    let t_setup = t0.elapsed().as_secs_f64();
    let t = Instant::now();
    let heat = heat_field(&gm)?;
    let t_heat = t.elapsed().as_secs_f64();
    println!("  neighbours and labels  {t_setup:7.2} s");
    println!(
        "  heat field             {t_heat:7.2} s  (assemble K {:.2} s, restrict and factor K_II {:.2} s, solve and gradients {:.2} s)",
        heat.assemble_seconds, heat.factor_seconds, heat.solve_seconds
    );
    let mut traj = 0.0;
    for (side, name) in [(Label::Pial, "pial"), (Label::White, "white")] {
        for (m, mname) in [
            (Method::Streamline, "streamline"),
            (Method::EdgeWalk(Score::Drop), "edge walk"),
        ] {
            let t = Instant::now();
            let tr = trace_all(&gm, &heat, side, m);
            let s = t.elapsed().as_secs_f64();
            if m == Method::Streamline {
                traj += s;
            }
            let fb = tr.iter().filter(|t| t.outcome == Outcome::Fallback).count();
            let fail = tr.iter().filter(|t| t.outcome == Outcome::Failed).count();
            let mean = tr
                .iter()
                .map(|t| t.length)
                .filter(|x| x.is_finite())
                .sum::<f64>()
                / tr.len().max(1) as f64;
            println!(
                "  {mname:<10} from {name:<5} {s:7.2} s  ({} starts, mean {mean:.3}, {fb} fallbacks, {fail} failed)",
                tr.len()
            );
        }
    }
    println!(
        "  heat + streamlines from all boundary vertices: {:.2} s",
        t_setup + t_heat + traj
    );
    Ok(())
}
