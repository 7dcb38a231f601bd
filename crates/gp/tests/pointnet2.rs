//! PointNet++ (docs/math.md §14.8): its sampling and grouping against brute-force
//! references, its independence of the point order, its model files, and NN + GP with it
//! against NN + GP with PointNet's core on rotated and scaled synthetic solids.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spdeshape_gp::{
    ball_query, farthest_points, parse_layers, Groups, ModelSpec, Network, NetworkKind,
    NetworkSpec, Prediction, Task, TrainOptions, Trained, TrainedFile,
};

fn cloud(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| std::array::from_fn(|_| rng.random::<f64>() * 2.0 - 1.0))
        .collect()
}

fn d2(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum()
}

/// Farthest-point sampling by its definition, recomputing every distance to every picked
/// point at each step (`O(m² N)`).
fn farthest_brute(x: &[[f64; 3]], m: usize) -> Vec<usize> {
    let mut picked: Vec<usize> = Vec::new();
    while picked.len() < m.min(x.len()) {
        let score = |i: usize| -> f64 {
            if picked.is_empty() {
                d2(&x[i], &[0.0; 3])
            } else {
                picked
                    .iter()
                    .map(|&j| d2(&x[i], &x[j]))
                    .fold(f64::INFINITY, f64::min)
            }
        };
        let best = (0..x.len())
            .filter(|i| !picked.contains(i))
            .max_by(|&a, &b| {
                score(a)
                    .total_cmp(&score(b))
                    .then_with(|| x[b].partial_cmp(&x[a]).unwrap())
            })
            .unwrap();
        picked.push(best);
    }
    picked
}

/// The ball query by a full sort of every point.
fn ball_brute(x: &[[f64; 3]], c: &[f64; 3], r: f64, k: usize) -> Vec<usize> {
    let mut all: Vec<usize> = (0..x.len()).collect();
    all.sort_by(|&a, &b| {
        d2(&x[a], c)
            .total_cmp(&d2(&x[b], c))
            .then_with(|| x[a].partial_cmp(&x[b]).unwrap())
    });
    let mut inside: Vec<usize> = all
        .iter()
        .copied()
        .filter(|&i| d2(&x[i], c) <= r * r)
        .take(k)
        .collect();
    if inside.is_empty() {
        inside.push(all[0]);
    }
    let first = inside[0];
    inside.resize(k, first);
    inside
}

#[test]
fn farthest_point_sampling_and_the_ball_query_match_brute_force() {
    for (n, seed) in [(1, 1), (7, 2), (64, 3), (300, 4)] {
        let x = cloud(n, seed);
        for m in [1, n.div_ceil(4), n] {
            assert_eq!(
                farthest_points(&x, m),
                farthest_brute(&x, m),
                "n {n}, m {m}"
            );
        }
        for (j, c) in x.iter().take(20).enumerate() {
            for (r, k) in [(0.1, 4), (0.5, 16), (3.0, 8), (0.0, 3)] {
                assert_eq!(
                    ball_query(&x, c, r, k),
                    ball_brute(&x, c, r, k),
                    "n {n}, centre {j}, r {r}, k {k}"
                );
            }
            // A centre away from every point: the nearest point, repeated.
            let far = [c[0] + 10.0, c[1], c[2]];
            assert_eq!(ball_query(&x, &far, 0.5, 5), ball_brute(&x, &far, 0.5, 5));
        }
    }
    // Coinciding points: ties go by coordinates, so the picks are of the same points
    // whatever their order.
    let mut x = cloud(40, 9);
    x.extend(cloud(40, 9));
    let a: Vec<[f64; 3]> = farthest_points(&x, 10).iter().map(|&i| x[i]).collect();
    x.reverse();
    let b: Vec<[f64; 3]> = farthest_points(&x, 10).iter().map(|&i| x[i]).collect();
    assert_eq!(a, b);
}

#[test]
fn the_groups_have_the_documented_sizes_and_lie_within_their_radius() {
    let x = cloud(256, 5);
    let g = Groups::of(&x);
    assert_eq!(g.centres1.len(), 128);
    assert_eq!(g.centres2.len(), 32);
    assert_eq!(g.members1.len(), 128 * 16);
    assert_eq!(g.members2.len(), 32 * 16);
    for (j, &c) in g.centres1.iter().enumerate() {
        let m = &g.members1[j * 16..(j + 1) * 16];
        assert_eq!(m[0], c, "the nearest member of a centroid is itself");
        assert!(m.iter().all(|&i| d2(&x[i], &x[c]) <= 0.4 * 0.4 + 1e-15));
    }
    assert!(g.members2.iter().all(|&i| i < 128));
}

/// The features of a network of `kind` with fixed widths and seed.
fn features(kind: NetworkKind, x: &[f64], p: usize) -> Vec<f64> {
    let spec = NetworkSpec {
        kind,
        points: p,
        hidden: 16,
        features: 8,
    };
    let net = Network::new(&spec, 3, &candle_core::Device::Cpu).unwrap();
    net.features_of(x, p).unwrap()
}

#[test]
fn the_network_output_does_not_depend_on_the_point_order() {
    let p = 128;
    let x: Vec<f64> = cloud(p, 11).into_iter().flatten().collect();
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let mut order: Vec<usize> = (0..p).collect();
    for i in (1..p).rev() {
        order.swap(i, rng.random_range(0..=i));
    }
    let y: Vec<f64> = order
        .iter()
        .flat_map(|&i| x[3 * i..3 * i + 3].to_vec())
        .collect();
    for kind in [NetworkKind::PointNet, NetworkKind::PointNet2] {
        let (a, b) = (features(kind, &x, p), features(kind, &y, p));
        assert_eq!(a.len(), 8);
        assert!(
            a.iter().any(|v| *v != 0.0),
            "{kind:?}: all features are zero"
        );
        for (u, v) in a.iter().zip(&b) {
            assert!(
                (u - v).abs() <= 1e-12 * u.abs().max(1.0),
                "{kind:?}: {a:?} vs {b:?}"
            );
        }
    }
}

/// `per` clouds of `p` points of each of six solids' surfaces (sphere, cube, ellipsoid of
/// axes 1, 0.6, 0.3, torus of radii 1 and 0.35, cylinder of radius 0.5 and height 2, cone of
/// radius 0.8 and height 1.6), each turned by a uniform random rotation and scaled by
/// `e^{U(−1, 1)}`, with their classes.
fn solids(per: usize, p: usize, seed: u64) -> (Vec<f64>, Vec<usize>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for class in 0..6 {
        for _ in 0..per {
            let mut q: Vec<f64> = (0..4)
                .map(|_| rng.sample::<f64, _>(rand_distr::StandardNormal))
                .collect();
            let nq = q.iter().map(|v| v * v).sum::<f64>().sqrt();
            q.iter_mut().for_each(|v| *v /= nq);
            let (w, a, b, c) = (q[0], q[1], q[2], q[3]);
            let r = [
                [
                    1.0 - 2.0 * (b * b + c * c),
                    2.0 * (a * b - w * c),
                    2.0 * (a * c + w * b),
                ],
                [
                    2.0 * (a * b + w * c),
                    1.0 - 2.0 * (a * a + c * c),
                    2.0 * (b * c - w * a),
                ],
                [
                    2.0 * (a * c - w * b),
                    2.0 * (b * c + w * a),
                    1.0 - 2.0 * (a * a + b * b),
                ],
            ];
            let scale = (2.0 * rng.random::<f64>() - 1.0).exp();
            for _ in 0..p {
                let u: f64 = rng.random();
                let v: f64 = rng.random();
                let t = std::f64::consts::TAU * u;
                let sphere = |v: f64| {
                    let z = 2.0 * v - 1.0;
                    let s = (1.0 - z * z).sqrt();
                    [s * t.cos(), s * t.sin(), z]
                };
                let pt = match class {
                    0 => sphere(v),
                    1 => {
                        let face = rng.random_range(0..6);
                        let (a, b) = (2.0 * u - 1.0, 2.0 * v - 1.0);
                        let s = if face % 2 == 0 { 1.0 } else { -1.0 };
                        match face / 2 {
                            0 => [s, a, b],
                            1 => [a, s, b],
                            _ => [a, b, s],
                        }
                    }
                    2 => {
                        let s = sphere(v);
                        [s[0], 0.6 * s[1], 0.3 * s[2]]
                    }
                    3 => {
                        let ph = std::f64::consts::TAU * v;
                        let rr = 1.0 + 0.35 * ph.cos();
                        [rr * t.cos(), rr * t.sin(), 0.35 * ph.sin()]
                    }
                    4 => [0.5 * t.cos(), 0.5 * t.sin(), 2.0 * v - 1.0],
                    _ => {
                        // Uniform on the lateral surface: radius grows with sqrt(v).
                        let h = v.sqrt();
                        [0.8 * h * t.cos(), 0.8 * h * t.sin(), 1.6 * (1.0 - h)]
                    }
                };
                for row in &r {
                    x.push(scale * (row[0] * pt[0] + row[1] * pt[1] + row[2] * pt[2]));
                }
            }
            y.push(class);
        }
    }
    (x, y)
}

fn spec(seed: u64) -> ModelSpec {
    ModelSpec {
        layers: parse_layers("gac").unwrap(),
        inducing: 24,
        task: Task::Classification {
            classes: 6,
            likelihood_samples: 8,
        },
        seed,
    }
}

fn accuracy(t: &Trained, x: &[f64], y: &[usize]) -> f64 {
    let Prediction::Classes { labels, .. } = t.predict(x, 20, 8, 0).unwrap() else {
        panic!("classes");
    };
    labels.iter().zip(y).filter(|(a, b)| a == b).count() as f64 / y.len() as f64
}

/// NN + GP with PointNet++ and with PointNet's core, the same GAC-GP layer, data, epochs
/// and seed: both learn their training set and classify the test clouds well above chance
/// (1/6); PointNet++ at least 0.5, PointNet's core at least 0.8. Printed: each accuracy and
/// the seconds per epoch. (On these solids, which differ in their proportions, PointNet's
/// core does better: docs/math.md §14.8.)
#[test]
fn pointnet2_with_a_gac_gp_layer_classifies_rotated_and_scaled_solids() {
    let p = 128;
    let (x, y) = solids(12, p, 1);
    let (xt, yt) = solids(8, p, 2);
    let names: Vec<String> = ["sphere", "cube", "ellipsoid", "torus", "cylinder", "cone"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut mean = [0.0; 2];
    for seed in [2] {
        for (k, kind) in [NetworkKind::PointNet, NetworkKind::PointNet2]
            .into_iter()
            .enumerate()
        {
            let net = NetworkSpec {
                kind,
                points: p,
                hidden: 32,
                features: 16,
            };
            let opts = TrainOptions {
                epochs: 150,
                batch_size: 18,
                lr: 0.01,
                samples: 1,
                seed,
                lr_drop: None,
                ..Default::default()
            };
            let t = Trained::fit_clouds(
                spec(seed),
                net,
                &x,
                &y,
                names.clone(),
                &opts,
                &mut |_, _| {},
            )
            .unwrap();
            let acc = accuracy(&t, &xt, &yt);
            let per_epoch = t.seconds.iter().sum::<f64>() / t.seconds.len() as f64;
            let train = accuracy(&t, &x, &y);
            eprintln!(
                "{kind:?} + GAC-GP, seed {seed}: test accuracy {acc:.3}, training accuracy {train:.3}, {per_epoch:.4} s per epoch"
            );
            assert!(train >= 0.9, "{kind:?}: training accuracy {train:.3}");
            mean[k] += acc;
            if kind == NetworkKind::PointNet2 {
                // Through a model file: the same predictions, bit for bit.
                let text = serde_json::to_string(&t.to_file().unwrap()).unwrap();
                let file: TrainedFile = serde_json::from_str(&text).unwrap();
                assert_eq!(
                    file.network.as_ref().unwrap().spec.kind,
                    NetworkKind::PointNet2
                );
                let back = Trained::from_file(&file).unwrap();
                let (Prediction::Classes { probs: a, .. }, Prediction::Classes { probs: b, .. }) = (
                    t.predict(&xt, 20, 8, 3).unwrap(),
                    back.predict(&xt, 20, 8, 3).unwrap(),
                ) else {
                    panic!("classes");
                };
                assert_eq!(a, b);
                // A damaged parameter is refused, by name.
                let mut bad = file.clone();
                let p0 = &mut bad.network.as_mut().unwrap().params[0];
                p0.shape = vec![4, 4];
                let name = p0.name.clone();
                let e = Trained::from_file(&bad).err().unwrap().to_string();
                assert!(e.contains(&name), "{e}");
            }
        }
    }
    eprintln!(
        "test accuracy: PointNet {:.3}, PointNet++ {:.3} (chance 0.167)",
        mean[0], mean[1]
    );
    assert!(mean[0] >= 0.8, "PointNet + GP: {:.3}", mean[0]);
    assert!(mean[1] >= 0.5, "PointNet++ + GP: {:.3}", mean[1]);
}
