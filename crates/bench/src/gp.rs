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
    let mut per = trained.seconds.clone();
    let first = per.first().copied().unwrap_or(f64::NAN);
    per.sort_by(f64::total_cmp);
    let median = per.get(per.len() / 2).copied().unwrap_or(f64::NAN);
    println!(
        "time per epoch: median {median:.3} s (first {first:.3} s, min {:.3}, max {:.3}); training {total:.1} s; prediction of {} rows (100 samples) {predict_s:.2} s",
        per.first().copied().unwrap_or(f64::NAN),
        per.last().copied().unwrap_or(f64::NAN),
        a.test
    );
    println!(
        "test accuracy {acc:.4} (chance 0.25); final ELBO per row {:.4}",
        trained.elbo.last().copied().unwrap_or(f64::NAN)
    );
    Ok(())
}
