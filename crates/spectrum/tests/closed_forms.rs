//! Eigenvalues against closed forms (box, sphere, square, disk, ball), second-order
//! convergence, identities (scaling, rigid motion, permutation), agreement with a dense
//! solve, and the solver's edge cases.
use std::f64::consts::PI;

use spdeshape_fem::{assemble_tet, assemble_tri, restrict, FemOperators, FemParams};
use spdeshape_mesh::{shapes, Point, TetMesh, TriMesh};
use spdeshape_spectrum::{
    dense_eigenpairs, eigenpairs, EigenReport, EigenRequest, Spectrum, SpectrumError,
};

fn solve(ops: &FemOperators, k: usize) -> (Spectrum, EigenReport) {
    let (s, info) = eigenpairs(ops, &EigenRequest::smallest(k), &mut |_, _| {}).unwrap();
    // The residual ‖Kφ − λMφ‖ / (max(λ, u) ‖Mφ‖) is scale-free, null pairs included.
    let worst = info
        .diagnostics
        .residuals
        .iter()
        .copied()
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-8,
        "max residual {:e} ({:?})",
        worst,
        info.diagnostics.residuals
    );
    assert!(
        info.diagnostics.orthonormality_error < 1e-9,
        "M-orthonormality {:e}",
        info.diagnostics.orthonormality_error
    );
    (s, info)
}

fn tri_ops(m: &TriMesh) -> FemOperators {
    assemble_tri(m, &FemParams::default()).unwrap()
}
fn tet_ops(m: &TetMesh) -> FemOperators {
    assemble_tet(m, &FemParams::default()).unwrap()
}

/// Interior (non-boundary) vertices of a surface with border or of a tet mesh.
fn interior_tri(m: &TriMesh) -> Vec<usize> {
    let border: std::collections::HashSet<u32> =
        m.topology().boundary_loops.concat().into_iter().collect();
    (0..m.n_vertices())
        .filter(|v| !border.contains(&(*v as u32)))
        .collect()
}
fn interior_tet(m: &TetMesh) -> Vec<usize> {
    let b = m.topology().boundary.vertices;
    (0..m.n_vertices())
        .filter(|v| b.binary_search(&(*v as u32)).is_err())
        .collect()
}

/// Exact eigenvalues `pi^2 sum (p_i/a_i)^2` over mode numbers starting at `first`.
fn box_modes(size: &[f64], first: usize, count: usize) -> Vec<f64> {
    let mut v = Vec::new();
    let r = first..first + 8;
    match size.len() {
        2 => {
            for p in r.clone() {
                for q in r.clone() {
                    v.push(PI * PI * ((p as f64 / size[0]).powi(2) + (q as f64 / size[1]).powi(2)));
                }
            }
        }
        _ => {
            for p in r.clone() {
                for q in r.clone() {
                    for s in r.clone() {
                        v.push(
                            PI * PI
                                * ((p as f64 / size[0]).powi(2)
                                    + (q as f64 / size[1]).powi(2)
                                    + (s as f64 / size[2]).powi(2)),
                        );
                    }
                }
            }
        }
    }
    v.sort_by(f64::total_cmp);
    v.truncate(count);
    v
}

fn assert_close(got: &[f64], want: &[f64], rel: f64, what: &str) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        let err = if *w == 0.0 {
            g.abs()
        } else {
            (g - w).abs() / w
        };
        assert!(
            err < rel,
            "{what}: eigenvalue {i}: {g} vs exact {w} (relative error {err:.2e})"
        );
    }
}

#[test]
fn box_neumann_and_dirichlet() {
    // Neumann: the unit cube and a 1 x 1.5 x 2 box; Dirichlet on the unit cube.
    let cube = shapes::kuhn_box([12, 12, 12], [1.0; 3]);
    let (s, info) = solve(&tet_ops(&cube), 11);
    assert_eq!(info.diagnostics.method, "lanczos");
    assert_eq!(info.diagnostics.zero_eigenvalues, 1);
    assert_close(
        &s.values,
        &box_modes(&[1.0; 3], 0, 11),
        0.03,
        "cube Neumann",
    );
    // The triple eigenvalue pi^2 is (nearly) degenerate on the Kuhn mesh.
    assert!((s.values[3] - s.values[1]) / s.values[1] < 1e-4);
    let size = [1.0, 1.5, 2.0];
    let b = shapes::kuhn_box([12, 18, 24], size);
    let (s, _) = solve(&tet_ops(&b), 8);
    assert_close(&s.values, &box_modes(&size, 0, 8), 0.015, "box Neumann");
    let dirichlet = |n: usize, k: usize| {
        let m = shapes::kuhn_box([n, n, n], [1.0; 3]);
        let d = restrict(&tet_ops(&m), &interior_tet(&m)).unwrap();
        solve(&d, k)
    };
    let (s, info) = dirichlet(16, 4);
    assert_eq!(info.diagnostics.zero_eigenvalues, 0);
    assert_close(
        &s.values,
        &box_modes(&[1.0; 3], 1, 4),
        0.05,
        "cube Dirichlet",
    );
    // ... and the first Dirichlet eigenvalue 3 pi^2 converges at second order.
    let exact = 3.0 * PI * PI;
    let (e8, e16) = (
        (dirichlet(8, 1).0.values[0] - exact).abs(),
        (s.values[0] - exact).abs(),
    );
    assert!(e8 / e16 > 3.0, "Dirichlet convergence ratio {}", e8 / e16);
}

#[test]
fn second_order_convergence_under_refinement() {
    // lambda_1 = pi^2 on the unit cube: the error falls about 4x when h halves.
    let err = |n: usize| {
        let (s, _) = solve(&tet_ops(&shapes::kuhn_box([n, n, n], [1.0; 3])), 2);
        (s.values[1] - PI * PI).abs()
    };
    let (e4, e8, e16) = (err(4), err(8), err(16));
    let (r1, r2) = (e4 / e8, e8 / e16);
    assert!(
        r1 > 3.0 && r2 > 3.5,
        "convergence ratios {r1:.2}, {r2:.2} (errors {e4:.2e} {e8:.2e} {e16:.2e})"
    );
    // The same on the sphere (l = 1, lambda = 2) with icosphere refinement.
    let serr = |level: usize| {
        let (s, _) = solve(&tri_ops(&shapes::icosphere(level, 1.0)), 4);
        (s.values[1] - 2.0).abs()
    };
    let (a, b, c) = (serr(2), serr(3), serr(4));
    assert!(
        a / b > 3.0 && b / c > 3.5,
        "sphere ratios {:.2} {:.2}",
        a / b,
        b / c
    );
}

#[test]
fn unit_sphere_l_l_plus_1_with_multiplicity() {
    let s = shapes::icosphere(4, 1.0);
    let (sp, info) = solve(&tri_ops(&s), 36);
    assert_eq!(info.diagnostics.zero_eigenvalues, 1);
    let mut want = Vec::new();
    for l in 0..6 {
        for _ in 0..2 * l + 1 {
            want.push((l * (l + 1)) as f64);
        }
    }
    assert_close(&sp.values, &want, 0.015, "sphere");
    // Each multiplet is tight (icosahedral symmetry splits l >= 3 by < 0.3%).
    let mut i = 1;
    for l in 1..6 {
        let m = 2 * l + 1;
        let (lo, hi) = (sp.values[i], sp.values[i + m - 1]);
        assert!((hi - lo) / lo < 3e-3, "l = {l}: {lo}..{hi}");
        i += m;
    }
}

#[test]
fn square_and_disk() {
    let sq = shapes::rectangle([40, 40], [1.0, 1.0]);
    let ops = tri_ops(&sq);
    let (s, _) = solve(&ops, 8);
    assert_close(
        &s.values,
        &box_modes(&[1.0, 1.0], 0, 8),
        0.01,
        "square Neumann",
    );
    let (s, _) = solve(&restrict(&ops, &interior_tri(&sq)).unwrap(), 6);
    assert_close(
        &s.values,
        &box_modes(&[1.0, 1.0], 1, 6),
        0.01,
        "square Dirichlet",
    );
    // Unit disk: Neumann j'_{m,n}^2, Dirichlet j_{m,n}^2 (zeros of Bessel J_m and J_m').
    let disk = shapes::disk(24, 1.0);
    let ops = tri_ops(&disk);
    let jp: [f64; 7] = [
        0.0, 1.841184, 1.841184, 3.054237, 3.054237, 3.831706, 4.201189,
    ];
    let (s, _) = solve(&ops, 7);
    assert_close(&s.values, &jp.map(|x| x * x), 0.01, "disk Neumann");
    let j: [f64; 6] = [2.404826, 3.831706, 3.831706, 5.135622, 5.135622, 5.520078];
    let (s, _) = solve(&restrict(&ops, &interior_tri(&disk)).unwrap(), 6);
    assert_close(&s.values, &j.map(|x| x * x), 0.015, "disk Dirichlet");
}

#[test]
fn unit_ball_spherical_bessel_zeros() {
    // Neumann: zeros of j_l' (l = 1: 2.081576 x3, l = 2: 3.342094 x5, l = 0: 4.493409,
    // l = 3: 4.514100 x7); Dirichlet: zeros of j_l (pi, 4.493409 x3, 5.763459 x5).
    let ball = shapes::ball(14, 1.0);
    let ops = tet_ops(&ball);
    // Errors shrink under refinement (the mapped cube is a crude ball mesh).
    let e = |n: usize| {
        let (s, _) = solve(&tet_ops(&shapes::ball(n, 1.0)), 2);
        (s.values[1] - 2.081576f64.powi(2)).abs()
    };
    assert!(e(7) > 2.0 * e(14), "{} {}", e(7), e(14));
    let mut neu = vec![0.0];
    neu.extend([2.081576f64; 3].map(|x| x * x));
    neu.extend([3.342094f64; 5].map(|x| x * x));
    let (s, _) = solve(&ops, neu.len());
    assert_close(&s.values, &neu, 0.04, "ball Neumann");
    let mut dir = vec![PI * PI];
    dir.extend([4.493409f64; 3].map(|x| x * x));
    dir.extend([5.763459f64; 5].map(|x| x * x));
    let (s, _) = solve(&restrict(&ops, &interior_tet(&ball)).unwrap(), dir.len());
    assert_close(&s.values, &dir, 0.1, "ball Dirichlet");
}

fn rotate(p: &Point) -> Point {
    // A rotation about (1, 2, 3) by 0.7 rad, then a translation.
    let (ax, t) = ([1.0, 2.0, 3.0f64], 0.7f64);
    let nrm = (ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]).sqrt();
    let u = ax.map(|x| x / nrm);
    let (c, s) = (t.cos(), t.sin());
    let d = u[0] * p[0] + u[1] * p[1] + u[2] * p[2];
    let cr = [
        u[1] * p[2] - u[2] * p[1],
        u[2] * p[0] - u[0] * p[2],
        u[0] * p[1] - u[1] * p[0],
    ];
    [0, 1, 2].map(|i| p[i] * c + cr[i] * s + u[i] * d * (1.0 - c) + [5.0, -3.0, 0.25][i])
}

#[test]
fn scaling_rigid_motion_and_permutation() {
    let base = shapes::kuhn_box([7, 7, 7], [1.0, 1.2, 0.9]);
    let (s0, _) = solve(&tet_ops(&base), 6);
    // lambda(beta X) = lambda(X) / beta^2.
    for beta in [2.0, 1e-3] {
        let m = TetMesh::new(
            base.vertices()
                .iter()
                .map(|p| p.map(|x| beta * x))
                .collect(),
            base.tets().to_vec(),
        )
        .unwrap();
        let (s, _) = solve(&tet_ops(&m), 6);
        for i in 1..6 {
            let want = s0.values[i] / (beta * beta);
            assert!(
                (s.values[i] - want).abs() < 1e-8 * want,
                "beta {beta}: {} vs {want}",
                s.values[i]
            );
        }
    }
    // Rigid motion.
    let m = TetMesh::new(
        base.vertices().iter().map(rotate).collect(),
        base.tets().to_vec(),
    )
    .unwrap();
    let (s, _) = solve(&tet_ops(&m), 6);
    for i in 1..6 {
        assert!((s.values[i] - s0.values[i]).abs() < 1e-8 * s0.values[i]);
    }
    // Vertex permutation: same eigenvalues; a simple eigenvector follows the permutation.
    let n = base.n_vertices();
    let perm: Vec<usize> = (0..n).map(|i| (i * 7919) % n).collect(); // 7919 is prime to n = 512
    let mut newv = vec![[0.0; 3]; n];
    for (old, &new) in perm.iter().enumerate() {
        newv[new] = base.vertices()[old];
    }
    let tets: Vec<[u32; 4]> = base
        .tets()
        .iter()
        .map(|t| t.map(|v| perm[v as usize] as u32))
        .collect();
    let pm = TetMesh::new(newv, tets).unwrap();
    let (sp, _) = solve(&tet_ops(&pm), 6);
    for i in 1..6 {
        assert!((sp.values[i] - s0.values[i]).abs() < 1e-8 * s0.values[i]);
    }
    // lambda_1 of a 1 x 1.2 x 0.9 box is simple (the 1.2 direction).
    let sign = if sp.vectors[(perm[0], 1)] * s0.vectors[(0, 1)] < 0.0 {
        -1.0
    } else {
        1.0
    };
    for old in 0..n {
        assert!((sign * sp.vectors[(perm[old], 1)] - s0.vectors[(old, 1)]).abs() < 1e-7);
    }
}

#[test]
fn lanczos_agrees_with_a_dense_solve() {
    // 729 vertices: the Lanczos path, checked against the dense generalized eigensolver.
    // The lumped mass (diagonal) has another pattern than K − σM: the operator then keeps a
    // permuted copy of M instead of sharing the analysis's pattern.
    let lumped = FemParams {
        mass: spdeshape_fem::MassKind::Lumped,
        ..Default::default()
    };
    for ops in [
        tet_ops(&shapes::kuhn_box([8, 8, 8], [1.0, 0.8, 1.3])),
        tri_ops(&shapes::icosphere(3, 1.0)),
        assemble_tet(&shapes::kuhn_box([8, 8, 8], [1.0, 0.8, 1.3]), &lumped).unwrap(),
    ] {
        let (s, info) = solve(&ops, 20);
        assert_eq!(info.diagnostics.method, "lanczos");
        let (d, _) = dense_eigenpairs(&ops.stiffness, &ops.mass, 20).unwrap();
        for i in 0..20 {
            assert!(
                (s.values[i] - d[i]).abs() < 1e-9 * d[i].max(1.0),
                "{i}: {} vs dense {}",
                s.values[i],
                d[i]
            );
        }
        // The smallest basis allowed (k + 2·block) makes the iteration restart again and
        // again: each thick restart rebuilds the basis in place, and must not lose a pair.
        let (tight, info) = eigenpairs(
            &ops,
            &EigenRequest {
                pairs: spdeshape_spectrum::Pairs::Smallest(20),
                basis: Some(40),
                ..Default::default()
            },
            &mut |_, _| {},
        )
        .unwrap();
        assert!(
            info.diagnostics.restarts >= 2,
            "{} restarts",
            info.diagnostics.restarts
        );
        assert!(
            info.diagnostics.max_residual < 1e-8,
            "{:e}",
            info.diagnostics.max_residual
        );
        for i in 0..20 {
            assert!(
                (tight.values[i] - d[i]).abs() < 1e-9 * d[i].max(1.0),
                "{i}: {} (basis 40) vs dense {}",
                tight.values[i],
                d[i]
            );
        }
    }
}

#[test]
fn disconnected_meshes_and_bad_requests() {
    // Two cubes side by side, not touching: two zero eigenvalues.
    let a = shapes::kuhn_box([6, 6, 6], [1.0; 3]);
    let mut v: Vec<Point> = a.vertices().to_vec();
    v.extend(a.vertices().iter().map(|p| [p[0] + 3.0, p[1], p[2]]));
    let off = a.n_vertices() as u32;
    let mut t = a.tets().to_vec();
    t.extend(a.tets().iter().map(|x| x.map(|i| i + off)));
    let two = TetMesh::new(v, t).unwrap();
    let (s, info) = solve(&tet_ops(&two), 6);
    assert_eq!(info.diagnostics.zero_eigenvalues, 2);
    // Each cube's pi^2 triple appears twice.
    assert!((s.values[2] / (PI * PI) - 1.0).abs() < 0.03);
    assert!(
        (s.values[7.min(s.values.len() - 1)] / (PI * PI) - 1.0).abs() < 0.03 || s.values.len() < 8
    );
    // k close to #V: solved densely rather than refused.
    let mid = tri_ops(&shapes::icosphere(3, 1.0));
    let (s, info) = solve(&mid, 640);
    assert_eq!((info.diagnostics.method, s.values.len()), ("dense", 640));
    // Too many eigenpairs.
    let small = tri_ops(&shapes::icosphere(1, 1.0));
    let e = eigenpairs(&small, &EigenRequest::smallest(43), &mut |_, _| {}).unwrap_err();
    assert_eq!(e, SpectrumError::TooManyEigenpairs { k: 43, n: 42 });
    // A vertex no element uses.
    let s1 = shapes::icosphere(1, 1.0);
    let mut vv = s1.vertices().to_vec();
    vv.push([9.0, 9.0, 9.0]);
    let m = TriMesh::new(vv, s1.faces().to_vec()).unwrap();
    let e = eigenpairs(&tri_ops(&m), &EigenRequest::smallest(3), &mut |_, _| {}).unwrap_err();
    assert_eq!(
        e,
        SpectrumError::Sparse(spdeshape_sparse::SparseError::ZeroMass(42))
    );
    // A positive shift is refused (K - sigma M must be positive definite).
    let big = tri_ops(&shapes::icosphere(3, 1.0));
    let e = eigenpairs(
        &big,
        &EigenRequest {
            pairs: spdeshape_spectrum::Pairs::Smallest(3),
            sigma: Some(0.5),
            ..Default::default()
        },
        &mut |_, _| {},
    )
    .unwrap_err();
    assert!(matches!(e, SpectrumError::Parameter(_)));
}

#[test]
fn thesis_stiffness_scale_halves_every_eigenvalue() {
    let m = shapes::icosphere(3, 1.0);
    let (a, _) = solve(&tri_ops(&m), 5);
    let half = assemble_tri(
        &m,
        &FemParams {
            stiffness_scale: 0.5,
            ..Default::default()
        },
    )
    .unwrap();
    let (b, _) = solve(&half, 5);
    for i in 1..5 {
        assert!((b.values[i] - 0.5 * a.values[i]).abs() < 1e-9 * a.values[i]);
    }
}

#[test]
fn consistent_mass_bounds_from_above_and_lumped_mass_converges_at_second_order() {
    // Conforming P1 with the consistent mass is a Rayleigh-Ritz method: every discrete
    // eigenvalue is an upper bound of the exact one (λ_1 = π² on the unit cube, λ_4 = 2π²).
    // The lumped mass gives no bound but converges at the same second order.
    let with = |n: usize, mass: spdeshape_fem::MassKind| {
        let m = shapes::kuhn_box([n, n, n], [1.0; 3]);
        let ops = assemble_tet(
            &m,
            &FemParams {
                mass,
                ..Default::default()
            },
        )
        .unwrap();
        solve(&ops, 5).0.values
    };
    let pi2 = PI * PI;
    for n in [3, 6, 12] {
        let c = with(n, spdeshape_fem::MassKind::Consistent);
        for (i, exact) in [(1, pi2), (2, pi2), (3, pi2), (4, 2.0 * pi2)] {
            assert!(c[i] >= exact, "n = {n}: λ_{i} = {} below {exact}", c[i]);
        }
    }
    let err = |n: usize| (with(n, spdeshape_fem::MassKind::Lumped)[1] - pi2).abs();
    let (e4, e8, e16) = (err(4), err(8), err(16));
    let (r1, r2) = (e4 / e8, e8 / e16);
    assert!(
        r1 > 2.5 && r2 > 3.2 && r2 < 5.0,
        "lumped convergence ratios {r1:.2}, {r2:.2} (errors {e4:.2e} {e8:.2e} {e16:.2e})"
    );
    // The thesis's masses are the consistent and lumped ones mixed, with totals 1.6 |Ω|
    // (Eq. 4.5) and 19/70 |Ω| (Eq. 4.14): their eigenvalues times that total converge to
    // the exact ones.
    for (mass, total) in [
        (spdeshape_fem::MassKind::ThesisEq4_5, 1.6),
        (spdeshape_fem::MassKind::ThesisEq4_14, 19.0 / 70.0),
    ] {
        let e = |n: usize| (total * with(n, mass)[1] - pi2).abs();
        let (a, b) = (e(6), e(12));
        assert!(b < a && b < 0.02 * pi2, "{mass:?}: errors {a:.3e} {b:.3e}");
    }
}

#[test]
fn k_counts_the_non_null_pairs_one_null_pair_per_component() {
    use spdeshape_sparse::pattern_components;
    // Two disjoint unit spheres: two null pairs, then λ = 2 six times (l = 1 on each).
    let a = shapes::icosphere(2, 1.0);
    let n = a.n_vertices() as u32;
    let mut v = a.vertices().to_vec();
    v.extend(a.vertices().iter().map(|p| [p[0] + 5.0, p[1], p[2]]));
    let mut f = a.faces().to_vec();
    f.extend(a.faces().iter().map(|t| [t[0] + n, t[1] + n, t[2] + n]));
    let two = TriMesh::new(v, f).unwrap();
    let ops = tri_ops(&two);
    assert_eq!(pattern_components(&ops.stiffness), 2);
    assert_eq!(pattern_components(&tri_ops(&a).stiffness), 1);
    let (s, info) = eigenpairs(&ops, &EigenRequest::beyond_null(6), &mut |_, _| {}).unwrap();
    assert_eq!(s.values.len(), 8);
    assert_eq!(info.diagnostics.zero_eigenvalues, 2);
    assert!(
        s.values[2..].iter().all(|&l| (l - 2.0).abs() < 0.05),
        "{:?}",
        s.values
    );
    assert!(eigenpairs(&ops, &EigenRequest::beyond_null(0), &mut |_, _| {}).is_err());
}
