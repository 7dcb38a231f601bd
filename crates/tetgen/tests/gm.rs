//! End-to-end gray-matter meshing with the TetGen executable.

use spdeshape_mesh::{shapes::icosphere, TriMesh};
use spdeshape_meshgen::{generate, CortexMask, GmParams, MeshgenError, TetParams};
use spdeshape_tetgen::TetgenExe;

fn scaled(m: &TriMesh, r: f64) -> TriMesh {
    let v = m
        .vertices()
        .iter()
        .map(|p| [r * p[0], r * p[1], r * p[2]])
        .collect();
    TriMesh::new(v, m.faces().to_vec()).unwrap()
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

#[test]
fn nested_spheres_fill_the_exact_shell_volume() {
    let s = icosphere(3, 1.0);
    let (pial, white) = (scaled(&s, 1.0), scaled(&s, 0.5));
    let (mesh, rep) = generate(
        &pial,
        &white,
        &CortexMask::default(),
        &params(1e-3),
        &TetgenExe::default(),
        &mut |_| {},
    )
    .unwrap();
    let vp = spdeshape_meshgen::pair::signed_volume(pial.vertices(), pial.faces());
    let vw = spdeshape_meshgen::pair::signed_volume(white.vertices(), white.faces());
    assert!(
        (rep.volume - (vp - vw)).abs() < 1e-12 * vp,
        "{} vs {}",
        rep.volume,
        vp - vw
    );
    assert!((mesh.total_volume() - (vp - vw)).abs() < 1e-9 * vp);
    assert_eq!(rep.rounds.len(), 0);
    assert_eq!(rep.boundary_faces, [s.n_faces(), s.n_faces(), 0]);
    eprintln!("{rep:#?}");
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
    for h in ["left", "right"] {
        let pial = fixture(&format!("fsaverage5/pial_{h}.gii.gz"));
        let white = fixture(&format!("fsaverage5/white_{h}.gii.gz"));
        let t = std::time::Instant::now();
        let r = generate(
            &pial,
            &white,
            &CortexMask::default(),
            &params(8.0),
            &TetgenExe::default(),
            &mut |s| eprintln!("{h}: {s}"),
        );
        let (mesh, rep) = match r {
            Ok(x) => x,
            Err(e) => panic!("{h}: {e}"),
        };
        eprintln!("{h}: {:.1} s {rep:#?}", t.elapsed().as_secs_f64());
        let _ = mesh;
    }
}
