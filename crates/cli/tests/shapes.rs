//! `spdeshape simulate shapes`, `shapes run` and `shapes classify` end to end on a collection
//! of bent instances of three real meshes (tests/data/cgal, CC0): the manifest, resuming,
//! a failure recorded, a point cloud, Table 6's form (pairs × landmark counts × features,
//! with the mean row and the trivial baseline) and Tables 7-8's (GP architectures under the
//! 90/5/5-style split with early stopping).
use std::path::{Path, PathBuf};

mod common;
use common::{err, ok, run};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data")
        .join(name)
}

/// Small per-shape settings (after `--`).
const SHAPE: [&str; 8] = [
    "-k",
    "20",
    "--energies",
    "30",
    "--landmarks",
    "25",
    "--points",
    "64",
];

fn run_shapes(manifest: &Path, out: &Path) -> std::process::Output {
    let mut args: Vec<&dyn AsRef<std::ffi::OsStr>> = vec![
        &"shapes", &"run", &manifest, &"-o", &out, &"--jobs", &"2", &"--",
    ];
    for a in &SHAPE {
        args.push(a);
    }
    run(&args)
}

fn tsv(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.split('\t').map(str::to_string).collect())
        .collect()
}

#[test]
fn a_simulated_collection_runs_resumes_records_failures_and_classifies_in_tables_6_to_8_form() {
    let dir = tempfile::tempdir().unwrap();
    let sim = dir.path().join("sim");
    let (a, b, c) = (
        data("cgal/blobby.off"),
        data("cgal/cow.off"),
        data("cgal/cheese.off"),
    );
    ok(&run(&[
        &"simulate",
        &"shapes",
        &a,
        &b,
        &c,
        &"-o",
        &sim,
        &"--instances",
        &"6",
        &"--parts",
        &"2",
        &"--meshes-only",
        &"--quiet",
    ]));
    let manifest = sim.join("shapes.tsv");
    let m = tsv(&manifest);
    assert_eq!(m[0], ["id", "mesh", "label", "template", "instance"]);
    assert_eq!(m.len(), 1 + 18);
    assert!(!sim.join("features_L10_concat.npy").exists());

    let out = dir.path().join("run");
    let text = ok(&run_shapes(&manifest, &out));
    assert!(text.contains("18 shapes done"), "{text}");
    let rows = tsv(&out.join("shapes.tsv"));
    assert_eq!(
        &rows[0][..7],
        ["id", "label", "status", "seconds", "error", "kind", "vertices"]
    );
    assert!(rows[1..]
        .iter()
        .all(|r| r[2] == "done" && r[5] == "triangle surface"));
    // The collection tables for nn-gp: one row per shape, 64 points of 3 values each.
    let labels = std::fs::read_to_string(out.join("labels.txt")).unwrap();
    assert_eq!(labels.lines().count(), 18);
    assert_eq!(labels.lines().next(), Some("blobby"));
    let info = ok(&run(&[&"info", &out.join("points.npy")]));
    assert!(info.contains("18") && info.contains("192"), "{info}");
    // Every shape folder has the per-shape outputs.
    let one = out.join("shapes/cow_003");
    for f in [
        "spectrum.npy",
        "siwks.npy",
        "wks.npy",
        "sihks.npy",
        "landmarks.tsv",
        "saliency.vtu",
        "points.npy",
        "summary.json",
    ] {
        assert!(one.join(f).is_file(), "{f}");
    }

    // Resuming: nothing reruns, nothing changes.
    let before = std::fs::metadata(one.join("siwks.npy"))
        .unwrap()
        .modified()
        .unwrap();
    let again = ok(&run_shapes(&manifest, &out));
    assert_eq!(
        again.matches("done before, skipped").count(),
        0,
        "quiet when piped"
    );
    assert_eq!(
        std::fs::metadata(one.join("siwks.npy"))
            .unwrap()
            .modified()
            .unwrap(),
        before
    );
    let status: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("status/cow_003.json")).unwrap()).unwrap();
    assert_eq!(status["status"], "done");

    // A damaged mesh: that shape fails with its file named, the others are skipped, the
    // exit status is non-zero with one line.
    let broken = sim.join("meshes/cheese_002.ply");
    std::fs::write(
        &broken,
        b"ply\nformat ascii 1.0\nelement vertex 3\nend_header\n1 2\n",
    )
    .unwrap();
    let e = err(&run_shapes(&manifest, &out));
    assert!(
        e.contains("1 of 18 shapes did not finish") && e.contains("cheese_002"),
        "{e}"
    );
    let status: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("status/cheese_002.json")).unwrap())
            .unwrap();
    assert_eq!(status["status"], "failed");
    assert!(
        status["error"].as_str().unwrap().contains("cheese_002.ply"),
        "{status}"
    );
    assert!(
        !out.join("labels.txt").exists()
            || tsv(&out.join("shapes.tsv"))[1..]
                .iter()
                .any(|r| r[2] == "failed")
    );

    // Table 6's form: every pair × landmark counts × features, the mean row, and the
    // trivial baseline; the failed shape is left out and listed.
    let base = dir.path().join("t6");
    let text = ok(&run(&[
        &"shapes",
        &"classify",
        &out,
        &"--features",
        &"siwks,wks,sihks,eigenvalues",
        &"--landmarks",
        &"10,20",
        &"--folds",
        &"3",
        &"--repeats",
        &"2",
        &"-o",
        &base,
    ]));
    assert!(text.contains("left out cheese_002"), "{text}");
    let t = tsv(&base.with_extension("tsv"));
    let cohort_header = "features\tlandmarks\trecipe\tpositive\tnegative\tn\tpositives\tfeature_len\tacc_mean\tacc_std\tsen_mean\tsen_std\tspe_mean\tspe_std\tauc_mean\tauc_std\tmatlab_sen\tmatlab_spe\ttp\tfn\ttn\tfp";
    assert_eq!(t[0].join("\t"), cohort_header);
    // 3 descriptors × 2 counts × (3 pairs + mean) + the baseline's 3 pairs + mean.
    assert_eq!(t.len() - 1, 3 * 2 * 4 + 4);
    let pairs: Vec<(&str, &str)> = t[1..5]
        .iter()
        .map(|r| (r[3].as_str(), r[4].as_str()))
        .collect();
    assert_eq!(
        pairs,
        [
            ("blobby", "cow"),
            ("blobby", "cheese"),
            ("cow", "cheese"),
            ("mean", "3 pairs")
        ]
    );
    // The mean row is the mean of the pairs' accuracies.
    let acc: Vec<f64> = t[1..5].iter().map(|r| r[8].parse().unwrap()).collect();
    assert!(
        (acc[3] - (acc[0] + acc[1] + acc[2]) / 3.0).abs() < 1e-4,
        "{acc:?}"
    );
    // Each pair has its shapes: 6 + 6, or 6 + 5 with the failed cheese.
    assert_eq!(t[1][5], "12");
    assert_eq!(t[2][5], "11");
    let baseline: Vec<&Vec<String>> = t.iter().filter(|r| r[0] == "eigenvalues").collect();
    assert_eq!(baseline.len(), 4);
    assert!(baseline.iter().all(|r| r[7] == "10"), "ten eigenvalues");
    assert!(base.with_extension("png").is_file() && base.with_extension("json").is_file());

    // Tables 7-8's form: two GP architectures (and the SVM) under a split with validation
    // folds, the features in selection order.
    let base = dir.path().join("t8");
    ok(&run(&[
        &"shapes",
        &"classify",
        &out,
        &"--features",
        &"siwks",
        &"--landmarks",
        &"10",
        &"--mode",
        &"concat",
        &"--classifier",
        &"svm,dgp",
        &"--layers",
        &"gac",
        &"--layers",
        &"gac:4,rbf",
        &"--epochs",
        &"30",
        &"--inducing",
        &"8",
        &"--split",
        &"50/25/25",
        &"--repeats",
        &"1",
        &"--pairs",
        &"blobby:cow",
        &"-o",
        &base,
        &"--quiet",
    ]));
    let t = tsv(&base.with_extension("tsv"));
    let recipes: Vec<&str> = t[1..].iter().map(|r| r[2].as_str()).collect();
    assert_eq!(recipes.len(), 3, "{recipes:?}");
    assert!(
        recipes[0].contains("svm")
            && recipes[1].contains("layers gac)")
            && recipes[2].contains("layers gac:4,rbf"),
        "{recipes:?}"
    );
    assert!(t[1..]
        .iter()
        .all(|r| r[3] == "blobby" && r[4] == "cow" && r[5] == "12"));
    let j: serde_json::Value =
        serde_json::from_slice(&std::fs::read(base.with_extension("json")).unwrap()).unwrap();
    assert_eq!(j["settings"]["protocol"], "split");
    assert_eq!(j["settings"]["folds"], 4);
    assert_eq!(j["settings"]["validation_folds"], 1);
    // Every row tested once per repetition: the pooled confusion counts the pair's 12.
    for r in &t[1..] {
        let pooled: usize = r[18..22].iter().map(|v| v.parse::<usize>().unwrap()).sum();
        assert_eq!(pooled, 12);
    }

    // Bad options are one line each.
    for (args, says) in [
        (vec!["--split", "90/5/6"], "summing to 100"),
        (vec!["--pairs", "blobby:dog"], "dog"),
        (vec!["--pairs", "blobby"], "A:B"),
        (vec!["--landmarks", "30"], "25 landmarks"),
    ] {
        let mut a: Vec<&dyn AsRef<std::ffi::OsStr>> =
            vec![&"shapes", &"classify", &out, &"-o", &base];
        for x in &args {
            a.push(x);
        }
        let e = err(&run(&a));
        assert!(e.contains(says), "{args:?}: {e}");
    }
}

#[test]
fn a_point_cloud_gets_landmarks_and_points_but_no_spectral_features() {
    let dir = tempfile::tempdir().unwrap();
    let manifest = dir.path().join("m.tsv");
    std::fs::write(
        &manifest,
        format!(
            "id\tmesh\tlabel\nkitten\t{}\tcloud\ncow\t{}\tmesh\n",
            data("cgal/kitten.xyz").display(),
            data("cgal/cow.off").display()
        ),
    )
    .unwrap();
    let out = dir.path().join("run");
    ok(&run_shapes(&manifest, &out));
    let rows = tsv(&out.join("shapes.tsv"));
    assert_eq!(rows[1][5], "point cloud");
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("shapes/kitten/summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["spectral"], false);
    assert!(out.join("shapes/kitten/landmarks.tsv").is_file());
    assert!(!out.join("shapes/kitten/siwks.npy").exists());
    assert!(out.join("points.npy").is_file());
    let e = err(&run(&[
        &"shapes",
        &"classify",
        &out,
        &"--folds",
        &"2",
        &"-o",
        &dir.path().join("c"),
    ]));
    assert!(e.contains("point cloud") && e.contains("kitten"), "{e}");
    // A manifest without its columns, and unknown shapes, are one line.
    std::fs::write(&manifest, "id\tpath\nx\ty\n").unwrap();
    let e = err(&run_shapes(&manifest, &out));
    assert!(
        e.contains("id, mesh and label") && e.contains("m.tsv"),
        "{e}"
    );
}
