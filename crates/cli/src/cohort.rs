//! `spdeshape cohort run|summarize|classify` and `spdeshape simulate cohort`: options and
//! printing; the work is in `spdeshape-cohort`.
use spdeshape_names::Named;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use spdeshape_cohort::{
    classify, run_cohort, run_subjects, simulate_cohort, summarize, ClassifySettings, Event,
    Manifest, SimulateSettings,
};
use spdeshape_learn::CvParams;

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
    /// Estimate what each subject of a manifest will need from a scheduler, from its
    /// surfaces and the subject options after `--` (the workflow's Slurm jobs ask for
    /// this): a TSV on stdout with id, surface_vertices, tets (of the gray-matter mesh),
    /// peak_mb, seconds (on 2 cores), mem_mb and runtime_min (what to request: the peak with
    /// a quarter more; three times the time, at least 10 minutes) and error (a subject
    /// whose surfaces cannot be read; its other cells are empty).
    Resources(ResourcesArgs),
}

#[derive(Args)]
pub struct ResourcesArgs {
    /// The manifest.
    manifest: PathBuf,
    /// Cores each subject job gets (the time is scaled from 2).
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// Options for every subject, after `--`, as `cohort run` takes them.
    #[arg(last = true)]
    subject_options: Vec<String>,
}

fn resources_cmd(a: ResourcesArgs) -> Result<()> {
    let manifest = Manifest::read(&a.manifest)?;
    let template = crate::subject::settings_of_options(&a.subject_options)?;
    let mut out =
        String::from("id\tsurface_vertices\ttets\tpeak_mb\tseconds\tmem_mb\truntime_min\terror\n");
    for (id, r) in spdeshape_cohort::estimate_cohort(&manifest, &template) {
        match r {
            Ok(r) => out.push_str(&format!(
                "{id}\t{}\t{}\t{}\t{:.0}\t{}\t{}\t\n",
                r.surface_vertices,
                r.tets,
                (r.peak_bytes as f64 / 1e6).ceil(),
                r.seconds,
                r.request_mem_mb(),
                r.request_runtime_min(a.threads)
            )),
            Err(e) => out.push_str(&format!("{id}\t\t\t\t\t\t\t{}\n", e.replace('\t', " "))),
        }
    }
    use std::io::Write;
    std::io::stdout().write_all(out.as_bytes())?;
    Ok(())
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
    #[arg(long, default_value_t = spdeshape_stats::InferenceSettings::default().permutations)]
    permutations: usize,
    /// Seed of the permutations.
    #[arg(long, default_value_t = spdeshape_stats::InferenceSettings::default().seed)]
    seed: u64,
    /// Cluster-forming threshold as a two-sided parametric p at the model's degrees of
    /// freedom.
    #[arg(long, default_value_t = spdeshape_stats::InferenceSettings::default().cluster_p, value_name = "P")]
    cluster_threshold: f64,
    /// TFCE extent: the area of the connected set (mm²) or its vertex count (MNE's).
    #[arg(long, value_enum, default_value = "area")]
    tfce_extent: TfceExtentArg,
    /// TFCE height power H.
    #[arg(long, default_value_t = spdeshape_stats::InferenceSettings::default().tfce_h)]
    tfce_h: f64,
    /// TFCE extent power E.
    #[arg(long, default_value_t = spdeshape_stats::InferenceSettings::default().tfce_e)]
    tfce_e: f64,
    /// TFCE integration steps: dh = max |t| / STEPS.
    #[arg(long, default_value_t = spdeshape_stats::InferenceSettings::default().tfce_steps)]
    tfce_steps: usize,
    /// A manifest column of exchangeability blocks (permutations stay inside them), e.g.
    /// site.
    #[arg(long)]
    blocks: Option<String>,
    /// Output base name.
    #[arg(short, long)]
    output: PathBuf,
}

library_enum!(
    /// TFCE extent measures (`spdeshape_stats::Extent`).
    TfceExtentArg => spdeshape_stats::Extent
);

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

library_enum!(
    /// Hemispheres of `cohort manifest` (`spdeshape_cohort::freesurfer::Hemis`).
    HemiArg => spdeshape_cohort::freesurfer::Hemis
);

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
    #[arg(long, value_enum, default_value_t = ResampleArg(spdeshape_cohort::Resample::default()))]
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
    #[arg(long, value_enum, default_value_t = SitesArg(spdeshape_cohort::Sites::default()))]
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

/// The feature tables' options, shared by `cohort features` and `cohort classify`.
#[derive(Args)]
pub struct TableArgs {
    /// Cohort folder (with cohort.json).
    dir: PathBuf,
    /// Feature kinds, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "siwks")]
    features: Vec<FeatureArg>,
    /// Landmark counts, comma-separated (thickness: template vertices, 0 = all; thfs: unused).
    #[arg(long, value_delimiter = ',', default_value = "200")]
    landmarks: Vec<usize>,
    /// How a landmark matrix becomes one vector.
    #[arg(long, value_enum, default_value = "pca_axes")]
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
}

impl TableArgs {
    /// The library's settings for these tables of `groups`.
    fn settings(&self, groups: &[String]) -> ClassifySettings {
        let mut s = ClassifySettings::new(
            self.features.iter().map(|&f| f.into()).collect(),
            groups.to_vec(),
        );
        s.landmarks = self.landmarks.clone();
        s.mode = self.mode.into();
        s.field = self.field.clone();
        self.template.apply(&mut s);
        s.descriptors_at = self.sites.descriptors_at.into();
        s.annot = self.annot.annot.clone();
        s
    }
}

#[derive(Args)]
pub struct FeaturesArgs {
    #[command(flatten)]
    tables: TableArgs,
    /// Groups by label, comma-separated: the finished subjects of these groups are the rows.
    #[arg(long, value_delimiter = ',', required = true)]
    groups: Vec<String>,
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
    /// instances seeded near-isometric deformations (bending, stretching, parts bent at
    /// joints, rigid motion and scale, vertex jitter). Writes the instances
    /// (meshes/ID.ply) and their collection manifest shapes.tsv (for `shapes run`),
    /// labels.txt, and, unless --meshes-only, per landmark count L the SIWKS-at-PPD-landmark
    /// tables features_L{L}_concat.npy and features_L{L}_pca_axes.npy (rows in the order
    /// of labels.txt), and shapes.json (the settings).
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
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().instances)]
    instances: usize,
    /// Landmark counts (one feature table per count and mode).
    #[arg(long, value_delimiter = ',', default_value = "10,20")]
    landmarks: Vec<usize>,
    /// Non-null eigenpairs of each instance.
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().eigenpairs)]
    eigenpairs: usize,
    /// SIWKS energies.
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().energies)]
    energies: usize,
    /// Largest bending angle across the diagonal (radians).
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().bend)]
    bend: f64,
    /// Largest relative stretch.
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().stretch)]
    stretch: f64,
    /// Parts bent at a joint per instance, as poses bend limbs (each a piece beyond a joint
    /// near the surface's extremities, turned rigidly, its joint solved as-rigid-as-possible).
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().parts)]
    parts: usize,
    /// Largest angle of a part's bend (radians).
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().part_bend)]
    part_bend: f64,
    /// Vertex jitter relative to the mean edge length.
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().jitter)]
    jitter: f64,
    /// Seed of the deformations.
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().seed)]
    seed: u64,
    /// Also sample this many points uniformly from each instance's surface: points.npy
    /// (instances by 3 x points: x, y, z of each point in turn).
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().points)]
    points: usize,
    /// Only the instances, their manifest and labels: no feature tables (`shapes run`
    /// computes the features).
    #[arg(long)]
    meshes_only: bool,
    /// Make the classes P poses instead of the templates (needs --parts): pose p is one draw
    /// of the part bends per template, every template gives --instances instances of every
    /// pose (the templates play SHREC'14's subjects, the poses its classes).
    #[arg(long, default_value_t = spdeshape_cohort::shapes::ShapeSetSettings::default().poses)]
    poses: usize,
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
    /// Run only these subjects (ids, comma-separated or repeated), as a workflow engine's
    /// job does: their status records are written, the cohort summary is not, and the exit
    /// status is non-zero if one of them failed.
    #[arg(long, value_delimiter = ',')]
    subject: Vec<String>,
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
    #[command(flatten)]
    tables: TableArgs,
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
    #[arg(long, default_value_t = CvParams::default().folds)]
    folds: usize,
    /// Repetitions of the k-fold CV (mean ± std over them).
    #[arg(long, default_value_t = CvParams::default().repeats)]
    repeats: usize,
    /// Seed of the fold assignment.
    #[arg(long, default_value_t = CvParams::default().seed)]
    seed: u64,
    /// Plain (MATLAB cvpartition-like) folds instead of stratified ones.
    #[arg(long)]
    no_stratify: bool,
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
        CohortCommand::Resources(a) => resources_cmd(a),
        CohortCommand::Stats(a) => stats_cmd(a, quiet),
    }
}

fn run_cmd(a: RunArgs, quiet: bool) -> Result<()> {
    let manifest = Manifest::read(&a.manifest)?;
    // The subject options are checked once, before any subject runs.
    crate::subject::settings_of_options(&a.subject_options)?;
    let runner = spdeshape_cohort::ChildProcess {
        exe: std::env::current_exe().context("cannot find the spdeshape executable")?,
        options: a.subject_options.clone(),
    };
    let n = if a.subject.is_empty() {
        manifest.subjects.len()
    } else {
        a.subject.len()
    };
    let pb = crate::spectrum::progress_bar(quiet, n as u64, "subjects");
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
    if a.subject.is_empty() {
        let summary = run_cohort(&manifest, &a.output, &runner, a.jobs, &observer)?;
        pb.finish_and_clear();
        return report_status(&summary, &a.output, quiet);
    }
    let runs = run_subjects(&manifest, &a.output, &runner, a.jobs, &a.subject, &observer)?;
    pb.finish_and_clear();
    let failed: Vec<String> = runs
        .iter()
        .filter_map(|r| r.error.as_ref().map(|e| format!("{}: {e}", r.id)))
        .collect();
    if !failed.is_empty() {
        bail!(
            "subject {} (recorded in {})",
            failed.join("; subject "),
            a.output.join("status").display()
        );
    }
    Ok(())
}

fn report_status(s: &spdeshape_cohort::CohortSummary, dir: &Path, quiet: bool) -> Result<()> {
    for w in &s.warnings {
        eprintln!("warning: {w}");
    }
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
        tfce_extent: a.tfce_extent.0,
    };
    let pb = crate::spectrum::progress_bar(quiet, a.permutations as u64, "permutations");
    let r = spdeshape_cohort::group_stats(&a.dir, &s, &|_| pb.inc(1))?;
    pb.finish_and_clear();
    let spdeshape_cohort::Written {
        files: written,
        warnings,
    } = spdeshape_cohort::write_stats(&a.output, &s, &r, Some(&a.dir))?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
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
    let hemis = a.hemi.0.prefixes();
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
    let s = a.tables.settings(&a.groups);
    let t = spdeshape_cohort::feature_tables(&a.tables.dir, &s)?;
    let rows = t.ids.len();
    t.write(&a.output)?;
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
    let mut s = a.tables.settings(&a.groups);
    s.classifiers = a.classifier.iter().map(|c| c.0).collect();
    a.gp.apply(&mut s.gp)?;
    s.cv = CvParams {
        folds: a.folds,
        repeats: a.repeats,
        seed: a.seed,
        stratified: !a.no_stratify,
        validation_folds: 0,
    };
    s.standardize = a.standardize;
    s.pca = a.pca;
    s.tune = a.tune;
    s.pooling = a.pooling.into();
    s.covariates = a.covariates.clone();
    let report = classify(&a.tables.dir, &s)?;
    let mut written = report.write(&a.output)?;
    // The page is a view of the written report: a failure to redraw it is a warning.
    match spdeshape_cohort::report::refresh(&a.tables.dir, Some(&report)) {
        Ok(()) => written.push(a.tables.dir.join("report.html")),
        Err(e) => eprintln!("warning: report.html was not updated: {e}"),
    }
    written.extend(spdeshape_cohort::write_thickness_t(
        &a.tables.dir,
        &s,
        &report,
        &a.output,
    )?);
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
        parts: a.parts,
        part_bend: a.part_bend,
        features: !a.meshes_only,
        poses: a.poses,
    };
    if let Some((name, _)) = templates.iter().find(|(n, _)| {
        !n.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
            || n.is_empty()
    }) {
        bail!("template name {name:?} must use only letters, digits, '-', '_' and '.' (it names the instances); name it NAME=PATH");
    }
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
    // The instances and their collection manifest, for `shapes run`.
    let mut manifest = String::from("id\tmesh\tlabel\ttemplate\tinstance\n");
    let mut count = std::collections::HashMap::new();
    for ((mesh, &c), &t) in set.meshes.iter().zip(&set.labels).zip(&set.sources) {
        let template = &templates[t].0;
        let key = if a.poses > 0 {
            format!("{}_{template}", set.classes[c])
        } else {
            set.classes[c].clone()
        };
        let k = count.entry(key.clone()).or_insert(0usize);
        let id = format!("{key}_{k:03}");
        let rel = format!("meshes/{id}.ply");
        files.extend(spdeshape_io::files_of(
            &a.output.join(&rel),
            &Data::Tri(mesh.clone()),
            &spdeshape_io::WriteOptions::default(),
        )?);
        manifest.push_str(&format!(
            "{id}\t{rel}\t{}\t{template}\t{k}\n",
            set.classes[c]
        ));
        *k += 1;
    }
    files.push((a.output.join("shapes.tsv"), manifest.into_bytes()));
    for t in &set.tables {
        let path = a
            .output
            .join(format!("features_L{}_{}.npy", t.landmarks, t.mode.name()));
        files.extend(spdeshape_io::table_files(
            &path,
            "features",
            t.cols,
            t.values.clone(),
        )?);
    }
    if a.points > 0 {
        files.extend(spdeshape_io::table_files(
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
    spdeshape_io::write_folder(&a.output, &files)?;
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
