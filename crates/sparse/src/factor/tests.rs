//! Unit tests of the factorization and its solves.
use super::*;
use crate::products::sym_spmm;

#[test]
fn single_precision_kernels_equal_double_kernels_on_the_same_factor() {
    // The f32 factor widened to f64 and applied by the f64 kernels must give what the
    // mixed kernels give from the f32 values: only the summation order differs.
    let m = spdeshape_mesh::shapes::kuhn_box([14, 15, 16], [1.0, 1.1, 1.2]);
    let ops = spdeshape_fem::assemble_tet(&m, &Default::default()).unwrap();
    let a = crate::combine(&ops.mass, &ops.stiffness, 1.0, 0.01).unwrap();
    let an = Analysis::new(&a).unwrap();
    let single = an
        .factor_many_with(&[&a], Par::Seq, Precision::Single)
        .unwrap()
        .remove(0);
    let Values::Single(v) = &single.values else {
        panic!("single precision stores f32")
    };
    let widened = Factorization {
        perm: single.perm.clone(),
        iperm: single.iperm.clone(),
        symbolic: single.symbolic.clone(),
        values: Values::Double(v.iter().map(|&x| f64::from(x)).collect()),
        plan: single.plan.clone(),
        scratch: Scratch::default(),
        info: single.info.clone(),
    };
    let n = a.nrows();
    let b = Mat::<f64>::from_fn(n, 3, |i, j| ((i * 13 + j * 7) % 17) as f64 - 8.0);
    let (x1, x2) = (single.solve(b.as_ref()), widened.solve(b.as_ref()));
    let scale = x2.norm_max();
    assert!((&x1 - &x2).norm_max() <= 1e-13 * scale);
    // The same with every chain supernode on the wide (two-thread) kernels, which the
    // default threshold reserves for supernodes of 2^20 entries and more.
    if rayon::current_num_threads() >= 2 {
        assert!(single.plan.parallel && !single.plan.chain.is_empty());
    }
    let saved = WIDE_MIN.swap(1, std::sync::atomic::Ordering::Relaxed);
    let (w1, w2) = (single.solve(b.as_ref()), widened.solve(b.as_ref()));
    WIDE_MIN.store(saved, std::sync::atomic::Ordering::Relaxed);
    assert!((&w1 - &x1).norm_max() <= 1e-13 * scale);
    assert!((&w2 - &x2).norm_max() <= 1e-13 * scale);
    // And both solve A x = b to f32 accuracy.
    let mut ax = Mat::<f64>::zeros(n, 3);
    sym_spmm(a.as_ref(), x1.as_ref(), ax.as_mut());
    let res = (&ax - &b).norm_max() / b.norm_max();
    assert!(res < 1e-4 && res > 1e-12, "relative residual {res:e}");
}

#[test]
fn symmetric_product_equals_faers_general_one() {
    // The permuted mass and stiffness matrices of a small tet box, 1, 3 and 8 columns,
    // contiguous and strided (a transposed view) inputs.
    let m = spdeshape_mesh::shapes::kuhn_box([5, 4, 3], [1.0, 0.7, 0.4]);
    let ops = spdeshape_fem::assemble_tet(&m, &Default::default()).unwrap();
    let n = m.n_vertices();
    let perm: Vec<usize> = (0..n).map(|i| (i * 37) % n).collect();
    let mut iperm = vec![0; n];
    for (new, &old) in perm.iter().enumerate() {
        iperm[old] = new;
    }
    assert!(n % 37 != 0);
    for a in [&ops.mass, &ops.stiffness] {
        let a = permute(a, &perm, &iperm);
        for r in [1, 3, 8] {
            let x = Mat::<f64>::from_fn(n, r, |i, j| ((i * 7 + j * 11) % 13) as f64 - 6.0);
            let xt = x.transpose().to_owned();
            for input in [x.as_ref(), xt.transpose()] {
                let mut want = Mat::<f64>::zeros(n, r);
                faer::sparse::linalg::matmul::sparse_dense_matmul(
                    want.as_mut(),
                    Accum::Replace,
                    a.as_ref(),
                    input,
                    1.0,
                    Par::Seq,
                );
                let mut got = Mat::<f64>::zeros(n, r);
                sym_spmm(a.as_ref(), input, got.as_mut());
                let scale = want.norm_max().max(1.0);
                assert!((&got - &want).norm_max() <= 1e-13 * scale);
            }
        }
    }
}

#[test]
fn a_pivot_that_is_not_positive_names_the_vertex_in_the_callers_numbering() {
    use faer::sparse::{SparseColMat, Triplet};
    // diag(2, 3, -1, 4) with a coupling: vertex 2 is where positive definiteness fails,
    // whatever order the factorization eliminates in
    let t = [
        Triplet::new(0, 0, 2.0),
        Triplet::new(1, 1, 3.0),
        Triplet::new(2, 2, -1.0),
        Triplet::new(3, 3, 4.0),
        Triplet::new(0, 1, 0.5),
        Triplet::new(1, 0, 0.5),
    ];
    let a = SparseColMat::<usize, f64>::try_new_from_triplets(4, 4, &t).unwrap();
    let e = crate::Factorization::new(&a, faer::Par::Seq)
        .err()
        .expect("not positive definite");
    assert!(e.is_not_positive_definite());
    match &e {
        crate::SparseError::NonPositivePivot { vertex, single, .. } => {
            assert_eq!((*vertex, *single), (2, false))
        }
        other => panic!("{other:?}"),
    }
    // as the matrix of a submatrix's rows 10..14, named and with a hint
    let named = e
        .renumber(&[10, 11, 12, 13])
        .in_matrix("the test matrix", "check row 12");
    let m = named.to_string();
    assert!(
        m.starts_with("the test matrix is not positive definite"),
        "{m}"
    );
    assert!(
        m.contains("at vertex 12") && m.ends_with("; check row 12"),
        "{m}"
    );
    assert!(
        !m.contains("NonPositivePivot") && !m.contains("sigma"),
        "{m}"
    );
}

#[test]
fn row_major_solves_agree_with_one_column_at_a_time() {
    // Blocks of 4, 8 and 11 columns go through the row-major kernels (8 lanes, the last
    // block padded); one column at a time through faer's column kernels. Both must solve
    // A x = b to rounding, in the two-thread plan and with every chain supernode on the
    // wide kernels.
    let m = spdeshape_mesh::shapes::kuhn_box([9, 8, 7], [1.0, 0.8, 0.6]);
    let ops = spdeshape_fem::assemble_tet(&m, &Default::default()).unwrap();
    let a = crate::combine(&ops.mass, &ops.stiffness, 1.0, 0.01).unwrap();
    let f = Analysis::new(&a)
        .unwrap()
        .factor_many(&[&a], Par::rayon(0))
        .unwrap()
        .remove(0);
    if rayon::current_num_threads() >= 2 {
        assert!(f.plan.parallel && !f.plan.chain.is_empty());
    }
    let n = a.nrows();
    for wide_min in [usize::MAX, 1] {
        let saved = WIDE_MIN.swap(wide_min, std::sync::atomic::Ordering::Relaxed);
        for r in [4, 8, 11] {
            let b = Mat::<f64>::from_fn(n, r, |i, j| ((i * 13 + j * 7) % 17) as f64 - 8.0);
            let x = f.solve(b.as_ref());
            let scale = x.norm_max();
            for j in 0..r {
                let one = f.solve(b.as_ref().subcols(j, 1));
                let d = (0..n)
                    .map(|i| (one[(i, 0)] - x[(i, j)]).abs())
                    .fold(0.0, f64::max);
                assert!(d <= 1e-12 * scale, "column {j} of {r}: {d:e}");
            }
            let mut ax = Mat::<f64>::zeros(n, r);
            sym_spmm(a.as_ref(), x.as_ref(), ax.as_mut());
            let res = (&ax - &b).norm_max() / b.norm_max();
            assert!(res < 1e-12, "relative residual {res:e}");
        }
        WIDE_MIN.store(saved, std::sync::atomic::Ordering::Relaxed);
    }
}

#[test]
fn a_matrix_of_another_pattern_is_refused_even_with_as_many_entries() {
    use faer::sparse::{SparseColMat, Triplet};
    let build = |pairs: &[(usize, usize)], off: f64| {
        let mut t: Vec<Triplet<usize, usize, f64>> =
            (0..4).map(|i| Triplet::new(i, i, 4.0)).collect();
        for &(i, j) in pairs {
            t.push(Triplet::new(i, j, off));
            t.push(Triplet::new(j, i, off));
        }
        SparseColMat::<usize, f64>::try_new_from_triplets(4, 4, &t).unwrap()
    };
    let a = build(&[(0, 1), (2, 3)], 1.0);
    let same = build(&[(0, 1), (2, 3)], -0.5);
    let other = build(&[(0, 2), (1, 3)], 1.0);
    let an = Analysis::new(&a).unwrap();
    assert!(an.has_pattern(&a) && an.has_pattern(&same));
    assert!(!an.has_pattern(&other));
    assert!(an.factor_many(&[&same], Par::Seq).is_ok());
    let e = an.factor_many(&[&other], Par::Seq).err().expect("refused");
    assert!(e.to_string().contains("sparsity pattern"), "{e}");
    assert!(an.inertia(&other, Par::Seq).is_err());
    let (inertia, _) = an.inertia(&same, Par::Seq).unwrap();
    assert_eq!((inertia.negative, inertia.positive), (0, 4));
}
