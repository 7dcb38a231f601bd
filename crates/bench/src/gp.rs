//! `spdeshape-bench gp`: a deep GP's time per epoch and accuracy.
use anyhow::{bail, Context, Result};
use clap::Args;
use spdeshape_gp::{parse_layers, ModelSpec, Prediction, Targets, Task, TrainOptions, Trained};
use std::path::PathBuf;

/// Options of `spdeshape bench gp`.
#[derive(Args)]
pub struct BenchGpArgs {
    /// Training rows.
    #[arg(long, default_value_t = 2000)]
    train: usize,
    /// Held-out test rows.
    #[arg(long, default_value_t = 1000)]
    test: usize,
    /// Features per row.
    #[arg(long, default_value_t = 100)]
    features: usize,
    /// Layers (as `gp train --layers`).
    #[arg(long, default_value = "gac:10,rbf")]
    layers: String,
    /// Inducing points per layer.
    #[arg(long, default_value_t = 64)]
    inducing: usize,
    /// Epochs.
    #[arg(long, default_value_t = 100)]
    epochs: usize,
    /// Minibatch size (docs/benchmarks.md, "Deep GPs": GPyTorch's example uses 1024).
    #[arg(long, default_value_t = 1024)]
    batch_size: usize,
    /// Samples through the layers in training (GPyTorch's deep GPs use the number of
    /// likelihood samples, 10).
    #[arg(long, default_value_t = 10)]
    samples: usize,
    /// Softmax likelihood draws per sample.
    #[arg(long, default_value_t = 10)]
    likelihood_samples: usize,
    /// Adam's learning rate.
    #[arg(long, default_value_t = 0.01)]
    lr: f64,
    /// Seed of the data and the model.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Also write the data (x_train.npy, y_train.txt, x_test.npy, y_test.txt) to this folder,
    /// for the GPyTorch run of scripts/bench-gp-peers.sh.
    #[arg(long)]
    write_data: Option<PathBuf>,
    /// Print the ELBO per row after each epoch.
    #[arg(long)]
    curve: bool,
}

/// Four classes from the signs of two of five latent coordinates `z ~ N(0, I)`, seen through
/// `x = tanh(A z) + 0.1 ε` with a fixed random `A` (`features × 5`): a nonlinear
/// 100-feature problem whose classes are known.
pub fn bench_data(n: usize, d: usize, seed: u64, a: &[f64]) -> (Vec<f64>, Vec<usize>) {
    use rand::{Rng, SeedableRng};
    use rand_distr::StandardNormal;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut x = Vec::with_capacity(n * d);
    let mut y = Vec::with_capacity(n);
    for _ in 0..n {
        let z: Vec<f64> = (0..5).map(|_| rng.sample(StandardNormal)).collect();
        y.push(2 * usize::from(z[0] > 0.0) + usize::from(z[1] > 0.0));
        for j in 0..d {
            let s: f64 = (0..5).map(|k| a[j * 5 + k] * z[k]).sum();
            let e: f64 = rng.sample(StandardNormal);
            x.push(s.tanh() + 0.1 * e);
        }
    }
    (x, y)
}

/// `spdeshape bench gp`: trains a deep GP on synthetic features and prints the time per
/// epoch and the test accuracy.
pub fn bench(a: BenchGpArgs) -> Result<()> {
    use rand::{Rng, SeedableRng};
    use rand_distr::StandardNormal;
    let d = a.features;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(a.seed ^ 0xa11c);
    let mix: Vec<f64> = (0..d * 5)
        .map(|_| rng.sample::<f64, _>(StandardNormal) / 5f64.sqrt())
        .collect();
    let (x, y) = bench_data(a.train, d, a.seed, &mix);
    let (xt, yt) = bench_data(a.test, d, a.seed + 1, &mix);
    let names: Vec<String> = (0..4).map(|c| c.to_string()).collect();
    if let Some(dir) = &a.write_data {
        let mut files = Vec::new();
        for (name, rows, labels) in [("train", &x, &y), ("test", &xt, &yt)] {
            let path = dir.join(format!("x_{name}.npy"));
            files.extend(spdeshape_io::table_files(&path, "x", d, rows.clone())?);
            let text: String = labels.iter().map(|c| format!("{c}\n")).collect();
            files.push((dir.join(format!("y_{name}.txt")), text.into_bytes()));
        }
        spdeshape_io::write_folder(dir, &files)?;
    }
    println!(
        "data: {} train / {} test rows x {d} features, 4 classes (seed {})",
        a.train, a.test, a.seed
    );
    println!(
        "model: {}, {} inducing points, batch {}, S = {} samples, T = {} likelihood draws, Adam lr {}, {} epochs, standardized inputs",
        a.layers, a.inducing, a.batch_size, a.samples, a.likelihood_samples, a.lr, a.epochs
    );
    let spec = ModelSpec {
        layers: parse_layers(&a.layers).context("--layers")?,
        inducing: a.inducing,
        task: Task::Classification {
            classes: 4,
            likelihood_samples: a.likelihood_samples,
        },
        seed: a.seed,
    };
    let training = TrainOptions {
        epochs: a.epochs,
        batch_size: a.batch_size,
        lr: a.lr,
        lr_drop: None,
        samples: a.samples,
        seed: a.seed,
        ..Default::default()
    };
    let start = std::time::Instant::now();
    let trained = Trained::fit(
        spec,
        &x,
        d,
        &Targets::Classes(&y),
        names,
        true,
        &training,
        &mut |epoch, elbo| {
            if a.curve {
                println!("epoch {}: ELBO per row {elbo:.4}", epoch + 1);
            }
        },
    )?;
    let total = start.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let Prediction::Classes { labels, .. } = trained.predict(&xt, 100, 16, a.seed)? else {
        bail!("a classifier predicts classes");
    };
    let predict_s = t.elapsed().as_secs_f64();
    let acc = labels.iter().zip(&yt).filter(|(p, t)| p == t).count() as f64 / yt.len() as f64;
    print_times(&trained.seconds, total, predict_s, a.test);
    println!(
        "test accuracy {acc:.4} (chance 0.25); final ELBO per row {:.4}",
        trained.elbo.last().copied().unwrap_or(f64::NAN)
    );
    Ok(())
}

/// Options of `spdeshape-bench nngp`.
#[derive(Args)]
pub struct BenchNnGpArgs {
    /// Template surfaces (each a class; `simulate shapes`' near-isometric instances with
    /// bent parts are sampled into clouds).
    #[arg(long, num_args = 2.., default_values = [
        "tests/data/cgal/blobby.off",
        "tests/data/cgal/cow.off",
        "tests/data/cgal/cheese.off",
        "tests/data/cgal/bones.off",
    ])]
    templates: Vec<PathBuf>,
    /// Instances per template; every fourth is a test cloud.
    #[arg(long, default_value_t = 40)]
    instances: usize,
    /// Parts bent at a joint per instance.
    #[arg(long, default_value_t = 2)]
    parts: usize,
    /// Points per cloud.
    #[arg(long, default_value_t = 512)]
    points: usize,
    /// The point network (pointnet2 or pointnet).
    #[arg(long, default_value = "pointnet2")]
    network: String,
    /// GP layers after the network (as `gp train --layers`).
    #[arg(long, default_value = "gac")]
    layers: String,
    /// Inducing points per layer.
    #[arg(long, default_value_t = 32)]
    inducing: usize,
    /// The network's base width.
    #[arg(long, default_value_t = 32)]
    hidden: usize,
    /// Features the network gives the GP layers.
    #[arg(long, default_value_t = 16)]
    net_features: usize,
    /// Epochs (the first quarter trains the GP layers alone, docs/math.md §14.8).
    #[arg(long, default_value_t = 40)]
    epochs: usize,
    /// Minibatch size.
    #[arg(long, default_value_t = 32)]
    batch_size: usize,
    /// Softmax likelihood draws.
    #[arg(long, default_value_t = 10)]
    likelihood_samples: usize,
    /// Adam's learning rate (the network's is a tenth of it).
    #[arg(long, default_value_t = 0.01)]
    lr: f64,
    /// Seed of the collection and the model.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Also write the normalized clouds (x_train.npy, y_train.txt, x_test.npy, y_test.txt)
    /// to this folder, for the GPyTorch run of `scripts/bench-gp-peers.sh --nngp`.
    #[arg(long)]
    write_data: Option<PathBuf>,
}

/// `spdeshape-bench nngp`: NN + GP on clouds sampled from a simulated collection (real
/// meshes, parts bent, rigid motion and scale): time per epoch and test accuracy.
pub fn bench_nngp(a: BenchNnGpArgs) -> Result<()> {
    use spdeshape_gp::{NetworkKind, NetworkSpec};
    let kind = match a.network.as_str() {
        "pointnet2" => NetworkKind::PointNet2,
        "pointnet" => NetworkKind::PointNet,
        other => bail!("--network {other}: pointnet2 or pointnet"),
    };
    let mut templates = Vec::new();
    for path in &a.templates {
        let name = path
            .file_stem()
            .map_or_else(|| "shape".into(), |s| s.to_string_lossy().into_owned());
        let mesh = spdeshape_pipeline::read_surface(path)
            .with_context(|| format!("template {}", path.display()))?;
        templates.push((name, mesh));
    }
    let settings = spdeshape_cohort::shapes::ShapeSetSettings {
        instances: a.instances,
        parts: a.parts,
        points: a.points,
        features: false,
        seed: a.seed,
        ..Default::default()
    };
    let t = std::time::Instant::now();
    let set = spdeshape_cohort::shapes::shape_set(&templates, &settings, &mut |_, _| {})?;
    let t_set = t.elapsed().as_secs_f64();
    let clouds = spdeshape_gp::nn::normalize_clouds(&set.clouds, a.points)?;
    let row = 3 * a.points;
    // Every fourth instance of each class is a test cloud.
    let (mut x, mut y, mut xt, mut yt) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut seen = vec![0usize; set.classes.len()];
    for (i, &c) in set.labels.iter().enumerate() {
        let (to, labels) = if seen[c] % 4 == 3 {
            (&mut xt, &mut yt)
        } else {
            (&mut x, &mut y)
        };
        to.extend_from_slice(&clouds[i * row..(i + 1) * row]);
        labels.push(c);
        seen[c] += 1;
    }
    if let Some(dir) = &a.write_data {
        let mut files = Vec::new();
        for (name, rows, labels) in [("train", &x, &y), ("test", &xt, &yt)] {
            let path = dir.join(format!("x_{name}.npy"));
            files.extend(spdeshape_io::table_files(&path, "x", row, rows.clone())?);
            let text: String = labels.iter().map(|c| format!("{c}\n")).collect();
            files.push((dir.join(format!("y_{name}.txt")), text.into_bytes()));
        }
        spdeshape_io::write_folder(dir, &files)?;
    }
    println!(
        "data: {} train / {} test clouds of {} points, {} classes ({}; {} bent parts, seed {}), made in {t_set:.1} s",
        y.len(),
        yt.len(),
        a.points,
        set.classes.len(),
        set.classes.join(", "),
        a.parts,
        a.seed
    );
    println!(
        "model: {} (h = {}, F = {}) + {}, {} inducing points, batch {}, T = {} likelihood draws, Adam lr {} (network {}), {} epochs",
        a.network,
        a.hidden,
        a.net_features,
        a.layers,
        a.inducing,
        a.batch_size,
        a.likelihood_samples,
        a.lr,
        0.1 * a.lr,
        a.epochs
    );
    let spec = ModelSpec {
        layers: parse_layers(&a.layers).context("--layers")?,
        inducing: a.inducing,
        task: Task::Classification {
            classes: set.classes.len(),
            likelihood_samples: a.likelihood_samples,
        },
        seed: a.seed,
    };
    let net = NetworkSpec {
        kind,
        points: a.points,
        hidden: a.hidden,
        features: a.net_features,
    };
    let training = TrainOptions {
        epochs: a.epochs,
        batch_size: a.batch_size,
        lr: a.lr,
        samples: 1,
        seed: a.seed,
        ..Default::default()
    };
    let start = std::time::Instant::now();
    let trained = Trained::fit_clouds(
        spec,
        net,
        &x,
        &y,
        set.classes.clone(),
        &training,
        &mut |_, _| {},
    )?;
    let total = start.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let Prediction::Classes { labels, .. } = trained.predict(&xt, 100, 16, a.seed)? else {
        bail!("a classifier predicts classes");
    };
    let predict_s = t.elapsed().as_secs_f64();
    let acc = labels.iter().zip(&yt).filter(|(p, t)| p == t).count() as f64 / yt.len() as f64;
    print_times(&trained.seconds, total, predict_s, yt.len());
    println!(
        "test accuracy {acc:.4} (chance {:.2}); final ELBO per row {:.4}",
        1.0 / set.classes.len() as f64,
        trained.elbo.last().copied().unwrap_or(f64::NAN)
    );
    Ok(())
}

/// The times line both GP benchmarks print (scripts/bench-gp-peers.sh reads it): the median,
/// first, least and largest epoch, the training and the prediction.
fn print_times(seconds: &[f64], total: f64, predict_s: f64, rows: usize) {
    let first = seconds.first().copied().unwrap_or(f64::NAN);
    let mut per = seconds.to_vec();
    per.sort_by(f64::total_cmp);
    let median = per.get(per.len() / 2).copied().unwrap_or(f64::NAN);
    println!(
        "time per epoch: median {median:.3} s (first {first:.3} s, min {:.3}, max {:.3}); training {total:.1} s; prediction of {rows} rows (100 samples) {predict_s:.2} s",
        per.first().copied().unwrap_or(f64::NAN),
        per.last().copied().unwrap_or(f64::NAN),
    );
}
