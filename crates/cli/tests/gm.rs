//! `spdeshape gm-mesh` end to end (needs a TetGen executable; `.ci/run` installs Debian's).
use std::path::Path;
use std::process::Output;

mod common;
use common::{data, err, run};

fn no_files(dir: &Path) {
    let left: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn without_tetgen_gm_mesh_and_subject_fail_at_once_saying_how_to_install_it() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("gm.vtu");
    // The surfaces do not exist either: the TetGen check comes before any reading.
    let missing = d.path().join("missing.gii");
    let e = err(&run(&[
        &"gm-mesh",
        &"--pial",
        &missing,
        &"--white",
        &missing,
        &"--tetgen",
        &"/nonexistent/tetgen",
        &"-o",
        &out,
    ]));
    assert!(e.contains("apt-get install tetgen"), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
    no_files(d.path());
    let sub = d.path().join("subject");
    let e = err(&run(&[
        &"subject",
        &"--pial",
        &data("fsaverage5/pial_right.gii.gz"),
        &"--white",
        &data("fsaverage5/white_right.gii.gz"),
        &"--tetgen",
        &"spdeshape-no-such-tetgen",
        &"-o",
        &sub,
    ]));
    assert!(e.contains("apt-get install tetgen"), "{e}");
    assert!(!sub.join("gm.vtu").exists());
}

mod with_tetgen {
    use super::*;
    use spdeshape_io::{read, Data, ReadOptions};

    fn gm(extra: &[&dyn AsRef<std::ffi::OsStr>], out: &Path) -> Output {
        let pial = data("fsaverage5/pial_right.gii.gz");
        let white = data("fsaverage5/white_right.gii.gz");
        let mut a: Vec<&dyn AsRef<std::ffi::OsStr>> = vec![
            &"gm-mesh",
            &"--pial",
            &pial,
            &"--white",
            &white,
            &"--max-volume",
            &"8",
            &"-o",
            &out,
        ];
        a.extend_from_slice(extra);
        run(&a)
    }

    #[test]
    fn fsaverage5_right_writes_the_mesh_and_the_report() {
        if spdeshape_testkit::tetgen("fsaverage5_right_writes_the_mesh_and_the_report").is_none() {
            return;
        }
        let d = tempfile::tempdir().unwrap();
        let out = d.path().join("rh.gm.vtu");
        let o = gm(&[], &out);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let report: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.path().join("rh.gm.json")).unwrap()).unwrap();
        let m = match read(&out, &ReadOptions::default()).unwrap().data {
            Data::Tet(m) => m,
            other => panic!("{}", other.kind_name()),
        };
        assert_eq!(report["tets"].as_u64().unwrap() as usize, m.n_tets());
        assert_eq!(
            report["vertices"].as_u64().unwrap() as usize,
            m.n_vertices()
        );
        assert!(
            (report["volume"].as_f64().unwrap() - m.total_volume()).abs() < 1e-6 * m.total_volume()
        );
        for f in [
            "source_surface",
            "source_vertex",
            "boundary",
            "moved",
            "defects",
        ] {
            assert!(m.point_fields().get(f).is_some(), "{f}");
        }
        for f in ["region", "face_labels"] {
            assert!(m.cell_fields().get(f).is_some(), "{f}");
        }
        assert_eq!(report["input_vertices"], 10242);
        assert!(report["seconds"].as_array().unwrap().len() >= 5);
    }

    #[test]
    fn a_label_mask_and_a_per_vertex_mask_are_used() {
        if spdeshape_testkit::tetgen("a_label_mask_and_a_per_vertex_mask_are_used").is_none() {
            return;
        }
        let d = tempfile::tempdir().unwrap();
        // Cortex = every vertex where pial and white differ at all (the exact wall).
        let load = |p: &str| match read(&data(p), &ReadOptions::default()).unwrap().data {
            Data::Tri(m) => m,
            _ => panic!(),
        };
        let (p, w) = (
            load("fsaverage5/pial_right.gii.gz"),
            load("fsaverage5/white_right.gii.gz"),
        );
        let cortex: Vec<usize> = (0..p.n_vertices())
            .filter(|&i| p.vertices()[i] != w.vertices()[i])
            .collect();
        let mut label = format!(
            "#!ascii label  , from subject fsaverage5\n{}\n",
            cortex.len()
        );
        for &i in &cortex {
            let x = p.vertices()[i];
            label.push_str(&format!(
                "{i}  {:.3}  {:.3}  {:.3} 0.0000000000\n",
                x[0], x[1], x[2]
            ));
        }
        let lpath = d.path().join("rh.cortex.label");
        std::fs::write(&lpath, label).unwrap();
        let out = d.path().join("a.vtu");
        let o = gm(&[&"--mask", &lpath], &out);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let r: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.path().join("a.json")).unwrap()).unwrap();
        assert_eq!(
            r["mask"]["medial"].as_u64().unwrap() as usize,
            p.n_vertices() - cortex.len()
        );
        assert!(r["mask"]["source"]
            .as_str()
            .unwrap()
            .ends_with("rh.cortex.label"));
        // The same mask as a per-vertex .npy (non-zero = cortex) gives the same mesh size.
        let mut vals = vec![0.0; p.n_vertices()];
        for &i in &cortex {
            vals[i] = 1.0;
        }
        let mut fs = spdeshape_mesh::Fields::new(vals.len(), true);
        fs.insert(spdeshape_mesh::Field::scalar("mask", vals))
            .unwrap();
        let npy = d.path().join("mask.npy");
        spdeshape_io::write(&npy, &Data::Fields(fs), &Default::default()).unwrap();
        let out2 = d.path().join("b.vtu");
        let o = gm(&[&"--mask", &npy], &out2);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let r2: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.path().join("b.json")).unwrap()).unwrap();
        assert_eq!(r2["tets"], r["tets"]);
        // A label naming a vertex that does not exist.
        std::fs::write(&lpath, "#!ascii label\n1\n99999 0 0 0 0\n").unwrap();
        let out3 = d.path().join("c.vtu");
        let e = err(&gm(&[&"--mask", &lpath], &out3));
        assert!(e.contains("vertex 99999"), "{e}");
        assert!(!out3.exists());
    }

    #[test]
    fn bad_input_fails_with_one_line_and_no_output() {
        if spdeshape_testkit::tetgen("bad_input_fails_with_one_line_and_no_output").is_none() {
            return;
        }
        let d = tempfile::tempdir().unwrap();
        let outdir = d.path().join("out");
        std::fs::create_dir(&outdir).unwrap();
        let out = outdir.join("gm.vtu");
        // Different vertex counts.
        let e = err(&run(&[
            &"gm-mesh",
            &"--pial",
            &data("fsaverage5/pial_right.gii.gz"),
            &"--white",
            &data("fsaverage5/white_left.gii.gz"),
            &"-o",
            &out,
        ]));
        assert!(e.contains("do not correspond"), "{e}");
        // A surface with a NaN.
        let nan = d.path().join("nan.off");
        std::fs::write(
            &nan,
            "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\nnan 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n",
        )
        .unwrap();
        let e = err(&run(&[
            &"gm-mesh", &"--pial", &nan, &"--white", &nan, &"-o", &out,
        ]));
        assert!(
            e.contains("nan.off") && e.contains("line 6") && e.contains("not a finite number"),
            "{e}"
        );
        // An open surface.
        let open = d.path().join("open.off");
        std::fs::write(
            &open,
            "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n",
        )
        .unwrap();
        let e = err(&run(&[
            &"gm-mesh", &"--pial", &open, &"--white", &open, &"-o", &out,
        ]));
        assert!(e.contains("open"), "{e}");
        // A mask that removes everything.
        let empty = d.path().join("none.label");
        std::fs::write(&empty, "#!ascii label\n0\n").unwrap();
        let e = err(&gm(&[&"--mask", &empty], &out));
        assert!(e.contains("removes every triangle"), "{e}");
        // TetGen failing.
        let e = err(&gm(&[&"--tetgen", &"false"], &out));
        assert!(e.contains("TetGen") && e.contains("failed"), "{e}");
        no_files(&outdir);
    }
}

mod thickness {
    use super::*;

    fn gii(p: &Path) -> Vec<f64> {
        match spdeshape_io::read(p, &Default::default()).unwrap().data {
            spdeshape_io::Data::Fields(f) => f.iter().next().unwrap().values.as_slice().to_vec(),
            other => panic!("{}", other.kind_name()),
        }
    }

    fn pearson(a: &[f64], b: &[f64]) -> f64 {
        let n = a.len() as f64;
        let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
        let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
        for (x, y) in a.iter().zip(b) {
            sab += (x - ma) * (y - mb);
            saa += (x - ma) * (x - ma);
            sbb += (y - mb) * (y - mb);
        }
        sab / (saa * sbb).sqrt()
    }

    /// fsaverage5, both hemispheres, medial wall excluded: each method against
    /// FreeSurfer's thickness (Pearson r and mean absolute error printed); the streamline
    /// method must reach r >= 0.85.
    #[test]
    fn fsaverage5_thickness_against_freesurfer() {
        if spdeshape_testkit::tetgen("fsaverage5_thickness_against_freesurfer").is_none() {
            return;
        }
        let d = tempfile::tempdir().unwrap();
        for h in ["left", "right"] {
            let gm = d.path().join(format!("{h}.gm.vtu"));
            let o = run(&[
                &"gm-mesh",
                &"--pial",
                &data(&format!("fsaverage5/pial_{h}.gii.gz")),
                &"--white",
                &data(&format!("fsaverage5/white_{h}.gii.gz")),
                &"-o",
                &gm,
                &"-q",
            ]);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let fs = gii(&data(&format!("fsaverage5/thick_{h}.gii.gz")));
            for method in ["streamline", "edge-walk", "closest-point", "eulerian"] {
                let out = d.path().join(format!("{h}.{method}.shape.gii"));
                let o = run(&[&"thickness", &gm, &"--method", &method, &"-o", &out, &"-q"]);
                assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
                let t = gii(&out);
                assert_eq!(t.len(), fs.len());
                let side = d.path().join(format!("{h}.{method}.settings.json"));
                let side: serde_json::Value =
                    serde_json::from_slice(&std::fs::read(side).unwrap()).unwrap();
                assert_eq!(side["method"], method, "{side}");
                // Traced methods say per input vertex which estimator gave the value.
                let f = match spdeshape_io::read(&out, &Default::default()).unwrap().data {
                    spdeshape_io::Data::Fields(f) => f,
                    _ => panic!(),
                };
                let traced = method == "streamline" || method == "edge-walk";
                assert_eq!(f.get("thickness_outcome").is_some(), traced, "{method}");
                if let Some(o) = f.get("thickness_outcome") {
                    let o = o.values.as_slice();
                    assert!(o.iter().all(|x| x.is_nan() || [0.0, 1.0, 2.0].contains(x)));
                    assert!(o.iter().filter(|&&x| x == 0.0).count() > 9000, "{method}");
                }
                // Cortex: FreeSurfer measured it and it is in our mesh.
                let keep: Vec<usize> = (0..t.len())
                    .filter(|&i| fs[i] > 0.0 && t[i] > 0.0)
                    .collect();
                assert!(keep.len() > 9000, "{}", keep.len());
                let a: Vec<f64> = keep.iter().map(|&i| t[i]).collect();
                let b: Vec<f64> = keep.iter().map(|&i| fs[i]).collect();
                let r = pearson(&a, &b);
                let mae =
                    a.iter().zip(&b).map(|(x, y)| (x - y).abs()).sum::<f64>() / a.len() as f64;
                eprintln!("fsaverage5 {h} {method}: Pearson r = {r:.3}, MAE = {mae:.3} mm over {} vertices", a.len());
                if method == "streamline" || method == "eulerian" {
                    assert!(r >= 0.85, "{h} {method}: r = {r}");
                }
                assert!(r > 0.5, "{h} {method}: r = {r}");
            }
            // A mesh output carries the heat field and the flux.
            let vtu = d.path().join(format!("{h}.fields.vtu"));
            let o = run(&[&"thickness", &gm, &"-o", &vtu, &"-q"]);
            assert!(o.status.success());
            let m = match spdeshape_io::read(&vtu, &Default::default()).unwrap().data {
                spdeshape_io::Data::Tet(m) => m,
                _ => panic!(),
            };
            let heat = m.point_fields().get("heat").unwrap().values.as_slice();
            assert!(heat
                .iter()
                .all(|&x| (-1e-9..=1.0 + 1e-9).contains(&x) || x.is_nan()));
            assert!(m.cell_fields().get("heat_flux").is_some());
            // Every boundary vertex says which estimator its thickness came from: 0 the
            // streamline, 1 the edge-walk fallback, 2 failed; interior vertices NaN.
            let oc = m.point_fields().get("trajectory_outcome").unwrap();
            let oc = oc.values.as_slice();
            let th = m.point_fields().get("thickness").unwrap();
            let th = th.values.as_slice();
            for (i, (&o, &t)) in oc.iter().zip(th).enumerate() {
                assert_eq!(o.is_nan(), t.is_nan() && o.is_nan(), "vertex {i}");
                assert!(
                    o.is_nan() || [0.0, 1.0, 2.0].contains(&o),
                    "vertex {i}: {o}"
                );
                assert_eq!(o == 2.0, !o.is_nan() && t.is_nan(), "vertex {i}");
            }
            let streamlines = oc.iter().filter(|&&o| o == 0.0).count();
            assert!(streamlines > 9000, "{streamlines}");
        }
    }

    #[test]
    fn thfs_writes_the_matrix_and_the_vector() {
        if spdeshape_testkit::tetgen("thfs_writes_the_matrix_and_the_vector").is_none() {
            return;
        }
        let d = tempfile::tempdir().unwrap();
        let gm = d.path().join("gm.vtu");
        let o = run(&[
            &"gm-mesh",
            &"--pial",
            &data("fsaverage5/pial_right.gii.gz"),
            &"--white",
            &data("fsaverage5/white_right.gii.gz"),
            &"--max-volume",
            &"20",
            &"-o",
            &gm,
            &"-q",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let out = d.path().join("thfs.npy");
        let vec = d.path().join("thfs.vector.npy");
        let o = run(&[
            &"thfs",
            &gm,
            &"-k",
            &"20",
            &"-o",
            &out,
            &"--vector",
            &vec,
            &"-q",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let f = match spdeshape_io::read(&out, &Default::default()).unwrap().data {
            spdeshape_io::Data::Fields(f) => f,
            _ => panic!(),
        };
        let col = f.iter().next().unwrap();
        assert_eq!(col.values.dim(), 25);
        assert!(col.values.rows() > 9000);
        assert!(col.values.as_slice().iter().all(|x| x.is_finite()));
        let v = gii(&vec);
        assert_eq!(v.len(), 50);
        // The settings the matrix depends on sit beside it.
        let side: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.path().join("thfs.settings.json")).unwrap())
                .unwrap();
        assert_eq!(side["non_null_eigenpairs"], "20", "{side}");
        assert_eq!(side["mass"], "consistent", "{side}");
        // M-GP landmarks on the same gray-matter mesh (SIWKS distance map and heat-flow
        // entropy), with PPD for comparison.
        for method in ["mgp", "ppd"] {
            let lm = d.path().join(format!("{method}.tsv"));
            let o = run(&[
                &"landmarks",
                &gm,
                &"--method",
                &method,
                &"-n",
                &"100",
                &"-o",
                &lm,
                &"-q",
            ]);
            assert!(
                o.status.success(),
                "{method}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            let t = match spdeshape_io::read(&lm, &Default::default()).unwrap().data {
                spdeshape_io::Data::Fields(f) => f,
                _ => panic!(),
            };
            let mut v = t.get("vertex").unwrap().values.as_slice().to_vec();
            assert_eq!(v.len(), 100, "{method}");
            if method == "mgp" {
                // M-GP never selects the medial wall (boundary = 3 in the gm-mesh fields).
                let mesh = match spdeshape_io::read(&gm, &Default::default()).unwrap().data {
                    spdeshape_io::Data::Tet(m) => m,
                    _ => panic!(),
                };
                let b = mesh.point_fields().get("boundary").unwrap();
                let b = b.values.as_slice();
                assert!(b.contains(&3.0), "the mesh has a medial band");
                assert!(
                    v.iter().all(|&x| b[x as usize] != 3.0),
                    "a wall vertex was chosen"
                );
            }
            v.sort_by(f64::total_cmp);
            v.dedup();
            assert_eq!(v.len(), 100, "{method}");
        }
        // Bad input: a surface is not a gray-matter mesh.
        let e = err(&run(&[
            &"thfs",
            &data("fsaverage5/pial_right.gii.gz"),
            &"-o",
            &d.path().join("x.npy"),
        ]));
        assert!(e.contains("tet mesh"), "{e}");
        assert!(!d.path().join("x.npy").exists());
    }

    /// A decimated mesh's per-input output: every cortex vertex valued, the medial wall NaN;
    /// the input surfaces come from the mesh's record, or from --pial and --white when the
    /// files moved.
    #[test]
    fn a_decimated_mesh_values_every_cortex_vertex_from_its_input_surfaces() {
        if spdeshape_testkit::tetgen(
            "a_decimated_mesh_values_every_cortex_vertex_from_its_input_surfaces",
        )
        .is_none()
        {
            return;
        }
        let d = tempfile::tempdir().unwrap();
        let (p0, w0) = (
            data("fsaverage5/pial_left.gii.gz"),
            data("fsaverage5/white_left.gii.gz"),
        );
        let (p, w) = (
            d.path().join("lh.pial.gii.gz"),
            d.path().join("lh.white.gii.gz"),
        );
        std::fs::copy(&p0, &p).unwrap();
        std::fs::copy(&w0, &w).unwrap();
        let gm = d.path().join("gm.vtu");
        let o = run(&[
            &"gm-mesh",
            &"--pial",
            &p,
            &"--white",
            &w,
            &"--faces",
            &"10240",
            &"--max-volume",
            &"20",
            &"-o",
            &gm,
            &"-q",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let out = d.path().join("t.shape.gii");
        let o = run(&[&"thickness", &gm, &"-o", &out, &"-q"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let t = gii(&out);
        // NaN marks the medial wall (the input cortex the mesh records) and nothing else,
        // not the 5,000 vertices the decimation removed.
        let mesh = match spdeshape_io::read(&gm, &Default::default()).unwrap().data {
            spdeshape_io::Data::Tet(m) => m,
            other => panic!("{}", other.kind_name()),
        };
        let cortex =
            spdeshape_mesh::decode_ranges(&mesh.metadata["spdeshape:input_cortex"], t.len())
                .unwrap();
        for (v, (x, c)) in t.iter().zip(&cortex).enumerate() {
            assert_eq!(x.is_nan(), !c, "vertex {v}");
            assert!(!c || *x > 0.0, "vertex {v}: {x}");
        }
        let nan = t.iter().filter(|x| x.is_nan()).count();
        assert!(nan > 0 && nan < 1000, "{nan}");
        let side: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.path().join("t.settings.json")).unwrap())
                .unwrap();
        assert_eq!(side["medial_wall"], "NaN");
        assert!(
            side["located"].as_str().unwrap().parse::<usize>().unwrap() > 4000,
            "{side}"
        );
        // The inputs moved: one line saying to give them, then they are given.
        std::fs::rename(&p, d.path().join("moved.pial.gii.gz")).unwrap();
        let e = err(&run(&[&"thickness", &gm, &"-o", &out, &"-q"]));
        assert!(e.contains("--pial") && e.contains("gm.vtu"), "{e}");
        let o = run(&[
            &"thickness",
            &gm,
            &"--pial",
            &d.path().join("moved.pial.gii.gz"),
            &"--white",
            &w,
            &"-o",
            &out,
            &"-q",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(gii(&out).iter().filter(|x| x.is_nan()).count(), nan);
    }
}

#[test]
fn subject_pipeline_runs_once_and_skips_what_is_done() {
    if spdeshape_testkit::tetgen("subject_pipeline_runs_once_and_skips_what_is_done").is_none() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("lh");
    let args = |k: &'static str| -> Vec<std::ffi::OsString> {
        vec![
            "subject".into(),
            "--pial".into(),
            data("fsaverage5/pial_left.gii.gz").into(),
            "--white".into(),
            data("fsaverage5/white_left.gii.gz").into(),
            "--max-volume".into(),
            "20".into(),
            "-k".into(),
            k.into(),
            "--landmarks".into(),
            "50".into(),
            "-o".into(),
            out.clone().into(),
            "-q".into(),
        ]
    };
    let go = |k: &'static str| {
        let a = args(k);
        let refs: Vec<&dyn AsRef<std::ffi::OsStr>> =
            a.iter().map(|x| x as &dyn AsRef<std::ffi::OsStr>).collect();
        let o = run(&refs);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let s: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
        s["stages"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| {
                (
                    x["stage"].as_str().unwrap().to_string(),
                    x["status"].as_str().unwrap() == "ran",
                )
            })
            .collect::<Vec<_>>()
    };
    let first = go("20");
    assert!(first.iter().all(|s| s.1), "{first:?}");
    for f in [
        "gm.vtu",
        "gm.json",
        "spectrum.tsv",
        "spectrum.npy",
        "spectrum.json",
        "thickness.shape.gii",
        "thickness.vtu",
        "thfs.npy",
        "thfs.vector.npy",
        "siwks.npy",
        "landmarks.tsv",
        "saliency.vtu",
        "summary.json",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let again = go("20");
    assert!(again.iter().all(|s| !s.1), "{again:?}");
    // A new k reruns the spectrum and what depends on it, nothing else.
    let k = go("15");
    let ran: Vec<&str> = k.iter().filter(|s| s.1).map(|s| s.0.as_str()).collect();
    assert_eq!(ran, ["spectrum", "thfs", "siwks"]);
}
