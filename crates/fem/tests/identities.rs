//! Identities the P1 operators must satisfy (docs/math.md §1 tests a, b, e and more).
use faer::sparse::SparseColMat;
use spdeshape_fem::{assemble_tet, assemble_tri, lumped_laplacian, FemError, FemParams, MassKind};
use spdeshape_mesh::{shapes, Point, TetMesh, TriMesh};

fn matvec(a: &SparseColMat<usize, f64>, x: &[f64]) -> Vec<f64> {
    let s = a.symbolic();
    let mut y = vec![0.0; a.nrows()];
    for j in 0..a.ncols() {
        for p in s.col_ptr()[j]..s.col_ptr()[j + 1] {
            y[s.row_idx()[p]] += a.val()[p] * x[j];
        }
    }
    y
}

fn dense(a: &SparseColMat<usize, f64>) -> Vec<Vec<f64>> {
    let s = a.symbolic();
    let mut d = vec![vec![0.0; a.ncols()]; a.nrows()];
    for j in 0..a.ncols() {
        for p in s.col_ptr()[j]..s.col_ptr()[j + 1] {
            d[s.row_idx()[p]][j] = a.val()[p];
        }
    }
    d
}

use spdeshape_testkit::{rng, Rng};

/// The box with interior vertices jittered (so the test is not about a regular grid).
fn jittered_box() -> TetMesh {
    let b = shapes::kuhn_box([4, 4, 4], [1.0, 1.0, 1.0]);
    let mut rng = rng(3);
    let v: Vec<Point> = b
        .vertices()
        .iter()
        .map(|p| {
            let interior = p.iter().all(|&x| x > 1e-9 && x < 1.0 - 1e-9);
            if interior {
                p.map(|x| x + 0.05 * (rng.random::<f64>() - 0.5))
            } else {
                *p
            }
        })
        .collect();
    TetMesh::new(v, b.tets().to_vec()).unwrap()
}

#[test]
fn symmetric_rows_sum_to_zero_positive_diagonal() {
    let ops = assemble_tet(&jittered_box(), &FemParams::default()).unwrap();
    let k = dense(&ops.stiffness);
    let m = dense(&ops.mass);
    let n = k.len();
    for i in 0..n {
        assert!(k[i][i] > 0.0);
        let row: f64 = k[i].iter().sum();
        assert!(row.abs() < 1e-13 * k[i][i], "row {i} sums to {row}");
        for j in 0..n {
            assert_eq!(k[i][j], k[j][i]);
            assert_eq!(m[i][j], m[j][i]);
        }
    }
    let tri = assemble_tri(&shapes::icosphere(2, 1.0), &FemParams::default()).unwrap();
    let ones = vec![1.0; tri.stiffness.nrows()];
    assert!(matvec(&tri.stiffness, &ones)
        .iter()
        .all(|x| x.abs() < 1e-13));
}

#[test]
fn patch_test_affine_functions_are_harmonic() {
    // (K f)_i = 0 at interior vertices for every affine f (docs/math.md §1 test a).
    let m = jittered_box();
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    let f: Vec<f64> = m
        .vertices()
        .iter()
        .map(|p| 0.3 + 2.0 * p[0] - 1.5 * p[1] + 0.7 * p[2])
        .collect();
    let kf = matvec(&ops.stiffness, &f);
    let boundary = m.topology().boundary.vertices;
    for (i, v) in kf.iter().enumerate() {
        if boundary.binary_search(&(i as u32)).is_err() {
            assert!(v.abs() < 1e-12, "interior vertex {i}: {v}");
        }
    }
    let d = shapes::disk(6, 1.0);
    let ops = assemble_tri(&d, &FemParams::default()).unwrap();
    let f: Vec<f64> = d
        .vertices()
        .iter()
        .map(|p| 1.0 - p[0] + 3.0 * p[1])
        .collect();
    let kf = matvec(&ops.stiffness, &f);
    let border: Vec<u32> = d.topology().boundary_loops.concat();
    for (i, v) in kf.iter().enumerate() {
        if !border.contains(&(i as u32)) {
            assert!(v.abs() < 1e-12, "interior vertex {i}: {v}");
        }
    }
}

#[test]
fn total_mass_of_each_variant() {
    // docs/math.md §1 test b and the documented totals of the thesis variants.
    let m = jittered_box();
    let vol = m.total_volume();
    for (kind, factor) in [
        (MassKind::Consistent, 1.0),
        (MassKind::Lumped, 1.0),
        (MassKind::ThesisEq4_5, 1.6),
        (MassKind::ThesisEq4_14, 19.0 / 70.0),
    ] {
        let ops = assemble_tet(
            &m,
            &FemParams {
                mass: kind,
                ..Default::default()
            },
        )
        .unwrap();
        let total: f64 = ops.mass.val().iter().sum();
        assert!(
            (total - factor * vol).abs() < 1e-13,
            "{kind:?}: {total} vs {}",
            factor * vol
        );
    }
    let s = shapes::icosphere(2, 1.0);
    for kind in [MassKind::Consistent, MassKind::Lumped] {
        let ops = assemble_tri(
            &s,
            &FemParams {
                mass: kind,
                ..Default::default()
            },
        )
        .unwrap();
        let total: f64 = ops.mass.val().iter().sum();
        assert!((total - s.total_area()).abs() < 1e-12);
    }
    let e = assemble_tri(
        &s,
        &FemParams {
            mass: MassKind::ThesisEq4_14,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(matches!(e, FemError::TetOnlyMass("thesis-eq4.14")));
}

#[test]
fn tet_stiffness_is_the_cotangent_of_the_opposite_dihedral_angle() {
    // K_ij = -(1/6) l_kl cot(theta_kl) for random tets (docs/math.md §1), against an independent
    // computation of the dihedral angle from face normals.
    let mut rng = rng(11);
    for _ in 0..50 {
        let v: Vec<Point> = (0..4)
            .map(|_| {
                [
                    rng.random::<f64>(),
                    rng.random::<f64>(),
                    rng.random::<f64>(),
                ]
            })
            .collect();
        let m = TetMesh::new(v.clone(), vec![[0, 1, 2, 3]]).unwrap();
        let ops = assemble_tet(&m, &FemParams::default()).unwrap();
        let k = dense(&ops.stiffness);
        for i in 0..4 {
            for j in i + 1..4 {
                let others: Vec<usize> = (0..4).filter(|&x| x != i && x != j).collect();
                let (a, b) = (others[0], others[1]);
                let e = sub(v[b], v[a]);
                // Components of (x_i - x_a) and (x_j - x_a) orthogonal to the edge ab.
                let perp = |p: Point| {
                    let d = sub(p, v[a]);
                    let t = dot(d, e) / dot(e, e);
                    [d[0] - t * e[0], d[1] - t * e[1], d[2] - t * e[2]]
                };
                let (pi, pj) = (perp(v[i]), perp(v[j]));
                let cos = dot(pi, pj) / (dot(pi, pi) * dot(pj, pj)).sqrt();
                let theta = cos.clamp(-1.0, 1.0).acos();
                let want = -dot(e, e).sqrt() / (6.0 * theta.tan());
                assert!(
                    (k[i][j] - want).abs() < 1e-9 * want.abs().max(1.0),
                    "{} vs {want}",
                    k[i][j]
                );
            }
        }
    }
}

fn sub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[test]
fn triangle_cotangent_equals_gradient_inner_product() {
    // docs/math.md §1 test e: -½ cot γ_k = A ∇λ_i·∇λ_j, with gradients from the 2-D Jacobian.
    let mut rng = rng(5);
    for _ in 0..50 {
        let v: Vec<Point> = (0..3)
            .map(|_| {
                [
                    rng.random::<f64>(),
                    rng.random::<f64>(),
                    rng.random::<f64>(),
                ]
            })
            .collect();
        let m = TriMesh::new(v.clone(), vec![[0, 1, 2]]).unwrap();
        let k = dense(&assemble_tri(&m, &FemParams::default()).unwrap().stiffness);
        // Gradients of barycentric coordinates in the plane: ∇λ_i = n × e_i / (2A).
        let n = {
            let (a, b) = (sub(v[1], v[0]), sub(v[2], v[0]));
            [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ]
        };
        let twice = dot(n, n).sqrt();
        let g = |i: usize| {
            let e = sub(v[(i + 2) % 3], v[(i + 1) % 3]); // edge opposite i
            let c = [
                n[1] * e[2] - n[2] * e[1],
                n[2] * e[0] - n[0] * e[2],
                n[0] * e[1] - n[1] * e[0],
            ];
            c.map(|x| x / (twice * twice))
        };
        for i in 0..3 {
            for j in 0..3 {
                let want = 0.5 * twice * dot(g(i), g(j));
                assert!(
                    (k[i][j] - want).abs() < 1e-10 * want.abs().max(1.0),
                    "({i},{j}) {} vs {want}",
                    k[i][j]
                );
            }
        }
    }
}

#[test]
fn scaling_laws() {
    // K -> beta^(d-2) K, M -> beta^d M.
    let m = jittered_box();
    let beta = 2.5;
    let scaled = TetMesh::new(
        m.vertices().iter().map(|p| p.map(|x| beta * x)).collect(),
        m.tets().to_vec(),
    )
    .unwrap();
    let (a, b) = (
        assemble_tet(&m, &FemParams::default()).unwrap(),
        assemble_tet(&scaled, &FemParams::default()).unwrap(),
    );
    for (x, y) in a.stiffness.val().iter().zip(b.stiffness.val()) {
        assert!((x * beta - y).abs() < 1e-12 * y.abs().max(1.0));
    }
    for (x, y) in a.mass.val().iter().zip(b.mass.val()) {
        assert!((x * beta.powi(3) - y).abs() < 1e-12 * y.abs().max(1e-3));
    }
    let s = shapes::icosphere(2, 1.0);
    let s2 = TriMesh::new(
        s.vertices().iter().map(|p| p.map(|x| beta * x)).collect(),
        s.faces().to_vec(),
    )
    .unwrap();
    let (a, b) = (
        assemble_tri(&s, &FemParams::default()).unwrap(),
        assemble_tri(&s2, &FemParams::default()).unwrap(),
    );
    for (x, y) in a.stiffness.val().iter().zip(b.stiffness.val()) {
        assert!(
            (x - y).abs() < 1e-12 * y.abs().max(1.0),
            "surface stiffness is scale invariant"
        );
    }
}

#[test]
fn thesis_stiffness_scale_and_lumped_operator() {
    let m = jittered_box();
    let a = assemble_tet(&m, &FemParams::default()).unwrap();
    let half = assemble_tet(
        &m,
        &FemParams {
            stiffness_scale: 0.5,
            mass: MassKind::Lumped,
            ..Default::default()
        },
    )
    .unwrap();
    for (x, y) in a.stiffness.val().iter().zip(half.stiffness.val()) {
        assert_eq!(0.5 * x, *y);
    }
    // D⁻¹K with D = lumped mass: rows sum to zero and entry (i,j) = K_ij / D_ii.
    let l = lumped_laplacian(&half);
    let ones = vec![1.0; l.nrows()];
    assert!(matvec(&l, &ones).iter().all(|x| x.abs() < 1e-10));
    let (kd, md, ld) = (dense(&half.stiffness), dense(&half.mass), dense(&l));
    assert!((ld[5][5] - kd[5][5] / md[5][5]).abs() < 1e-12 * ld[5][5].abs());
}

#[test]
fn degenerate_elements_are_counted_not_hidden() {
    let v = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 0.0],
    ];
    // Tet 1 is flat (all four corners in z = 0).
    let m = TetMesh::new(v, vec![[0, 1, 2, 3], [0, 1, 2, 4]]).unwrap();
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    assert_eq!(ops.info.degenerate_elements, 1);
    assert_eq!(ops.info.first_degenerate, vec![1]);
    assert!(ops.stiffness.val().iter().all(|x| x.is_finite()));
    assert!((ops.info.measure - 1.0 / 6.0).abs() < 1e-15);
}
