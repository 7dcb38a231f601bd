//! `spdeshape-bench descriptors`: SIWKS, the distance map and heat-method geodesics.
use anyhow::Result;
use clap::Args;
use spdeshape_descriptors::{siwks, siwks_distance_map, SiwksNorm, WksParams};
use spdeshape_fem::FemParams;
use spdeshape_io::{Data, ReadOptions};
use spdeshape_mesh::shapes;
use spdeshape_spectrum::{eigenpairs, EigenRequest};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Options of `spdeshape bench descriptors`.
#[derive(Args)]
pub struct BenchDescriptorsArgs {
    /// Cubes per side of the Kuhn cube (52 gives 148,877 vertices).
    #[arg(long, default_value_t = 52)]
    cells: usize,
    /// Mesh for SIWKS and the distance map (default: the cube).
    #[arg(long)]
    surface: Option<PathBuf>,
    /// Non-null eigenpairs.
    #[arg(short, default_value_t = 50)]
    k: usize,
    /// SIWKS energies.
    #[arg(long, default_value_t = 100)]
    energies: usize,
    /// Neighbours of the distance map.
    #[arg(long, default_value_t = 20)]
    knn: usize,
    /// Further geodesic sources to time.
    #[arg(long, default_value_t = 5)]
    sources: usize,
    /// Geodesic factorization precision (see `geodesic --precision`): auto, mixed, double.
    #[arg(long, default_value_t = spdeshape_descriptors::GeodesicPrecision::Auto)]
    precision: spdeshape_descriptors::GeodesicPrecision,
    /// Only the geodesics (skip the spectrum, SIWKS and the distance map).
    #[arg(long)]
    geodesics_only: bool,
    /// Mesh for the geodesics (default: the cube).
    #[arg(long)]
    geodesic_mesh: Option<PathBuf>,
}

/// `spdeshape bench descriptors`.
pub fn bench(a: BenchDescriptorsArgs) -> Result<()> {
    if !a.geodesics_only {
        bench_siwks(a.cells, a.surface.as_deref(), a.k, a.energies, a.knn)?;
    }
    bench_geodesics(a.cells, a.geodesic_mesh.as_deref(), a.sources, a.precision)
}

/// The mesh at `path` with its name, or the `cells`³ Kuhn cube (benchmarks).
fn mesh_or_cube(path: Option<&Path>, cells: usize) -> Result<(String, Data)> {
    Ok(match path {
        Some(p) => (
            p.display().to_string(),
            spdeshape_io::read(p, &ReadOptions::default())?.data,
        ),
        None => (
            format!("the Kuhn cube {cells}^3"),
            Data::Tet(shapes::kuhn_box([cells; 3], [1.0; 3])),
        ),
    })
}

/// `spdeshape bench descriptors`, first part: SIWKS and the distance map on a surface (or
/// the cube's vertices) from a `k`-pair spectrum.
fn bench_siwks(
    cells: usize,
    surface: Option<&Path>,
    k: usize,
    energies: usize,
    knn: usize,
) -> Result<()> {
    let (name, data) = mesh_or_cube(surface, cells)?;
    let ops = spdeshape_pipeline::operators(&data, &name, &FemParams::default())?;
    let t = Instant::now();
    let (spec, _) = eigenpairs(&ops, &EigenRequest::beyond_null(k), &mut |_, _| {})?;
    let t_spec = t.elapsed().as_secs_f64();
    let pts = data.vertices().unwrap_or(&[]).to_vec();
    println!(
        "{name}: {} vertices, spectrum of {k} pairs in {t_spec:.2} s (not counted below)",
        pts.len()
    );
    let t = Instant::now();
    let w = siwks(
        &spec,
        ops.info.dim,
        ops.info.measure,
        SiwksNorm::LambdaPow,
        &WksParams {
            n_energies: energies,
            ..Default::default()
        },
    )?;
    println!(
        "  SIWKS, {energies} energies      {:.3} s",
        t.elapsed().as_secs_f64()
    );
    let t = Instant::now();
    let s = siwks_distance_map(&pts, &w, knn)?;
    println!(
        "  distance map, k = {knn}      {:.3} s   ({} non-zeros)",
        t.elapsed().as_secs_f64(),
        s.val().len()
    );
    Ok(())
}

/// `spdeshape bench descriptors`, second part: heat-method geodesics on the Kuhn cube.
fn bench_geodesics(
    cells: usize,
    mesh: Option<&Path>,
    sources: usize,
    precision: spdeshape_descriptors::GeodesicPrecision,
) -> Result<()> {
    let (name, data) = mesh_or_cube(mesh, cells)?;
    let params = spdeshape_descriptors::GeodesicParams {
        precision,
        ..Default::default()
    };
    let t = Instant::now();
    let g = spdeshape_pipeline::heat_geodesics(&data, &name, &params)?;
    let setup = t.elapsed().as_secs_f64();
    let n = data.vertices().map_or(0, <[_]>::len);
    let t = Instant::now();
    let (_, info) = g.distance_with_info(&[0])?;
    let first = t.elapsed().as_secs_f64();
    let [fh, _] = g.factor_infos();
    println!(
        "  heat geodesics on {name} ({n} vertices), {precision:?} precision: factors in {:?}",
        fh.precision
    );
    println!("    assembly + factorizations {setup:.3} s");
    let [fh, fp] = g.factor_infos();
    println!(
        "      {:.3e} multiply-adds per factorization, {:.0} per factor entry (auto picks f32 from {})",
        fh.flops,
        fh.flops / fh.nnz_l as f64,
        spdeshape_descriptors::MIXED_MIN_DENSITY
    );
    println!(
        "      ordering {:.3} s, symbolic {:.3} s, numeric heat {:.3} s and Poisson {:.3} s side by side, nnz(L) {}",
        fh.ordering_seconds, fh.symbolic_seconds, fh.numeric_seconds, fp.numeric_seconds, fh.nnz_l
    );
    println!(
        "    first source              {first:.3} s   (setup + first: {:.3} s)",
        setup + first
    );
    let show = |name: &str, r: &spdeshape_sparse::RefineInfo| {
        println!(
            "      {name}: {} factor applications, componentwise backward error {:.1e}{}",
            r.solves,
            r.backward_error,
            if r.fell_back {
                ", fell back to f64"
            } else {
                ""
            }
        );
    };
    show("heat step   ", &info.heat);
    show("Poisson step", &info.poisson);
    let t = Instant::now();
    for s in 1..=sources {
        let _ = g.distance(&[(s * 7919) % n])?;
    }
    println!(
        "    each further source       {:.3} s   (mean of {sources}; f64 fallbacks {:?})",
        t.elapsed().as_secs_f64() / sources.max(1) as f64,
        g.fallbacks()
    );
    if let Some(mib) = spdeshape_sparse::memory::peak_mib() {
        println!("    peak memory               {:.2} GB", mib / 1024.0);
    }
    Ok(())
}
