//! Reading real files (fixtures in `tests/data`, copied from the project's data collection, with attribution in tests/data/README.md):
//! known counts, topology and values.

use spdeshape_io::{read, Data, ErrorKind, Format, Location, ReadOptions};

use spdeshape_testkit::data as fixture;

fn load(p: &str) -> spdeshape_io::Loaded {
    read(&fixture(p), &ReadOptions::default()).unwrap_or_else(|e| panic!("{p}: {e}"))
}

fn tri(p: &str) -> spdeshape_mesh::TriMesh {
    match load(p).data {
        Data::Tri(m) => m,
        other => panic!("{p}: expected a triangle mesh, got {}", other.kind_name()),
    }
}

#[test]
fn fsaverage5_surfaces() {
    for name in [
        "fsaverage5/pial_left.gii.gz",
        "fsaverage5/white_left.gii.gz",
        "fsaverage5/pial_right.gii.gz",
    ] {
        let m = tri(name);
        assert_eq!((m.n_vertices(), m.n_faces()), (10242, 20480), "{name}");
        let t = m.topology();
        assert_eq!(t.euler_characteristic, 2, "{name}");
        assert!(
            t.is_closed() && t.is_manifold() && t.is_consistently_oriented(),
            "{name}"
        );
        assert_eq!(t.genus(), Some(0));
        assert_eq!(
            m.metadata
                .get("gifti:pointset:AnatomicalStructurePrimary")
                .map(|s| s.as_str()),
            Some(if name.contains("left") {
                "CortexLeft"
            } else {
                "CortexRight"
            })
        );
    }
    // pial and white share their triangles: vertex i of one matches vertex i of the other.
    assert_eq!(
        tri("fsaverage5/pial_left.gii.gz").faces(),
        tri("fsaverage5/white_left.gii.gz").faces()
    );
}

#[test]
fn fsaverage5_thickness() {
    let Data::Fields(f) = load("fsaverage5/thick_left.gii.gz").data else {
        panic!("fields expected")
    };
    assert_eq!(f.rows(), 10242);
    let v = f.iter().next().unwrap().values.as_slice();
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    // The data README: mean 2.27 mm on the left; the medial wall (263 vertices) is ~0.
    assert!((mean - 2.27).abs() < 0.01, "mean thickness {mean}");
    let wall = v.iter().filter(|&&x| x == 0.0).count();
    assert_eq!(wall, 263, "medial wall vertices");
}

#[test]
fn nibabel_encodings() {
    let ascii = tri("nibabel/ascii.gii");
    assert_eq!((ascii.n_vertices(), ascii.n_faces()), (3, 1));
    assert_eq!(ascii.vertices()[0][0], -16.07201f32 as f64);
    let ext = tri("nibabel/external.gii");
    assert_eq!((ext.n_vertices(), ext.n_faces()), (8, 12));
    assert_eq!(ext.topology().euler_characteristic, 2);
    assert!((ext.total_area() - 24.0).abs() < 1e-12, "a cube of side 2");
    let Data::Fields(g) = load("nibabel/gzipbase64.gii").data else {
        panic!()
    };
    assert_eq!(g.rows(), 143479);
    let Data::Fields(a) = load("nibabel/rh.aparc.annot.gii").data else {
        panic!()
    };
    assert_eq!(a.rows(), 151533);
    assert!(a.iter().next().unwrap().integer);
    // Two nibabel fixtures index vertices that do not exist; they must be refused, naming
    // the triangle and the byte offset of its array.
    for bad in ["nibabel/base64bin.gii", "nibabel/ascii_flat_data.gii"] {
        let e = read(&fixture(bad), &ReadOptions::default()).unwrap_err();
        assert!(
            matches!(
                e.kind,
                ErrorKind::IndexOutOfRange {
                    index: 6402,
                    n_vertices: 10,
                    ..
                }
            ),
            "{bad}: {e}"
        );
        assert!(matches!(e.location, Some(Location::Byte(_))));
        assert!(e.to_string().contains(bad.rsplit('/').next().unwrap()));
    }
}

#[test]
fn cgal_meshes() {
    let cheese = tri("cgal/cheese.off").topology();
    assert_eq!(cheese.genus(), Some(133));
    assert_eq!(cheese.components.count, 1);
    let bones = tri("cgal/bones.off").topology();
    assert_eq!(bones.components.count, 26);
    assert!(bones.is_closed());
    // Same shape with vertices reordered: same area, same counts.
    let (a, b) = (tri("cgal/blobby.off"), tri("cgal/blobby-shuffled.off"));
    assert_eq!((a.n_vertices(), a.n_faces()), (b.n_vertices(), b.n_faces()));
    assert!((a.total_area() - b.total_area()).abs() < 1e-9 * a.total_area());
    let border = tri("cgal/mesh_with_border.off").topology();
    assert!(!border.boundary_loops.is_empty());
    // Polygon faces are split and said so.
    let p = load("cgal/P.off");
    assert!(
        p.info.notes.iter().any(|n| n.contains("polygons")),
        "{:?}",
        p.info.notes
    );
    // Degenerate triangles are found and listed, not dropped.
    let d = load("cgal/degtri_sliding.off");
    assert!(!d.info.build.degenerate.is_empty());
}

#[test]
fn cgal_stl_and_points() {
    let soup = tri("cgal/sphere.stl");
    assert_eq!(
        soup.n_vertices(),
        3 * soup.n_faces(),
        "one vertex per facet corner"
    );
    let welded = match read(
        &fixture("cgal/sphere.stl"),
        &ReadOptions {
            weld: true,
            ..Default::default()
        },
    )
    .unwrap()
    .data
    {
        Data::Tri(m) => m,
        _ => panic!(),
    };
    let t = welded.topology();
    assert!(
        t.is_closed() && t.is_manifold(),
        "the welded sphere is closed"
    );
    assert_eq!(t.euler_characteristic, 2);
    let Data::Points(h) = load("cgal/hippo1.ply").data else {
        panic!()
    };
    assert_eq!(h.n_points(), 6104);
    for n in ["nx", "ny", "nz"] {
        assert!(h.point_fields().get(n).is_some(), "{n}");
    }
    let Data::Points(k) = load("cgal/kitten.xyz").data else {
        panic!()
    };
    assert_eq!(k.n_points(), 5210);
    assert_eq!(k.point_fields().get("normals").unwrap().values.dim(), 3);
    let c = tri("cgal/colored_tetra.ply");
    assert_eq!((c.n_vertices(), c.n_faces()), (4, 4));
    assert!(c.point_fields().get("red").unwrap().integer);
    assert!(c.point_fields().get("id").is_some());
}

#[test]
fn medit_spheres() {
    for (name, nv, nt) in [
        ("cgal_tet/sphere_demo.mesh", 355, 1130),
        ("cgal_tet/sphere_tetremesh.mesh", 757, 3586),
    ] {
        let Data::Tet(m) = load(name).data else {
            panic!("{name}")
        };
        assert_eq!((m.n_vertices(), m.n_tets()), (nv, nt), "{name}");
        let t = m.topology();
        assert_eq!(t.boundary.components.len(), 1, "{name}");
        assert!(t.non_manifold_faces.is_empty());
        // The boundary encloses exactly the tets' volume (divergence theorem).
        let enclosed = t.boundary.components[0].enclosed_volume.abs();
        assert!(
            (enclosed - m.total_volume()).abs() < 1e-12 * enclosed,
            "{name}"
        );
        // A radius-0.5 ball, coarsely meshed.
        let ball = 4.0 / 3.0 * std::f64::consts::PI * 0.125;
        assert!(
            (m.total_volume() / ball - 1.0).abs() < 0.06,
            "{name}: {}",
            m.total_volume()
        );
    }
}

#[test]
fn pyvista_legacy_vtk_and_ply() {
    let loaded = load("pyvista/pyvista_hexbeam.vtk");
    let Data::Tet(m) = &loaded.data else { panic!() };
    // 40 hexahedra of a 1 x 1 x 5 beam; the 99 file vertices keep their numbering.
    assert!((m.total_volume() - 5.0).abs() < 1e-12);
    assert_eq!(m.vertices()[1], [1.0, 0.0, 0.0]);
    assert_eq!(m.n_tets(), 40 * 24);
    assert!(m.signed_volumes().iter().all(|&v| v > 0.0));
    assert!(m.topology().non_manifold_faces.is_empty());
    assert!(
        m.topology().inconsistent_faces.is_empty(),
        "the split is conforming"
    );
    let cells = m.cell_fields().get("sample_cell_scalars").unwrap();
    assert_eq!(cells.values.as_slice()[0], 1.0);
    assert!(loaded
        .info
        .notes
        .iter()
        .any(|n| n.contains("appended after the file's 99 vertices")));
    let ant = tri("pyvista/pyvista_ant.ply");
    assert_eq!((ant.n_vertices(), ant.n_faces()), (486, 912));
    assert_eq!(ant.topology().components.count, 15);
}

#[test]
fn format_is_told_by_name_or_contents() {
    assert_eq!(
        Format::from_path(&fixture("fsaverage5/pial_left.gii.gz")),
        Some(Format::Gifti)
    );
    let bytes = std::fs::read(fixture("cgal/bones.off")).unwrap();
    assert_eq!(Format::sniff(&bytes), Some(Format::Off));
}
