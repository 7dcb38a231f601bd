//! The kernels' formulas pinned on tiny examples whose expected values are written out
//! here from docs/math.md §5-§8 (not from the code): a wrong constant, phase or weight
//! fails these even though it would still give a PSD kernel that agrees with its own
//! dense form.
use std::f64::consts::PI;

use spdeshape_landmarks::kernels::{heat_kernel_map, mgp, neighbour_map, Base, Neighbours, Weight};

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * (1.0 + b.abs()),
        "{what}: {a} against {b}"
    );
}

/// PPD variant A (the authors' code): k_n = √(0.2πn), n = 1..5; phases 0, π/8, π/4,
/// 3π/8, π/2; a sum divided by 4π.
fn ppd_a(r: f64) -> f64 {
    let phases = [0.0, PI / 8.0, PI / 4.0, 3.0 * PI / 8.0, PI / 2.0];
    (1..=5)
        .map(|n| {
            let k = (0.2 * PI * n as f64).sqrt();
            (-k * r).exp() * (k * r + phases[n - 1]).cos()
        })
        .sum::<f64>()
        / (4.0 * PI)
}

#[test]
fn base_functions_follow_their_formulas() {
    // The wavenumbers printed in the method description: 0.793, 1.121, 1.373, 1.585, 1.772.
    for (n, want) in [(1, 0.793), (2, 1.121), (3, 1.373), (4, 1.585), (5, 1.772)] {
        let k: f64 = (0.2 * PI * n as f64).sqrt();
        assert!((k - want).abs() < 5e-4, "k_{n} = {k}");
    }
    for r in [0.0, 0.3, 1.7] {
        close(Base::PpdFiveWaves.eval(r), ppd_a(r), "PPD A");
        // Variant B: ω_n = √(0.2πn), rate √(ω_n/2), phase ω_n t_n with t_n the same five
        // phases, mean over n.
        let phases = [0.0, PI / 8.0, PI / 4.0, 3.0 * PI / 8.0, PI / 2.0];
        let b: f64 = (1..=5)
            .map(|n| {
                let w = (0.2 * PI * n as f64).sqrt();
                let k = (w / 2.0).sqrt();
                (-k * r).exp() * (k * r + w * phases[n - 1]).cos()
            })
            .sum::<f64>()
            / (4.0 * PI * 5.0);
        close(Base::PpdThesis { frequencies: 5 }.eval(r), b, "PPD B");
        // Variant C: cos(k r − α) / (4π max(r, r_min)).
        let rmin = 0.5;
        let c: f64 = (1..=5)
            .map(|n| {
                let k = (0.2 * PI * n as f64).sqrt();
                (-k * r).exp() * (k * r - phases[n - 1]).cos()
            })
            .sum::<f64>()
            / (4.0 * PI * r.max(rmin));
        close(Base::PpdPhysical { r_min: rmin }.eval(r), c, "PPD C");
        // RBF σ² exp(−r²/(2ℓ²)) and Matérn 5/2 σ²(1 + √5 r/ℓ + 5r²/(3ℓ²)) e^{−√5 r/ℓ},
        // σ² = 1.
        let l = 0.8;
        close(
            Base::Rbf { ell: l }.eval(r),
            (-r * r / (2.0 * l * l)).exp(),
            "RBF",
        );
        let s5 = 5f64.sqrt();
        close(
            Base::Matern52 { ell: l }.eval(r),
            (1.0 + s5 * r / l + 5.0 * r * r / (3.0 * l * l)) * (-s5 * r / l).exp(),
            "Matérn 5/2",
        );
        let s3 = 3f64.sqrt();
        close(
            Base::Matern32 { ell: l }.eval(r),
            (1.0 + s3 * r / l) * (-s3 * r / l).exp(),
            "Matérn 3/2",
        );
        // Periodic: exp(cos(k_n r)) summed over the five k_n (ℓ = 1, p = 2π/k_n, up to
        // the factor e).
        let p: f64 = (1..=5)
            .map(|n| ((0.2 * PI * n as f64).sqrt() * r).cos().exp())
            .sum();
        close(Base::Periodic.eval(r), p, "periodic");
        // Spectral mixture: Q = 5, w_q = 1/Q, μ_q = q/(Q r̄), v_q = 1/(2π r̄)².
        let rb = 0.6;
        let sm: f64 = (1..=5)
            .map(|q| {
                let mu = q as f64 / (5.0 * rb);
                let v = 1.0 / (2.0 * PI * rb).powi(2);
                0.2 * (-2.0 * PI * PI * r * r * v).exp() * (2.0 * PI * r * mu).cos()
            })
            .sum();
        close(
            Base::SpectralMixture { r_bar: rb }.eval(r),
            sm,
            "spectral mixture",
        );
    }
}

/// Four points on a line at 0, 1, 2.5, 4 with one neighbour each: 0 → 1, 1 → 0, 2 → 1
/// (1.5, tied with 3 and won by the lower index), 3 → 2. Union graph:
/// {1}, {0, 2}, {1, 3}, {2}.
fn line() -> (Vec<[f64; 3]>, Neighbours) {
    let pts = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [2.5, 0.0, 0.0],
        [4.0, 0.0, 0.0],
    ];
    let nb = Neighbours::knn(&pts, 1).unwrap();
    (pts, nb)
}

use spdeshape_landmarks::dense as dense_of;

/// `A diag(w) B` for small dense matrices.
fn adb(a: &[Vec<f64>], w: &[f64], b: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = a.len();
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| (0..w.len()).map(|m| a[i][m] * w[m] * b[m][j]).sum())
                .collect()
        })
        .collect()
}

#[test]
fn twt_is_t_w_t_on_the_union_graph_with_absolute_row_sums() {
    let (_, nb) = line();
    assert_eq!(
        nb.directed.iter().map(|l| l[0].0).collect::<Vec<_>>(),
        [1, 0, 1, 2]
    );
    let f = ppd_a;
    let mut t = vec![vec![0.0; 4]; 4];
    for (i, j, r) in [(0, 1, 1.0), (1, 2, 1.5), (2, 3, 1.5)] {
        t[i][j] = f(r);
        t[j][i] = f(r);
    }
    let w: Vec<f64> = t.iter().map(|r| r.iter().map(|x| x.abs()).sum()).collect();
    let want = adb(&t, &w, &t);
    let k = neighbour_map(&nb, &Base::PpdFiveWaves, Weight::AbsRowSum).unwrap();
    let got = dense_of(&k);
    for i in 0..4 {
        for j in 0..4 {
            close(got[i][j], want[i][j], &format!("K[{i}][{j}]"));
        }
    }
    // The code's signed mean: W_v = mean of v's own directed row (one entry here).
    let w2: Vec<f64> = [1.0, 1.0, 1.5, 1.5].iter().map(|&r| f(r)).collect();
    let want = adb(&t, &w2, &t);
    let got = dense_of(&neighbour_map(&nb, &Base::PpdFiveWaves, Weight::SignedMean).unwrap());
    for i in 0..4 {
        for j in 0..4 {
            close(got[i][j], want[i][j], &format!("signed K[{i}][{j}]"));
        }
    }
}

#[test]
fn gao_kernel_is_phi_omega_phi_with_the_symmetrized_heat_map() {
    let (pts, nb) = line();
    let eps = 0.7;
    // Φ_ij = exp(−r²/ε) on j ∈ KNN(i) ∪ {i}, then (Φ + Φᵀ)/2.
    let mut phi = vec![vec![0.0; 4]; 4];
    for i in 0..4 {
        phi[i][i] = 1.0;
    }
    for (i, j) in [(0, 1), (1, 0), (2, 1), (3, 2)] {
        let r: f64 = (pts[i][0] - pts[j][0]).abs();
        phi[i][j] += 0.5 * (-r * r / eps).exp();
        phi[j][i] += 0.5 * (-r * r / eps).exp();
    }
    let omega = vec![0.5, 1.0, 2.0, 0.25];
    let want = adb(&phi, &omega, &phi);
    let got = dense_of(&heat_kernel_map(&nb, &pts, eps, omega).unwrap());
    for i in 0..4 {
        for j in 0..4 {
            close(got[i][j], want[i][j], &format!("K[{i}][{j}]"));
        }
    }
}

#[test]
fn mgp_centres_each_row_of_s_over_its_support() {
    // S on a 4-vertex graph (rows = supports), H = diag(hfe): K = S_wᵀ H S_w, S_w the rows
    // minus their mean over the support only (zeros off the support stay zero).
    let s: Vec<Vec<(u32, f64)>> = vec![
        vec![(1, 2.0), (2, 4.0)],
        vec![(0, 2.0), (3, 1.0)],
        vec![(0, 4.0)],
        vec![(1, 1.0), (2, 3.0)],
    ];
    let hfe = [0.3, 1.0, 2.0, 0.5];
    let sw = [
        [0.0, -1.0, 1.0, 0.0],
        [0.5, 0.0, 0.0, -0.5],
        [0.0, 0.0, 0.0, 0.0],
        [0.0, -1.0, 1.0, 0.0],
    ];
    let got = dense_of(&mgp(&s, &hfe).unwrap());
    for a in 0..4 {
        for b in 0..4 {
            let want: f64 = (0..4).map(|i| sw[i][a] * hfe[i] * sw[i][b]).sum();
            close(got[a][b], want, &format!("K[{a}][{b}]"));
        }
    }
    // K·1 = 0: centred rows sum to zero.
    for (a, row) in got.iter().enumerate() {
        close(row.iter().sum::<f64>(), 0.0, &format!("row {a} sum"));
    }
}

#[test]
fn surface_variation_is_zero_on_a_plane_and_a_third_for_isotropic_scatter() {
    use spdeshape_landmarks::kernels::surface_variation;
    // A tilted plane: every neighbourhood is flat.
    let plane: Vec<[f64; 3]> = (0..100)
        .map(|i| {
            let (x, y) = ((i % 10) as f64, (i / 10) as f64 * 1.3);
            [x, y, 0.5 * x - 0.2 * y]
        })
        .collect();
    let c = surface_variation(&plane, 10).unwrap();
    assert!(c.iter().all(|&x| x.abs() < 1e-12), "{c:?}");
    // The 8 corners of a cube around its centre: covariance ∝ I, so λ_min/Σλ = 1/3.
    let mut cube: Vec<[f64; 3]> = vec![[0.0; 3]];
    for i in 0..8 {
        cube.push([
            if i & 1 == 0 { -1.0 } else { 1.0 },
            if i & 2 == 0 { -1.0 } else { 1.0 },
            if i & 4 == 0 { -1.0 } else { 1.0 },
        ]);
    }
    let c = surface_variation(&cube, 8).unwrap();
    assert!((c[0] - 1.0 / 3.0).abs() < 1e-12, "{}", c[0]);
}

#[test]
fn spectral_heat_kernel_is_the_truncated_eigen_expansion() {
    use spdeshape_landmarks::{build_kernel, KernelSpec, Method};
    use spdeshape_mesh::{shapes, MeshRef, ShapeRef};
    let m = shapes::icosphere(2, 1.0);
    let mut spec = KernelSpec::new(Method::HkSpectral);
    spec.hk_eigenpairs = 15;
    let k = build_kernel(ShapeRef::Tri(&m), &spec).unwrap();
    let got = dense_of(k.kernel.as_ref());
    // Independently: the same 16 pairs (1 null + 15), t = 4 ln 10 / λ_15.
    let ops =
        spdeshape_fem::assemble(MeshRef::Tri(&m), &spdeshape_fem::FemParams::default()).unwrap();
    let (s, _) = spdeshape_spectrum::eigenpairs(
        &ops,
        &spdeshape_spectrum::EigenRequest::smallest(16),
        &mut |_, _| {},
    )
    .unwrap();
    let t = 4.0 * 10f64.ln() / s.values[15];
    let n = m.n_vertices();
    for (a, b) in [(0, 0), (0, 5), (7, 40), (100, 100), (3, n - 1)] {
        let want: f64 = (0..16)
            .map(|i| (-s.values[i].max(0.0) * t).exp() * s.vectors[(a, i)] * s.vectors[(b, i)])
            .sum();
        assert!(
            (got[a][b] - want).abs() < 1e-10 * (1.0 + want.abs()),
            "K[{a}][{b}]"
        );
    }
    // A point cloud has no spectrum.
    let pc = spdeshape_mesh::PointCloud::new(m.vertices().to_vec()).unwrap();
    assert!(build_kernel(ShapeRef::Points(&pc), &spec).is_err());
}
