//! `spdeshape describe`, `spdeshape geodesic` and `spdeshape bench descriptors`.
use spdeshape_names::Named;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use spdeshape_descriptors::{
    curvatures, hks_normalized, sihks, siwks, wks, Descriptor, HksNorm, SihksParams, SiwksNorm,
    WksParams,
};
use spdeshape_io::{Data, ReadOptions};
use spdeshape_mesh::Field;

use crate::args::{BoundaryArg, FemArgs, HksNormArg, PrecisionArg, RepairArgs, SiwksNormArg};

/// Options of `spdeshape describe`.
#[derive(Args)]
pub struct DescribeArgs {
    /// Mesh file.
    #[arg(value_name = "MESH")]
    input: PathBuf,
    #[command(flatten)]
    repair: RepairArgs,
    /// Non-null eigenpairs for the spectral descriptors (K of docs/math.md §4; SIWKS's 50.
    /// HKS and WKS as the original papers use them want K = 300: pass -k 300).
    #[arg(short, default_value_t = 50)]
    k: usize,
    /// Heat kernel signature (TIMES log-spaced times).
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
    /// SIWKS normalization.
    #[arg(long, value_enum, default_value_t = SiwksNormArg(spdeshape_descriptors::SiwksNorm::default()))]
    siwks_norm: SiwksNormArg,
    /// Energies of WKS/SIWKS.
    #[arg(long, default_value_t = spdeshape_descriptors::WksParams::default().n_energies)]
    energies: usize,
    /// WKS/SIWKS band width: sigma = WKS_VARIANCE times the energy step (6, the official
    /// code; the WKS paper says 7).
    #[arg(long, default_value_t = spdeshape_descriptors::WksParams::default().variance)]
    wks_variance: f64,
    /// Times of HKS.
    #[arg(long, default_value_t = 100)]
    times: usize,
    /// HKS normalization at each time: none, trace (the scaled HKS) or mass.
    #[arg(long, value_enum, default_value_t = HksNormArg(spdeshape_descriptors::HksNormName::default()))]
    hks_norm: HksNormArg,
    #[command(flatten)]
    fem: FemArgs,
    /// Output file.
    #[arg(short, long)]
    output: PathBuf,
}

/// Options of `spdeshape geodesic`.
#[derive(Args)]
pub struct GeodesicArgs {
    /// Mesh file.
    mesh: PathBuf,
    #[command(flatten)]
    repair: RepairArgs,
    /// Source vertex (0-based); repeat for several.
    #[arg(long = "source", required = true)]
    sources: Vec<usize>,
    /// Heat time factor m in t = m * (mean edge length)^2.
    #[arg(long, default_value_t = 1.0)]
    time_factor: f64,
    /// Heat-step boundary condition on meshes with boundary: neumann, or average (the
    /// mean of the Neumann and Dirichlet solutions, Crane et al.; more accurate near
    /// the boundary, one factorization more).
    #[arg(long, value_enum, default_value_t = BoundaryArg(spdeshape_descriptors::HeatBoundary::default()))]
    boundary: BoundaryArg,
    /// Factorization precision: mixed (f32 factors, every solve refined to an f64
    /// componentwise backward error of 1e-14; faster set-up on solid meshes), double
    /// (f64 factors; cheaper per source), or auto (mixed where the factorization is
    /// dominated by large dense blocks, as on solid 3D meshes).
    #[arg(long, value_enum, default_value_t = PrecisionArg(spdeshape_descriptors::GeodesicPrecision::default()))]
    precision: PrecisionArg,
    /// Output file (mesh with a "distance" field, or .npy/.tsv/.shape.gii).
    #[arg(short, long)]
    output: PathBuf,
}

fn field(name: &str, d: &Descriptor) -> Field {
    spdeshape_spectrum::store::matrix_field(name, &d.values)
}

/// `spdeshape describe`.
pub fn run(a: DescribeArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let mut loaded = spdeshape_io::read(&a.input, &ReadOptions::default())?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let norm: SiwksNorm = a.siwks_norm.into();
    let all = !(a.hks || a.sihks || a.wks || a.siwks || a.curvature);
    let ops = spdeshape_pipeline::operators(
        &loaded.data,
        &a.input.display().to_string(),
        &a.fem.params(),
    )?;
    let mut out = Vec::new();
    if all || a.hks || a.sihks || a.wks || a.siwks {
        let spec = crate::spectrum::eigenpairs_with_progress(&ops, a.k, quiet)
            .with_context(|| a.input.display().to_string())?;
        if !quiet {
            let null = spec.values.len().saturating_sub(a.k);
            eprintln!(
                "{}: descriptors from {} non-null eigenpairs ({null} null pair(s) skipped, one per connected component)",
                a.input.display(),
                a.k
            );
        }
        let wp = WksParams {
            n_energies: a.energies,
            variance: a.wks_variance,
        };
        if all || a.hks {
            let norm = HksNorm::of(a.hks_norm.0, || spdeshape_fem::row_sums(&ops.mass));
            out.push(field("hks", &hks_normalized(&spec, a.times, &norm)?));
        }
        if all || a.sihks {
            out.push(field("sihks", &sihks(&spec, &SihksParams::default())?));
        }
        if all || a.wks {
            out.push(field("wks", &wks(&spec, &wp)?));
        }
        if all || a.siwks {
            out.push(field(
                "siwks",
                &siwks(&spec, ops.info.dim, ops.info.measure, norm, &wp)?,
            ));
        }
    }
    if all || a.curvature {
        let surface = match &loaded.data {
            Data::Tri(m) => m.clone(),
            Data::Tet(m) => m.boundary_mesh()?,
            _ => unreachable!("spdeshape_pipeline::operators accepted the mesh"),
        };
        let c = curvatures(&surface);
        out.push(Field::scalar("gaussian_curvature", c.gaussian));
        out.push(Field::scalar("mean_curvature", c.mean));
        out.push(Field::scalar("k1", c.k1));
        out.push(Field::scalar("k2", c.k2));
    }
    let fem = a.fem.params();
    let settings = [
        ("mass", fem.mass.name().to_string()),
        ("stiffness_scale", fem.stiffness_scale.to_string()),
        ("non_null_eigenpairs", a.k.to_string()),
        ("siwks_norm", format!("{:?}", SiwksNorm::from(a.siwks_norm))),
        ("energies", a.energies.to_string()),
        ("wks_variance", a.wks_variance.to_string()),
        ("times", a.times.to_string()),
        ("hks_norm", format!("{:?}", a.hks_norm.0)),
    ];
    spdeshape_pipeline::sidecar::write_mesh_fields(
        &loaded.data,
        out,
        &a.output,
        "describe",
        &settings,
    )?;
    repaired.write(&a.output, quiet)
}

/// `spdeshape geodesic`.
pub fn geodesic(a: GeodesicArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let params = spdeshape_descriptors::GeodesicParams {
        m: a.time_factor,
        boundary: a.boundary.into(),
        precision: a.precision.0,
    };
    let mut loaded = spdeshape_io::read(&a.mesh, &ReadOptions::default())?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let sources = a
        .sources
        .iter()
        .map(|&s| repaired.vertex(s))
        .collect::<Result<Vec<_>>>()?;
    let g =
        spdeshape_pipeline::heat_geodesics(&loaded.data, &a.mesh.display().to_string(), &params)?;
    let d = g
        .distance(&sources)
        .with_context(|| a.mesh.display().to_string())?;
    spdeshape_pipeline::sidecar::write_mesh_fields(
        &loaded.data,
        vec![Field::scalar("distance", d)],
        &a.output,
        "geodesic",
        &[],
    )?;
    repaired.write(&a.output, quiet)
}
