//! `spdeshape shapes run|classify`: a collection manifest and options turned into
//! `spdeshape_cohort::{run_shapes, summarize_shapes, classify_shapes}` settings.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use spdeshape_cohort::{
    classify_shapes, run_shapes, summarize_shapes, Event, Pairs, ShapeManifest,
    ShapesClassifySettings,
};
use spdeshape_landmarks::KernelSpec;
use spdeshape_learn::CvParams;
use spdeshape_pipeline::ShapeSettings;

use crate::args::{ClassifierNameArg, MassArg, MethodArg, ModeArg, ShapeFeatureArg};

/// `spdeshape shapes ...`.
#[derive(Subcommand)]
pub enum ShapesCommand {
    /// Run every shape of a collection manifest (columns id, mesh, label; meshes are
    /// triangle surfaces, tet meshes or point clouds) through the one-shape pipeline:
    /// spectrum, SIWKS, WKS, SIHKS, landmarks and saliency, a point sample. Resumable: done
    /// shapes are skipped, failures recorded and the others go on. Writes DIR/shapes/ID/,
    /// DIR/status/, DIR/shapes.tsv and .json, and (all done) DIR/labels.txt and
    /// DIR/points.npy for `gp cv --model nn-gp`.
    Run(RunArgs),
    /// Classify a collection: every pair of labels as its own problem (one-vs-one, with the
    /// mean row), per feature, landmark count and classifier; k-fold CV or the thesis's
    /// train/validation/test split. Writes BASE.tsv, BASE.json, BASE.png (the columns of
    /// `cohort classify`).
    Classify(ClassifyArgs),
}

/// Options of one shape (after `--` in `shapes run`).
#[derive(Args, Clone)]
pub struct ShapeOptions {
    /// Non-null eigenpairs (the null ones come with them).
    #[arg(short, default_value_t = ShapeSettings::new(PathBuf::new(), PathBuf::new()).eigenpairs)]
    k: usize,
    /// Mass matrix of the spectrum.
    #[arg(long, value_enum, default_value_t = MassArg(ShapeSettings::new(PathBuf::new(), PathBuf::new()).mass))]
    mass: MassArg,
    /// WKS and SIWKS energies.
    #[arg(long, default_value_t = ShapeSettings::new(PathBuf::new(), PathBuf::new()).energies)]
    energies: usize,
    /// Landmarks (at most the shape's vertices).
    #[arg(long, default_value_t = ShapeSettings::new(PathBuf::new(), PathBuf::new()).landmarks)]
    landmarks: usize,
    /// Landmark method (see `landmarks`).
    #[arg(long, value_enum, default_value_t = MethodArg(ShapeSettings::new(PathBuf::new(), PathBuf::new()).kernel.method))]
    method: MethodArg,
    /// Landmark neighbours B.
    #[arg(long)]
    neighbours: Option<usize>,
    /// Points sampled per shape for point networks (0: none).
    #[arg(long, default_value_t = ShapeSettings::new(PathBuf::new(), PathBuf::new()).points)]
    points: usize,
    /// Seed of the point sample.
    #[arg(long, default_value_t = ShapeSettings::new(PathBuf::new(), PathBuf::new()).seed)]
    seed: u64,
}

impl ShapeOptions {
    fn settings(&self) -> ShapeSettings {
        let mut s = ShapeSettings::new(PathBuf::new(), PathBuf::new());
        s.eigenpairs = self.k;
        s.mass = self.mass.into();
        s.energies = self.energies;
        s.landmarks = self.landmarks;
        s.kernel = KernelSpec::new(self.method.into()).with_neighbours(self.neighbours);
        s.points = self.points;
        s.seed = self.seed;
        s
    }
}

#[derive(clap::Parser)]
#[command(name = "shape options")]
struct OptionsOnly {
    #[command(flatten)]
    a: ShapeOptions,
}

/// The shape settings of the options after `--`.
fn settings_of_options(options: &[String]) -> Result<ShapeSettings> {
    let mut probe = vec!["shape"];
    probe.extend(options.iter().map(String::as_str));
    match <OptionsOnly as clap::Parser>::try_parse_from(&probe) {
        Ok(p) => Ok(p.a.settings()),
        Err(e) => bail!(
            "shape options after --: {}",
            crate::one_line(&e).trim_start_matches("error: ")
        ),
    }
}

#[derive(Args)]
pub struct RunArgs {
    /// The collection manifest (tab-separated: id, mesh, label, any other columns).
    manifest: PathBuf,
    /// Collection folder.
    #[arg(short, long)]
    output: PathBuf,
    /// Shapes run at the same time.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Run only these shapes (ids, comma-separated or repeated): their status records are
    /// written, the collection summary is not, and the exit status is non-zero if one failed.
    #[arg(long, value_delimiter = ',')]
    shape: Vec<String>,
    /// Options of every shape, after `--`: -k (30), --mass, --energies (100), --landmarks
    /// (250), --method (ppd), --neighbours, --points (1024), --seed (0).
    #[arg(last = true)]
    shape_options: Vec<String>,
}

#[derive(Args)]
pub struct ClassifyArgs {
    /// A collection folder written by `shapes run`.
    dir: PathBuf,
    /// Features, comma-separated (`eigenvalues` is the trivial baseline).
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = ShapesClassifySettings::default().features.into_iter().map(ShapeFeatureArg))]
    features: Vec<ShapeFeatureArg>,
    /// Landmark counts, comma-separated (0: every vertex, with --mode pca_axes).
    #[arg(long, value_delimiter = ',', default_values_t = ShapesClassifySettings::default().landmarks)]
    landmarks: Vec<usize>,
    /// Classifiers, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = ShapesClassifySettings::default().classifiers.into_iter().map(ClassifierNameArg))]
    classifier: Vec<ClassifierNameArg>,
    #[command(flatten)]
    gp: crate::gp::DgpArgs,
    /// How a landmark matrix becomes one vector.
    #[arg(long, value_enum, default_value_t = ModeArg(ShapesClassifySettings::default().mode))]
    mode: ModeArg,
    /// Pairs of labels: `all` (every pair, with the mean row), or A:B,C:D (the first of each
    /// positive).
    #[arg(long, default_value = "all")]
    pairs: String,
    /// The thesis's protocol: TRAIN/VALIDATION/TEST percentages (e.g. 90/5/5): 100/TEST
    /// folds, each the test set once per repetition, the next VALIDATION/TEST folds its
    /// validation set (early stopping of --classifier dgp). Without it: k-fold CV.
    #[arg(long, value_name = "TRAIN/VAL/TEST")]
    split: Option<String>,
    /// Folds of the k-fold CV.
    #[arg(long, default_value_t = CvParams::default().folds, conflicts_with = "split")]
    folds: usize,
    /// Repetitions (mean ± std over them).
    #[arg(long, default_value_t = CvParams::default().repeats)]
    repeats: usize,
    /// Seed of the fold assignment.
    #[arg(long, default_value_t = CvParams::default().seed)]
    seed: u64,
    /// z-score the features inside the training folds.
    #[arg(long, default_value_t = ShapesClassifySettings::default().standardize, action = clap::ArgAction::Set)]
    standardize: bool,
    /// Keep K principal components (fitted inside the training folds).
    #[arg(long, value_name = "K")]
    pca: Option<usize>,
    /// Choose SVM/AdaBoost hyperparameters by an inner 5-fold CV.
    #[arg(long)]
    tune: bool,
    /// Report base name: writes BASE.tsv, BASE.json, BASE.png.
    #[arg(short, long)]
    output: PathBuf,
}

/// `spdeshape shapes ...`.
pub fn run(cmd: ShapesCommand, quiet: bool) -> Result<()> {
    match cmd {
        ShapesCommand::Run(a) => run_cmd(a, quiet),
        ShapesCommand::Classify(a) => classify_cmd(a, quiet),
    }
}

fn run_cmd(a: RunArgs, quiet: bool) -> Result<()> {
    let manifest = ShapeManifest::read(&a.manifest)?;
    let template = settings_of_options(&a.shape_options)?;
    let n = if a.shape.is_empty() {
        manifest.shapes.len()
    } else {
        a.shape.len()
    };
    let pb = crate::spectrum::progress_bar(quiet, n as u64, "shapes");
    let observer = |e: &Event| match e {
        Event::Start { id } => pb.set_message(format!("running {id}")),
        Event::Done {
            id,
            ok,
            skipped,
            seconds,
        } => {
            pb.inc(1);
            let what = match (ok, skipped) {
                (true, true) => "done before, skipped".to_string(),
                (true, false) => format!("done in {seconds:.1} s"),
                (false, _) => format!("FAILED after {seconds:.1} s"),
            };
            pb.println(format!("  {id:<16} {what}"));
        }
    };
    let runs = run_shapes(&manifest, &a.output, &template, a.jobs, &a.shape, &observer)?;
    pb.finish_and_clear();
    if !a.shape.is_empty() {
        let failed: Vec<String> = runs
            .iter()
            .filter_map(|r| r.error.as_ref().map(|e| format!("{}: {e}", r.id)))
            .collect();
        if !failed.is_empty() {
            bail!(
                "shape {} (recorded in {})",
                failed.join("; shape "),
                a.output.join("status").display()
            );
        }
        return Ok(());
    }
    let summary = summarize_shapes(&manifest, &a.output)?;
    let table = a.output.join("shapes.tsv");
    let bad = summary.unfinished();
    if !bad.is_empty() {
        let first: Vec<String> = bad
            .iter()
            .take(3)
            .map(|r| {
                format!(
                    "{}: {}",
                    r.id,
                    r.error.clone().unwrap_or_else(|| r.status.clone())
                )
            })
            .collect();
        bail!(
            "{} of {} shapes did not finish ({}{}); see {}",
            bad.len(),
            summary.rows.len(),
            first.join("; "),
            if bad.len() > 3 { "; ..." } else { "" },
            table.display()
        );
    }
    if !quiet {
        println!("{} shapes done; {}", summary.rows.len(), table.display());
    }
    Ok(())
}

/// `A:B,C:D` or `all`.
fn parse_pairs(text: &str) -> Result<Pairs> {
    if text == "all" {
        return Ok(Pairs::All);
    }
    text.split(',')
        .map(|p| match p.split_once(':') {
            Some((a, b)) if !a.is_empty() && !b.is_empty() && a != b => {
                Ok((a.to_string(), b.to_string()))
            }
            _ => bail!("--pairs {p:?}: write all, or pairs of two labels as A:B,C:D"),
        })
        .collect::<Result<_>>()
        .map(Pairs::These)
}

fn classify_cmd(a: ClassifyArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let cv = match &a.split {
        Some(t) => CvParams::parse_split(t, a.repeats, a.seed).context("--split")?,
        None => CvParams {
            folds: a.folds,
            repeats: a.repeats,
            seed: a.seed,
            ..CvParams::default()
        },
    };
    let s = ShapesClassifySettings {
        features: a.features.iter().map(|f| f.0).collect(),
        landmarks: a.landmarks.clone(),
        classifiers: a.classifier.iter().map(|c| c.0).collect(),
        gp: a.gp.variants()?,
        mode: a.mode.into(),
        cv,
        standardize: a.standardize,
        pca: a.pca,
        tune: a.tune,
        pairs: parse_pairs(&a.pairs)?,
    };
    let report = classify_shapes(&a.dir, &s)?;
    let written = report.write(&a.output)?;
    if !quiet {
        for r in &report.rows {
            println!(
                "  {:<11} {:>5} {}-{}  ACC {:.3} ± {:.3}  SEN {:.3}  SPE {:.3}  AUC {:.3}  ({})",
                r.features,
                r.landmarks,
                r.positive,
                r.negative,
                r.acc.0,
                r.acc.1,
                r.sen.0,
                r.spe.0,
                r.auc.0,
                r.recipe
            );
        }
        for (id, why) in &report.excluded {
            println!("  left out {id}: {why}");
        }
        let names: Vec<String> = written.iter().map(|p| p.display().to_string()).collect();
        println!("{}", names.join(", "));
    }
    Ok(())
}
