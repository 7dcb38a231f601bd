//! `spdeshape`: the command-line tool. Glue only: arguments are parsed here, the work is
//! done by the library crates (see ARCHITECTURE.md).
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use clap::{Args, Parser, Subcommand};
use spdeshape_io::{Data, Encoding, Format, ReadOptions, WriteOptions};
use spdeshape_mesh::{BuildOptions, Policy};

mod describe;
mod gm;
mod info;
mod lmk;
mod spectrum;
mod subject;
mod thick;

#[derive(Parser)]
#[command(
    name = "spdeshape",
    version,
    about = "Shape analysis by solving PDEs on triangle surfaces, tetrahedral volumes and point clouds"
)]
struct Cli {
    /// Print nothing but errors.
    #[arg(long, short, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Describe mesh, point-cloud or field files: counts, size, topology, defects, fields.
    Info {
        /// Files to describe.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// One JSON object per file (a JSON array), for machines.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        read: ReadArgs,
    },
    /// Convert between formats, keeping fields where the target format can hold them.
    Convert {
        /// Input file.
        input: PathBuf,
        /// Output file (written atomically: a temporary file, then a rename).
        output: PathBuf,
        #[command(flatten)]
        read: ReadArgs,
        /// Output format (default: from the output file name).
        #[arg(long, value_name = "FORMAT")]
        to: Option<String>,
        /// Text or binary output, for formats that have both.
        #[arg(long, value_enum, default_value = "default")]
        encoding: EncodingArg,
        /// Flip inverted tetrahedra before writing (each flip is reported).
        #[arg(long)]
        repair: bool,
    },
    /// The smallest Laplace-Beltrami eigenpairs K phi = lambda M phi of a triangle or tet mesh.
    ///
    /// Writes OUT.tsv (index, eigenvalue, residual) and OUT.npy (#V by k eigenvectors,
    /// M-orthonormal); with --fields, a mesh file with the eigenvectors as point data
    /// phi_00, phi_01, ...
    Spectrum {
        /// Mesh file.
        mesh: PathBuf,
        /// Number of eigenpairs (including lambda_0 = 0).
        #[arg(short, default_value_t = 50)]
        k: usize,
        /// Mass matrix: consistent, lumped, thesis-eq4.5, thesis-eq4.14 (the last two: tets only).
        #[arg(long, default_value = "consistent")]
        mass: String,
        /// Shift (negative); default -0.01 |Omega|^(-2/d).
        #[arg(long, allow_hyphen_values = true)]
        sigma: Option<f64>,
        /// Stiffness scale: 1 is the P1 constant; 0.5 reproduces the thesis's 1/12 (halves every eigenvalue).
        #[arg(long, default_value_t = 1.0)]
        stiffness_scale: f64,
        /// Output stem: OUT.tsv and OUT.npy.
        #[arg(short, long)]
        output: PathBuf,
        /// Also write the mesh with the eigenvectors as point data (any mesh format with fields, e.g. .vtu).
        #[arg(long)]
        fields: Option<PathBuf>,
    },
    /// Per-vertex descriptors: HKS, SIHKS, WKS, SIWKS (from the k smallest eigenpairs) and
    /// curvatures (of the surface, or of a tet mesh's boundary). Without a descriptor flag,
    /// all of them. OUT.vtu (or any mesh format with fields) gets the mesh with the fields;
    /// .npy/.tsv/.shape.gii get the fields only.
    Describe {
        /// Mesh file.
        mesh: PathBuf,
        /// Eigenpairs for the spectral descriptors.
        #[arg(short, default_value_t = 50)]
        k: usize,
        /// Heat kernel signature (100 log-spaced times).
        #[arg(long)]
        hks: bool,
        /// Scale-invariant HKS (6 DFT magnitudes).
        #[arg(long)]
        sihks: bool,
        /// Wave kernel signature.
        #[arg(long)]
        wks: bool,
        /// Scale-invariant WKS (the thesis's SIWKS, dimension-correct by default).
        #[arg(long)]
        siwks: bool,
        /// Gaussian, mean and principal curvatures.
        #[arg(long)]
        curvature: bool,
        /// SIWKS normalization: lambda (lambda_K^(-d/2)), volume (|Omega|) or thesis (1/lambda_K).
        #[arg(long, default_value = "lambda")]
        siwks_norm: String,
        /// Energies of WKS/SIWKS.
        #[arg(long, default_value_t = 100)]
        energies: usize,
        /// Times of HKS.
        #[arg(long, default_value_t = 100)]
        times: usize,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Geodesic distance from source vertices by the heat method (triangles or tets).
    Geodesic {
        /// Mesh file.
        mesh: PathBuf,
        /// Source vertex (0-based); repeat for several.
        #[arg(long = "source", required = true)]
        sources: Vec<usize>,
        /// Heat time factor m in t = m * (mean edge length)^2.
        #[arg(long, default_value_t = 1.0)]
        time_factor: f64,
        /// Heat-step boundary condition on meshes with boundary: neumann, or average (the
        /// mean of the Neumann and Dirichlet solutions, Crane et al.; more accurate near
        /// the boundary, one factorization more).
        #[arg(long, value_enum, default_value = "neumann")]
        boundary: BoundaryArg,
        /// Factorization precision: mixed (f32 factors, every solve refined to an f64
        /// componentwise backward error of 1e-14; faster set-up on solid meshes), double
        /// (f64 factors; cheaper per source), or auto (mixed where the factorization is
        /// dominated by large dense blocks, as on solid 3D meshes).
        #[arg(long, value_enum, default_value = "auto")]
        precision: PrecisionArg,
        /// Output file (mesh with a "distance" field, or .npy/.tsv/.shape.gii).
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Gray-matter tetrahedral mesh from a pial and a white surface: find and repair
    /// intersections, close the medial wall, tetrahedralize (TetGen; needs the `tetgen`
    /// build feature). Writes the mesh with point fields source_surface, source_vertex,
    /// boundary, moved, defects and tet fields region, face_labels, and a JSON report.
    GmMesh {
        /// Pial surface (FreeSurfer, GIFTI, any surface format).
        #[arg(long)]
        pial: PathBuf,
        /// White surface, vertex-corresponding to the pial one.
        #[arg(long)]
        white: PathBuf,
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
        /// Seconds TetGen may run before it is stopped.
        #[arg(long, default_value_t = 1800.0)]
        time_limit: f64,
        /// TetGen executable (default: `tetgen` on the PATH, or $SPDESHAPE_TETGEN).
        #[arg(long)]
        tetgen: Option<PathBuf>,
        /// Output tet mesh (.vtu keeps every field).
        #[arg(short, long)]
        output: PathBuf,
        /// JSON report (default: the output name with .json).
        #[arg(long)]
        report: Option<PathBuf>,
    },
    /// Cortical thickness on a gray-matter tet mesh (from gm-mesh) from the steady heat
    /// field (pial 1, white 0): streamlines (default), the thesis's edge walk, or the
    /// FreeSurfer-style closest-point baseline. A .gii, curv (lh.thickness), .npy or .tsv
    /// output gets one value per input-surface vertex (mean of its pial and white starts;
    /// 0 on the medial wall); a mesh output (.vtu) gets the mesh with point fields heat,
    /// thickness_METHOD and trajectory_end (where each trajectory reached the other
    /// surface) and tet fields heat_gradient and heat_flux.
    Thickness {
        /// Gray-matter tet mesh.
        mesh: PathBuf,
        /// streamline, edge-walk or closest-point.
        #[arg(long, default_value = "streamline")]
        method: String,
        /// Edge-walk score: drop (h_m - h_n, the thesis) or gradient ((h_m - h_n)/length).
        #[arg(long, default_value = "drop")]
        score: String,
        /// Start trajectories from both surfaces, or only pial or white.
        #[arg(long, default_value = "both")]
        from: String,
        /// Cap of the closest-point distances (FreeSurfer: 5 mm).
        #[arg(long, default_value_t = 5.0)]
        cap: f64,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
        /// Also write the mesh with the fields (with a per-vertex output).
        #[arg(long)]
        fields: Option<PathBuf>,
    },
    /// The tetrahedral heat-flow signature: the heat kernel between each pial vertex and
    /// the end of its trajectory on the white surface at 25 times t_s = t0 + s*dt,
    /// dt = dt_factor/lambda_max (SPEC 3.1). Writes #pairs by steps (.npy); --vector writes
    /// the first 2 principal axes (2 x steps values).
    Thfs {
        /// Gray-matter tet mesh.
        mesh: PathBuf,
        /// Eigenpairs (the constant one is skipped).
        #[arg(short, default_value_t = 50)]
        k: usize,
        /// Times.
        #[arg(long, default_value_t = 25)]
        steps: usize,
        /// First time t0.
        #[arg(long, default_value_t = 0.0)]
        t0: f64,
        /// dt = dt_factor / lambda_max (the thesis: 2/0.8 = 2.5).
        #[arg(long, default_value_t = 2.5)]
        dt_factor: f64,
        /// Trajectories: streamline or edge-walk.
        #[arg(long, default_value = "streamline")]
        method: String,
        /// Output (.npy or .tsv).
        #[arg(short, long)]
        output: PathBuf,
        /// The vector form (PCA axes) to this file too.
        #[arg(long)]
        vector: Option<PathBuf>,
    },
    /// Gaussian-process landmarks by maximal posterior variance (pivoted Cholesky) with a
    /// feature-map kernel K = Psi^T diag(w) Psi: ppd (periodic potential diffusion, SPEC 7),
    /// mgp (SIWKS distance map and heat-flow entropy; gray-matter tet meshes), hk and wgp
    /// (Gao et al.; wgp weighs by curvature, surfaces only), and the baselines sm, periodic,
    /// rbf, matern (feature-map mode), and saliency (mesh saliency, Lee et al. 2005: the
    /// most salient vertices, no update). Writes OUT.tsv (order, vertex, variance); --fields
    /// writes the mesh with saliency (posterior variance), prior_variance, landmark_order.
    Landmarks {
        /// Triangle mesh, tet mesh or point cloud.
        mesh: PathBuf,
        /// ppd, mgp, hk, wgp, sm, periodic, rbf, matern or saliency.
        #[arg(long, default_value = "ppd")]
        method: String,
        /// Landmarks to select.
        #[arg(short, default_value_t = 200)]
        n: usize,
        /// Euclidean neighbours B (default 50; hk 100, wgp 500).
        #[arg(long)]
        neighbours: Option<usize>,
        /// PPD variant: code (the authors' MICCAI 2020 code), thesis (Eq. 5.30 literal), physical.
        #[arg(long, default_value = "code")]
        ppd_variant: String,
        /// W of K = TWT: abs (row sums of |T|, PSD) or signed-mean (the code's).
        #[arg(long, default_value = "abs")]
        weight: String,
        /// Centre and scale to unit area/volume (default: yes for surfaces, no otherwise).
        #[arg(long)]
        normalize: Option<bool>,
        /// Baselines (sm, periodic, rbf, matern) evaluated directly, K_ij = k(r_ij) on the
        /// neighbour graph, instead of K = TWT (the diagonal is raised if truncation made it
        /// indefinite, and a note says by how much).
        #[arg(long)]
        direct: bool,
        /// Neighbourhoods are geodesic balls (heat method, run locally per vertex; radius the
        /// B-th Euclidean neighbour's) instead of Euclidean k-nearest neighbours.
        #[arg(long)]
        geodesic: bool,
        /// Drop new Cholesky entries below this fraction of the pivot. The default 1e-9
        /// keeps the dense greedy's order and variances (1e-10); 1e-4 keeps late steps
        /// nearly as fast as early ones (variances to about 1e-5 of the first in the tests).
        #[arg(long, default_value_t = 1e-9)]
        drop: f64,
        /// Output table (.tsv).
        #[arg(short, long)]
        output: PathBuf,
        /// Mesh with the saliency fields.
        #[arg(long)]
        fields: Option<PathBuf>,
    },
    /// The accumulated-curvature (AC) curve of each method's landmarks on a surface, with
    /// the greedy-by-curvature reference ("max"): AC_k = ln sum_{j<=k} (|z GC| + |z MC|)
    /// (SPEC 8.7). Writes a PNG plot and a TSV table (default: the PNG name with .tsv).
    Ac {
        /// Triangle mesh.
        mesh: PathBuf,
        /// Comma-separated methods: any of landmarks' methods, and saliency.
        #[arg(long, default_value = "ppd,wgp,hk,sm,periodic,saliency")]
        methods: String,
        /// Landmarks per method.
        #[arg(short, default_value_t = 200)]
        n: usize,
        /// Neighbours B of the GP kernels.
        #[arg(long)]
        neighbours: Option<usize>,
        /// PNG plot.
        #[arg(short, long)]
        output: PathBuf,
        /// TSV table.
        #[arg(long)]
        table: Option<PathBuf>,
    },
    /// The one-subject pipeline: gray-matter mesh, spectrum, heat field and thickness,
    /// tHFS, SIWKS and landmarks, all under OUTDIR, with summary.json (what ran, how long,
    /// every warning). A stage whose outputs exist with the same settings and inputs is not
    /// run again. Needs the tetgen build feature for the mesh stage.
    Subject {
        /// Pial surface.
        #[arg(long)]
        pial: PathBuf,
        /// White surface.
        #[arg(long)]
        white: PathBuf,
        /// Cortex mask (FreeSurfer .label or per-vertex file).
        #[arg(long)]
        mask: Option<PathBuf>,
        /// Decimate both surfaces to this many faces first.
        #[arg(long)]
        faces: Option<usize>,
        /// Maximum tet volume.
        #[arg(long, default_value_t = 0.8)]
        max_volume: f64,
        /// Eigenpairs.
        #[arg(short, default_value_t = 50)]
        k: usize,
        /// Landmarks.
        #[arg(long, default_value_t = 200)]
        landmarks: usize,
        /// Landmark method (see `landmarks`).
        #[arg(long, default_value = "ppd")]
        method: String,
        /// Landmark neighbours B.
        #[arg(long)]
        neighbours: Option<usize>,
        /// Output folder.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Benchmarks (not tests): print timings and figures.
    Bench {
        #[command(subcommand)]
        what: BenchCommand,
    },
    /// List the formats spdeshape reads and writes.
    Formats,
}

#[derive(Subcommand)]
enum BenchCommand {
    /// SIWKS and the SIWKS distance map from a 50-pair spectrum (on --surface, or the cube),
    /// and heat-method geodesics on the Kuhn cube (setup, first and further sources).
    Descriptors {
        /// Cubes per side of the Kuhn cube (52 gives 148,877 vertices).
        #[arg(long, default_value_t = 52)]
        cells: usize,
        /// Mesh for SIWKS and the distance map (default: the cube).
        #[arg(long)]
        surface: Option<PathBuf>,
        /// Eigenpairs.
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
        /// Geodesic factorization precision (see `geodesic --precision`).
        #[arg(long, value_enum, default_value = "auto")]
        precision: PrecisionArg,
        /// Only the geodesics (skip the spectrum, SIWKS and the distance map).
        #[arg(long)]
        geodesics_only: bool,
        /// Mesh for the geodesics (default: the cube).
        #[arg(long)]
        geodesic_mesh: Option<PathBuf>,
    },
    /// Spectrum of the Kuhn cube (cells^3 cubes, 6 tets each) and of optional surfaces:
    /// assembly, ordering, factorization and eigensolve times, peak memory, max residual.
    Spectrum {
        /// Cubes per side (52 gives 148,877 vertices and 843,648 tets).
        #[arg(long, default_value_t = 52)]
        cells: usize,
        /// Eigenpairs.
        #[arg(short, default_value_t = 50)]
        k: usize,
        /// Mesh files to run too (e.g. bench-data/pycortex_S1/pia_lh.gii).
        #[arg(long)]
        surface: Vec<PathBuf>,
        /// Skip the cube (run only the given surfaces).
        #[arg(long)]
        no_cube: bool,
        /// Also a unit ball: the Kuhn cube of BALL^3 cubes mapped radially onto it (36 gives
        /// 50,653 vertices, LaPy's ball had 48,269).
        #[arg(long)]
        ball: Option<usize>,
        /// Lanczos block size (0 = default).
        #[arg(long, default_value_t = 0)]
        block: usize,
        /// Lanczos basis size (default from k and the block).
        #[arg(long)]
        basis: Option<usize>,
        /// Convergence tolerance of the Lanczos iteration (default 1e-10).
        #[arg(long)]
        tol: Option<f64>,
    },
    /// PPD landmarks on a gray-matter tet mesh and on a 15k-vertex surface, with the time
    /// per step at 1, 100, 1000 and 5000 landmarks.
    Landmarks {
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
    },
    /// Heat field and trajectories from every boundary vertex of a gray-matter mesh.
    Thickness {
        /// The mesh (make it with gm-mesh from the fetched pycortex S1 surfaces).
        #[arg(long, default_value = "bench-data/pycortex_S1/lh.gm.vtu")]
        mesh: PathBuf,
    },
    /// Gray-matter meshing of a pial/white pair (default: pycortex S1 left from
    /// scripts/fetch-data.sh): time of each stage, defects per round, counts.
    GmMesh {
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
    },
}

#[derive(Args)]
struct ReadArgs {
    /// Input format (default: from the file name, else from its first bytes). One of:
    /// off obj ply stl vtk vtu mesh tetgen fs-surf fs-curv gifti xyz npy tsv.
    #[arg(long, value_name = "FORMAT")]
    from: Option<String>,
    /// STL: merge corners with identical coordinates into one vertex.
    #[arg(long)]
    weld: bool,
}

#[derive(Copy, Clone, clap::ValueEnum)]
enum PrecisionArg {
    Auto,
    Mixed,
    Double,
}

impl From<PrecisionArg> for spdeshape_descriptors::GeodesicPrecision {
    fn from(p: PrecisionArg) -> Self {
        match p {
            PrecisionArg::Auto => Self::Auto,
            PrecisionArg::Mixed => Self::Mixed,
            PrecisionArg::Double => Self::Double,
        }
    }
}

#[derive(Copy, Clone, clap::ValueEnum)]
enum BoundaryArg {
    Neumann,
    Average,
}

#[derive(Copy, Clone, clap::ValueEnum)]
enum EncodingArg {
    Default,
    Ascii,
    Binary,
    BigEndian,
}

fn parse_format(name: &Option<String>) -> Result<Option<Format>> {
    match name {
        None => Ok(None),
        Some(n) => match Format::from_name(n) {
            Some(f) => Ok(Some(f)),
            None => bail!(
                "unknown format \"{n}\"; use one of: {}",
                Format::names().collect::<Vec<_>>().join(", ")
            ),
        },
    }
}

fn read_options(r: &ReadArgs, policy: Policy) -> Result<ReadOptions> {
    Ok(ReadOptions {
        format: parse_format(&r.from)?,
        weld: r.weld,
        build: BuildOptions::with_policy(policy),
    })
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Info { files, json, read } => {
            let opts = read_options(&read, Policy::Report)?;
            let mut reports = Vec::new();
            for f in &files {
                let loaded = spdeshape_io::read(f, &opts)?;
                reports.push(info::Report::new(f, &loaded));
            }
            let stdout = std::io::stdout();
            let mut out = stdout.lock();
            if json {
                serde_json::to_writer_pretty(&mut out, &reports)?;
                writeln!(out)?;
            } else {
                for r in &reports {
                    r.print(&mut out)?;
                }
            }
        }
        Command::Convert {
            input,
            output,
            read,
            to,
            encoding,
            repair,
        } => {
            let opts = read_options(
                &read,
                if repair {
                    Policy::Repair
                } else {
                    Policy::Report
                },
            )?;
            let loaded = spdeshape_io::read(&input, &opts)?;
            let target = match parse_format(&to)? {
                Some(f) => f,
                None => Format::from_path(&output).with_context(|| {
                    format!(
                        "cannot tell the output format from \"{}\"; pass --to FORMAT",
                        output.display()
                    )
                })?,
            };
            let dropped = dropped_fields(&loaded.data, target);
            let wopts = WriteOptions {
                format: Some(target),
                encoding: match encoding {
                    EncodingArg::Default => Encoding::Default,
                    EncodingArg::Ascii => Encoding::Ascii,
                    EncodingArg::Binary => Encoding::Binary,
                    EncodingArg::BigEndian => Encoding::BinaryBigEndian,
                },
            };
            spdeshape_io::write(&output, &loaded.data, &wopts)?;
            if !cli.quiet {
                for n in &loaded.info.notes {
                    eprintln!("note: {}: {n}", input.display());
                }
                if !loaded.info.build.flipped.is_empty() {
                    eprintln!(
                        "note: flipped {} inverted tetrahedra",
                        loaded.info.build.flipped.len()
                    );
                }
                if !dropped.is_empty() {
                    eprintln!(
                        "warning: {} cannot hold the fields {}; they were not written",
                        target.name(),
                        dropped.join(", ")
                    );
                }
            }
        }
        Command::Spectrum {
            mesh,
            k,
            mass,
            sigma,
            stiffness_scale,
            output,
            fields,
        } => {
            spectrum::run(spectrum::SpectrumArgs {
                input: mesh,
                k,
                mass,
                sigma,
                stiffness_scale,
                output,
                fields,
                quiet: cli.quiet,
            })?;
        }
        Command::Describe {
            mesh,
            k,
            hks,
            sihks,
            wks,
            siwks,
            curvature,
            siwks_norm,
            energies,
            times,
            output,
        } => {
            describe::describe(describe::DescribeArgs {
                input: mesh,
                output,
                k,
                hks,
                sihks,
                wks,
                siwks,
                curvature,
                siwks_norm,
                energies,
                times,
                quiet: cli.quiet,
            })?;
        }
        Command::Geodesic {
            mesh,
            sources,
            time_factor,
            boundary,
            precision,
            output,
        } => {
            let params = spdeshape_descriptors::GeodesicParams {
                m: time_factor,
                boundary: match boundary {
                    BoundaryArg::Neumann => spdeshape_descriptors::HeatBoundary::Neumann,
                    BoundaryArg::Average => spdeshape_descriptors::HeatBoundary::Average,
                },
                precision: precision.into(),
            };
            describe::geodesic(&mesh, &sources, &params, &output)?;
        }
        Command::GmMesh {
            pial,
            white,
            mask,
            wall_tol,
            faces,
            max_volume,
            radius_edge,
            rounds,
            push,
            time_limit,
            tetgen,
            output,
            report,
        } => {
            gm::gm_mesh(gm::GmArgs {
                pial,
                white,
                mask,
                wall_tol,
                faces,
                max_volume,
                radius_edge,
                rounds,
                push,
                time_limit,
                tetgen,
                output,
                report,
                quiet: cli.quiet,
            })?;
        }
        Command::Bench {
            what:
                BenchCommand::Descriptors {
                    cells,
                    surface,
                    k,
                    energies,
                    knn,
                    sources,
                    precision,
                    geodesics_only,
                    geodesic_mesh,
                },
        } => {
            if !geodesics_only {
                describe::bench_siwks(cells, surface.as_deref(), k, energies, knn)?;
            }
            describe::bench_geodesics(cells, geodesic_mesh.as_deref(), sources, precision.into())?;
        }
        Command::Bench {
            what:
                BenchCommand::Spectrum {
                    cells,
                    k,
                    surface,
                    no_cube,
                    ball,
                    block,
                    basis,
                    tol,
                },
        } => {
            spectrum::bench(cells, k, &surface, no_cube, ball, block, basis, tol)?;
        }
        Command::Bench {
            what:
                BenchCommand::GmMesh {
                    pial,
                    white,
                    max_volume,
                    faces,
                },
        } => {
            gm::bench(&pial, &white, max_volume, faces)?;
        }
        Command::Thickness {
            mesh,
            method,
            score,
            from,
            cap,
            output,
            fields,
        } => {
            thick::thickness(thick::ThicknessArgs {
                mesh,
                method,
                score,
                from,
                cap,
                output,
                fields,
                quiet: cli.quiet,
            })?;
        }
        Command::Thfs {
            mesh,
            k,
            steps,
            t0,
            dt_factor,
            method,
            output,
            vector,
        } => {
            thick::thfs_cmd(thick::ThfsArgs {
                mesh,
                k,
                steps,
                t0,
                dt_factor,
                method,
                output,
                vector,
                quiet: cli.quiet,
            })?;
        }
        Command::Bench {
            what: BenchCommand::Thickness { mesh },
        } => {
            thick::bench(&mesh)?;
        }
        Command::Landmarks {
            mesh,
            method,
            n,
            neighbours,
            ppd_variant,
            weight,
            normalize,
            direct,
            geodesic,
            drop,
            output,
            fields,
        } => {
            lmk::landmarks(lmk::LandmarkArgs {
                mesh,
                method,
                count: n,
                neighbours,
                ppd_variant,
                weight,
                normalize,
                direct,
                geodesic,
                drop,
                output,
                fields,
                quiet: cli.quiet,
            })?;
        }
        Command::Bench {
            what:
                BenchCommand::Landmarks {
                    mesh,
                    surface,
                    n,
                    surface_n,
                    neighbours,
                    drop,
                },
        } => {
            lmk::bench(&mesh, &surface, n, surface_n, neighbours, drop)?;
        }
        Command::Ac {
            mesh,
            methods,
            n,
            neighbours,
            output,
            table,
        } => {
            lmk::ac(lmk::AcArgs {
                mesh,
                methods,
                count: n,
                neighbours,
                output,
                table,
                quiet: cli.quiet,
            })?;
        }
        Command::Subject {
            pial,
            white,
            mask,
            faces,
            max_volume,
            k,
            landmarks,
            method,
            neighbours,
            output,
        } => {
            subject::subject(subject::SubjectArgs {
                pial,
                white,
                mask,
                faces,
                max_volume,
                k,
                landmarks,
                method,
                neighbours,
                outdir: output,
                quiet: cli.quiet,
            })?;
        }
        Command::Formats => {
            println!("{}", FORMATS_TABLE);
        }
    }
    Ok(())
}

/// The fields a target format cannot store.
fn dropped_fields(data: &Data, target: Format) -> Vec<String> {
    let keeps_points = matches!(
        target,
        Format::Ply
            | Format::Vtk
            | Format::Vtu
            | Format::Gifti
            | Format::Tsv
            | Format::Npy
            | Format::FreeSurferCurv
    );
    let mut out = Vec::new();
    for f in data.point_fields() {
        let kept = keeps_points
            || (target == Format::Medit && f.name == "medit:ref")
            || (target == Format::TetGen && f.name.starts_with("tetgen:"))
            || (target == Format::Xyz && f.name == "normals");
        if !kept {
            out.push(format!("\"{}\"", f.name));
        }
    }
    out
}

const FORMATS_TABLE: &str = "\
name     extensions                              read  write  holds
off      .off                                    yes   yes    triangles, points
obj      .obj                                    yes   yes    triangles, points
ply      .ply                                    yes   yes    triangles, points, per-vertex/face scalars
stl      .stl                                    yes   yes    triangles
vtk      .vtk                                    yes   yes    triangles, tets, point/cell data
vtu      .vtu                                    yes   yes    triangles, tets, point/cell data
mesh     .mesh (MEDIT)                           yes   yes    triangles or tets, references
tetgen   .node .ele .face                        yes   yes    tets, markers, attributes
fs-surf  lh.pial lh.white .inflated .sphere ...  yes   yes    triangles, volume-geometry footer
fs-curv  lh.thickness lh.curv lh.sulc ...        yes   yes    one per-vertex scalar
gifti    .gii .surf.gii .shape.gii .gii.gz       yes   yes    triangles, per-vertex arrays
xyz      .xyz .pts                               yes   yes    points (+ normals)
npy      .npy                                    yes   yes    one per-vertex field
tsv      .tsv                                    yes   yes    per-vertex fields";

fn main() -> ExitCode {
    let cli = Cli::parse();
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
