//! `spdeshape cohort run|summarize|classify` and `spdeshape simulate cohort`: options and
//! printing; the work is in `spdeshape-cohort`.
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use spdeshape_cohort::{
    classify, run_cohort, simulate_cohort, summarize, thickness_t, ClassifyReport,
    ClassifySettings, Event, FeatureKind, Manifest, SimulateSettings, Subject, SubjectRunner,
};
use spdeshape_learn::{Classifier, CvParams};

use crate::args::{ClassifierNameArg, FeatureArg, ModeArg, PoolingArg, ResampleArg, SitesArg};

/// `spdeshape cohort ...`.
#[derive(Subcommand)]
pub enum CohortCommand {
    /// Run every subject of a manifest (TSV with id, pial, white, optional mask and label, any
    /// other column kept) through `spdeshape subject`, each in its own process and folder
    /// DIR/subjects/ID, `--jobs` at a time. Resumable: a rerun skips finished subjects and
    /// finished stages. A failing subject is recorded and the rest go on; the exit status is
    /// non-zero if any failed. Writes DIR/cohort.tsv and DIR/cohort.json (status, time, QC).
    Run(RunArgs),
    /// Write DIR/cohort.tsv and DIR/cohort.json from the subject folders alone (after a
    /// workflow engine ran `spdeshape subject` per subject).
    Summarize(SummarizeArgs),
    /// Classify the finished subjects of a cohort folder by repeated stratified k-fold CV and
    /// write REPORT.tsv, REPORT.json and REPORT.png (ROC curves; accuracy against landmarks).
    Classify(ClassifyArgs),
    /// Where the groups differ: a GLM at every template vertex (the feature against an
    /// intercept, the covariates and the group contrast, first group minus second), t,
    /// parametric p and Cohen's d, with Freedman-Lane permutation inference: FWE p by the
    /// maximum |t|, TFCE and its FWE p, and cluster-mass FWE. Writes BASE.{t,p,p_fwe,tfce,
    /// tfce_p_fwe,d}.shape.gii (NaN on the medial wall), BASE.clusters.tsv and BASE.json.
    Stats(StatsArgs),
    /// Write a manifest for `cohort run` from a FreeSurfer SUBJECTS_DIR: per subject and
    /// hemisphere surf/?h.pial (or ?h.pial.T1), ?h.white, ?h.sphere.reg (the sphere column)
    /// and label/?h.cortex.label (the mask), with the labels table's label and covariate
    /// columns. Subject folders without a labels row (fsaverage among them) are left out and
    /// named on stderr.
    Manifest(ManifestArgs),
    /// Write the feature tables `cohort classify` evaluates, for other learners (`gp train`,
    /// `gp cv`, your own): OUT/features_KIND_L{N}.npy (subjects by features, one per feature
    /// kind and landmark count), OUT/labels.txt (each row's group) and OUT/subjects.txt (each
    /// row's subject id), rows in the order of cohort.json; for per-vertex features
    /// OUT/vertices_KIND_L{N}.txt, the template vertex of each column.
    Features(FeaturesArgs),
}

#[derive(Args)]
pub struct StatsArgs {
    /// Cohort folder (with cohort.json).
    dir: PathBuf,
    /// The per-vertex feature.
    #[arg(long, value_enum, default_value = "thickness")]
    features: FeatureArg,
    /// For `--features field`: a per-vertex file in every subject folder.
    #[arg(long)]
    field: Option<String>,
    /// For `--features siwks|wks|sihks`: the descriptor's column (energy or frequency,
    /// 0-based) mapped at every template vertex.
    #[arg(long, default_value_t = 0)]
    column: usize,
    /// The two groups; the contrast is the first minus the second.
    #[arg(long, value_delimiter = ',', required = true)]
    groups: Vec<String>,
    /// Manifest columns in the model (comma-separated; numeric as they are, others one-hot).
    #[arg(long, value_delimiter = ',')]
    covariates: Vec<String>,
    #[command(flatten)]
    template: TemplateArgs,
    #[command(flatten)]
    annot: AnnotArgs,
    /// Permutations, the unpermuted one included (all distinct ones when there are fewer).
    #[arg(long, default_value_t = 5000)]
    permutations: usize,
    /// Seed of the permutations.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Cluster-forming threshold as a two-sided parametric p at the model's degrees of
    /// freedom.
    #[arg(long, default_value_t = 0.001, value_name = "P")]
    cluster_threshold: f64,
    /// TFCE extent: the area of the connected set (mm²) or its vertex count (MNE's).
    #[arg(long, value_enum, default_value = "area")]
    tfce_extent: TfceExtentArg,
    /// TFCE height power H.
    #[arg(long, default_value_t = 2.0)]
    tfce_h: f64,
    /// TFCE extent power E.
    #[arg(long, default_value_t = 1.0)]
    tfce_e: f64,
    /// TFCE integration steps: dh = max |t| / STEPS.
    #[arg(long, default_value_t = 100)]
    tfce_steps: usize,
    /// A manifest column of exchangeability blocks (permutations stay inside them), e.g.
    /// site.
    #[arg(long)]
    blocks: Option<String>,
    /// Output base name.
    #[arg(short, long)]
    output: PathBuf,
}

/// TFCE extent measures.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TfceExtentArg {
    /// Sum of vertex areas.
    Area,
    /// Vertex count.
    Count,
}

#[derive(Args)]
pub struct ManifestArgs {
    /// The FreeSurfer SUBJECTS_DIR.
    #[arg(long)]
    subjects_dir: PathBuf,
    /// Only these subjects, comma-separated (default: every subject folder with a labels
    /// row, or without --labels every subject folder but fsaverage*).
    #[arg(long, value_delimiter = ',')]
    subjects: Vec<String>,
    /// Hemispheres: one row per subject, or two (`both`: a subject's features join them).
    #[arg(long, value_enum, default_value = "lh")]
    hemi: HemiArg,
    /// Labels table (TSV): `id`, `label` and any other columns (age, sex, site, ...), which
    /// become the manifest's covariate columns.
    #[arg(long)]
    labels: Option<PathBuf>,
    /// The manifest to write.
    #[arg(short, long)]
    output: PathBuf,
}

/// Hemispheres of `cohort manifest`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum HemiArg {
    /// Left.
    Lh,
    /// Right.
    Rh,
    /// Both, two rows per subject.
    Both,
}

/// How per-vertex features of subjects with their own meshes are compared.
#[derive(Args)]
pub struct TemplateArgs {
    /// The template per-vertex features are resampled onto through each subject's sphere: a
    /// sphere file (fsaverage's surf/lh.sphere.reg, an fs_LR sphere, a subject's own) or a
    /// FreeSurfer subject folder such as $SUBJECTS_DIR/fsaverage. Without it, subjects must
    /// share one triangulation and vertices are paired by index.
    #[arg(long)]
    template: Option<PathBuf>,
    /// The template's cortex (a .label or per-vertex file), with a sphere file.
    #[arg(long, requires = "template")]
    template_mask: Option<PathBuf>,
    /// How values move onto the template.
    #[arg(long, value_enum, default_value = "barycentric")]
    resample: ResampleArg,
    /// Smooth on the template surface by the heat equation, FWHM in mm (0: none), as
    /// FreeSurfer's qcache does.
    #[arg(long, default_value_t = 0.0, value_name = "MM")]
    fwhm: f64,
}

/// An annotation on the template.
#[derive(Args)]
pub struct AnnotArgs {
    /// An annotation on the template's vertices (fsaverage's label/lh.aparc.annot, or a
    /// GIFTI label file): the regions of `--features regions` and the region of each
    /// cluster's peak; with two hemispheres a name holding `lh.` is read with `rh.` too.
    #[arg(long)]
    annot: Option<PathBuf>,
}

/// Where descriptor features are sampled.
#[derive(Args)]
pub struct SitesArgs {
    /// Where siwks, wks and sihks are sampled: each subject's own landmarks, or --landmarks
    /// N template vertices (the same places in every subject; use --mode concat to keep
    /// them in order).
    #[arg(long, value_enum, default_value = "landmarks")]
    descriptors_at: SitesArg,
}

impl TemplateArgs {
    fn apply(&self, s: &mut ClassifySettings) {
        s.template = self
            .template
            .as_ref()
            .map(|p| spdeshape_cohort::TemplateSource {
                path: p.clone(),
                mask: self.template_mask.clone(),
            });
        s.resample = self.resample.into();
        s.fwhm = self.fwhm;
    }
}

#[derive(Args)]
pub struct FeaturesArgs {
    /// Cohort folder (with cohort.json).
    dir: PathBuf,
    /// Feature kinds, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "siwks")]
    features: Vec<FeatureArg>,
    /// Landmark counts, comma-separated (thickness: template vertices, 0 = all; thfs: unused).
    #[arg(long, value_delimiter = ',', default_value = "200")]
    landmarks: Vec<usize>,
    /// Groups by label, comma-separated: the finished subjects of these groups are the rows.
    #[arg(long, value_delimiter = ',', required = true)]
    groups: Vec<String>,
    /// How a landmark matrix becomes one vector.
    #[arg(long, value_enum, default_value = "pca-axes")]
    mode: ModeArg,
    /// For `--features field`: a per-vertex file in every subject folder (e.g. curv.shape.gii).
    #[arg(long)]
    field: Option<String>,
    #[command(flatten)]
    template: TemplateArgs,
    #[command(flatten)]
    sites: SitesArgs,
    #[command(flatten)]
    annot: AnnotArgs,
    /// Output folder.
    #[arg(short, long)]
    output: PathBuf,
}

/// `spdeshape simulate ...`.
#[derive(Subcommand)]
pub enum SimulateCommand {
    /// A cohort with a known answer from one pial/white pair: N subjects per group, each a
    /// smooth random deformation of the anatomy; the first group's cortex thinned in a region
    /// (pial moved towards white). Writes the surfaces, manifest.tsv (for `cohort run`),
    /// region.npy (the true thinning weights) and simulate.json.
    Cohort(SimulateArgs),
    /// A labelled shape set for classifiers: each template surface is a class, its
    /// instances seeded near-isometric deformations (bending, stretching, rigid motion and
    /// scale, vertex jitter); features are SIWKS at PPD landmarks. Writes labels.txt and, per
    /// landmark count L, features_L{L}_concat.npy and features_L{L}_pca_axes.npy (rows in
    /// the order of labels.txt), and shapes.json (the settings).
    Shapes(SimulateShapesArgs),
}

#[derive(Args)]
pub struct SimulateShapesArgs {
    /// Template surfaces, each a class named after its file (or NAME=PATH).
    #[arg(required = true, num_args = 2..)]
    templates: Vec<String>,
    /// Output folder.
    #[arg(short, long)]
    output: PathBuf,
    /// Instances per template.
    #[arg(long, default_value_t = 10)]
    instances: usize,
    /// Landmark counts (one feature table per count and mode).
    #[arg(long, value_delimiter = ',', default_value = "10,20")]
    landmarks: Vec<usize>,
    /// Non-null eigenpairs of each instance.
    #[arg(long, default_value_t = 30)]
    eigenpairs: usize,
    /// SIWKS energies.
    #[arg(long, default_value_t = 100)]
    energies: usize,
    /// Largest bending angle across the diagonal (radians).
    #[arg(long, default_value_t = 0.4)]
    bend: f64,
    /// Largest relative stretch.
    #[arg(long, default_value_t = 0.05)]
    stretch: f64,
    /// Vertex jitter relative to the mean edge length.
    #[arg(long, default_value_t = 0.02)]
    jitter: f64,
    /// Seed of the deformations.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Also sample this many points uniformly from each instance's surface: points.npy
    /// (instances by 3 x points: x, y, z of each point in turn).
    #[arg(long, default_value_t = 0)]
    points: usize,
}

#[derive(Args)]
pub struct RunArgs {
    /// The manifest (tab-separated, header row).
    manifest: PathBuf,
    /// Cohort folder.
    #[arg(short, long)]
    output: PathBuf,
    /// Subjects run at the same time.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Options for every subject, after `--`, as `spdeshape subject` takes them (e.g.
    /// `-- --faces 120000 -k 50`); the surfaces, mask and folder come from the manifest.
    #[arg(last = true)]
    subject_options: Vec<String>,
}

#[derive(Args)]
pub struct SummarizeArgs {
    /// The manifest.
    manifest: PathBuf,
    /// Cohort folder.
    #[arg(short, long)]
    output: PathBuf,
}

#[derive(Args)]
pub struct ClassifyArgs {
    /// Cohort folder (with cohort.json).
    dir: PathBuf,
    /// Feature kinds, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "siwks")]
    features: Vec<FeatureArg>,
    /// Landmark counts, comma-separated (thickness: template vertices, 0 = all; thfs: unused).
    #[arg(long, value_delimiter = ',', default_value = "200")]
    landmarks: Vec<usize>,
    /// Classifiers, comma-separated; default: adaboost for thfs, svm for the others.
    #[arg(long, value_enum, value_delimiter = ',')]
    classifier: Vec<ClassifierNameArg>,
    #[command(flatten)]
    gp: crate::gp::DgpArgs,
    /// Groups by label, comma-separated; the first of each pair is the positive class (name the
    /// more impaired group first). Three or more: every pair, one-vs-one.
    #[arg(long, value_delimiter = ',', required = true)]
    groups: Vec<String>,
    /// Folds.
    #[arg(long, default_value_t = 10)]
    folds: usize,
    /// Repetitions of the k-fold CV (mean ± std over them).
    #[arg(long, default_value_t = 10)]
    repeats: usize,
    /// Seed of the fold assignment.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Plain (MATLAB cvpartition-like) folds instead of stratified ones.
    #[arg(long)]
    no_stratify: bool,
    /// How a landmark matrix becomes one vector.
    #[arg(long, value_enum, default_value = "pca-axes")]
    mode: ModeArg,
    /// z-score the features (inside the training folds).
    #[arg(long)]
    standardize: bool,
    /// Keep K principal components of the features (fitted inside the training folds).
    #[arg(long, value_name = "K")]
    pca: Option<usize>,
    /// Choose hyperparameters by an inner 5-fold CV on each training set.
    #[arg(long)]
    tune: bool,
    /// Grouped-tHFS pooling: the segment codes concatenated, or the largest |code| per atom.
    #[arg(long, value_enum, default_value = "concat")]
    pooling: PoolingArg,
    /// For `--features field`: a per-vertex file in every subject folder (e.g. curv.shape.gii).
    #[arg(long)]
    field: Option<String>,
    #[command(flatten)]
    template: TemplateArgs,
    #[command(flatten)]
    sites: SitesArgs,
    #[command(flatten)]
    annot: AnnotArgs,
    /// Manifest columns regressed out of every feature inside each training fold
    /// (comma-separated; numeric as they are, others one-hot).
    #[arg(long, value_delimiter = ',')]
    covariates: Vec<String>,
    /// Report base name: writes BASE.tsv, BASE.json, BASE.png.
    #[arg(short, long)]
    output: PathBuf,
}

#[derive(Args)]
pub struct SimulateArgs {
    /// Template pial surface.
    #[arg(long)]
    pial: PathBuf,
    /// Template white surface.
    #[arg(long)]
    white: PathBuf,
    /// Output folder.
    #[arg(short, long)]
    output: PathBuf,
    /// Group labels, comma-separated; the first is thinned.
    #[arg(long, value_delimiter = ',', default_value = "AD,CU")]
    groups: Vec<String>,
    /// Subjects per group.
    #[arg(long, default_value_t = 20)]
    per_group: usize,
    /// Thickness fraction removed at the region centre.
    #[arg(long, default_value_t = 0.3)]
    effect: f64,
    /// Per-subject relative spread of the effect.
    #[arg(long, default_value_t = 0.2)]
    spread: f64,
    /// Region centre vertex (default: the lowest cortex vertex, inferior temporal).
    #[arg(long)]
    center: Option<usize>,
    /// Region radius (mm).
    #[arg(long, default_value_t = 20.0)]
    radius: f64,
    /// Deformation amplitude (mm).
    #[arg(long, default_value_t = 1.5)]
    amplitude: f64,
    /// Deformation wavelength (mm).
    #[arg(long, default_value_t = 80.0)]
    wavelength: f64,
    /// Seed.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Give every subject a triangulation of its own (a decimated vertex subset of the
    /// template, in an order of its own) and write a FreeSurfer SUBJECTS_DIR
    /// (OUT/subjects/ID/surf/?h.pial, ?h.white, ?h.sphere.reg, label/?h.cortex.label), the
    /// labels table OUT/labels.tsv and the template folder OUT/template; needs --sphere.
    #[arg(long, requires = "sphere")]
    native: bool,
    /// The template's registered sphere (vertex-corresponding to --pial), for --native.
    #[arg(long)]
    sphere: Option<PathBuf>,
    /// Hemisphere of the --native files.
    #[arg(long, default_value = "lh")]
    hemi: String,
    /// Fraction of the template's triangles each --native subject keeps: LOW,HIGH.
    #[arg(long, value_delimiter = ',', num_args = 2, default_values_t = [0.6, 0.9])]
    keep: Vec<f64>,
}

/// Runs each subject as `spdeshape subject` in a child process: a crash, an abort or a kill
/// (out of memory) of one subject is that subject's failure, not the cohort's.
struct ChildProcess {
    exe: PathBuf,
    options: Vec<String>,
}

impl SubjectRunner for ChildProcess {
    fn run(&self, s: &Subject, outdir: &Path) -> Result<(), String> {
        let mut c = Command::new(&self.exe);
        c.arg("--quiet")
            .arg("subject")
            .arg("--pial")
            .arg(&s.pial)
            .arg("--white")
            .arg(&s.white);
        if let Some(m) = &s.mask {
            c.arg("--mask").arg(m);
        }
        c.arg("-o").arg(outdir).args(&self.options);
        let out = c
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .output()
            .map_err(|e| format!("cannot start {}: {e}", self.exe.display()))?;
        if out.status.success() {
            return Ok(());
        }
        let text = String::from_utf8_lossy(&out.stderr);
        let last = text
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .map(|l| l.trim().trim_start_matches("error: ").to_string());
        #[cfg(unix)]
        {
            use std::os::unix::process::ExitStatusExt;
            if let Some(sig) = out.status.signal() {
                return Err(format!(
                    "the subject process was killed by signal {sig}{}",
                    if sig == 9 {
                        " (out of memory, or killed by hand)"
                    } else {
                        ""
                    }
                ));
            }
        }
        Err(last.unwrap_or_else(|| format!("the subject process exited with {}", out.status)))
    }
    fn settings(&self) -> String {
        self.options.join(" ")
    }
}

/// `spdeshape cohort ...`.
pub fn run(cmd: CohortCommand, quiet: bool) -> Result<()> {
    match cmd {
        CohortCommand::Run(a) => run_cmd(a, quiet),
        CohortCommand::Summarize(a) => {
            let m = Manifest::read(&a.manifest)?;
            let s = summarize(&m, &a.output)?;
            report_status(&s, &a.output, quiet)
        }
        CohortCommand::Classify(a) => classify_cmd(a, quiet),
        CohortCommand::Features(a) => features_cmd(a, quiet),
        CohortCommand::Manifest(a) => manifest_cmd(a, quiet),
        CohortCommand::Stats(a) => stats_cmd(a, quiet),
    }
}

fn run_cmd(a: RunArgs, quiet: bool) -> Result<()> {
    let manifest = Manifest::read(&a.manifest)?;
    for o in &a.subject_options {
        let name = o.split('=').next().unwrap_or(o);
        if ["--pial", "--white", "--mask", "-o", "--output"].contains(&name) {
            bail!("{o} comes from the manifest; leave it out of the subject options after --");
        }
    }
    // The subject options are checked once, before any subject runs.
    let mut probe = vec![
        "spdeshape",
        "subject",
        "--pial",
        "p",
        "--white",
        "w",
        "-o",
        "o",
    ];
    probe.extend(a.subject_options.iter().map(String::as_str));
    if let Err(e) = <crate::Cli as clap::Parser>::try_parse_from(&probe) {
        bail!(
            "subject options after --: {}",
            crate::one_line(&e).trim_start_matches("error: ")
        );
    }
    let runner = ChildProcess {
        exe: std::env::current_exe().context("cannot find the spdeshape executable")?,
        options: a.subject_options.clone(),
    };
    let n = manifest.subjects.len();
    let pb = crate::spectrum::progress_bar(quiet, n as u64, "subjects");
    let summary = run_cohort(&manifest, &a.output, &runner, a.jobs, &|e| match e {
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
    })?;
    pb.finish_and_clear();
    report_status(&summary, &a.output, quiet)
}

fn report_status(s: &spdeshape_cohort::CohortSummary, dir: &Path, quiet: bool) -> Result<()> {
    let bad = s.unfinished();
    let table = dir.join("cohort.tsv");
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
            "{} of {} subjects did not finish ({}{}); see {}",
            bad.len(),
            s.rows.len(),
            first.join("; "),
            if bad.len() > 3 { "; ..." } else { "" },
            table.display()
        );
    }
    if !quiet {
        println!("{} subjects done; {}", s.rows.len(), table.display());
    }
    Ok(())
}

/// The encoded file of a table of `values.len() / dim` rows by `dim` columns (one vector field
/// `name`), for [`write_folder`].
pub fn table_files(
    path: &Path,
    name: &str,
    dim: usize,
    values: Vec<f64>,
) -> Result<Vec<(PathBuf, Vec<u8>)>> {
    let mut fs = spdeshape_mesh::Fields::new(values.len() / dim.max(1), false);
    fs.insert(spdeshape_mesh::Field::vector(name, dim, values))?;
    Ok(spdeshape_io::files_of(
        path,
        &spdeshape_io::Data::Fields(fs),
        &Default::default(),
    )?)
}

/// Creates `dir` and writes every file into it, all renamed into place together.
pub fn write_folder(dir: &Path, files: &[(PathBuf, Vec<u8>)]) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    spdeshape_io::write_all(files)?;
    Ok(())
}

fn stats_cmd(a: StatsArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let mut s = spdeshape_cohort::StatsSettings::new(a.features.into(), a.groups.clone());
    s.field = a.field.clone();
    s.column = a.column;
    s.covariates = a.covariates.clone();
    let mut cs = ClassifySettings::new(Vec::new(), Vec::new());
    a.template.apply(&mut cs);
    (s.template, s.resample, s.fwhm) = (cs.template, cs.resample, cs.fwhm);
    s.blocks = a.blocks.clone();
    s.annot = a.annot.annot.clone();
    s.inference = spdeshape_stats::InferenceSettings {
        permutations: a.permutations,
        seed: a.seed,
        cluster_p: a.cluster_threshold,
        tfce_h: a.tfce_h,
        tfce_e: a.tfce_e,
        tfce_steps: a.tfce_steps,
        tfce_extent: match a.tfce_extent {
            TfceExtentArg::Area => spdeshape_stats::Extent::Area,
            TfceExtentArg::Count => spdeshape_stats::Extent::Count,
        },
    };
    let pb = crate::spectrum::progress_bar(quiet, a.permutations as u64, "permutations");
    let r = spdeshape_cohort::group_stats(&a.dir, &s, &|_| pb.inc(1))?;
    pb.finish_and_clear();
    let written = spdeshape_cohort::write_stats(&a.output, &s, &r, Some(&a.dir))?;
    if !quiet {
        let inf = &r.inference;
        let sig = |p: &[f64]| p.iter().filter(|&&x| x < 0.05).count();
        println!(
            "{} vertices, {} + {} subjects, df {}; {} permutations{}; FWE p < 0.05: {} vertices by max |t|, {} by TFCE; {} clusters at |t| > {:.3}, {} with FWE p < 0.05",
            r.analysed,
            r.group_sizes.0,
            r.group_sizes.1,
            inf.maps.df,
            inf.permutations,
            if inf.exhaustive { " (all distinct ones)" } else { "" },
            sig(&inf.p_fwe),
            sig(&inf.tfce_p_fwe),
            inf.clusters.len(),
            inf.cluster_t,
            inf.clusters.iter().filter(|c| c.p_fwe < 0.05).count()
        );
        println!("{} files, e.g. {}", written.len(), written[0].display());
    }
    Ok(())
}

fn manifest_cmd(a: ManifestArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let hemis: &[&str] = match a.hemi {
        HemiArg::Lh => &["lh"],
        HemiArg::Rh => &["rh"],
        HemiArg::Both => &["lh", "rh"],
    };
    let only = (!a.subjects.is_empty()).then_some(a.subjects.as_slice());
    let m = spdeshape_cohort::freesurfer::manifest_from_subjects_dir(
        &a.subjects_dir,
        only,
        hemis,
        a.labels.as_deref(),
    )?;
    spdeshape_io::write_bytes(&a.output, m.text.as_bytes())?;
    if !quiet {
        for (id, why) in &m.left_out {
            eprintln!("left out {id}: {why}");
        }
        println!(
            "{}: {} subjects, {} rows",
            a.output.display(),
            m.subjects,
            m.rows
        );
    }
    Ok(())
}

fn features_cmd(a: FeaturesArgs, quiet: bool) -> Result<()> {
    let mut s = ClassifySettings::new(
        a.features.iter().map(|&f| f.into()).collect(),
        a.groups.clone(),
    );
    s.landmarks = a.landmarks.clone();
    s.mode = a.mode.into();
    s.field = a.field.clone();
    a.template.apply(&mut s);
    s.descriptors_at = a.sites.descriptors_at.into();
    s.annot = a.annot.annot.clone();
    let t = spdeshape_cohort::feature_tables(&a.dir, &s)?;
    let mut files: Vec<(PathBuf, Vec<u8>)> = Vec::new();
    let rows = t.ids.len();
    for table in &t.tables {
        let (n, d) = (table.x.nrows(), table.x.ncols());
        let values: Vec<f64> = (0..n)
            .flat_map(|i| (0..d).map(move |j| (i, j)))
            .map(|(i, j)| table.x[(i, j)])
            .collect();
        let path = a.output.join(format!(
            "features_{}_L{}.npy",
            table.kind.name(),
            table.landmarks
        ));
        files.extend(table_files(&path, "features", d, values)?);
        if !table.vertices.is_empty() {
            let list: String = table.vertices.iter().map(|v| format!("{v}\n")).collect();
            files.push((
                a.output.join(format!(
                    "vertices_{}_L{}.txt",
                    table.kind.name(),
                    table.landmarks
                )),
                list.into_bytes(),
            ));
        }
    }
    let labels: String = t
        .labels
        .iter()
        .map(|&g| format!("{}\n", t.groups[g]))
        .collect();
    files.push((a.output.join("labels.txt"), labels.into_bytes()));
    let ids: String = t.ids.iter().map(|id| format!("{id}\n")).collect();
    files.push((a.output.join("subjects.txt"), ids.into_bytes()));
    write_folder(&a.output, &files)?;
    if !quiet {
        println!(
            "{rows} subjects ({} excluded), {} feature tables in {}",
            t.excluded.len(),
            t.tables.len(),
            a.output.display()
        );
    }
    Ok(())
}

fn classify_cmd(a: ClassifyArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let mut s = ClassifySettings::new(
        a.features.iter().map(|&f| f.into()).collect(),
        a.groups.clone(),
    );
    s.landmarks = a.landmarks.clone();
    s.classifiers = a.classifier.iter().map(|c| c.0).collect();
    a.gp.apply(&mut s.gp)?;
    s.mode = a.mode.into();
    s.cv = CvParams {
        folds: a.folds,
        repeats: a.repeats,
        seed: a.seed,
        stratified: !a.no_stratify,
    };
    s.standardize = a.standardize;
    s.pca = a.pca;
    s.tune = a.tune;
    s.pooling = a.pooling.into();
    s.field = a.field.clone();
    a.template.apply(&mut s);
    s.descriptors_at = a.sites.descriptors_at.into();
    s.annot = a.annot.annot.clone();
    s.covariates = a.covariates.clone();
    let report = classify(&a.dir, &s)?;
    report.write(&a.output)?;
    let summary = spdeshape_cohort::CohortSummary::read(&a.dir)?;
    spdeshape_cohort::report::write_cohort_report(&a.dir, &summary, Some(&report))?;
    let png = spdeshape_spectrum::store::path_with(&a.output, "png");
    plot_report(&png, &report)?;
    let mut written = vec![
        spdeshape_spectrum::store::path_with(&a.output, "tsv"),
        spdeshape_spectrum::store::path_with(&a.output, "json"),
        png,
        a.dir.join("report.html"),
    ];
    if s.features.contains(&FeatureKind::Thickness) {
        let t = thickness_t(&a.dir, &s, &a.groups[0], &a.groups[1])?;
        let path = spdeshape_spectrum::store::path_with(&a.output, "thickness_t.npy");
        let mut fs = spdeshape_mesh::Fields::new(t.len(), false);
        fs.insert(spdeshape_mesh::Field::scalar("thickness_t", t))?;
        spdeshape_io::write(&path, &spdeshape_io::Data::Fields(fs), &Default::default())?;
        spdeshape_pipeline::sidecar::write(
            &path,
            "cohort classify",
            &[
                (
                    "vertices",
                    report.settings["correspondence"]
                        .as_str()
                        .unwrap_or_default()
                        .to_string(),
                ),
                ("statistic", "Welch t, first group minus second".into()),
                (
                    "medial_wall",
                    "NaN (and every vertex that is NaN in some subject)".into(),
                ),
            ],
        )?;
        written.push(spdeshape_pipeline::sidecar::path_of(&path));
        written.push(path);
    }
    if !quiet {
        for r in &report.rows {
            println!(
                "  {:<9} {:>5} {}-{}  ACC {:.3} ± {:.3}  SEN {:.3}  SPE {:.3}  AUC {:.3}  ({})",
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

/// Left: the ROC curve of each row (first repetition). Right: accuracy (mean ± std) against
/// the landmark count, one line per feature kind, classifier and pair.
fn plot_report(path: &Path, r: &ClassifyReport) -> Result<()> {
    use plotters::prelude::*;
    crate::plot::write_png(path, (1400, 600), |root| {
        let err = crate::plot::err(path);
        let (left, right) = root.split_horizontally(700);
        let mut roc = ChartBuilder::on(&left)
            .caption(
                "ROC (first repetition, out-of-fold scores)",
                ("sans-serif", 18),
            )
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0f64..1f64, 0f64..1f64)
            .map_err(|e| err(&e))?;
        roc.configure_mesh()
            .x_desc("false positive rate")
            .y_desc("true positive rate")
            .draw()
            .map_err(|e| err(&e))?;
        roc.draw_series(LineSeries::new([(0.0, 0.0), (1.0, 1.0)], BLACK.mix(0.3)))
            .map_err(|e| err(&e))?;
        for (i, row) in r.rows.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            roc.draw_series(LineSeries::new(
                row.roc.iter().copied(),
                color.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
            .label(format!(
                "{} {} {}-{} AUC {:.2}",
                row.features, row.landmarks, row.positive, row.negative, row.auc.0
            ))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        }
        roc.configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| err(&e))?;
        let lmax = r.rows.iter().map(|x| x.landmarks).max().unwrap_or(1).max(1) as f64;
        let mut acc = ChartBuilder::on(&right)
            .caption(
                "Accuracy against landmarks (mean ± std over repetitions)",
                ("sans-serif", 18),
            )
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0f64..lmax * 1.05, 0f64..1.02f64)
            .map_err(|e| err(&e))?;
        acc.configure_mesh()
            .x_desc("landmarks (0 = all vertices)")
            .y_desc("accuracy")
            .draw()
            .map_err(|e| err(&e))?;
        let mut keys: Vec<(String, String)> = Vec::new();
        for row in &r.rows {
            let k = (
                row.features.to_string(),
                format!("{} {}-{}", row.recipe, row.positive, row.negative),
            );
            if !keys.contains(&k) {
                keys.push(k);
            }
        }
        for (i, k) in keys.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            let pts: Vec<(f64, f64, f64)> = r
                .rows
                .iter()
                .filter(|row| {
                    row.features == k.0
                        && format!("{} {}-{}", row.recipe, row.positive, row.negative) == k.1
                })
                .map(|row| (row.landmarks as f64, row.acc.0, row.acc.1))
                .collect();
            acc.draw_series(LineSeries::new(
                pts.iter().map(|p| (p.0, p.1)),
                color.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
            .label(format!("{}: {}", k.0, k.1))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
            acc.draw_series(pts.iter().map(|p| {
                ErrorBar::new_vertical(p.0, p.1 - p.2, p.1, p.1 + p.2, color.stroke_width(1), 8)
            }))
            .map_err(|e| err(&e))?;
            acc.draw_series(
                pts.iter()
                    .map(|p| Circle::new((p.0, p.1), 4, color.filled())),
            )
            .map_err(|e| err(&e))?;
        }
        acc.configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| err(&e))?;
        Ok(())
    })
}

/// `spdeshape simulate ...`.
pub fn simulate(cmd: SimulateCommand, quiet: bool) -> Result<()> {
    let a = match cmd {
        SimulateCommand::Cohort(a) => a,
        SimulateCommand::Shapes(a) => return simulate_shapes(a, quiet),
    };
    let mut s = SimulateSettings::new(a.pial, a.white, a.output);
    s.groups = a.groups;
    s.per_group = a.per_group;
    s.effect = a.effect;
    s.spread = a.spread;
    s.center = a.center;
    s.radius = a.radius;
    s.amplitude = a.amplitude;
    s.wavelength = a.wavelength;
    s.seed = a.seed;
    if a.native {
        let mut n = spdeshape_cohort::simulate::Native::new(a.sphere.clone().unwrap_or_default());
        n.hemi = a.hemi.clone();
        n.keep = (a.keep[0], a.keep[1]);
        s.native = Some(n);
    } else if a.sphere.is_some() {
        bail!("--sphere is for --native cohorts");
    }
    let m = simulate_cohort(&s)?;
    if !quiet {
        println!(
            "{} subjects; {} {}",
            s.per_group * s.groups.len(),
            if a.native {
                "SUBJECTS_DIR subjects/, template template/, labels"
            } else {
                "manifest"
            },
            m.display()
        );
    }
    Ok(())
}

#[derive(Args)]
pub struct BenchClassifyArgs {
    /// Subjects (half positive).
    #[arg(long, default_value_t = 500)]
    subjects: usize,
    /// Features per subject.
    #[arg(long, default_value_t = 5000)]
    features: usize,
    /// Folds.
    #[arg(long, default_value_t = 10)]
    folds: usize,
    /// Repetitions.
    #[arg(long, default_value_t = 10)]
    repeats: usize,
}

/// `spdeshape bench classify`: repeated k-fold CV on synthetic features (uniform noise, the
/// positives shifted by 0.3 in 1% of the features), linear SVM and AdaBoost.
pub fn bench_classify(a: BenchClassifyArgs) -> Result<()> {
    use rand::{Rng, SeedableRng};
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let y: Vec<bool> = (0..a.subjects).map(|i| i % 2 == 0).collect();
    let informative = (a.features / 100).max(1);
    let x = faer::Mat::<f64>::from_fn(a.subjects, a.features, |i, j| {
        r.random_range(-1.0..1.0) + if y[i] && j < informative { 0.3 } else { 0.0 }
    });
    let cv = CvParams {
        folds: a.folds,
        repeats: a.repeats,
        ..Default::default()
    };
    println!(
        "{} subjects x {} features, {} x {}-fold stratified CV, {} threads",
        a.subjects,
        a.features,
        a.repeats,
        a.folds,
        rayon_threads()
    );
    for c in [Classifier::LINEAR_SVM, Classifier::ADABOOST] {
        let t = std::time::Instant::now();
        let rep =
            spdeshape_learn::cross_validate(x.as_ref(), &y, &spdeshape_learn::Recipe::new(c), &cv)?;
        println!(
            "  {:<55} {:8.2} s   ACC {:.3} ± {:.3}  AUC {:.3}",
            c.describe(),
            t.elapsed().as_secs_f64(),
            rep.mean.acc,
            rep.std.acc,
            rep.mean.auc
        );
    }
    Ok(())
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

#[derive(Args)]
pub struct BenchCohortArgs {
    /// Template pial surface.
    #[arg(long, default_value = "tests/data/fsaverage5/pial_left.gii.gz")]
    pial: PathBuf,
    /// Template white surface.
    #[arg(long, default_value = "tests/data/fsaverage5/white_left.gii.gz")]
    white: PathBuf,
    /// Subjects per group (AD thinned, CU not).
    #[arg(long, default_value_t = 20)]
    per_group: usize,
    /// Thinning at the region centre.
    #[arg(long, default_value_t = 0.3)]
    effect: f64,
    /// Subjects at a time.
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Cohort folder (kept; default: a temporary folder).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Subjects with triangulations of their own (`simulate cohort --native`), through
    /// `cohort manifest` and compared on the template through their spheres; needs
    /// --sphere.
    #[arg(long)]
    native: bool,
    /// The template's registered sphere, for --native.
    #[arg(long, default_value = "tests/data/fsaverage5/sphere_left.gii.gz")]
    sphere: PathBuf,
    /// Options for every subject after `--` (default: the subject defaults).
    #[arg(last = true)]
    subject_options: Vec<String>,
}

/// `spdeshape bench cohort`: simulate, `cohort run`, `cohort classify`; per-subject and total
/// times, and the thesis's Tables 2-5 in form on the simulated cohort.
pub fn bench_cohort(a: BenchCohortArgs) -> Result<()> {
    let tmp = tempfile::tempdir()?;
    let dir = a.output.clone().unwrap_or_else(|| tmp.path().to_path_buf());
    let t_all = std::time::Instant::now();
    let mut s = SimulateSettings::new(a.pial.clone(), a.white.clone(), dir.join("sim"));
    s.per_group = a.per_group;
    s.effect = a.effect;
    if a.native {
        s.native = Some(spdeshape_cohort::simulate::Native::new(a.sphere.clone()));
    }
    let written = simulate_cohort(&s)?;
    let t_sim = t_all.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let manifest = if a.native {
        let m = spdeshape_cohort::freesurfer::manifest_from_subjects_dir(
            &dir.join("sim").join("subjects"),
            None,
            &["lh"],
            Some(&written),
        )?;
        let path = dir.join("cohort.tsv");
        spdeshape_io::write_bytes(&path, m.text.as_bytes())?;
        Manifest::read(&path)?
    } else {
        Manifest::read(&written)?
    };
    let t_manifest = t.elapsed().as_secs_f64();
    let template = a.native.then(|| spdeshape_cohort::TemplateSource {
        path: dir.join("sim").join("template"),
        mask: None,
    });
    let runner = ChildProcess {
        exe: std::env::current_exe().context("cannot find the spdeshape executable")?,
        options: a.subject_options.clone(),
    };
    let out = dir.join("cohort");
    let t = std::time::Instant::now();
    let summary = run_cohort(&manifest, &out, &runner, a.jobs, &|_| {})?;
    let t_run = t.elapsed().as_secs_f64();
    println!(
        "{} subjects from {} ({} vertices per surface{}), --jobs {}, subject options [{}]",
        summary.rows.len(),
        a.pial.display(),
        summary
            .rows
            .first()
            .and_then(|_| spdeshape_pipeline::read_surface(&a.pial).ok())
            .map_or(0, |m| m.n_vertices()),
        if a.native {
            "; each subject re-triangulated, its own vertex count"
        } else {
            ""
        },
        a.jobs,
        a.subject_options.join(" ")
    );
    println!("\n| subject | status | seconds | input vertices | vertices | tets |\n|---|---|---|---|---|---|");
    for (r, m) in summary.rows.iter().zip(&manifest.subjects) {
        println!(
            "| {} | {} | {:.1} | {} | {} | {} |",
            r.id,
            r.status,
            r.seconds,
            spdeshape_pipeline::read_surface(&m.pial).map_or(0, |p| p.n_vertices()),
            r.qc.vertices.unwrap_or(0),
            r.qc.tets.unwrap_or(0)
        );
    }
    let times: Vec<f64> = summary.rows.iter().map(|r| r.seconds).collect();
    let mean = times.iter().sum::<f64>() / times.len().max(1) as f64;
    let t = std::time::Instant::now();
    let groups = vec!["AD".to_string(), "CU".to_string()];
    let settings = |features: Vec<FeatureKind>, landmarks: Vec<usize>| {
        let mut cs = ClassifySettings::new(features, groups.clone());
        cs.landmarks = landmarks;
        cs.template = template.clone();
        cs
    };
    let table = |features: Vec<FeatureKind>, landmarks: Vec<usize>| -> Result<ClassifyReport> {
        Ok(classify(&out, &settings(features, landmarks))?)
    };
    let mut tables = vec![
        (
            "Tables 2-3 in form: tHFS (grouped, AdaBoost) and thickness (linear SVM, all vertices)",
            table(vec![FeatureKind::Thfs, FeatureKind::Thickness], vec![0])?,
        ),
        (
            "Table 4 in form: SIWKS at PPD landmarks (linear SVM, pca_axes); 0 = Full",
            table(vec![FeatureKind::Siwks], vec![0, 100, 150, 200])?,
        ),
        (
            "Table 5 in form: WKS at PPD landmarks (linear SVM, pca_axes); 0 = Global",
            table(vec![FeatureKind::Wks], vec![0, 50, 100, 200])?,
        ),
    ];
    if a.native {
        let mut cs = settings(vec![FeatureKind::Siwks], vec![100, 200]);
        cs.descriptors_at = spdeshape_cohort::Sites::Template;
        cs.mode = spdeshape_learn::Mode::Concat;
        tables.push((
            "SIWKS at template vertices (linear SVM, concat)",
            classify(&out, &cs)?,
        ));
    }
    let t_classify = t.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let tmap = thickness_t(
        &out,
        &settings(vec![FeatureKind::Thickness], vec![0]),
        "AD",
        "CU",
    )?;
    let t_tmap = t.elapsed().as_secs_f64();
    for (title, rep) in &tables {
        println!("\n{title}\n\n| features | landmarks | ACC | SEN (AD) | SPE (CU) | AUC |\n|---|---|---|---|---|---|");
        for r in &rep.rows {
            println!(
                "| {} | {} | {:.3} ± {:.3} | {:.3} | {:.3} | {:.3} |",
                r.features, r.landmarks, r.acc.0, r.acc.1, r.sen.0, r.spe.0, r.auc.0
            );
        }
    }
    println!(
        "\nsimulate {t_sim:.1} s; manifest {t_manifest:.2} s; cohort run {t_run:.1} s ({mean:.1} s per subject, {} done); cohort classify ({} tables, 10 x 10-fold) {t_classify:.1} s; thickness t-map ({} vertices, {}) {t_tmap:.2} s; total {:.1} s",
        summary.rows.iter().filter(|r| r.status == "done").count(),
        tables.len(),
        tmap.len(),
        if a.native { "resampled through the spheres" } else { "paired by index" },
        t_all.elapsed().as_secs_f64()
    );
    Ok(())
}

/// `spdeshape simulate shapes`.
fn simulate_shapes(a: SimulateShapesArgs, quiet: bool) -> Result<()> {
    use spdeshape_cohort::shapes::{shape_set, ShapeSetSettings};
    use spdeshape_io::{Data, ReadOptions};
    let mut templates = Vec::new();
    for t in &a.templates {
        let (name, path) = match t.split_once('=') {
            Some((n, p)) => (n.to_string(), PathBuf::from(p)),
            None => {
                let p = PathBuf::from(t);
                let stem = p
                    .file_name()
                    .map(|f| {
                        f.to_string_lossy()
                            .split('.')
                            .next()
                            .unwrap_or("")
                            .to_string()
                    })
                    .unwrap_or_default();
                (stem, p)
            }
        };
        let loaded = spdeshape_io::read(&path, &ReadOptions::default())?;
        let Data::Tri(m) = loaded.data else {
            bail!(
                "{}: a template must be a triangle surface, not a {}",
                path.display(),
                loaded.data.kind_name()
            );
        };
        if templates.iter().any(|(n, _): &(String, _)| n == &name) {
            bail!("two templates are named {name}; name them NAME=PATH");
        }
        templates.push((name, m));
    }
    let s = ShapeSetSettings {
        instances: a.instances,
        landmarks: a.landmarks.clone(),
        eigenpairs: a.eigenpairs,
        energies: a.energies,
        bend: a.bend,
        stretch: a.stretch,
        jitter: a.jitter,
        seed: a.seed,
        points: a.points,
    };
    let pb =
        crate::spectrum::progress_bar(quiet, (templates.len() * a.instances) as u64, "instances");
    let set = shape_set(&templates, &s, &mut |done, _| pb.set_position(done as u64))?;
    pb.finish_and_clear();
    let mut files: Vec<(PathBuf, Vec<u8>)> = Vec::new();
    let labels: String = set
        .labels
        .iter()
        .map(|&c| format!("{}\n", set.classes[c]))
        .collect();
    files.push((a.output.join("labels.txt"), labels.into_bytes()));
    for t in &set.tables {
        let path = a
            .output
            .join(format!("features_L{}_{}.npy", t.landmarks, t.mode.name()));
        files.extend(table_files(&path, "features", t.cols, t.values.clone())?);
    }
    if a.points > 0 {
        files.extend(table_files(
            &a.output.join("points.npy"),
            "points",
            3 * a.points,
            set.clouds.clone(),
        )?);
    }
    files.push((
        a.output.join("shapes.json"),
        serde_json::to_vec_pretty(&serde_json::json!({
            "classes": set.classes,
            "settings": s,
            "templates": a.templates,
        }))?,
    ));
    write_folder(&a.output, &files)?;
    if !quiet {
        println!(
            "{} instances of {} classes; {} feature tables in {}",
            set.labels.len(),
            set.classes.len(),
            set.tables.len(),
            a.output.display()
        );
    }
    Ok(())
}

#[derive(Args)]
pub struct BenchStatsArgs {
    /// Icosphere level of the surface (6: 40,962 vertices; 5: 10,242).
    #[arg(long, default_value_t = 6)]
    level: usize,
    /// Subjects (half in each group).
    #[arg(long, default_value_t = 40)]
    subjects: usize,
    /// Covariates in the model (random, driving the data).
    #[arg(long, default_value_t = 2)]
    covariates: usize,
    /// Permutations.
    #[arg(long, default_value_t = 5000)]
    permutations: usize,
    /// Also write the data (y.npy, faces.npy, design.npy) to this folder for
    /// scripts/bench-stats-peers.py, and time the two-group model without covariates
    /// there too (MNE's test has none).
    #[arg(long)]
    peer: Option<PathBuf>,
}

/// `spdeshape bench stats`: smooth noise on an icosphere of radius 100 mm (white noise
/// averaged over vertex neighbourhoods 8 times) plus a group effect in a cap, through
/// `permutation_inference`.
pub fn bench_stats(a: BenchStatsArgs) -> Result<()> {
    use rand::{Rng, SeedableRng};
    use spdeshape_stats::{permutation_inference, Design, Graph, InferenceSettings};
    let t0 = std::time::Instant::now();
    let sphere = spdeshape_mesh::shapes::icosphere(a.level, 100.0);
    let nv = sphere.n_vertices();
    let graph = Graph::new(sphere.vertices(), sphere.faces(), &vec![true; nv])?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let mut normal = || {
        let u: f64 = rng.random_range(f64::EPSILON..1.0);
        let v: f64 = rng.random_range(0.0..1.0);
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    };
    let n = a.subjects;
    let first: Vec<bool> = (0..n).map(|i| i < n / 2).collect();
    let cov = faer::Mat::<f64>::from_fn(n, a.covariates, |_, _| normal());
    let mut y = faer::Mat::<f64>::zeros(n, nv);
    for i in 0..n {
        let mut x: Vec<f64> = (0..nv).map(|_| normal()).collect();
        for _ in 0..8 {
            x = (0..nv)
                .map(|v| {
                    let nb = graph.of(v);
                    (x[v] + nb.iter().map(|&u| x[u as usize]).sum::<f64>()) / (1 + nb.len()) as f64
                })
                .collect();
        }
        for v in 0..nv {
            let p = sphere.vertices()[v];
            let cap = if p[2] > 80.0 && first[i] { -0.15 } else { 0.0 };
            let c: f64 = (0..a.covariates).map(|k| 0.05 * cov[(i, k)]).sum();
            y[(i, v)] = 2.5 + cap + c + x[v];
        }
    }
    let t_data = t0.elapsed().as_secs_f64();
    let names: Vec<String> = (0..a.covariates).map(|k| format!("c{k}")).collect();
    let run = |cov: faer::MatRef<'_, f64>,
               names: &[String]|
     -> Result<(f64, spdeshape_stats::Inference)> {
        let d = Design::new(&first, cov, names)?;
        let s = InferenceSettings {
            permutations: a.permutations,
            tfce_extent: spdeshape_stats::Extent::Count,
            ..Default::default()
        };
        let t = std::time::Instant::now();
        let r = permutation_inference(&d, y.as_ref(), &graph, None, &s, &|_| {})?;
        Ok((t.elapsed().as_secs_f64(), r))
    };
    let (secs, r) = run(cov.as_ref(), &names)?;
    let sig = |p: &[f64]| p.iter().filter(|&&x| x < 0.05).count();
    println!(
        "{nv} vertices x {n} subjects, {} covariates, {} permutations (TFCE H = 2, E = 1, 100 steps, vertex-count extent; cluster mass at p < 0.001), {} threads; linear algebra: faer's own kernels (no BLAS)",
        a.covariates,
        r.permutations,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "spdeshape: {secs:.2} s ({:.2} ms per permutation); FWE p < 0.05: {} vertices by max |t|, {} by TFCE; data {t_data:.1} s",
        1e3 * secs / r.permutations as f64,
        sig(&r.p_fwe),
        sig(&r.tfce_p_fwe)
    );
    if let Some(dir) = &a.peer {
        std::fs::create_dir_all(dir)?;
        let none = faer::Mat::<f64>::zeros(n, 0);
        let (secs0, r0) = run(none.as_ref(), &[])?;
        println!(
            "spdeshape, two groups without covariates (the peer's model): {secs0:.2} s ({:.2} ms per permutation)",
            1e3 * secs0 / r0.permutations as f64
        );
        let write = |name: &str, rows: usize, cols: usize, v: Vec<f64>| -> Result<()> {
            let mut fs = spdeshape_mesh::Fields::new(rows, true);
            fs.insert(spdeshape_mesh::Field::vector(name, cols, v))?;
            spdeshape_io::write(
                &dir.join(format!("{name}.npy")),
                &spdeshape_io::Data::Fields(fs),
                &Default::default(),
            )?;
            Ok(())
        };
        write(
            "y",
            n,
            nv,
            (0..n)
                .flat_map(|i| (0..nv).map(move |v| (i, v)))
                .map(|(i, v)| y[(i, v)])
                .collect(),
        )?;
        write(
            "faces",
            sphere.faces().len(),
            3,
            sphere.faces().iter().flatten().map(|&v| v as f64).collect(),
        )?;
        write(
            "group",
            n,
            1,
            first.iter().map(|&f| f64::from(u8::from(f))).collect(),
        )?;
        write("tfce0", nv, 1, r0.tfce.clone())?;
        println!("data for the peer in {} (tfce0.npy: our TFCE of the observed t without covariates, dh {})", dir.display(), r0.tfce_dh);
    }
    Ok(())
}
