//! The one-subject pipeline through the library (needs a TetGen executable; `.ci/run`
//! installs Debian's).
use spdeshape_landmarks::{KernelSpec, Method};
use spdeshape_mesh::MeshRef;
use spdeshape_pipeline::{read_tet, run_subject, StageRecord, SubjectSettings};
use spdeshape_testkit::data;

fn settings(out: &std::path::Path) -> SubjectSettings {
    let mut s = SubjectSettings::new(
        data("fsaverage5/pial_right.gii.gz"),
        data("fsaverage5/white_right.gii.gz"),
        out.to_path_buf(),
    );
    s.gm.max_volume = Some(20.0);
    s.eigenpairs = 12;
    s.landmarks = 20;
    s
}

fn ran(stages: &[StageRecord]) -> Vec<&'static str> {
    stages.iter().filter(|r| r.ran).map(|r| r.stage).collect()
}

#[test]
fn run_subject_resumes_and_reruns_only_what_a_change_affects() {
    if spdeshape_testkit::tetgen("run_subject_resumes_and_reruns_only_what_a_change_affects")
        .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("rh");
    let s = settings(&out);
    let mut heard = Vec::new();
    let first = run_subject(&s, &mut |r| heard.push(r.stage)).unwrap();
    let all = [
        "gm-mesh",
        "spectrum",
        "thickness",
        "thfs",
        "siwks",
        "landmarks",
    ];
    assert_eq!(ran(&first.stages), all);
    assert_eq!(heard, all, "the observer hears every stage in order");
    // The stored spectrum belongs to the stored mesh, and reads back with its header.
    let mesh = read_tet(&s.outputs().gm).unwrap();
    let (spec, header) =
        spdeshape_spectrum::read_spectrum(&s.outputs().spectrum, Some(MeshRef::Tet(&mesh)))
            .unwrap();
    // 12 non-null pairs and the one null pair of a connected mesh.
    assert_eq!((header.k, spec.values.len()), (13, 13));
    assert_eq!(header.mass, "consistent");
    assert!(spec.values[0].abs() < 1e-8 && spec.values[1] > 0.0);
    // Fields-only outputs have their settings beside them.
    for (f, key, want) in [
        ("siwks.settings.json", "energies", "100"),
        ("thfs.settings.json", "non_null_eigenpairs", "12"),
        ("thickness.settings.json", "fallback", "edge-walk (drop)"),
    ] {
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join(f)).unwrap()).unwrap();
        assert_eq!(v[key], want, "{f}: {v}");
    }
    // The summary on disk is the one returned.
    let disk: serde_json::Value =
        serde_json::from_slice(&std::fs::read(s.outputs().summary).unwrap()).unwrap();
    assert_eq!(disk["stages"].as_array().unwrap().len(), 6);
    // The settings the outputs depend on are recorded.
    let set = &disk["settings"];
    assert_eq!(set["mass"], "consistent");
    assert_eq!(set["non_null_eigenpairs"], 12);
    assert_eq!(set["landmarks"]["method"], "ppd");
    assert_eq!(set["landmarks"]["neighbours"], 50);
    assert_eq!(set["landmarks"]["weight"], "AbsRowSum");
    assert_eq!(set["gm_mesh"]["max_volume"], 20.0);
    // The report: every stage, every warning, the six pictures, no failure.
    let page = std::fs::read_to_string(s.outputs().report).unwrap();
    for stage in all {
        assert!(
            page.contains(&format!("<td>{stage}</td>")),
            "{stage} missing from the report"
        );
    }
    for w in &first.warnings {
        assert!(page.contains(
            &w.replace('&', "&amp;")
                .replace('<', "&lt;")
                .replace('>', "&gt;")
                .replace('"', "&quot;")
        ));
    }
    assert_eq!(
        page.matches("<img ").count(),
        6,
        "gm cut, thickness x2, tHFS, landmarks, AC"
    );
    assert!(
        !page.contains("Pictures stopped"),
        "{}",
        &page[page.find("Pictures stopped").unwrap_or(0)..][..200.min(page.len())]
    );
    assert!(
        page.contains("data:image/png;base64,iVBORw0KGgo"),
        "PNG pictures embedded"
    );
    // Nothing changed: nothing runs, and the report is not redrawn.
    let before = std::fs::metadata(s.outputs().report)
        .unwrap()
        .modified()
        .unwrap();
    let again = run_subject(&s, &mut |_| {}).unwrap();
    assert!(ran(&again.stages).is_empty(), "{:?}", ran(&again.stages));
    assert_eq!(
        std::fs::metadata(s.outputs().report)
            .unwrap()
            .modified()
            .unwrap(),
        before
    );
    // Another landmark kernel: only the landmarks run.
    let mut t = s.clone();
    t.kernel = KernelSpec::new(Method::Rbf).with_neighbours(Some(30));
    let k = run_subject(&t, &mut |_| {}).unwrap();
    assert_eq!(ran(&k.stages), ["landmarks"]);
    // Fewer SIWKS energies: only SIWKS.
    let mut u = t.clone();
    u.siwks_energies = 20;
    assert_eq!(
        ran(&run_subject(&u, &mut |_| {}).unwrap().stages),
        ["siwks"]
    );
}

#[test]
fn bad_settings_and_missing_tetgen_fail_before_any_output() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("rh");
    let mut s = settings(&out);
    s.eigenpairs = 1;
    let e = run_subject(&s, &mut |_| {}).unwrap_err().to_string();
    assert!(e.contains("at least 2 non-null eigenpairs"), "{e}");
    assert!(!out.exists());
    let mut s = settings(&out);
    s.gm.tetgen = Some("/nonexistent/tetgen".into());
    let e = run_subject(&s, &mut |_| {}).unwrap_err().to_string();
    assert!(
        e.starts_with("gm-mesh: ") && e.contains("apt-get install tetgen"),
        "{e}"
    );
    assert!(!s.outputs().gm.exists());
}

#[test]
fn stages_side_by_side_write_the_same_files_as_one_at_a_time() {
    if spdeshape_testkit::tetgen("stages_side_by_side_write_the_same_files_as_one_at_a_time")
        .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let mut side = settings(&d.path().join("side"));
    side.concurrent = true;
    let mut one = settings(&d.path().join("one"));
    one.concurrent = false;
    let mut heard = Vec::new();
    let a = run_subject(&side, &mut |r| heard.push(r.stage)).unwrap();
    let b = run_subject(&one, &mut |_| {}).unwrap();
    let order = |s: &spdeshape_pipeline::Summary| -> Vec<&'static str> {
        s.stages.iter().map(|r| r.stage).collect()
    };
    // The same records in the same order, heard in that order, the same warnings.
    assert_eq!(order(&a), order(&b));
    assert_eq!(heard, order(&a));
    assert_eq!(a.warnings, b.warnings);
    for f in [
        "gm.vtu",
        "spectrum.npy",
        "spectrum.tsv",
        "thickness.shape.gii",
        "thickness.vtu",
        "thfs.npy",
        "thfs.vector.npy",
        "siwks.npy",
        "landmarks.tsv",
        "saliency.vtu",
    ] {
        let (x, y) = (
            std::fs::read(d.path().join("side").join(f)).unwrap(),
            std::fs::read(d.path().join("one").join(f)).unwrap(),
        );
        assert!(x == y, "{f} differs");
    }
}

#[test]
fn a_failing_stage_keeps_the_records_of_the_stages_that_finished_in_either_schedule() {
    if spdeshape_testkit::tetgen(
        "a_failing_stage_keeps_the_records_of_the_stages_that_finished_in_either_schedule",
    )
    .is_none()
    {
        return;
    }
    for concurrent in [false, true] {
        let d = tempfile::tempdir().unwrap();
        let mut s = settings(&d.path().join("rh"));
        s.concurrent = concurrent;
        // W-GP weighs by surface curvature: on the gray-matter tet mesh it is refused.
        s.kernel = KernelSpec::new(Method::Wgp);
        let e = run_subject(&s, &mut |_| {}).unwrap_err().to_string();
        assert!(
            e.contains("landmarks") && e.contains("triangle mesh"),
            "{e}"
        );
        // Every other stage finished and was recorded: a rerun with a kernel that works
        // runs the landmarks alone.
        s.kernel = KernelSpec::new(Method::Ppd);
        let again = run_subject(&s, &mut |_| {}).unwrap();
        assert_eq!(
            ran(&again.stages),
            ["landmarks"],
            "concurrent: {concurrent}"
        );
    }
}
