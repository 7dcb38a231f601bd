//! `spdeshape describe`, `spdeshape geodesic` and `spdeshape bench descriptors`.
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clap::Args;
use spdeshape_descriptors::{
    curvatures, hks_normalized, sihks, siwks, siwks_distance_map, wks, Descriptor, HeatGeodesics,
    HksNorm, SihksParams, SiwksNorm, WksParams,
};
use spdeshape_fem::FemParams;
use spdeshape_io::{Data, Format, ReadOptions, WriteOptions};
use spdeshape_mesh::{shapes, Field, Fields};
use spdeshape_spectrum::{eigenpairs_beyond_null, EigenParams};

use crate::args::{BoundaryArg, FemArgs, HksNormArg, PrecisionArg, RepairArgs, SiwksNormArg};

use crate::spectrum::operators;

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
    #[arg(long, value_enum, default_value = "lambda")]
    siwks_norm: SiwksNormArg,
    /// Energies of WKS/SIWKS.
    #[arg(long, default_value_t = 100)]
    energies: usize,
    /// WKS/SIWKS band width: sigma = WKS_VARIANCE times the energy step (6, the official
    /// code; the WKS paper says 7).
    #[arg(long, default_value_t = 6.0)]
    wks_variance: f64,
    /// Times of HKS.
    #[arg(long, default_value_t = 100)]
    times: usize,
    /// HKS normalization at each time: none, trace (the scaled HKS) or mass.
    #[arg(long, value_enum, default_value = "none")]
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
}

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
    /// Geodesic factorization precision (see `geodesic --precision`).
    #[arg(long, value_enum, default_value = "auto")]
    precision: PrecisionArg,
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
    bench_geodesics(
        a.cells,
        a.geodesic_mesh.as_deref(),
        a.sources,
        a.precision.into(),
    )
}

fn field(name: &str, d: &Descriptor) -> Field {
    spdeshape_spectrum::store::matrix_field(name, &d.values)
}

/// Fields-only outputs (`.npy`, `.tsv`, GIFTI shape files, FreeSurfer curv) get only the
/// fields; every other format gets the mesh with the fields.
fn fields_only(path: &Path) -> bool {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    matches!(
        Format::from_path(path),
        Some(Format::Npy | Format::Tsv | Format::FreeSurferCurv)
    ) || name.ends_with(".shape.gii")
        || name.ends_with(".func.gii")
}

/// Writes the new fields: alone to a fields-only format, else with the mesh, whose metadata
/// then records `settings` as `spdeshape:KEY` entries (what the fields depend on).
fn write_fields(data: &Data, new: Vec<Field>, out: &Path) -> Result<()> {
    write_fields_with(data, new, out, &[])
}

fn write_fields_with(
    data: &Data,
    new: Vec<Field>,
    out: &Path,
    settings: &[(&str, String)],
) -> Result<()> {
    if fields_only(out) {
        let rows = new.first().map(|f| f.values.rows()).unwrap_or(0);
        let mut fs = Fields::new(rows, true);
        for f in new {
            fs.insert(f)?;
        }
        spdeshape_io::write(out, &Data::Fields(fs), &WriteOptions::default())?;
        if !settings.is_empty() {
            spdeshape_pipeline::sidecar::write(out, "describe", settings)?;
        }
    } else {
        let mut d = data.clone();
        let fs = match &mut d {
            Data::Tri(m) => m.point_fields_mut(),
            Data::Tet(m) => m.point_fields_mut(),
            _ => bail!("descriptors need a triangle or tetrahedral mesh"),
        };
        for f in new {
            fs.insert(f)?;
        }
        if let Some(md) = d.metadata_mut() {
            for (k, v) in settings {
                md.insert(format!("spdeshape:{k}"), v.clone());
            }
        }
        spdeshape_io::write(out, &d, &WriteOptions::default())?;
    }
    Ok(())
}

/// `spdeshape describe`.
pub fn run(a: DescribeArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let mut loaded = spdeshape_io::read(&a.input, &ReadOptions::default())?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let norm: SiwksNorm = a.siwks_norm.into();
    let all = !(a.hks || a.sihks || a.wks || a.siwks || a.curvature);
    let ops =
        operators(&loaded.data, &a.fem.params()).with_context(|| a.input.display().to_string())?;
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
            let norm = match a.hks_norm {
                HksNormArg::None => HksNorm::None,
                HksNormArg::Trace => HksNorm::HeatTrace,
                HksNormArg::Mass => HksNorm::Mass(spdeshape_fem::row_sums(&ops.mass)),
            };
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
            _ => unreachable!("operators() accepted the mesh"),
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
        ("hks_norm", format!("{:?}", a.hks_norm)),
    ];
    write_fields_with(&loaded.data, out, &a.output, &settings)?;
    repaired.write(&a.output, quiet)
}

/// `spdeshape geodesic`.
pub fn geodesic(a: GeodesicArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let params = spdeshape_descriptors::GeodesicParams {
        m: a.time_factor,
        boundary: a.boundary.into(),
        precision: a.precision.into(),
    };
    let mut loaded = spdeshape_io::read(&a.mesh, &ReadOptions::default())?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let sources = a
        .sources
        .iter()
        .map(|&s| repaired.vertex(s))
        .collect::<Result<Vec<_>>>()?;
    let g = heat_geodesics(&loaded.data, &a.mesh.display().to_string(), &params)?;
    let d = g
        .distance(&sources)
        .with_context(|| a.mesh.display().to_string())?;
    write_fields(&loaded.data, vec![Field::scalar("distance", d)], &a.output)?;
    repaired.write(&a.output, quiet)
}

/// The heat-method solver for a triangle or tet mesh read from `name`.
fn heat_geodesics(
    data: &Data,
    name: &str,
    params: &spdeshape_descriptors::GeodesicParams,
) -> Result<HeatGeodesics> {
    Ok(match data {
        Data::Tri(mesh) => HeatGeodesics::for_tri_with(mesh, params)?,
        Data::Tet(mesh) => HeatGeodesics::for_tet_with(mesh, params)?,
        other => bail!(
            "geodesic distances need a triangle or tetrahedral mesh, but {name} holds a {}",
            other.kind_name()
        ),
    })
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
    let ops = operators(&data, &FemParams::default())?;
    let t = Instant::now();
    let (spec, _) = eigenpairs_beyond_null(&ops, k, &EigenParams::default(), &mut |_, _| {})?;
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
    let g = heat_geodesics(&data, &name, &params)?;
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
    let show = |name: &str, r: &spdeshape_spectrum::RefineInfo| {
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
    if let Some(mib) = crate::spectrum::peak_mib() {
        println!("    peak memory               {:.2} GB", mib / 1024.0);
    }
    Ok(())
}
