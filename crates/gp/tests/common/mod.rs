//! Helpers shared by the GP tests.
#![allow(dead_code)]

use candle_core::{Device, Tensor, Var};
use faer::{Mat, Side};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spdeshape_gp::param::Named;
use spdeshape_gp::Kernel;

/// The eigenvalues of the symmetric part of `k` (`n × n`, row-major), ascending.
pub fn eigenvalues(k: &[f64], n: usize) -> Vec<f64> {
    let m = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (k[i * n + j] + k[j * n + i]));
    let e = m.self_adjoint_eigen(Side::Lower).unwrap();
    let s = e.S().column_vector();
    let mut v: Vec<f64> = (0..n).map(|i| s[i]).collect();
    v.sort_by(f64::total_cmp);
    v
}

/// The smallest and largest eigenvalue of the symmetric part of `k`.
pub fn sym_eigen_min_max(k: &[f64], n: usize) -> (f64, f64) {
    let v = eigenvalues(k, n);
    (v[0], v[n - 1])
}

/// Central differences of f = Σ W ⊙ k(X, X) in every raw hyperparameter and in the inputs.
pub fn check_gradients(kernel: &Kernel, x: &[f64], n: usize, d: usize, anchors: &[f64], c: usize) {
    let dev = Device::Cpu;
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let w = Tensor::from_vec(
        (0..n * n)
            .map(|_| rng.random::<f64>() - 0.5)
            .collect::<Vec<_>>(),
        (n, n),
        &dev,
    )
    .unwrap();
    let ct = Tensor::from_vec(anchors.to_vec(), (c, d), &dev).unwrap();
    let xv = Var::from_vec(x.to_vec(), (n, d), &dev).unwrap();
    let f = |xx: &Tensor| {
        (kernel.cross(xx, xx, &ct).unwrap() * &w)
            .unwrap()
            .sum_all()
            .unwrap()
    };
    let mut vars = Vec::new();
    kernel.named("", &mut vars);
    let grads = f(xv.as_tensor()).backward().unwrap();
    vars.push(("x".into(), xv.clone()));
    for (name, var) in &vars {
        let g = grads
            .get(var.as_tensor())
            .unwrap()
            .flatten_all()
            .unwrap()
            .to_vec1::<f64>()
            .unwrap();
        let v0 = var
            .as_tensor()
            .flatten_all()
            .unwrap()
            .to_vec1::<f64>()
            .unwrap();
        let dims = var.as_tensor().dims().to_vec();
        let dir: Vec<f64> = (0..v0.len()).map(|_| rng.random::<f64>() - 0.5).collect();
        let h = 1e-6;
        let at = |s: f64| {
            let v: Vec<f64> = v0.iter().zip(&dir).map(|(a, b)| a + s * b).collect();
            var.set(&Tensor::from_vec(v, dims.clone(), &dev).unwrap())
                .unwrap();
            f(xv.as_tensor()).to_scalar::<f64>().unwrap()
        };
        let fd = (at(h) - at(-h)) / (2.0 * h);
        at(0.0);
        let an: f64 = g.iter().zip(&dir).map(|(a, b)| a * b).sum();
        assert!(
            (fd - an).abs() <= 1e-6 * an.abs().max(1e-4),
            "{:?} {name}: finite difference {fd}, analytic {an}",
            kernel.name()
        );
    }
}

/// Three classes of points in 8 dimensions: noisy rings of different radii (not linearly
/// separable).
pub fn rings(n_per: usize, seed: u64) -> (Vec<f64>, Vec<usize>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let d = 8;
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for c in 0..3 {
        for _ in 0..n_per {
            let v: Vec<f64> = (0..d).map(|_| rng.random::<f64>() - 0.5).collect();
            let norm = v.iter().map(|a| a * a).sum::<f64>().sqrt();
            let r = 1.0 + c as f64 + 0.3 * (rng.random::<f64>() - 0.5);
            x.extend(v.iter().map(|a| a / norm * r));
            y.push(c);
        }
    }
    (x, y)
}
