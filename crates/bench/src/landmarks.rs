//! `spdeshape-bench landmarks`: PPD landmarks and the time per greedy step.
use anyhow::{bail, Context, Result};
use clap::Args;
use spdeshape_io::ReadOptions;
use spdeshape_landmarks::{build_kernel, greedy, GreedyParams, KernelSpec, Method};
use std::path::PathBuf;
use std::time::Instant;

/// Options of `spdeshape bench landmarks`.
#[derive(Args)]
pub struct BenchLandmarksArgs {
    /// The tet mesh (see bench thickness).
    #[arg(long, default_value = "bench-data/pycortex_S1/lh.gm.vtu")]
    mesh: PathBuf,
    /// The surface (CGAL's fandisk_large, 15,843 vertices, from scripts/fetch-data.sh).
    #[arg(long, default_value = "bench-data/cgal/fandisk_large.off")]
    surface: PathBuf,
    /// Landmarks on the tet mesh.
    #[arg(long, default_value_t = 5000)]
    n: usize,
    /// Landmarks on the surface.
    #[arg(long, default_value_t = 200)]
    surface_n: usize,
    /// Neighbours B on the tet mesh (the authors' autism tets: 200).
    #[arg(long, default_value_t = 200)]
    neighbours: usize,
    /// Drop tolerance of the Cholesky columns (see `landmarks --drop`).
    #[arg(long, default_value_t = 1e-9)]
    drop: f64,
}

/// `spdeshape bench landmarks`: PPD on a tet mesh and on a surface, with the time per step.
pub fn bench(a: BenchLandmarksArgs) -> Result<()> {
    for (path, count, bb) in [(&a.surface, a.surface_n, 50), (&a.mesh, a.n, a.neighbours)] {
        if !path.exists() {
            bail!(
                "{} does not exist; see docs/benchmarks.md to make it",
                path.display()
            );
        }
        let data = spdeshape_io::read(path, &ReadOptions::default())?.data;
        let shape = data
            .shape()
            .with_context(|| format!("{} holds no mesh", path.display()))?;
        let n = shape.vertices().len();
        let t = Instant::now();
        let k = build_kernel(
            shape,
            &KernelSpec::new(Method::Ppd).with_neighbours(Some(bb)),
        )?;
        let t_kernel = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let sel = greedy(
            k.kernel.as_ref(),
            &GreedyParams {
                count,
                keep_columns: true,
                drop: a.drop,
                ..Default::default()
            },
        )?;
        let t_sel = t.elapsed().as_secs_f64();
        println!(
            "{}: {n} points, PPD with B = {bb}: kernel (neighbours, T, W) {t_kernel:.2} s, {} landmarks in {t_sel:.3} s",
            path.display(),
            sel.landmarks.len()
        );
        let at = |i: usize| {
            // Mean over a window of steps around i (single steps are microseconds).
            let lo = i.saturating_sub(5).min(sel.step_seconds.len());
            let hi = (i + 5).min(sel.step_seconds.len());
            let w = &sel.step_seconds[lo..hi];
            w.iter().sum::<f64>() / w.len().max(1) as f64
        };
        for i in [1usize, 100, 1000, 5000] {
            if i <= sel.step_seconds.len() {
                println!("  step {i:>5}: {:8.1} µs", 1e6 * at(i - 1));
            }
        }
        let nnz = |r: std::ops::Range<usize>| {
            let c = &sel.columns[r.start.min(sel.columns.len())..r.end.min(sel.columns.len())];
            c.iter().map(|x| x.len()).sum::<usize>() as f64 / c.len().max(1) as f64
        };
        println!(
            "  entries per Cholesky column: {:.0} (first 100 landmarks), {:.0} (last 100)",
            nnz(0..100),
            nnz(sel.columns.len().saturating_sub(100)..sel.columns.len())
        );
    }
    Ok(())
}
