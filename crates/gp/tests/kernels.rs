//! The spectral mixture kernel and the plain GAC ablation against their formulas, and NN + GP
//! model files and cross-validation on clouds of known classes.

mod common;
use candle_core::{Device, Tensor};
use common::{check_gradients, eigenvalues, rings};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spdeshape_gp::kernel::cross_values;
use spdeshape_gp::{
    parse_layers, DeepGp, GpClassifier, Kernel, KernelName, ModelSpec, NetworkSpec, Prediction,
    Targets, Task, TrainOptions, Trained, TrainedFile,
};
use spdeshape_learn::{cross_validate_classes, CvParams};
use std::f64::consts::PI;

fn uniform(n: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
    (0..n).map(|_| rng.random::<f64>() * 2.0 - 1.0).collect()
}

#[test]
fn the_spectral_mixture_kernel_is_wilson_and_adams_eq_12_psd_and_differentiable() {
    let dev = Device::Cpu;
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let (n, d, q) = (30, 3, 3);
    let x = uniform(n * d, &mut rng);
    let kernel = Kernel::new(
        KernelName::SpectralMixture { components: q },
        d,
        0.7,
        1.3,
        &dev,
    )
    .unwrap();
    let raw_w = [0.3, -0.4, 0.1];
    let mu: Vec<f64> = (0..q * d).map(|_| rng.random::<f64>() * 1.5).collect();
    let ell: Vec<f64> = (0..q * d).map(|_| 0.4 + rng.random::<f64>()).collect();
    kernel.set_sm(&raw_w, &mu, &ell).unwrap();
    let xt = Tensor::from_vec(x.clone(), (n, d), &dev).unwrap();
    let kv = cross_values(&kernel, &xt, &xt, &xt).unwrap();
    // The formula, written out: σ² Σ_q w_q exp(−½ Σ_p τ_p²/ℓ_qp²) cos(2π τ·μ_q).
    let z: f64 = raw_w.iter().map(|r: &f64| r.exp()).sum();
    let by_hand = |i: usize, j: usize| {
        let tau: Vec<f64> = (0..d).map(|p| x[i * d + p] - x[j * d + p]).collect();
        1.3 * (0..q)
            .map(|c| {
                let e: f64 = (0..d).map(|p| (tau[p] / ell[c * d + p]).powi(2)).sum();
                let dot: f64 = (0..d).map(|p| tau[p] * mu[c * d + p]).sum();
                raw_w[c].exp() / z * (-0.5 * e).exp() * (2.0 * PI * dot).cos()
            })
            .sum::<f64>()
    };
    for i in 0..n {
        for j in 0..n {
            let e = by_hand(i, j);
            assert!(
                (kv[i * n + j] - e).abs() < 1e-13,
                "({i}, {j}): {} vs {e}",
                kv[i * n + j]
            );
        }
    }
    let diag = kernel.diag(&xt, &xt).unwrap().to_vec1::<f64>().unwrap();
    assert!(diag.iter().all(|v| (v - 1.3).abs() < 1e-14));
    let ev = eigenvalues(&kv, n);
    let (lo, hi) = (ev[0], ev[n - 1]);
    assert!(lo > -1e-12 * hi, "smallest eigenvalue {lo}, largest {hi}");
    check_gradients(&kernel, &x, n, d, &x[..d], 1);
    // One component at zero frequency is the RBF kernel.
    let sm1 = Kernel::new(
        KernelName::SpectralMixture { components: 1 },
        d,
        0.8,
        1.4,
        &dev,
    )
    .unwrap();
    let rbf = Kernel::new(KernelName::Rbf, d, 0.8, 1.4, &dev).unwrap();
    let a = cross_values(&sm1, &xt, &xt, &xt).unwrap();
    let b = cross_values(&rbf, &xt, &xt, &xt).unwrap();
    for (u, v) in a.iter().zip(&b) {
        assert!((u - v).abs() < 1e-15, "{u} vs {v}");
    }
    // Descriptions.
    assert_eq!(
        KernelName::parse("sm"),
        Some(KernelName::SpectralMixture { components: 4 })
    );
    assert_eq!(KernelName::parse("sm7").unwrap().to_string(), "sm7");
    assert_eq!(KernelName::parse("sm0"), None);
    assert_eq!(KernelName::parse("sm65"), None);
    let e = parse_layers("sm99:3,rbf").err().unwrap().to_string();
    assert!(e.contains("unknown kernel `sm99`"), "{e}");
}

/// Noisy samples of a sine of period 0.25 on [0, 2].
fn periodic(n: usize, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let x: Vec<f64> = (0..n).map(|i| 2.0 * i as f64 / (n - 1) as f64).collect();
    let y = x
        .iter()
        .map(|&t| (2.0 * PI * t / 0.25).sin() + 0.05 * (rng.random::<f64>() - 0.5))
        .collect();
    (x, y)
}

#[test]
fn a_spectral_mixture_gp_extrapolates_a_period_that_an_rbf_gp_cannot() {
    // Train on [0, 2], predict on (2, 2.5]: the RBF posterior reverts to its mean within a
    // lengthscale, while a spectral mixture component at the sine's frequency (4 cycles per
    // unit) keeps the oscillation. Both start from the same lengthscale; the frequency is set
    // near the truth (4.4 instead of 4) and learnt from there, as an initialization from the
    // periodogram would give.
    let (x, y) = periodic(80, 3);
    let test: Vec<f64> = (1..=25).map(|i| 2.0 + 0.02 * i as f64).collect();
    let truth: Vec<f64> = test.iter().map(|&t| (2.0 * PI * t / 0.25).sin()).collect();
    let opts = TrainOptions {
        epochs: 400,
        batch_size: 80,
        lr: 0.02,
        samples: 1,
        seed: 1,
        lr_drop: None,
        ..Default::default()
    };
    let mut rmse = Vec::new();
    for kernel in [
        KernelName::Rbf,
        KernelName::SpectralMixture { components: 1 },
    ] {
        let spec = ModelSpec {
            layers: vec![spdeshape_gp::LayerSpec {
                kernel,
                width: None,
            }],
            inducing: 40,
            task: Task::Regression {
                outputs: 1,
                noise: 0.01,
            },
            seed: 1,
        };
        let mut model = DeepGp::build(spec, &x, 1).unwrap();
        let k = model.layers()[0].kernel();
        if let KernelName::SpectralMixture { .. } = kernel {
            k.set_sm(&[0.0], &[4.4], &[1.0]).unwrap();
        } else {
            k.set(1.0, 1.0).unwrap();
        }
        model
            .train(&x, &Targets::Real(&y), &opts, &mut |_, _| {})
            .unwrap();
        let Prediction::Real { mean, .. } = model.predict(&test, 1, 1, 0).unwrap() else {
            panic!("regression");
        };
        let e = (mean
            .iter()
            .zip(&truth)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            / test.len() as f64)
            .sqrt();
        eprintln!("{kernel}: extrapolation RMSE {e:.3}");
        rmse.push(e);
    }
    // The sine's RMS is 0.71: the RBF GP's error is about that, the SM GP's far below it.
    assert!(
        rmse[1] < 0.3 * rmse[0],
        "SM {:.3} vs RBF {:.3}",
        rmse[1],
        rmse[0]
    );
}

/// `s² T(x, x')` with `T` of docs/math.md §14.2, written out.
fn plain_by_hand(p: &[f64], q: &[f64], ell: f64, s2: f64) -> f64 {
    let r = p
        .iter()
        .zip(q)
        .map(|(u, v)| (u - v).powi(2))
        .sum::<f64>()
        .sqrt()
        / ell;
    s2 * (1..=10)
        .map(|n| {
            let k = (0.2 * PI * n as f64).sqrt();
            let a = 0.5 * PI * (n - 1) as f64 / 9.0;
            (-k * r).exp() * (k * r + a).cos()
        })
        .sum::<f64>()
        / (4.0 * PI)
}

#[test]
fn the_plain_gac_kernel_is_the_base_function_not_psd_and_its_layer_clamps() {
    let dev = Device::Cpu;
    let mut rng = ChaCha8Rng::seed_from_u64(22);
    let (n, d) = (40, 5);
    let x = uniform(n * d, &mut rng);
    let kernel = Kernel::new(KernelName::GacPlain, d, 1.5, 1.7, &dev).unwrap();
    let xt = Tensor::from_vec(x.clone(), (n, d), &dev).unwrap();
    let kv = cross_values(&kernel, &xt, &xt, &xt).unwrap();
    for i in 0..n {
        for j in 0..n {
            let e = plain_by_hand(&x[i * d..(i + 1) * d], &x[j * d..(j + 1) * d], 1.5, 1.7);
            assert!(
                (kv[i * n + j] - e).abs() < 1e-13,
                "{} vs {e}",
                kv[i * n + j]
            );
        }
    }
    let diag = kernel.diag(&xt, &xt).unwrap().to_vec1::<f64>().unwrap();
    for i in 0..n {
        // The cross matrix sees ρ = √(1e-30)/ℓ on its diagonal (the clamp before √).
        assert!(
            (diag[i] - kv[i * n + i]).abs() < 1e-12,
            "{} vs {}",
            diag[i],
            kv[i * n + i]
        );
    }
    // Not PSD: the reason for the clamp (docs/math.md §14.2).
    let lo = eigenvalues(&kv, n)[0];
    assert!(lo < -1e-3, "smallest eigenvalue {lo}: expected indefinite");

    // In a layer (inducing points at these inputs) the clamp lifts K_ZZ to PSD and is
    // reported.
    let spec = ModelSpec {
        layers: parse_layers("gac-plain").unwrap(),
        inducing: n,
        task: Task::Regression {
            outputs: 1,
            noise: 0.1,
        },
        seed: 2,
    };
    let model = DeepGp::build(spec, &x, d).unwrap();
    let layer = &model.layers()[0];
    layer.kernel().set(1.5, 1.7).unwrap();
    let z = layer.inducing().clone();
    let kzz = cross_values(layer.kernel(), &z, &z, &z).unwrap();
    let m = layer.num_inducing();
    let lo = eigenvalues(&kzz, m)[0];
    let (l, clamp) = layer.chol_kzz().unwrap();
    assert!(
        lo < 0.0,
        "the inducing covariance was PSD ({lo}); no clamp to test"
    );
    assert!(
        (clamp + lo).abs() < 1e-12 * lo.abs().max(1.0),
        "{clamp} vs {lo}"
    );
    assert_eq!(layer.clamp(), clamp);
    // L Lᵀ = K_ZZ + (c + jitter·mean diagonal) I.
    let lv = l.to_vec2::<f64>().unwrap();
    let mean_diag = (0..m).map(|i| kzz[i * m + i]).sum::<f64>() / m as f64;
    for i in 0..m {
        for j in 0..m {
            let llt: f64 = (0..m).map(|k| lv[i][k] * lv[j][k]).sum();
            let mut want = kzz[i * m + j];
            if i == j {
                want += clamp + layer.jitter() * mean_diag;
            }
            assert!((llt - want).abs() < 1e-12, "({i}, {j}): {llt} vs {want}");
        }
    }
    // The model still learns: three rings.
    let (xr, yr) = rings(30, 23);
    let (xs, ys) = rings(20, 24);
    let spec = ModelSpec {
        layers: parse_layers("gac-plain").unwrap(),
        inducing: 16,
        task: Task::Classification {
            classes: 3,
            likelihood_samples: 8,
        },
        seed: 2,
    };
    let mut model = DeepGp::build(spec, &xr, 8).unwrap();
    let opts = TrainOptions {
        epochs: 150,
        batch_size: 45,
        lr: 0.02,
        samples: 1,
        seed: 2,
        lr_drop: None,
        ..Default::default()
    };
    model
        .train(&xr, &Targets::Classes(&yr), &opts, &mut |_, _| {})
        .unwrap();
    let Prediction::Classes { labels, .. } = model.predict(&xs, 20, 8, 1).unwrap() else {
        panic!("classes");
    };
    let acc = labels.iter().zip(&ys).filter(|(a, b)| a == b).count() as f64 / ys.len() as f64;
    eprintln!(
        "gac-plain on rings: accuracy {acc:.3}, clamp {:.3e}",
        model.layers()[0].clamp()
    );
    assert!(acc > 0.6, "accuracy {acc} (chance 0.333)");
}

/// `per` clouds of `p` points of each class: a sphere, a cube's surface and a 3:2:1
/// ellipsoid, each rotated at random and scaled by e^{±1}.
fn clouds(per: usize, p: usize, seed: u64) -> (Vec<f64>, Vec<usize>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for c in 0..3 {
        for _ in 0..per {
            // A random rotation from a normalized random quaternion.
            let mut q: Vec<f64> = (0..4).map(|_| rng.random::<f64>() - 0.5).collect();
            let nq = q.iter().map(|v| v * v).sum::<f64>().sqrt();
            q.iter_mut().for_each(|v| *v /= nq);
            let (w, a, b, cc) = (q[0], q[1], q[2], q[3]);
            let r = [
                [
                    1.0 - 2.0 * (b * b + cc * cc),
                    2.0 * (a * b - w * cc),
                    2.0 * (a * cc + w * b),
                ],
                [
                    2.0 * (a * b + w * cc),
                    1.0 - 2.0 * (a * a + cc * cc),
                    2.0 * (b * cc - w * a),
                ],
                [
                    2.0 * (a * cc - w * b),
                    2.0 * (b * cc + w * a),
                    1.0 - 2.0 * (a * a + b * b),
                ],
            ];
            let scale = (2.0 * rng.random::<f64>() - 1.0).exp();
            for _ in 0..p {
                let mut v: Vec<f64> = (0..3).map(|_| rng.random::<f64>() * 2.0 - 1.0).collect();
                match c {
                    0 | 2 => {
                        let n = v.iter().map(|t| t * t).sum::<f64>().sqrt().max(1e-9);
                        v.iter_mut().for_each(|t| *t /= n);
                        if c == 2 {
                            v[0] *= 3.0;
                            v[1] *= 2.0;
                        }
                    }
                    _ => {
                        let k = rng.random_range(0..3);
                        v[k] = if rng.random::<bool>() { 1.0 } else { -1.0 };
                    }
                }
                for row in &r {
                    x.push(scale * (row[0] * v[0] + row[1] * v[1] + row[2] * v[2]));
                }
            }
            y.push(c);
        }
    }
    (x, y)
}

#[test]
fn nn_gp_model_files_predict_the_same_and_cross_validation_runs_on_clouds() {
    let p = 64;
    let (x, y) = clouds(10, p, 31);
    let (xt, yt) = clouds(6, p, 32);
    let names: Vec<String> = ["sphere", "cube", "ellipsoid"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let spec = ModelSpec {
        layers: parse_layers("gac").unwrap(),
        inducing: 12,
        task: Task::Classification {
            classes: 3,
            likelihood_samples: 8,
        },
        seed: 1,
    };
    let net = NetworkSpec {
        kind: Default::default(),
        points: p,
        hidden: 32,
        features: 16,
    };
    let opts = TrainOptions {
        epochs: 120,
        batch_size: 15,
        lr: 0.03,
        samples: 1,
        seed: 1,
        lr_drop: None,
        ..Default::default()
    };
    let trained = Trained::fit_clouds(
        spec.clone(),
        net,
        &x,
        &y,
        names.clone(),
        &opts,
        &mut |_, _| {},
    )
    .unwrap();
    assert_eq!(trained.input_dim(), 3 * p);
    assert_eq!(trained.seconds.len(), 120);
    let Prediction::Classes { labels, probs } = trained.predict(&xt, 20, 8, 3).unwrap() else {
        panic!("classes");
    };
    let acc = labels.iter().zip(&yt).filter(|(a, b)| a == b).count() as f64 / yt.len() as f64;
    eprintln!("NN + GP on sphere / cube / ellipsoid clouds: test accuracy {acc:.3}");
    assert!(acc >= 0.8, "accuracy {acc} (chance 0.333)");
    // Through a file: the same predictions, bit for bit.
    let text = serde_json::to_string(&trained.to_file().unwrap()).unwrap();
    let file: TrainedFile = serde_json::from_str(&text).unwrap();
    let back = Trained::from_file(&file).unwrap();
    let Prediction::Classes { probs: p2, .. } = back.predict(&xt, 20, 8, 3).unwrap() else {
        panic!("classes");
    };
    assert_eq!(probs, p2);
    // A damaged network is refused before anything is allocated.
    let mut bad = file.clone();
    bad.network.as_mut().unwrap().spec.hidden = usize::MAX / 8;
    let e = Trained::from_file(&bad).err().unwrap().to_string();
    assert!(e.contains("w1"), "{e}");
    let mut bad = file.clone();
    bad.network.as_mut().unwrap().spec.features = 15;
    let e = Trained::from_file(&bad).err().unwrap().to_string();
    assert!(e.contains("15 features"), "{e}");
    // Rows that are not clouds of the model's size.
    assert!(trained.predict(&xt[..3 * p - 3], 2, 2, 0).is_err());

    // Cross-validation with the network in every fold.
    // Cross-validation with the network in every fold, through the common CV.
    let cv = CvParams {
        folds: 3,
        repeats: 1,
        ..Default::default()
    };
    let gp = GpClassifier {
        network: Some(net),
        predict_samples: 10,
        ..GpClassifier::new(spec.clone(), TrainOptions { epochs: 80, ..opts })
    };
    let rows = |v: &[f64], d: usize| faer::Mat::from_fn(v.len() / d, d, |i, j| v[i * d + j]);
    let report =
        cross_validate_classes(rows(&x, 3 * p).as_ref(), &y, 3, &gp, &cv, &|_, _| {}).unwrap();
    eprintln!("NN + GP 3-fold CV: {:.3}", report.mean.acc);
    assert!(report.mean.acc >= 0.7, "{:.3}", report.mean.acc);
    assert_eq!(report.pooled_matrix.iter().flatten().sum::<usize>(), 30);
    // Three classes: the macro one-vs-rest AUC of the class probabilities, and no SEN/SPE.
    assert!(report.mean.auc > 0.7, "{}", report.mean.auc);
    assert!(report.mean.sen.is_nan() && report.mean.recall.len() == 3);
    assert_eq!(report.repeats[0].class_scores.len(), 30 * 3);
    let e = cross_validate_classes(
        rows(&x[..30 * 3 * (p - 1)], 3 * (p - 1)).as_ref(),
        &y,
        3,
        &gp,
        &cv,
        &|_, _| {},
    )
    .err()
    .unwrap()
    .to_string();
    assert!(e.contains("not clouds of 64 points"), "{e}");
}

#[test]
fn gac_with_fixed_k_means_anchors_learns_keeps_its_anchors_and_round_trips() {
    let (x, y) = rings(40, 61);
    let (xt, yt) = rings(30, 62);
    let spec = ModelSpec {
        layers: parse_layers("gac-kmeans").unwrap(),
        inducing: 16,
        task: Task::Classification {
            classes: 3,
            likelihood_samples: 8,
        },
        seed: 4,
    };
    let mut model = DeepGp::build(spec, &x, 8).unwrap();
    let before = model.layers()[0]
        .anchors()
        .unwrap()
        .flatten_all()
        .unwrap()
        .to_vec1::<f64>()
        .unwrap();
    // 64 centres of the 120 training rows, not the 16 inducing points.
    assert_eq!(before.len(), 64 * 8);
    let opts = TrainOptions {
        epochs: 150,
        batch_size: 60,
        lr: 0.02,
        samples: 1,
        seed: 2,
        lr_drop: None,
        ..Default::default()
    };
    model
        .train(&x, &Targets::Classes(&y), &opts, &mut |_, _| {})
        .unwrap();
    let after = model.layers()[0]
        .anchors()
        .unwrap()
        .flatten_all()
        .unwrap()
        .to_vec1::<f64>()
        .unwrap();
    assert_eq!(before, after, "fixed anchors moved in training");
    let Prediction::Classes { labels, probs } = model.predict(&xt, 20, 8, 1).unwrap() else {
        panic!("classes");
    };
    let acc = labels.iter().zip(&yt).filter(|(a, b)| a == b).count() as f64 / yt.len() as f64;
    eprintln!("gac-kmeans on rings: accuracy {acc:.3}");
    assert!(acc > 0.8, "accuracy {acc} (chance 0.333)");
    let file = model.to_file().unwrap();
    let back =
        DeepGp::from_file(&serde_json::from_str(&serde_json::to_string(&file).unwrap()).unwrap())
            .unwrap();
    let Prediction::Classes { probs: p2, .. } = back.predict(&xt, 20, 8, 1).unwrap() else {
        panic!("classes");
    };
    assert_eq!(probs, p2);
    let mut bad = file.clone();
    bad.anchors[0] = None;
    let e = DeepGp::from_file(&bad).err().unwrap().to_string();
    assert!(e.contains("no anchors"), "{e}");
    let mut bad = file;
    bad.anchors[0].as_mut().unwrap().pop();
    let e = DeepGp::from_file(&bad).err().unwrap().to_string();
    assert!(e.contains("anchor values"), "{e}");
}
