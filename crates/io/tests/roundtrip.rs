//! Write then read every format and encoding; compare what the format can hold.
//!
//! Over 600 lines on purpose: every format's round trips in one test binary (one build); each test is independent.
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
    // Outputs are readable like any other file (not the 0600 of a temporary file).
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let mode = std::fs::metadata(d.path().join("a.off"))
            .unwrap()
            .permissions()
            .mode()
            & 0o777;
        assert_eq!(mode, 0o644);
    }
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

/// A triangle (3 points, 1 cell) as VTU with the given DataArray bodies.
fn vtu_doc(
    attrs: &str,
    points: &str,
    conn: &str,
    offs: &str,
    types: &str,
    fmt: &str,
    appended: &[u8],
) -> Vec<u8> {
    let mut s = format!(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\"{attrs}>\n<UnstructuredGrid><Piece NumberOfPoints=\"3\" NumberOfCells=\"1\">\n\
         <Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"{fmt}\" {points}</DataArray></Points>\n\
         <Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"{fmt}\" {conn}</DataArray>\n\
         <DataArray type=\"Int64\" Name=\"offsets\" format=\"{fmt}\" {offs}</DataArray>\n\
         <DataArray type=\"UInt8\" Name=\"types\" format=\"{fmt}\" {types}</DataArray></Cells>\n\
         </Piece></UnstructuredGrid>\n"
    )
    .into_bytes();
    if !appended.is_empty() {
        s.extend_from_slice(appended);
    }
    s.extend_from_slice(b"</VTKFile>\n");
    s
}

fn le_f64(v: &[f64]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}
fn le_i64(v: &[i64]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

#[test]
fn vtu_appended_raw_base64_and_zlib_are_read() {
    use base64::Engine;
    let b64 = |b: &[u8]| base64::engine::general_purpose::STANDARD.encode(b);
    let pts = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.25, 1.0 / 3.0, 0.0];
    let arrays: Vec<Vec<u8>> = vec![le_f64(&pts), le_i64(&[0, 1, 2]), le_i64(&[3]), vec![5u8]];
    let check = |bytes: &[u8], what: &str| {
        let got = spdeshape_io::parse(bytes, Format::Vtu, &ReadOptions::default())
            .unwrap_or_else(|e| panic!("{what}: {e}"));
        let m = as_tri(got.data);
        assert_eq!(m.faces(), &[[0, 1, 2]], "{what}");
        assert_eq!(m.vertices()[2], [0.25, 1.0 / 3.0, 0.0], "{what}");
    };
    // Appended raw, UInt64 headers.
    let mut app = b"<AppendedData encoding=\"raw\">_".to_vec();
    let mut offsets = Vec::new();
    let mut pos = 0usize;
    for a in &arrays {
        offsets.push(pos);
        app.extend_from_slice(&(a.len() as u64).to_le_bytes());
        app.extend_from_slice(a);
        pos += 8 + a.len();
    }
    app.extend_from_slice(b"</AppendedData>\n");
    let o = |i: usize| format!("offset=\"{}\">", offsets[i]);
    check(
        &vtu_doc(
            " header_type=\"UInt64\"",
            &o(0),
            &o(1),
            &o(2),
            &o(3),
            "appended",
            &app,
        ),
        "appended raw",
    );
    // Appended base64, UInt32 headers, header and data encoded apart.
    let mut text = String::new();
    let mut offs = Vec::new();
    for a in &arrays {
        offs.push(text.len());
        text.push_str(&b64(&(a.len() as u32).to_le_bytes()));
        text.push_str(&b64(a));
    }
    let app = format!("<AppendedData encoding=\"base64\">_{text}</AppendedData>\n").into_bytes();
    let o = |i: usize| format!("offset=\"{}\">", offs[i]);
    check(
        &vtu_doc("", &o(0), &o(1), &o(2), &o(3), "appended", &app),
        "appended base64",
    );
    // Inline binary, zlib-compressed, one block per array (VTK's layout).
    let z = |a: &[u8]| {
        use std::io::Write;
        let mut e = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        e.write_all(a).unwrap();
        let c = e.finish().unwrap();
        let mut head = Vec::new();
        for x in [1u32, a.len() as u32, a.len() as u32, c.len() as u32] {
            head.extend_from_slice(&x.to_le_bytes());
        }
        format!(">{}{}", b64(&head), b64(&c))
    };
    let doc = vtu_doc(
        " compressor=\"vtkZLibDataCompressor\"",
        &z(&arrays[0]),
        &z(&arrays[1]),
        &z(&arrays[2]),
        &z(&arrays[3]),
        "binary",
        b"",
    );
    check(&doc, "zlib inline");
    // Inline binary with header and data encoded together.
    let joint = |a: &[u8]| {
        let mut v = (a.len() as u32).to_le_bytes().to_vec();
        v.extend_from_slice(a);
        format!(">{}", b64(&v))
    };
    let doc = vtu_doc(
        "",
        &joint(&arrays[0]),
        &joint(&arrays[1]),
        &joint(&arrays[2]),
        &joint(&arrays[3]),
        "binary",
        b"",
    );
    check(&doc, "binary joint");
}

#[test]
fn gifti_column_major_and_uint8() {
    // A 4 x 3 POINTSET stored column-major, triangles row-major, a UINT8 label array.
    let doc = r#"<?xml version="1.0" encoding="UTF-8"?>
<GIFTI Version="1.0" NumberOfDataArrays="3">
<DataArray Intent="NIFTI_INTENT_POINTSET" DataType="NIFTI_TYPE_FLOAT32" ArrayIndexingOrder="ColumnMajorOrder" Dimensionality="2" Dim0="4" Dim1="3" Encoding="ASCII" Endian="LittleEndian"><Data>0 1 0 0  0 0 1 0  0 0 0 1</Data></DataArray>
<DataArray Intent="NIFTI_INTENT_TRIANGLE" DataType="NIFTI_TYPE_INT32" ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="4" Dim1="3" Encoding="ASCII" Endian="LittleEndian"><Data>0 2 1 0 1 3 0 3 2 1 2 3</Data></DataArray>
<DataArray Intent="NIFTI_INTENT_LABEL" DataType="NIFTI_TYPE_UINT8" ArrayIndexingOrder="RowMajorOrder" Dimensionality="1" Dim0="4" Encoding="ASCII" Endian="LittleEndian"><MetaData><MD><Name>Name</Name><Value>lab</Value></MD></MetaData><Data>7 0 255 3</Data></DataArray>
</GIFTI>"#;
    let m = as_tri(
        spdeshape_io::parse(doc.as_bytes(), Format::Gifti, &ReadOptions::default())
            .unwrap()
            .data,
    );
    assert_eq!(
        m.vertices(),
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0]
        ]
    );
    assert_eq!(m.topology().euler_characteristic, 2);
    let lab = m.point_fields().get("lab").unwrap();
    assert!(lab.integer);
    assert_eq!(lab.values.as_slice(), &[7.0, 0.0, 255.0, 3.0]);
}

#[test]
fn vtu_keeps_metadata_as_field_data() {
    let mut m = tet_mesh();
    m.metadata
        .insert("spdeshape:input_vertices".into(), "10242".into());
    m.metadata
        .insert("note <&>".into(), "ünïcode & \"quotes\"".into());
    let d = dir();
    for enc in [Encoding::Ascii, Encoding::Default] {
        let back = match rt(&Data::Tet(m.clone()), &d.path().join("m.vtu"), enc) {
            Data::Tet(t) => t,
            other => panic!("{}", other.kind_name()),
        };
        assert_eq!(back.metadata, m.metadata);
    }
}
