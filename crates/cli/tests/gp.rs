//! `spdeshape gp train|predict|cv` end to end on a feature table with a known answer.
use std::path::Path;

mod common;
use common::{err, ok, run};

/// Three classes of 8-feature rows on spheres of radii 1, 2 and 3 (noisy): not linearly
/// separable, easy for a GP on the norm. A TSV table and a label file.
fn rings(dir: &Path, per: usize, seed: u64) -> (std::path::PathBuf, std::path::PathBuf) {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut table: String = (0..8)
        .map(|j| format!("f{j}"))
        .collect::<Vec<_>>()
        .join("\t");
    table.push('\n');
    let mut labels = String::from("# class of each row\n");
    for (c, name) in ["alpha", "beta", "gamma"].iter().enumerate() {
        for _ in 0..per {
            let v: Vec<f64> = (0..8).map(|_| rng.random::<f64>() - 0.5).collect();
            let norm = v.iter().map(|a| a * a).sum::<f64>().sqrt();
            let r = 1.0 + c as f64 + 0.3 * (rng.random::<f64>() - 0.5);
            let row: Vec<String> = v.iter().map(|a| format!("{:.6}", a / norm * r)).collect();
            table.push_str(&row.join("\t"));
            table.push('\n');
            labels.push_str(name);
            labels.push('\n');
        }
    }
    let (x, y) = (
        dir.join(format!("x{seed}.tsv")),
        dir.join(format!("y{seed}.txt")),
    );
    std::fs::write(&x, table).unwrap();
    std::fs::write(&y, labels).unwrap();
    (x, y)
}

/// `gp train X --labels Y` with the test's model and training settings, output `out`.
type Arg<'a> = &'a dyn AsRef<std::ffi::OsStr>;

fn train_args<'a>(x: Arg<'a>, y: Arg<'a>, out: Arg<'a>) -> Vec<Arg<'a>> {
    vec![
        &"gp",
        &"train",
        x,
        &"--labels",
        y,
        &"--layers",
        &"gac:4,rbf",
        &"--inducing",
        &"16",
        &"--epochs",
        &"150",
        &"--batch-size",
        &"60",
        &"--lr",
        &"0.02",
        &"-o",
        out,
    ]
}

/// `gp cv` of the rings with the test's training settings and `protocol` (folds or split):
/// what it printed and its JSON report.
fn cross_validate(x: Arg, y: Arg, protocol: &[Arg], report: &Path) -> (String, serde_json::Value) {
    let mut args: Vec<Arg> = vec![&"gp", &"cv", x, &"--labels", y];
    args.extend_from_slice(&[
        &"--inducing",
        &"12",
        &"--epochs",
        &"100",
        &"--batch-size",
        &"60",
        &"--lr",
        &"0.02",
    ]);
    args.extend_from_slice(protocol);
    args.extend_from_slice(&[&"--predict-samples", &"10", &"-o", &report]);
    let out = ok(&run(&args));
    let r = serde_json::from_slice(&std::fs::read(report).unwrap()).unwrap();
    (out, r)
}

/// The sum of a CV report's pooled confusion matrix: every row tested once.
fn pooled(r: &serde_json::Value) -> u64 {
    r["pooled_matrix"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|row| row.as_array().unwrap().iter().map(|c| c.as_u64().unwrap()))
        .sum()
}

#[test]
fn train_predict_and_cross_validate_a_deep_gp_classifier() {
    let dir = tempfile::tempdir().unwrap();
    let (x, y) = rings(dir.path(), 40, 1);
    let (xt, yt) = rings(dir.path(), 20, 2);
    let model = dir.path().join("model.json");
    let curve = dir.path().join("curve.png");
    let mut args = train_args(&x, &y, &model);
    args.extend([&"--curve" as Arg, &curve]);
    let out = ok(&run(&args));
    assert!(out.contains("120 rows of 8 features"), "{out}");
    let png = std::fs::read(&curve).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let file: serde_json::Value = serde_json::from_slice(&std::fs::read(&model).unwrap()).unwrap();
    assert_eq!(
        file["labels"],
        serde_json::json!(["alpha", "beta", "gamma"])
    );
    let elbo = file["elbo"].as_array().unwrap();
    assert_eq!(elbo.len(), 150);
    assert!(elbo[149].as_f64().unwrap() > elbo[0].as_f64().unwrap());
    // Predictions on held-out rows.
    let pred = dir.path().join("pred.tsv");
    ok(&run(&[
        &"gp",
        &"predict",
        &model,
        &xt,
        &"-o",
        &pred,
        &"--samples",
        &"30",
    ]));
    let text = std::fs::read_to_string(&pred).unwrap();
    let truth: Vec<String> = std::fs::read_to_string(&yt)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(String::from)
        .collect();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "row\tlabel\tp_alpha\tp_beta\tp_gamma"
    );
    let mut right = 0;
    for (i, l) in lines.enumerate() {
        let f: Vec<&str> = l.split('\t').collect();
        let p: f64 = f[2..].iter().map(|v| v.parse::<f64>().unwrap()).sum();
        assert!((p - 1.0).abs() < 1e-9);
        right += usize::from(f[1] == truth[i]);
    }
    assert!(
        right as f64 / truth.len() as f64 > 0.8,
        "{right} of {} right",
        truth.len()
    );
    // The same seed gives the same model file.
    let again = dir.path().join("again.json");
    let mut args = train_args(&x, &y, &again);
    args.push(&"-q");
    ok(&run(&args));
    assert_eq!(
        std::fs::read(&model).unwrap(),
        std::fs::read(&again).unwrap()
    );
    // Cross-validation, with the report as JSON.
    let report = dir.path().join("cv.json");
    let (out, r) = cross_validate(&x, &y, &[&"--folds", &"4"], &report);
    assert!(out.contains("4-fold CV") && out.contains("AUC"), "{out}");
    // The common report: ACC and AUC of the out-of-fold class probabilities.
    assert!(r["mean"]["acc"].as_f64().unwrap() > 0.8, "{r}");
    assert!(r["mean"]["auc"].as_f64().unwrap() > 0.8, "{r}");
    assert_eq!(r["labels"].as_array().unwrap().len() as u64, r["classes"]);
    assert_eq!(pooled(&r), 120);
    // The thesis's split protocol: 80/10/10 is 10 folds, each row tested once, training
    // stopped on the next fold.
    let protocol: [Arg; 4] = [&"--split", &"80/10/10", &"--patience", &"10"];
    let (out, r) = cross_validate(&x, &y, &protocol, &report);
    assert!(out.contains("80/10/10 split (10 folds)"), "{out}");
    assert!(r["mean"]["acc"].as_f64().unwrap() > 0.8, "{r}");
    assert_eq!(r["estimator"]["training"]["patience"], 10);
    assert_eq!(pooled(&r), 120);
    let e = err(&run(&[
        &"gp",
        &"cv",
        &x,
        &"--labels",
        &y,
        &"--split",
        &"90/5",
    ]));
    assert!(e.contains("--split") && e.contains("90/5"), "{e}");
}

#[test]
fn gp_errors_are_one_line_and_leave_no_model() {
    let dir = tempfile::tempdir().unwrap();
    let (x, _) = rings(dir.path(), 10, 3);
    let short = dir.path().join("short.txt");
    std::fs::write(&short, "a\nb\n").unwrap();
    let model = dir.path().join("m.json");
    let e = err(&run(&[
        &"gp",
        &"train",
        &x,
        &"--labels",
        &short,
        &"-o",
        &model,
    ]));
    assert!(e.contains("2 labels") && e.contains("30 rows"), "{e}");
    assert!(!model.exists());
    let labels = dir.path().join("y3.txt");
    let e = err(&run(&[
        &"gp",
        &"train",
        &x,
        &"--labels",
        &labels,
        &"--layers",
        &"gac:10,foo",
        &"-o",
        &model,
    ]));
    assert!(e.contains("unknown kernel `foo`"), "{e}");
    let e = err(&run(&[
        &"gp",
        &"train",
        &x,
        &"--labels",
        &labels,
        &"--task",
        &"regress",
        &"-o",
        &model,
    ]));
    assert!(e.contains("`alpha` is not a finite number"), "{e}");
    assert!(!model.exists());
    let e = err(&run(&[&"gp", &"predict", &x, &x, &"-o", &model]));
    assert!(e.contains("not a model file"), "{e}");
    assert!(!model.exists());
}

/// `simulate shapes A B -o OUT` with the test's small settings.
fn shapes_args<'a>(a: Arg<'a>, b: Arg<'a>, out: Arg<'a>) -> Vec<Arg<'a>> {
    vec![
        &"simulate",
        &"shapes",
        a,
        b,
        &"-o",
        out,
        &"--instances",
        &"4",
        &"--landmarks",
        &"6",
        &"--eigenpairs",
        &"12",
        &"--energies",
        &"20",
    ]
}

#[test]
fn simulate_shapes_writes_a_labelled_feature_set_that_gp_trains_on() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("shapes");
    let blobby = common::data("cgal/blobby.off");
    let cow = common::data("cgal/cow.off");
    let mut args = shapes_args(&blobby, &cow, &out);
    args.extend([&"--points" as Arg, &"50"]);
    let said = ok(&run(&args));
    assert!(said.contains("8 instances of 2 classes"), "{said}");
    let points = std::fs::read(out.join("points.npy")).unwrap();
    // 8 clouds of 50 points as <f8 after a header padded to a multiple of 64 bytes.
    assert!(points.len() > 8 * 150 * 8 && (points.len() - 8 * 150 * 8) % 64 == 0);
    let labels = std::fs::read_to_string(out.join("labels.txt")).unwrap();
    assert_eq!(
        labels.lines().collect::<Vec<_>>(),
        ["blobby"; 4]
            .iter()
            .chain(["cow"; 4].iter())
            .copied()
            .collect::<Vec<_>>()
    );
    for mode in ["concat", "pca_axes"] {
        assert!(out.join(format!("features_L6_{mode}.npy")).exists());
    }
    let model = dir.path().join("m.json");
    ok(&run(&[
        &"gp",
        &"train",
        &out.join("features_L6_pca_axes.npy"),
        &"--labels",
        &out.join("labels.txt"),
        &"--inducing",
        &"8",
        &"--epochs",
        &"30",
        &"--batch-size",
        &"8",
        &"--lr",
        &"0.05",
        &"-o",
        &model,
        &"-q",
    ]));
    // NN + GP on the sampled clouds: train, predict, and a table that is not clouds refused.
    let nn = dir.path().join("nn.json");
    let said = ok(&run(&[
        &"gp",
        &"train",
        &out.join("points.npy"),
        &"--labels",
        &out.join("labels.txt"),
        &"--model",
        &"nn-gp",
        &"--layers",
        &"gac",
        &"--inducing",
        &"4",
        &"--hidden",
        &"8",
        &"--net-features",
        &"4",
        &"--epochs",
        &"8",
        &"--batch-size",
        &"4",
        &"-o",
        &nn,
    ]));
    assert!(said.contains("final ELBO per row"), "{said}");
    let model_json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&nn).unwrap()).unwrap();
    assert_eq!(model_json["network"]["spec"]["points"], 50);
    assert_eq!(model_json["network"]["spec"]["features"], 4);
    let pred = dir.path().join("nn.tsv");
    ok(&run(&[
        &"gp",
        &"predict",
        &nn,
        &out.join("points.npy"),
        &"--samples",
        &"4",
        &"-o",
        &pred,
        &"-q",
    ]));
    let rows: Vec<String> = std::fs::read_to_string(&pred)
        .unwrap()
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(rows[0], "row\tlabel\tp_blobby\tp_cow");
    assert_eq!(rows.len(), 9);
    // The same with PointNet++ (`--network pointnet2`): its kind in the file, predictions.
    let nn2 = dir.path().join("nn2.json");
    ok(&run(&[
        &"gp",
        &"train",
        &out.join("points.npy"),
        &"--labels",
        &out.join("labels.txt"),
        &"--model",
        &"nn-gp",
        &"--network",
        &"pointnet2",
        &"--inducing",
        &"4",
        &"--hidden",
        &"8",
        &"--net-features",
        &"4",
        &"--epochs",
        &"4",
        &"--batch-size",
        &"4",
        &"-o",
        &nn2,
        &"-q",
    ]));
    let model_json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&nn2).unwrap()).unwrap();
    assert_eq!(model_json["network"]["spec"]["kind"], "pointnet2");
    let pred2 = dir.path().join("nn2.tsv");
    ok(&run(&[
        &"gp",
        &"predict",
        &nn2,
        &out.join("points.npy"),
        &"-o",
        &pred2,
        &"-q",
    ]));
    assert_eq!(std::fs::read_to_string(&pred2).unwrap().lines().count(), 9);
    let bad_pred = dir.path().join("bad.tsv");
    let e = err(&run(&[
        &"gp",
        &"predict",
        &nn,
        &out.join("features_L6_pca_axes.npy"),
        &"-o",
        &bad_pred,
    ]));
    assert!(e.contains("takes 150 (clouds of x, y, z per point)"), "{e}");
    assert!(!bad_pred.exists());
    let e = err(&run(&[
        &"gp",
        &"train",
        &out.join("points.npy"),
        &"--labels",
        &out.join("labels.txt"),
        &"--model",
        &"nn-gp",
        &"--task",
        &"regress",
        &"-o",
        &dir.path().join("r.json"),
    ]));
    assert!(e.contains("classifies clouds"), "{e}");
    // The same seed gives the same set.
    let again = dir.path().join("again");
    let mut args = shapes_args(&blobby, &cow, &again);
    args.push(&"-q");
    ok(&run(&args));
    assert_eq!(
        std::fs::read(out.join("features_L6_concat.npy")).unwrap(),
        std::fs::read(again.join("features_L6_concat.npy")).unwrap()
    );
    // A template that is not a surface: one line, nothing written.
    let bad = dir.path().join("bad");
    let e = err(&run(&[
        &"simulate",
        &"shapes",
        &blobby,
        &common::data("cgal_tet/sphere_demo.mesh"),
        &"-o",
        &bad,
    ]));
    assert!(e.contains("triangle surface"), "{e}");
    assert!(!bad.exists());
}
