//! Correspondence through the registered sphere (docs/math.md §11.3): point location,
//! barycentric and nearest resampling, smoothing by the heat equation, on fsaverage5's real
//! sphere and on meshes whose answers are known in closed form.
use std::path::Path;

use spdeshape_cohort::template::{subject_sphere, Location};
use spdeshape_cohort::{Resample, Resampler, SphereLocator, Template};
use spdeshape_mesh::{Point, TriMesh};
use spdeshape_testkit::data;

fn sphere() -> TriMesh {
    spdeshape_pipeline::read_surface(&data("fsaverage5/sphere_left.gii.gz")).unwrap()
}

fn unit(p: &Point) -> Point {
    let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    p.map(|x| x / n)
}

/// fsaverage5's sphere with its vertices in another order (another numbering, the same
/// triangles), and the permutation (`new -> old`).
fn shuffled(s: &TriMesh) -> (TriMesh, Vec<usize>) {
    let n = s.n_vertices();
    // A fixed permutation: i -> (i * 7919) mod n (7919 is prime and does not divide 10242).
    let perm: Vec<usize> = (0..n).map(|i| (i * 7919) % n).collect();
    let mut inv = vec![0; n];
    for (new, &old) in perm.iter().enumerate() {
        inv[old] = new;
    }
    let v: Vec<Point> = perm.iter().map(|&old| s.vertices()[old]).collect();
    let f: Vec<[u32; 3]> = s
        .faces()
        .iter()
        .map(|t| t.map(|x| inv[x as usize] as u32))
        .collect();
    (TriMesh::new(v, f).unwrap(), perm)
}

#[test]
fn a_field_linear_in_the_sphere_coordinates_is_reproduced_to_interpolation_accuracy() {
    let s = sphere();
    let (sub, _) = shuffled(&s);
    let loc = SphereLocator::new(&sub, Path::new("sub.sphere")).unwrap();
    let a = [0.3, -0.7, 0.5];
    let f = |p: &Point| {
        let u = unit(p);
        a[0] * u[0] + a[1] * u[1] + a[2] * u[2]
    };
    let values: Vec<f64> = sub.vertices().iter().map(f).collect();
    // Targets: edge midpoints, triangle centroids and random directions, on the sphere.
    let mut targets: Vec<Point> = Vec::new();
    let mut max_edge: f64 = 0.0;
    for t in s.faces().iter().step_by(7) {
        let [p, q, r] = t.map(|i| unit(&s.vertices()[i as usize]));
        targets.push(unit(&[
            (p[0] + q[0]) / 2.0,
            (p[1] + q[1]) / 2.0,
            (p[2] + q[2]) / 2.0,
        ]));
        targets.push(unit(&[
            (p[0] + q[0] + r[0]) / 3.0,
            (p[1] + q[1] + r[1]) / 3.0,
            (p[2] + q[2] + r[2]) / 3.0,
        ]));
        for (x, y) in [(p, q), (q, r), (r, p)] {
            max_edge = max_edge.max(spdeshape_mesh::vec3::dist(&x, &y));
        }
    }
    let r = Resampler::new(&loc, &targets, Resample::Barycentric);
    assert_eq!(
        r.outside, 0,
        "every direction lies in a triangle of a closed sphere"
    );
    let got = r.apply(&values, Path::new("f")).unwrap();
    // Barycentric interpolation of a linear function is exact on the chord plane; the
    // chord plane lies within h²/8 of the unit sphere (h the longest edge), so the error is
    // at most |a| h² / 8 (plus the triangle's own radial offset, bounded the same way).
    let bound = spdeshape_mesh::vec3::norm(&a) * max_edge * max_edge / 4.0;
    let worst = targets
        .iter()
        .zip(&got)
        .map(|(t, g)| (f(t) - g).abs())
        .fold(0.0f64, f64::max);
    assert!(
        worst <= bound,
        "error {worst:.3e} above the bound {bound:.3e}"
    );
    assert!(
        worst > 0.0,
        "a curved sphere cannot be reproduced exactly by planar triangles"
    );
}

#[test]
fn a_subject_resampled_onto_itself_is_the_identity_and_nearest_agrees() {
    let s = sphere();
    let (sub, perm) = shuffled(&s);
    let loc = SphereLocator::new(&sub, Path::new("sub.sphere")).unwrap();
    let values: Vec<f64> = (0..sub.n_vertices()).map(|i| (i as f64).sin()).collect();
    // Onto its own vertices.
    for how in [Resample::Barycentric, Resample::Nearest] {
        let r = Resampler::new(&loc, sub.vertices(), how);
        let got = r.apply(&values, Path::new("v")).unwrap();
        for (g, v) in got.iter().zip(&values) {
            assert!((g - v).abs() <= 1e-12, "{how:?}: {g} against {v}");
        }
    }
    // Onto the template's numbering (the same sphere): the permutation comes back.
    let r = Resampler::new(&loc, s.vertices(), Resample::Barycentric);
    let got = r.apply(&values, Path::new("v")).unwrap();
    for (old, g) in got.iter().enumerate() {
        let new = perm.iter().position(|&o| o == old).unwrap();
        assert!((g - values[new]).abs() <= 1e-12);
    }
}

#[test]
fn a_point_on_an_edge_or_a_vertex_is_located_with_zero_weights_off_them() {
    let s = sphere();
    let loc = SphereLocator::new(&s, Path::new("s")).unwrap();
    let t = s.faces()[100];
    // The sphere's radius varies a little from vertex to vertex: the locator works on the
    // vertices' directions, so the edge's midpoint is that of their unit vectors.
    let [a, b, _] = t.map(|i| unit(&s.vertices()[i as usize]));
    let mid = [
        (a[0] + b[0]) / 2.0,
        (a[1] + b[1]) / 2.0,
        (a[2] + b[2]) / 2.0,
    ];
    let l: Location = loc.locate(&mid);
    assert!(l.inside);
    let w_of = |v: u32| {
        l.face
            .iter()
            .zip(&l.weights)
            .filter(|(f, _)| **f == v)
            .map(|(_, w)| *w)
            .sum::<f64>()
    };
    assert!(
        (w_of(t[0]) - 0.5).abs() < 1e-9 && (w_of(t[1]) - 0.5).abs() < 1e-9,
        "{l:?}"
    );
    let l = loc.locate(&a);
    assert!(l.inside && (w_of_loc(&l, t[0]) - 1.0).abs() < 1e-9, "{l:?}");
    // A NaN corner of positive weight makes the value NaN; of zero weight it does not.
    let mut v = vec![1.0; s.n_vertices()];
    let r = Resampler::new(&loc, &[mid], Resample::Barycentric);
    v[t[2] as usize] = f64::NAN;
    assert_eq!(r.apply(&v, Path::new("v")).unwrap(), [1.0]);
    v[t[0] as usize] = f64::NAN;
    assert!(r.apply(&v, Path::new("v")).unwrap()[0].is_nan());
}

fn w_of_loc(l: &Location, v: u32) -> f64 {
    l.face
        .iter()
        .zip(&l.weights)
        .filter(|(f, _)| **f == v)
        .map(|(_, w)| *w)
        .sum()
}

#[test]
fn a_hole_in_the_sphere_falls_back_to_the_least_outside_triangle() {
    let s = sphere();
    let hole = s.faces()[5];
    let faces: Vec<[u32; 3]> = s.faces().iter().copied().filter(|f| *f != hole).collect();
    let open = TriMesh::new(s.vertices().to_vec(), faces).unwrap();
    let loc = SphereLocator::new(&open, Path::new("open")).unwrap();
    let [a, b, c] = hole.map(|i| s.vertices()[i as usize]);
    let centroid = [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0);
    let l = loc.locate(&centroid);
    assert!(!l.inside);
    assert!(l.weights.iter().all(|&w| w >= 0.0));
    assert!((l.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    let r = Resampler::new(&loc, &[centroid], Resample::Barycentric);
    assert_eq!(r.outside, 1);
}

#[test]
fn a_sphere_of_another_size_than_its_pial_surface_names_both_files() {
    let e = subject_sphere(
        &data("fsaverage5/sphere_left.gii.gz"),
        Path::new("/subjects/s1/surf/lh.pial"),
        10_000,
    )
    .err()
    .unwrap()
    .to_string();
    assert!(
        e.contains("sphere_left.gii.gz") && e.contains("/subjects/s1/surf/lh.pial"),
        "{e}"
    );
    assert!(e.contains("10242") && e.contains("10000"), "{e}");
    let centre = TriMesh::new(
        vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        vec![[0, 1, 2]],
    )
    .unwrap();
    let e = SphereLocator::new(&centre, Path::new("bad.sphere"))
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("bad.sphere") && e.contains("vertex 0"), "{e}");
}

/// A flat square of side `2 l` mm, spacing `h`, split into right triangles.
fn plane(l: f64, h: f64) -> TriMesh {
    let m = (2.0 * l / h).round() as usize;
    let mut v = Vec::new();
    for j in 0..=m {
        for i in 0..=m {
            v.push([-l + i as f64 * h, -l + j as f64 * h, 0.0]);
        }
    }
    let id = |i: usize, j: usize| (j * (m + 1) + i) as u32;
    let mut f = Vec::new();
    for j in 0..m {
        for i in 0..m {
            f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    TriMesh::new(v, f).unwrap()
}

#[test]
fn smoothing_by_the_heat_equation_is_a_gaussian_of_the_asked_fwhm() {
    let mesh = plane(40.0, 1.0);
    let n = mesh.n_vertices();
    let centre = n / 2;
    assert_eq!(mesh.vertices()[centre], [0.0, 0.0, 0.0]);
    let t = Template {
        sphere_path: "plane".into(),
        sphere: mesh.clone(),
        cortex: vec![true; n],
        surface: mesh.clone(),
        surface_path: "plane".into(),
    };
    let ops = spdeshape_fem::assemble_tri(&mesh, &Default::default()).unwrap();
    let lumped: Vec<f64> = (0..n)
        .map(|j| {
            let cp = ops.mass.symbolic().col_ptr();
            (cp[j]..cp[j + 1]).map(|p| ops.mass.val()[p]).sum()
        })
        .collect();
    // A unit of mass at the centre: u = e_c / m_c.
    let mut cols = vec![vec![0.0; n]];
    cols[0][centre] = 1.0 / lumped[centre];
    let fwhm = 10.0;
    t.smooth(&mut cols, fwhm, 50).unwrap();
    let u = &cols[0];
    let mass: f64 = (0..n).map(|i| lumped[i] * u[i]).sum();
    assert!(
        (mass - 1.0).abs() < 1e-9,
        "the zero-flux heat equation keeps the mass: {mass}"
    );
    // The variance per direction of a Gaussian of that FWHM: σ² = FWHM² / (8 ln 2) = 2t.
    let var_x: f64 = (0..n)
        .map(|i| lumped[i] * u[i] * mesh.vertices()[i][0].powi(2))
        .sum();
    let want = fwhm * fwhm / (8.0 * std::f64::consts::LN_2);
    assert!(
        ((var_x - want) / want).abs() < 0.02,
        "variance {var_x} against {want}"
    );
    // And its width at half maximum along x, from the profile through the centre.
    let m = (n as f64).sqrt() as usize;
    let row: Vec<f64> = (0..m).map(|i| u[(m / 2) * m + i]).collect();
    let peak = row[m / 2];
    let half = (m / 2..m).find(|&i| row[i] < peak / 2.0).unwrap();
    // Linear interpolation of the crossing between half - 1 and half (1 mm spacing).
    let x = (half - 1 - m / 2) as f64 + (row[half - 1] - peak / 2.0) / (row[half - 1] - row[half]);
    // Implicit Euler's kernel is a Matérn one that tends to the Gaussian as the steps grow;
    // at 50 steps its width at half maximum is within 2 % of the Gaussian's.
    assert!(
        (2.0 * x - fwhm).abs() < 0.02 * fwhm,
        "measured FWHM {} mm",
        2.0 * x
    );
    // Outside the cortex nothing moves in, and NaN stays NaN.
    let mut cortex = vec![true; n];
    cortex[0] = false;
    let t2 = Template { cortex, ..t };
    let mut cols = vec![vec![1.0; n]];
    cols[0][5] = f64::NAN;
    t2.smooth(&mut cols, fwhm, 50).unwrap();
    assert!(cols[0][0].is_nan() && cols[0][5].is_nan());
    assert!(cols[0]
        .iter()
        .filter(|x| x.is_finite())
        .all(|x| (x - 1.0).abs() < 1e-9));
}
