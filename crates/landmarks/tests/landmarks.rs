//! The sparse greedy engine against the dense reference for every kernel, PSD of the
//! feature maps (and the indefinite PPD base), determinism, rigid-motion invariance and
//! point clouds.

use faer::Mat;
use spdeshape_landmarks::kernels::{
    curvature_weight, heat_kernel_map, mgp, neighbour_map, normalize, Base, Neighbours, Weight,
};
use spdeshape_landmarks::{dense_greedy, greedy, FeatureMap, GreedyParams, Kernel};
use spdeshape_mesh::{shapes::icosphere, Point, TriMesh};
use spdeshape_names::Named;

/// An icosphere with a deterministic bump field, so no two vertices tie.
fn surface() -> TriMesh {
    let s = icosphere(2, 1.0);
    let v: Vec<Point> = s
        .vertices()
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let r = 1.0 + 0.15 * ((i * 7919 % 97) as f64 / 97.0) + 0.3 * p[2] * p[0];
            [r * p[0], 0.8 * r * p[1], r * p[2]]
        })
        .collect();
    TriMesh::new(v, s.faces().to_vec()).unwrap()
}

fn vertex_areas(m: &TriMesh) -> Vec<f64> {
    let mut a = vec![0.0; m.n_vertices()];
    for (f, ar) in m.faces().iter().zip(m.face_areas()) {
        for &v in f {
            a[v as usize] += ar / 3.0;
        }
    }
    a
}

fn kernels(m: &TriMesh) -> Vec<(&'static str, FeatureMap)> {
    let mut pts = m.vertices().to_vec();
    normalize(&mut pts, m.total_area(), 2);
    let nb = Neighbours::knn(&pts, 12).unwrap();
    let rbar = nb.mean_distance();
    let mut out = vec![];
    for (name, base) in [
        ("ppd", Base::PpdFiveWaves),
        ("ppd-thesis", Base::PpdThesis { frequencies: 5 }),
        ("ppd-physical", Base::PpdPhysical { r_min: 0.5 * rbar }),
        ("rbf", Base::Rbf { ell: rbar }),
        ("matern", Base::Matern52 { ell: rbar }),
        ("periodic", Base::Periodic),
        ("sm", Base::SpectralMixture { r_bar: rbar }),
    ] {
        out.push((name, neighbour_map(&nb, &base, Weight::AbsRowSum).unwrap()));
    }
    let scaled = TriMesh::new(pts.clone(), m.faces().to_vec()).unwrap();
    let area = vertex_areas(&scaled);
    let edges = scaled.edge_lengths();
    let eps = edges.iter().sum::<f64>() / edges.len() as f64 / 5.0;
    out.push(("hk", heat_kernel_map(&nb, &pts, eps, area.clone()).unwrap()));
    let c = spdeshape_descriptors::curvatures(&scaled);
    let w = curvature_weight(&area, &c.gaussian, &c.mean);
    let omega: Vec<f64> = area.iter().zip(&w).map(|(a, w)| a * w).collect();
    out.push(("wgp", heat_kernel_map(&nb, &pts, eps, omega).unwrap()));
    // M-GP on a synthetic descriptor: rows of a Canberra-like map and a positive entropy.
    let s_rows: Vec<Vec<(u32, f64)>> = nb
        .union
        .iter()
        .enumerate()
        .map(|(i, l)| {
            l.iter()
                .map(|&(j, _)| {
                    let (a, b) = (pts[i][2] + 2.0, pts[j as usize][2] + 2.0);
                    (j, (a - b).abs() / (a + b))
                })
                .collect()
        })
        .collect();
    let hfe: Vec<f64> = pts.iter().map(|p| 1.0 + p[0] * p[0]).collect();
    out.push(("mgp", mgp(&s_rows, &hfe).unwrap()));
    out
}

#[test]
fn sparse_engine_matches_the_dense_greedy_for_every_kernel() {
    let m = surface();
    for (name, k) in kernels(&m) {
        let sel = greedy(
            &k,
            &GreedyParams {
                count: 60,
                ..Default::default()
            },
        )
        .unwrap();
        let dense = k.dense();
        let (order, vars) = dense_greedy(&dense, 60, 1e-10, 1e-10);
        assert_eq!(sel.landmarks, order, "{name}");
        let vmax = vars[0];
        for (a, b) in sel.variances.iter().zip(&vars) {
            assert!((a - b).abs() <= 1e-10 * vmax, "{name}: {a} vs {b}");
        }
        // Variances never increase; the residual at the landmarks is 0.
        assert!(
            sel.variances
                .windows(2)
                .all(|w| w[1] <= w[0] * (1.0 + 1e-12)),
            "{name}"
        );
        assert!(sel
            .landmarks
            .iter()
            .all(|&p| sel.residual[p as usize] == 0.0));
    }
}

fn min_max_eig(k: &[Vec<f64>]) -> (f64, f64) {
    let n = k.len();
    let a = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (k[i][j] + k[j][i]));
    let e = a.self_adjoint_eigenvalues(faer::Side::Lower).unwrap();
    (e[0], e[n - 1])
}

#[test]
fn every_feature_map_is_psd_but_the_ppd_base_is_not() {
    let m = surface();
    for (name, k) in kernels(&m) {
        let (lo, hi) = min_max_eig(&k.dense());
        assert!(lo >= -1e-10 * hi, "{name}: {lo} vs {hi}");
    }
    // The PPD base T itself (zero diagonal, union KNN support) is indefinite.
    let mut pts = m.vertices().to_vec();
    normalize(&mut pts, m.total_area(), 2);
    let nb = Neighbours::knn(&pts, 12).unwrap();
    let n = pts.len();
    let mut t = vec![vec![0.0; n]; n];
    for (i, l) in nb.union.iter().enumerate() {
        for &(j, r) in l {
            t[i][j as usize] = Base::PpdFiveWaves.eval(r);
        }
    }
    let (lo, hi) = min_max_eig(&t);
    eprintln!("PPD base T: eigenvalues in [{lo:.4}, {hi:.4}]");
    assert!(lo < -1e-3 * hi, "T should be indefinite: {lo} {hi}");
    // With the code's signed-mean weight K = TWT need not be PSD; with |T| row sums it is.
    let k = neighbour_map(&nb, &Base::PpdFiveWaves, Weight::SignedMean).unwrap();
    assert_eq!(k.n(), n);
}

#[test]
fn selection_is_deterministic_and_invariant_to_rigid_motion() {
    let m = surface();
    let run = |pts: Vec<Point>| {
        let mut p = pts;
        normalize(&mut p, m.total_area(), 2);
        let nb = Neighbours::knn(&p, 12).unwrap();
        let k = neighbour_map(&nb, &Base::PpdFiveWaves, Weight::AbsRowSum).unwrap();
        greedy(
            &k,
            &GreedyParams {
                count: 50,
                ..Default::default()
            },
        )
        .unwrap()
    };
    let a = run(m.vertices().to_vec());
    let b = run(m.vertices().to_vec());
    assert_eq!(a.landmarks, b.landmarks);
    assert_eq!(a.variances, b.variances);
    let (c, s) = (0.6f64.cos(), 0.6f64.sin());
    let moved: Vec<Point> = m
        .vertices()
        .iter()
        .map(|p| {
            [
                c * p[0] - s * p[1] + 3.0,
                s * p[0] + c * p[1] - 1.0,
                p[2] + 7.5,
            ]
        })
        .collect();
    let r = run(moved);
    assert_eq!(a.landmarks, r.landmarks);
    for (x, y) in a.variances.iter().zip(&r.variances) {
        assert!((x - y).abs() < 1e-9 * a.variances[0]);
    }
}

#[test]
fn stops_at_the_numerical_rank_and_at_a_variance_threshold() {
    // A rank-2 feature map: two patches over 10 points.
    let rows = vec![
        (0..5).map(|j| (j as u32, 1.0)).collect(),
        (5..10).map(|j| (j as u32, 1.0 + j as f64)).collect(),
    ];
    let k = FeatureMap::new(10, rows, vec![1.0, 2.0]).unwrap();
    let sel = greedy(
        &k,
        &GreedyParams {
            count: 10,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(sel.landmarks.len(), 2);
    assert_eq!(sel.stopped, "tolerance");
    let sel = greedy(
        &k,
        &GreedyParams {
            count: 10,
            min_variance: 1e6,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(sel.landmarks.is_empty());
}

#[test]
fn point_clouds_need_no_connectivity() {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/cgal/kitten.xyz");
    let pts = match spdeshape_io::read(&path, &Default::default()).unwrap().data {
        spdeshape_io::Data::Points(p) => p.points().to_vec(),
        other => panic!("{}", other.kind_name()),
    };
    let nb = Neighbours::knn(&pts, 20).unwrap();
    let k = neighbour_map(&nb, &Base::PpdFiveWaves, Weight::AbsRowSum).unwrap();
    let sel = greedy(
        &k,
        &GreedyParams {
            count: 100,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(sel.landmarks.len(), 100);
    let mut u = sel.landmarks.clone();
    u.sort_unstable();
    u.dedup();
    assert_eq!(u.len(), 100);
}

#[test]
fn saliency_peaks_at_a_bump() {
    use spdeshape_landmarks::saliency::{mesh_saliency, saliency_landmarks};
    let s = icosphere(4, 1.0);
    // A bump at the north pole: the most salient vertices sit around it.
    let v: Vec<Point> = s
        .vertices()
        .iter()
        .map(|p| {
            let cap = if p[2] > 0.0 { 1.0 } else { 0.0 };
            let r = 1.0 + 0.3 * cap * (-(p[0] * p[0] + p[1] * p[1]) / 0.02).exp();
            [r * p[0], r * p[1], r * p[2]]
        })
        .collect();
    let bump = TriMesh::new(v, s.faces().to_vec()).unwrap();
    let sal = mesh_saliency(&bump, &Default::default()).unwrap();
    let top = saliency_landmarks(&sal, 10);
    for &t in &top {
        let p = bump.vertices()[t as usize];
        assert!(
            p[2] > 0.8,
            "salient vertex {t} at {p:?} is far from the bump"
        );
    }
}

#[test]
fn ac_reference_bounds_every_selection() {
    use spdeshape_landmarks::saliency::{ac_curve, ac_reference, ac_score};
    let m = surface();
    let score = ac_score(&m);
    let reference = ac_curve(&score, &ac_reference(&score, 60));
    for (name, k) in kernels(&m) {
        let sel = greedy(
            &k,
            &GreedyParams {
                count: 60,
                ..Default::default()
            },
        )
        .unwrap();
        let c = ac_curve(&score, &sel.landmarks);
        // AC only grows, and no selection beats taking the largest scores first.
        assert!(c.windows(2).all(|w| w[1] >= w[0]), "{name}");
        for (a, b) in c.iter().zip(&reference) {
            assert!(a <= &(b + 1e-12), "{name}: {a} > {b}");
        }
    }
}

#[test]
fn direct_mode_is_psd_after_its_shift_and_matches_the_dense_greedy() {
    use spdeshape_landmarks::kernels::Direct;
    let m = surface();
    let mut pts = m.vertices().to_vec();
    normalize(&mut pts, m.total_area(), 2);
    let nb = Neighbours::knn(&pts, 12).unwrap();
    let rbar = nb.mean_distance();
    let mut indefinite = 0;
    for base in [
        Base::Rbf { ell: rbar },
        Base::Matern52 { ell: rbar },
        Base::Matern32 { ell: rbar },
        Base::Periodic,
        Base::SpectralMixture { r_bar: rbar },
    ] {
        let k = Direct::new(&nb, &base);
        let dense = spdeshape_landmarks::dense(&k);
        let (lo, hi) = min_max_eig(&dense);
        assert!(lo >= -1e-10 * hi, "{base:?}: {lo}");
        // The shift is certified: the shifted kernel is positive definite, and a kernel
        // that was indefinite before got at least its smallest eigenvalue back.
        let unshifted = lo - k.shift;
        if unshifted < 0.0 {
            assert!(
                k.shift > -unshifted && lo > 0.0,
                "{base:?}: {unshifted} {}",
                k.shift
            );
            assert_eq!(k.certified_by, "cholesky", "{base:?}");
            indefinite += 1;
        } else {
            assert_eq!(k.shift, 0.0, "{base:?}");
        }
        let sel = greedy(
            &k,
            &GreedyParams {
                count: 40,
                ..Default::default()
            },
        )
        .unwrap();
        let (order, _) = dense_greedy(&dense, 40, 1e-10, 1e-10);
        assert_eq!(sel.landmarks, order, "{base:?}");
        assert!(sel.variances.iter().all(|&v| v > 0.0), "{base:?}");
    }
    assert!(
        indefinite > 0,
        "no truncated kernel was indefinite: the test tests nothing"
    );
}

#[test]
fn geodesic_balls_follow_the_surface_not_the_air() {
    use spdeshape_landmarks::kernels::MeshRef;
    // A strip folded into a U: the two legs are 0.1 apart in space, far apart on the surface.
    let flat = spdeshape_mesh::shapes::rectangle([60, 6], [3.0 + std::f64::consts::PI * 0.05, 0.3]);
    let v: Vec<Point> = flat
        .vertices()
        .iter()
        .map(|p| {
            let (x, y) = (p[0], p[1]);
            if x <= 1.5 {
                [x, y, 0.0]
            } else if x <= 1.5 + std::f64::consts::PI * 0.05 {
                let a = (x - 1.5) / 0.05;
                [1.5 + 0.05 * a.sin(), y, 0.05 - 0.05 * a.cos()]
            } else {
                [1.5 - (x - 1.5 - std::f64::consts::PI * 0.05), y, 0.1]
            }
        })
        .collect();
    let u = TriMesh::new(v, flat.faces().to_vec()).unwrap();
    let k = 30;
    let e = Neighbours::knn(u.vertices(), k).unwrap();
    let g = Neighbours::geodesic(MeshRef::Tri(&u), k).unwrap();
    let side = |i: u32| u.vertices()[i as usize][2] < 0.05;
    // A vertex on the lower leg, far from the bend: its Euclidean neighbours include the
    // upper leg; its geodesic ball does not.
    let p = (0..u.n_vertices())
        .find(|&i| {
            let q = u.vertices()[i];
            (q[0] - 0.7).abs() < 0.03 && (q[1] - 0.15).abs() < 0.03 && q[2] == 0.0
        })
        .unwrap();
    assert!(e.directed[p].iter().any(|&(j, _)| !side(j)));
    assert!(!g.directed[p].is_empty());
    assert!(
        g.directed[p].iter().all(|&(j, _)| side(j)),
        "{:?}",
        g.directed[p]
    );
    // Geodesic distances are at least the Euclidean ones, up to the heat method's error
    // next to the source (about 20 % two edges away on this coarse strip).
    for &(j, d) in &g.directed[p] {
        let de = spdeshape_mesh::vec3::dist(&u.vertices()[p], &u.vertices()[j as usize]);
        assert!(d >= 0.75 * de, "{d} < {de}");
    }
    // The kernels accept them.
    let kk = neighbour_map(&g, &Base::PpdFiveWaves, Weight::AbsRowSum).unwrap();
    let sel = greedy(
        &kk,
        &GreedyParams {
            count: 20,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(sel.landmarks.len(), 20);
}

#[test]
fn a_larger_drop_tolerance_stays_close_to_the_exact_greedy() {
    let m = surface();
    for (name, k) in kernels(&m) {
        let exact = greedy(
            &k,
            &GreedyParams {
                count: 60,
                ..Default::default()
            },
        )
        .unwrap();
        let loose = greedy(
            &k,
            &GreedyParams {
                count: 60,
                drop: 1e-4,
                ..Default::default()
            },
        )
        .unwrap();
        // Dropped entries perturb later columns too; here the order is unchanged and the
        // variances agree to 1e-4 of the first (measured: 2e-6 to 2e-5).
        let same = exact
            .landmarks
            .iter()
            .zip(&loose.landmarks)
            .take_while(|(a, b)| a == b)
            .count();
        let worst = exact
            .variances
            .iter()
            .zip(&loose.variances)
            .take(same)
            .map(|(a, b)| (a - b).abs() / exact.variances[0])
            .fold(0.0f64, f64::max);
        eprintln!(
            "{name}: drop 1e-4 keeps the order for {same} of 60, variances within {worst:.1e}"
        );
        assert_eq!(same, 60, "{name}: the order changed");
        assert!(worst <= 1e-4, "{name}: {worst}");
    }
}

#[test]
fn mesh_saliency_finds_the_one_bump_on_a_sphere() {
    use spdeshape_landmarks::saliency::{mesh_saliency, saliency_landmarks, SaliencyParams};
    // A unit sphere with one smooth bump of angular width w around a direction that is
    // not a mesh symmetry axis: the most salient vertices lie on the bump's rim and cap,
    // within about 3w of its centre, and none on the far side.
    let s = spdeshape_mesh::shapes::icosphere(5, 1.0);
    let unit = |p: &[f64; 3]| {
        let l = spdeshape_mesh::vec3::norm(p);
        [p[0] / l, p[1] / l, p[2] / l]
    };
    let c = unit(&[0.3, 0.5, 0.81]);
    let w = 0.12;
    let v: Vec<[f64; 3]> = s
        .vertices()
        .iter()
        .map(|p| {
            let th = spdeshape_mesh::vec3::dot(p, &c).clamp(-1.0, 1.0).acos();
            let r = 1.0 + 0.08 * (-th * th / (2.0 * w * w)).exp();
            [p[0] * r, p[1] * r, p[2] * r]
        })
        .collect();
    let m = spdeshape_mesh::TriMesh::new(v, s.faces().to_vec()).unwrap();
    for rings in [1, 2] {
        let sal = mesh_saliency(
            &m,
            &SaliencyParams {
                window_rings: rings,
                ..Default::default()
            },
        )
        .unwrap();
        let top = saliency_landmarks(&sal, 20);
        for &t in &top {
            let p = unit(&m.vertices()[t as usize]);
            let th = spdeshape_mesh::vec3::dot(&p, &c).clamp(-1.0, 1.0).acos();
            assert!(
                th < 3.0 * w,
                "rings {rings}: vertex {t} at {th:.3} rad from the bump"
            );
        }
        // Far from the bump the sphere is featureless: its saliency is a small fraction.
        let far: f64 = (0..m.n_vertices())
            .filter(|&i| spdeshape_mesh::vec3::dot(&m.vertices()[i], &c) < 0.0)
            .map(|i| sal[i])
            .fold(0.0, f64::max);
        assert!(far < 0.2 * sal[top[0] as usize], "rings {rings}: far {far}");
    }
    assert!(mesh_saliency(
        &m,
        &SaliencyParams {
            window_rings: 0,
            ..Default::default()
        }
    )
    .is_err());
}

#[test]
fn excluded_points_are_never_chosen_and_the_rest_is_the_greedy_of_the_submatrix() {
    // Excluded points do not condition anything (they are never selected), so the masked
    // selection equals the plain greedy on the principal submatrix of the candidates.
    let m = surface();
    let mut pts = m.vertices().to_vec();
    normalize(&mut pts, m.total_area(), 2);
    let nb = Neighbours::knn(&pts, 12).unwrap();
    let k = neighbour_map(&nb, &Base::PpdFiveWaves, Weight::AbsRowSum).unwrap();
    let dense = k.dense();
    let n = dense.len();
    let exclude: Vec<bool> = (0..n).map(|i| i % 3 == 0).collect();
    let sel = greedy(
        &k,
        &GreedyParams {
            count: 30,
            jitter: 0.0,
            exclude: Some(exclude.clone()),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(sel.landmarks.iter().all(|&v| !exclude[v as usize]));
    let cand: Vec<usize> = (0..n).filter(|&i| !exclude[i]).collect();
    let sub: Vec<Vec<f64>> = cand
        .iter()
        .map(|&i| cand.iter().map(|&j| dense[i][j]).collect())
        .collect();
    let (order, _) = dense_greedy(&sub, 30, 0.0, 1e-10);
    let mapped: Vec<u32> = order.iter().map(|&i| cand[i as usize] as u32).collect();
    assert_eq!(sel.landmarks, mapped);
    // A mask of the wrong length is refused.
    let bad = GreedyParams {
        exclude: Some(vec![false; n - 1]),
        ..Default::default()
    };
    assert!(greedy(&k, &bad).is_err());
}

#[test]
fn wgp_surface_variation_weight() {
    use spdeshape_landmarks::{select, KernelSpec, Method, WgpWeight};
    use spdeshape_mesh::ShapeRef;
    let m = surface();
    let params = GreedyParams {
        count: 20,
        ..Default::default()
    };
    let curv = select(ShapeRef::Tri(&m), &KernelSpec::new(Method::Wgp), &params).unwrap();
    let mut spec = KernelSpec::new(Method::Wgp);
    spec.wgp_weight = WgpWeight::SurfaceVariation;
    let sv = select(ShapeRef::Tri(&m), &spec, &params).unwrap();
    assert_eq!(sv.selection.landmarks.len(), 20);
    assert_ne!(sv.selection.landmarks, curv.selection.landmarks);
    // A flat sheet has no surface variation: refused with a way out.
    let flat = spdeshape_mesh::shapes::rectangle([10, 10], [1.0, 1.0]);
    let e = select(ShapeRef::Tri(&flat), &spec, &params).err().unwrap();
    assert!(e.to_string().contains("--wgp-weight curvature"), "{e}");
}

#[test]
fn every_method_picks_the_same_landmarks_from_1e_minus_6_to_1e6() {
    use spdeshape_landmarks::{select, KernelSpec, Method};
    use spdeshape_mesh::{shapes::spherical_shell, PointCloud, ShapeRef, TetMesh};
    let scaled = |m: &TriMesh, s: f64| {
        let v = m.vertices().iter().map(|p| p.map(|x| x * s)).collect();
        TriMesh::new(v, m.faces().to_vec()).unwrap()
    };
    let params = GreedyParams {
        count: 12,
        ..Default::default()
    };
    let unit = surface();
    // A gray-matter-like shell without the sphere's symmetry (whose ties would make the
    // order rounding-dependent): bent by a smooth field and jittered, labels kept.
    let round = spherical_shell(2, 2, 0.5, 1.0);
    let bent = |s: f64| {
        let v = round
            .vertices()
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let jitter = 0.03 * ((i * 7919 % 97) as f64 / 97.0);
                let f = s * (1.0 + 0.2 * p[0] * p[2] + 0.1 * p[1] + jitter);
                [f * p[0], 0.8 * f * p[1], f * p[2]]
            })
            .collect();
        let mut m = TetMesh::new(v, round.tets().to_vec()).unwrap();
        *m.point_fields_mut() = round.point_fields().clone();
        m
    };
    for &method in Method::ALL {
        let pick = |s: f64| {
            let spec = KernelSpec::new(method);
            let tri = scaled(&unit, s);
            let shell = bent(s);
            let shape = match method {
                Method::Mgp => ShapeRef::Tet(&shell),
                _ => ShapeRef::Tri(&tri),
            };
            let l = select(shape, &spec, &params).unwrap();
            (l.selection.landmarks, l.selection.variances)
        };
        let (want, var) = pick(1.0);
        assert_eq!(want.len(), 12, "{method}");
        for e in [-6, 6] {
            let s = 10f64.powi(e);
            let (got, v) = pick(s);
            assert_eq!(got, want, "{method} at scale {s:e}");
            // The posterior variances are dimensionless (normalised kernels) or scale
            // with the kernel: compare them relative to the first.
            for (a, b) in var.iter().zip(&v) {
                let (a, b) = (a / var[0], b / v[0]);
                assert!(
                    (a - b).abs() < 1e-6 * a.abs().max(1e-12),
                    "{method} at {s:e}: {a} vs {b}"
                );
            }
        }
    }
    // Point clouds and tet meshes: the radial baselines are scale-free in raw units (their
    // length is the mean neighbour distance); PPD, whose wavenumbers are absolute, is
    // scale-free once normalised, and in raw units (its default there, as the authors use
    // it) it is not.
    let cloud = |s: f64| PointCloud::new(scaled(&unit, s).vertices().to_vec()).unwrap();
    let picks = |spec: &KernelSpec, s: f64, tet: bool| {
        let (c, t) = (cloud(s), bent(s));
        let shape = if tet {
            ShapeRef::Tet(&t)
        } else {
            ShapeRef::Points(&c)
        };
        select(shape, spec, &params).unwrap().selection.landmarks
    };
    for tet in [false, true] {
        for (method, normalize) in [
            (Method::Rbf, None),
            (Method::Matern, None),
            (Method::Ppd, Some(true)),
        ] {
            let mut spec = KernelSpec::new(method);
            spec.normalize = normalize;
            let want = picks(&spec, 1.0, tet);
            for s in [1e-6, 1e6] {
                assert_eq!(
                    picks(&spec, s, tet),
                    want,
                    "{method} (tets: {tet}) at {s:e}"
                );
            }
        }
        let raw = KernelSpec::new(Method::Ppd);
        assert_ne!(picks(&raw, 1e-6, tet), picks(&raw, 1.0, tet), "tets: {tet}");
    }
}
