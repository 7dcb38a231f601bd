//! Sparse and deep GPs against closed forms: the exact GP posterior and log marginal
//! likelihood, the collapsed sparse bound, PSD and gradient checks of the kernels.

use candle_core::{Device, Tensor};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
mod common;
use common::{check_gradients, rings, sym_eigen_min_max};
use spdeshape_gp::exact::{exact_posterior, optimal_q};
use spdeshape_gp::kernel::cross_values;
use spdeshape_gp::{
    DeepGp, Kernel, KernelName, LayerSpec, ModelSpec, Prediction, Targets, Task, TrainOptions,
    Validation,
};

fn regression_data(n: usize, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let x: Vec<f64> = (0..n).map(|i| 5.0 * i as f64 / (n - 1) as f64).collect();
    let y = x
        .iter()
        .map(|&t| t.sin() + 0.1 * (rng.random::<f64>() - 0.5))
        .collect();
    (x, y)
}

fn one_layer(kernel: KernelName, inducing: usize, noise: f64) -> ModelSpec {
    ModelSpec {
        layers: vec![LayerSpec {
            kernel,
            width: None,
        }],
        inducing,
        task: Task::Regression { outputs: 1, noise },
        seed: 1,
    }
}

/// Sets the optimal q(v) of the only layer and returns (K_ZZ with jitter, optimal q).
fn set_optimal(
    model: &mut DeepGp,
    x: &[f64],
    y: &[f64],
    noise: f64,
) -> spdeshape_gp::exact::OptimalQ {
    let dev = Device::Cpu;
    let layer = &model.layers()[0];
    let z = layer.inducing().clone();
    let m = layer.num_inducing();
    let xt = Tensor::from_vec(x.to_vec(), (x.len(), 1), &dev).unwrap();
    let mut kzz = cross_values(layer.kernel(), &z, &z, &z).unwrap();
    let mean_diag = (0..m).map(|i| kzz[i * m + i]).sum::<f64>() / m as f64;
    for i in 0..m {
        kzz[i * m + i] += layer.jitter() * mean_diag;
    }
    let kzx = cross_values(layer.kernel(), &z, &xt, &z).unwrap();
    let kdiag = layer
        .kernel()
        .diag(&xt, &z)
        .unwrap()
        .to_vec1::<f64>()
        .unwrap();
    let q = optimal_q(&kzz, &kzx, &kdiag, y, noise).unwrap();
    layer
        .set_variational(q.mean.clone(), q.sqrt.clone())
        .unwrap();
    q
}

#[test]
fn svgp_with_inducing_points_at_the_inputs_is_the_exact_gp() {
    let dev = Device::Cpu;
    let n = 25;
    let noise = 0.01;
    let (x, y) = regression_data(n, 5);
    let test: Vec<f64> = (0..40).map(|i| -0.5 + 6.0 * i as f64 / 39.0).collect();
    for kernel in [
        KernelName::Rbf,
        KernelName::Matern52,
        KernelName::SpectralMixture { components: 2 },
    ] {
        let mut model = DeepGp::build(one_layer(kernel, n, noise), &x, 1).unwrap();
        model.layers_mut()[0].set_jitter(1e-11);
        model.layers()[0].kernel().set(0.7, 1.3).unwrap();
        let q = set_optimal(&mut model, &x, &y, noise);
        let xt = Tensor::from_vec(x.clone(), (n, 1), &dev).unwrap();
        let st = Tensor::from_vec(test.clone(), (test.len(), 1), &dev).unwrap();
        let k = model.layers()[0].kernel();
        let kxx = cross_values(k, &xt, &xt, &xt).unwrap();
        let kxs = cross_values(k, &xt, &st, &xt).unwrap();
        let kss = k.diag(&st, &xt).unwrap().to_vec1::<f64>().unwrap();
        let exact = exact_posterior(&kxx, &kxs, &kss, &y, noise).unwrap();
        let Prediction::Real { mean, var } = model.predict(&test, 1, 1, 0).unwrap() else {
            panic!("a regression model predicts real values");
        };
        for j in 0..test.len() {
            assert!(
                (mean[j] - exact.mean[j]).abs() < 1e-6,
                "{kernel:?} mean at {}: {} vs exact {}",
                test[j],
                mean[j],
                exact.mean[j]
            );
            let ev = exact.var[j] + noise;
            assert!(
                (var[j] - ev).abs() < 1e-6 * ev.max(1.0),
                "{kernel:?} variance at {}: {} vs exact {ev}",
                test[j],
                var[j]
            );
        }
        // The ELBO at the optimum is the collapsed bound, and with Z = X the exact evidence.
        let elbo = model.elbo_value(&x, &Targets::Real(&y), 1, 0).unwrap();
        assert!(
            (elbo - q.elbo).abs() < 1e-8 * q.elbo.abs().max(1.0),
            "{elbo} vs {}",
            q.elbo
        );
        assert!(
            (elbo - exact.log_marginal).abs() < 1e-6 * exact.log_marginal.abs().max(1.0),
            "ELBO {elbo} vs log p(y) {}",
            exact.log_marginal
        );
        // Fewer inducing points: a strict lower bound.
        let mut sparse = DeepGp::build(one_layer(kernel, 6, noise), &x, 1).unwrap();
        sparse.layers()[0].kernel().set(0.7, 1.3).unwrap();
        let qs = set_optimal(&mut sparse, &x, &y, noise);
        let e6 = sparse.elbo_value(&x, &Targets::Real(&y), 1, 0).unwrap();
        assert!((e6 - qs.elbo).abs() < 1e-8 * qs.elbo.abs().max(1.0));
        assert!(
            e6 < exact.log_marginal - 1e-3,
            "{e6} vs {}",
            exact.log_marginal
        );
    }
}

#[test]
fn dsvi_training_of_one_layer_reaches_the_optimal_sparse_bound() {
    let n = 60;
    let noise = 0.01;
    let (x, y) = regression_data(n, 9);
    let mut model = DeepGp::build(one_layer(KernelName::Rbf, 12, noise), &x, 1).unwrap();
    let opts = TrainOptions {
        epochs: 3000,
        batch_size: n,
        lr: 0.03,
        samples: 1,
        seed: 3,
        lr_drop: Some((2000, 0.003)),
        ..Default::default()
    };
    let history = model
        .train(&x, &Targets::Real(&y), &opts, &mut |_, _| {})
        .unwrap();
    assert_eq!(history.elbo.len(), 3000);
    let trained = model.elbo_value(&x, &Targets::Real(&y), 1, 0).unwrap();
    // The trained hyperparameters with the closed-form q: the DSVI q must be at that optimum.
    let noise_now = model.likelihood().noise().unwrap().unwrap();
    let q = set_optimal(&mut model, &x, &y, noise_now);
    assert!(
        trained <= q.elbo + 1e-9 * q.elbo.abs(),
        "{trained} above the optimum {}",
        q.elbo
    );
    assert!(
        q.elbo - trained < 1e-3 * q.elbo.abs().max(1.0),
        "trained ELBO {trained}, optimum {}",
        q.elbo
    );
    // Training improved on the start.
    assert!(history.elbo[2999] > history.elbo[0] + 1.0);
}

/// The GAC kernel by the formula of docs/math.md §14.2, written out with loops.
#[allow(clippy::too_many_arguments)]
fn gac_by_hand(
    x: &[f64],
    y: &[f64],
    c: &[f64],
    d: usize,
    ell: f64,
    k: &[f64],
    a: &[f64],
    s2: f64,
) -> f64 {
    let t = |p: &[f64], q: &[f64]| {
        let r = p
            .iter()
            .zip(q)
            .map(|(u, v)| (u - v).powi(2))
            .sum::<f64>()
            .sqrt()
            / ell;
        (0..10)
            .map(|n| (-k[n] * r).exp() * (k[n] * r + a[n]).cos())
            .sum::<f64>()
            / (4.0 * std::f64::consts::PI)
    };
    let nc = c.len() / d;
    let mut sum = 0.0;
    for m in 0..nc {
        let cm = &c[m * d..(m + 1) * d];
        let w: f64 = (0..nc).map(|j| t(cm, &c[j * d..(j + 1) * d]).abs()).sum();
        sum += t(x, cm) * w * t(cm, y);
    }
    s2 * sum
}

#[test]
fn the_gac_kernel_is_psd_matches_its_formula_and_passes_finite_differences() {
    let dev = Device::Cpu;
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (n, d, c) = (40, 5, 12);
    let x: Vec<f64> = (0..n * d)
        .map(|_| rng.random::<f64>() * 2.0 - 1.0)
        .collect();
    // Anchors apart from the inputs: like Matérn ½, T has a kink at ρ = 0, where finite
    // differences do not converge to a gradient.
    let anchors: Vec<f64> = (0..c * d)
        .map(|_| rng.random::<f64>() * 2.0 - 1.0)
        .collect();
    let kernel = Kernel::new(KernelName::Gac, d, 0.6, 1.7, &dev).unwrap();
    let k: Vec<f64> = (1..=10)
        .map(|i| (0.2 * std::f64::consts::PI * i as f64).sqrt() * 1.1)
        .collect();
    let a: Vec<f64> = (0..10).map(|i| 0.1 + 0.13 * i as f64).collect();
    kernel.set_gac(&k, &a).unwrap();
    let xt = Tensor::from_vec(x.clone(), (n, d), &dev).unwrap();
    let ct = Tensor::from_vec(anchors.clone(), (c, d), &dev).unwrap();
    let kv = cross_values(&kernel, &xt, &xt, &ct).unwrap();
    let (lo, hi) = sym_eigen_min_max(&kv, n);
    assert!(lo > -1e-12 * hi, "smallest eigenvalue {lo}, largest {hi}");
    for (i, j) in [(0, 0), (3, 17), (39, 5)] {
        let by_hand = gac_by_hand(
            &x[i * d..(i + 1) * d],
            &x[j * d..(j + 1) * d],
            &anchors,
            d,
            0.6,
            &k,
            &a,
            1.7,
        );
        assert!(
            (kv[i * n + j] - by_hand).abs() < 1e-12 * by_hand.abs().max(1e-6),
            "{} vs {by_hand}",
            kv[i * n + j]
        );
    }
    let diag = kernel.diag(&xt, &ct).unwrap().to_vec1::<f64>().unwrap();
    for i in 0..n {
        assert!((diag[i] - kv[i * n + i]).abs() < 1e-12 * diag[i].abs().max(1e-9));
    }
    check_gradients(&kernel, &x, n, d, &anchors, c);
}

#[test]
fn rbf_and_matern_gradients_pass_finite_differences_and_matern_matches_its_closed_form() {
    let dev = Device::Cpu;
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let (n, d) = (15, 3);
    let x: Vec<f64> = (0..n * d)
        .map(|_| rng.random::<f64>() * 2.0 - 1.0)
        .collect();
    for name in [
        KernelName::Rbf,
        KernelName::Matern12,
        KernelName::Matern32,
        KernelName::Matern52,
    ] {
        let kernel = Kernel::new(name, d, 0.8, 1.4, &dev).unwrap();
        check_gradients(&kernel, &x, n, d, &x[..d], 1);
        let xt = Tensor::from_vec(x.clone(), (n, d), &dev).unwrap();
        let kv = cross_values(&kernel, &xt, &xt, &xt).unwrap();
        let r = x[..d]
            .iter()
            .zip(&x[d..2 * d])
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt()
            / 0.8;
        let expect = 1.4
            * match name {
                KernelName::Rbf => (-0.5 * r * r).exp(),
                KernelName::Matern12 => (-r).exp(),
                KernelName::Matern32 => (1.0 + 3f64.sqrt() * r) * (-(3f64.sqrt()) * r).exp(),
                _ => (1.0 + 5f64.sqrt() * r + 5.0 * r * r / 3.0) * (-(5f64.sqrt()) * r).exp(),
            };
        assert!(
            (kv[1] - expect).abs() < 1e-12,
            "{name:?}: {} vs {expect}",
            kv[1]
        );
        let (lo, hi) = sym_eigen_min_max(&kv, n);
        assert!(lo > -1e-12 * hi);
    }
}

fn step_data(n: usize, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // An even grid that straddles the step: x = −1 + (2i + 1)/n.
    let x: Vec<f64> = (0..n)
        .map(|i| -1.0 + (2 * i + 1) as f64 / n as f64)
        .collect();
    let y = x
        .iter()
        .map(|&t| if t > 0.0 { 1.0 } else { -1.0 } + 0.02 * (rng.random::<f64>() - 0.5))
        .collect();
    (x, y)
}

fn rmse_on_step(model: &DeepGp, test: &[f64]) -> f64 {
    let Prediction::Real { mean, .. } = model.predict(test, 50, 1, 7).unwrap() else {
        panic!("regression");
    };
    let s: f64 = test
        .iter()
        .zip(&mean)
        .map(|(&t, &m)| (m - if t > 0.0 { 1.0 } else { -1.0 }).powi(2))
        .sum();
    (s / test.len() as f64).sqrt()
}

#[test]
fn a_two_layer_deep_gp_fits_a_step_that_one_rbf_gp_cannot() {
    let test: Vec<f64> = (0..400).map(|i| -0.995 + 1.99 * i as f64 / 399.0).collect();
    let opts = TrainOptions {
        epochs: 800,
        batch_size: 120,
        lr: 0.03,
        samples: 2,
        seed: 5,
        lr_drop: Some((600, 0.005)),
        ..Default::default()
    };
    let mut ratios = Vec::new();
    for noise_seed in [21, 22, 23] {
        let (x, y) = step_data(120, noise_seed);
        let mut rbf = DeepGp::build(one_layer(KernelName::Rbf, 20, 0.01), &x, 1).unwrap();
        rbf.train(&x, &Targets::Real(&y), &opts, &mut |_, _| {})
            .unwrap();
        let deep_spec = ModelSpec {
            layers: vec![
                LayerSpec {
                    kernel: KernelName::Rbf,
                    width: Some(1),
                },
                LayerSpec {
                    kernel: KernelName::Rbf,
                    width: None,
                },
            ],
            ..one_layer(KernelName::Rbf, 20, 0.01)
        };
        let mut deep = DeepGp::build(deep_spec, &x, 1).unwrap();
        deep.train(&x, &Targets::Real(&y), &opts, &mut |_, _| {})
            .unwrap();
        let (e1, e2) = (rmse_on_step(&rbf, &test), rmse_on_step(&deep, &test));
        eprintln!("step, noise seed {noise_seed}: RMSE one RBF layer {e1:.4}, two layers {e2:.4}");
        assert!(e2 < 0.85 * e1, "two layers {e2}, one layer {e1}");
        ratios.push(e2 / e1);
    }
    // Measured: 0.32, 0.69, 0.42 (mean 0.48).
    let mean = ratios.iter().sum::<f64>() / 3.0;
    assert!(mean < 0.6, "mean RMSE ratio two layers / one layer {mean}");
}

#[test]
fn gac_classifiers_separate_three_rings_and_a_model_file_predicts_the_same() {
    let (x, y) = rings(40, 31);
    let (xt, yt) = rings(30, 32);
    let opts = TrainOptions {
        epochs: 150,
        batch_size: 60,
        lr: 0.02,
        samples: 1,
        seed: 2,
        lr_drop: None,
        ..Default::default()
    };
    for layers in ["gac", "gac:4,rbf"] {
        let spec = ModelSpec {
            layers: spdeshape_gp::parse_layers(layers).unwrap(),
            inducing: 16,
            task: Task::Classification {
                classes: 3,
                likelihood_samples: 8,
            },
            seed: 4,
        };
        let mut model = DeepGp::build(spec.clone(), &x, 8).unwrap();
        let h = model
            .train(&x, &Targets::Classes(&y), &opts, &mut |_, _| {})
            .unwrap();
        assert!(h.elbo.last().unwrap() > &h.elbo[0]);
        let Prediction::Classes { labels, probs } = model.predict(&xt, 20, 8, 1).unwrap() else {
            panic!("a classifier predicts classes");
        };
        let acc = labels.iter().zip(&yt).filter(|(a, b)| a == b).count() as f64 / yt.len() as f64;
        eprintln!("{layers}: test accuracy {acc:.3} (chance 0.333)");
        assert!(acc > 0.8, "{layers}: accuracy {acc}");
        for row in probs.chunks(3) {
            assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
        // The same seed gives the same model; a file gives the same predictions.
        let mut again = DeepGp::build(spec, &x, 8).unwrap();
        again
            .train(&x, &Targets::Classes(&y), &opts, &mut |_, _| {})
            .unwrap();
        let file = serde_json::to_string(&model.to_file().unwrap()).unwrap();
        assert_eq!(
            file,
            serde_json::to_string(&again.to_file().unwrap()).unwrap()
        );
        let back = DeepGp::from_file(&serde_json::from_str(&file).unwrap()).unwrap();
        let Prediction::Classes { probs: p2, .. } = back.predict(&xt, 20, 8, 1).unwrap() else {
            panic!("a classifier predicts classes");
        };
        assert_eq!(probs, p2);
    }
}

#[test]
fn the_deep_gp_elbo_gradient_passes_finite_differences_in_every_parameter() {
    let (x, y) = rings(8, 41);
    for layers in ["gac:3,rbf", "rbf:2,gac:3", "sm2:2,matern32"] {
        let spec = ModelSpec {
            layers: spdeshape_gp::parse_layers(layers).unwrap(),
            inducing: 6,
            task: Task::Classification {
                classes: 3,
                likelihood_samples: 4,
            },
            seed: 3,
        };
        let model = DeepGp::build(spec, &x, 8).unwrap();
        // Move off the initial values (q_sqrt 1e-5 I, zero means) so that every term counts.
        let opts = TrainOptions {
            epochs: 5,
            batch_size: 24,
            lr: 0.05,
            samples: 2,
            seed: 1,
            lr_drop: None,
            ..Default::default()
        };
        let mut model = model;
        model
            .train(&x, &Targets::Classes(&y), &opts, &mut |_, _| {})
            .unwrap();
        let f = |m: &DeepGp| m.elbo_value(&x, &Targets::Classes(&y), 3, 9).unwrap();
        let grads = model
            .elbo_tensor(&x, &Targets::Classes(&y), 3, 9)
            .unwrap()
            .backward()
            .unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for (name, var) in model.named_vars() {
            let Some(g) = grads.get(var.as_tensor()) else {
                panic!("{layers}: no gradient for {name}");
            };
            let g = g.flatten_all().unwrap().to_vec1::<f64>().unwrap();
            let v0 = var
                .as_tensor()
                .flatten_all()
                .unwrap()
                .to_vec1::<f64>()
                .unwrap();
            let dims = var.as_tensor().dims().to_vec();
            let dir: Vec<f64> = (0..v0.len()).map(|_| rng.random::<f64>() - 0.5).collect();
            let at = |s: f64| {
                let v: Vec<f64> = v0.iter().zip(&dir).map(|(a, b)| a + s * b).collect();
                var.set(&Tensor::from_vec(v, dims.clone(), &Device::Cpu).unwrap())
                    .unwrap();
                f(&model)
            };
            // Richardson-extrapolated central differences (error O(h⁴)): the inner layers'
            // variances sit near their 1e-12 floor, where √ makes the ELBO stiff.
            let d = |h: f64| (at(h) - at(-h)) / (2.0 * h);
            let fd = (4.0 * d(5e-6) - d(1e-5)) / 3.0;
            at(0.0);
            let an: f64 = g.iter().zip(&dir).map(|(a, b)| a * b).sum();
            assert!(
                (fd - an).abs() <= 1e-5 * an.abs().max(1e-2),
                "{layers} {name}: finite difference {fd}, analytic {an}"
            );
        }
    }
}

#[test]
fn damaged_model_files_and_absurd_sample_counts_are_errors() {
    let (x, y) = rings(5, 51);
    let spec = ModelSpec {
        layers: spdeshape_gp::parse_layers("gac:2,rbf").unwrap(),
        inducing: 4,
        task: Task::Classification {
            classes: 3,
            likelihood_samples: 2,
        },
        seed: 1,
    };
    let model = DeepGp::build(spec, &x, 8).unwrap();
    let good = model.to_file().unwrap();
    // No layers.
    let mut f = good.clone();
    f.spec.layers.clear();
    f.means.clear();
    f.jitters.clear();
    let e = DeepGp::from_file(&f).err().unwrap().to_string();
    assert!(e.contains("no layers"), "{e}");
    // An inducing count the stored values do not have: refused before allocating.
    let mut f = good.clone();
    f.spec.inducing = usize::MAX / 16;
    let e = DeepGp::from_file(&f).err().unwrap().to_string();
    assert!(e.contains("inducing points are not"), "{e}");
    // A parameter with fewer values than its shape.
    let mut f = good.clone();
    let p = f
        .params
        .iter_mut()
        .find(|p| p.name == "layer1.q_sqrt")
        .unwrap();
    p.values.pop();
    let e = DeepGp::from_file(&f).err().unwrap().to_string();
    assert!(e.contains("layer1.q_sqrt"), "{e}");
    assert!(DeepGp::from_file(&good).is_ok());
    // Samples beyond the limit.
    let e = model
        .predict(&x, spdeshape_gp::model::MAX_SAMPLES + 1, 1, 0)
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("samples through the layers"), "{e}");
    let opts = TrainOptions {
        epochs: 1,
        batch_size: 5,
        lr: 0.01,
        samples: 20_000,
        seed: 0,
        lr_drop: None,
        ..Default::default()
    };
    let mut m2 = DeepGp::from_file(&good).unwrap();
    let e = m2
        .train(&x, &Targets::Classes(&y), &opts, &mut |_, _| {})
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("20000 samples"), "{e}");
}

#[test]
fn early_stopping_keeps_the_best_validation_epoch_and_stops_after_the_patience() {
    let (x, y) = rings(30, 41);
    let (xv, yv) = rings(8, 42);
    let opts = TrainOptions {
        epochs: 400,
        batch_size: 90,
        lr: 0.03,
        seed: 3,
        patience: 15,
        ..Default::default()
    };
    let spec = ModelSpec {
        layers: spdeshape_gp::parse_layers("gac").unwrap(),
        inducing: 12,
        task: Task::Classification {
            classes: 3,
            likelihood_samples: 8,
        },
        seed: 5,
    };
    let v = Validation { x: &xv, y: &yv };
    let mut model = DeepGp::build(spec.clone(), &x, 8).unwrap();
    let h = model
        .train_with(&x, &Targets::Classes(&y), &opts, Some(v), &mut |_, _| {})
        .unwrap();
    assert_eq!(h.validation.len(), h.elbo.len());
    let best = h.best_epoch.expect("a validated run keeps a best epoch");
    // The kept epoch is the first best validation score ...
    let top = h
        .validation
        .iter()
        .cloned()
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(h.validation[best], top);
    assert!(h.validation[..best].iter().all(|&s| s < top));
    // ... training stopped `patience` epochs after it (or ran out of epochs) ...
    assert!(
        h.elbo.len() == opts.epochs || h.elbo.len() == best + opts.patience + 1,
        "{} epochs, best {best}",
        h.elbo.len()
    );
    eprintln!(
        "early stopping: {} of {} epochs, best epoch {best}, validation {top:.4}",
        h.elbo.len(),
        opts.epochs
    );
    assert!(
        h.elbo.len() < opts.epochs,
        "the validation score never stopped improving"
    );
    // ... and the model holds that epoch's parameters: its score is the recorded one.
    assert_eq!(model.validation_score(v, &opts).unwrap(), top);
    // Without validation rows every epoch runs and nothing is recorded.
    let mut plain = DeepGp::build(spec, &x, 8).unwrap();
    let p = plain
        .train(&x, &Targets::Classes(&y), &opts, &mut |_, _| {})
        .unwrap();
    assert_eq!(p.elbo.len(), opts.epochs);
    assert!(p.validation.is_empty() && p.best_epoch.is_none());
    // The stopped run's first epochs are the plain run's: validation does not change training.
    assert_eq!(p.elbo[..h.elbo.len()], h.elbo[..]);
}
