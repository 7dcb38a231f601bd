//! `spdeshape thickness`, `spdeshape thfs` and `spdeshape bench thickness`.

use spdeshape_names::Named;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Args;
use spdeshape_io::{Data, Format, WriteOptions};
use spdeshape_mesh::{Field, TetMesh};
use spdeshape_pipeline::{sidecar, Thickness, ThicknessMethod};
use spdeshape_thickness::thfs::{thfs, vector_form, ThfsParams};
use spdeshape_thickness::trace::{trace_all, Method, Trajectory};
use spdeshape_thickness::{heat_field, GrayMatter, Label};

use crate::args::{
    FemArgs, RepairArgs, Repaired, ScoreArg, SideArg, ThicknessMethodArg, TrajectoryArg,
};
use crate::spectrum::progress_bar;

fn tet_mesh(path: &Path) -> Result<TetMesh> {
    Ok(spdeshape_pipeline::read_tet(path)?)
}

/// The gray-matter mesh, repaired when `--repair` was given.
fn repaired_tet(path: &Path, repair: &RepairArgs) -> Result<(TetMesh, Repaired)> {
    let (data, repaired) = repair.apply(Data::Tet(tet_mesh(path)?))?;
    let Data::Tet(mesh) = data else {
        bail!("{}: the repaired mesh is not a tet mesh", path.display());
    };
    Ok((mesh, repaired))
}

/// Per-input-vertex outputs: formats that hold per-vertex values only.
fn per_input_format(path: &Path) -> bool {
    matches!(
        Format::from_path(path),
        Some(Format::Npy | Format::Tsv | Format::FreeSurferCurv | Format::Gifti)
    )
}

/// Options of `spdeshape thickness`.
#[derive(Args)]
pub struct ThicknessArgs {
    /// Gray-matter tet mesh.
    mesh: PathBuf,
    #[command(flatten)]
    repair: RepairArgs,
    /// How to measure.
    #[arg(long, value_enum, default_value_t = ThicknessMethodArg(spdeshape_pipeline::ThicknessEstimator::default()))]
    method: ThicknessMethodArg,
    /// Edge-walk score: drop (h_m - h_n, the thesis), gradient ((h_m - h_n)/length) or
    /// flux (w_mn (h_m - h_n), w the cotangent weight).
    #[arg(long, value_enum, default_value = "drop")]
    score: ScoreArg,
    /// Start trajectories from both surfaces, or only pial or white.
    #[arg(long, value_enum, default_value_t = SideArg(spdeshape_pipeline::Sides::default()))]
    from: SideArg,
    /// Cap of the closest-point distances (FreeSurfer: 5 mm).
    #[arg(long, default_value_t = 5.0)]
    cap: f64,
    /// Output file.
    #[arg(short, long)]
    output: PathBuf,
    /// Also write the mesh with the fields (with a per-vertex output).
    #[arg(long)]
    fields: Option<PathBuf>,
    /// The input pial surface the mesh was made from: with `--white`, gives the input
    /// vertices that the decimation removed their value (located on the mesh and
    /// interpolated, docs/math.md §2.5). Default: the files the mesh records (gm-mesh
    /// writes them), needed for a per-input output when the mesh does not keep every
    /// cortex vertex.
    #[arg(long, requires = "white")]
    pial: Option<PathBuf>,
    /// The input white surface the mesh was made from (with `--pial`).
    #[arg(long, requires = "pial")]
    white: Option<PathBuf>,
}

/// `spdeshape thickness`.
pub fn thickness(a: ThicknessArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    if let Some(f) = &a.fields {
        crate::args::output_dir_exists(f)?;
    }
    let method = ThicknessMethod::new(a.method.0, a.score.0);
    let from = a.from.0.labels();
    if !(a.cap > 0.0) {
        bail!("--cap must be positive, got {}", a.cap);
    }
    let (mesh, repaired) = repaired_tet(&a.mesh, &a.repair)?;
    let gm = GrayMatter::new(&mesh).with_context(|| a.mesh.display().to_string())?;
    let pb = progress_bar(quiet, 2, "heat field and trajectories");
    let heat = heat_field(&gm).with_context(|| a.mesh.display().to_string())?;
    pb.inc(1);
    let th = spdeshape_pipeline::thickness::thickness(&gm, &heat, method, &from)?;
    let Thickness {
        values,
        fallback,
        failed,
        ..
    } = &th;
    let (fallback, failed) = (*fallback, *failed);
    pb.finish_and_clear();
    let mesh_out = if a.fields.is_some() || !per_input_format(&a.output) {
        Some(th.mesh_with_fields(&mesh, &heat, method, a.cap, true)?)
    } else {
        None
    };
    // Write the per-input file and the mesh file; the mesh goes last so a failure in the
    // first leaves neither.
    if per_input_format(&a.output) {
        if gm.input_vertices == 0 {
            bail!(
                "{}: the mesh does not say which input vertices its vertices come from (no source_vertex field); write a .vtu instead",
                a.mesh.display()
            );
        }
        let surfaces = spdeshape_pipeline::input_surfaces(
            &a.mesh,
            &mesh,
            !gm.missing_cortex().is_empty(),
            a.pial.as_deref(),
            a.white.as_deref(),
        )?;
        let inputs = surfaces
            .as_ref()
            .map(|(p, w)| spdeshape_thickness::InputSurfaces::of(p, w));
        // Where the file holds more than one array (GIFTI, TSV), the estimator behind each
        // value too.
        let many = matches!(
            Format::from_path(&a.output),
            Some(Format::Gifti | Format::Tsv)
        );
        let file = th
            .per_input_file(&gm, method, a.cap, a.from.0, inputs, many)
            .with_context(|| a.mesh.display().to_string())?;
        spdeshape_io::write(
            &a.output,
            &Data::Fields(file.fields),
            &WriteOptions::default(),
        )?;
        sidecar::write(&a.output, "thickness", &file.settings)?;
    }
    if let Some(m) = mesh_out {
        let path = a.fields.as_ref().unwrap_or(&a.output);
        spdeshape_io::write(path, &Data::Tet(m), &WriteOptions::default())?;
    }
    if !quiet {
        let finite: Vec<f64> = values
            .iter()
            .map(|v| {
                if method.trajectory().is_none() {
                    v.1.min(a.cap)
                } else {
                    v.1
                }
            })
            .filter(|x| x.is_finite())
            .collect();
        let mean = finite.iter().sum::<f64>() / finite.len().max(1) as f64;
        println!(
            "{}: {} thickness at {} boundary vertices, mean {mean:.4}; {fallback} by the fallback method, {failed} failed",
            a.output.display(),
            method.name(),
            values.len()
        );
    }
    repaired.write(&a.output, quiet)
}

/// Options of `spdeshape thfs`.
#[derive(Args)]
pub struct ThfsArgs {
    /// Gray-matter tet mesh.
    mesh: PathBuf,
    #[command(flatten)]
    repair: RepairArgs,
    /// Non-null eigenpairs (the constant one is not counted and not used).
    #[arg(short, default_value_t = 50)]
    k: usize,
    /// Times.
    #[arg(long, default_value_t = spdeshape_thickness::thfs::ThfsParams::default().steps)]
    steps: usize,
    /// First time t0.
    #[arg(long, default_value_t = spdeshape_thickness::thfs::ThfsParams::default().t0)]
    t0: f64,
    /// dt = dt_factor / lambda_max (the thesis: 2/0.8 = 2.5).
    #[arg(long, default_value_t = spdeshape_thickness::thfs::ThfsParams::default().dt_factor)]
    dt_factor: f64,
    /// Trajectories.
    #[arg(long, value_enum, default_value_t = TrajectoryArg(spdeshape_thickness::trace::TrajectoryKind::default()))]
    method: TrajectoryArg,
    #[command(flatten)]
    fem: FemArgs,
    /// Output (.npy or .tsv).
    #[arg(short, long)]
    output: PathBuf,
    /// The vector form (PCA axes) to this file too.
    #[arg(long)]
    vector: Option<PathBuf>,
}

/// `spdeshape thfs`.
pub fn thfs_cmd(a: ThfsArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    if let Some(v) = &a.vector {
        crate::args::output_dir_exists(v)?;
    }
    let method: Method = a.method.0.into();
    let (mesh, repaired) = repaired_tet(&a.mesh, &a.repair)?;
    let gm = GrayMatter::new(&mesh).with_context(|| a.mesh.display().to_string())?;
    let ops = spdeshape_fem::assemble_tet(&mesh, &a.fem.params())?;
    let heat = spdeshape_thickness::heat_field_with(&gm, &ops.stiffness)?;
    let pairs: Vec<Trajectory> = trace_all(&gm, &heat, Label::Pial, method);
    let spec = crate::spectrum::eigenpairs_with_progress(&ops, a.k, quiet)?;
    let params = ThfsParams {
        steps: a.steps,
        t0: a.t0,
        dt_factor: a.dt_factor,
        ..ThfsParams::default()
    };
    let (f, times) = thfs(&spec, &mesh, &pairs, &params)?;
    let rows = f.nrows();
    let vector = match &a.vector {
        Some(_) => Some(vector_form(&f, 2)?),
        None => None,
    };
    let fem = a.fem.params();
    let settings = [
        ("mass", fem.mass.name().to_string()),
        ("stiffness_scale", fem.stiffness_scale.to_string()),
        ("non_null_eigenpairs", a.k.to_string()),
        ("steps", a.steps.to_string()),
        ("t0", a.t0.to_string()),
        ("dt_factor", a.dt_factor.to_string()),
        ("trajectories", format!("{:?} from pial", a.method.0)),
    ];
    let thfs_field = spdeshape_spectrum::store::matrix_field("thfs", &f);
    sidecar::write_fields(&a.output, vec![thfs_field], "thfs", &settings)?;
    if let (Some(p), Some(v)) = (&a.vector, vector) {
        let v = Field::scalar("thfs_vector", v);
        sidecar::write_fields(p, vec![v], "thfs --vector", &settings)?;
    }
    if !quiet {
        println!(
            "{}: tHFS of {rows} trajectory pairs at {} times ({:.4e} .. {:.4e}) from {} non-null eigenpairs",
            a.output.display(),
            times.len(),
            times[0],
            times[times.len() - 1],
            a.k
        );
    }
    repaired.write(&a.output, quiet)
}
