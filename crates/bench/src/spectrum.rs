//! `spdeshape-bench spectrum`: assembly, ordering, factorization and eigensolve against the machine's limits.
use anyhow::Result;
use clap::Args;
use spdeshape_fem::{assemble_tet, FemParams};
use spdeshape_io::ReadOptions;
use spdeshape_mesh::{shapes, TetMesh};
use spdeshape_spectrum::{eigenpairs, EigenReport, EigenRequest, Pairs};
use std::path::PathBuf;
use std::time::Instant;

/// Options of `spdeshape bench spectrum`.
#[derive(Args)]
pub struct BenchSpectrumArgs {
    /// Cubes per side (52 gives 148,877 vertices and 843,648 tets).
    #[arg(long, default_value_t = 52)]
    cells: usize,
    /// Non-null eigenpairs (0 with --surface: only the read and the assembly, timed).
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
    info: &EigenReport,
    total: f64,
    values: &[f64],
    limits: &Limits,
) {
    println!("{name}");
    println!("  vertices            {n}");
    println!("  elements            {elements}");
    println!(
        "  eigenpairs          {k} (method {}, block {}, basis {})",
        info.diagnostics.method, info.diagnostics.block, info.diagnostics.basis
    );
    println!("  assembly            {assembly:.3} s");
    println!(
        "  ordering (METIS)    {:.3} s",
        info.profile.factor.ordering_seconds
    );
    println!(
        "  symbolic            {:.3} s",
        info.profile.factor.symbolic_seconds
    );
    println!(
        "  factorization       {:.3} s   nnz(L) = {}",
        info.profile.factor.numeric_seconds, info.profile.factor.nnz_l
    );
    println!(
        "  eigensolve          {:.3} s   ({} restarts, {} block applications, {} vector solves)",
        info.profile.eigensolve_seconds,
        info.diagnostics.restarts,
        info.profile.block_applications,
        info.profile.solves
    );
    println!(
        "    of which solves   {:.3} s, reorthogonalization {:.3} s, in-block QR {:.3} s, Rayleigh-Ritz and restarts {:.3} s, residuals {:.3} s ({} pass(es))",
        info.profile.apply_seconds,
        info.profile.orthogonalize_seconds,
        info.profile.qr_seconds,
        info.profile.ritz_seconds,
        info.profile.finish_seconds,
        info.diagnostics.passes
    );
    // What bounds the two largest parts: the solves stream the factor (forward and
    // backward, 8 bytes an entry) once per block; the reorthogonalization's products
    // stream the basis and do 4 n c b flops a pass.
    let gb = 1e9;
    let moved =
        2.0 * 8.0 * info.profile.factor.nnz_l as f64 * info.profile.block_applications as f64;
    if info.profile.apply_seconds > 0.0 {
        println!(
            "  solves vs memory    {:.1} GB of factor in {:.3} s = {:.1} GB/s; the machine reads {:.1} GB/s: bound {:.3} s ({:.0}% of it reached)",
            moved / gb,
            info.profile.apply_seconds,
            moved / gb / info.profile.apply_seconds,
            limits.bandwidth / gb,
            moved / limits.bandwidth,
            100.0 * moved / limits.bandwidth / info.profile.apply_seconds
        );
    }
    if info.profile.orthogonalize_seconds > 0.0 {
        let bound = (info.profile.orthogonalize_flops / limits.flops)
            .max(info.profile.orthogonalize_bytes / limits.bandwidth);
        println!(
            "  reorth. vs machine  {:.1} GFlop and {:.1} GB of basis in {:.3} s = {:.1} GFlop/s; the machine does {:.1} GFlop/s: bound {:.3} s ({:.0}% of it reached)",
            info.profile.orthogonalize_flops / gb,
            info.profile.orthogonalize_bytes / gb,
            info.profile.orthogonalize_seconds,
            info.profile.orthogonalize_flops / gb / info.profile.orthogonalize_seconds,
            limits.flops / gb,
            bound,
            100.0 * bound / info.profile.orthogonalize_seconds
        );
    }
    println!("  total (wall)        {total:.3} s");
    println!(
        "  max residual        {:.2e}",
        info.diagnostics.max_residual
    );
    println!(
        "  M-orthonormality    {:.2e}",
        info.diagnostics.orthonormality_error
    );
    if let Some(c) = info.diagnostics.certificates.first() {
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
    if let Some(p) = spdeshape_sparse::memory::peak_mib() {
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
    let mut params = EigenRequest {
        pairs: Pairs::BeyondNull(k),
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
        let (spec, info) = eigenpairs(&ops, &params, &mut |_, _| {})?;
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
        let t_read = Instant::now();
        let loaded = spdeshape_io::read(s, &ReadOptions::default())?;
        let read = t_read.elapsed().as_secs_f64();
        let t0 = Instant::now();
        let ops = spdeshape_pipeline::operators(
            &loaded.data,
            &s.display().to_string(),
            &FemParams::default(),
        )?;
        let assembly = t0.elapsed().as_secs_f64();
        // Against memory: the read streams the file's bytes (the decoded arrays are smaller
        // than its text); the assembly reads the points and elements and writes both
        // matrices (values and row indices, 16 bytes an entry, twice).
        let bytes = std::fs::metadata(s)?.len() as f64;
        let (nv, ne) = (
            loaded.data.vertices().map_or(0, |v| v.len()),
            ops.info.n_elements,
        );
        let moved = 24.0 * nv as f64
            + 16.0 * ne as f64
            + 16.0 * (ops.stiffness.compute_nnz() + ops.mass.compute_nnz()) as f64;
        println!(
            "{}: read {:.3} s for {:.1} MB: bound {:.4} s at {:.1} GB/s ({:.0}x it); assembly {:.3} s for {:.1} MB moved: bound {:.4} s ({:.0}x it)",
            s.display(),
            read,
            bytes / 1e6,
            bytes / limits.bandwidth,
            limits.bandwidth / 1e9,
            read / (bytes / limits.bandwidth),
            assembly,
            moved / 1e6,
            moved / limits.bandwidth,
            assembly / (moved / limits.bandwidth)
        );
        if k == 0 {
            continue;
        }
        let (spec, info) = eigenpairs(&ops, &params, &mut |_, _| {})?;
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
