//! `spdeshape spectrum` and `spdeshape bench spectrum`.
use spdeshape_names::Named;
use std::io::IsTerminal;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use spdeshape_fem::{FemOperators, MassKind};
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_spectrum::{
    eigenpairs, write_spectrum, EigenRequest, Pairs, Spectrum, SpectrumHeader,
};

use crate::args::{FemArgs, RepairArgs};

/// The `k` smallest non-null eigenpairs (with the null ones before them) with the default
/// solver settings, a progress bar on a terminal.
pub fn eigenpairs_with_progress(ops: &FemOperators, k: usize, quiet: bool) -> Result<Spectrum> {
    let pb = progress_bar(quiet, k as u64, "eigenpairs");
    let (spec, _) = eigenpairs(ops, &EigenRequest::beyond_null(k), &mut |done, _| {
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
    let ops = spdeshape_pipeline::operators(&loaded.data, &a.input.display().to_string(), &fem)?;
    let pb = progress_bar(quiet, a.k as u64, "eigenpairs");
    let params = EigenRequest {
        pairs: Pairs::BeyondNull(a.k),
        sigma: a.sigma,
        certify: a.certify,
        ..Default::default()
    };
    let (spec, info) = eigenpairs(&ops, &params, &mut |done, _| pb.set_position(done as u64))
        .with_context(|| format!("{}", a.input.display()))?;
    pb.finish_and_clear();
    let base = spdeshape_spectrum::store::base_of(&a.output);
    let mesh = loaded
        .data
        .mesh()
        .context("checked by spdeshape_pipeline::operators")?;
    let header = SpectrumHeader::new(mesh, &fem, &spec, &info);
    write_spectrum(&base, &spec, &info.diagnostics.residuals, &header)?;
    if let Some(f) = &a.fields {
        let mut data = loaded.data.clone();
        let fields = match &mut data {
            Data::Tri(m) => m.point_fields_mut(),
            Data::Tet(m) => m.point_fields_mut(),
            _ => unreachable!("checked by spdeshape_pipeline::operators"),
        };
        for field in spdeshape_spectrum::store::eigenvector_fields(&spec) {
            fields.insert(field)?;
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
            spec.values.len() - info.diagnostics.zero_eigenvalues.min(spec.values.len()),
            a.input.display(),
            mass.name(),
            info.diagnostics.zero_eigenvalues,
            spec.values.get(info.diagnostics.zero_eigenvalues).copied().unwrap_or(f64::NAN),
            info.diagnostics.max_residual,
            info.diagnostics.zero_eigenvalues,
            if info.diagnostics.zero_eigenvalues > 1 { " (the mesh has that many connected components)" } else { "" }
        );
        if let Some(line) = info.diagnostics.certificate_summary() {
            eprintln!("{line}");
        }
    }
    repaired.write(&a.output, quiet)
}
