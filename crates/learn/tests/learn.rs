//! SCC and the grouped tHFS on planted data.
use faer::Mat;
use spdeshape_learn::{scc, SccParams};
use spdeshape_testkit::Rng;

fn planted(p: usize, k: usize, n: usize, seed: u64) -> (Mat<f64>, Mat<f64>) {
    let mut rng = spdeshape_testkit::rng(seed);
    let mut d = Mat::<f64>::from_fn(p, k, |_, _| rng.random_range(-1.0..1.0));
    for a in 0..k {
        let l = (0..p).map(|i| d[(i, a)] * d[(i, a)]).sum::<f64>().sqrt();
        for i in 0..p {
            d[(i, a)] /= l;
        }
    }
    let mut x = Mat::<f64>::zeros(p, n);
    for j in 0..n {
        for _ in 0..2 {
            let a = rng.random_range(0..k);
            let c = rng.random_range(0.5..1.5) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            for i in 0..p {
                x[(i, j)] += c * d[(i, a)];
            }
        }
    }
    (d, x)
}

#[test]
fn scc_objective_decreases_codes_are_sparse_and_reconstruct() {
    let (_, x) = planted(16, 24, 3000, 7);
    let params = SccParams {
        atoms: 24,
        epochs: 10,
        preprocess: false,
        ..SccParams::default()
    };
    let r = scc(x.as_ref(), &params).unwrap();
    let o = &r.objective;
    eprintln!("SCC objective by epoch: {o:?}");
    assert!(o.last().unwrap() < &(0.5 * o[0]) || o.windows(2).all(|w| w[1] <= w[0] * 1.0001));
    assert!(o.last().unwrap() < o.first().unwrap());
    let nnz = (0..r.codes.ncols())
        .map(|j| (0..24).filter(|&a| r.codes[(a, j)] != 0.0).count())
        .sum::<usize>() as f64
        / r.codes.ncols() as f64;
    assert!(nnz < 6.0, "mean support {nnz}");
    let rec = &r.dictionary * &r.codes - &x;
    let rel = rec.norm_l2() / x.norm_l2();
    eprintln!("SCC: mean support {nnz:.2}, relative reconstruction error {rel:.3}");
    assert!(rel < 0.2, "{rel}");
    // Deterministic: same seed, same result; another seed, another dictionary.
    let again = scc(x.as_ref(), &params).unwrap();
    assert_eq!(again.dictionary, r.dictionary);
    assert_eq!(again.codes, r.codes);
    let other = scc(
        x.as_ref(),
        &SccParams {
            seed: 1,
            ..params.clone()
        },
    )
    .unwrap();
    assert_ne!(other.dictionary, r.dictionary);
    // Atoms stay unit norm.
    for a in 0..24 {
        let l = (0..16)
            .map(|i| r.dictionary[(i, a)].powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((l - 1.0).abs() < 1e-12);
    }
}

#[test]
fn grouped_thfs_features_have_the_documented_shape_and_code_unseen_subjects() {
    use spdeshape_learn::{GroupedModel, GroupedParams, Pooling};
    let rows = Mat::<f64>::from_fn(12, 50, |s, i| ((s * 50 + i) as f64 * 0.1).sin());
    let model = GroupedModel::fit(rows.as_ref(), &GroupedParams::default()).unwrap();
    assert_eq!(
        (model.dictionary.nrows(), model.dictionary.ncols()),
        (10, 40)
    );
    let feats = model.transform(rows.as_ref()).unwrap();
    assert_eq!((feats.nrows(), feats.ncols()), (12, 5 * 40));
    // Coding a sample a dictionary has not seen solves the lasso: its optimality (KKT)
    // conditions |d_aᵀ(x − Dz)| <= λ, with equality and z_a's sign on the support, hold for
    // random unit atoms.
    let mut rng = spdeshape_testkit::rng(11);
    let (p, k) = (10, 15);
    let mut d = Mat::<f64>::from_fn(p, k, |_, _| rng.random_range(-1.0..1.0));
    for a in 0..k {
        let n = (0..p).map(|i| d[(i, a)] * d[(i, a)]).sum::<f64>().sqrt();
        for i in 0..p {
            d[(i, a)] /= n;
        }
    }
    let params = spdeshape_learn::SccParams::default();
    let x: Vec<f64> = (0..p).map(|_| rng.random_range(-1.0..1.0)).collect();
    let z = spdeshape_learn::scc::encode(d.as_ref(), &x, &params);
    let mut xs = x.clone();
    spdeshape_learn::scc::preprocess(&mut xs, false);
    assert!(z.iter().any(|&v| v != 0.0) && z.contains(&0.0));
    for a in 0..k {
        let mut corr = 0.0;
        for i in 0..p {
            let dz: f64 = (0..k).map(|b| d[(i, b)] * z[b]).sum();
            corr += d[(i, a)] * (xs[i] - dz);
        }
        if z[a] != 0.0 {
            assert!(
                (corr - params.lambda * z[a].signum()).abs() < 1e-8,
                "atom {a}: {corr}"
            );
        } else {
            assert!(corr.abs() <= params.lambda + 1e-8, "atom {a}: {corr}");
        }
    }
    let max = GroupedModel::fit(
        rows.as_ref(),
        &GroupedParams {
            pooling: Pooling::Max,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(max.transform(rows.as_ref()).unwrap().ncols(), 40);
    assert!(GroupedModel::fit(rows.as_ref().subcols(0, 48), &GroupedParams::default()).is_err());
    assert!(model.transform(rows.as_ref().subcols(0, 40)).is_err());
}

/// SCC with one atom and one coordinate pass, written out plainly: the code of a sample is
/// `soft(d·x, λ)` (the atom has unit norm), the residual `r = d z − x`, the atom steps
/// `d ← d − z r / A` and is renormalized, `A` accumulating `z²` over all epochs.
fn reference_one_atom(x: &Mat<f64>, lambda: f64, epochs: usize, seed: u64) -> (Vec<f64>, Vec<f64>) {
    use rand::SeedableRng;
    let (p, n) = (x.nrows(), x.ncols());
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let j0 = rng.random_range(0..n);
    let norm = |v: &mut Vec<f64>| {
        let l = v.iter().map(|a| a * a).sum::<f64>().sqrt();
        v.iter_mut().for_each(|a| *a /= l);
    };
    let mut d: Vec<f64> = (0..p).map(|i| x[(i, j0)]).collect();
    norm(&mut d);
    let mut z = vec![0.0; n];
    let mut a = 0.0;
    for _ in 0..epochs {
        for s in 0..n {
            let dx: f64 = (0..p).map(|i| d[i] * x[(i, s)]).sum();
            z[s] = dx.signum() * (dx.abs() - lambda).max(0.0);
            if z[s] != 0.0 {
                let r: Vec<f64> = (0..p).map(|i| d[i] * z[s] - x[(i, s)]).collect();
                a += z[s] * z[s];
                for i in 0..p {
                    d[i] -= z[s] * r[i] / a;
                }
                norm(&mut d);
            }
        }
    }
    (d, z)
}

#[test]
fn scc_matches_a_plain_reference_on_a_small_problem() {
    let mut rng = spdeshape_testkit::rng(5);
    let x = Mat::<f64>::from_fn(6, 40, |_, _| rng.random_range(-1.0..1.0));
    let params = SccParams {
        atoms: 1,
        layers: 1,
        epochs: 3,
        lambda: 0.1,
        preprocess: false,
        seed: 9,
        ..SccParams::default()
    };
    let r = scc(x.as_ref(), &params).unwrap();
    let (d, z) = reference_one_atom(&x, 0.1, 3, 9);
    for i in 0..6 {
        assert!(
            (r.dictionary[(i, 0)] - d[i]).abs() < 1e-12,
            "atom entry {i}"
        );
    }
    for s in 0..40 {
        assert!((r.codes[(0, s)] - z[s]).abs() < 1e-12, "code {s}");
    }
}
