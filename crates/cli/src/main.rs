//! `spdeshape`: the command-line tool. Glue only: each command's options are a clap
//! `Args` struct in its module, which parses them into the library's settings and calls
//! the library crates (see ARCHITECTURE.md). This file only dispatches.
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};

#[macro_use]
mod args;
mod cohort;
mod convert;
mod describe;
mod gm;
mod gp;
mod info;
mod landmarks;
mod render;
mod shapes;
mod spectrum;
mod subject;
mod thickness;

/// Shape analysis by solving PDEs on triangle surfaces, tetrahedral volumes and point clouds.
#[derive(Parser)]
#[command(name = "spdeshape", version)]
pub struct Cli {
    /// Print nothing but errors.
    #[arg(long, short, global = true)]
    quiet: bool,
    /// Refuse, at once and with a clear error, any large allocation estimated above SIZE
    /// (a number of bytes with K, M, G or T, e.g. 8G); default: the memory the machine has
    /// available.
    #[arg(long, global = true, value_name = "SIZE")]
    max_memory: Option<String>,
    /// Print each memory estimate as it is checked.
    #[arg(long, global = true)]
    verbose: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Describe mesh, point-cloud or field files: counts, size, topology, defects, fields.
    Info(info::InfoArgs),
    /// Convert between formats, keeping fields where the target format can hold them.
    Convert(convert::ConvertArgs),
    /// The smallest Laplace-Beltrami eigenpairs K phi = lambda M phi of a triangle or tet mesh.
    ///
    /// Writes OUT.tsv (index, eigenvalue, residual), OUT.npy (#V by k eigenvectors,
    /// M-orthonormal) and OUT.json (the header: mass, stiffness scale, shift, mesh
    /// fingerprint); with --fields, a mesh file with the eigenvectors as point data
    /// phi_00, phi_01, ...
    Spectrum(spectrum::SpectrumArgs),
    /// Per-vertex descriptors: HKS, SIHKS, WKS, SIWKS (from the k smallest eigenpairs) and
    /// curvatures (of the surface, or of a tet mesh's boundary). Without a descriptor flag,
    /// all of them. OUT.vtu (or any mesh format with fields) gets the mesh with the fields;
    /// .npy/.tsv/.shape.gii get the fields only.
    Describe(describe::DescribeArgs),
    /// Geodesic distance from source vertices by the heat method (triangles or tets).
    Geodesic(describe::GeodesicArgs),
    /// Gray-matter tetrahedral mesh from a pial and a white surface: find and repair
    /// intersections, close the medial wall, tetrahedralize (runs the TetGen program,
    /// which must be installed). Writes the mesh with point fields source_surface,
    /// source_vertex, boundary, moved, defects and tet fields region, face_labels, and a
    /// JSON report.
    GmMesh(gm::GmMeshArgs),
    /// Cortical thickness on a gray-matter tet mesh (from gm-mesh) from the steady heat
    /// field (pial 1, white 0): streamlines (default), the thesis's edge walk, the Eulerian
    /// lengths of Yezzi and Prince, or the FreeSurfer-style closest-point baseline. A .gii, curv (lh.thickness), .npy or .tsv
    /// output gets one value per input-surface vertex (mean of its pial and white starts;
    /// vertices the decimation removed located on the mesh and interpolated, which needs
    /// --pial and --white; NaN on the medial wall); a mesh output (.vtu) gets the mesh with point fields heat,
    /// thickness, trajectory_end and trajectory_outcome and tet
    /// fields heat_gradient and heat_flux.
    Thickness(thickness::ThicknessArgs),
    /// The tetrahedral heat-flow signature: the heat kernel between each pial vertex and
    /// the end of its trajectory on the white surface at STEPS times t_s = t0 + s*dt,
    /// dt = dt_factor/lambda_max (docs/math.md). Writes #pairs by steps (.npy); --vector
    /// writes the first 2 principal axes (2 x steps values).
    Thfs(thickness::ThfsArgs),
    /// Gaussian-process landmarks by maximal posterior variance (pivoted Cholesky) with a
    /// feature-map kernel K = Psi^T diag(w) Psi: ppd (periodic potential diffusion), mgp
    /// (SIWKS distance map and heat-flow entropy; gray-matter tet meshes), hk and wgp (Gao
    /// et al.; wgp weighs by curvature, surfaces only), the baselines sm, periodic, rbf,
    /// matern, and saliency (mesh saliency, Lee et al. 2005: the most salient vertices, no
    /// update). Writes OUT.tsv (order, vertex, variance); --fields writes the mesh with
    /// saliency (posterior variance), prior_variance, landmark_order.
    Landmarks(landmarks::LandmarksArgs),
    /// The accumulated-curvature (AC) curve of each method's landmarks on a surface, with
    /// the greedy-by-curvature reference ("max"): AC_k = ln sum_{j<=k} (|z GC| + |z MC|).
    /// Writes a PNG plot and a TSV table (default: the PNG name with .tsv).
    Ac(landmarks::AcArgs),
    /// The one-subject pipeline: gray-matter mesh, spectrum, heat field and thickness,
    /// tHFS, SIWKS and landmarks, all under OUTDIR, with summary.json (what ran, how long,
    /// every warning). A stage whose outputs exist with the same settings and inputs is not
    /// run again. The mesh stage runs the TetGen program.
    Subject(subject::SubjectArgs),
    /// A PNG picture of a mesh coloured by a field, without a GPU or a display: a surface,
    /// the boundary of a tet mesh, or a tet mesh cut by a plane with the field on the
    /// section; a colour bar with the field's name, landmarks as spheres coloured by order
    /// (red first, yellow last). The same input gives the same bytes.
    Render(render::RenderArgs),
    /// One self-contained HTML file to look at a mesh in a browser (no network needed): its
    /// fields (selector, colour map, range), landmarks, a movable cutting plane for tet
    /// meshes, and picking (click a vertex: its index and values). three.js is bundled in.
    View(render::ViewArgs),
    /// Shape collections: run every shape of a manifest, classify every pair of labels.
    Shapes {
        #[command(subcommand)]
        what: shapes::ShapesCommand,
    },
    /// Cohorts: run every subject of a manifest, summarize, classify.
    Cohort {
        #[command(subcommand)]
        what: cohort::CohortCommand,
    },
    /// Gaussian processes on feature tables: deep GPs by doubly stochastic variational
    /// inference with GAC, RBF and Matérn layers (train, predict, cross-validate).
    Gp {
        #[command(subcommand)]
        what: gp::GpCommand,
    },
    /// Simulated data with a known answer.
    Simulate {
        #[command(subcommand)]
        what: cohort::SimulateCommand,
    },
    /// List the formats spdeshape reads and writes.
    Formats,
}

fn run(cli: Cli) -> Result<()> {
    let quiet = cli.quiet;
    use spdeshape_sparse::memory;
    if let Some(s) = &cli.max_memory {
        memory::set_limit(Some(memory::parse_size(s).context("--max-memory")?));
    }
    if cli.verbose {
        memory::set_observer(Some(Box::new(|e: &memory::Estimate<'_>| {
            eprintln!(
                "memory: {}: about {} (limit {} by {})",
                e.what,
                memory::human(e.bytes),
                e.limit.map_or("unknown".into(), memory::human),
                e.by
            );
        })));
    }
    match cli.command {
        Command::Info(a) => info::run(a),
        Command::Convert(a) => convert::run(a, quiet),
        Command::Spectrum(a) => spectrum::run(a, quiet),
        Command::Describe(a) => describe::run(a, quiet),
        Command::Geodesic(a) => describe::geodesic(a, quiet),
        Command::GmMesh(a) => gm::run(a, quiet),
        Command::Thickness(a) => thickness::thickness(a, quiet),
        Command::Thfs(a) => thickness::thfs_cmd(a, quiet),
        Command::Landmarks(a) => landmarks::landmarks(a, quiet),
        Command::Ac(a) => landmarks::ac(a, quiet),
        Command::Subject(a) => subject::run(a, quiet),
        Command::Render(a) => render::run(a, quiet),
        Command::View(a) => render::view(a, quiet),
        Command::Cohort { what } => cohort::run(what, quiet),
        Command::Shapes { what } => shapes::run(what, quiet),
        Command::Gp { what } => gp::run(what, quiet),
        Command::Simulate { what } => cohort::simulate(what, quiet),
        Command::Formats => {
            print!("{}", spdeshape_io::Format::table());
            Ok(())
        }
    }
}

/// A clap error as the one line every error is: the message, then the possible values or
/// tip clap adds, without the usage block.
pub(crate) fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let mut parts: Vec<String> = Vec::new();
    let mut in_usage = false;
    for l in text.lines().map(str::trim) {
        if l.is_empty() || l.starts_with("For more information") {
            in_usage = false;
            continue;
        }
        if l.starts_with("Usage:") {
            in_usage = true;
            continue;
        }
        if !in_usage {
            parts.push(l.trim_start_matches("error: ").to_string());
        }
    }
    format!("error: {}", parts.join("; "))
}

/// SIGINT, SIGTERM and SIGHUP end the process cleanly: every temporary file and folder is
/// removed and TetGen stopped ([`spdeshape_io::cleanup::interrupt`]); outputs are either
/// complete or absent; the exit status is 128 + the signal, with one line on stderr.
fn handle_signals() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(sig) = signals.forever().next() {
            let name = match sig {
                SIGINT => "SIGINT",
                SIGTERM => "SIGTERM",
                _ => "SIGHUP",
            };
            spdeshape_io::cleanup::interrupt(
                128 + sig,
                &format!("error: interrupted by {name}; no partial output was left"),
            );
        }
    });
}

fn main() -> ExitCode {
    handle_signals();
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                e.exit();
            }
            eprintln!("{}", one_line(&e));
            return ExitCode::FAILURE;
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // A closed pipe (`spdeshape info x | head`) is not an error.
            if let Some(io) = e.downcast_ref::<std::io::Error>() {
                if io.kind() == std::io::ErrorKind::BrokenPipe {
                    return ExitCode::SUCCESS;
                }
            }
            let msg = format!("{e:#}").replace('\n', " ");
            eprintln!("error: {msg}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod docs {
    //! docs/cli.md is generated from the clap definitions; this test fails when the
    //! checked-in file is stale. Regenerate with
    //! `SPDESHAPE_UPDATE_DOCS=1 cargo test -p spdeshape docs`.
    use super::Cli;

    #[test]
    fn cli_reference_is_current() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/cli.md");
        let body = clap_markdown::help_markdown::<Cli>();
        let want = format!(
            "<!-- Generated from the clap definitions by `SPDESHAPE_UPDATE_DOCS=1 cargo test -p spdeshape docs`; do not edit. -->\n\n{body}"
        );
        if std::env::var_os("SPDESHAPE_UPDATE_DOCS").is_some() {
            std::fs::write(path, &want).unwrap();
        }
        let have = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            have == want,
            "docs/cli.md is stale: run `SPDESHAPE_UPDATE_DOCS=1 cargo test -p spdeshape docs` and commit it"
        );
    }

    #[test]
    fn formats_reference_is_current() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/formats.md");
        let have = std::fs::read_to_string(path).unwrap_or_default();
        let table = spdeshape_io::Format::table();
        let begin = "<!-- formats table: generated from spdeshape_io::Format -->\n";
        let end = "<!-- end of formats table -->";
        if std::env::var_os("SPDESHAPE_UPDATE_DOCS").is_some() {
            if let (Some(a), Some(b)) = (have.find(begin), have.find(end)) {
                let new = format!("{}{begin}{table}{}", &have[..a], &have[b..]);
                std::fs::write(path, new).unwrap();
            }
        }
        let have = std::fs::read_to_string(path).unwrap_or_default();
        assert!(
            have.contains(&format!("{begin}{table}{end}")),
            "docs/formats.md's table is stale: run `SPDESHAPE_UPDATE_DOCS=1 cargo test -p spdeshape docs` and commit it"
        );
    }
}
