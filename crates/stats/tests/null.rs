//! The null holds: on smooth noise without a group effect, the family-wise error rate of
//! max-|t|, TFCE and cluster-mass inference is the nominal 5 %, within the binomial bound.
use faer::Mat;
use spdeshape_stats::{permutation_inference, Design, Graph, InferenceSettings};
use spdeshape_testkit::Rng;

/// Smooth Gaussian noise on the sphere's vertices: white noise averaged over the
/// neighbourhood `rounds` times (correlated over a few edges, as smoothed thickness is).
fn smooth_noise(g: &Graph, rng: &mut impl Rng, rounds: usize) -> Vec<f64> {
    let n = g.n();
    let normal = |rng: &mut dyn rand::RngCore| {
        let u: f64 = rng.random_range(f64::EPSILON..1.0);
        let v: f64 = rng.random_range(0.0..1.0);
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    };
    let mut x: Vec<f64> = (0..n).map(|_| normal(rng)).collect();
    for _ in 0..rounds {
        x = (0..n)
            .map(|v| {
                let nb = g.of(v);
                (x[v] + nb.iter().map(|&u| x[u as usize]).sum::<f64>()) / (1 + nb.len()) as f64
            })
            .collect();
    }
    x
}

#[test]
fn the_family_wise_error_rate_is_five_percent_under_the_null() {
    let sphere = spdeshape_mesh::shapes::icosphere(3, 50.0);
    let g = Graph::new(
        sphere.vertices(),
        sphere.faces(),
        &vec![true; sphere.n_vertices()],
    )
    .unwrap();
    let mut rng = spdeshape_testkit::rng(11);
    let (datasets, n) = (200, 16);
    let s = InferenceSettings {
        permutations: 200,
        cluster_p: 0.01,
        ..Default::default()
    };
    let mut hits = [0usize; 3];
    for k in 0..datasets {
        let first: Vec<bool> = (0..n).map(|i| i < n / 2).collect();
        // A covariate that drives the data, so Freedman–Lane has something to remove.
        let age: Vec<f64> = (0..n).map(|_| rng.random_range(55.0..85.0)).collect();
        let cov = Mat::<f64>::from_fn(n, 1, |i, _| age[i]);
        let d = Design::new(&first, cov.as_ref(), &["age".into()]).unwrap();
        let fields: Vec<Vec<f64>> = (0..n).map(|_| smooth_noise(&g, &mut rng, 3)).collect();
        let y = Mat::<f64>::from_fn(n, g.n(), |i, v| 2.5 + 0.01 * age[i] + 0.1 * fields[i][v]);
        let s = InferenceSettings {
            seed: k as u64,
            ..s.clone()
        };
        let r = permutation_inference(&d, y.as_ref(), &g, None, &s, &|_| {}).unwrap();
        let any = |p: &[f64]| p.iter().any(|&p| p < 0.05);
        hits[0] += usize::from(any(&r.p_fwe));
        hits[1] += usize::from(any(&r.tfce_p_fwe));
        hits[2] += usize::from(r.clusters.iter().any(|c| c.p_fwe < 0.05));
    }
    // Three binomial standard deviations around 0.05 over 200 datasets: [0.004, 0.096].
    let sd = (0.05f64 * 0.95 / datasets as f64).sqrt();
    for (name, h) in ["max |t|", "TFCE", "cluster mass"].iter().zip(hits) {
        let rate = h as f64 / datasets as f64;
        eprintln!("{name}: family-wise error rate {rate:.3} over {datasets} null datasets");
        assert!((rate - 0.05).abs() <= 3.0 * sd, "{name}: {rate}");
    }
}
