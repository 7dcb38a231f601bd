//! Descriptors: invariances, closed forms, cross-checks, heat-method distances.
//!
//! Over 600 lines on purpose: the descriptors' closed-form and identity tests in one test binary (one build); each test is independent.
use std::path::PathBuf;

use faer::Mat;
use spdeshape_descriptors::{
    curvatures, hks, sihks, siwks, wks, HeatBoundary, HeatGeodesics, SihksParams, SiwksNorm,
    WksParams,
};
use spdeshape_fem::{assemble_tet, assemble_tri, FemOperators, FemParams};
use spdeshape_io::{read, Data, ReadOptions};
use spdeshape_mesh::{shapes, Point, TetMesh, TriMesh};
use spdeshape_spectrum::{dense_eigenpairs, eigenpairs, EigenRequest, Spectrum};

/// Default geodesic parameters with the boundary condition `b`.
fn bc(b: HeatBoundary) -> spdeshape_descriptors::GeodesicParams {
    spdeshape_descriptors::GeodesicParams {
        boundary: b,
        ..Default::default()
    }
}

fn spectrum(ops: &FemOperators, k: usize) -> Spectrum {
    eigenpairs(ops, &EigenRequest::smallest(k), &mut |_, _| {})
        .unwrap()
        .0
}

fn cow() -> TriMesh {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/cgal/cow.off");
    match read(&p, &ReadOptions::default()).unwrap().data {
        Data::Tri(m) => m,
        _ => panic!(),
    }
}

/// A box whose interior vertices are jittered: no symmetry, simple eigenvalues.
fn jittered_box() -> TetMesh {
    let b = shapes::kuhn_box([6, 5, 7], [1.0, 0.9, 1.2]);
    let mut rng = spdeshape_testkit::rng(7);
    let mut r = || spdeshape_testkit::Rng::random::<f64>(&mut rng) - 0.5;
    let v: Vec<Point> = b
        .vertices()
        .iter()
        .map(|p| {
            let inner = p[0] > 1e-9
                && p[0] < 1.0 - 1e-9
                && p[1] > 1e-9
                && p[1] < 0.9 - 1e-9
                && p[2] > 1e-9
                && p[2] < 1.2 - 1e-9;
            if inner {
                p.map(|x| x + 0.04 * r())
            } else {
                *p
            }
        })
        .collect();
    TetMesh::new(v, b.tets().to_vec()).unwrap()
}

fn rotate(p: &Point, beta: f64) -> Point {
    let (c, s) = (0.6f64.cos(), 0.6f64.sin());
    [
        beta * (c * p[0] - s * p[1]) + 3.0,
        beta * (s * p[0] + c * p[1]) - 1.0,
        beta * p[2] + 0.5,
    ]
}

fn max_rel(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
    let scale = (0..a.nrows())
        .flat_map(|i| (0..a.ncols()).map(move |j| (i, j)))
        .map(|(i, j)| a[(i, j)].abs())
        .fold(0.0, f64::max);
    (0..a.nrows())
        .flat_map(|i| (0..a.ncols()).map(move |j| (i, j)))
        .map(|(i, j)| (a[(i, j)] - b[(i, j)]).abs())
        .fold(0.0, f64::max)
        / scale
}

#[test]
fn sihks_and_siwks_are_scale_invariant_on_surfaces_and_volumes() {
    let k = 30;
    let base = cow();
    let s0 = spectrum(&assemble_tri(&base, &FemParams::default()).unwrap(), k);
    let a0 = base.total_area();
    let (h0, w0) = (
        sihks(&s0, &SihksParams::default()).unwrap(),
        siwks(&s0, 2, a0, SiwksNorm::LambdaPow, &WksParams::default()).unwrap(),
    );
    for beta in [2.0, 1e-3] {
        // Scaled and rotated copies of the cow are the same shape.
        let m = TriMesh::new(
            base.vertices().iter().map(|p| rotate(p, beta)).collect(),
            base.faces().to_vec(),
        )
        .unwrap();
        let s = spectrum(&assemble_tri(&m, &FemParams::default()).unwrap(), k);
        let h = sihks(&s, &SihksParams::default()).unwrap();
        let w = siwks(
            &s,
            2,
            m.total_area(),
            SiwksNorm::LambdaPow,
            &WksParams::default(),
        )
        .unwrap();
        assert!(
            max_rel(&h0.values, &h.values) < 1e-9,
            "SIHKS surface beta {beta}: {:e}",
            max_rel(&h0.values, &h.values)
        );
        assert!(
            max_rel(&w0.values, &w.values) < 1e-9,
            "SIWKS surface beta {beta}: {:e}",
            max_rel(&w0.values, &w.values)
        );
        let t = siwks(
            &s,
            2,
            m.total_area(),
            SiwksNorm::Thesis,
            &WksParams::default(),
        )
        .unwrap();
        let t0 = siwks(&s0, 2, a0, SiwksNorm::Thesis, &WksParams::default()).unwrap();
        assert!(
            max_rel(&t0.values, &t.values) < 1e-9,
            "thesis SIWKS is invariant on surfaces"
        );
    }
    // Tets: the dimension-correct normalization is invariant, the thesis's scales as 1/beta.
    let tb = jittered_box();
    let ops = assemble_tet(&tb, &FemParams::default()).unwrap();
    let s0 = spectrum(&ops, k);
    let v0 = tb.total_volume();
    let w0 = siwks(&s0, 3, v0, SiwksNorm::LambdaPow, &WksParams::default()).unwrap();
    let vol0 = siwks(&s0, 3, v0, SiwksNorm::Volume, &WksParams::default()).unwrap();
    let t0 = siwks(&s0, 3, v0, SiwksNorm::Thesis, &WksParams::default()).unwrap();
    let h0 = sihks(&s0, &SihksParams::default()).unwrap();
    for beta in [2.0, 1e-3] {
        let m = TetMesh::new(
            tb.vertices().iter().map(|p| rotate(p, beta)).collect(),
            tb.tets().to_vec(),
        )
        .unwrap();
        let s = spectrum(&assemble_tet(&m, &FemParams::default()).unwrap(), k);
        let w = siwks(
            &s,
            3,
            m.total_volume(),
            SiwksNorm::LambdaPow,
            &WksParams::default(),
        )
        .unwrap();
        let vol = siwks(
            &s,
            3,
            m.total_volume(),
            SiwksNorm::Volume,
            &WksParams::default(),
        )
        .unwrap();
        let h = sihks(&s, &SihksParams::default()).unwrap();
        assert!(
            max_rel(&w0.values, &w.values) < 1e-9,
            "SIWKS tet beta {beta}: {:e}",
            max_rel(&w0.values, &w.values)
        );
        assert!(
            max_rel(&vol0.values, &vol.values) < 1e-9,
            "volume-normalized SIWKS tet beta {beta}"
        );
        assert!(
            max_rel(&h0.values, &h.values) < 1e-9,
            "SIHKS tet beta {beta}: {:e}",
            max_rel(&h0.values, &h.values)
        );
        let t = siwks(
            &s,
            3,
            m.total_volume(),
            SiwksNorm::Thesis,
            &WksParams::default(),
        )
        .unwrap();
        let ratio = t.values[(5, 10)] / t0.values[(5, 10)];
        assert!(
            (ratio * beta - 1.0).abs() < 1e-6,
            "thesis SIWKS on tets scales as 1/beta: ratio {ratio} at beta {beta}"
        );
    }
}

#[test]
fn descriptors_follow_a_vertex_permutation() {
    let base = cow();
    let n = base.n_vertices();
    let perm: Vec<usize> = (0..n).map(|i| (i * 1009) % n).collect(); // 1009 is prime to 2904
    let mut v = vec![[0.0; 3]; n];
    for (old, &new) in perm.iter().enumerate() {
        v[new] = base.vertices()[old];
    }
    let f: Vec<[u32; 3]> = base
        .faces()
        .iter()
        .map(|t| t.map(|i| perm[i as usize] as u32))
        .collect();
    let pm = TriMesh::new(v, f).unwrap();
    let (s0, s1) = (
        spectrum(&assemble_tri(&base, &FemParams::default()).unwrap(), 20),
        spectrum(&assemble_tri(&pm, &FemParams::default()).unwrap(), 20),
    );
    let (a, b) = (hks(&s0, 50).unwrap(), hks(&s1, 50).unwrap());
    let (c, d) = (
        wks(&s0, &WksParams::default()).unwrap(),
        wks(&s1, &WksParams::default()).unwrap(),
    );
    for old in 0..n {
        for j in 0..50 {
            assert!(
                (a.values[(old, j)] - b.values[(perm[old], j)]).abs()
                    < 1e-8 * a.values[(old, j)].abs().max(1e-12)
            );
        }
        for j in 0..100 {
            assert!(
                (c.values[(old, j)] - d.values[(perm[old], j)]).abs()
                    < 1e-7 * c.values[(old, j)].abs().max(1e-9)
            );
        }
    }
}

#[test]
fn curvature_is_invariant_to_rigid_motion_and_follows_permutation() {
    let base = cow();
    let c0 = curvatures(&base);
    let moved = TriMesh::new(
        base.vertices().iter().map(|p| rotate(p, 1.0)).collect(),
        base.faces().to_vec(),
    )
    .unwrap();
    let c1 = curvatures(&moved);
    for i in 0..base.n_vertices() {
        for (a, b) in [(c0.gaussian[i], c1.gaussian[i]), (c0.mean[i], c1.mean[i])] {
            assert!(
                (a - b).abs() < 1e-9 * a.abs().max(1.0),
                "vertex {i}: {a} vs {b}"
            );
        }
    }
    let n = base.n_vertices();
    let perm: Vec<usize> = (0..n).map(|i| (i * 1009) % n).collect();
    let mut v = vec![[0.0; 3]; n];
    for (old, &new) in perm.iter().enumerate() {
        v[new] = base.vertices()[old];
    }
    let f: Vec<[u32; 3]> = base
        .faces()
        .iter()
        .map(|t| t.map(|i| perm[i as usize] as u32))
        .collect();
    let cp = curvatures(&TriMesh::new(v, f).unwrap());
    for old in 0..n {
        assert!((c0.mean[old] - cp.mean[perm[old]]).abs() < 1e-12 * c0.mean[old].abs().max(1.0));
    }
}

#[test]
fn hks_and_wks_match_a_direct_dense_computation() {
    let m = shapes::icosphere(2, 1.0);
    let mut v = m.vertices().to_vec();
    v[3] = v[3].map(|x| 1.1 * x); // break the symmetry a little
    let m = TriMesh::new(v, m.faces().to_vec()).unwrap();
    let ops = assemble_tri(&m, &FemParams::default()).unwrap();
    // k = 1 + 3 + 5 + 7: whole clusters of the sphere's nearly multiple eigenvalues, so the
    // sums do not depend on which basis of a cluster either solver returns.
    let k = 16;
    let s = spectrum(&ops, k);
    let (lam, phi) = dense_eigenpairs(&ops.stiffness, &ops.mass, k).unwrap();
    let h = hks(&s, 10).unwrap();
    let w = wks(
        &s,
        &WksParams {
            n_energies: 12,
            variance: 6.0,
        },
    )
    .unwrap();
    let e = &w.grid;
    let sigma = 6.0 * (e[1] - e[0]);
    // Normalize the dense eigenvectors in M and form the sums by hand, dropping lambda_0.
    for vtx in [0usize, 7, 100] {
        for (j, &t) in h.grid.iter().enumerate() {
            let want: f64 = (1..k)
                .map(|i| (-lam[i] * t).exp() * phi[(vtx, i)].powi(2))
                .sum();
            assert!(
                (h.values[(vtx, j)] - want).abs() < 1e-9 * want,
                "HKS {vtx} {j}"
            );
        }
        for (j, &en) in e.iter().enumerate() {
            let g: Vec<f64> = (1..k)
                .map(|i| (-(en - lam[i].ln()).powi(2) / (2.0 * sigma * sigma)).exp())
                .collect();
            let want: f64 = (1..k)
                .map(|i| g[i - 1] * phi[(vtx, i)].powi(2))
                .sum::<f64>()
                / g.iter().sum::<f64>();
            assert!(
                (w.values[(vtx, j)] - want).abs() < 1e-9 * want,
                "WKS {vtx} {j}"
            );
        }
    }
}

#[test]
fn sphere_curvature_and_constant_hks() {
    // K = 1/R^2, H = 1/R, errors falling at second order under refinement.
    let r = 2.0;
    let err = |level: usize| {
        let c = curvatures(&shapes::icosphere(level, r));
        let ek = c
            .gaussian
            .iter()
            .map(|k| (k - 1.0 / (r * r)).abs())
            .fold(0.0, f64::max);
        let eh = c
            .mean
            .iter()
            .map(|h| (h - 1.0 / r).abs())
            .fold(0.0, f64::max);
        (ek, eh)
    };
    let (a, b) = (err(3), err(4));
    assert!(
        b.0 < 2e-3 / (r * r) && b.1 < 2e-3 / r,
        "level 4 errors {b:?}"
    );
    assert!(
        a.1 / b.1 > 3.0,
        "mean curvature convergence {:.2}",
        a.1 / b.1
    );
    assert!(
        a.0 / b.0 > 3.0,
        "Gaussian curvature convergence {:.2}",
        a.0 / b.0
    );
    let c = curvatures(&shapes::icosphere(3, r));
    assert!(c.k1.iter().zip(&c.k2).all(|(a, b)| a >= b));
    // HKS is (nearly) constant over the sphere at every time.
    let s = spectrum(
        &assemble_tri(&shapes::icosphere(4, 1.0), &FemParams::default()).unwrap(),
        36,
    );
    let h = hks(&s, 20).unwrap();
    for j in 0..20 {
        let col: Vec<f64> = (0..h.values.nrows()).map(|i| h.values[(i, j)]).collect();
        let mean = col.iter().sum::<f64>() / col.len() as f64;
        let spread = col.iter().map(|x| (x - mean).abs()).fold(0.0, f64::max) / mean;
        assert!(spread < 0.02, "time {j}: relative spread {spread}");
    }
}

#[test]
fn heat_method_distances_converge() {
    // Sphere: great-circle distance from vertex 0.
    let serr = |level: usize| {
        let m = shapes::icosphere(level, 1.0);
        let g = HeatGeodesics::for_tri(&m, 1.0).unwrap();
        let d = g.distance(&[0]).unwrap();
        let x0 = m.vertices()[0];
        let e: f64 = m
            .vertices()
            .iter()
            .zip(&d)
            .map(|(p, di)| {
                let c = (p[0] * x0[0] + p[1] * x0[1] + p[2] * x0[2]).clamp(-1.0, 1.0);
                (di - c.acos()).abs()
            })
            .sum::<f64>()
            / m.n_vertices() as f64;
        assert_eq!(d[0], 0.0);
        e
    };
    let (a, b) = (serr(3), serr(4));
    assert!(b < 0.02 && b < a, "sphere mean errors {a} {b}");
    // Tet cube: Euclidean distance from a corner (docs/math.md §10: mean error 0.022 at h = 1/12).
    let terr = |n: usize| {
        let m = shapes::kuhn_box([n, n, n], [1.0; 3]);
        let g = HeatGeodesics::for_tet(&m, 1.0).unwrap();
        let d = g.distance(&[0]).unwrap();
        m.vertices()
            .iter()
            .zip(&d)
            .map(|(p, di)| (di - (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()).abs())
            .sum::<f64>()
            / m.n_vertices() as f64
    };
    let (e8, e12) = (terr(8), terr(12));
    assert!(e12 < 0.03 && e12 < e8, "cube mean errors {e8} {e12}");
    // Tet ball: Euclidean distance from the centre vertex.
    let berr = |n: usize| {
        let m = shapes::ball(n, 1.0);
        let c = m
            .vertices()
            .iter()
            .position(|p| p.iter().all(|x| x.abs() < 1e-12))
            .unwrap();
        let g = HeatGeodesics::for_tet(&m, 1.0).unwrap();
        let d = g.distance(&[c]).unwrap();
        m.vertices()
            .iter()
            .zip(&d)
            .map(|(p, di)| (di - (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()).abs())
            .sum::<f64>()
            / m.n_vertices() as f64
    };
    let (b6, b12) = (berr(6), berr(12));
    assert!(b12 < b6 && b12 < 0.05, "ball mean errors {b6} {b12}");
    // Several sources, reused factorization, geodesic balls.
    let m = shapes::icosphere(3, 1.0);
    let g = HeatGeodesics::for_tri(&m, 1.0).unwrap();
    let d2 = g.distance(&[0, 5]).unwrap();
    assert_eq!(d2[0].min(d2[5]), 0.0);
    let ball = g.ball(0, 0.3).unwrap();
    assert!(ball.contains(&0) && ball.len() > 5 && ball.len() < m.n_vertices() / 4);
    assert!(g.distance(&[]).is_err());
}

#[test]
fn union_knn_matches_brute_force_and_distance_map_is_a_symmetric_canberra() {
    use spdeshape_descriptors::{siwks_distance_map, union_knn};
    let m = cow();
    let pts = m.vertices();
    let k = 8;
    let g = union_knn(pts, k).unwrap();
    // Brute force on a few vertices: the k nearest (by squared distance) are in the list.
    for i in [0usize, 17, 1234, 2903] {
        let mut d: Vec<(f64, usize)> = (0..pts.len())
            .filter(|&j| j != i)
            .map(|j| {
                let q = pts[j];
                ((0..3).map(|c| (q[c] - pts[i][c]).powi(2)).sum::<f64>(), j)
            })
            .collect();
        d.sort_by(|a, b| a.0.total_cmp(&b.0));
        for &(_, j) in &d[..k - 1] {
            assert!(
                g[i].binary_search(&(j as u32)).is_ok(),
                "{j} is among the {k} nearest of {i}"
            );
        }
        assert!(!g[i].contains(&(i as u32)));
    }
    let s0 = spectrum(&assemble_tri(&m, &FemParams::default()).unwrap(), 30);
    let w = siwks(
        &s0,
        2,
        m.total_area(),
        SiwksNorm::LambdaPow,
        &WksParams::default(),
    )
    .unwrap();
    let s = siwks_distance_map(pts, &w, k).unwrap();
    let d = s.to_dense();
    let ne = w.values.ncols() as f64;
    for i in 0..pts.len() {
        assert_eq!(d[(i, i)], 0.0);
        for &j in &g[i] {
            let j = j as usize;
            assert_eq!(d[(i, j)], d[(j, i)], "symmetric");
            assert!(d[(i, j)] >= 0.0 && d[(i, j)] <= ne);
        }
    }
    // Canberra is invariant to a common factor: the thesis normalization gives the same map.
    let wt = siwks(
        &s0,
        2,
        m.total_area(),
        SiwksNorm::Thesis,
        &WksParams::default(),
    )
    .unwrap();
    let st = siwks_distance_map(pts, &wt, k).unwrap();
    for (a, b) in s.val().iter().zip(st.val()) {
        assert!((a - b).abs() < 1e-12 * a.abs().max(1e-12));
    }
    // And one value by hand.
    let (i, j) = (17usize, g[17][0] as usize);
    let want: f64 = (0..w.values.ncols())
        .map(|e| {
            let (a, b) = (w.values[(i, e)], w.values[(j, e)]);
            (a - b).abs() / (a + b)
        })
        .sum();
    assert!((d[(i, j)] - want).abs() < 1e-12 * want);
}

#[test]
fn heat_flow_entropy_bounds_and_cases() {
    use spdeshape_descriptors::heat_flow_entropy;
    let m = shapes::icosphere(2, 1.0);
    let adj = m.vertex_adjacency();
    // Equal drops to every neighbour of vertex 0: ln(deg); constant field: 0.
    let mut h = vec![1.0; m.n_vertices()];
    h[0] = 0.0;
    let e = heat_flow_entropy(&adj, &h).unwrap();
    assert!((e[0] - (adj.neighbours(0).len() as f64).ln()).abs() < 1e-14);
    assert_eq!(
        heat_flow_entropy(&adj, &vec![2.0; m.n_vertices()]).unwrap(),
        vec![0.0; m.n_vertices()]
    );
    // A smooth field: every value within [0, ln deg].
    let h: Vec<f64> = m.vertices().iter().map(|p| p[2] + 0.3 * p[0]).collect();
    let e = heat_flow_entropy(&adj, &h).unwrap();
    for (i, x) in e.iter().enumerate() {
        assert!(*x >= 0.0 && *x <= (adj.neighbours(i).len() as f64).ln() + 1e-12);
    }
    assert!(heat_flow_entropy(&adj, &h[1..]).is_err());
}

#[test]
fn heat_method_boundary_average_beats_neumann_near_boundaries() {
    // Flat square, source at an interior vertex: the true distance is Euclidean. The Neumann
    // heat step bends isolines to meet the border at right angles; Crane et al.'s average
    // of the Neumann and Dirichlet solutions (docs/math.md §10) removes most of that.
    let err = |n: usize, b: HeatBoundary| {
        let m = shapes::rectangle([n, n], [1.0, 1.0]);
        let s = m
            .vertices()
            .iter()
            .position(|p| (p[0] - 0.25).abs() < 1e-9 && (p[1] - 0.5).abs() < 1e-9)
            .expect("grid vertex at (0.25, 0.5)");
        let g = HeatGeodesics::for_tri_with(&m, &bc(b)).unwrap();
        let d = g.distance(&[s]).unwrap();
        let x0 = m.vertices()[s];
        assert_eq!(d[s], 0.0);
        m.vertices()
            .iter()
            .zip(&d)
            .map(|(p, di)| (di - ((p[0] - x0[0]).powi(2) + (p[1] - x0[1]).powi(2)).sqrt()).abs())
            .sum::<f64>()
            / m.n_vertices() as f64
    };
    let (n16, a16) = (
        err(16, HeatBoundary::Neumann),
        err(16, HeatBoundary::Average),
    );
    let (n32, a32) = (
        err(32, HeatBoundary::Neumann),
        err(32, HeatBoundary::Average),
    );
    assert!(
        a16 < n16 && a32 < n32,
        "average {a16} {a32}, neumann {n16} {n32}"
    );
    assert!(a32 < a16, "average does not converge: {a16} {a32}");
    // Tet cube, source at the centre: the same ordering.
    let terr = |b: HeatBoundary| {
        let m = shapes::kuhn_box([10, 10, 10], [1.0; 3]);
        let c = m
            .vertices()
            .iter()
            .position(|p| p.iter().all(|x| (x - 0.5).abs() < 1e-9))
            .unwrap();
        let d = HeatGeodesics::for_tet_with(&m, &bc(b))
            .unwrap()
            .distance(&[c])
            .unwrap();
        m.vertices()
            .iter()
            .zip(&d)
            .map(|(p, di)| {
                (di - ((p[0] - 0.5).powi(2) + (p[1] - 0.5).powi(2) + (p[2] - 0.5).powi(2)).sqrt())
                    .abs()
            })
            .sum::<f64>()
            / m.n_vertices() as f64
    };
    let (tn, ta) = (terr(HeatBoundary::Neumann), terr(HeatBoundary::Average));
    assert!(ta < tn, "tet cube: average {ta}, neumann {tn}");
    // A closed surface has no boundary: the two are the same computation.
    let m = shapes::icosphere(2, 1.0);
    let dn = HeatGeodesics::for_tri_with(&m, &bc(HeatBoundary::Neumann))
        .unwrap()
        .distance(&[3])
        .unwrap();
    let da = HeatGeodesics::for_tri_with(&m, &bc(HeatBoundary::Average))
        .unwrap()
        .distance(&[3])
        .unwrap();
    assert_eq!(dn, da);
}

#[test]
fn heat_method_mixed_precision_equals_double_precision() {
    use spdeshape_descriptors::{GeodesicParams, GeodesicPrecision};
    let params = |precision| GeodesicParams {
        precision,
        ..Default::default()
    };
    let (mixed, double) = (
        params(GeodesicPrecision::Mixed),
        params(GeodesicPrecision::Double),
    );
    // max |d_mixed − d_double| relative to the largest finite distance.
    let agree = |a: &[f64], b: &[f64]| -> f64 {
        let scale = b
            .iter()
            .filter(|x| x.is_finite())
            .fold(0.0f64, |m, x| m.max(*x));
        a.iter()
            .zip(b)
            .map(|(x, y)| {
                if x.is_finite() || y.is_finite() {
                    (x - y).abs() / scale
                } else {
                    0.0
                }
            })
            .fold(0.0, f64::max)
    };
    // A sphere, and two disjoint spheres (two constant modes to deflate; the far one
    // unreachable).
    let s = shapes::icosphere(4, 1.0);
    let mut v = s.vertices().to_vec();
    let mut f = s.faces().to_vec();
    let nv = v.len() as u32;
    v.extend(s.vertices().iter().map(|p| [p[0] + 3.0, p[1], p[2]]));
    f.extend(s.faces().iter().map(|t| t.map(|i| i + nv)));
    let two = spdeshape_mesh::TriMesh::new(v, f).unwrap();
    for (m, sources) in [(&s, vec![0usize]), (&two, vec![7, 100])] {
        let gm = HeatGeodesics::for_tri_with(m, &mixed).unwrap();
        let gd = HeatGeodesics::for_tri_with(m, &double).unwrap();
        let (dm, info) = gm.distance_with_info(&sources).unwrap();
        let dd = gd.distance(&sources).unwrap();
        assert!(agree(&dm, &dd) < 1e-10, "{}", agree(&dm, &dd));
        assert!(!info.heat.fell_back && !info.poisson.fell_back, "{info:?}");
        assert!(info.heat.backward_error <= 1e-14 && info.poisson.backward_error <= 1e-14);
        assert_eq!(gm.fallbacks(), [0, 0]);
        assert_eq!(
            gm.factor_infos()[0].precision,
            spdeshape_sparse::Precision::Single
        );
        assert_eq!(
            gd.factor_infos()[0].precision,
            spdeshape_sparse::Precision::Double
        );
    }
    let (dm, dd) = (
        HeatGeodesics::for_tri_with(&two, &mixed)
            .unwrap()
            .distance(&[3])
            .unwrap(),
        HeatGeodesics::for_tri_with(&two, &double)
            .unwrap()
            .distance(&[3])
            .unwrap(),
    );
    assert!(dm[nv as usize..].iter().all(|x| x.is_infinite()));
    assert!(dd[nv as usize..].iter().all(|x| x.is_infinite()));
    // Tets: a box from a corner and a ball from its centre, with the Average boundary too.
    let cube = shapes::kuhn_box([12, 12, 12], [1.0; 3]);
    let ball = shapes::ball(10, 1.0);
    for m in [&cube, &ball] {
        for boundary in [HeatBoundary::Neumann, HeatBoundary::Average] {
            let p = |precision| GeodesicParams {
                precision,
                boundary,
                ..Default::default()
            };
            let dm = HeatGeodesics::for_tet_with(m, &p(GeodesicPrecision::Mixed))
                .unwrap()
                .distance(&[5])
                .unwrap();
            let dd = HeatGeodesics::for_tet_with(m, &p(GeodesicPrecision::Double))
                .unwrap()
                .distance(&[5])
                .unwrap();
            assert!(agree(&dm, &dd) < 1e-10, "{boundary:?}: {}", agree(&dm, &dd));
        }
    }
}

#[test]
fn heat_method_auto_precision_picks_f32_only_for_dense_factorizations() {
    // Auto chooses f32 factors when the operation count per factor entry reaches
    // MIXED_MIN_DENSITY: a surface and a small box stay f64, a 30³ box (566 per entry)
    // goes mixed, and both give the same distances as the explicit choices.
    use spdeshape_descriptors::{GeodesicParams, GeodesicPrecision, MIXED_MIN_DENSITY};
    use spdeshape_sparse::Precision;
    let auto = GeodesicParams::default();
    assert_eq!(auto.precision, GeodesicPrecision::Auto);
    let sphere = HeatGeodesics::for_tri_with(&shapes::icosphere(4, 1.0), &auto).unwrap();
    let info = sphere.factor_infos()[0];
    assert_eq!(info.precision, Precision::Double);
    assert!(info.flops < MIXED_MIN_DENSITY * info.nnz_l as f64);
    let small = HeatGeodesics::for_tet_with(&shapes::kuhn_box([12; 3], [1.0; 3]), &auto).unwrap();
    assert_eq!(small.factor_infos()[0].precision, Precision::Double);
    let cube = shapes::kuhn_box([30; 3], [1.0; 3]);
    let big = HeatGeodesics::for_tet_with(&cube, &auto).unwrap();
    let info = big.factor_infos()[0];
    assert_eq!(info.precision, Precision::Single);
    assert!(info.flops >= MIXED_MIN_DENSITY * info.nnz_l as f64);
    let double = HeatGeodesics::for_tet_with(
        &cube,
        &GeodesicParams {
            precision: GeodesicPrecision::Double,
            ..Default::default()
        },
    )
    .unwrap();
    let (a, b) = (
        big.distance(&[17]).unwrap(),
        double.distance(&[17]).unwrap(),
    );
    let scale = b.iter().fold(0.0f64, |m, x| m.max(*x));
    let worst = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(worst < 1e-10 * scale, "{worst:e} of {scale}");
}

#[test]
fn knn_ties_go_to_the_lowest_index_even_at_the_kth_distance() {
    // A lattice has many equal distances: every point's k nearest must be exactly the
    // brute-force list sorted by (distance, index), whatever order the k-d tree returns.
    let mut pts: Vec<Point> = Vec::new();
    for i in 0..7 {
        for j in 0..6 {
            for l in 0..3 {
                pts.push([i as f64, j as f64 * 1.0, l as f64]);
            }
        }
    }
    // Shuffle the numbering deterministically so index order is not lattice order.
    let mut rng = spdeshape_testkit::rng(11);
    for i in (1..pts.len()).rev() {
        let j = spdeshape_testkit::Rng::random_range(&mut rng, 0..=i);
        pts.swap(i, j);
    }
    for k in [1, 2, 5, 6, 9, 18] {
        let g = spdeshape_descriptors::knn_graph(&pts, k).unwrap();
        for (i, p) in pts.iter().enumerate() {
            let mut all: Vec<(u32, f64)> = pts
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(j, q)| (j as u32, spdeshape_mesh::vec3::dist(p, q)))
                .collect();
            all.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
            all.truncate(k);
            assert_eq!(g.directed[i], all, "point {i}, k = {k}");
        }
        // The union graph is symmetric.
        for (i, l) in g.union.iter().enumerate() {
            for &(j, _) in l {
                assert!(g.union[j as usize].iter().any(|e| e.0 as usize == i));
            }
        }
    }
}

/// A hand-made spectrum: λ = 0 (dropped), 1, 2.5, 5 on three vertices, with eigenvector
/// entries chosen freely (the descriptors only use φ²).
fn toy_spectrum() -> Spectrum {
    let values = vec![0.0, 1.0, 2.5, 5.0];
    let phi = [
        [0.5, 0.9, -0.2, 0.4],
        [0.5, -0.3, 0.7, 0.1],
        [0.5, 0.1, 0.3, -0.8],
    ];
    Spectrum {
        values,
        vectors: Mat::<f64>::from_fn(3, 4, |i, j| phi[i][j]),
    }
}

#[test]
fn hks_and_wks_grids_and_values_follow_their_definitions() {
    let spec = toy_spectrum();
    let lam = [1.0, 2.5, 5.0];
    let phi2 = |v: usize, k: usize| spec.vectors[(v, k + 1)].powi(2);
    let c = 4.0 * 10f64.ln();
    let h = hks(&spec, 7).unwrap();
    // Times: 7 log-spaced from 4 ln 10/λ_K to 4 ln 10/λ_1, ends included.
    assert!((h.grid[0] - c / 5.0).abs() < 1e-12 && (h.grid[6] - c).abs() < 1e-12);
    let ratio = h.grid[1] / h.grid[0];
    assert!(h
        .grid
        .windows(2)
        .all(|w| (w[1] / w[0] - ratio).abs() < 1e-12));
    for v in 0..3 {
        for (j, &t) in h.grid.iter().enumerate() {
            let want: f64 = (0..3).map(|k| (-lam[k] * t).exp() * phi2(v, k)).sum();
            assert!((h.values[(v, j)] - want).abs() < 1e-14, "HKS {v} {j}");
        }
    }
    let p = WksParams {
        n_energies: 5,
        variance: 6.0,
    };
    let w = wks(&spec, &p).unwrap();
    // Energies: 5 inclusive from ln λ_1 = 0 to ln λ_K = ln 5; σ = 6 δ, δ = ln 5 / 4.
    assert!(w.grid[0].abs() < 1e-15 && (w.grid[4] - 5f64.ln()).abs() < 1e-15);
    let sigma = 6.0 * 5f64.ln() / 4.0;
    for v in 0..3 {
        for (j, &e) in w.grid.iter().enumerate() {
            let g: Vec<f64> = lam
                .iter()
                .map(|l: &f64| (-(e - l.ln()).powi(2) / (2.0 * sigma * sigma)).exp())
                .collect();
            let want = (0..3).map(|k| phi2(v, k) * g[k]).sum::<f64>() / g.iter().sum::<f64>();
            assert!((w.values[(v, j)] - want).abs() < 1e-14, "WKS {v} {j}");
        }
    }
}

#[test]
fn sihks_equals_an_independent_finite_difference_computation() {
    // |DFT| over τ of d log h/dτ on t = 2^τ, τ from log2(4 ln10/λ_K) − 2 in steps of 1/16
    // to log2(4 ln10/λ_1) + 2; the derivative here by central differences of log h itself.
    let spec = toy_spectrum();
    let lam = [1.0, 2.5, 5.0];
    let p = SihksParams::default();
    let s = sihks(&spec, &p).unwrap();
    let c = 4.0 * 10f64.ln();
    let tau0 = (c / 5.0).log2() - 2.0;
    let tau1 = c.log2() + 2.0;
    let nt = ((tau1 - tau0) / p.dtau).floor() as usize + 1;
    for v in 0..3 {
        let logh = |tau: f64| -> f64 {
            let t = 2f64.powf(tau);
            (0..3)
                .map(|k| (-lam[k] * t).exp() * spec.vectors[(v, k + 1)].powi(2))
                .sum::<f64>()
                .ln()
        };
        let hstep = 1e-5;
        let d: Vec<f64> = (0..nt)
            .map(|j| {
                let tau = tau0 + j as f64 * p.dtau;
                (logh(tau + hstep) - logh(tau - hstep)) / (2.0 * hstep)
            })
            .collect();
        for f in 0..p.n_freq {
            let (mut re, mut im) = (0.0f64, 0.0f64);
            for (j, x) in d.iter().enumerate() {
                let a = 2.0 * std::f64::consts::PI * (f * j) as f64 / nt as f64;
                re += x * a.cos();
                im -= x * a.sin();
            }
            let want = re.hypot(im);
            let got = s.values[(v, f)];
            assert!(
                (got - want).abs() < 1e-6 * (1.0 + want),
                "vertex {v}, frequency {f}: {got} against {want}"
            );
        }
    }
}

#[test]
fn scaled_and_mass_normalized_hks() {
    use spdeshape_descriptors::{hks_normalized, HksNorm};
    let spec = toy_spectrum();
    let lam = [1.0, 2.5, 5.0];
    let raw = hks(&spec, 5).unwrap();
    let scaled = hks_normalized(&spec, 5, &HksNorm::HeatTrace).unwrap();
    for (j, &t) in raw.grid.iter().enumerate() {
        let trace: f64 = lam.iter().map(|l: &f64| (-l * t).exp()).sum();
        for v in 0..3 {
            let want = raw.values[(v, j)] / trace;
            assert!((scaled.values[(v, j)] - want).abs() < 1e-15, "{v} {j}");
        }
    }
    let m = vec![0.2, 0.5, 0.3];
    let by_mass = hks_normalized(&spec, 5, &HksNorm::Mass(m.clone())).unwrap();
    for j in 0..5 {
        let total: f64 = (0..3).map(|v| m[v] * by_mass.values[(v, j)]).sum();
        assert!((total - 1.0).abs() < 1e-14, "time {j}: {total}");
    }
    assert!(hks_normalized(&spec, 5, &HksNorm::Mass(vec![1.0])).is_err());
    let same = hks_normalized(&spec, 5, &HksNorm::None).unwrap();
    assert_eq!(same.values, raw.values);
}

#[test]
fn sihks_refuses_a_step_that_needs_too_many_samples() {
    // toy spectrum: λ from 1 to 5, so the window spans log2(5) + 4 ≈ 6.3 units of τ; a step
    // of 1e-9 would need 6e9 samples (two #V-long columns each).
    let spec = toy_spectrum();
    let p = SihksParams {
        dtau: 1e-9,
        ..SihksParams::default()
    };
    let e = sihks(&spec, &p).unwrap_err().to_string();
    assert!(e.contains("dtau") && e.contains("larger"), "{e}");
    // the largest step count allowed still works
    let w = 4.0 + 5f64.log2();
    let ok = SihksParams {
        dtau: w / (spdeshape_descriptors::SIHKS_MAX_SAMPLES as f64 - 10.0),
        ..SihksParams::default()
    };
    assert_eq!(sihks(&spec, &ok).unwrap().values.ncols(), 6);
}
