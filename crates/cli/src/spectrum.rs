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
}

/// `spdeshape spectrum`.
pub fn run(a: SpectrumArgs, quiet: bool) -> Result<()> {
    let fem = a.fem.params();
    let mass: MassKind = fem.mass;
    let mut loaded = spdeshape_io::read(&a.input, &ReadOptions::default())?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let ops = operators(&loaded.data, &fem).with_context(|| format!("{}", a.input.display()))?;
    let pb = progress_bar(quiet, a.k as u64, "eigenpairs");
    let params = EigenParams {
        sigma: a.sigma,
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
    }
    repaired.write(&a.output, quiet)
}

/// Peak resident memory of this process (Linux `VmHWM`), in MiB.
pub fn peak_mib() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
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
        "    of which solves   {:.3} s, reorthogonalization {:.3} s, in-block QR {:.3} s",
        info.apply_seconds, info.orthogonalize_seconds, info.qr_seconds
    );
    println!("  total (wall)        {total:.3} s");
    println!("  max residual        {:.2e}", info.max_residual);
    println!("  M-orthonormality    {:.2e}", info.orthonormality_error);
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
    } = a;
    let mut params = EigenParams {
        block,
        basis,
        ..Default::default()
    };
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
        );
    }
    Ok(())
}
