//! End-to-end tests of the `spdeshape` binary, through one small harness.
//!
//! Over 600 lines on purpose: the command-line end-to-end tests in one binary (one build, one harness); each test is independent.
use std::path::Path;
use std::process::Output;

mod common;
use common::{data, err, ok, run};

fn json(out: &Output) -> serde_json::Value {
    serde_json::from_str(&ok(out)).unwrap()
}

#[test]
fn info_text_reports_counts_and_topology() {
    let s = ok(&run(&[&"info", &data("fsaverage5/pial_left.gii.gz")]));
    for want in [
        "kind          triangle mesh",
        "vertices      10242",
        "triangles     20480",
        "euler         2",
        "genus         0",
        "boundary      closed",
        "orientation   consistent",
    ] {
        assert!(s.contains(want), "missing {want:?} in\n{s}");
    }
}

#[test]
fn info_json_many_files() {
    let v = json(&run(&[
        &"info",
        &"--json",
        &data("cgal/cheese.off"),
        &data("cgal/bones.off"),
        &data("cgal_tet/sphere_demo.mesh"),
        &data("fsaverage5/thick_left.gii.gz"),
    ]));
    let a = v.as_array().unwrap();
    assert_eq!(a.len(), 4);
    assert_eq!(a[0]["topology"]["genus"], 133);
    assert_eq!(a[0]["topology"]["euler_characteristic"], -264);
    assert_eq!(a[1]["topology"]["components"], 26);
    assert_eq!(a[2]["kind"], "tetrahedral mesh");
    assert_eq!(a[2]["tetrahedra"], 1130);
    assert_eq!(
        a[2]["topology"]["boundary_components"]
            .as_array()
            .unwrap()
            .len(),
        1
    );
    assert_eq!(a[3]["kind"], "per-vertex fields");
    assert_eq!(a[3]["vertices"], 10242);
    // Defects are counted and listed.
    let d = json(&run(&[
        &"info",
        &"--json",
        &data("cgal/degtri_sliding.off"),
    ]));
    assert!(d[0]["degenerate_elements"].as_u64().unwrap() > 0);
}

#[test]
fn convert_keeps_fields_and_counts() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tetra.vtu");
    ok(&run(&[&"convert", &data("cgal/colored_tetra.ply"), &out]));
    let v = json(&run(&[&"info", &"--json", &out]));
    let names: Vec<&str> = v[0]["point_fields"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    for n in ["nx", "ny", "nz", "red", "green", "blue", "id"] {
        assert!(names.contains(&n), "{n} missing from {names:?}");
    }
    assert_eq!(v[0]["triangles"], 4);
    // Surface to FreeSurfer and back: the same vertices (float32) and faces.
    let fs = dir.path().join("lh.pial");
    ok(&run(&[
        &"convert",
        &data("fsaverage5/pial_left.gii.gz"),
        &fs,
    ]));
    let back = dir.path().join("back.gii");
    ok(&run(&[&"convert", &fs, &back, &"--encoding", &"ascii"]));
    let (a, b) = (
        json(&run(&[
            &"info",
            &"--json",
            &data("fsaverage5/pial_left.gii.gz"),
        ])),
        json(&run(&[&"info", &"--json", &back])),
    );
    assert_eq!(a[0]["bounding_box"], b[0]["bounding_box"]);
    assert_eq!(a[0]["area"], b[0]["area"]);
    // The FreeSurfer footer is always written (invalid here: fsaverage5's GIFTI has no
    // volume geometry); a valid one travels through GIFTI as VolGeom* metadata.
    let f = json(&run(&[&"info", &"--json", &fs]));
    assert_eq!(f[0]["metadata"]["freesurfer:cras"], "0 0 0");
    let valid = dir.path().join("valid.mesh.gii");
    std::fs::write(
        dir.path().join("valid.off"),
        "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    )
    .unwrap();
    ok(&run(&[
        &"convert",
        &dir.path().join("valid.off"),
        &dir.path().join("v.white"),
    ]));
    // Replace the footer lines (ASCII after the binary part) with a valid geometry.
    let surf = std::fs::read(dir.path().join("v.white")).unwrap();
    let at = surf.windows(5).position(|w| w == b"valid").unwrap();
    let mut edited = surf[..at].to_vec();
    edited.extend_from_slice(b"valid = 1  # volume info valid\nfilename = T1.mgz\nvolume = 256 256 256\nvoxelsize = 1 1 1\nxras   = -1 0 0\nyras   = 0 0 -1\nzras   = 0 1 0\ncras   = 1.5 -2 3\n");
    std::fs::write(dir.path().join("v.white"), &edited).unwrap();
    ok(&run(&[&"convert", &dir.path().join("v.white"), &valid]));
    let g = json(&run(&[&"info", &"--json", &valid]));
    assert_eq!(g[0]["metadata"]["gifti:pointset:VolGeomC_A"], "-2");
    let again = dir.path().join("again.white");
    ok(&run(&[&"convert", &valid, &again]));
    let h = json(&run(&[&"info", &"--json", &again]));
    assert_eq!(h[0]["metadata"]["freesurfer:cras"], "1.5 -2 3");
}

#[test]
fn convert_warns_about_fields_it_cannot_write() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tetra.off");
    let o = run(&[&"convert", &data("cgal/colored_tetra.ply"), &out]);
    ok(&o);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("warning: off cannot hold the fields"), "{e}");
    let q = run(&[
        &"--quiet",
        &"convert",
        &data("cgal/colored_tetra.ply"),
        &dir.path().join("q.off"),
    ]);
    ok(&q);
    assert!(q.stderr.is_empty());
}

fn no_output(dir: &Path) {
    let left: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn errors_are_one_line_and_leave_nothing() {
    let dir = tempfile::tempdir().unwrap();
    // A tet mesh cannot be an OFF file.
    let e = err(&run(&[
        &"convert",
        &data("cgal_tet/sphere_demo.mesh"),
        &dir.path().join("x.off"),
    ]));
    assert!(e.contains("cannot store tetrahedra"), "{e}");
    no_output(dir.path());
    // A malformed input names the file and the line.
    let e = err(&run(&[
        &"convert",
        &data("malformed/off_index.off"),
        &dir.path().join("x.ply"),
    ]));
    assert!(e.contains("off_index.off: line 6:"), "{e}");
    no_output(dir.path());
    // A missing file.
    let e = err(&run(&[&"info", &dir.path().join("nope.off")]));
    assert!(e.contains("nope.off"), "{e}");
    // An unknown format name.
    let e = err(&run(&[
        &"convert",
        &data("cgal/bones.off"),
        &dir.path().join("x.abc"),
        &"--to",
        &"abc",
    ]));
    assert!(
        e.contains("invalid value 'abc'") && e.contains("fs-surf"),
        "{e}"
    );
    // No extension to tell the output format by.
    let e = err(&run(&[
        &"convert",
        &data("cgal/bones.off"),
        &dir.path().join("x"),
    ]));
    assert!(e.contains("--to"), "{e}");
    no_output(dir.path());
}

#[test]
fn repair_flips_inverted_tets() {
    let dir = tempfile::tempdir().unwrap();
    let src = dir.path().join("inv.mesh");
    std::fs::write(&src, "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 3 2 4 0\nEnd\n").unwrap();
    let v = json(&run(&[&"info", &"--json", &src]));
    assert_eq!(v[0]["inverted_tetrahedra"], 1);
    let out = dir.path().join("fixed.vtu");
    let o = run(&[&"convert", &src, &out, &"--repair"]);
    ok(&o);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("reversed the orientation of 1 tetrahedra (first: 0)"),
        "{e}"
    );
    // The changes and the vertex map are beside the output.
    let changes = std::fs::read_to_string(dir.path().join("fixed.repair.tsv")).unwrap();
    assert_eq!(
        changes,
        "kind\tindex\taction\tdetail\ntetrahedron\t0\treversed\torientation\n"
    );
    let map = std::fs::read_to_string(dir.path().join("fixed.vertex_map.tsv")).unwrap();
    assert_eq!(map, "input_vertex\toutput_vertex\n0\t0\n1\t1\n2\t2\n3\t3\n");
    let v = json(&run(&[&"info", &"--json", &out]));
    assert_eq!(v[0]["inverted_tetrahedra"], 0);
    assert!((v[0]["volume"].as_f64().unwrap() - 1.0 / 6.0).abs() < 1e-15);
}

#[test]
fn formats_lists_every_format() {
    let s = ok(&run(&[&"formats"]));
    for n in [
        "off", "obj", "ply", "stl", "vtk", "vtu", "mesh", "tetgen", "fs-surf", "fs-curv", "gifti",
        "xyz", "npy", "tsv",
    ] {
        assert!(s.lines().any(|l| l.starts_with(&format!("| {n} |"))), "{n}");
    }
}

fn npy_shape(path: &Path) -> Vec<usize> {
    let b = std::fs::read(path).unwrap();
    let h = String::from_utf8_lossy(&b[10..(10 + u16::from_le_bytes([b[8], b[9]]) as usize)])
        .to_string();
    let s = h
        .split("'shape': (")
        .nth(1)
        .unwrap()
        .split(')')
        .next()
        .unwrap()
        .to_string();
    s.split(',')
        .filter(|x| !x.trim().is_empty())
        .map(|x| x.trim().parse().unwrap())
        .collect()
}

#[test]
fn spectrum_writes_values_vectors_and_fields() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("pial");
    let fields = dir.path().join("pial_modes.vtu");
    let o = run(&[
        &"spectrum",
        &data("fsaverage5/pial_left.gii.gz"),
        &"-k",
        &"12",
        &"-o",
        &out,
        &"--fields",
        &fields,
    ]);
    ok(&o);
    let tsv = std::fs::read_to_string(dir.path().join("pial.tsv")).unwrap();
    let rows: Vec<Vec<f64>> = tsv
        .lines()
        .skip(1)
        .map(|l| l.split('\t').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(tsv.lines().next().unwrap(), "index\teigenvalue\tresidual");
    // -k counts the non-null pairs; the null one of this connected surface comes first.
    assert_eq!(rows.len(), 13);
    assert!(rows[0][1].abs() < 1e-8, "lambda_0 = {}", rows[0][1]);
    assert!(rows[1][1] > 1e-6, "lambda_1 = {}", rows[1][1]);
    assert!(rows.windows(2).all(|w| w[0][1] <= w[1][1]), "ascending");
    assert!(rows.iter().all(|r| r[2] < 1e-8), "residuals");
    assert_eq!(npy_shape(&dir.path().join("pial.npy")), vec![10242, 13]);
    let v = json(&run(&[&"info", &"--json", &fields]));
    let names: Vec<&str> = v[0]["point_fields"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    assert_eq!(names.len(), 13);
    assert_eq!(names[0], "phi_00");
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(
        said.contains("12 non-null eigenpairs") && said.contains("1 null"),
        "{said}"
    );
    // The inertia certificate: 13 eigenvalues below the shift, 13 computed, in the
    // header too.
    assert!(
        said.contains("certificate: 13 eigenvalues below sigma'")
            && said.contains("13 computed there: none missed"),
        "{said}"
    );
    let header: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("pial.json")).unwrap())
            .unwrap();
    let c = &header["certificates"][0];
    assert_eq!(
        (c["count"].as_u64(), c["computed"].as_u64()),
        (Some(13), Some(13))
    );
    let lambda = |i: usize| rows[i][1];
    let shift = c["shift"].as_f64().unwrap();
    assert!(
        shift > lambda(12),
        "{shift} above lambda_12 = {}",
        lambda(12)
    );
    // --certify false leaves it out.
    let out2 = dir.path().join("plain");
    ok(&run(&[
        &"--quiet",
        &"spectrum",
        &data("fsaverage5/pial_left.gii.gz"),
        &"-k",
        &"3",
        &"-o",
        &out2,
        &"--certify",
        &"false",
    ]));
    let h2 = std::fs::read_to_string(dir.path().join("plain.json")).unwrap();
    assert!(!h2.contains("certificates"), "{h2}");
    // A tet mesh with the lumped mass (dense path for 355 vertices).
    let t = dir.path().join("ball.tsv");
    ok(&run(&[
        &"--quiet",
        &"spectrum",
        &data("cgal_tet/sphere_demo.mesh"),
        &"-k",
        &"5",
        &"--mass",
        &"lumped",
        &"-o",
        &t,
    ]));
    assert_eq!(std::fs::read_to_string(&t).unwrap().lines().count(), 7);
}

#[test]
fn spectrum_errors_are_clear() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x");
    let e = err(&run(&[
        &"spectrum",
        &data("cgal_tet/sphere_demo.mesh"),
        &"-k",
        &"400",
        &"-o",
        &out,
    ]));
    assert!(
        e.contains("400 non-null eigenpairs were asked for but the mesh has only 355 vertices")
            && e.contains("at most 354"),
        "{e}"
    );
    let e = err(&run(&[&"spectrum", &data("cgal/kitten.xyz"), &"-o", &out]));
    assert!(e.contains("point cloud"), "{e}");
    let e = err(&run(&[
        &"spectrum",
        &data("cgal/bones.off"),
        &"--mass",
        &"thesis-eq4.14",
        &"-o",
        &out,
    ]));
    assert!(e.contains("tetrahedral meshes only"), "{e}");
    // A missing output directory is refused before the solve, naming it.
    let missing = dir.path().join("no/such/dir/x");
    let e = err(&run(&[
        &"spectrum",
        &data("cgal/bones.off"),
        &"-o",
        &missing,
    ]));
    assert!(
        e.contains("output directory") && e.contains("no/such/dir") && e.contains("mkdir -p"),
        "{e}"
    );
    let e = err(&run(&[
        &"spectrum",
        &data("cgal/bones.off"),
        &"--mass",
        &"heavy",
        &"-o",
        &out,
    ]));
    assert!(
        e.contains("invalid value 'heavy'") && e.contains("thesis-eq4.5"),
        "{e}"
    );
    no_output(dir.path());
}

#[test]
fn every_writing_command_refuses_a_missing_output_directory_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let m = |name: &str| dir.path().join("no/such/dir").join(name);
    let tri = || data("cgal/bones.off");
    let tet = || data("cgal_tet/sphere_demo.mesh");
    let missing = dir.path().join("missing.tsv");
    let d = dir.path();
    // gp train and gp cv take the same options.
    let gp_model = |what: &str| -> Vec<std::path::PathBuf> {
        vec![
            "gp".into(),
            what.into(),
            missing.clone(),
            "--labels".into(),
            missing.clone(),
            "-o".into(),
            m("x.json"),
        ]
    };
    let cases: Vec<Vec<std::ffi::OsString>> = [
        vec!["convert".into(), tri(), m("x.ply")],
        vec!["landmarks".into(), tri(), "-o".into(), m("x.tsv")],
        vec!["ac".into(), tri(), "-o".into(), m("x.png")],
        vec!["thickness".into(), tet(), "-o".into(), m("x.vtu")],
        vec!["thfs".into(), tet(), "-o".into(), m("x.vtu")],
        vec!["render".into(), tri(), "-o".into(), m("x.png")],
        vec![
            "geodesic".into(),
            tri(),
            "--source".into(),
            "0".into(),
            "-o".into(),
            m("x.vtu"),
        ],
        vec!["view".into(), tri(), "-o".into(), m("x.html")],
        gp_model("train"),
        gp_model("cv"),
        vec![
            "gp".into(),
            "predict".into(),
            missing.clone(),
            missing.clone(),
            "-o".into(),
            m("x.tsv"),
        ],
        vec![
            "cohort".into(),
            "classify".into(),
            d.into(),
            "--groups".into(),
            "AD,CN".into(),
            "-o".into(),
            m("r"),
        ],
    ]
    .into_iter()
    .map(|c| {
        c.into_iter()
            .map(|a: std::path::PathBuf| a.into_os_string())
            .collect()
    })
    .collect();
    for case in &cases {
        let args: Vec<&dyn AsRef<std::ffi::OsStr>> = case.iter().map(|a| a as _).collect();
        let e = err(&run(&args));
        // The directory is named, with the fix, and the message comes from the check, not from
        // a reader of an input (every input of the gp and cohort cases is missing too).
        assert!(
            e.contains("output directory") && e.contains("no/such/dir") && e.contains("mkdir -p"),
            "{:?}: {e}",
            case
        );
    }
    assert!(!dir.path().join("no").exists());
    no_output(dir.path());
}

#[test]
fn describe_and_geodesic_write_fields() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("d.vtu");
    let o = run(&[
        &"describe",
        &data("fsaverage5/pial_left.gii.gz"),
        &"-k",
        &"20",
        &"--siwks",
        &"--curvature",
        &"-o",
        &out,
    ]);
    ok(&o);
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(
        said.contains("from 20 non-null eigenpairs (1 null"),
        "{said}"
    );
    let v = json(&run(&[&"info", &"--json", &out]));
    // The settings the descriptors depend on travel with them.
    let md = &v[0]["metadata"];
    assert_eq!(md["spdeshape:mass"], "consistent", "{md}");
    assert_eq!(md["spdeshape:non_null_eigenpairs"], "20", "{md}");
    assert_eq!(md["spdeshape:siwks_norm"], "LambdaPow", "{md}");
    let f: Vec<(String, u64)> = v[0]["point_fields"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            (
                f["name"].as_str().unwrap().to_string(),
                f["components"].as_u64().unwrap(),
            )
        })
        .collect();
    assert!(f.contains(&("siwks".to_string(), 100)), "{f:?}");
    assert!(f.iter().any(|(n, _)| n == "mean_curvature"));
    assert!(!f.iter().any(|(n, _)| n == "hks"), "only what was asked");
    // Fields only to .npy; a tet mesh's curvature comes from its boundary.
    let npy = dir.path().join("c.npy");
    let e = err(&run(&[
        &"describe",
        &data("cgal_tet/sphere_demo.mesh"),
        &"--curvature",
        &"-o",
        &npy,
    ]));
    assert!(e.contains("one per-vertex field"), "{e}");
    let tsv = dir.path().join("c.tsv");
    ok(&run(&[
        &"describe",
        &data("cgal_tet/sphere_demo.mesh"),
        &"--curvature",
        &"-o",
        &tsv,
    ]));
    assert_eq!(std::fs::read_to_string(&tsv).unwrap().lines().count(), 356);
    // Geodesic distance from two sources.
    let g = dir.path().join("g.npy");
    ok(&run(&[
        &"geodesic",
        &data("fsaverage5/pial_left.gii.gz"),
        &"--source",
        &"0",
        &"--source",
        &"5000",
        &"-o",
        &g,
    ]));
    assert_eq!(npy_shape(&g), vec![10242]);
    // Mixed (default) and double precision agree far beyond the method's accuracy.
    let read = |p: &std::path::Path| -> Vec<f64> {
        std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .filter_map(|l| l.trim().parse::<f64>().ok())
            .collect()
    };
    let (tm, td) = (dir.path().join("gm.tsv"), dir.path().join("gd.tsv"));
    for (p, out) in [("mixed", &tm), ("double", &td)] {
        ok(&run(&[
            &"geodesic",
            &data("fsaverage5/pial_left.gii.gz"),
            &"--source",
            &"0",
            &"--precision",
            &p,
            &"-o",
            out,
        ]));
    }
    let (dm, dd) = (read(&tm), read(&td));
    assert_eq!((dm.len(), dd.len()), (10242, 10242));
    let scale = dd.iter().fold(0.0f64, |a, x| a.max(*x));
    assert!(scale > 100.0, "fsaverage5 pial spans ~200 mm, got {scale}");
    let worst = dm
        .iter()
        .zip(&dd)
        .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
    assert!(
        worst <= 1e-10 * scale,
        "mixed vs double: {worst:e} of {scale}"
    );
    let e = err(&run(&[
        &"geodesic",
        &data("fsaverage5/pial_left.gii.gz"),
        &"--source",
        &"99999",
        &"-o",
        &g,
    ]));
    assert!(e.contains("sources must be"), "{e}");
    // On a surface with a border the heat step's boundary condition matters (vertex 8 is
    // interior; from a border source u_D = 0 and the average changes nothing).
    let (gn, ga) = (dir.path().join("gn.npy"), dir.path().join("ga.npy"));
    for (b, out) in [("neumann", &gn), ("average", &ga)] {
        ok(&run(&[
            &"geodesic",
            &data("cgal/mesh_with_border.off"),
            &"--source",
            &"8",
            &"--boundary",
            &b,
            &"-o",
            out,
        ]));
    }
    assert_eq!(npy_shape(&gn), npy_shape(&ga));
    assert!(
        std::fs::read(&gn).unwrap() != std::fs::read(&ga).unwrap(),
        "--boundary average gave the Neumann distances"
    );
}

#[test]
fn spectrum_output_stem_keeps_dots() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("lh.pial.spectrum");
    ok(&run(&[
        &"--quiet",
        &"spectrum",
        &data("cgal_tet/sphere_demo.mesh"),
        &"-k",
        &"3",
        &"-o",
        &out,
    ]));
    assert!(dir.path().join("lh.pial.spectrum.tsv").exists());
    assert!(dir.path().join("lh.pial.spectrum.npy").exists());
    let tsv = dir.path().join("x.tsv");
    ok(&run(&[
        &"--quiet",
        &"spectrum",
        &data("cgal_tet/sphere_demo.mesh"),
        &"-k",
        &"3",
        &"-o",
        &tsv,
    ]));
    assert!(dir.path().join("x.tsv").exists() && dir.path().join("x.npy").exists());
}

#[test]
fn landmarks_every_method_on_a_surface() {
    let d = tempfile::tempdir().unwrap();
    let cow = data("cgal/cow.off");
    for method in [
        "ppd",
        "hk",
        "hk-spectral",
        "wgp",
        "sm",
        "periodic",
        "rbf",
        "matern",
        "matern32",
    ] {
        let out = d.path().join(format!("{method}.tsv"));
        let fields = d.path().join(format!("{method}.vtu"));
        ok(&run(&[
            &"landmarks",
            &cow,
            &"--method",
            &method,
            &"-n",
            &"50",
            &"-o",
            &out,
            &"--fields",
            &fields,
            &"-q",
        ]));
        let t = match spdeshape_io::read(&out, &Default::default()).unwrap().data {
            spdeshape_io::Data::Fields(f) => f,
            other => panic!("{}", other.kind_name()),
        };
        let v = t.get("vertex").unwrap().values.as_slice().to_vec();
        assert_eq!(v.len(), 50, "{method}");
        let mut u = v.clone();
        u.sort_by(f64::total_cmp);
        u.dedup();
        assert_eq!(u.len(), 50, "{method}: distinct landmarks");
        let var = t.get("variance").unwrap().values.as_slice();
        assert!(
            var.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-12)),
            "{method}"
        );
        let m = match spdeshape_io::read(&fields, &Default::default())
            .unwrap()
            .data
        {
            spdeshape_io::Data::Tri(m) => m,
            _ => panic!(),
        };
        let sal = m.point_fields().get("saliency").unwrap().values.as_slice();
        for &x in &v {
            assert_eq!(
                sal[x as usize], 0.0,
                "{method}: a landmark has no variance left"
            );
        }
    }
    let bad = d.path().join("bad.tsv");
    let e = err(&run(&[
        &"landmarks",
        &cow,
        &"--method",
        &"nope",
        &"-o",
        &bad,
    ]));
    assert!(
        e.contains("invalid value 'nope'") && e.contains("saliency"),
        "{e}"
    );
    let e = err(&run(&[
        &"landmarks",
        &cow,
        &"--method",
        &"mgp",
        &"-o",
        &bad,
    ]));
    assert!(e.contains("tet mesh"), "{e}");
    assert!(!bad.exists());
}

#[test]
fn ac_writes_a_png_and_a_table_bounded_by_the_reference() {
    let d = tempfile::tempdir().unwrap();
    let png = d.path().join("ac.png");
    ok(&run(&[
        &"ac",
        &data("cgal/cow.off"),
        &"--methods",
        &"ppd,hk,saliency",
        &"-n",
        &"40",
        &"-o",
        &png,
        &"-q",
    ]));
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let t = match spdeshape_io::read(&d.path().join("ac.tsv"), &Default::default())
        .unwrap()
        .data
    {
        spdeshape_io::Data::Fields(f) => f,
        other => panic!("{}", other.kind_name()),
    };
    let reference = t
        .get("max_(by_curvature)")
        .unwrap()
        .values
        .as_slice()
        .to_vec();
    assert_eq!(reference.len(), 40);
    for m in ["ppd", "hk", "saliency"] {
        let c = t.get(m).unwrap().values.as_slice();
        assert!(
            c.iter().zip(&reference).all(|(a, b)| a <= &(b + 1e-12)),
            "{m}"
        );
    }
    // A tet mesh has no surface curvature to accumulate: one line, no files.
    let out = d.path().join("tet.png");
    let e = err(&run(&[
        &"ac",
        &data("cgal_tet/sphere_demo.mesh"),
        &"-o",
        &out,
    ]));
    assert!(e.contains("triangle mesh"), "{e}");
    assert!(!out.exists() && !d.path().join("tet.tsv").exists());
}

#[test]
fn a_flat_tet_is_named_in_the_users_terms_when_the_heat_method_fails() {
    // a tet and a flat one on its bottom face: vertex 4 belongs to the flat tet only
    let d = tempfile::tempdir().unwrap();
    let mesh = d.path().join("flat.mesh");
    std::fs::write(
        &mesh,
        "MeshVersionFormatted 2\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0.3 0.3 0 0\nTetrahedra\n2\n1 2 3 4 0\n1 2 3 5 0\nEnd\n",
    )
    .unwrap();
    let out = d.path().join("g.npy");
    let e = err(&run(&[&"geodesic", &mesh, &"--source", &"0", &"-o", &out]));
    // Found by checking before the factorization: the vertex only a flat tet uses.
    assert!(e.contains("vertex 4 has zero mass"), "{e}");
    assert!(e.contains("degenerate") && e.contains("--repair"), "{e}");
    assert!(
        !e.contains("NonPositivePivot") && !e.contains("sigma"),
        "{e}"
    );
    assert!(!out.exists());
}

/// An octahedron with a vertex (6) on the midpoint of edge 0-2 used only by the flat
/// triangle (0, 2, 6), and a copy of vertex 4 (7) used by face 0 instead of 4.
fn defective_octahedron(dir: &Path) -> std::path::PathBuf {
    let p = dir.join("defects.off");
    std::fs::write(
        &p,
        "OFF\n8 9 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n0.5 0.5 0\n0 0 1\n\
         3 0 2 7\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n3 0 2 6\n",
    )
    .unwrap();
    p
}

#[test]
fn repair_makes_a_defective_mesh_usable_and_maps_its_vertices() {
    let dir = tempfile::tempdir().unwrap();
    let src = defective_octahedron(dir.path());
    // Without --repair: a clear error that names the vertex and the way out.
    let e = err(&run(&[
        &"spectrum",
        &src,
        &"-k",
        &"3",
        &"-o",
        &dir.path().join("a"),
    ]));
    assert!(
        e.contains("vertex 6 has zero mass") && e.contains("--repair"),
        "{e}"
    );
    // info --repair says what would change and writes nothing.
    let v = json(&run(&[&"info", &"--json", &"--repair", &src]));
    let lines: Vec<String> = v[0]["repair"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_str().unwrap().to_string())
        .collect();
    assert_eq!(lines.len(), 3, "{lines:?}");
    assert!(lines[0].starts_with("welded 1 vertices") && lines[0].contains("7→4"));
    assert!(lines[1].contains("8 (zero area or volume)"));
    assert!(lines[2].contains("first: 6"));
    // spectrum --repair: the octahedron's spectrum, with the vertex map beside it.
    let base = dir.path().join("s");
    let o = run(&[&"spectrum", &src, &"-k", &"3", &"-o", &base, &"--repair"]);
    ok(&o);
    let tsv = std::fs::read_to_string(dir.path().join("s.tsv")).unwrap();
    let lambda: Vec<f64> = tsv
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("index"))
        .map(|l| l.split('\t').nth(1).unwrap().parse().unwrap())
        .collect();
    // P1 on the octahedron: λ_1 = 4 (multiplicity 3) for the consistent mass of edge √2.
    assert!(
        lambda[1..]
            .iter()
            .all(|l| (l - lambda[1]).abs() < 1e-10 * l),
        "{lambda:?}"
    );
    let map = std::fs::read_to_string(dir.path().join("s.vertex_map.tsv")).unwrap();
    let rows: Vec<&str> = map.lines().skip(1).collect();
    assert_eq!(
        rows,
        ["0\t0", "1\t1", "2\t2", "3\t3", "4\t4", "5\t5", "6\t-1", "7\t4"]
    );
    let changes = std::fs::read_to_string(dir.path().join("s.repair.tsv")).unwrap();
    assert_eq!(changes.lines().count(), 4, "{changes}");
    // geodesic --repair takes sources in the input numbering and refuses a dropped one.
    let out = dir.path().join("d.vtk");
    ok(&run(&[
        &"geodesic",
        &src,
        &"--source",
        &"7",
        &"-o",
        &out,
        &"--repair",
    ]));
    assert!(dir.path().join("d.vertex_map.tsv").exists());
    let out2 = dir.path().join("e.vtk");
    let e = err(&run(&[
        &"geodesic",
        &src,
        &"--source",
        &"6",
        &"-o",
        &out2,
        &"--repair",
    ]));
    assert!(e.contains("vertex 6 was dropped by --repair"), "{e}");
    assert!(!out2.exists() && !dir.path().join("e.vertex_map.tsv").exists());
    // landmarks --repair runs on the repaired mesh.
    let lm = dir.path().join("l.tsv");
    ok(&run(&[
        &"landmarks",
        &src,
        &"-n",
        &"3",
        &"-o",
        &lm,
        &"--repair",
    ]));
    assert!(dir.path().join("l.vertex_map.tsv").exists());
}

#[test]
fn an_absurd_k_is_refused_at_once_with_the_estimate() {
    let dir = tempfile::tempdir().unwrap();
    let bunny = data("cgal/bunny00.ply.gz");
    let out = dir.path().join("s");
    // 37,706 vertices, k = 30,000: 9 GB of eigenvectors alone, refused before any
    // factorization or iteration (the estimate comes first), with the estimate named.
    let e = err(&run(&[
        &"spectrum",
        &bunny,
        &"-k",
        &"30000",
        &"-o",
        &out,
        &"--max-memory",
        &"1G",
    ]));
    assert!(
        e.contains("30001 eigenvectors of 37706 vertices needs about 8.4 GiB"),
        "{e}"
    );
    assert!(e.contains("--max-memory (1.0 GiB)"), "{e}");
    assert!(!dir.path().join("s.npy").exists() && !dir.path().join("s.tsv").exists());
    // --verbose prints each estimate; a sensible k passes under the same limit.
    let o = run(&[
        &"spectrum",
        &bunny,
        &"-k",
        &"3",
        &"-o",
        &out,
        &"--max-memory",
        &"1G",
        &"--verbose",
    ]);
    let log = ok(&o);
    let log = format!("{log}{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        log.contains("memory: 4 eigenvectors of 37706 vertices"),
        "{log}"
    );
    assert!(log.contains("Cholesky factor"), "{log}");
    assert!(log.contains("(limit 1.0 GiB by --max-memory)"), "{log}");
    // A limit that cannot be read is a one-line error.
    let e = err(&run(&[
        &"spectrum",
        &bunny,
        &"-o",
        &out,
        &"--max-memory",
        &"lots",
    ]));
    assert!(e.contains("cannot read the size \"lots\""), "{e}");
}

/// An octahedron (radius `r`, centre `x`) as OFF lines, its vertices numbered from `base`.
fn octahedron_off(r: f64, x: f64, base: usize) -> (Vec<String>, Vec<String>) {
    let v = [
        [r, 0.0, 0.0],
        [-r, 0.0, 0.0],
        [0.0, r, 0.0],
        [0.0, -r, 0.0],
        [0.0, 0.0, r],
        [0.0, 0.0, -r],
    ];
    let f = [
        [0, 2, 4],
        [2, 1, 4],
        [1, 3, 4],
        [3, 0, 4],
        [2, 0, 5],
        [1, 2, 5],
        [3, 1, 5],
        [0, 3, 5],
    ];
    (
        v.iter()
            .map(|p| format!("{:e} {:e} {:e}", p[0] + x, p[1], p[2]))
            .collect(),
        f.iter()
            .map(|t| format!("3 {} {} {}", t[0] + base, t[1] + base, t[2] + base))
            .collect(),
    )
}

#[test]
fn the_issue_table_rows_give_results_or_specific_errors() {
    let dir = tempfile::tempdir().unwrap();
    // Two components, one at 1e-4 the size of the other: both commands succeed, and the
    // spectrum's residuals are at rounding level.
    let (mut v, mut f) = octahedron_off(1.0, 0.0, 0);
    let (v2, f2) = octahedron_off(1e-4, 5.0, 6);
    v.extend(v2);
    f.extend(f2);
    let two = dir.path().join("two.off");
    std::fs::write(
        &two,
        format!("OFF\n12 16 0\n{}\n{}\n", v.join("\n"), f.join("\n")),
    )
    .unwrap();
    let base = dir.path().join("two");
    ok(&run(&[
        &"spectrum",
        &two,
        &"-k",
        &"3",
        &"-o",
        &base,
        &"--quiet",
    ]));
    let tsv = std::fs::read_to_string(dir.path().join("two.tsv")).unwrap();
    for l in tsv
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("index"))
    {
        let r: f64 = l.split('\t').nth(2).unwrap().parse().unwrap();
        assert!(r < 1e-10, "{l}");
    }
    let d = dir.path().join("d.tsv");
    ok(&run(&[
        &"geodesic",
        &two,
        &"--source",
        &"0",
        &"--source",
        &"6",
        &"-o",
        &d,
    ]));
    // Coordinates at 1e300 or 1e-300: refused when read, with the reason.
    for (s, why) in [(1e300, "overflow"), (1e-300, "underflow")] {
        let (v, f) = octahedron_off(s, 0.0, 0);
        let p = dir.path().join("scaled.off");
        std::fs::write(
            &p,
            format!("OFF\n6 8 0\n{}\n{}\n", v.join("\n"), f.join("\n")),
        )
        .unwrap();
        for cmd in ["spectrum", "geodesic"] {
            let out = dir.path().join("x.tsv");
            let e = if cmd == "spectrum" {
                err(&run(&[&cmd, &p, &"-k", &"1", &"-o", &out]))
            } else {
                err(&run(&[&cmd, &p, &"--source", &"0", &"-o", &out]))
            };
            assert!(
                e.contains(why) && e.contains("rescale"),
                "{cmd} at {s:e}: {e}"
            );
            assert!(!out.exists());
        }
    }
}
