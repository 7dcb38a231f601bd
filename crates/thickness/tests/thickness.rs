//! Heat field and thickness against closed forms (concentric spheres, a slab), tHFS and
//! SCC properties.

use faer::Mat;
use spdeshape_mesh::shapes::{kuhn_box, spherical_shell};
use spdeshape_mesh::{vec3, TetMesh};
use spdeshape_thickness::closest::closest_point;
use spdeshape_thickness::thfs::{thfs, vector_form, ThfsParams};
use spdeshape_thickness::trace::{trace_all, Method, Outcome, Score};
use spdeshape_thickness::{heat_field, GrayMatter, Label};

const R1: f64 = 0.5;
const R2: f64 = 1.0;

fn exact_h(r: f64) -> f64 {
    (1.0 / r - 1.0 / R1) / (1.0 / R2 - 1.0 / R1)
}

/// Max heat error at the vertices, and the max relative error of the streamline thickness
/// from both surfaces.
fn shell_errors(level: usize, layers: usize) -> (f64, f64, f64) {
    let mesh = spherical_shell(level, layers, R1, R2);
    let gm = GrayMatter::new(&mesh).unwrap();
    let heat = heat_field(&gm).unwrap();
    let mut eh: f64 = 0.0;
    for (p, &h) in mesh.vertices().iter().zip(&heat.h) {
        eh = eh.max((h - exact_h(vec3::norm(p))).abs());
    }
    let mut et: f64 = 0.0;
    for side in [Label::Pial, Label::White] {
        let tr = trace_all(&gm, &heat, side, Method::Streamline);
        assert_eq!(tr.len(), gm.vertices_of(side).len());
        for t in &tr {
            assert_eq!(t.outcome, Outcome::Ok, "vertex {}", t.start);
            et = et.max((t.length - (R2 - R1)).abs() / (R2 - R1));
            // The end point is on the other sphere.
            let want = if side == Label::Pial { R1 } else { R2 };
            assert!((vec3::norm(&t.end) - want).abs() < 0.01 * want);
        }
    }
    let walk = trace_all(&gm, &heat, Label::Pial, Method::EdgeWalk(Score::Drop));
    let mean_walk = walk.iter().map(|t| t.length).sum::<f64>() / walk.len() as f64;
    (eh, et, mean_walk / (R2 - R1))
}

#[test]
fn concentric_spheres_heat_and_streamline_thickness_converge() {
    let (h_coarse, t_coarse, w_coarse) = shell_errors(3, 4);
    let (h_fine, t_fine, w_fine) = shell_errors(4, 8);
    eprintln!(
        "shell: heat error {h_coarse:.2e} -> {h_fine:.2e}, streamline thickness error {t_coarse:.2e} -> {t_fine:.2e}, edge-walk overestimate x{w_coarse:.3} -> x{w_fine:.3}"
    );
    assert!(h_fine < h_coarse && h_fine < 0.01, "{h_coarse} {h_fine}");
    assert!(t_fine < t_coarse, "{t_coarse} {t_fine}");
    assert!(t_fine < 0.01, "every streamline within 1%: {t_fine}");
    // The edge walk zig-zags: never shorter than the radial distance.
    assert!(w_fine >= 1.0 && w_coarse >= 1.0);
}

#[test]
fn closest_point_baseline_on_spheres() {
    let mesh = spherical_shell(4, 4, R1, R2);
    let gm = GrayMatter::new(&mesh).unwrap();
    for side in [Label::Pial, Label::White] {
        let d = closest_point(&gm, side, 5.0).unwrap();
        for (_, x) in d {
            // The inscribed polyhedra are within the chord sag of the spheres.
            assert!((x - 0.5).abs() < 0.01, "{x}");
        }
    }
    // The cap truncates.
    let d = closest_point(&gm, Label::Pial, 0.25).unwrap();
    assert!(d.iter().all(|&(_, x)| x == 0.25));
}

fn slab() -> TetMesh {
    let mut m = kuhn_box([4, 5, 6], [2.0, 1.5, 1.0]);
    let labels: Vec<f64> = m
        .vertices()
        .iter()
        .map(|p| {
            if p[2] == 0.0 {
                2.0
            } else if p[2] == 1.0 {
                1.0
            } else {
                0.0
            }
        })
        .collect();
    m.point_fields_mut()
        .insert(spdeshape_mesh::Field::scalar("source_surface", labels))
        .unwrap();
    m
}

#[test]
fn slab_thickness_is_exact() {
    let m = slab();
    let gm = GrayMatter::new(&m).unwrap();
    let heat = heat_field(&gm).unwrap();
    for (p, &h) in m.vertices().iter().zip(&heat.h) {
        assert!((h - p[2]).abs() < 1e-12, "P1 reproduces the linear field");
    }
    for g in heat.flux() {
        assert!((g[2] + 1.0).abs() < 1e-10 && g[0].abs() < 1e-10 && g[1].abs() < 1e-10);
    }
    for side in [Label::Pial, Label::White] {
        for t in trace_all(&gm, &heat, side, Method::Streamline) {
            assert_eq!(
                t.outcome,
                Outcome::Ok,
                "{side:?} start {} at {:?}",
                t.start,
                m.vertices()[t.start as usize]
            );
            assert!((t.length - 1.0).abs() < 1e-9, "{}", t.length);
        }
        for score in [Score::Drop, Score::Gradient, Score::Flux] {
            for t in trace_all(&gm, &heat, side, Method::EdgeWalk(score)) {
                assert!(t.length >= 1.0 - 1e-12, "{score:?}");
                assert_ne!(t.outcome, Outcome::Failed, "{score:?}");
            }
        }
    }
    let d = closest_point(&gm, Label::Pial, 5.0).unwrap();
    assert!(d.iter().all(|&(_, x)| (x - 1.0).abs() < 1e-12));
}

#[test]
fn missing_labels_are_a_clear_error() {
    let m = kuhn_box([2, 2, 2], [1.0; 3]);
    let e = GrayMatter::new(&m).err().unwrap().to_string();
    assert!(e.contains("source_surface") && e.contains("gm-mesh"), "{e}");
}

#[test]
fn thfs_is_the_heat_kernel_between_trajectory_ends() {
    let mesh = spherical_shell(2, 3, R1, R2);
    let gm = GrayMatter::new(&mesh).unwrap();
    let heat = heat_field(&gm).unwrap();
    let pairs = trace_all(&gm, &heat, Label::Pial, Method::EdgeWalk(Score::Drop));
    let ops = spdeshape_fem::assemble_tet(&mesh, &Default::default()).unwrap();
    let (spec, _) = spdeshape_spectrum::eigenpairs(
        &ops,
        &spdeshape_spectrum::EigenRequest::smallest(20),
        &mut |_, _| {},
    )
    .unwrap();
    let params = ThfsParams::default();
    let (f, times) = thfs(&spec, &mesh, &pairs, &params).unwrap();
    assert_eq!((f.nrows(), f.ncols()), (pairs.len(), 25));
    let lmax = spec.values[19];
    assert!((times[0] - 2.5 / lmax).abs() < 1e-15 && (times[24] - 25.0 * 2.5 / lmax).abs() < 1e-12);
    // Edge-walk ends are vertices: the kernel is a plain sum over the modes (mode 0,
    // the constant, excluded).
    let end_vertex = |p: &spdeshape_thickness::trace::Trajectory| {
        let tet = mesh.tets()[p.end_tet as usize];
        tet[(0..4).find(|&k| p.end_bary[k] == 1.0).unwrap()] as usize
    };
    for (r, p) in pairs.iter().enumerate().step_by(7) {
        let y = end_vertex(p);
        for (s, &t) in times.iter().enumerate() {
            let want: f64 = (1..20)
                .map(|n| {
                    (-spec.values[n] * t).exp()
                        * spec.vectors[(p.start as usize, n)]
                        * spec.vectors[(y, n)]
                })
                .sum();
            assert!((f[(r, s)] - want).abs() < 1e-12 * (1.0 + want.abs()));
        }
    }
    let v = vector_form(&f, 2).unwrap();
    assert_eq!(v.len(), 50);
    let (a, b) = v.split_at(25);
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let na: f64 = a.iter().map(|x| x * x).sum();
    assert!(dot.abs() < 1e-10 && (na - 1.0).abs() < 1e-10);
    for axis in [a, b] {
        let big = axis
            .iter()
            .copied()
            .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m });
        assert!(big > 0.0, "largest entry positive");
    }
}

#[test]
fn vector_form_recovers_planted_axes() {
    // Rows = c1 u + c2 w with orthonormal u, w and var(c1) > var(c2).
    let p = 25;
    let u: Vec<f64> = (0..p).map(|i| ((i + 1) as f64).sin()).collect();
    let nu = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    let u: Vec<f64> = u.iter().map(|x| x / nu).collect();
    let w0: Vec<f64> = (0..p).map(|i| ((2 * i + 3) as f64).cos()).collect();
    let d: f64 = w0.iter().zip(&u).map(|(a, b)| a * b).sum();
    let w: Vec<f64> = w0.iter().zip(&u).map(|(a, b)| a - d * b).collect();
    let nw = w.iter().map(|x| x * x).sum::<f64>().sqrt();
    let w: Vec<f64> = w.iter().map(|x| x / nw).collect();
    let f = Mat::<f64>::from_fn(200, p, |r, j| {
        let c1 = 3.0 * ((r as f64) * 0.37).sin();
        let c2 = ((r as f64) * 1.91).cos();
        c1 * u[j] + c2 * w[j] + 5.0
    });
    let v = vector_form(&f, 2).unwrap();
    let cos1: f64 = v[..p].iter().zip(&u).map(|(a, b)| a * b).sum();
    let cos2: f64 = v[p..].iter().zip(&w).map(|(a, b)| a * b).sum();
    assert!(cos1.abs() > 0.999 && cos2.abs() > 0.999, "{cos1} {cos2}");
}

#[test]
fn mean_edge_counts_each_edge_once_and_bridging_tets_are_allowed() {
    use spdeshape_thickness::{GrayMatter, Label};
    // The unit cube as 6 Kuhn tets: 12 cube edges (1), 6 face diagonals (√2) and the body
    // diagonal (√3), each once; every tet holds the body diagonal from the white bottom
    // corner to the pial top corner, so all 6 join the two surfaces.
    let m = spdeshape_mesh::shapes::kuhn_box([1, 1, 1], [1.0; 3]);
    let labels: Vec<Label> = m
        .vertices()
        .iter()
        .map(|p| match p[2] {
            0.0 => Label::White,
            _ => Label::Pial,
        })
        .collect();
    let g = GrayMatter::with_labels(&m, labels).unwrap();
    let want = (12.0 + 6.0 * 2f64.sqrt() + 3f64.sqrt()) / 19.0;
    assert!(
        (g.mean_edge - want).abs() < 1e-15,
        "{} against {want}",
        g.mean_edge
    );
    assert_eq!(g.bridging_tets, 6);
}

#[test]
fn the_closest_point_cap_applies_to_the_mean_of_both_directions() {
    use spdeshape_thickness::closest::closest_point_thickness;
    // A wedge: white z = 0, pial z = 1 + x over x ∈ [0, 2]. A white vertex is
    // (1 + x)/√2 from the pial plane (when the foot of the perpendicular lies on it), a
    // pial vertex 1 + x above the white plane. Input vertex (i, j) has a pial and a white
    // copy; interior vertices have none.
    let (nx, ny, nz) = (8, 3, 4);
    let mut m = kuhn_box([nx, ny, nz], [2.0, 1.0, 1.0]);
    let v: Vec<[f64; 3]> = m
        .vertices()
        .iter()
        .map(|p| [p[0], p[1], p[2] * (1.0 + p[0])])
        .collect();
    let t = m.tets().to_vec();
    m = TetMesh::new(v, t).unwrap();
    let (mut label, mut source) = (Vec::new(), Vec::new());
    for p in m.vertices() {
        let top = (p[2] - (1.0 + p[0])).abs() < 1e-12;
        let bottom = p[2] == 0.0;
        let id = ((p[0] / 2.0 * nx as f64).round() as usize) * (ny + 1)
            + (p[1] * ny as f64).round() as usize;
        label.push(if top {
            1.0
        } else if bottom {
            2.0
        } else {
            0.0
        });
        source.push(if top || bottom { id as f64 } else { -1.0 });
    }
    let pf = m.point_fields_mut();
    pf.insert(spdeshape_mesh::Field::scalar("source_surface", label))
        .unwrap();
    pf.insert(spdeshape_mesh::Field::scalar("source_vertex", source))
        .unwrap();
    let gm = GrayMatter::new(&m).unwrap();
    assert_eq!(gm.input_vertices, (nx + 1) * (ny + 1));
    let cap = 2.8;
    let th = closest_point_thickness(&gm, cap).unwrap();
    // At x = 1.75 (i = 7): pial 2.75 ≤ cap, white 2.75/√2; at x = 2 (i = 8) the pial
    // distance 3 is over the cap but the mean is not, so the mean stays.
    for i in [7usize, 8] {
        let x = 2.0 * i as f64 / nx as f64;
        let want = (1.0 + x) * (1.0 + 1.0 / 2f64.sqrt()) / 2.0;
        for j in 0..=ny {
            let got = th[i * (ny + 1) + j];
            assert!(
                (got - want.min(cap)).abs() < 1e-9,
                "i {i} j {j}: {got} against {want}"
            );
        }
    }
    let x = 2.0;
    let capped_first = (3f64.min(cap) + (1.0 + x) / 2f64.sqrt()) / 2.0;
    assert!(
        (th[8 * (ny + 1)] - capped_first).abs() > 0.05,
        "the cap went per direction"
    );
    // A tiny cap caps everything.
    assert!(closest_point_thickness(&gm, 0.5)
        .unwrap()
        .iter()
        .all(|&x| x == 0.5));
    assert!(closest_point_thickness(&gm, 0.0).is_err());
}

#[test]
fn the_flux_score_uses_the_cotangent_weights_of_k() {
    use spdeshape_thickness::trace::cotangent_weight;
    let m = slab();
    let gm = GrayMatter::new(&m).unwrap();
    let ops = spdeshape_fem::assemble_tet(&m, &Default::default()).unwrap();
    let k = &ops.stiffness;
    let s = k.symbolic();
    let mut checked = 0;
    for j in 0..m.n_vertices() {
        for p in s.col_ptr()[j]..s.col_ptr()[j + 1] {
            let i = s.row_idx()[p];
            if i != j {
                let w = cotangent_weight(&gm, i, j);
                assert!(
                    (w + k.val()[p]).abs() < 1e-14,
                    "edge {i}-{j}: {w} against {}",
                    -k.val()[p]
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 1000);
    // Vertices with no common tet have no weight.
    assert_eq!(cotangent_weight(&gm, 0, m.n_vertices() - 1), 0.0);
}

#[test]
fn eulerian_thickness_on_the_concentric_spheres_and_the_slab() {
    use spdeshape_thickness::eulerian::eulerian;
    // Radial field lines: L0 + L1 = the shell's thickness at every vertex, converging
    // under refinement; on the slab (straight vertical lines) exact.
    let err = |level: usize, layers: usize| {
        let mesh = spherical_shell(level, layers, R1, R2);
        let gm = GrayMatter::new(&mesh).unwrap();
        let heat = heat_field(&gm).unwrap();
        let e = eulerian(&gm, &heat);
        let th = e.thickness();
        assert!(th.iter().all(|x| x.is_finite()));
        // L0 is the distance from the white sphere along the radius.
        let l0: f64 = mesh
            .vertices()
            .iter()
            .zip(&e.l0)
            .map(|(p, &l)| (l - (vec3::norm(p) - R1)).abs())
            .fold(0.0, f64::max);
        let worst = th
            .iter()
            .map(|t| (t - (R2 - R1)).abs() / (R2 - R1))
            .fold(0.0, f64::max);
        (worst, l0, e.fallbacks)
    };
    let (coarse, l0c, _) = err(3, 4);
    let (fine, l0f, fb) = err(4, 8);
    eprintln!("Eulerian shell: thickness error {coarse:.3e} -> {fine:.3e}, L0 error {l0c:.3e} -> {l0f:.3e}, {fb} fallbacks");
    assert!(fine < coarse && fine < 0.05, "{coarse} {fine}");
    assert!(l0f < l0c, "{l0c} {l0f}");
    let nv = spherical_shell(4, 8, R1, R2).n_vertices();
    assert!(fb * 100 < nv, "{fb} fallbacks for {nv} vertices");
    let m = slab();
    let gm = GrayMatter::new(&m).unwrap();
    let heat = heat_field(&gm).unwrap();
    let e = eulerian(&gm, &heat);
    for (p, (&a, &b)) in m.vertices().iter().zip(e.l0.iter().zip(&e.l1)) {
        assert!(
            (a - p[2]).abs() < 1e-9 && (b - (1.0 - p[2])).abs() < 1e-9,
            "{p:?}: {a} {b}"
        );
    }
    assert_eq!(e.fallbacks, 0);
}

#[test]
fn every_estimator_scales_with_the_mesh_from_1e_minus_6_to_1e6() {
    use spdeshape_thickness::eulerian::eulerian;
    // Per scale: the heat field (dimensionless) and the streamline, edge-walk, Eulerian and
    // closest-point thickness from the pial side, divided by the scale.
    let run = |s: f64| {
        let mesh = spherical_shell(3, 3, R1 * s, R2 * s);
        let gm = GrayMatter::new(&mesh).unwrap();
        let heat = heat_field(&gm).unwrap();
        let mut out = vec![heat.h.clone()];
        for m in [Method::Streamline, Method::EdgeWalk(Score::Drop)] {
            let tr = trace_all(&gm, &heat, Label::Pial, m);
            out.push(tr.iter().map(|t| t.length / s).collect());
        }
        let e = eulerian(&gm, &heat).of_side(&gm, Label::Pial);
        out.push(e.iter().map(|&(_, x)| x / s).collect());
        let c = closest_point(&gm, Label::Pial, 5.0 * s).unwrap();
        out.push(c.iter().map(|&(_, x)| x / s).collect());
        out
    };
    let reference = run(1.0);
    for e in [-6, -3, 3, 6] {
        let s = 10f64.powi(e);
        for (k, (a, b)) in reference.iter().zip(run(s)).enumerate() {
            assert_eq!(a.len(), b.len());
            let err = a
                .iter()
                .zip(&b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
            assert!(err < 1e-9, "scale {s:e}, output {k}: {err:e}");
        }
    }
}
