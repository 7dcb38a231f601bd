//! Scale robustness: the eigensolver works in normalised units, so a mesh scaled by any
//! power of ten from 1e-6 to 1e6 gives the same relative results (`λ s²` and `φ s^(d/2)`
//! unchanged), and a mesh whose components differ in size by 1e4 gives each component's
//! spectrum as if it were alone, merged exactly.
use spdeshape_fem::{assemble_tet, assemble_tri, FemOperators, FemParams};
use spdeshape_mesh::{shapes, Point, TetMesh, TriMesh};
use spdeshape_spectrum::{dense_eigenpairs, eigenpairs, EigenRequest, Spectrum};

fn tri_ops(m: &TriMesh) -> FemOperators {
    assemble_tri(m, &FemParams::default()).unwrap()
}

fn solve(ops: &FemOperators, k: usize) -> (Spectrum, spdeshape_spectrum::EigenReport) {
    eigenpairs(ops, &EigenRequest::beyond_null(k), &mut |_, _| {}).unwrap()
}

fn scale(v: &[Point], s: f64) -> Vec<Point> {
    v.iter().map(|p| p.map(|x| x * s)).collect()
}

/// Two meshes side by side as one: `b`'s vertices after `a`'s, shifted by `dx`.
fn union(a: &TriMesh, b: &TriMesh, dx: f64) -> TriMesh {
    let n = a.n_vertices() as u32;
    let mut v = a.vertices().to_vec();
    v.extend(b.vertices().iter().map(|p| [p[0] + dx, p[1], p[2]]));
    let mut f = a.faces().to_vec();
    f.extend(b.faces().iter().map(|t| t.map(|i| i + n)));
    TriMesh::new(v, f).unwrap()
}

#[test]
fn every_power_of_ten_from_1e_minus_6_to_1e6_gives_the_same_tet_spectrum() {
    // A box with unequal sides: simple eigenvalues, so vectors compare up to sign.
    let unit = shapes::kuhn_box([7, 8, 9], [1.0, 1.3, 1.7]);
    let k = 8;
    let (s0, i0) = solve(&assemble_tet(&unit, &FemParams::default()).unwrap(), k);
    assert!(
        i0.diagnostics.max_residual < 1e-9,
        "{}",
        i0.diagnostics.max_residual
    );
    for e in [-6, -3, 3, 6] {
        let s = 10f64.powi(e);
        let m = TetMesh::new(scale(unit.vertices(), s), unit.tets().to_vec()).unwrap();
        let (sp, info) = solve(&assemble_tet(&m, &FemParams::default()).unwrap(), k);
        assert!(
            info.diagnostics.max_residual < 1e-9,
            "scale {s:e}: {}",
            info.diagnostics.max_residual
        );
        assert_eq!(info.diagnostics.zero_eigenvalues, 1, "scale {s:e}");
        for (i, (&a, &b)) in s0.values.iter().zip(&sp.values).enumerate().skip(1) {
            let rel = (b * s * s - a).abs() / a;
            assert!(
                rel < 1e-9,
                "scale {s:e}, pair {i}: λs² = {} vs {a}",
                b * s * s
            );
        }
        // φ s^(3/2) is the unit mesh's φ, up to sign.
        for j in 1..=k {
            let (x, y) = (s0.vectors.col(j), sp.vectors.col(j));
            let dot: f64 = (0..x.nrows()).map(|i| x[i] * y[i]).sum();
            let sign = dot.signum() * s.powf(1.5);
            let err = (0..x.nrows())
                .map(|i| (x[i] - sign * y[i]).abs())
                .fold(0.0, f64::max);
            let big = (0..x.nrows()).map(|i| x[i].abs()).fold(0.0, f64::max);
            assert!(err < 1e-6 * big, "scale {s:e}, vector {j}: {err:e}");
        }
    }
}

#[test]
fn a_surface_at_every_scale_keeps_its_residuals() {
    let unit = shapes::icosphere(4, 1.0);
    let (s0, _) = solve(&tri_ops(&unit), 10);
    for e in [-6, 6] {
        let s = 10f64.powi(e);
        let m = TriMesh::new(scale(unit.vertices(), s), unit.faces().to_vec()).unwrap();
        let (sp, info) = solve(&tri_ops(&m), 10);
        assert!(
            info.diagnostics.max_residual < 1e-9,
            "scale {s:e}: {}",
            info.diagnostics.max_residual
        );
        for (&a, &b) in s0.values.iter().zip(&sp.values).skip(1) {
            assert!(
                (b * s * s - a).abs() < 1e-9 * a,
                "scale {s:e}: {} vs {a}",
                b * s * s
            );
        }
    }
}

#[test]
fn components_differing_in_size_by_1e4_are_each_solved_at_their_own_scale() {
    let big = shapes::icosphere(4, 1.0);
    let small = shapes::icosphere(3, 1e-4);
    let two = union(&big, &small, 5.0);
    let (alone, _) = solve(&tri_ops(&big), 12);
    let (both, info) = solve(&tri_ops(&two), 12);
    assert_eq!(info.diagnostics.zero_eigenvalues, 2);
    assert!(
        info.diagnostics.max_residual < 1e-9,
        "{}",
        info.diagnostics.max_residual
    );
    // The small sphere's first non-null eigenvalue is ~2e8: all 12 come from the big one,
    // and are its eigenvalues alone.
    for (i, (&a, &b)) in alone.values[1..].iter().zip(&both.values[2..]).enumerate() {
        assert!((a - b).abs() < 1e-10 * a, "pair {i}: {b} vs {a}");
    }
    // Each null vector is constant on one component and zero on the other.
    let n = big.n_vertices();
    for j in 0..2 {
        let v = both.vectors.col(j);
        let on_big = (0..n).any(|i| v[i].abs() > 1e-12 * v.norm_max());
        let on_small = (n..v.nrows()).any(|i| v[i].abs() > 1e-12 * v.norm_max());
        assert!(on_big != on_small, "null vector {j} spans both components");
    }
}

#[test]
fn interleaved_component_spectra_merge_to_the_whole_mesh_spectrum() {
    // Spheres of radius 1 and 0.6: their eigenvalues 2/r², 6/r², ... interleave, so the
    // merge must take from both, in order. The reference is the dense solve of the whole.
    let two = union(&shapes::icosphere(3, 1.0), &shapes::icosphere(2, 0.6), 4.0);
    let ops = tri_ops(&two);
    let (both, info) = solve(&ops, 20);
    assert_eq!(info.diagnostics.zero_eigenvalues, 2);
    let (dense, _) = dense_eigenpairs(&ops.stiffness, &ops.mass, 22).unwrap();
    for (i, (&a, &b)) in dense.iter().zip(&both.values).enumerate().skip(2) {
        assert!((a - b).abs() < 1e-8 * a, "pair {i}: {b} vs dense {a}");
    }
    // Both spheres contribute non-null pairs.
    let n = 642;
    let from_small = (2..22)
        .filter(|&j| (n..two.n_vertices()).any(|i| both.vectors[(i, j)].abs() > 1e-8))
        .count();
    assert!(
        (3..18).contains(&from_small),
        "{from_small} pairs on the small sphere"
    );
}
