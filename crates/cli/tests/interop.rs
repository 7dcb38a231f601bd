//! Files written by spdeshape must read back in the tools people use. This test writes
//! VTU, VTK, PLY, GIFTI, FreeSurfer and npy files with the binary and reads them with
//! meshio, nibabel and numpy (`tests/interop/check.py`), then compares what they see with
//! what spdeshape wrote.
//!
//! Python comes from `$SPDESHAPE_PYTHON`, else `target/pyenv/bin/python` (which `.ci/run`
//! creates with pinned meshio, nibabel and numpy). Without either the test fails and says so.
use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;
use spdeshape_io::{read, write, Data, Encoding, ReadOptions, WriteOptions};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn python() -> PathBuf {
    if let Ok(p) = std::env::var("SPDESHAPE_PYTHON") {
        return PathBuf::from(p);
    }
    let venv = root().join("target/pyenv/bin/python");
    assert!(
        venv.exists(),
        "no Python for the interop test: run `bash .ci/run` once (it creates target/pyenv with \
         meshio, nibabel and numpy) or set SPDESHAPE_PYTHON"
    );
    venv
}

fn check(kind: &str, path: &Path) -> Value {
    check_args(kind, path, &[])
}

fn check_args(kind: &str, path: &Path, extra: &[&Path]) -> Value {
    let out = Command::new(python())
        .arg(root().join("tests/interop/check.py"))
        .arg(kind)
        .arg(path)
        .args(extra)
        .output()
        .expect("run python");
    assert!(
        out.status.success(),
        "{kind} {}: {}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn convert(input: &Path, output: &Path, extra: &[&str]) {
    let o = Command::new(env!("CARGO_BIN_EXE_spdeshape"))
        .arg("convert")
        .arg(input)
        .arg(output)
        .args(extra)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn ours(p: &Path) -> Data {
    read(p, &ReadOptions::default()).unwrap().data
}

fn points(v: &Value) -> Vec<[f64; 3]> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let p = p.as_array().unwrap();
            [
                p[0].as_f64().unwrap(),
                p[1].as_f64().unwrap(),
                p[2].as_f64().unwrap(),
            ]
        })
        .collect()
}

/// Compares without dumping thousands of numbers on failure.
fn same<T: PartialEq + std::fmt::Debug>(a: &[T], b: &[T], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    if let Some(i) = (0..a.len()).find(|&i| a[i] != b[i]) {
        panic!("{what}: first difference at {i}: {:?} vs {:?}", a[i], b[i]);
    }
}

fn data(p: &str) -> PathBuf {
    root().join("tests/data").join(p)
}

#[test]
fn meshio_reads_our_vtu_vtk_and_ply() {
    let dir = tempfile::tempdir().unwrap();
    // A tet mesh with point and cell fields.
    for (name, enc) in [
        ("ball.vtu", "binary"),
        ("ball_ascii.vtu", "ascii"),
        ("ball.vtk", "default"),
    ] {
        let p = dir.path().join(name);
        convert(&data("cgal_tet/sphere_demo.mesh"), &p, &["--encoding", enc]);
        let Data::Tet(m) = ours(&p) else { panic!() };
        let v = check("meshio", &p);
        same(&points(&v["points"]), m.vertices(), name);
        let cells = &v["cells"][0];
        assert_eq!(cells[0], "tetra", "{name}");
        let tets: Vec<[u32; 4]> = cells[1]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| {
                let t = t.as_array().unwrap();
                [0, 1, 2, 3].map(|k| t[k].as_u64().unwrap() as u32)
            })
            .collect();
        same(&tets, m.tets(), name);
        let refs: Vec<f64> = v["point_data"]["medit:ref"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        same(
            &refs,
            m.point_fields().get("medit:ref").unwrap().values.as_slice(),
            name,
        );
        assert!(v["cell_data"]["medit:ref"].is_array(), "{name}");
    }
    // A triangle surface with per-vertex scalars, binary and ascii PLY. (meshio 5.3 cannot
    // read binary PLY faces that carry scalar properties after the index list, so the
    // per-face fields of colored_tetra.ply are checked in ascii only.)
    let Data::Tri(src) = ours(&data("cgal/colored_tetra.ply")) else {
        panic!()
    };
    let mut plain =
        spdeshape_mesh::TriMesh::new(src.vertices().to_vec(), src.faces().to_vec()).unwrap();
    for f in src.point_fields() {
        plain.point_fields_mut().insert(f.clone()).unwrap();
    }
    for (enc, mesh) in [
        (Encoding::Binary, &plain),
        (Encoding::BinaryBigEndian, &plain),
        (Encoding::Ascii, &src),
    ] {
        let p = dir.path().join(format!("tetra_{enc:?}.ply"));
        write(
            &p,
            &Data::Tri(mesh.clone()),
            &WriteOptions {
                format: None,
                encoding: enc,
            },
        )
        .unwrap();
        let v = check("meshio", &p);
        same(&points(&v["points"]), mesh.vertices(), "ply points");
        assert_eq!(v["cells"][0][0], "triangle");
        assert_eq!(v["cells"][0][1].as_array().unwrap().len(), 4);
        let red: Vec<f64> = v["point_data"]["red"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        same(
            &red,
            mesh.point_fields().get("red").unwrap().values.as_slice(),
            "red",
        );
        if enc == Encoding::Ascii {
            let lab = &v["cell_data"]["label"][0];
            assert_eq!(lab.as_array().unwrap().len(), 4, "per-face field");
        }
    }
}

#[test]
fn we_read_what_meshio_writes() {
    // meshio's VTU default is inline binary with zlib compression; its VTK is binary legacy.
    let dir = tempfile::tempdir().unwrap();
    let src = dir.path().join("ball.vtu");
    convert(&data("cgal_tet/sphere_demo.mesh"), &src, &[]);
    let Data::Tet(m) = ours(&src) else { panic!() };
    for name in ["meshio.vtu", "meshio.vtk", "meshio.ply"] {
        let out = dir.path().join(name);
        let src = if name.ends_with("ply") {
            data("pyvista/pyvista_ant.ply")
        } else {
            src.clone()
        };
        check_args("meshio-rewrite", &src, &[&out]);
        match ours(&out) {
            Data::Tet(back) => {
                same(back.vertices(), m.vertices(), name);
                same(back.tets(), m.tets(), name);
                same(
                    back.point_fields()
                        .get("medit:ref")
                        .unwrap()
                        .values
                        .as_slice(),
                    m.point_fields().get("medit:ref").unwrap().values.as_slice(),
                    name,
                );
            }
            Data::Tri(back) => {
                let Data::Tri(orig) = ours(&data("pyvista/pyvista_ant.ply")) else {
                    panic!()
                };
                same(back.vertices(), orig.vertices(), name);
                same(back.faces(), orig.faces(), name);
            }
            other => panic!("{name}: {}", other.kind_name()),
        }
    }
}

#[test]
fn nibabel_reads_our_gifti_and_freesurfer() {
    let dir = tempfile::tempdir().unwrap();
    // fsaverage5 pial: float32 data written back as FLOAT32, in each encoding.
    let Data::Tri(src) = ours(&data("fsaverage5/pial_left.gii.gz")) else {
        panic!()
    };
    for enc in ["default", "binary", "ascii"] {
        let p = dir.path().join(format!("pial_{enc}.surf.gii"));
        convert(
            &data("fsaverage5/pial_left.gii.gz"),
            &p,
            &["--encoding", enc],
        );
        let v = check("gifti", &p);
        let arrays = v["arrays"].as_array().unwrap();
        assert_eq!(arrays[0]["intent"], "pointset");
        assert_eq!(arrays[0]["dtype"], "float32");
        same(&points(&arrays[0]["data"]), src.vertices(), enc);
        assert_eq!(
            arrays[0]["meta"]["AnatomicalStructurePrimary"],
            "CortexLeft"
        );
        assert_eq!(arrays[1]["intent"], "triangle");
        assert_eq!(arrays[1]["data"].as_array().unwrap().len(), 20480);
        assert_eq!(
            arrays[1]["data"][7][2].as_u64().unwrap() as u32,
            src.faces()[7][2]
        );
    }
    // Double-precision coordinates stay double (FLOAT64) and a per-vertex field follows.
    let p = dir.path().join("bones.gii");
    convert(&data("cgal/bones.off"), &p, &[]);
    let v = check("gifti", &p);
    assert_eq!(v["arrays"][0]["dtype"], "float64");
    let Data::Tri(b) = ours(&data("cgal/bones.off")) else {
        panic!()
    };
    same(&points(&v["arrays"][0]["data"]), b.vertices(), "bones");
    // A shape file: thickness as per-vertex data.
    let p = dir.path().join("thick.shape.gii");
    convert(&data("fsaverage5/thick_left.gii.gz"), &p, &[]);
    let v = check("gifti", &p);
    assert_eq!(v["arrays"][0]["intent"], "shape");
    assert_eq!(v["arrays"][0]["data"].as_array().unwrap().len(), 10242);
    // FreeSurfer surface with its volume-geometry footer, and a curv file.
    let p = dir.path().join("lh.pial");
    convert(&data("fsaverage5/pial_left.gii.gz"), &p, &[]);
    let v = check("fs-surf", &p);
    same(&points(&v["points"]), src.vertices(), "lh.pial");
    assert_eq!(v["faces"].as_array().unwrap().len(), 20480);
    assert_eq!(v["volume_info"]["cras"], serde_json::json!([0.0, 0.0, 0.0]));
    assert_eq!(v["volume_info"]["volume"], serde_json::json!([0, 0, 0]));
    let c = dir.path().join("lh.thickness");
    convert(&data("fsaverage5/thick_left.gii.gz"), &c, &[]);
    let v = check("fs-curv", &c);
    let Data::Fields(t) = ours(&data("fsaverage5/thick_left.gii.gz")) else {
        panic!()
    };
    let theirs: Vec<f64> = v["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    same(
        &theirs,
        t.iter().next().unwrap().values.as_slice(),
        "thickness",
    );
    // And the footer's cras survives a trip through nibabel's own writer's format: ours back.
    let Data::Tri(fs) = ours(&p) else { panic!() };
    assert_eq!(fs.metadata.get("freesurfer:cras").unwrap(), "0 0 0");
}

#[test]
fn numpy_reads_our_npy() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("thickness.npy");
    convert(&data("fsaverage5/thick_left.gii.gz"), &p, &[]);
    let v = check("npy", &p);
    assert_eq!(v["dtype"], "float64");
    let Data::Fields(t) = ours(&data("fsaverage5/thick_left.gii.gz")) else {
        panic!()
    };
    let theirs: Vec<f64> = v["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    same(
        &theirs,
        t.iter().next().unwrap().values.as_slice(),
        "thickness",
    );
}

#[test]
fn we_read_the_annotations_nibabel_writes() {
    let d = tempfile::tempdir().unwrap();
    let path = d.path().join("lh.test.annot");
    let v = check("write-annot", &path);
    let a = spdeshape_io::read_annot(&path).unwrap();
    let want: Vec<i32> = v["labels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_i64().unwrap() as i32)
        .collect();
    assert_eq!(a.labels, want);
    let names: Vec<&str> = v["names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap())
        .collect();
    assert_eq!(a.names, names);
    // A truncated file is an error with its byte offset, not a panic.
    let bytes = std::fs::read(&path).unwrap();
    let e = spdeshape_io::parse_annot(&bytes[..bytes.len() - 5])
        .unwrap_err()
        .to_string();
    assert!(e.contains("byte"), "{e}");
}

#[test]
fn we_read_the_gifti_label_files_nibabel_writes() {
    let d = tempfile::tempdir().unwrap();
    let path = d.path().join("lh.test.label.gii");
    check("write-label-gii", &path);
    let a = spdeshape_io::read_annot(&path).unwrap();
    assert_eq!(a.names, ["???", "precentral", "insula"]);
    // keys [3, 3, 7, 0, 7, 3]: key 0 is FreeSurfer's no-region entry.
    assert_eq!(a.labels, [1, 1, 2, -1, 2, 1]);
    assert_eq!(a.colors[1][..3], [51, 102, 153]);
}
