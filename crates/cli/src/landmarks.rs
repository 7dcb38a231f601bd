//! `spdeshape landmarks`, `spdeshape ac` and `spdeshape bench landmarks`: options parsed
//! into a [`KernelSpec`]; the work is `spdeshape_landmarks::select`.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Args;
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_landmarks::{select, GreedyParams, KernelSpec, Method};
use spdeshape_pipeline::{landmark_fields, write_selection};

use crate::args::{FemArgs, MethodArg, PpdVariantArg, RepairArgs, WeightArg, WgpWeightArg};

/// Options of `spdeshape landmarks`.
#[derive(Args)]
pub struct LandmarksArgs {
    /// Triangle mesh, tet mesh or point cloud.
    mesh: PathBuf,
    #[command(flatten)]
    repair: RepairArgs,
    /// Landmark method.
    #[arg(long, value_enum, default_value = "ppd")]
    method: MethodArg,
    /// Landmarks to select.
    #[arg(short, default_value_t = 200)]
    n: usize,
    /// Euclidean neighbours B (default 50; hk 100, wgp 500).
    #[arg(long)]
    neighbours: Option<usize>,
    /// PPD variant: code (the authors' MICCAI 2020 code), thesis (Eq. 5.30 literal), physical.
    #[arg(long, value_enum, default_value_t = PpdVariantArg(spdeshape_landmarks::PpdVariant::default()))]
    ppd_variant: PpdVariantArg,
    /// W of K = TWT: abs (row sums of |T|, PSD) or signed-mean (the code's).
    #[arg(long, value_enum, default_value = "abs")]
    weight: WeightArg,
    /// M-GP's operators (the other methods assemble none).
    #[command(flatten)]
    fem: FemArgs,
    /// W-GP weight: curvature (the paper) or surface-variation (the released code).
    #[arg(long, value_enum, default_value_t = WgpWeightArg(spdeshape_landmarks::WgpWeight::default()))]
    wgp_weight: WgpWeightArg,
    /// Centre and scale to unit area (surfaces), unit volume (tets) or the RMS radius of the
    /// unit-area sphere (point clouds); default: yes for surfaces, no otherwise.
    #[arg(long)]
    normalize: Option<bool>,
    /// Baselines (sm, periodic, rbf, matern, matern32) evaluated directly, K_ij = k(r_ij) on the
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
    #[arg(long, default_value_t = spdeshape_landmarks::GreedyParams::default().drop)]
    drop: f64,
    /// Output table (.tsv).
    #[arg(short, long)]
    output: PathBuf,
    /// Mesh with the saliency fields.
    #[arg(long)]
    fields: Option<PathBuf>,
}

impl LandmarksArgs {
    fn spec(&self) -> KernelSpec {
        KernelSpec {
            method: self.method.into(),
            neighbours: self.neighbours,
            ppd_variant: self.ppd_variant.into(),
            weight: self.weight.into(),
            normalize: self.normalize,
            direct: self.direct,
            geodesic: self.geodesic,
            wgp_weight: self.wgp_weight.into(),
            mgp_fem: self.fem.params(),
            ..KernelSpec::new(self.method.into())
        }
    }
}

/// Options of `spdeshape ac`.
#[derive(Args)]
pub struct AcArgs {
    /// Triangle mesh.
    mesh: PathBuf,
    #[command(flatten)]
    repair: RepairArgs,
    /// Comma-separated methods.
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "ppd,wgp,hk,sm,periodic,saliency"
    )]
    methods: Vec<MethodArg>,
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
}

/// `spdeshape landmarks`.
pub fn landmarks(a: LandmarksArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    if let Some(f) = &a.fields {
        crate::args::output_dir_exists(f)?;
    }
    let mut loaded = spdeshape_io::read(&a.mesh, &ReadOptions::default())?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let shape = loaded.data.shape().with_context(|| {
        format!(
            "{}: landmarks need a mesh or a point cloud, the file holds {}",
            a.mesh.display(),
            loaded.data.kind_name()
        )
    })?;
    let spec = a.spec();
    let lm = select(
        shape,
        &spec,
        &GreedyParams {
            count: a.n,
            drop: a.drop,
            ..Default::default()
        },
    )
    .with_context(|| a.mesh.display().to_string())?;
    if !quiet {
        for n in &lm.notes {
            eprintln!("note: {n}");
        }
    }
    if let Some(f) = &a.fields {
        let mut d = landmark_fields(loaded.data.clone(), &lm)?;
        let settings = spdeshape_pipeline::landmark_settings(&spec, a.drop);
        spdeshape_pipeline::sidecar::record(&mut d, &settings);
        spdeshape_io::write(f, &d, &WriteOptions::default())?;
    }
    write_selection(&a.output, &lm.selection)?;
    if !quiet {
        let sel = &lm.selection;
        if spec.method == Method::Saliency {
            println!(
                "{}: {} mesh-saliency landmarks",
                a.output.display(),
                sel.landmarks.len()
            );
        } else {
            println!(
                "{}: {} {} landmarks (stopped by {}), first variance {:.4e}, last {:.4e}",
                a.output.display(),
                sel.landmarks.len(),
                spec.method,
                sel.stopped,
                sel.variances.first().copied().unwrap_or(0.0),
                sel.variances.last().copied().unwrap_or(0.0)
            );
        }
    }
    repaired.write(&a.output, quiet)
}

/// `spdeshape ac`: the accumulated-curvature curve of each method's selection, with the
/// greedy-by-curvature reference, as TSV and PNG.
pub fn ac(a: AcArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    if let Some(t) = &a.table {
        crate::args::output_dir_exists(t)?;
    }
    let mut loaded = spdeshape_io::read(&a.mesh, &ReadOptions::default())?;
    let repaired;
    (loaded.data, repaired) = a.repair.apply(loaded.data)?;
    let Data::Tri(mesh) = &loaded.data else {
        bail!(
            "{}: the AC curve needs a triangle mesh (it sums surface curvatures)",
            a.mesh.display()
        );
    };
    let methods: Vec<Method> = a.methods.iter().map(|&m| m.into()).collect();
    let curves = spdeshape_landmarks::saliency::ac_curves(mesh, &methods, a.n, a.neighbours)
        .with_context(|| a.mesh.display().to_string())?;
    let fs = spdeshape_landmarks::saliency::ac_table(&curves)?;
    let table = a
        .table
        .clone()
        .unwrap_or_else(|| a.output.with_extension("tsv"));
    spdeshape_io::write(&table, &Data::Fields(fs), &WriteOptions::default())?;
    let name = a
        .mesh
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    plot(&a.output, &name, &curves)?;
    if !quiet {
        for (name, c) in &curves {
            println!(
                "{name:<20} AC at {}: {:.4}",
                c.len(),
                c.last().copied().unwrap_or(f64::NAN)
            );
        }
        println!("{} and {}", a.output.display(), table.display());
    }
    repaired.write(&a.output, quiet)
}

/// Draws the AC curves into a PNG (written to a temporary file, then renamed into place).
fn plot(path: &Path, title: &str, curves: &[(String, Vec<f64>)]) -> Result<()> {
    let frame = spdeshape_render::chart::curves(
        &format!("Accumulated curvature: {title}"),
        ("landmarks", "AC = ln sum(|z GC| + |z MC|)"),
        curves,
    )?;
    Ok(spdeshape_render::write_png(path, &frame)?)
}
