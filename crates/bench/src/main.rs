//! `spdeshape-bench`: the benchmarks, apart from the user's binary. Each prints the figures
//! its goal asks for (docs/benchmarks.md); none is run by the tests, and this is the only
//! crate that times things.
use std::process::ExitCode;

use anyhow::Result;
use clap::{Parser, Subcommand};

mod cohort;
mod descriptors;
mod gm;
mod gp;
mod landmarks;
mod render;
mod spectrum;
mod subject;
mod thickness;

/// Benchmarks of spdeshape: times, memory and results of each part, for docs/benchmarks.md.
#[derive(Parser)]
#[command(name = "spdeshape-bench", version)]
struct Cli {
    #[command(subcommand)]
    what: BenchCommand,
}

/// What to benchmark.
#[derive(Subcommand)]
enum BenchCommand {
    /// SIWKS and the SIWKS distance map from a 50-pair spectrum (on --surface, or the cube),
    /// and heat-method geodesics on the Kuhn cube (setup, first and further sources).
    Descriptors(crate::descriptors::BenchDescriptorsArgs),
    /// Spectrum of the Kuhn cube (cells^3 cubes, 6 tets each) and of optional surfaces:
    /// assembly, ordering, factorization and eigensolve times, peak memory, max residual.
    Spectrum(crate::spectrum::BenchSpectrumArgs),
    /// PPD landmarks on a gray-matter tet mesh and on a 15k-vertex surface, with the time
    /// per step at 1, 100, 1000 and 5000 landmarks.
    Landmarks(crate::landmarks::BenchLandmarksArgs),
    /// Heat field and trajectories from every boundary vertex of a gray-matter mesh.
    Thickness(crate::thickness::BenchThicknessArgs),
    /// Gray-matter meshing of a pial/white pair (default: pycortex S1 left from
    /// scripts/fetch-data.sh): time of each stage, defects per round, counts.
    GmMesh(crate::gm::BenchGmArgs),
    /// Repeated 10-fold CV of linear SVM and AdaBoost on synthetic features (default 500
    /// subjects x 5,000 features, 10 repetitions).
    Classify(crate::cohort::BenchClassifyArgs),
    /// A simulated cohort (default 2 x 20 subjects from fsaverage5) through `cohort run` and
    /// `cohort classify`: per-subject and total times, the thesis's Tables 2-5 in form.
    Cohort(crate::cohort::BenchCohortArgs),
    /// A 1600x1200 picture of a surface (default pycortex S1's pial) and its viewer page:
    /// render and PNG times, page size, time to open in headless Chromium.
    Render(crate::render::BenchRenderArgs),
    /// A two-layer deep GP (GAC(10)+RBF, 64 inducing points) on 2,000 x 100 synthetic
    /// features: time per epoch and test accuracy (scripts/bench-gp-peers.sh runs GPyTorch
    /// on the same data).
    Gp(crate::gp::BenchGpArgs),
    /// NN + GP (PointNet++ and a GAC-GP layer by default) on 512-point clouds of a simulated
    /// collection of four real meshes with bent parts: time per epoch and test accuracy
    /// (`scripts/bench-gp-peers.sh --nngp` runs PyTorch and GPyTorch on the same clouds).
    Nngp(crate::gp::BenchNnGpArgs),
    /// The one-subject pipeline (default: pycortex S1 left at 120,000 faces, then at full
    /// resolution): seconds per stage (gm-mesh split into decimation, TetGen and the rest),
    /// total and peak memory; `--runs` for median and spread.
    Subject(crate::subject::BenchSubjectArgs),
    /// Vertex-wise group statistics: the GLM with 2 covariates and Freedman-Lane
    /// permutations with max-|t|, TFCE and cluster mass on smooth noise with a regional
    /// effect (default 40 subjects on a 40,962-vertex icosphere, 5,000 permutations);
    /// `--peer DIR` writes the data for scripts/bench-stats-peers.py (MNE-Python's TFCE).
    Stats(crate::cohort::BenchStatsArgs),
}

fn main() -> ExitCode {
    match run(Cli::parse().what) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// The `spdeshape` executable beside this one (cargo builds both into one folder).
fn spdeshape_exe() -> Result<std::path::PathBuf> {
    let me = std::env::current_exe()?;
    let exe = me.with_file_name(format!("spdeshape{}", std::env::consts::EXE_SUFFIX));
    anyhow::ensure!(
        exe.is_file(),
        "{} is missing: build the command-line tool too (cargo build --release -p spdeshape)",
        exe.display()
    );
    Ok(exe)
}

/// Runs one benchmark.
fn run(what: BenchCommand) -> Result<()> {
    match what {
        BenchCommand::Descriptors(a) => descriptors::bench(a),
        BenchCommand::Spectrum(a) => crate::spectrum::bench(a),
        BenchCommand::Landmarks(a) => crate::landmarks::bench(a),
        BenchCommand::Thickness(a) => crate::thickness::bench(a),
        BenchCommand::GmMesh(a) => crate::gm::bench(a),
        BenchCommand::Classify(a) => crate::cohort::bench_classify(a),
        BenchCommand::Cohort(a) => crate::cohort::bench_cohort(a),
        BenchCommand::Render(a) => crate::render::bench(a),
        BenchCommand::Gp(a) => crate::gp::bench(a),
        BenchCommand::Nngp(a) => crate::gp::bench_nngp(a),
        BenchCommand::Subject(a) => crate::subject::bench(a),
        BenchCommand::Stats(a) => crate::cohort::bench_stats(a),
    }
}
