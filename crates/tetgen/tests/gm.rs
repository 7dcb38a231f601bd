//! End-to-end gray-matter meshing with the TetGen executable: synthetic shells with known
//! volumes and defects, fsaverage5 both hemispheres, and bad input.

use spdeshape_mesh::{shapes::icosphere, FieldValues, TetMesh, TriMesh};
use spdeshape_meshgen::pair::signed_volume;
use spdeshape_meshgen::{
    generate, CortexMask, GmParams, GmReport, MeshgenError, RepairParams, TetParams,
};
use spdeshape_tetgen::TetgenExe;

fn with_vertices(m: &TriMesh, v: Vec<[f64; 3]>) -> TriMesh {
    TriMesh::new(v, m.faces().to_vec()).unwrap()
}

fn scaled(m: &TriMesh, r: f64) -> TriMesh {
    with_vertices(
        m,
        m.vertices()
            .iter()
            .map(|p| [r * p[0], r * p[1], r * p[2]])
            .collect(),
    )
}

fn params(max_volume: f64) -> GmParams {
    GmParams {
        tet: TetParams {
            max_volume: Some(max_volume),
            ..TetParams::default()
        },
        ..GmParams::default()
    }
}

fn run(pial: &TriMesh, white: &TriMesh, p: &GmParams) -> Result<(TetMesh, GmReport), MeshgenError> {
    generate(
        pial,
        white,
        &CortexMask::default(),
        p,
        &TetgenExe::default(),
        &mut |_| {},
    )
}

fn field<'a>(m: &'a TetMesh, name: &str, cells: bool) -> &'a [f64] {
    let f = if cells {
        m.cell_fields()
    } else {
        m.point_fields()
    };
    match &f
        .get(name)
        .unwrap_or_else(|| panic!("no field {name}"))
        .values
    {
        FieldValues::Scalar(v) => v,
        FieldValues::Vector { data, .. } => data,
    }
}

/// Every invariant a gray-matter mesh must satisfy, checked from the output alone: tets
/// positive; the surface points keep their source's position (moved ones by `moved`);
/// the boundary faces are exactly the labelled faces and their vertices carry the side.
fn check_mesh(mesh: &TetMesh, rep: &GmReport, pial: &TriMesh, white: &TriMesh) {
    assert!(
        mesh.signed_volumes().iter().all(|&v| v > 0.0),
        "inverted or flat tet"
    );
    assert!((mesh.total_volume() - rep.volume).abs() <= 1e-9 * rep.volume);
    let surf = field(mesh, "source_surface", false);
    let src = field(mesh, "source_vertex", false);
    let moved = field(mesh, "moved", false);
    let boundary = field(mesh, "boundary", false);
    let mut n_surface = 0;
    let mut added_on_surface = 0;
    for i in 0..mesh.n_vertices() {
        let s = surf[i] as u8;
        if src[i] == -1.0 {
            // Added by the tetrahedralizer: inside, or on the surface (then labelled with
            // the surface it lies on, or 0 inside a band face).
            if boundary[i] != 0.0 {
                added_on_surface += 1;
                assert!(boundary[i] == s as f64 || boundary[i] == 3.0, "point {i}");
            } else {
                assert_eq!(s, 0, "point {i}");
            }
            assert_eq!(moved[i], 0.0);
            continue;
        }
        assert!(s == 1 || s == 2, "point {i}");
        n_surface += 1;
        let v = src[i] as usize;
        let orig = if s == 1 {
            pial.vertices()[v]
        } else {
            white.vertices()[v]
        };
        let d = spdeshape_mesh::vec3::dist(&orig, &mesh.vertices()[i]);
        assert!(
            (d - moved[i]).abs() <= 1e-9 * (1.0 + d),
            "vertex {i}: moved {d} but field says {}",
            moved[i]
        );
        assert!(boundary[i] == s as f64 || boundary[i] == 3.0);
    }
    assert_eq!(n_surface, rep.shell_vertices);
    assert_eq!(added_on_surface, rep.boundary_steiner_points);
    // Per-vertex defect marks: each intersecting pair marks the 6 corners of its faces.
    // (Vertices taken out by local remeshing take their marks with them.)
    let marks: f64 = field(mesh, "defects", false).iter().sum();
    if rep.remeshed.is_empty() {
        assert_eq!(marks as usize, 6 * rep.defects_initial.pairs);
    } else {
        assert!(marks as usize <= 6 * rep.defects_initial.pairs);
    }
    // Boundary faces: exactly the labelled ones; each labelled pial face has pial vertices.
    let labels = field(mesh, "face_labels", true);
    let topo = mesh.topology();
    let n_boundary: usize = topo.boundary.triangles.len();
    let labelled = labels.iter().filter(|&&l| l > 0.0).count();
    assert_eq!(n_boundary, labelled);
    if rep.boundary_steiner_points == 0 {
        assert_eq!(labelled, rep.shell_faces.iter().sum::<usize>());
    } else {
        assert!(labelled > rep.shell_faces.iter().sum::<usize>());
    }
    for (t, tet) in mesh.tets().iter().enumerate() {
        for (k, fc) in spdeshape_mesh::TET_FACES.iter().enumerate() {
            let l = labels[4 * t + k];
            if l == 1.0 || l == 2.0 {
                for &c in fc {
                    assert_eq!(surf[tet[c] as usize], l, "tet {t} face {k}");
                }
            }
        }
    }
}

#[test]
fn nested_spheres_fill_the_exact_shell_volume() {
    if spdeshape_testkit::tetgen("nested_spheres_fill_the_exact_shell_volume").is_none() {
        return;
    }
    let s = icosphere(3, 1.0);
    let (pial, white) = (scaled(&s, 1.0), scaled(&s, 0.5));
    let (mesh, rep) = run(&pial, &white, &params(1e-3)).unwrap();
    let vp = signed_volume(pial.vertices(), pial.faces());
    let vw = signed_volume(white.vertices(), white.faces());
    assert!(
        (rep.volume - (vp - vw)).abs() < 1e-12 * vp,
        "{} vs {}",
        rep.volume,
        vp - vw
    );
    assert!(rep.rounds.is_empty());
    assert_eq!(rep.boundary_faces, [s.n_faces(), s.n_faces(), 0]);
    assert_eq!(rep.band_loops, 0);
    assert!(
        rep.steiner_points > 0,
        "the volume bound adds interior points"
    );
    check_mesh(&mesh, &rep, &pial, &white);
    // Boundary preserved: two boundary components (outer and inner sphere).
    assert_eq!(mesh.topology().boundary.components.len(), 2);
}

#[test]
fn a_dent_pushed_through_the_pial_surface_is_repaired() {
    if spdeshape_testkit::tetgen("a_dent_pushed_through_the_pial_surface_is_repaired").is_none() {
        return;
    }
    let s = icosphere(3, 1.0);
    let pial = s.clone();
    // White at r = 0.6, with a cap of vertices pushed out to r = 1.08: through the pial.
    let v: Vec<[f64; 3]> = s
        .vertices()
        .iter()
        .map(|p| {
            let r = if p[2] > 0.93 { 1.08 } else { 0.6 };
            [r * p[0], r * p[1], r * p[2]]
        })
        .collect();
    let white = with_vertices(&s, v);
    let p = GmParams {
        repair: RepairParams {
            push: 0.1,
            ..RepairParams::default()
        },
        ..params(1e-3)
    };
    let (mesh, rep) = run(&pial, &white, &p).unwrap();
    assert!(
        rep.defects_initial.pial_white > 0,
        "{:?}",
        rep.defects_initial
    );
    assert!(
        !rep.rounds.is_empty() && rep.rounds.len() <= 3,
        "{} rounds",
        rep.rounds.len()
    );
    assert!(rep.white_moved.0 > 0 && rep.pial_moved.0 > 0);
    check_mesh(&mesh, &rep, &pial, &white);
    // Without repair rounds the same input is refused, naming the defect.
    let none = GmParams {
        repair: RepairParams {
            rounds: 0,
            escalate: 0,
            ..RepairParams::default()
        },
        ..params(1e-3)
    };
    let e = run(&pial, &white, &none).unwrap_err();
    assert!(matches!(e, MeshgenError::Unrepaired { .. }), "{e}");
    assert!(e.to_string().contains("against"), "{e}");
}

#[test]
fn touching_surfaces_are_cut_and_stitched_with_a_band() {
    if spdeshape_testkit::tetgen("touching_surfaces_are_cut_and_stitched_with_a_band").is_none() {
        return;
    }
    let s = icosphere(3, 1.0);
    let pial = s.clone();
    // White = pial on a cap (a medial wall), r = 0.6 elsewhere, blended in between.
    let v: Vec<[f64; 3]> = s
        .vertices()
        .iter()
        .map(|p| {
            let r = if p[2] > 0.8 {
                1.0
            } else if p[2] > 0.5 {
                0.6 + 0.4 * (p[2] - 0.5) / 0.3
            } else {
                0.6
            };
            [r * p[0], r * p[1], r * p[2]]
        })
        .collect();
    let white = with_vertices(&s, v);
    let (mesh, rep) = run(&pial, &white, &params(1e-3)).unwrap();
    // The wall: every vertex of the cap, and the blend's vertices within the automatic
    // tolerance (a quarter of the mean edge) of it, nothing below the blend.
    let cap = s.vertices().iter().filter(|p| p[2] > 0.8).count();
    let blend = s.vertices().iter().filter(|p| p[2] > 0.5).count();
    assert!(
        rep.mask.medial >= cap && rep.mask.medial < blend,
        "{}",
        rep.mask.medial
    );
    assert_eq!(rep.band_loops, 1);
    assert!(rep.shell_faces[2] > 0 && rep.boundary_faces[2] == rep.shell_faces[2]);
    check_mesh(&mesh, &rep, &pial, &white);
    // One closed boundary: pial, band and white form a single component.
    assert_eq!(mesh.topology().boundary.components.len(), 1);
}

fn fixture(p: &str) -> TriMesh {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data")
        .join(p);
    match spdeshape_io::read(&path, &spdeshape_io::ReadOptions::default())
        .unwrap()
        .data
    {
        spdeshape_io::Data::Tri(m) => m,
        _ => panic!("{p} is not a surface"),
    }
}

#[test]
fn fsaverage5_both_hemispheres() {
    if spdeshape_testkit::tetgen("fsaverage5_both_hemispheres").is_none() {
        return;
    }
    for h in ["left", "right"] {
        let pial = fixture(&format!("fsaverage5/pial_{h}.gii.gz"));
        let white = fixture(&format!("fsaverage5/white_{h}.gii.gz"));
        let (mesh, rep) = run(&pial, &white, &params(8.0)).unwrap_or_else(|e| panic!("{h}: {e}"));
        eprintln!(
            "fsaverage5 {h}: medial {} vertices, {} defects, {} rounds, {} tets, volume {:.0} mm^3, {} loops",
            rep.mask.medial,
            rep.defects_initial.pairs,
            rep.rounds.len(),
            rep.tets,
            rep.volume,
            rep.band_loops
        );
        // The medial wall: the 276 (left) and 312 (right) exactly coinciding vertices and
        // the nearly coinciding ones next to them, as one group.
        assert!((276..700).contains(&rep.mask.medial), "{}", rep.mask.medial);
        assert!(rep.rounds.len() <= 3);
        check_mesh(&mesh, &rep, &pial, &white);
        // The gray-matter volume is the volume between the surfaces (pial minus white
        // enclosed volume) up to the medial cut and the repairs: within 5 %.
        let between = signed_volume(pial.vertices(), pial.faces())
            - signed_volume(white.vertices(), white.faces());
        assert!(
            (rep.volume / between - 1.0).abs() < 0.05,
            "{} vs {between}",
            rep.volume
        );
    }
}

#[test]
fn decimated_fsaverage5_keeps_the_correspondence() {
    if spdeshape_testkit::tetgen("decimated_fsaverage5_keeps_the_correspondence").is_none() {
        return;
    }
    let pial = fixture("fsaverage5/pial_left.gii.gz");
    let white = fixture("fsaverage5/white_left.gii.gz");
    let p = GmParams {
        target_faces: Some(12_000),
        ..params(8.0)
    };
    let (mesh, rep) = run(&pial, &white, &p).unwrap();
    let d = rep.decimation.as_ref().unwrap();
    assert!(d.faces_after <= 12_000 && d.faces_after > 11_000, "{d:?}");
    assert_eq!(d.faces_before - d.faces_after, 2 * d.vertices_removed);
    check_mesh(&mesh, &rep, &pial, &white);
}

#[test]
fn bad_input_gives_clear_errors() {
    if spdeshape_testkit::tetgen("bad_input_gives_clear_errors").is_none() {
        return;
    }
    let s = icosphere(2, 1.0);
    let small = icosphere(1, 0.5);
    let e = run(&s, &small, &params(1e-2)).unwrap_err();
    assert!(e.to_string().contains("162 vertices, white 42"), "{e}");
    // An open surface.
    let open = TriMesh::new(s.vertices().to_vec(), s.faces()[1..].to_vec()).unwrap();
    let e = run(&open, &open, &params(1e-2)).unwrap_err();
    assert!(
        matches!(e, MeshgenError::NotClosed { .. }) && e.to_string().contains("open"),
        "{e}"
    );
    // Inside-out surfaces.
    let flipped = TriMesh::new(
        s.vertices().to_vec(),
        s.faces().iter().map(|f| [f[0], f[2], f[1]]).collect(),
    )
    .unwrap();
    let e = run(&flipped, &scaled(&flipped, 0.5), &params(1e-2)).unwrap_err();
    assert!(e.to_string().contains("inwards"), "{e}");
    // A mask that removes everything.
    let e = generate(
        &s,
        &scaled(&s, 0.5),
        &CortexMask::Given(vec![false; s.n_vertices()], "mask.npy".into()),
        &params(1e-2),
        &TetgenExe::default(),
        &mut |_| {},
    )
    .unwrap_err();
    assert!(e.to_string().contains("removes every triangle"), "{e}");
    // TetGen missing, failing, or too slow.
    let white = scaled(&s, 0.5);
    for (program, want) in [("/nonexistent/tetgen", "cannot run"), ("false", "failed")] {
        let t = TetgenExe {
            program: program.into(),
        };
        let e = generate(
            &s,
            &white,
            &CortexMask::default(),
            &params(1e-2),
            &t,
            &mut |_| {},
        )
        .unwrap_err();
        assert!(e.to_string().contains(want), "{program}: {e}");
    }
    let dir = tempfile::tempdir().unwrap();
    let slow = dir.path().join("slow-tetgen");
    std::fs::write(&slow, "#!/bin/sh\nsleep 30\n").unwrap();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&slow, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let mut p = params(1e-2);
    p.tet.time_limit = 0.5;
    let t0 = std::time::Instant::now();
    let e = generate(
        &s,
        &white,
        &CortexMask::default(),
        &p,
        &TetgenExe { program: slow },
        &mut |_| {},
    )
    .unwrap_err();
    assert!(e.to_string().contains("did not finish"), "{e}");
    assert!(t0.elapsed().as_secs_f64() < 10.0);
    // A program that "succeeds" without writing a mesh.
    let e = generate(
        &s,
        &white,
        &CortexMask::default(),
        &params(1e-2),
        &TetgenExe {
            program: "true".into(),
        },
        &mut |_| {},
    )
    .unwrap_err();
    assert!(e.to_string().contains("wrote no mesh"), "{e}");
}

/// The pair with a perturbation of the stress corpus (docs/math.md §12) applied.
fn perturbed(
    pial: &TriMesh,
    white: &TriMesh,
    what: &spdeshape_meshgen::stress::Perturbation,
    seed: u64,
) -> (TriMesh, TriMesh) {
    let pair = spdeshape_meshgen::SurfacePair::new(pial, white).unwrap();
    let cortex = pair.auto_cortex(pair.default_wall_tol());
    let q = spdeshape_meshgen::stress::perturb(&pair, &cortex, what, seed);
    // Seeded, and the medial wall stays where it was.
    let again = spdeshape_meshgen::stress::perturb(&pair, &cortex, what, seed);
    assert_eq!(q.pial, again.pial);
    for v in 0..pair.n_vertices() {
        if !cortex[v] {
            assert_eq!((q.pial[v], q.white[v]), (pair.pial[v], pair.white[v]));
        }
    }
    (with_vertices(pial, q.pial), with_vertices(white, q.white))
}

#[test]
fn folds_pushed_through_each_other_are_repaired_by_the_escalation_alone() {
    if spdeshape_testkit::tetgen(
        "folds_pushed_through_each_other_are_repaired_by_the_escalation_alone",
    )
    .is_none()
    {
        return;
    }
    use spdeshape_meshgen::stress::Perturbation;
    use spdeshape_meshgen::Step;
    let pial = fixture("fsaverage5/pial_left.gii.gz");
    let white = fixture("fsaverage5/white_left.gii.gz");
    let fold = Perturbation::Fold {
        patches: 10,
        radius: 8.0,
        height: 2.0,
    };
    let (p, w) = perturbed(&pial, &white, &fold, 7);
    // No push rounds: only the escalation steps work on the defects.
    let esc = GmParams {
        repair: RepairParams {
            rounds: 0,
            ..RepairParams::default()
        },
        ..params(8.0)
    };
    let (mesh, rep) = run(&p, &w, &esc).unwrap();
    let steps: Vec<Step> = rep.rounds.iter().map(|r| r.step).collect();
    eprintln!(
        "{} defects; steps {steps:?}; pial moves {:?}",
        rep.defects_initial.pairs, rep.pial_moves
    );
    assert!(
        rep.defects_initial.pial_pial > 10,
        "{:?}",
        rep.defects_initial
    );
    assert!(!steps.is_empty() && steps.iter().all(|s| *s != Step::Push));
    // Smoothing first, folds towards the other surface after.
    let first_towards = steps
        .iter()
        .position(|s| *s == Step::Towards)
        .unwrap_or(steps.len());
    assert!(steps[first_towards..].iter().all(|s| *s == Step::Towards));
    // Each step keeps a prefix of its rounds (the way to its best state), undoes the rest.
    for step in [Step::Smooth, Step::Towards] {
        let kept: Vec<bool> = rep
            .rounds
            .iter()
            .filter(|r| r.step == step)
            .map(|r| r.kept)
            .collect();
        assert!(kept.windows(2).all(|w| w[0] || !w[1]), "{step:?}: {kept:?}");
    }
    assert!(rep.rounds.iter().any(|r| r.kept));
    check_mesh(&mesh, &rep, &p, &w);
    // The report's statistics are those of the `moved` field.
    let surf = field(&mesh, "source_surface", false);
    let moved = field(&mesh, "moved", false);
    let pial_moves: Vec<f64> = (0..mesh.n_vertices())
        .filter(|&i| surf[i] == 1.0)
        .map(|i| moved[i])
        .collect();
    let stats = spdeshape_meshgen::MoveStats::of(&pial_moves);
    assert_eq!(stats.moved, rep.pial_moves.moved);
    assert_eq!(stats.over, rep.pial_moves.over);
    assert_eq!(stats.max, rep.pial_moves.max);
    // Smoothing alone keeps every move within max_move.
    let cap = RepairParams::default().max_move;
    if steps.iter().all(|s| *s == Step::Smooth) {
        assert!(rep.pial_moves.max <= cap + 1e-12 && rep.white_moves.max <= cap + 1e-12);
    }
    // Without escalation or push rounds the same surfaces are refused.
    let none = GmParams {
        repair: RepairParams {
            rounds: 0,
            escalate: 0,
            ..RepairParams::default()
        },
        ..params(8.0)
    };
    let e = run(&p, &w, &none).unwrap_err();
    assert!(matches!(e, MeshgenError::Unrepaired { .. }), "{e}");
}

#[test]
fn spikes_the_moves_cannot_undo_are_remeshed_and_their_vertices_reported() {
    if spdeshape_testkit::tetgen(
        "spikes_the_moves_cannot_undo_are_remeshed_and_their_vertices_reported",
    )
    .is_none()
    {
        return;
    }
    use spdeshape_meshgen::stress::Perturbation;
    use spdeshape_meshgen::Step;
    let pial = fixture("fsaverage5/pial_left.gii.gz");
    let white = fixture("fsaverage5/white_left.gii.gz");
    let spikes = Perturbation::Spikes {
        count: 12,
        past: 0.6,
    };
    let (p, w) = perturbed(&pial, &white, &spikes, 11);
    // No push rounds and no escalation: only the remeshing works on the defects.
    let only = |remesh| GmParams {
        repair: RepairParams {
            rounds: 0,
            escalate: 0,
            remesh,
            ..RepairParams::default()
        },
        ..params(8.0)
    };
    let e = run(&p, &w, &only(0)).unwrap_err();
    assert!(matches!(e, MeshgenError::Unrepaired { .. }), "{e}");
    // The error names the faces by their vertices, and what each step did.
    let m = e.to_string();
    assert!(
        m.contains("pial face of vertices ") && m.contains(" against "),
        "{m}"
    );
    assert!(
        m.contains("push 0, smoothing 0, fold 0, remesh 0 (0 vertices out)"),
        "{m}"
    );
    let (mesh, rep) = run(&p, &w, &only(RepairParams::default().remesh)).unwrap();
    eprintln!(
        "{} defects; rounds {:?}; remeshed {:?}",
        rep.defects_initial.pairs,
        rep.rounds
            .iter()
            .map(|r| (r.step, r.found.pairs, r.removed))
            .collect::<Vec<_>>(),
        rep.remeshed
    );
    assert!(
        rep.defects_initial.pial_pial >= 12,
        "{:?}",
        rep.defects_initial
    );
    assert!(rep.rounds.iter().all(|r| r.step == Step::Remesh));
    let removed: usize = rep.rounds.iter().map(|r| r.removed).sum();
    assert_eq!(removed, rep.remeshed.len());
    // Local: every vertex taken out is a spike's or one of its neighbours, at most two per
    // spike (one collapse per knot and round).
    let spiked: Vec<usize> = (0..p.n_vertices())
        .filter(|&v| p.vertices()[v] != pial.vertices()[v])
        .collect();
    assert!(!spiked.is_empty() && spiked.len() <= 12);
    assert!(!rep.remeshed.is_empty() && rep.remeshed.len() <= 2 * spiked.len());
    for c in &rep.remeshed {
        let r = c.removed;
        assert!(
            spiked.iter().any(|&u| u as u32 == r
                || p.faces()
                    .iter()
                    .any(|f| f.contains(&r) && f.contains(&(u as u32)))),
            "{c:?} is not at a spike"
        );
    }
    assert!(rep
        .warnings
        .iter()
        .any(|w| w.contains("local remeshing took")));
    // The vertices taken out are in neither surface of the mesh; every other shell vertex
    // is, once per surface, and nothing moved (collapses keep positions).
    let src = field(&mesh, "source_vertex", false);
    let surf = field(&mesh, "source_surface", false);
    for c in &rep.remeshed {
        assert!(
            (0..mesh.n_vertices()).all(|i| src[i] != c.removed as f64),
            "{c:?}"
        );
    }
    let pial_vertices = (0..mesh.n_vertices()).filter(|&i| surf[i] == 1.0).count();
    let white_vertices = (0..mesh.n_vertices()).filter(|&i| surf[i] == 2.0).count();
    assert_eq!(pial_vertices, white_vertices);
    assert_eq!(rep.pial_moves.moved + rep.white_moves.moved, 0);
    check_mesh(&mesh, &rep, &p, &w);
}

/// TetGen behind a switch: the first `fail` calls fail as an abort would, and with
/// `keeping` every call that keeps the boundary (as TetGen's boundary recovery under `-Y`
/// aborts on some real hemispheres).
struct Flaky {
    fail: usize,
    keeping: bool,
    calls: std::cell::Cell<usize>,
}

impl spdeshape_meshgen::Tetrahedralizer for Flaky {
    fn name(&self) -> String {
        "flaky TetGen".into()
    }
    fn tetrahedralize(
        &self,
        plc: &spdeshape_meshgen::Plc,
        params: &TetParams,
    ) -> Result<spdeshape_meshgen::Tetrahedralization, MeshgenError> {
        let k = self.calls.get();
        self.calls.set(k + 1);
        if k < self.fail || (self.keeping && params.preserve_boundary) {
            return Err(MeshgenError::Tetrahedralize(format!(
                "simulated abort {k} at radius-edge {}",
                params.radius_edge
            )));
        }
        TetgenExe::default().tetrahedralize(plc, params)
    }
}

/// fsaverage5 left meshed through a [`Flaky`] TetGen; also the number of calls it took.
fn flaky_run(fail: usize, keeping: bool) -> (Result<(TetMesh, GmReport), MeshgenError>, usize) {
    let pial = fixture("fsaverage5/pial_left.gii.gz");
    let white = fixture("fsaverage5/white_left.gii.gz");
    let flaky = Flaky {
        fail,
        keeping,
        calls: std::cell::Cell::new(0),
    };
    let out = generate(
        &pial,
        &white,
        &CortexMask::default(),
        &params(8.0),
        &flaky,
        &mut |_| {},
    );
    (out, flaky.calls.get())
}

#[test]
fn a_failed_tetrahedralization_is_retried_with_looser_bounds_and_reported() {
    if spdeshape_testkit::tetgen(
        "a_failed_tetrahedralization_is_retried_with_looser_bounds_and_reported",
    )
    .is_none()
    {
        return;
    }
    let pial = fixture("fsaverage5/pial_left.gii.gz");
    let white = fixture("fsaverage5/white_left.gii.gz");
    let (mesh, rep) = flaky_run(1, false).0.unwrap();
    check_mesh(&mesh, &rep, &pial, &white);
    let runs: Vec<(f64, u8)> = rep
        .tet_attempts
        .iter()
        .map(|a| (a.radius_edge, a.suppress_level))
        .collect();
    assert_eq!(runs, [(1.2, 2), (1.2, 4)]);
    assert!(rep.tet_attempts[0]
        .error
        .as_deref()
        .unwrap()
        .contains("simulated abort 0"));
    assert!(rep.tet_attempts[1].error.is_none());
    assert!(
        rep.warnings
            .iter()
            .any(|w| w.contains("retried with radius-edge bound 1.2 at suppression level 4")),
        "{:?}",
        rep.warnings
    );
    // Every bound fails: one error naming them all.
    let (out, calls) = flaky_run(usize::MAX, false);
    let e = out.unwrap_err().to_string();
    assert!(
        e.contains("tried radius-edge bound 1.2; radius-edge bound 1.2 at suppression level 4; radius-edge bound 1.5; radius-edge bound 2; radius-edge bound 1.2 with points allowed on the surface"),
        "{e}"
    );
    assert!(e.contains("simulated abort 4"), "{e}");
    assert_eq!(calls, 5);
    // Swapped surfaces: white outside pial everywhere is refused before any work.
    let e = run(&white, &pial, &params(8.0)).unwrap_err().to_string();
    assert!(e.contains("swapped"), "{e}");
}

#[test]
fn when_the_boundary_cannot_be_kept_points_are_added_on_it_and_labelled() {
    if spdeshape_testkit::tetgen(
        "when_the_boundary_cannot_be_kept_points_are_added_on_it_and_labelled",
    )
    .is_none()
    {
        return;
    }
    let pial = fixture("fsaverage5/pial_left.gii.gz");
    let white = fixture("fsaverage5/white_left.gii.gz");
    let (kept, kept_rep) = run(&pial, &white, &params(8.0)).unwrap();
    assert_eq!(kept_rep.boundary_steiner_points, 0);
    // Every run that keeps the boundary fails.
    let (mesh, rep) = flaky_run(0, true).0.unwrap();
    let runs: Vec<(f64, bool, u8, bool)> = rep
        .tet_attempts
        .iter()
        .map(|a| {
            (
                a.radius_edge,
                a.preserve_boundary,
                a.suppress_level,
                a.error.is_none(),
            )
        })
        .collect();
    assert_eq!(
        runs,
        [
            (1.2, true, 2, false),
            (1.2, true, 4, false),
            (1.5, true, 2, false),
            (2.0, true, 2, false),
            (1.2, false, 2, true)
        ]
    );
    assert!(
        rep.warnings
            .iter()
            .any(|w| w.contains("with points allowed on the surface")),
        "{:?}",
        rep.warnings
    );
    check_mesh(&mesh, &rep, &pial, &white);
    // TetGen's quality refinement splits boundary triangles once it may.
    eprintln!(
        "{} points added on the surface, {} in all, to {} shell vertices",
        rep.boundary_steiner_points, rep.steiner_points, rep.shell_vertices
    );
    assert!(rep.boundary_steiner_points > 0);
    // The same region: the volume of the mesh that kept its boundary.
    assert!((rep.volume - kept_rep.volume).abs() <= 1e-9 * kept_rep.volume);
    // Every added surface point lies in a triangle of the surface it is labelled with.
    let surf = field(&mesh, "source_surface", false);
    let src = field(&mesh, "source_vertex", false);
    let boundary = field(&mesh, "boundary", false);
    let scale = spdeshape_mesh::bounding_box(pial.vertices())
        .unwrap()
        .diagonal();
    for i in 0..mesh.n_vertices() {
        if src[i] != -1.0 || boundary[i] == 0.0 || boundary[i] == 3.0 {
            continue;
        }
        let s = if surf[i] == 1.0 { &pial } else { &white };
        let x = mesh.vertices()[i];
        let d = s
            .faces()
            .iter()
            .filter(|f| {
                (0..3).all(|c| {
                    let lo = f
                        .iter()
                        .map(|&v| s.vertices()[v as usize][c])
                        .fold(f64::INFINITY, f64::min);
                    let hi = f
                        .iter()
                        .map(|&v| s.vertices()[v as usize][c])
                        .fold(f64::NEG_INFINITY, f64::max);
                    x[c] >= lo - 1e-6 * scale && x[c] <= hi + 1e-6 * scale
                })
            })
            .map(|f| {
                let t = f.map(|v| s.vertices()[v as usize]);
                spdeshape_mesh::vec3::point_triangle(&x, &t[0], &t[1], &t[2])
            })
            .fold(f64::INFINITY, f64::min);
        assert!(d <= 1e-9 * scale, "added point {i} is {d} off its surface");
    }
    // The heat problem reads the labels: every pial and white vertex, added ones included.
    let gm = spdeshape_thickness::GrayMatter::new(&mesh).unwrap();
    let on_pial = gm.vertices_of(spdeshape_thickness::Label::Pial).len();
    let kept_pial = spdeshape_thickness::GrayMatter::new(&kept)
        .unwrap()
        .vertices_of(spdeshape_thickness::Label::Pial)
        .len();
    assert!(on_pial > kept_pial, "{on_pial} vs {kept_pial}");
}
