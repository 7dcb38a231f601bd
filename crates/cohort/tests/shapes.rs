//! The labelled shape set (templates × seeded near-isometric deformations) and the GP
//! classifiers of the thesis's Table 8 on it: every architecture far above chance, and the
//! results table (accuracy ± std over fold seeds, per architecture and landmark count); NN +
//! GP on point clouds sampled from the same instances.

use spdeshape_cohort::shapes::{deform, shape_set, ShapeSetSettings};
use spdeshape_gp::{parse_layers, GpClassifier, ModelSpec, Task, TrainOptions};
use spdeshape_io::{read, Data};
use spdeshape_learn::features::Mode;
use spdeshape_learn::{cross_validate_classes, CvParams};
use spdeshape_mesh::TriMesh;
use spdeshape_testkit::data;

fn surface(path: &str) -> TriMesh {
    match read(&data(path), &Default::default()).unwrap().data {
        Data::Tri(m) => m,
        _ => panic!("{path} is a surface"),
    }
}

fn templates() -> Vec<(String, TriMesh)> {
    [
        ("blobby", "cgal/blobby.off"),
        ("cow", "cgal/cow.off"),
        ("cheese", "cgal/cheese.off"),
        ("pial", "fsaverage5/pial_left.gii.gz"),
    ]
    .iter()
    .map(|(n, p)| (n.to_string(), surface(p)))
    .collect()
}

#[test]
fn deformations_are_near_isometric_and_seeded() {
    let cow = surface("cgal/cow.off");
    let s = ShapeSetSettings {
        jitter: 0.0,
        ..Default::default()
    };
    let a = deform(&cow, &s, 1).unwrap();
    assert_eq!(a.vertices(), deform(&cow, &s, 1).unwrap().vertices());
    assert_ne!(a.vertices(), deform(&cow, &s, 2).unwrap().vertices());
    // Edge lengths change by the global scale and at most a few percent more (bending and
    // stretching), never by folding.
    let len = |m: &TriMesh, f: &[u32; 3], k: usize| {
        let (p, q) = (
            m.vertices()[f[k] as usize],
            m.vertices()[f[(k + 1) % 3] as usize],
        );
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    };
    let ratios: Vec<f64> = cow
        .faces()
        .iter()
        .flat_map(|f| (0..3).map(move |k| (f, k)))
        .map(|(f, k)| len(&a, f, k) / len(&cow, f, k))
        .collect();
    let mut sorted = ratios.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    for r in &ratios {
        assert!(
            (r / median - 1.0).abs() < 0.2,
            "edge ratio {r}, median {median}"
        );
    }
}

/// Parts bent at joints (`parts`, as-rigid-as-possible in the joints), on the cow with 5
/// seeds: away from the joints the motion is rigid, so those edges keep their lengths (up
/// to the instance's common scale) to 1e-9, and they are over two thirds of the edges; in
/// the joints the median stretch is under 5 % and 90 % of the joint edges stretch less than
/// 25 %; the bends move vertices by at least 2 % of the diagonal, and distances between
/// vertices change, so no common similarity undoes them; and without parts the instance is
/// exactly the one the set had before.
#[test]
fn bent_parts_keep_lengths_away_from_the_joints_and_are_not_a_global_motion() {
    let cow = surface("cgal/cow.off");
    let plain = ShapeSetSettings {
        jitter: 0.0,
        bend: 0.0,
        stretch: 0.0,
        ..Default::default()
    };
    let bent = ShapeSetSettings {
        parts: 2,
        ..plain.clone()
    };
    let d = |m: &TriMesh, i: usize, j: usize| {
        let (p, q) = (m.vertices()[i], m.vertices()[j]);
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    };
    let bb = cow.bounding_box().unwrap();
    let diag = (0..3)
        .map(|k| (bb.max[k] - bb.min[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    for seed in [3, 4, 5, 6, 7] {
        let (a, b) = (
            deform(&cow, &plain, seed).unwrap(),
            deform(&cow, &bent, seed).unwrap(),
        );
        assert_eq!(b.vertices(), deform(&cow, &bent, seed).unwrap().vertices());
        // `a` is the template under the instance's similarity alone: its scale is every ratio.
        let scale = d(&a, 0, 1) / d(&cow, 0, 1);
        let (mut kept, mut stretch) = (0, Vec::new());
        for f in cow.faces() {
            for k in 0..3 {
                let (i, j) = (f[k] as usize, f[(k + 1) % 3] as usize);
                let r = (d(&b, i, j) / (scale * d(&cow, i, j)) - 1.0).abs();
                if r < 1e-9 {
                    kept += 1;
                } else {
                    stretch.push(r);
                }
            }
        }
        stretch.sort_by(f64::total_cmp);
        let q = |f: f64| stretch[((stretch.len() - 1) as f64 * f) as usize];
        eprintln!(
            "seed {seed}: {kept} edges kept, {} in joints; stretch median {:.4}, p90 {:.4}, p99 {:.4}, largest {:.4}",
            stretch.len(), q(0.5), q(0.9), q(0.99), q(1.0)
        );
        assert!(
            kept > 2 * stretch.len(),
            "{kept} edges kept, {} in joints",
            stretch.len()
        );
        assert!(
            q(0.5) < 0.05 && q(0.9) < 0.25,
            "joint stretch median {}, p90 {}",
            q(0.5),
            q(0.9)
        );
        let moved = (0..cow.n_vertices())
            .map(|i| {
                let (p, q) = (a.vertices()[i], b.vertices()[i]);
                ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
            })
            .fold(0.0, f64::max);
        eprintln!(
            "  largest move {:.3} of the diagonal",
            moved / (scale * diag)
        );
        assert!(moved > 0.02 * scale * diag, "the largest move is {moved}");
        // Not a global motion: some distance between vertices changes by more than 1 %.
        let n = cow.n_vertices();
        let changed = (0..n)
            .step_by(7)
            .flat_map(|i| (0..n).step_by(5).map(move |j| (i, j)))
            .filter(|&(i, j)| i != j)
            .map(|(i, j)| (d(&b, i, j) / (scale * d(&cow, i, j)) - 1.0).abs())
            .fold(0.0, f64::max);
        assert!(changed > 0.01, "distances change by at most {changed}");
    }
    let zero = ShapeSetSettings {
        parts: 0,
        ..bent.clone()
    };
    assert_eq!(
        deform(&cow, &zero, 3).unwrap().vertices(),
        deform(&cow, &plain, 3).unwrap().vertices()
    );
}

#[test]
fn every_gp_architecture_classifies_the_shape_set_far_above_chance() {
    let s = ShapeSetSettings {
        instances: 6,
        landmarks: vec![10, 20],
        ..Default::default()
    };
    let t0 = std::time::Instant::now();
    let set = shape_set(&templates(), &s, &mut |_, _| {}).unwrap();
    eprintln!("shape set: {:.1} s", t0.elapsed().as_secs_f64());
    assert_eq!(set.labels.len(), 24);
    let cv = CvParams {
        folds: 3,
        repeats: 2,
        ..Default::default()
    };
    let training = TrainOptions {
        epochs: 60,
        batch_size: 16,
        lr: 0.05,
        ..Default::default()
    };
    let mut table = vec![
        "architecture\tlandmarks\tfeatures\taccuracy (mean ± std over 2 fold seeds)".to_string(),
    ];
    for t in set.tables.iter().filter(|t| t.mode == Mode::PcaAxes) {
        for layers in ["rbf", "gac", "gac:10,rbf", "gac:10,gac"] {
            let spec = ModelSpec {
                layers: parse_layers(layers).unwrap(),
                inducing: 16,
                task: Task::Classification {
                    classes: 4,
                    likelihood_samples: 8,
                },
                seed: 0,
            };
            let gp = GpClassifier {
                predict_samples: 20,
                ..GpClassifier::new(spec, training.clone())
            };
            let x = faer::Mat::from_fn(t.values.len() / t.cols, t.cols, |i, j| {
                t.values[i * t.cols + j]
            });
            let r = cross_validate_classes(
                x.as_ref(),
                &set.labels,
                set.classes.len(),
                &gp,
                &cv,
                &|_, _| {},
            )
            .unwrap();
            table.push(format!(
                "{layers}\t{}\tpca_axes ({})\t{:.3} ± {:.3}",
                t.landmarks, t.cols, r.mean.acc, r.std.acc
            ));
            assert!(
                r.mean.acc >= 0.75,
                "{layers} at {} landmarks: {:.3} (chance 0.25)",
                t.landmarks,
                r.mean.acc
            );
        }
    }
    eprintln!("{}", table.join("\n"));
}

#[test]
fn a_point_network_with_a_gac_gp_layer_classifies_sampled_clouds() {
    use spdeshape_gp::{NnGp, Prediction};
    let s = ShapeSetSettings {
        instances: 6,
        landmarks: vec![2],
        eigenpairs: 4,
        energies: 4,
        points: 128,
        ..Default::default()
    };
    let set = shape_set(&templates(), &s, &mut |_, _| {}).unwrap();
    let per = 3 * s.points;
    // Train on the first 4 instances of each class, test on the other 2.
    let (mut xtr, mut ytr, mut xte, mut yte) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (i, &c) in set.labels.iter().enumerate() {
        let cloud = &set.clouds[i * per..(i + 1) * per];
        if i % 6 < 4 {
            xtr.extend_from_slice(cloud);
            ytr.push(c);
        } else {
            xte.extend_from_slice(cloud);
            yte.push(c);
        }
    }
    let spec = ModelSpec {
        layers: parse_layers("gac").unwrap(),
        inducing: 16,
        task: Task::Classification {
            classes: 4,
            likelihood_samples: 8,
        },
        seed: 1,
    };
    let mut accs = Vec::new();
    for seed in [1, 2] {
        let mut model = NnGp::build(
            ModelSpec {
                seed,
                ..spec.clone()
            },
            &xtr,
            spdeshape_gp::NetworkSpec {
                kind: Default::default(),
                points: s.points,
                hidden: 32,
                features: 16,
            },
        )
        .unwrap();
        let opts = TrainOptions {
            epochs: 200,
            batch_size: 16,
            lr: 0.03,
            seed,
            ..Default::default()
        };
        let curve = model.train(&xtr, &ytr, &opts, &mut |_, _| {}).unwrap();
        assert!(
            curve[199] > curve[0] + 0.5,
            "ELBO per row {:.3} -> {:.3}",
            curve[0],
            curve[199]
        );
        let Prediction::Classes { labels, .. } = model.predict(&xte, 20, 8, 0).unwrap() else {
            panic!("classes");
        };
        let acc = labels.iter().zip(&yte).filter(|(a, b)| a == b).count() as f64 / yte.len() as f64;
        accs.push(acc);
    }
    eprintln!("NN + 1GAC on 128-point clouds, 4 classes, 16 train / 8 test: accuracy {accs:?} (chance 0.25)");
    assert!(accs.iter().all(|&a| a >= 0.75), "{accs:?}");
}

/// Poses as the classes: instances of one pose of one template share its part bends (with
/// no other deformation than the rigid motion and scale, their edge lengths are one ratio),
/// another pose of that template bends other parts (its edges differ beyond any one ratio),
/// and every template gives every pose.
#[test]
fn instances_of_one_pose_share_its_bends_and_poses_differ() {
    let s = ShapeSetSettings {
        instances: 2,
        bend: 0.0,
        stretch: 0.0,
        jitter: 0.0,
        parts: 2,
        poses: 3,
        features: false,
        ..Default::default()
    };
    let t: Vec<(String, TriMesh)> = templates().into_iter().take(2).collect();
    let set = shape_set(&t, &s, &mut |_, _| {}).unwrap();
    assert_eq!(set.classes, ["pose0", "pose1", "pose2"]);
    assert_eq!(set.labels, [0, 0, 1, 1, 2, 2, 0, 0, 1, 1, 2, 2]);
    assert_eq!(set.sources, [0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1]);
    let lengths = |m: &TriMesh| -> Vec<f64> {
        m.faces()
            .iter()
            .map(|f| {
                let (p, q) = (m.vertices()[f[0] as usize], m.vertices()[f[1] as usize]);
                ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
            })
            .collect()
    };
    // The spread of the ratios of two instances' edge lengths around their median.
    let spread = |a: &TriMesh, b: &TriMesh| -> f64 {
        let r: Vec<f64> = lengths(a)
            .iter()
            .zip(lengths(b))
            .map(|(x, y)| x / y)
            .collect();
        let mut s = r.clone();
        s.sort_by(f64::total_cmp);
        let m = s[s.len() / 2];
        r.iter().map(|x| (x / m - 1.0).abs()).fold(0.0, f64::max)
    };
    for base in [0, 6] {
        for p in 0..3 {
            let (a, b) = (&set.meshes[base + 2 * p], &set.meshes[base + 2 * p + 1]);
            assert!(spread(a, b) < 1e-9, "same pose {p}: {}", spread(a, b));
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            let d = spread(&set.meshes[base + 2 * p], &set.meshes[base + 2 * q]);
            assert!(d > 1e-3, "poses {p} and {q} of template {base}: {d}");
        }
    }
    // Poses need parts to bend.
    let e = shape_set(&t, &ShapeSetSettings { parts: 0, ..s }, &mut |_, _| {}).unwrap_err();
    assert!(e.to_string().contains("--parts"), "{e}");
}
