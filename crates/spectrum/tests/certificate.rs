//! The inertia certificate (docs/math.md §13): Sylvester's law of inertia counts the
//! eigenvalues below a shift from the signs of an `L D Lᵀ` factorization, which catches a
//! Lanczos run that skipped eigenvalues, and the recovery finds them.
use faer::Mat;
use spdeshape_fem::{assemble_tet, FemOperators, FemParams};
use spdeshape_mesh::shapes;
use spdeshape_sparse::{combine, Analysis};
use spdeshape_spectrum::{dense_eigenpairs, eigenpairs, EigenRequest};

fn cube(n: usize) -> FemOperators {
    assemble_tet(&shapes::kuhn_box([n; 3], [1.0; 3]), &FemParams::default()).unwrap()
}

#[test]
fn the_inertia_count_equals_the_number_of_eigenvalues_below_the_shift() {
    // A box with unequal sides (simple eigenvalues), compared with the dense spectrum.
    let ops = assemble_tet(
        &shapes::kuhn_box([5, 6, 7], [1.0, 1.2, 1.45]),
        &FemParams::default(),
    )
    .unwrap();
    let (all, _) = dense_eigenpairs(&ops.stiffness, &ops.mass, ops.stiffness.nrows()).unwrap();
    let shifted = combine(&ops.mass, &ops.stiffness, 1.0, 1.0).unwrap();
    let analysis = Analysis::new(&shifted).unwrap();
    let mut checked = 0;
    for i in [0usize, 1, 2, 5, 17, 60, 150] {
        // Midway between two neighbouring eigenvalues, where the count is unambiguous.
        let shift = 0.5 * (all[i] + all[i + 1]);
        if all[i + 1] - all[i] < 1e-6 * all[i + 1] {
            continue;
        }
        let a = combine(&ops.mass, &ops.stiffness, -shift, 1.0).unwrap();
        let (inertia, _) = analysis.inertia(&a, faer::Par::Seq).unwrap();
        assert_eq!(inertia.negative, i + 1, "below {shift}");
        assert_eq!(inertia.negative + inertia.positive, all.len());
        checked += 1;
    }
    assert!(
        checked >= 5,
        "only {checked} shifts were between distinct eigenvalues"
    );
}

#[test]
fn a_lanczos_pass_that_misses_a_multiple_eigenvalue_is_caught_and_recovered() {
    // The Kuhn cube: 0, then the modes cos πx, cos πy, cos πz near π² (x3), then 2π² (x3).
    let n = 10;
    let ops = cube(n);
    let k = 5;
    let pi2 = std::f64::consts::PI.powi(2);
    let solve = |certify: bool, exclude: Option<Mat<f64>>| {
        let p = EigenRequest {
            pairs: spdeshape_spectrum::Pairs::Smallest(k),
            certify,
            exclude,
            ..Default::default()
        };
        eigenpairs(&ops, &p, &mut |_, _| {}).unwrap()
    };
    // From a random start: 0 and the three modes near π², certified.
    let (good, gi) = solve(true, None);
    assert!(good.values[0].abs() < 1e-9);
    for l in &good.values[1..4] {
        assert!((l / pi2 - 1.0).abs() < 0.05, "{l} against π²");
    }
    let c = &gi.diagnostics.certificates[0];
    assert!(c.holds() && c.recovered == 0, "{c:?}");
    assert!(c.shift > good.values[k - 1] && c.count >= k, "{c:?}");

    // A pass kept away from the π² eigenspace (a start that misses a multiple eigenvalue,
    // made certain): plain Lanczos then reports 0 and 2π² (x3) and the next one, every
    // pair converged, and nothing in its own output shows the gap.
    let hidden = good.vectors.subcols(1, 3).to_owned();
    let (plain, pi) = solve(false, Some(hidden.clone()));
    assert!(pi.diagnostics.certificates.is_empty());
    assert!(
        pi.diagnostics.converged && pi.diagnostics.max_residual < 1e-9,
        "{}",
        pi.diagnostics.max_residual
    );
    assert!(plain.values[1] > 1.5 * pi2, "{:?}", plain.values);

    // Certified: the inertia count below σ' exceeds what the pass computed, the deflated
    // recovery finds the three missed pairs, and the result is the true spectrum.
    let (fixed, fi) = solve(true, Some(hidden));
    let c = &fi.diagnostics.certificates[0];
    assert!(c.holds(), "{c:?}");
    assert_eq!(c.recovered, 3, "{c:?}");
    for (a, b) in fixed.values.iter().zip(&good.values) {
        assert!(
            (a - b).abs() <= 1e-8 * b.abs().max(1.0),
            "{:?} against {:?}",
            fixed.values,
            good.values
        );
    }
    assert!(fi.diagnostics.max_residual < 1e-9 && fi.diagnostics.orthonormality_error < 1e-9);
}
