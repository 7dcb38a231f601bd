//! `spdeshape spectrum` and `spdeshape bench spectrum`.
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use spdeshape_fem::{assemble_tet, assemble_tri, FemOperators, FemParams, MassKind};
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_mesh::{shapes, Field, TetMesh};
use spdeshape_spectrum::{
    eigenpairs_beyond_null, write_spectrum, EigenInfo, EigenParams, Spectrum, SpectrumHeader,
};

use crate::args::{FemArgs, RepairArgs};

/// The `k` smallest non-null eigenpairs (with the null ones before them) with the default
/// solver settings, a progress bar on a terminal.
pub fn eigenpairs_with_progress(ops: &FemOperators, k: usize, quiet: bool) -> Result<Spectrum> {
    let pb = progress_bar(quiet, k as u64, "eigenpairs");
    let (spec, _) = eigenpairs_beyond_null(ops, k, &EigenParams::default(), &mut |done, _| {
        pb.set_position(done as u64)
    })?;
    pb.finish_and_clear();
    Ok(spec)
}

/// Progress bar on a terminal, nothing when piped or quiet.
pub fn progress_bar(quiet: bool, len: u64, msg: &str) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(len);
    pb.set_style(
        ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    pb.set_message(msg.to_string());
    pb
}

/// Assembles the operators of a triangle or tet mesh.
pub fn operators(data: &Data, params: &FemParams) -> Result<FemOperators> {
    Ok(match data {
        Data::Tri(m) => assemble_tri(m, params)?,
        Data::Tet(m) => assemble_tet(m, params)?,
        other => bail!(
            "the spectrum needs a triangle or tetrahedral mesh, but the file holds a {}",
            other.kind_name()
        ),
    })
}

/// Options of `spdeshape spectrum`.
#[derive(Args)]
pub struct SpectrumArgs {
    /// Mesh file.
    #[arg(value_name = "MESH")]
    input: PathBuf,
    #[command(flatten)]
    repair: RepairArgs,
    /// Non-null eigenpairs; the null ones (lambda = 0, one per connected component) are
    /// written before them.
    #[arg(short, default_value_t = 50)]
    k: usize,
    #[command(flatten)]
    fem: FemArgs,
    /// Shift (negative); default -0.01 |Omega|^(-2/d).
    #[arg(long, allow_hyphen_values = true)]
    sigma: Option<f64>,
    /// Output base name: OUT.tsv, OUT.npy and OUT.json.
    #[arg(short, long)]
    output: PathBuf,
    /// Also write the mesh with the eigenvectors as point data (any mesh format with fields, e.g. .vtu).
    #[arg(long)]
    fields: Option<PathBuf>,
    /// Certify that no eigenvalue was missed: count the eigenvalues below a shift between
    /// lambda_k and lambda_(k+1) by Sylvester's law of inertia (one LDL^T factorization)
    /// and find any missed pairs; recorded in OUT.json.
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set)]
    certify: bool,
}

/// Options of `spdeshape bench spectrum`.
#[derive(Args)]
pub struct BenchSpectrumArgs {
    /// Cubes per side (52 gives 148,877 vertices and 843,648 tets).
    #[arg(long, default_value_t = 52)]
    cells: usize,
    /// Non-null eigenpairs.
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
    /// The inertia certificate (as `spectrum --certify`).
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set)]
    certify: bool,
}

/// `spdeshape spectrum`.
pub fn run(a: SpectrumArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    if let Some(f) = &a.fields {
        crate::args::output_dir_exists(f)?;
    }
    let fem = a.fem.params();
    let mass: MassKind = fem.mass;
    let mut loaded = spdeshape_io::read(&a.input, &ReadOptions::default())?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let ops = operators(&loaded.data, &fem).with_context(|| format!("{}", a.input.display()))?;
    let pb = progress_bar(quiet, a.k as u64, "eigenpairs");
    let params = EigenParams {
        sigma: a.sigma,
        certify: a.certify,
        ..Default::default()
    };
    let (spec, info) = eigenpairs_beyond_null(&ops, a.k, &params, &mut |done, _| {
        pb.set_position(done as u64)
    })
    .with_context(|| format!("{}", a.input.display()))?;
    pb.finish_and_clear();
    let base = spdeshape_spectrum::store::base_of(&a.output);
    let mesh = loaded.data.mesh().context("checked by operators()")?;
    let header = SpectrumHeader::new(mesh, &fem, &spec, &info);
    write_spectrum(&base, &spec, &info.residuals, &header)?;
    if let Some(f) = &a.fields {
        let mut data = loaded.data.clone();
        let fields = match &mut data {
            Data::Tri(m) => m.point_fields_mut(),
            Data::Tet(m) => m.point_fields_mut(),
            _ => unreachable!("checked by operators()"),
        };
        let width = format!("{}", a.k.saturating_sub(1)).len();
        for j in 0..spec.values.len() {
            let col: Vec<f64> = (0..spec.vectors.nrows())
                .map(|i| spec.vectors[(i, j)])
                .collect();
            fields.insert(Field::scalar(format!("phi_{j:0width$}"), col))?;
        }
        spdeshape_io::write(f, &data, &WriteOptions::default())?;
    }
    if !quiet {
        // After the solve, so that a failure stays one line.
        if ops.info.degenerate_elements > 0 {
            eprintln!(
                "warning: {} degenerate elements were skipped (first: {:?}); --repair drops them",
                ops.info.degenerate_elements, ops.info.first_degenerate
            );
        }
        eprintln!(
            "{} non-null eigenpairs of {} ({} mass) and {} null one(s): first non-null lambda = {:.6e}, max residual {:.1e}, {} zero eigenvalue(s){}",
            spec.values.len() - info.zero_eigenvalues.min(spec.values.len()),
            a.input.display(),
            mass.name(),
            info.zero_eigenvalues,
            spec.values.get(info.zero_eigenvalues).copied().unwrap_or(f64::NAN),
            info.max_residual,
            info.zero_eigenvalues,
            if info.zero_eigenvalues > 1 { " (the mesh has that many connected components)" } else { "" }
        );
        if let Some(line) = certificate_line(&info) {
            eprintln!("{line}");
        }
    }
    repaired.write(&a.output, quiet)
}

/// One line on the inertia certificates of a solve, `None` when none was made.
pub fn certificate_line(info: &EigenInfo) -> Option<String> {
    let c = &info.certificates;
    if c.is_empty() {
        return None;
    }
    let (count, computed): (usize, usize) = c
        .iter()
        .fold((0, 0), |(a, b), x| (a + x.count, b + x.computed));
    let recovered: usize = c.iter().map(|x| x.recovered).sum();
    let seconds: f64 = c.iter().map(|x| x.seconds).sum();
    let shift = if c.len() == 1 {
        format!("below sigma' = {:.6e}", c[0].shift)
    } else {
        format!("below each of {} components' shifts", c.len())
    };
    Some(format!(
        "certificate: {count} eigenvalues {shift} by Sylvester's law of inertia, {computed} computed there{}{} ({seconds:.2} s)",
        if c.iter().all(|x| x.holds()) { ": none missed" } else { ": SOME MISSED" },
        if recovered > 0 { format!("; {recovered} pair(s) the first iteration had missed were recovered") } else { String::new() }
    ))
}

/// Peak resident memory of this process (Linux `VmHWM`), in MiB.
pub fn peak_mib() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// What this machine can do, measured when `bench spectrum` starts: the read bandwidth of
/// all cores summing a 512 MiB array (best of 3) and the `f64` matrix-product rate of
/// faer on 2048 × 2048 (best of 2). The eigensolve's parts are compared with them.
struct Limits {
    /// Bytes per second.
    bandwidth: f64,
    /// Floating-point operations per second.
    flops: f64,
}

impl Limits {
    fn measure() -> Limits {
        let n = 1usize << 26;
        let data: Vec<f64> = (0..n).map(|i| (i % 7) as f64).collect();
        let threads = std::thread::available_parallelism().map_or(1, |t| t.get());
        let mut best = f64::INFINITY;
        let mut sink = 0.0;
        for _ in 0..3 {
            let t = Instant::now();
            let parts: Vec<f64> = std::thread::scope(|s| {
                let handles: Vec<_> = data
                    .chunks(n.div_ceil(threads))
                    .map(|c| s.spawn(move || c.iter().sum::<f64>()))
                    .collect();
                handles
                    .into_iter()
                    .map(|h| h.join().unwrap_or(0.0))
                    .collect()
            });
            best = best.min(t.elapsed().as_secs_f64());
            sink += parts.iter().sum::<f64>();
        }
        let bandwidth = (n * 8) as f64 / best;
        let m = 2048;
        let a = faer::Mat::<f64>::from_fn(m, m, |i, j| ((i * 31 + j * 17) % 13) as f64);
        let mut c = faer::Mat::<f64>::zeros(m, m);
        let mut best_mm = f64::INFINITY;
        for _ in 0..2 {
            let t = Instant::now();
            faer::linalg::matmul::matmul(
                c.as_mut(),
                faer::Accum::Replace,
                a.as_ref(),
                a.as_ref(),
                1.0,
                faer::Par::rayon(0),
            );
            best_mm = best_mm.min(t.elapsed().as_secs_f64());
        }
        sink += c[(0, 0)];
        std::hint::black_box(sink);
        Limits {
            bandwidth,
            flops: 2.0 * (m as f64).powi(3) / best_mm,
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn report(
    name: &str,
    n: usize,
    elements: usize,
    assembly: f64,
    k: usize,
    info: &EigenInfo,
    total: f64,
    values: &[f64],
    limits: &Limits,
) {
    println!("{name}");
    println!("  vertices            {n}");
    println!("  elements            {elements}");
    println!(
        "  eigenpairs          {k} (method {}, block {}, basis {})",
        info.method, info.block, info.basis
    );
    println!("  assembly            {assembly:.3} s");
    println!(
        "  ordering (METIS)    {:.3} s",
        info.factor.ordering_seconds
    );
    println!(
        "  symbolic            {:.3} s",
        info.factor.symbolic_seconds
    );
    println!(
        "  factorization       {:.3} s   nnz(L) = {}",
        info.factor.numeric_seconds, info.factor.nnz_l
    );
    println!(
        "  eigensolve          {:.3} s   ({} restarts, {} block applications, {} vector solves)",
        info.eigensolve_seconds, info.restarts, info.block_applications, info.solves
    );
    println!(
        "    of which solves   {:.3} s, reorthogonalization {:.3} s, in-block QR {:.3} s, Rayleigh-Ritz and restarts {:.3} s, residuals {:.3} s ({} pass(es))",
        info.apply_seconds,
        info.orthogonalize_seconds,
        info.qr_seconds,
        info.ritz_seconds,
        info.finish_seconds,
        info.passes
    );
    // What bounds the two largest parts: the solves stream the factor (forward and
    // backward, 8 bytes an entry) once per block; the reorthogonalization's products
    // stream the basis and do 4 n c b flops a pass.
    let gb = 1e9;
    let moved = 2.0 * 8.0 * info.factor.nnz_l as f64 * info.block_applications as f64;
    if info.apply_seconds > 0.0 {
        println!(
            "  solves vs memory    {:.1} GB of factor in {:.3} s = {:.1} GB/s; the machine reads {:.1} GB/s: bound {:.3} s ({:.0}% of it reached)",
            moved / gb,
            info.apply_seconds,
            moved / gb / info.apply_seconds,
            limits.bandwidth / gb,
            moved / limits.bandwidth,
            100.0 * moved / limits.bandwidth / info.apply_seconds
        );
    }
    if info.orthogonalize_seconds > 0.0 {
        let bound = (info.orthogonalize_flops / limits.flops)
            .max(info.orthogonalize_bytes / limits.bandwidth);
        println!(
            "  reorth. vs machine  {:.1} GFlop and {:.1} GB of basis in {:.3} s = {:.1} GFlop/s; the machine does {:.1} GFlop/s: bound {:.3} s ({:.0}% of it reached)",
            info.orthogonalize_flops / gb,
            info.orthogonalize_bytes / gb,
            info.orthogonalize_seconds,
            info.orthogonalize_flops / gb / info.orthogonalize_seconds,
            limits.flops / gb,
            bound,
            100.0 * bound / info.orthogonalize_seconds
        );
    }
    println!("  total (wall)        {total:.3} s");
    println!("  max residual        {:.2e}", info.max_residual);
    println!("  M-orthonormality    {:.2e}", info.orthonormality_error);
    if let Some(c) = info.certificates.first() {
        println!(
            "  certificate         {:.3} s   {} eigenvalues below {:.6e}, {} computed{} ({:.0}% of the total)",
            c.seconds,
            c.count,
            c.shift,
            c.computed,
            if c.recovered > 0 { format!(", {} recovered", c.recovered) } else { String::new() },
            100.0 * c.seconds / total.max(1e-12)
        );
    }
    if let Some(p) = peak_mib() {
        println!("  peak memory         {p:.0} MiB (process high-water mark so far)");
    }
    let shown: Vec<String> = values.iter().take(6).map(|v| format!("{v:.6}")).collect();
    println!("  first eigenvalues   {}", shown.join(", "));
}

/// `spdeshape bench spectrum`: the Kuhn cube of `cells^3` cubes, an optional ball and
/// optional surfaces.
pub fn bench(a: BenchSpectrumArgs) -> Result<()> {
    let BenchSpectrumArgs {
        cells,
        k,
        surface: surfaces,
        no_cube: skip_cube,
        ball,
        block,
        basis,
        tol,
        certify,
    } = a;
    let mut params = EigenParams {
        block,
        basis,
        certify,
        ..Default::default()
    };
    let limits = Limits::measure();
    println!(
        "machine: reads {:.1} GB/s (all cores), f64 matrix products {:.1} GFlop/s",
        limits.bandwidth / 1e9,
        limits.flops / 1e9
    );
    if let Some(t) = tol {
        params.tol = t;
    }
    // Build a generated tet mesh, assemble, solve, report.
    let run = |name: &str, build: &dyn Fn() -> TetMesh| -> Result<()> {
        let t = Instant::now();
        let mesh = build();
        let t_mesh = t.elapsed().as_secs_f64();
        let t0 = Instant::now();
        let ops = assemble_tet(&mesh, &FemParams::default())?;
        let assembly = t0.elapsed().as_secs_f64();
        let (spec, info) = eigenpairs_beyond_null(&ops, k, &params, &mut |_, _| {})?;
        let total = t0.elapsed().as_secs_f64();
        report(
            &format!("{name} (mesh built in {t_mesh:.2} s)"),
            mesh.n_vertices(),
            mesh.n_tets(),
            assembly,
            k,
            &info,
            total,
            &spec.values,
            &limits,
        );
        Ok(())
    };
    if !skip_cube {
        run(&format!("Kuhn cube {cells}^3 (unit cube)"), &|| {
            shapes::kuhn_box([cells; 3], [1.0; 3])
        })?;
        // The unit cube's Neumann spectrum: pi^2 (p^2 + q^2 + r^2).
        let pi2 = std::f64::consts::PI.powi(2);
        println!(
            "  exact               0, {pi2:.6} (x3), {:.6} (x3), {:.6}",
            2.0 * pi2,
            3.0 * pi2
        );
    }
    if let Some(nb) = ball {
        run(&format!("unit ball from the Kuhn cube {nb}^3"), &|| {
            shapes::ball(nb, 1.0)
        })?;
        // Neumann: squares of the zeros of j_l'; the first non-zero is a'_11 (x3).
        println!("  exact               0, 4.332959 (x3: the square of a'_11 = 2.081576, the first zero of j_1')");
    }
    for s in &surfaces {
        let loaded = spdeshape_io::read(s, &ReadOptions::default())?;
        let t0 = Instant::now();
        let ops = operators(&loaded.data, &FemParams::default())?;
        let assembly = t0.elapsed().as_secs_f64();
        let (spec, info) = eigenpairs_beyond_null(&ops, k, &params, &mut |_, _| {})?;
        let total = t0.elapsed().as_secs_f64();
        let n = loaded.data.vertices().map(|v| v.len()).unwrap_or(0);
        report(
            &s.display().to_string(),
            n,
            ops.info.n_elements,
            assembly,
            k,
            &info,
            total,
            &spec.values,
            &limits,
        );
    }
    Ok(())
}
