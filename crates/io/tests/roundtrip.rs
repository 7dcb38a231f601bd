//! Write then read every format and encoding; compare what the format can hold.
use std::path::{Path, PathBuf};

use spdeshape_io::{read, write, Data, Encoding, Format, ReadOptions, WriteOptions};
use spdeshape_mesh::{Field, PointCloud, TetMesh, TriMesh};

/// An octahedron with coordinates that float32 cannot hold exactly, and fields.
fn tri_mesh() -> TriMesh {
    let s = 1.0 / 3.0;
    let v = vec![
        [1.0 + s, 0.1, 0.0],
        [-1.0, 0.0, 1e-7],
        [0.0, 1.0, 0.0],
        [0.0, -1.0 - s, 0.0],
        [0.0, 0.0, 1.0],
        [0.2, 0.0, -1.0 / 7.0 - 1.0],
    ];
    let f = vec![
        [0, 2, 4],
        [2, 1, 4],
        [1, 3, 4],
        [3, 0, 4],
        [2, 0, 5],
        [1, 2, 5],
        [3, 1, 5],
        [0, 3, 5],
    ];
    let mut m = TriMesh::new(v, f).unwrap();
    m.point_fields_mut()
        .insert(Field::scalar(
            "thickness",
            vec![2.5, 0.1, 1.0 / 3.0, 4.0, 5.25, -6.0],
        ))
        .unwrap();
    m.point_fields_mut()
        .insert(Field::scalar("label", vec![1.0, 2.0, 3.0, 4.0, 5.0, 600.0]).integer())
        .unwrap();
    m.point_fields_mut()
        .insert(Field::vector(
            "normals",
            3,
            (0..18).map(|i| i as f64 / 7.0).collect(),
        ))
        .unwrap();
    m.face_fields_mut()
        .insert(Field::scalar("region", (0..8).map(|i| i as f64).collect()).integer())
        .unwrap();
    m
}

fn tet_mesh() -> TetMesh {
    let v = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0 / 3.0, 1.0 / 3.0, 1.0],
    ];
    let mut m = TetMesh::new(v, vec![[0, 1, 2, 3], [1, 2, 3, 4]]).unwrap();
    m.point_fields_mut()
        .insert(Field::scalar("heat", vec![0.0, 0.25, 0.5, 1.0 / 3.0, 1.0]))
        .unwrap();
    m.cell_fields_mut()
        .insert(Field::scalar("region", vec![1.0, 2.0]).integer())
        .unwrap();
    m
}

fn dir() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn rt(data: &Data, path: &Path, enc: Encoding) -> Data {
    write(
        path,
        data,
        &WriteOptions {
            format: None,
            encoding: enc,
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    read(path, &ReadOptions::default())
        .unwrap_or_else(|e| panic!("{e}"))
        .data
}

fn as_tri(d: Data) -> TriMesh {
    match d {
        Data::Tri(m) => m,
        o => panic!("got {}", o.kind_name()),
    }
}

fn f32r(v: &[[f64; 3]]) -> Vec<[f64; 3]> {
    v.iter().map(|p| p.map(|x| x as f32 as f64)).collect()
}

fn field<'a>(fs: &'a spdeshape_mesh::Fields, n: &str) -> &'a [f64] {
    fs.get(n)
        .unwrap_or_else(|| panic!("field {n} missing"))
        .values
        .as_slice()
}

#[test]
fn off_obj_exact() {
    let m = tri_mesh();
    let d = dir();
    for ext in ["off", "obj"] {
        let back = as_tri(rt(
            &Data::Tri(m.clone()),
            &d.path().join(format!("m.{ext}")),
            Encoding::Default,
        ));
        assert_eq!(back.vertices(), m.vertices(), "{ext}");
        assert_eq!(back.faces(), m.faces(), "{ext}");
    }
}

#[test]
fn ply_all_encodings_with_fields() {
    let m = tri_mesh();
    let d = dir();
    for enc in [Encoding::Ascii, Encoding::Binary, Encoding::BinaryBigEndian] {
        let back = as_tri(rt(&Data::Tri(m.clone()), &d.path().join("m.ply"), enc));
        assert_eq!(back.vertices(), m.vertices(), "{enc:?}");
        assert_eq!(back.faces(), m.faces());
        assert_eq!(
            field(back.point_fields(), "thickness"),
            field(m.point_fields(), "thickness")
        );
        assert_eq!(
            field(back.point_fields(), "label"),
            field(m.point_fields(), "label")
        );
        assert!(back.point_fields().get("label").unwrap().integer);
        let n = field(m.point_fields(), "normals");
        assert_eq!(field(back.point_fields(), "ny")[2], n[7]);
        assert_eq!(
            field(back.face_fields(), "region"),
            field(m.face_fields(), "region")
        );
    }
    // A point cloud is a PLY without faces.
    let mut pc = PointCloud::new(m.vertices().to_vec()).unwrap();
    pc.point_fields_mut()
        .insert(Field::scalar("w", vec![1.0; 6]))
        .unwrap();
    match rt(&Data::Points(pc), &d.path().join("p.ply"), Encoding::Binary) {
        Data::Points(p) => assert_eq!(p.points(), m.vertices()),
        o => panic!("{}", o.kind_name()),
    }
}

#[test]
fn stl_ascii_exact_binary_float32() {
    let m = tri_mesh();
    let d = dir();
    let p = d.path().join("m.stl");
    for enc in [Encoding::Ascii, Encoding::Binary] {
        write(
            &p,
            &Data::Tri(m.clone()),
            &WriteOptions {
                format: None,
                encoding: enc,
            },
        )
        .unwrap();
        let soup = as_tri(read(&p, &ReadOptions::default()).unwrap().data);
        assert_eq!(soup.n_vertices(), 3 * m.n_faces());
        let welded = as_tri(
            read(
                &p,
                &ReadOptions {
                    weld: true,
                    ..Default::default()
                },
            )
            .unwrap()
            .data,
        );
        assert_eq!(welded.n_vertices(), m.n_vertices());
        assert_eq!(welded.topology().euler_characteristic, 2);
        let want = if enc == Encoding::Ascii {
            m.vertices().to_vec()
        } else {
            f32r(m.vertices())
        };
        for (f, g) in m.faces().iter().zip(welded.faces()) {
            for k in 0..3 {
                assert_eq!(welded.vertices()[g[k] as usize], want[f[k] as usize]);
            }
        }
    }
}

#[test]
fn vtk_vtu_medit_tetgen_tets() {
    let t = tet_mesh();
    let d = dir();
    for (name, enc) in [
        ("m.vtk", Encoding::Default),
        ("m.vtu", Encoding::Ascii),
        ("m.vtu", Encoding::Binary),
        ("m.mesh", Encoding::Default),
        ("m.ele", Encoding::Default),
    ] {
        let back = match rt(&Data::Tet(t.clone()), &d.path().join(name), enc) {
            Data::Tet(b) => b,
            o => panic!("{name}: {}", o.kind_name()),
        };
        assert_eq!(back.vertices(), t.vertices(), "{name}");
        assert_eq!(back.tets(), t.tets(), "{name}");
        if name.ends_with("vtk") || name.ends_with("vtu") {
            assert_eq!(
                field(back.point_fields(), "heat"),
                field(t.point_fields(), "heat"),
                "{name}"
            );
            assert_eq!(
                field(back.cell_fields(), "region"),
                field(t.cell_fields(), "region"),
                "{name}"
            );
        }
    }
    // MEDIT and TetGen carry their own labels.
    let mut labelled = t.clone();
    labelled
        .cell_fields_mut()
        .insert(Field::scalar("medit:ref", vec![7.0, 8.0]).integer())
        .unwrap();
    let Data::Tet(b) = rt(
        &Data::Tet(labelled.clone()),
        &d.path().join("l.mesh"),
        Encoding::Default,
    ) else {
        panic!()
    };
    assert_eq!(field(b.cell_fields(), "medit:ref"), &[7.0, 8.0]);
    labelled
        .cell_fields_mut()
        .insert(Field::scalar("tetgen:attr0", vec![3.0, 4.0]))
        .unwrap();
    labelled
        .point_fields_mut()
        .insert(Field::scalar("tetgen:marker", vec![1.0, 0.0, 0.0, 1.0, 1.0]).integer())
        .unwrap();
    let Data::Tet(b) = rt(
        &Data::Tet(labelled),
        &d.path().join("l.node"),
        Encoding::Default,
    ) else {
        panic!()
    };
    assert_eq!(field(b.cell_fields(), "tetgen:attr0"), &[3.0, 4.0]);
    assert_eq!(
        field(b.point_fields(), "tetgen:marker"),
        &[1.0, 0.0, 0.0, 1.0, 1.0]
    );
}

#[test]
fn vtk_vtu_medit_tetgen_triangles() {
    let m = tri_mesh();
    let d = dir();
    for (name, enc) in [
        ("m.vtk", Encoding::Default),
        ("m.vtu", Encoding::Ascii),
        ("m.vtu", Encoding::Binary),
        ("m.mesh", Encoding::Default),
        ("m.face", Encoding::Default),
    ] {
        let back = as_tri(rt(&Data::Tri(m.clone()), &d.path().join(name), enc));
        assert_eq!(back.vertices(), m.vertices(), "{name}");
        assert_eq!(back.faces(), m.faces(), "{name}");
        if name.ends_with("vtk") || name.ends_with("vtu") {
            for f in m.point_fields() {
                let g = back.point_fields().get(&f.name).unwrap();
                assert_eq!(g.values, f.values, "{name} {}", f.name);
                assert_eq!(g.integer, f.integer, "{name} {}", f.name);
            }
            assert_eq!(
                field(back.face_fields(), "region"),
                field(m.face_fields(), "region")
            );
        }
    }
}

#[test]
fn freesurfer_surface_keeps_footer_and_curv() {
    let mut m = tri_mesh();
    m.metadata
        .insert("freesurfer:cras".into(), "1.5 -2.25 30.125".into());
    m.metadata
        .insert("freesurfer:valid".into(), "1  # volume info valid".into());
    let d = dir();
    let back = as_tri(rt(
        &Data::Tri(m.clone()),
        &d.path().join("lh.pial"),
        Encoding::Default,
    ));
    assert_eq!(back.vertices(), f32r(m.vertices()).as_slice());
    assert_eq!(back.faces(), m.faces());
    assert_eq!(
        back.metadata.get("freesurfer:cras").unwrap(),
        "1.5 -2.25 30.125"
    );
    assert_eq!(
        back.metadata.get("freesurfer:valid").unwrap(),
        "1  # volume info valid"
    );
    // Without a known geometry the footer is still written, marked invalid.
    let plain = tri_mesh();
    let back = as_tri(rt(
        &Data::Tri(plain),
        &d.path().join("rh.white"),
        Encoding::Default,
    ));
    assert!(back
        .metadata
        .get("freesurfer:valid")
        .unwrap()
        .starts_with('0'));
    assert_eq!(back.metadata.get("freesurfer:cras").unwrap(), "0 0 0");
    // Curv: one scalar per vertex, float32.
    let mut f = spdeshape_mesh::Fields::new(3, true);
    f.insert(Field::scalar("thickness", vec![2.5, 1.0 / 3.0, 0.0]))
        .unwrap();
    let Data::Fields(b) = rt(
        &Data::Fields(f),
        &d.path().join("lh.thickness"),
        Encoding::Default,
    ) else {
        panic!()
    };
    assert_eq!(
        field(&b, "thickness"),
        &[2.5, (1.0f64 / 3.0) as f32 as f64, 0.0]
    );
}

#[test]
fn gifti_all_encodings() {
    let m = tri_mesh();
    let d = dir();
    for (name, enc) in [
        ("a.gii", Encoding::Ascii),
        ("b.surf.gii", Encoding::Binary),
        ("c.gii", Encoding::Default),
        ("d.gii.gz", Encoding::Default),
    ] {
        let back = as_tri(rt(&Data::Tri(m.clone()), &d.path().join(name), enc));
        // Coordinates not exact in float32 are written as FLOAT64: exact.
        assert_eq!(back.vertices(), m.vertices(), "{name}");
        assert_eq!(back.faces(), m.faces());
        assert_eq!(
            field(back.point_fields(), "thickness"),
            field(m.point_fields(), "thickness")
        );
        assert_eq!(
            field(back.point_fields(), "label"),
            field(m.point_fields(), "label")
        );
        assert_eq!(
            back.point_fields().get("normals").unwrap().values,
            m.point_fields().get("normals").unwrap().values
        );
    }
    // Float32-exact data (as read from FreeSurfer) goes back as FLOAT32, bit for bit.
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/fsaverage5/pial_left.gii.gz");
    let orig = as_tri(read(&src, &ReadOptions::default()).unwrap().data);
    let p = d.path().join("pial.gii");
    write(&p, &Data::Tri(orig.clone()), &WriteOptions::default()).unwrap();
    let text = std::fs::read_to_string(&p).unwrap();
    assert!(text.contains("NIFTI_TYPE_FLOAT32") && text.contains("GZipBase64Binary"));
    let back = as_tri(read(&p, &ReadOptions::default()).unwrap().data);
    assert_eq!(back, orig, "vertices, faces and metadata survive");
}

#[test]
fn points_and_field_files() {
    let m = tri_mesh();
    let d = dir();
    let mut pc = PointCloud::new(m.vertices().to_vec()).unwrap();
    pc.point_fields_mut()
        .insert(m.point_fields().get("normals").unwrap().clone())
        .unwrap();
    let Data::Points(b) = rt(
        &Data::Points(pc.clone()),
        &d.path().join("p.xyz"),
        Encoding::Default,
    ) else {
        panic!()
    };
    assert_eq!(b, pc);
    // npy: scalar, integer, vector.
    for name in ["thickness", "label", "normals"] {
        let mut f = spdeshape_mesh::Fields::new(6, true);
        f.insert(m.point_fields().get(name).unwrap().clone())
            .unwrap();
        let Data::Fields(b) = rt(
            &Data::Fields(f),
            &d.path().join(format!("{name}.npy")),
            Encoding::Default,
        ) else {
            panic!()
        };
        let g = b.get(name).unwrap();
        let o = m.point_fields().get(name).unwrap();
        assert_eq!(g.values, o.values, "{name}");
        assert_eq!(g.integer, o.integer, "{name}");
    }
    // TSV: every column, vectors one column per component.
    let Data::Fields(b) = rt(
        &Data::Fields(m.point_fields().clone()),
        &d.path().join("f.tsv"),
        Encoding::Default,
    ) else {
        panic!()
    };
    assert_eq!(field(&b, "thickness"), field(m.point_fields(), "thickness"));
    assert_eq!(field(&b, "label"), field(m.point_fields(), "label"));
    assert!(b.get("label").unwrap().integer);
    assert_eq!(field(&b, "normals_1")[0], 1.0 / 7.0);
}

#[test]
fn writing_is_deterministic_and_atomic() {
    let m = Data::Tri(tri_mesh());
    let d = dir();
    for ext in [
        "off", "obj", "ply", "stl", "vtk", "vtu", "mesh", "gii", "pial",
    ] {
        let (a, b) = (
            d.path().join(format!("a.{ext}")),
            d.path().join(format!("b.{ext}")),
        );
        write(&a, &m, &WriteOptions::default()).unwrap();
        write(&b, &m, &WriteOptions::default()).unwrap();
        assert_eq!(
            std::fs::read(&a).unwrap(),
            std::fs::read(&b).unwrap(),
            "{ext}"
        );
    }
    // A tet mesh cannot go to OFF: error, and no file (partial or temporary) is left.
    let p = d.path().join("t.off");
    let e = write(&p, &Data::Tet(tet_mesh()), &WriteOptions::default()).unwrap_err();
    assert!(e.to_string().contains("cannot store tetrahedra"), "{e}");
    assert!(!p.exists());
    let left: Vec<_> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .filter(|n| n.to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
    // Writing into a missing directory names the file.
    let e = write(
        &d.path().join("no/such/dir/m.off"),
        &m,
        &WriteOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("m.off"), "{e}");
    // An explicit format overrides the extension.
    let q = d.path().join("mesh.dat");
    write(
        &q,
        &m,
        &WriteOptions {
            format: Some(Format::Ply),
            encoding: Encoding::Ascii,
        },
    )
    .unwrap();
    assert!(std::fs::read_to_string(&q).unwrap().starts_with("ply"));
    let back = read(
        &q,
        &ReadOptions {
            format: Some(Format::Ply),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(as_tri(back.data).vertices(), tri_mesh().vertices());
}
