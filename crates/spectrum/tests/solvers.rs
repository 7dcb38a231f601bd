//! The Dirichlet solver and the shifted (M + tK) solver.
use faer::Mat;
use spdeshape_fem::{assemble_tet, FemParams};
use spdeshape_mesh::shapes;
use spdeshape_spectrum::{DirichletSolver, ShiftedSolver, SpectrumError};

#[test]
fn dirichlet_reproduces_linear_functions_for_many_right_hand_sides() {
    // Harmonic extension of boundary values of an affine function is that function
    // (linear P1 elements reproduce it exactly), for three functions in one solve.
    let m = shapes::kuhn_box([8, 7, 6], [1.0, 1.0, 1.0]);
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    let b: Vec<usize> = m
        .topology()
        .boundary
        .vertices
        .iter()
        .map(|&v| v as usize)
        .collect();
    let solver = DirichletSolver::new(&ops.stiffness, &b, faer::Par::Seq).unwrap();
    let f = |p: &[f64; 3], c: usize| match c {
        0 => 1.0 + p[0],
        1 => 2.0 * p[1] - p[2],
        _ => 0.5 * p[0] + 0.25 * p[1] + 3.0 * p[2] - 7.0,
    };
    let vals = Mat::<f64>::from_fn(b.len(), 3, |i, c| f(&m.vertices()[b[i]], c));
    let x = solver.solve_many(vals.as_ref()).unwrap();
    for (v, p) in m.vertices().iter().enumerate() {
        for c in 0..3 {
            assert!(
                (x[(v, c)] - f(p, c)).abs() < 1e-10,
                "vertex {v} function {c}"
            );
        }
    }
    // The single-column form and the heat boundary problem of the slab: pial (z = 1) hot,
    // white (z = 0) cold, sides free would need a natural condition; here all fixed.
    let one: Vec<f64> = b.iter().map(|&v| m.vertices()[v][2]).collect();
    let h = solver.solve(&one).unwrap();
    for (v, p) in m.vertices().iter().enumerate() {
        assert!((h[v] - p[2]).abs() < 1e-10);
    }
}

#[test]
fn dirichlet_with_natural_sides_solves_the_slab_exactly() {
    // Fix z = 0 to 0 and z = 1 to 1 only; the sides are free (natural boundary): h = z.
    let m = shapes::kuhn_box([5, 5, 10], [1.0, 1.0, 1.0]);
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    let fixed: Vec<usize> = (0..m.n_vertices())
        .filter(|&v| m.vertices()[v][2] == 0.0 || m.vertices()[v][2] == 1.0)
        .collect();
    let s = DirichletSolver::new(&ops.stiffness, &fixed, faer::Par::Seq).unwrap();
    let vals: Vec<f64> = fixed.iter().map(|&v| m.vertices()[v][2]).collect();
    let h = s.solve(&vals).unwrap();
    for (v, p) in m.vertices().iter().enumerate() {
        assert!((h[v] - p[2]).abs() < 1e-10);
    }
}

#[test]
fn dirichlet_errors() {
    let m = shapes::kuhn_box([2, 2, 2], [1.0; 3]);
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    assert!(matches!(
        DirichletSolver::new(&ops.stiffness, &[], faer::Par::Seq),
        Err(SpectrumError::Shape(_))
    ));
    assert!(matches!(
        DirichletSolver::new(&ops.stiffness, &[0, 0], faer::Par::Seq),
        Err(SpectrumError::Shape(_))
    ));
    assert!(matches!(
        DirichletSolver::new(&ops.stiffness, &[999], faer::Par::Seq),
        Err(SpectrumError::Shape(_))
    ));
    let s = DirichletSolver::new(&ops.stiffness, &[0, 1], faer::Par::Seq).unwrap();
    assert!(matches!(s.solve(&[1.0]), Err(SpectrumError::Shape(_))));
}

#[test]
fn shifted_solver_heat_step() {
    // (M + tK) x = M 1 has the solution x = 1 because K 1 = 0.
    let m = shapes::kuhn_box([6, 6, 6], [1.0; 3]);
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    let t = 0.37;
    let s = ShiftedSolver::new(&ops.mass, &ops.stiffness, 1.0, t, faer::Par::Seq).unwrap();
    let n = m.n_vertices();
    let ones = Mat::<f64>::from_fn(n, 1, |_, _| 1.0);
    let mut rhs = Mat::<f64>::zeros(n, 1);
    faer::sparse::linalg::matmul::sparse_dense_matmul(
        rhs.as_mut(),
        faer::Accum::Replace,
        ops.mass.as_ref(),
        ones.as_ref(),
        1.0,
        faer::Par::Seq,
    );
    let x = s.solve_many(rhs.as_ref()).unwrap();
    for i in 0..n {
        assert!((x[(i, 0)] - 1.0).abs() < 1e-12);
    }
    // A random right-hand side: residual of the linear system.
    let r: Vec<f64> = (0..n)
        .map(|i| ((i * 37 % 101) as f64 / 101.0) - 0.5)
        .collect();
    let x = s.solve(&r).unwrap();
    let xm = Mat::<f64>::from_fn(n, 1, |i, _| x[i]);
    let mut y = Mat::<f64>::zeros(n, 1);
    faer::sparse::linalg::matmul::sparse_dense_matmul(
        y.as_mut(),
        faer::Accum::Replace,
        ops.mass.as_ref(),
        xm.as_ref(),
        1.0,
        faer::Par::Seq,
    );
    faer::sparse::linalg::matmul::sparse_dense_matmul(
        y.as_mut(),
        faer::Accum::Add,
        ops.stiffness.as_ref(),
        xm.as_ref(),
        t,
        faer::Par::Seq,
    );
    let err = (0..n).map(|i| (y[(i, 0)] - r[i]).abs()).fold(0.0, f64::max);
    assert!(err < 1e-12, "residual {err}");
    assert!(matches!(
        ShiftedSolver::new(&ops.mass, &ops.stiffness, 0.0, 1.0, faer::Par::Seq),
        Err(SpectrumError::Parameter(_))
    ));
}

#[test]
fn solvers_factored_side_by_side_equal_separate_ones() {
    // One ordering, numeric factorizations in parallel: each solver must give the same
    // solution as one built alone (same ordering, so to rounding of the solve).
    let m = shapes::kuhn_box([7, 6, 5], [1.0, 2.0, 0.5]);
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    let coefs = [(1.0, 0.01), (0.5, 1.0), (2.0, 3.0)];
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let many = pool
        .install(|| ShiftedSolver::new_many(&ops.mass, &ops.stiffness, &coefs, faer::Par::rayon(0)))
        .unwrap();
    assert_eq!(many.len(), 3);
    let n = m.n_vertices();
    let r: Vec<f64> = (0..n)
        .map(|i| ((i * 53 % 97) as f64 / 97.0) - 0.4)
        .collect();
    for (s, &(a, b)) in many.iter().zip(&coefs) {
        let alone = ShiftedSolver::new(&ops.mass, &ops.stiffness, a, b, faer::Par::Seq).unwrap();
        let (x, y) = (s.solve(&r).unwrap(), alone.solve(&r).unwrap());
        let scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let diff = x
            .iter()
            .zip(&y)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
        assert!(diff <= 1e-12 * scale, "a = {a}, b = {b}: differ by {diff}");
    }
    // Only the first carries the ordering time; all share nnz(L).
    assert!(many[1].factor_info().ordering_seconds == 0.0);
    assert_eq!(many[0].factor_info().nnz_l, many[2].factor_info().nnz_l);
    assert!(matches!(
        ShiftedSolver::new_many(
            &ops.mass,
            &ops.stiffness,
            &[(1.0, 1.0), (-1.0, 1.0)],
            faer::Par::Seq
        ),
        Err(SpectrumError::Parameter(_))
    ));
    assert!(matches!(
        spdeshape_spectrum::Factorization::new_many(&[], faer::Par::Seq),
        Err(SpectrumError::Shape(_))
    ));
}
