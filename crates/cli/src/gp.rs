//! `spdeshape gp train|predict|cv`: deep GPs (DSVI, GAC layers) on feature tables.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use spdeshape_gp::{
    parse_layers, parse_lr_drop, GpClassifier, KernelName, Problem, ProblemSettings, Targets,
    TrainOptions, Trained, TrainedFile,
};
use spdeshape_learn::{cross_validate_classes, CvParams};

use crate::spectrum::progress_bar;

/// The `gp` subcommands.
#[derive(Subcommand)]
pub enum GpCommand {
    /// Train a deep GP (doubly stochastic variational inference) on a feature table and write
    /// the model (JSON: architecture, every parameter, the standardization, class names and
    /// the ELBO per epoch).
    Train(TrainArgs),
    /// Predict with a trained model: OUT.tsv with one row per sample (the class and its
    /// probabilities, or the mean and variance).
    Predict(PredictArgs),
    /// k-fold cross-validation of a deep-GP classifier, in the same cross-validation as
    /// `cohort classify`: accuracy and AUC (macro one-vs-rest with more than two classes;
    /// SEN and SPE with two, the first class positive) per repetition, mean and standard
    /// deviation, pooled confusion matrix and class recalls.
    Cv(CvArgs),
}

library_enum!(
    /// What the labels are.
    TaskArg => spdeshape_gp::TaskKind
);

library_enum!(
    /// The model family.
    ModelArg => spdeshape_gp::ModelKind
);

library_enum!(
    /// The point network of NN + GP.
    NetworkArg => spdeshape_gp::NetworkKind
);

/// Model and training options shared by `gp train` and `gp cv`.
#[derive(Args, Clone)]
pub struct ModelArgs {
    /// Labels: a text file with one label per line, in the order of the feature rows
    /// (blank lines and lines starting with # are skipped).
    #[arg(long)]
    labels: PathBuf,
    /// Classification (labels are class names) or regression (labels are numbers).
    #[arg(long, value_enum, default_value_t = TaskArg(ProblemSettings::default().task))]
    task: TaskArg,
    /// The model family.
    #[arg(long, value_enum, default_value_t = ModelArg(ProblemSettings::default().model))]
    model: ModelArg,
    /// Layers from input to output, comma-separated, each KERNEL or KERNEL:WIDTH (kernels
    /// rbf, matern12, matern32, matern52, gac, gac-kmeans (64 fixed k-means anchors instead
    /// of the inducing points), sm (spectral mixture of 4 components) or smQ
    /// (Q components), and gac-plain, the plain GAC base kernel with its eigenvalue clamp, for
    /// ablations only). The thesis's 1GAC is `gac`, 1GAC(10)+1RBF is `gac:10,rbf`. The last
    /// layer has one output per class unless a width is given (then softmax mixing weights
    /// map it to the classes).
    #[arg(long, default_value_t = spdeshape_gp::format_layers(&ProblemSettings::default().layers))]
    layers: String,
    /// Inducing points per layer (k-means of the training rows).
    #[arg(long, default_value_t = ProblemSettings::default().inducing)]
    inducing: usize,
    /// Passes over the training rows.
    #[arg(long, default_value_t = ProblemSettings::default().training.epochs)]
    epochs: usize,
    /// Minibatch size.
    #[arg(long, default_value_t = ProblemSettings::default().training.batch_size)]
    batch_size: usize,
    /// Adam's learning rate.
    #[arg(long, default_value_t = ProblemSettings::default().training.lr)]
    lr: f64,
    /// EPOCH:LR: the learning rate from that epoch on (the thesis: 200:1e-4 after 1e-3).
    #[arg(long)]
    lr_drop: Option<String>,
    /// Samples through the layers per row in training.
    #[arg(long, default_value_t = ProblemSettings::default().training.samples)]
    samples: usize,
    /// Monte-Carlo draws of the softmax likelihood per sample in training.
    #[arg(long, default_value_t = ProblemSettings::default().likelihood_samples)]
    likelihood_samples: usize,
    /// Initial noise variance (regression).
    #[arg(long, default_value_t = ProblemSettings::default().noise)]
    noise: f64,
    /// Standardize each feature on the training rows (mean 0, standard deviation 1; not
    /// with nn-gp, whose clouds are centred, turned to their principal axes and scaled).
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set)]
    standardize: bool,
    /// Seed of k-means, the minibatch order and every draw.
    #[arg(long, default_value_t = ProblemSettings::default().training.seed)]
    seed: u64,
    /// NN + GP: the point network.
    #[arg(long, value_enum, default_value_t = NetworkArg(ProblemSettings::default().network))]
    network: NetworkArg,
    /// NN + GP: width of the point network's first layer (PointNet), its base width h
    /// (PointNet++).
    #[arg(long, default_value_t = ProblemSettings::default().hidden)]
    hidden: usize,
    /// NN + GP: features the point network gives the GP layers.
    #[arg(long, default_value_t = ProblemSettings::default().net_features)]
    net_features: usize,
}

/// The deep GP of `cohort classify --classifier dgp` (defaults: `GpClassifier::default()`).
#[derive(Args, Clone)]
pub struct DgpArgs {
    /// With --classifier dgp: the GP layers from input to output, as `gp train --layers`
    /// (the thesis's 1GAC is `gac`, 1GAC(10)+1RBF is `gac:10,rbf`). `shapes classify` takes
    /// it repeated, each an architecture of its own (Table 8's).
    #[arg(long, action = clap::ArgAction::Append,
          default_values_t = [spdeshape_gp::format_layers(&GpClassifier::default().spec.layers)])]
    layers: Vec<String>,
    /// With --classifier dgp: inducing points per layer.
    #[arg(long, default_value_t = GpClassifier::default().spec.inducing)]
    inducing: usize,
    /// With --classifier dgp: passes over the training rows of each fold.
    #[arg(long, default_value_t = GpClassifier::default().training.epochs)]
    epochs: usize,
    /// With --classifier dgp: minibatch size.
    #[arg(long, default_value_t = GpClassifier::default().training.batch_size)]
    batch_size: usize,
    /// With --classifier dgp: Adam's learning rate.
    #[arg(long, default_value_t = GpClassifier::default().training.lr)]
    lr: f64,
    /// With --classifier dgp: samples through the layers per row at prediction.
    #[arg(long, default_value_t = GpClassifier::default().predict_samples)]
    predict_samples: usize,
    /// With --classifier dgp and --split: epochs without a better validation score before
    /// training stops (the best epoch's parameters are kept).
    #[arg(long, default_value_t = GpClassifier::default().training.patience)]
    patience: usize,
}

impl DgpArgs {
    /// Sets `gp` from the options (one architecture: a repeated --layers is an error).
    pub fn apply(&self, gp: &mut GpClassifier) -> Result<()> {
        if self.layers.len() > 1 {
            bail!(
                "--layers is given {} times; this command takes one architecture",
                self.layers.len()
            );
        }
        *gp = self.variants()?.remove(0);
        Ok(())
    }

    /// One classifier per --layers, each with the other options.
    pub fn variants(&self) -> Result<Vec<GpClassifier>> {
        self.layers
            .iter()
            .map(|l| {
                let mut gp = GpClassifier::default();
                gp.spec.layers = parse_layers(l).with_context(|| format!("--layers {l}"))?;
                gp.spec.inducing = self.inducing;
                gp.training.epochs = self.epochs;
                gp.training.batch_size = self.batch_size;
                gp.training.lr = self.lr;
                gp.training.patience = self.patience;
                gp.predict_samples = self.predict_samples;
                Ok(gp)
            })
            .collect()
    }
}

/// Options of `spdeshape gp train`.
#[derive(Args)]
pub struct TrainArgs {
    /// Features: .npy (samples by features) or .tsv (a header, then one row per sample);
    /// every column of every field, in order.
    features: PathBuf,
    #[command(flatten)]
    model: ModelArgs,
    /// The model file (.json).
    #[arg(short, long)]
    output: PathBuf,
    /// Also draw the training curve (ELBO per row against the epoch) as a PNG.
    #[arg(long)]
    curve: Option<PathBuf>,
}

/// Options of `spdeshape gp predict`.
#[derive(Args)]
pub struct PredictArgs {
    /// A model file from `gp train`.
    model: PathBuf,
    /// Features with the model's number of columns.
    features: PathBuf,
    /// The predictions (.tsv).
    #[arg(short, long)]
    output: PathBuf,
    /// Samples through the layers per row.
    #[arg(long, default_value_t = 100)]
    samples: usize,
    /// Draws of the softmax likelihood per sample.
    #[arg(long, default_value_t = 16)]
    likelihood_samples: usize,
    /// Seed of the draws.
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

/// Options of `spdeshape gp cv`.
#[derive(Args)]
pub struct CvArgs {
    /// Features (as `gp train`).
    features: PathBuf,
    #[command(flatten)]
    model: ModelArgs,
    /// Folds.
    #[arg(long, default_value_t = 10, conflicts_with = "split")]
    folds: usize,
    /// The thesis's protocol instead of k-fold CV: TRAIN/VALIDATION/TEST percentages (e.g.
    /// 90/5/5): 100/TEST folds, each the test set once per repetition, the next
    /// VALIDATION/TEST folds its validation set, on which training stops early
    /// (docs/shapes.md, "The split protocol").
    #[arg(long, value_name = "TRAIN/VAL/TEST")]
    split: Option<String>,
    /// With --split: epochs without a better validation score before training stops (the
    /// best epoch's parameters are kept).
    #[arg(long, default_value_t = GpClassifier::default().training.patience)]
    patience: usize,
    /// Repetitions with different fold assignments (fold seed `--cv-seed + r`).
    #[arg(long, default_value_t = 1)]
    repeats: usize,
    /// Seed of the fold assignment.
    #[arg(long, default_value_t = 0)]
    cv_seed: u64,
    /// Stratified folds (each class spread evenly).
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set)]
    stratified: bool,
    /// Samples through the layers per test row.
    #[arg(long, default_value_t = 100)]
    predict_samples: usize,
    /// Also write the report as JSON.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

/// Runs a `gp` subcommand.
pub fn run(cmd: GpCommand, quiet: bool) -> Result<()> {
    match cmd {
        GpCommand::Train(a) => train(a, quiet),
        GpCommand::Predict(a) => predict(a, quiet),
        GpCommand::Cv(a) => cv(a, quiet),
    }
}

/// The checked problem of the model options on a table of `n` rows of `d` features.
fn problem(m: &ModelArgs, n: usize, d: usize, features: &Path) -> Result<Problem> {
    let labels = spdeshape_io::read_labels(&m.labels)?;
    let settings = ProblemSettings {
        task: m.task.0,
        model: m.model.0,
        layers: parse_layers(&m.layers).context("--layers")?,
        inducing: m.inducing,
        training: TrainOptions {
            epochs: m.epochs,
            batch_size: m.batch_size,
            lr: m.lr,
            lr_drop: m.lr_drop.as_deref().map(parse_lr_drop).transpose()?,
            samples: m.samples,
            seed: m.seed,
            ..Default::default()
        },
        likelihood_samples: m.likelihood_samples,
        noise: m.noise,
        network: m.network.into(),
        hidden: m.hidden,
        net_features: m.net_features,
    };
    Ok(settings.problem(
        &labels,
        n,
        d,
        &m.labels.display().to_string(),
        &features.display().to_string(),
    )?)
}

fn train(a: TrainArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    if let Some(c) = &a.curve {
        crate::args::output_dir_exists(c)?;
    }
    let (x, n, d) = spdeshape_io::read_table(&a.features)?;
    let p = problem(&a.model, n, d, &a.features)?;
    let targets = if p.names.is_empty() {
        Targets::Real(&p.values)
    } else {
        Targets::Classes(&p.classes)
    };
    let pb = progress_bar(quiet, p.training.epochs as u64, "training");
    let mut progress = |epoch: usize, elbo: f64| {
        pb.set_position(epoch as u64 + 1);
        pb.set_message(format!("training, ELBO/row {elbo:.4}"));
    };
    let trained = match p.network {
        Some(net) => Trained::fit_clouds(
            p.spec,
            net,
            &x,
            &p.classes,
            p.names,
            &p.training,
            &mut progress,
        )?,
        None => Trained::fit(
            p.spec,
            &x,
            d,
            &targets,
            p.names,
            a.model.standardize,
            &p.training,
            &mut progress,
        )?,
    };
    pb.finish_and_clear();
    let file = trained.to_file()?;
    // The model and its curve are written together, or neither.
    let mut files = vec![(a.output.clone(), serde_json::to_vec_pretty(&file)?)];
    if let Some(curve) = &a.curve {
        let frame = spdeshape_render::chart::curves(
            &format!("Training: {} on {} rows", a.model.layers, n),
            ("epoch", "ELBO per row"),
            &[("ELBO".to_string(), trained.elbo.clone())],
        )?;
        files.push((curve.clone(), spdeshape_render::encode_png(&frame)?));
    }
    spdeshape_io::write_all(&files)?;
    if !quiet {
        let last = trained.elbo.last().copied().unwrap_or(f64::NAN);
        println!(
            "trained {} ({} layers, {} inducing points) on {n} rows of {d} features for {} epochs: final ELBO per row {last:.6}",
            a.model.layers,
            trained.model.layers().len(),
            a.model.inducing,
            a.model.epochs
        );
        for (l, layer) in trained.model.layers().iter().enumerate() {
            if layer.kernel().name() == KernelName::GacPlain {
                println!(
                    "layer {}: gac-plain is not PSD; its eigenvalue clamp added {:.3e} to K_ZZ's diagonal at the last step",
                    l + 1,
                    layer.clamp()
                );
            }
        }
        println!("wrote {}", a.output.display());
    }
    Ok(())
}

fn predict(a: PredictArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let bytes = std::fs::read(&a.model)
        .with_context(|| format!("cannot read the model {}", a.model.display()))?;
    let file: TrainedFile = serde_json::from_slice(&bytes).with_context(|| {
        format!(
            "{} is not a model file of `spdeshape gp train`",
            a.model.display()
        )
    })?;
    let trained = Trained::from_file(&file).with_context(|| format!("{}", a.model.display()))?;
    let (x, n, d) = spdeshape_io::read_table(&a.features)?;
    if d != trained.input_dim() {
        bail!(
            "{} has {d} feature columns but the model {} takes {}{}",
            a.features.display(),
            a.model.display(),
            trained.input_dim(),
            if trained.network.is_some() {
                " (clouds of x, y, z per point)"
            } else {
                ""
            }
        );
    }
    let pred = trained.predict(&x, a.samples, a.likelihood_samples, a.seed)?;
    let out = pred.tsv(&trained.labels);
    spdeshape_io::write_bytes(&a.output, out.as_bytes())?;
    if !quiet {
        println!("wrote {} predictions to {}", n, a.output.display());
    }
    Ok(())
}

fn cv(a: CvArgs, quiet: bool) -> Result<()> {
    if let Some(o) = &a.output {
        crate::args::output_dir_exists(o)?;
    }
    let (x, n, d) = spdeshape_io::read_table(&a.features)?;
    let p = problem(&a.model, n, d, &a.features)?;
    if p.names.is_empty() {
        bail!("gp cv cross-validates classifiers; use --task classify");
    }
    let training = TrainOptions {
        patience: a.patience,
        ..p.training
    };
    let gp = GpClassifier {
        standardize: a.model.standardize,
        network: p.network,
        predict_samples: a.predict_samples,
        ..GpClassifier::new(p.spec, training)
    };
    let cv = match &a.split {
        Some(t) => CvParams {
            stratified: a.stratified,
            ..CvParams::parse_split(t, a.repeats, a.cv_seed).context("--split")?
        },
        None => CvParams {
            folds: a.folds,
            repeats: a.repeats,
            seed: a.cv_seed,
            stratified: a.stratified,
            validation_folds: 0,
        },
    };
    let pb = progress_bar(quiet, (cv.folds * cv.repeats) as u64, "folds");
    let rows = faer::Mat::from_fn(n, d, |i, j| x[i * d + j]);
    let report = cross_validate_classes(
        rows.as_ref(),
        &p.classes,
        p.names.len(),
        &gp,
        &cv,
        &|done, _| pb.set_position(done as u64),
    )?;
    pb.finish_and_clear();
    if let Some(o) = &a.output {
        let mut json = serde_json::to_value(&report)?;
        json["labels"] = serde_json::to_value(&p.names)?;
        json["estimator"] = serde_json::to_value(&gp)?;
        spdeshape_io::write_bytes(o, &serde_json::to_vec_pretty(&json)?)?;
    }
    if !quiet {
        let protocol = match &a.split {
            Some(t) => format!("{t} split ({} folds)", cv.folds),
            None => format!("{}-fold CV", cv.folds),
        };
        println!(
            "{protocol} x {} of {} ({} rows, {} classes): accuracy {:.4} ± {:.4}, AUC {:.4} ± {:.4}{}",
            a.repeats,
            a.model.layers,
            n,
            p.names.len(),
            report.mean.acc,
            report.std.acc,
            report.mean.auc,
            report.std.auc,
            if p.names.len() > 2 {
                " (macro one-vs-rest)"
            } else {
                ""
            }
        );
        if p.names.len() == 2 {
            println!(
                "{} positive: SEN {:.4}, SPE {:.4}",
                p.names[0], report.mean.sen, report.mean.spe
            );
        }
        println!("class\trecall\tpredicted as: {}", p.names.join("\t"));
        for (t, row) in report.pooled_matrix.iter().enumerate() {
            let cells: Vec<String> = row.iter().map(|c| c.to_string()).collect();
            let recall = row[t] as f64 / row.iter().sum::<usize>().max(1) as f64;
            println!("{}\t{recall:.4}\t{}", p.names[t], cells.join("\t"));
        }
        if let Some(o) = &a.output {
            println!("wrote {}", o.display());
        }
    }
    Ok(())
}
