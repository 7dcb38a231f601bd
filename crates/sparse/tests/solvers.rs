//! The Dirichlet solver and the shifted (M + tK) solver.
use faer::Mat;
use spdeshape_fem::{assemble_tet, FemParams};
use spdeshape_mesh::shapes;
use spdeshape_sparse::{combine, DirichletSolver, Factorization, SparseError};

/// `a M + b K`, factored.
fn shifted(ops: &spdeshape_fem::FemOperators, a: f64, b: f64, par: faer::Par) -> Factorization {
    Factorization::new(&combine(&ops.mass, &ops.stiffness, a, b).unwrap(), par).unwrap()
}

/// One right-hand side through a factorization.
fn solve(f: &Factorization, r: &[f64]) -> Vec<f64> {
    let x = f.solve(Mat::<f64>::from_fn(r.len(), 1, |i, _| r[i]).as_ref());
    (0..r.len()).map(|i| x[(i, 0)]).collect()
}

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
        Err(SparseError::Shape(_))
    ));
    assert!(matches!(
        DirichletSolver::new(&ops.stiffness, &[0, 0], faer::Par::Seq),
        Err(SparseError::Shape(_))
    ));
    assert!(matches!(
        DirichletSolver::new(&ops.stiffness, &[999], faer::Par::Seq),
        Err(SparseError::Shape(_))
    ));
    let s = DirichletSolver::new(&ops.stiffness, &[0, 1], faer::Par::Seq).unwrap();
    assert!(matches!(s.solve(&[1.0]), Err(SparseError::Shape(_))));
}

#[test]
fn heat_step_factorization() {
    // (M + tK) x = M 1 has the solution x = 1 because K 1 = 0.
    let m = shapes::kuhn_box([6, 6, 6], [1.0; 3]);
    let ops = assemble_tet(&m, &FemParams::default()).unwrap();
    let t = 0.37;
    let s = shifted(&ops, 1.0, t, faer::Par::Seq);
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
    let x = s.solve(rhs.as_ref());
    for i in 0..n {
        assert!((x[(i, 0)] - 1.0).abs() < 1e-12);
    }
    // A random right-hand side: residual of the linear system.
    let r: Vec<f64> = (0..n)
        .map(|i| ((i * 37 % 101) as f64 / 101.0) - 0.5)
        .collect();
    let x = solve(&s, &r);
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
    let mats: Vec<_> = coefs
        .iter()
        .map(|&(a, b)| combine(&ops.mass, &ops.stiffness, a, b).unwrap())
        .collect();
    let refs: Vec<_> = mats.iter().collect();
    let many = pool
        .install(|| Factorization::new_many(&refs, faer::Par::rayon(0)))
        .unwrap();
    assert_eq!(many.len(), 3);
    let n = m.n_vertices();
    let r: Vec<f64> = (0..n)
        .map(|i| ((i * 53 % 97) as f64 / 97.0) - 0.4)
        .collect();
    for (s, &(a, b)) in many.iter().zip(&coefs) {
        let alone = shifted(&ops, a, b, faer::Par::Seq);
        let (x, y) = (solve(s, &r), solve(&alone, &r));
        let scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let diff = x
            .iter()
            .zip(&y)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
        assert!(diff <= 1e-12 * scale, "a = {a}, b = {b}: differ by {diff}");
    }
    // Only the first carries the ordering time; all share nnz(L).
    assert!(many[1].info.ordering_seconds == 0.0);
    assert_eq!(many[0].info.nnz_l, many[2].info.nnz_l);
    assert!(matches!(
        spdeshape_sparse::Factorization::new_many(&[], faer::Par::Seq),
        Err(SparseError::Shape(_))
    ));
}

/// `M_L + tK` (t = h²) and `K + εM_L` of a Kuhn box, lumped mass, as the heat method
/// builds them.
fn heat_and_poisson(cells: usize) -> (spdeshape_fem::FemOperators, f64) {
    let m = shapes::kuhn_box([cells, cells + 1, cells + 2], [1.0, 1.1, 1.2]);
    let ops = assemble_tet(
        &m,
        &FemParams {
            mass: spdeshape_fem::MassKind::Lumped,
            ..Default::default()
        },
    )
    .unwrap();
    let h = 1.0 / cells as f64;
    (ops, h * h)
}

/// Componentwise `max |a_i − b_i| / |b_i|`.
fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            if *y == 0.0 {
                x.abs()
            } else {
                ((x - y) / y).abs()
            }
        })
        .fold(0.0, f64::max)
}

#[test]
fn single_precision_factor_refined_matches_double_to_relative_accuracy_in_the_far_field() {
    use spdeshape_sparse::{combine, Analysis, Precision, RefineParams, RefinedSolver, Refinement};
    let (ops, t) = heat_and_poisson(14);
    let a = combine(&ops.mass, &ops.stiffness, 1.0, t).unwrap();
    let n = a.nrows();
    let an = Analysis::new(&a).unwrap();
    let double = an.factor_many(&[&a], faer::Par::Seq).unwrap().remove(0);
    let single = an
        .factor_many_with(&[&a], faer::Par::Seq, Precision::Single)
        .unwrap()
        .remove(0);
    assert_eq!(single.info.precision, Precision::Single);
    let mut delta = vec![0.0; n];
    delta[0] = 1.0;
    let want = double.solve(faer::MatRef::from_column_major_slice(&delta, n, 1));
    let want = want.col_as_slice(0);
    // The heat step spans many orders of magnitude: relative accuracy is the point.
    let (lo, hi) = want
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(l, h), &x| (l.min(x), h.max(x)));
    assert!(lo > 0.0 && hi / lo > 1e8, "range {lo:e}..{hi:e}");
    // Unrefined, the f32 factor is good to ~1e-5 relative, everywhere.
    let raw = single.solve(faer::MatRef::from_column_major_slice(&delta, n, 1));
    let e_raw = max_rel(raw.col_as_slice(0), want);
    assert!(e_raw < 1e-3 && e_raw > 1e-9, "unrefined error {e_raw:e}");
    let solver = RefinedSolver::new(
        a.clone(),
        single,
        Refinement::Iterative,
        an.clone(),
        RefineParams::default(),
    )
    .unwrap();
    let (x, info) = solver.solve(&delta).unwrap();
    assert!(!info.fell_back && info.backward_error <= 1e-14, "{info:?}");
    assert!(info.solves >= 2 && info.solves <= 5, "{info:?}");
    let e = max_rel(&x, want);
    assert!(e < 1e-12, "refined error {e:e} (unrefined {e_raw:e})");
    assert_eq!(solver.fallbacks(), 0);

    // An unreachable tolerance falls back to a direct f64 solve, once per call.
    let single = an
        .factor_many_with(&[&a], faer::Par::Seq, Precision::Single)
        .unwrap()
        .remove(0);
    let strict = RefinedSolver::new(
        a,
        single,
        Refinement::Iterative,
        an,
        RefineParams {
            tol: 0.0,
            max_solves: 3,
        },
    )
    .unwrap();
    let (x, info) = strict.solve(&delta).unwrap();
    assert!(info.fell_back && info.solves <= 3, "{info:?}");
    assert!(max_rel(&x, want) < 1e-14);
    let _ = strict.solve(&delta).unwrap();
    assert_eq!(strict.fallbacks(), 2);
    assert!(strict.solve(&delta[1..]).is_err());
    let mut bad = delta.clone();
    bad[3] = f64::NAN;
    assert!(strict.solve(&bad).is_err());
}

#[test]
fn deflated_cg_solves_the_poisson_step_with_a_shifted_single_precision_factor() {
    use spdeshape_sparse::{combine, Analysis, Precision, RefineParams, RefinedSolver, Refinement};
    let (ops, _) = heat_and_poisson(12);
    let n = ops.stiffness.nrows();
    let diag = |a: &faer::sparse::SparseColMat<usize, f64>| -> Vec<f64> {
        (0..n)
            .map(|j| {
                let s = a.symbolic();
                (s.col_ptr()[j]..s.col_ptr()[j + 1])
                    .find(|&p| s.row_idx()[p] == j)
                    .map_or(0.0, |p| a.val()[p])
            })
            .collect()
    };
    let (kd, md) = (diag(&ops.stiffness), diag(&ops.mass));
    let ratio = kd.iter().sum::<f64>() / md.iter().sum::<f64>();
    let p = combine(&ops.mass, &ops.stiffness, 1e-10 * ratio, 1.0).unwrap();
    let p32 = combine(&ops.mass, &ops.stiffness, 1e-6 * ratio, 1.0).unwrap();
    let an = Analysis::new(&p).unwrap();
    let exact = an.factor_many(&[&p], faer::Par::Seq).unwrap().remove(0);
    let approx = an
        .factor_many_with(&[&p32], faer::Par::Seq, Precision::Single)
        .unwrap()
        .remove(0);
    // A right-hand side of zero sum, like the heat method's divergence.
    let mut b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 101) as f64 - 50.0).collect();
    let mean = b.iter().sum::<f64>() / n as f64;
    b.iter_mut().for_each(|x| *x -= mean);
    let want = exact.solve(faer::MatRef::from_column_major_slice(&b, n, 1));
    let remove_mean = |x: &[f64]| -> Vec<f64> {
        let m = x.iter().zip(&md).map(|(a, w)| a * w).sum::<f64>() / md.iter().sum::<f64>();
        x.iter().map(|a| a - m).collect()
    };
    let want = remove_mean(want.col_as_slice(0));
    let scale = want.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let solver = RefinedSolver::new(
        p,
        approx,
        Refinement::ConjugateGradient,
        an,
        RefineParams::default(),
    )
    .unwrap()
    .with_deflation(vec![0; n], md.clone())
    .unwrap();
    let (x, info) = solver.solve(&b).unwrap();
    assert!(!info.fell_back && info.backward_error <= 1e-14, "{info:?}");
    assert!(info.solves <= 6, "{info:?}");
    let got = remove_mean(&x);
    let err = got
        .iter()
        .zip(&want)
        .fold(0.0f64, |a, (g, w)| a.max((g - w).abs()));
    assert!(err <= 1e-11 * scale, "error {err:e} of {scale:e}");
}

#[test]
fn graph_orderings_are_checked() {
    use spdeshape_sparse::{combine, Analysis, Ordering};
    let (ops, t) = heat_and_poisson(4);
    let a = combine(&ops.mass, &ops.stiffness, 1.0, t).unwrap();
    let n = a.nrows();
    // The matrix's own off-diagonal graph orders like the matrix.
    let s = a.symbolic();
    let mut offsets = vec![0];
    let mut indices = Vec::new();
    for j in 0..n {
        for &i in &s.row_idx()[s.col_ptr()[j]..s.col_ptr()[j + 1]] {
            if i != j {
                indices.push(i as u32);
            }
        }
        offsets.push(indices.len());
    }
    let o = Ordering::of_graph(&offsets, &indices).unwrap();
    let mut seen = o.perm().to_vec();
    seen.sort_unstable();
    assert_eq!(seen, (0..n).collect::<Vec<_>>());
    assert!(Analysis::with_ordering(&a, o.clone()).is_ok());
    // Bad graphs and orderings are errors, not panics.
    assert!(Ordering::of_graph(&[0, 5], &[1]).is_err());
    assert!(Ordering::of_graph(&[0, 1, 2], &[1, 7]).is_err());
    let two = Ordering::of_graph(&[0, 1, 2], &[1, 0]).unwrap();
    assert!(Analysis::with_ordering(&a, two).is_err());
}

#[test]
fn concurrent_orderings_are_deterministic() {
    // METIS's random generator is process-wide; orderings computed on several threads at
    // once (as the per-vertex geodesic patches do) must still equal a lone one.
    use spdeshape_sparse::Ordering;
    let (ops, _) = heat_and_poisson(13);
    let a = &ops.stiffness;
    let s = a.symbolic();
    let mut offsets = vec![0];
    let mut indices = Vec::new();
    for j in 0..a.nrows() {
        for &i in &s.row_idx()[s.col_ptr()[j]..s.col_ptr()[j + 1]] {
            if i != j {
                indices.push(i as u32);
            }
        }
        offsets.push(indices.len());
    }
    let alone = Ordering::of_graph(&offsets, &indices).unwrap();
    let together: Vec<Ordering> = std::thread::scope(|sc| {
        let hs: Vec<_> = (0..6)
            .map(|_| sc.spawn(|| Ordering::of_graph(&offsets, &indices).unwrap()))
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for o in &together {
        assert_eq!(o.perm(), alone.perm());
    }
}

#[test]
fn factor_many_rejects_another_pattern_of_the_same_size() {
    // The analysis permutes values by a stored map, so a matrix with as many entries but a
    // different pattern must be refused, not factored with the wrong structure.
    use spdeshape_sparse::{combine, Analysis};
    let (ops, t) = heat_and_poisson(4);
    let a = combine(&ops.mass, &ops.stiffness, 1.0, t).unwrap();
    let an = Analysis::new(&a).unwrap();
    assert!(an.factor_many(&[&a], faer::Par::Seq).is_ok());
    let n = a.nrows();
    // The same count of entries, one moved: drop (1, 0)/(0, 1) and add a far pair.
    let s = a.symbolic();
    let mut trip = Vec::new();
    for j in 0..n {
        for p in s.col_ptr()[j]..s.col_ptr()[j + 1] {
            let i = s.row_idx()[p];
            if (i, j) != (1, 0) && (i, j) != (0, 1) {
                trip.push(faer::sparse::Triplet::new(i, j, a.val()[p]));
            }
        }
    }
    let far = n - 1;
    assert!(s.row_idx()[s.col_ptr()[0]..s.col_ptr()[1]].contains(&1));
    assert!(!s.row_idx()[s.col_ptr()[0]..s.col_ptr()[1]].contains(&far));
    trip.push(faer::sparse::Triplet::new(far, 0, -1e-3));
    trip.push(faer::sparse::Triplet::new(0, far, -1e-3));
    let b = faer::sparse::SparseColMat::try_new_from_triplets(n, n, &trip).unwrap();
    assert_eq!(b.val().len(), a.val().len());
    assert!(matches!(
        an.factor_many(&[&b], faer::Par::Seq),
        Err(spdeshape_sparse::SparseError::Shape(_))
    ));
}
