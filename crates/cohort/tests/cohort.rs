//! Cohorts with a known answer: simulated from fsaverage5, run through the library pipeline
//! (needs a TetGen executable; `.ci/run` installs Debian's), classified.
use std::path::Path;

use spdeshape_cohort::{
    classify, read_region, run_cohort, simulate_cohort, summarize, thickness_t, ClassifySettings,
    Event, FeatureKind, InProcess, Manifest, SimulateSettings,
};
use spdeshape_learn::CvParams;
use spdeshape_pipeline::SubjectSettings;
use spdeshape_testkit::data;

fn sim(dir: &Path, per_group: usize, effect: f64) -> std::path::PathBuf {
    let mut s = SimulateSettings::new(
        data("fsaverage5/pial_right.gii.gz"),
        data("fsaverage5/white_right.gii.gz"),
        dir.to_path_buf(),
    );
    s.per_group = per_group;
    s.effect = effect;
    simulate_cohort(&s).unwrap()
}

/// A cohort folder without the pipeline: each simulated subject's `thickness.shape.gii` is
/// the pial-white distance per vertex (what the thinning changes), plus a `summary.json`.
fn proxy_cohort(sim_dir: &Path, manifest: &Path, out: &Path) -> Manifest {
    let m = Manifest::read(manifest).unwrap();
    for s in &m.subjects {
        let p =
            spdeshape_pipeline::read_surface(&sim_dir.join(format!("{}.pial.gii", s.id))).unwrap();
        let w =
            spdeshape_pipeline::read_surface(&sim_dir.join(format!("{}.white.gii", s.id))).unwrap();
        let t: Vec<f64> = p
            .vertices()
            .iter()
            .zip(w.vertices())
            .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt())
            .collect();
        let d = spdeshape_cohort::subject_dir(out, &s.id);
        std::fs::create_dir_all(&d).unwrap();
        let mut fs = spdeshape_mesh::Fields::new(t.len(), false);
        fs.insert(spdeshape_mesh::Field::scalar("thickness", t))
            .unwrap();
        spdeshape_io::write(
            &d.join("thickness.shape.gii"),
            &spdeshape_io::Data::Fields(fs),
            &Default::default(),
        )
        .unwrap();
        std::fs::write(d.join("summary.json"), "{\"seconds\": 0}").unwrap();
    }
    summarize(&m, out).unwrap();
    m
}

fn thickness_settings(folds: usize, repeats: usize) -> ClassifySettings {
    let mut s = ClassifySettings::new(vec![FeatureKind::Thickness], vec!["AD".into(), "CU".into()]);
    s.landmarks = vec![0];
    s.cv = CvParams {
        folds,
        repeats,
        ..Default::default()
    };
    s
}

#[test]
fn a_strong_thinning_is_classified_and_no_effect_is_at_chance() {
    for (effect, seed_dir) in [(0.4, "strong"), (0.0, "none")] {
        let d = tempfile::tempdir().unwrap();
        let simd = d.path().join(seed_dir);
        let manifest = sim(&simd, 20, effect);
        let out = d.path().join("cohort");
        proxy_cohort(&simd, &manifest, &out);
        let r = classify(&out, &thickness_settings(5, 5)).unwrap();
        let row = &r.rows[0];
        assert_eq!(
            (row.n, row.positives, row.positive.as_str()),
            (40, 20, "AD")
        );
        // Binomial bound: 3 standard deviations of one repetition's accuracy at p = 1/2.
        let bound = 3.0 * (0.25f64 / 40.0).sqrt();
        if effect > 0.0 {
            assert!(row.acc.0 >= 0.9 && row.auc.0 >= 0.95, "{row:?}");
            // Any per-vertex file works the same way; thickness by its file name is the same.
            let mut fs = thickness_settings(5, 5);
            fs.features = vec![FeatureKind::Field];
            fs.field = Some("thickness.shape.gii".into());
            let f = classify(&out, &fs).unwrap();
            assert_eq!((f.rows[0].features, f.rows[0].acc), ("field", row.acc));
        } else {
            assert!((row.acc.0 - 0.5).abs() < bound, "{:?}", row.acc);
            assert!((row.auc.0 - 0.5).abs() < bound, "{:?}", row.auc);
        }
    }
}

#[test]
fn simulated_cohort_through_the_pipeline_finds_the_thinned_region_and_resumes() {
    if spdeshape_testkit::tetgen(
        "simulated_cohort_through_the_pipeline_finds_the_thinned_region_and_resumes",
    )
    .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let simd = d.path().join("sim");
    let manifest = Manifest::read(&sim(&simd, 4, 0.5)).unwrap();
    let out = d.path().join("cohort");
    let mut template = SubjectSettings::new("".into(), "".into(), "".into());
    template.gm.max_volume = Some(20.0);
    template.eigenpairs = 12;
    template.landmarks = 20;
    let runner = InProcess { template };
    let summary = run_cohort(&manifest, &out, &runner, 2, &|_| {}).unwrap();
    assert!(
        summary.unfinished().is_empty(),
        "{:?}",
        summary.unfinished()
    );
    for r in &summary.rows {
        let q = &r.qc;
        assert!(
            q.tets.unwrap() > 10_000 && q.min_quality.unwrap() > 0.0,
            "{q:?}"
        );
        assert!(q.max_residual.unwrap() < 1e-8, "{q:?}");
        let (lo, mean, hi) = (
            q.thickness_min.unwrap(),
            q.thickness_mean.unwrap(),
            q.thickness_max.unwrap(),
        );
        assert!(
            0.0 < lo && lo < mean && mean < hi && (1.5..3.5).contains(&mean),
            "{q:?}"
        );
        assert_eq!(r.extra[0].0, "effect");
    }
    // The thickness t-map (AD minus CU) is most negative inside the thinned region.
    let t = thickness_t(&out, &thickness_settings(4, 2), "AD", "CU").unwrap();
    let w = read_region(&simd).unwrap();
    let mut order: Vec<usize> = (0..t.len()).filter(|&v| t[v].is_finite()).collect();
    order.sort_by(|&a, &b| t[a].total_cmp(&t[b]));
    let top = &order[..100];
    let inside = top.iter().filter(|&&v| w[v] > 0.1).count();
    let share = w.iter().filter(|&&x| x > 0.1).count() as f64 / w.len() as f64;
    assert!(inside >= 80, "{inside} of the 100 most thinned vertices are in the region ({share:.3} of all vertices are)");
    // Classification of the real pipeline's thickness.
    let r = classify(&out, &thickness_settings(4, 2)).unwrap();
    assert!(r.rows[0].acc.0 >= 0.75, "{:?}", r.rows[0]);
    // A rerun skips every subject and writes the same summary.
    let before = std::fs::read(out.join("cohort.json")).unwrap();
    let skipped = std::sync::atomic::AtomicUsize::new(0);
    run_cohort(&manifest, &out, &runner, 2, &|e| {
        if let Event::Done { skipped: true, .. } = e {
            skipped.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        }
    })
    .unwrap();
    assert_eq!(skipped.into_inner(), 8);
    assert_eq!(before, std::fs::read(out.join("cohort.json")).unwrap());
}

#[test]
fn a_bad_subject_is_recorded_and_the_others_finish() {
    if spdeshape_testkit::tetgen("a_bad_subject_is_recorded_and_the_others_finish").is_none() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let bad = d.path().join("bad.gii");
    std::fs::write(&bad, b"<?xml version=\"1.0\"?><GIFTI").unwrap();
    let text = format!(
        "id\tpial\twhite\tlabel\nok\t{}\t{}\tCU\nbroken\t{}\t{}\tAD\nmissing\t/nonexistent/p.gii\t/nonexistent/w.gii\tAD\n",
        data("fsaverage5/pial_right.gii.gz").display(),
        data("fsaverage5/white_right.gii.gz").display(),
        bad.display(),
        bad.display()
    );
    let mpath = d.path().join("m.tsv");
    std::fs::write(&mpath, text).unwrap();
    let m = Manifest::read(&mpath).unwrap();
    let mut template = SubjectSettings::new("".into(), "".into(), "".into());
    template.gm.max_volume = Some(20.0);
    template.eigenpairs = 6;
    template.landmarks = 5;
    let out = d.path().join("c");
    let s = run_cohort(&m, &out, &InProcess { template }, 3, &|_| {}).unwrap();
    let status: Vec<&str> = s.rows.iter().map(|r| r.status.as_str()).collect();
    assert_eq!(status, ["done", "failed", "failed"]);
    assert!(
        s.rows[1].error.as_deref().unwrap().contains("bad.gii"),
        "{:?}",
        s.rows[1].error
    );
    assert!(
        s.rows[2]
            .error
            .as_deref()
            .unwrap()
            .contains("/nonexistent/p.gii"),
        "{:?}",
        s.rows[2].error
    );
    let tsv = std::fs::read_to_string(out.join("cohort.tsv")).unwrap();
    assert_eq!(tsv.lines().count(), 4);
    assert!(tsv
        .lines()
        .nth(2)
        .unwrap()
        .starts_with("broken\tAD\tfailed\t"));
    // Classification needs two finished subjects per group.
    let e = classify(&out, &thickness_settings(2, 1))
        .unwrap_err()
        .to_string();
    assert!(e.contains("group AD has 0 finished subjects"), "{e}");
}

#[test]
fn three_groups_give_every_pair_and_their_mean() {
    let d = tempfile::tempdir().unwrap();
    let simd = d.path().join("sim");
    let mut s = SimulateSettings::new(
        data("fsaverage5/pial_right.gii.gz"),
        data("fsaverage5/white_right.gii.gz"),
        simd.clone(),
    );
    s.groups = vec!["AD".into(), "MCI".into(), "CU".into()];
    s.per_group = 8;
    s.effect = 0.4;
    let manifest = simulate_cohort(&s).unwrap();
    let out = d.path().join("cohort");
    proxy_cohort(&simd, &manifest, &out);
    let mut cs = thickness_settings(4, 2);
    cs.groups = s.groups.clone();
    let r = classify(&out, &cs).unwrap();
    let pairs: Vec<(&str, &str)> = r
        .rows
        .iter()
        .map(|r| (r.positive.as_str(), r.negative.as_str()))
        .collect();
    assert_eq!(
        pairs,
        [
            ("AD", "MCI"),
            ("AD", "CU"),
            ("MCI", "CU"),
            ("mean", "3 pairs")
        ]
    );
    // Only AD is thinned: AD separates from both, MCI and CU do not separate.
    assert!(
        r.rows[0].acc.0 > 0.85 && r.rows[1].acc.0 > 0.85,
        "{:?}",
        &r.rows[..2]
    );
    assert!(r.rows[2].auc.0 < 0.85, "{:?}", r.rows[2]);
    let mean = (r.rows[0].acc.0 + r.rows[1].acc.0 + r.rows[2].acc.0) / 3.0;
    assert!((r.rows[3].acc.0 - mean).abs() < 1e-12);
}

#[test]
fn cohort_classify_runs_a_deep_gp_in_the_same_cross_validation_as_the_svm() {
    use spdeshape_cohort::ClassifierName;
    use spdeshape_gp::{parse_layers, TrainOptions};
    for (effect, name) in [(0.4, "strong"), (0.0, "none")] {
        let d = tempfile::tempdir().unwrap();
        let simd = d.path().join(name);
        let manifest = sim(&simd, 20, effect);
        let out = d.path().join("cohort");
        let m = proxy_cohort(&simd, &manifest, &out);
        let mut s = thickness_settings(5, 2);
        s.landmarks = vec![200, 0];
        // The exported tables: rows in the order of the cohort, one per landmark count.
        let t = spdeshape_cohort::feature_tables(&out, &s).unwrap();
        let ids: Vec<&str> = m.subjects.iter().map(|s| s.id.as_str()).collect();
        assert_eq!(t.ids, ids);
        assert_eq!(t.labels.iter().filter(|&&g| g == 0).count(), 20);
        assert_eq!(
            t.tables
                .iter()
                .map(|t| (t.landmarks, t.x.ncols()))
                .collect::<Vec<_>>(),
            [(200, 200), (0, 10242)]
        );
        // `--classifier dgp,svm --layers rbf` at 200 template vertices.
        s.landmarks = vec![200];
        s.classifiers = vec![ClassifierName::Dgp, ClassifierName::Svm];
        s.gp.spec.layers = parse_layers("rbf").unwrap();
        s.gp.spec.inducing = 16;
        s.gp.training = TrainOptions {
            epochs: 100,
            batch_size: 32,
            lr: 0.03,
            ..Default::default()
        };
        s.gp.predict_samples = 20;
        let r = classify(&out, &s).unwrap();
        assert_eq!(r.rows.len(), 2);
        let (gp, svm) = (&r.rows[0], &r.rows[1]);
        assert!(
            gp.recipe.starts_with("standardize + dgp(layers rbf"),
            "{}",
            gp.recipe
        );
        assert_eq!((gp.n, gp.positives, gp.positive.as_str()), (40, 20, "AD"));
        // Same folds, same samples: the pooled matrices count every sample once per repeat.
        assert_eq!(gp.pooled.iter().sum::<usize>(), 80);
        assert_eq!(gp.pooled[0] + gp.pooled[1], 40);
        assert!(!gp.roc.is_empty() && gp.auc.0.is_finite());
        assert!(r.settings["gp"]["spec"]["inducing"] == 16, "{}", r.settings);
        eprintln!(
            "effect {effect}: GP ACC {:.3} AUC {:.3}, SVM ACC {:.3} AUC {:.3}",
            gp.acc.0, gp.auc.0, svm.acc.0, svm.auc.0
        );
        let bound = 3.0 * (0.25f64 / 40.0).sqrt();
        if effect > 0.0 {
            assert!(
                gp.acc.0 >= 0.9 && gp.auc.0 >= 0.9,
                "{:?} {:?}",
                gp.acc,
                gp.auc
            );
        } else {
            assert!((gp.acc.0 - 0.5).abs() < bound, "{:.3}", gp.acc.0);
        }
    }
}

/// A native simulated cohort (each subject its own triangulation, in a FreeSurfer
/// SUBJECTS_DIR) through `cohort manifest`, the pipeline with decimation on, and the
/// template: our own thickness, resampled through each subject's sphere.
fn native_cohort(dir: &Path, per_group: usize, effect: f64) -> (std::path::PathBuf, Manifest) {
    let simd = dir.join("sim");
    let mut s = SimulateSettings::new(
        data("fsaverage5/pial_left.gii.gz"),
        data("fsaverage5/white_left.gii.gz"),
        simd.clone(),
    );
    s.per_group = per_group;
    s.effect = effect;
    s.native = Some(spdeshape_cohort::simulate::Native::new(data(
        "fsaverage5/sphere_left.gii.gz",
    )));
    let labels = simulate_cohort(&s).unwrap();
    let m = spdeshape_cohort::freesurfer::manifest_from_subjects_dir(
        &simd.join("subjects"),
        None,
        &["lh"],
        Some(&labels),
    )
    .unwrap();
    assert_eq!((m.subjects, m.rows), (2 * per_group, 2 * per_group));
    let mpath = dir.join("cohort.tsv");
    std::fs::write(&mpath, &m.text).unwrap();
    let manifest = Manifest::read(&mpath).unwrap();
    // Every subject has a vertex count of its own.
    let counts: std::collections::BTreeSet<usize> = manifest
        .subjects
        .iter()
        .map(|s| {
            spdeshape_pipeline::read_surface(&s.pial)
                .unwrap()
                .n_vertices()
        })
        .collect();
    assert!(counts.len() > per_group, "{counts:?}");
    let mut template = SubjectSettings::new("".into(), "".into(), "".into());
    template.gm.faces = Some(8000);
    template.gm.max_volume = Some(20.0);
    template.eigenpairs = 12;
    template.landmarks = 20;
    let out = dir.join("study");
    let summary = run_cohort(&manifest, &out, &InProcess { template }, 2, &|_| {}).unwrap();
    assert!(
        summary.unfinished().is_empty(),
        "{:?}",
        summary.unfinished()
    );
    (simd, manifest)
}

#[test]
fn a_native_cohort_is_compared_on_the_template_with_our_own_thickness() {
    if spdeshape_testkit::tetgen(
        "a_native_cohort_is_compared_on_the_template_with_our_own_thickness",
    )
    .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let (simd, manifest) = native_cohort(d.path(), 8, 0.35);
    let out = d.path().join("study");
    // Every cortex vertex of every subject has a finite positive thickness, the medial wall
    // (and only it) is NaN: the label's cortex less the few border vertices the mesh's cut
    // left out, which the mesh records.
    for s in &manifest.subjects {
        let sdir = spdeshape_cohort::subject_dir(&out, &s.id);
        let t = spdeshape_cohort::features::read_field(&sdir, "thickness.shape.gii").unwrap();
        let label = spdeshape_pipeline::read_cortex(s.mask.as_ref().unwrap(), t.len()).unwrap();
        let mesh = spdeshape_pipeline::read_tet(&sdir.join("gm.vtu")).unwrap();
        let cortex =
            spdeshape_mesh::decode_ranges(&mesh.metadata["spdeshape:input_cortex"], t.len())
                .unwrap();
        let cut = (0..t.len()).filter(|&v| label[v] && !cortex[v]).count();
        assert!(
            (0..t.len()).all(|v| !cortex[v] || label[v]) && cut < 20,
            "{cut}"
        );
        for (v, (&x, &c)) in t.iter().zip(&cortex).enumerate() {
            assert_eq!(x.is_nan(), !c, "subject {} vertex {v}: {x}", s.id);
            assert!(!c || x > 0.0, "subject {} vertex {v}: {x}", s.id);
        }
    }
    // Without a template, vertex i of two subjects is no common place: refused.
    let e = classify(&out, &thickness_settings(4, 2))
        .unwrap_err()
        .to_string();
    assert!(e.contains("pass --template"), "{e}");
    let mut s = thickness_settings(4, 2);
    s.template = Some(spdeshape_cohort::TemplateSource {
        path: simd.join("template"),
        mask: None,
    });
    let r = classify(&out, &s).unwrap();
    assert!(r.rows[0].acc.0 >= 0.85, "{:?}", r.rows[0]);
    let acc_barycentric = r.rows[0].acc;
    assert!(
        r.settings["correspondence"]
            .as_str()
            .unwrap()
            .contains("template"),
        "{}",
        r.settings
    );
    // The t-map is on the template's vertices; its most negative vertices lie in the
    // thinned region (region.npy is on the template's vertices too).
    let t = thickness_t(&out, &s, "AD", "CU").unwrap();
    let w = read_region(&simd).unwrap();
    assert_eq!(t.len(), w.len());
    let mut order: Vec<usize> = (0..t.len()).filter(|&v| t[v].is_finite()).collect();
    order.sort_by(|&a, &b| t[a].total_cmp(&t[b]));
    let inside = order[..100].iter().filter(|&&v| w[v] > 0.1).count();
    assert!(
        inside >= 80,
        "{inside} of the 100 most negative t in the region"
    );
    // Nearest-vertex resampling and smoothing find it as well.
    s.resample = spdeshape_cohort::Resample::Nearest;
    s.fwhm = 10.0;
    let r = classify(&out, &s).unwrap();
    assert!(r.rows[0].acc.0 >= 0.85, "{:?}", r.rows[0]);
    eprintln!("native cohort: thickness ACC {acc_barycentric:?} (barycentric), nearest + FWHM 10: {:?}; {inside} of the 100 most negative t in the region", r.rows[0].acc);
    // SIWKS at template vertices: row k is the same place in every subject, so two
    // subjects' descriptors agree better at the same template vertex than at different ones
    // (each subject's mesh, numbering and deformation are its own).
    let mut s = thickness_settings(4, 2);
    s.features = vec![FeatureKind::Siwks];
    s.landmarks = vec![20];
    s.mode = spdeshape_learn::Mode::Concat;
    s.descriptors_at = spdeshape_cohort::Sites::Template;
    s.template = Some(spdeshape_cohort::TemplateSource {
        path: simd.join("template"),
        mask: None,
    });
    let t = spdeshape_cohort::feature_tables(&out, &s).unwrap();
    let x = &t.tables[0].x;
    let rows = 20 - t.tables[0].dropped;
    assert!(
        rows >= 18 && x.ncols() == rows * 100,
        "{} columns",
        x.ncols()
    );
    let dist = |a: usize, ka: usize, b: usize, kb: usize| {
        (0..100)
            .map(|e| (x[(a, ka * 100 + e)] - x[(b, kb * 100 + e)]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let (mut same, mut other) = (0.0, 0.0);
    let n = x.nrows();
    for a in 0..n {
        for b in 0..n {
            if a != b {
                for k in 0..rows {
                    same += dist(a, k, b, k);
                    other += dist(a, k, b, (k + 1) % rows);
                }
            }
        }
    }
    eprintln!(
        "SIWKS across subjects: same template vertex {same:.3}, neighbouring entries {other:.3}"
    );
    assert!(same < 0.5 * other, "{same} against {other}");
    // Where do the groups differ: the FWE-significant vertices lie in the thinned region,
    // and TFCE finds at least as many as the maximum |t|.
    let mut st = spdeshape_cohort::StatsSettings::new(
        FeatureKind::Thickness,
        vec!["AD".into(), "CU".into()],
    );
    st.template = Some(spdeshape_cohort::TemplateSource {
        path: simd.join("template"),
        mask: None,
    });
    st.covariates = vec!["age".into()];
    st.inference.permutations = 500;
    let r = spdeshape_cohort::group_stats(&out, &st, &|_| {}).unwrap();
    let inf = &r.inference;
    assert_eq!((inf.permutations, inf.exhaustive), (500, false));
    // The thinned region: where the simulation's weight is not 0 (it is cut below 0.01).
    let precision = |p: &[f64]| {
        let sig: Vec<usize> = (0..p.len()).filter(|&v| p[v] < 0.05).collect();
        let inside = sig.iter().filter(|&&v| w[v] > 0.0).count();
        (sig.len(), inside as f64 / sig.len().max(1) as f64)
    };
    let (n_t, prec_t) = precision(&inf.p_fwe);
    let (n_tfce, prec_tfce) = precision(&inf.tfce_p_fwe);
    eprintln!("FWE p < 0.05: max-t {n_t} vertices (precision {prec_t:.3}), TFCE {n_tfce} (precision {prec_tfce:.3}); {} clusters", inf.clusters.len());
    assert!(n_t > 0 && prec_t >= 0.9, "{n_t} {prec_t}");
    assert!(n_tfce >= n_t && prec_tfce >= 0.9, "{n_tfce} {prec_tfce}");
    // The thinning makes AD thinner: negative t at the significant vertices.
    assert!((0..w.len())
        .filter(|&v| inf.p_fwe[v] < 0.05)
        .all(|v| inf.maps.t[v] < 0.0));
    let c = inf
        .clusters
        .iter()
        .find(|c| c.p_fwe < 0.05)
        .expect("a significant cluster");
    assert_eq!(c.sign, -1);
    assert!(
        w[c.peak as usize] > 0.1,
        "peak {} outside the region",
        c.peak
    );
    let base = d.path().join("stats");
    let files = spdeshape_cohort::write_stats(&base, &st, &r, Some(&out))
        .unwrap()
        .files;
    assert!(files
        .iter()
        .any(|f| f.ends_with("stats.tfce_p_fwe.shape.gii")));
    let png = std::fs::read(d.path().join("stats.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(page.contains("Where the groups differ") && page.contains("data:image/png;base64,"));
    assert!(page.contains("<td>-</td>"), "the cluster table");
    let t = spdeshape_cohort::features::read_field(d.path(), "stats.t.shape.gii").unwrap();
    assert_eq!(t.len(), 10242);
    assert_eq!(
        t.iter().filter(|x| x.is_nan()).count(),
        inf.maps.t.iter().filter(|x| x.is_nan()).count()
    );
    // An annotation of the template in FreeSurfer's format (written here byte by byte, new
    // colour-table format): "thinned" where the simulation thinned, "rest" elsewhere.
    let annot = d.path().join("lh.sim.annot");
    std::fs::write(
        &annot,
        annot_bytes(&w.iter().map(|&x| x > 0.1).collect::<Vec<_>>()),
    )
    .unwrap();
    let a = spdeshape_io::read_annot(&annot).unwrap();
    assert_eq!(a.names, ["rest", "thinned"]);
    st.annot = Some(annot.clone());
    let files = spdeshape_cohort::write_stats(&base, &st, &r, Some(&out))
        .unwrap()
        .files;
    let tsv = std::fs::read_to_string(
        files
            .iter()
            .find(|f| f.ends_with("stats.clusters.tsv"))
            .unwrap(),
    )
    .unwrap();
    let first = tsv
        .lines()
        .find(|l| l.contains("\t-\t"))
        .expect("a negative cluster");
    let sig = tsv
        .lines()
        .skip(1)
        .find(|l| l.split('\t').nth(8).unwrap().parse::<f64>().unwrap() < 0.05)
        .expect("a significant cluster");
    assert!(tsv.lines().next().unwrap().ends_with("\tregion"), "{tsv}");
    assert!(sig.ends_with("\tthinned"), "{first}\n{tsv}");
    // A descriptor at every template vertex: SIWKS at its 50th energy, mapped.
    let mut ds = st.clone();
    ds.feature = FeatureKind::Siwks;
    ds.column = 50;
    ds.inference.permutations = 50;
    ds.annot = None;
    let dr = spdeshape_cohort::group_stats(&out, &ds, &|_| {}).unwrap();
    let finite = dr.inference.maps.t.iter().filter(|x| x.is_finite()).count();
    assert!(
        finite > 9000 && dr.inference.maps.t.len() == 10242,
        "{finite}"
    );
    // Region features: the mean thickness of the two regions separates the groups.
    let mut rs = thickness_settings(4, 2);
    rs.features = vec![FeatureKind::Regions];
    rs.annot = Some(annot);
    rs.template = st.template.clone();
    let rr = classify(&out, &rs).unwrap();
    assert_eq!(
        (rr.rows[0].features, rr.rows[0].feature_len),
        ("regions", 2)
    );
    assert!(rr.rows[0].acc.0 >= 0.85, "{:?}", rr.rows[0]);
}

/// A FreeSurfer annotation (new colour-table format, big-endian) of two regions, `rest`
/// (colour 10, 20, 30) and `thinned` (200, 20, 20), by `inside`.
fn annot_bytes(inside: &[bool]) -> Vec<u8> {
    let mut b = Vec::new();
    let i32be = |b: &mut Vec<u8>, x: i32| b.extend_from_slice(&x.to_be_bytes());
    let colour = |r: i32, g: i32, bl: i32| r + 256 * g + 65536 * bl;
    i32be(&mut b, inside.len() as i32);
    for (v, &x) in inside.iter().enumerate() {
        i32be(&mut b, v as i32);
        i32be(
            &mut b,
            if x {
                colour(200, 20, 20)
            } else {
                colour(10, 20, 30)
            },
        );
    }
    i32be(&mut b, 1);
    i32be(&mut b, -2);
    i32be(&mut b, 2);
    let name = b"sim.ctab\0";
    i32be(&mut b, name.len() as i32);
    b.extend_from_slice(name);
    i32be(&mut b, 2);
    for (idx, n, c) in [
        (0, &b"rest\0"[..], [10, 20, 30]),
        (1, &b"thinned\0"[..], [200, 20, 20]),
    ] {
        i32be(&mut b, idx);
        i32be(&mut b, n.len() as i32);
        b.extend_from_slice(n);
        for x in c {
            i32be(&mut b, x);
        }
        i32be(&mut b, 0);
    }
    b
}

#[test]
fn a_native_cohort_without_an_effect_is_at_chance() {
    if spdeshape_testkit::tetgen("a_native_cohort_without_an_effect_is_at_chance").is_none() {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let (simd, _) = native_cohort(d.path(), 8, 0.0);
    let mut s = thickness_settings(4, 5);
    s.template = Some(spdeshape_cohort::TemplateSource {
        path: simd.join("template"),
        mask: None,
    });
    let r = classify(&d.path().join("study"), &s).unwrap();
    // 3 binomial standard deviations of one repetition's accuracy over 16 subjects.
    let bound = 3.0 * (0.25f64 / 16.0).sqrt();
    assert!((r.rows[0].acc.0 - 0.5).abs() < bound, "{:?}", r.rows[0]);
}

#[test]
fn a_covariate_regressed_out_inside_the_folds_removes_what_it_alone_explains() {
    use spdeshape_testkit::Rng;
    let d = tempfile::tempdir().unwrap();
    let simd = d.path().join("sim");
    let manifest = sim(&simd, 15, 0.0);
    // An age column associated with the group (AD older), nothing else told apart.
    let text = std::fs::read_to_string(&manifest).unwrap();
    let mut lines = text.lines();
    let mut with_age = format!("{}\tage\n", lines.next().unwrap());
    let mut ages = Vec::new();
    for (i, l) in lines.enumerate() {
        let age = if l.contains("\tAD\t") { 72.0 } else { 60.0 } + (i % 15) as f64 * 0.8;
        ages.push(age);
        with_age.push_str(&format!("{l}\t{age}\n"));
    }
    let m2 = simd.join("manifest_age.tsv");
    std::fs::write(&m2, with_age).unwrap();
    let out = d.path().join("cohort");
    let m = proxy_cohort(&simd, &m2, &out);
    // Each subject's thickness: its own pial-white distance, thinned with age alone, plus
    // noise of its own.
    let mut rng = spdeshape_testkit::rng(7);
    for (s, age) in m.subjects.iter().zip(&ages) {
        let dir = spdeshape_cohort::subject_dir(&out, &s.id);
        let t = spdeshape_cohort::features::read_field(&dir, "thickness.shape.gii").unwrap();
        let t: Vec<f64> = t
            .iter()
            .map(|x| x - 0.01 * (age - 66.0) + 0.05 * (rng.random::<f64>() - 0.5))
            .collect();
        let mut fs = spdeshape_mesh::Fields::new(t.len(), false);
        fs.insert(spdeshape_mesh::Field::scalar("thickness", t))
            .unwrap();
        spdeshape_io::write(
            &dir.join("thickness.shape.gii"),
            &spdeshape_io::Data::Fields(fs),
            &Default::default(),
        )
        .unwrap();
    }
    let mut s = thickness_settings(5, 4);
    s.landmarks = vec![500];
    let without = classify(&out, &s).unwrap();
    s.covariates = vec!["age".into()];
    let with = classify(&out, &s).unwrap();
    eprintln!(
        "ACC without the covariate {:?}, with it {:?}",
        without.rows[0].acc, with.rows[0].acc
    );
    let bound = 3.0 * (0.25f64 / 30.0).sqrt();
    assert!(without.rows[0].acc.0 >= 0.9, "{:?}", without.rows[0]);
    assert!(
        (with.rows[0].acc.0 - 0.5).abs() < bound,
        "{:?}",
        with.rows[0]
    );
    assert_eq!(with.settings["covariates"][0], "age");
    // A categorical covariate is one-hot encoded; a missing one is an error naming it.
    s.covariates = vec!["sex".into()];
    let e = classify(&out, &s).unwrap_err().to_string();
    assert!(e.contains("\"sex\""), "{e}");
}

#[test]
fn both_hemispheres_of_a_subject_are_one_sample_with_joined_features() {
    if spdeshape_testkit::tetgen(
        "both_hemispheres_of_a_subject_are_one_sample_with_joined_features",
    )
    .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let simd = d.path().join("sim");
    let mut labels = None;
    for (side, hemi) in [("left", "lh"), ("right", "rh")] {
        let mut s = SimulateSettings::new(
            data(&format!("fsaverage5/pial_{side}.gii.gz")),
            data(&format!("fsaverage5/white_{side}.gii.gz")),
            simd.clone(),
        );
        s.per_group = 3;
        s.effect = 0.4;
        let mut n = spdeshape_cohort::simulate::Native::new(data(&format!(
            "fsaverage5/sphere_{side}.gii.gz"
        )));
        n.hemi = hemi.into();
        s.native = Some(n);
        labels = Some(simulate_cohort(&s).unwrap());
    }
    let m = spdeshape_cohort::freesurfer::manifest_from_subjects_dir(
        &simd.join("subjects"),
        None,
        &["lh", "rh"],
        labels.as_deref(),
    )
    .unwrap();
    assert_eq!((m.subjects, m.rows), (6, 12));
    let mpath = d.path().join("cohort.tsv");
    std::fs::write(&mpath, &m.text).unwrap();
    let manifest = Manifest::read(&mpath).unwrap();
    let mut template = SubjectSettings::new("".into(), "".into(), "".into());
    template.gm.faces = Some(8000);
    template.gm.max_volume = Some(20.0);
    template.eigenpairs = 8;
    template.landmarks = 10;
    let out = d.path().join("study");
    let summary = run_cohort(&manifest, &out, &InProcess { template }, 2, &|_| {}).unwrap();
    assert!(
        summary.unfinished().is_empty(),
        "{:?}",
        summary.unfinished()
    );
    let mut s = thickness_settings(3, 1);
    s.features = vec![FeatureKind::Thickness, FeatureKind::Siwks];
    s.landmarks = vec![10];
    s.template = Some(spdeshape_cohort::TemplateSource {
        path: simd.join("template"),
        mask: None,
    });
    let t = spdeshape_cohort::feature_tables(&out, &s).unwrap();
    assert_eq!(t.ids, ["AD01", "AD02", "AD03", "CU01", "CU02", "CU03"]);
    // 10 template vertices per hemisphere (less any NaN in a subject), rh numbered after lh.
    let th = &t.tables[0];
    assert_eq!(th.x.nrows(), 6);
    assert_eq!(
        th.x.ncols() + th.dropped,
        20,
        "{} columns, {} dropped",
        th.x.ncols(),
        th.dropped
    );
    assert!(th.vertices.iter().any(|&v| v < 10242) && th.vertices.iter().any(|&v| v >= 10242));
    // SIWKS at 10 landmarks of each hemisphere, each made one vector, then joined.
    let one = spdeshape_cohort::features::subject_features(
        &spdeshape_cohort::subject_dir(&out, "AD01.lh"),
        FeatureKind::Siwks,
        &[10],
        spdeshape_learn::Mode::PcaAxes,
    )
    .unwrap();
    assert_eq!(t.tables[1].x.ncols(), 2 * one[0].len());
    for (j, x) in one[0].iter().enumerate() {
        assert_eq!(t.tables[1].x[(0, j)], *x);
    }
    // The t-map covers both templates: lh then rh.
    let tmap = thickness_t(&out, &s, "AD", "CU").unwrap();
    assert_eq!(tmap.len(), 2 * 10242);
}
