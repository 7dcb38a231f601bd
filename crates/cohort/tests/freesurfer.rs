//! `cohort manifest` from a FreeSurfer SUBJECTS_DIR, built by the native simulator in the
//! layout recon-all writes.
use std::path::Path;

use spdeshape_cohort::freesurfer::manifest_from_subjects_dir;
use spdeshape_cohort::{simulate_cohort, Manifest, SimulateSettings};
use spdeshape_testkit::data;

/// A SUBJECTS_DIR of 2 + 2 native subjects (lh), and its labels table.
fn subjects_dir(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let mut s = SimulateSettings::new(
        data("fsaverage5/pial_left.gii.gz"),
        data("fsaverage5/white_left.gii.gz"),
        dir.to_path_buf(),
    );
    s.per_group = 2;
    s.native = Some(spdeshape_cohort::simulate::Native::new(data(
        "fsaverage5/sphere_left.gii.gz",
    )));
    let labels = simulate_cohort(&s).unwrap();
    (dir.join("subjects"), labels)
}

#[test]
fn every_labelled_subject_gets_its_files_and_covariates_and_the_rest_is_named() {
    let d = tempfile::tempdir().unwrap();
    let (sd, labels) = subjects_dir(d.path());
    // FreeSurfer's template and an unlabelled subject sit beside the subjects.
    for extra in ["fsaverage", "pilot1"] {
        std::fs::create_dir_all(sd.join(extra).join("surf")).unwrap();
    }
    let m = manifest_from_subjects_dir(&sd, None, &["lh"], Some(&labels)).unwrap();
    assert_eq!((m.subjects, m.rows), (4, 4));
    let left: Vec<&str> = m.left_out.iter().map(|l| l.0.as_str()).collect();
    assert_eq!(left, ["fsaverage", "pilot1"]);
    let path = d.path().join("cohort.tsv");
    std::fs::write(&path, &m.text).unwrap();
    let mf = Manifest::read(&path).unwrap();
    let s = &mf.subjects[0];
    assert_eq!(
        (s.id.as_str(), s.label.as_deref(), s.hemi.as_str()),
        ("AD01", Some("AD"), "lh")
    );
    assert_eq!(s.pial, sd.join("AD01/surf/lh.pial"));
    assert_eq!(
        s.sphere.as_deref(),
        Some(sd.join("AD01/surf/lh.sphere.reg").as_path())
    );
    assert_eq!(
        s.mask.as_deref(),
        Some(sd.join("AD01/label/lh.cortex.label").as_path())
    );
    assert_eq!(mf.extra_columns, ["effect", "age"]);
    // Without a labels table: every subject folder but FreeSurfer's templates, unlabelled.
    let m = manifest_from_subjects_dir(&sd, Some(&["AD01".into(), "CU02".into()]), &["lh"], None)
        .unwrap();
    assert_eq!(m.rows, 2);
    let e = manifest_from_subjects_dir(&sd, None, &["lh"], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("pilot1") && e.contains("lh.pial"), "{e}");
}

#[test]
fn both_hemispheres_give_two_rows_per_subject() {
    let d = tempfile::tempdir().unwrap();
    let (sd, labels) = subjects_dir(d.path());
    for id in ["AD01", "AD02", "CU01", "CU02"] {
        for (from, to) in [
            ("surf/lh.pial", "surf/rh.pial.T1"),
            ("surf/lh.white", "surf/rh.white"),
            ("surf/lh.sphere.reg", "surf/rh.sphere.reg"),
            ("label/lh.cortex.label", "label/rh.cortex.label"),
        ] {
            std::fs::copy(sd.join(id).join(from), sd.join(id).join(to)).unwrap();
        }
    }
    let m = manifest_from_subjects_dir(&sd, None, &["lh", "rh"], Some(&labels)).unwrap();
    assert_eq!((m.subjects, m.rows), (4, 8));
    let path = d.path().join("cohort.tsv");
    std::fs::write(&path, &m.text).unwrap();
    let mf = Manifest::read(&path).unwrap();
    let r = &mf.subjects[1];
    assert_eq!(
        (r.id.as_str(), r.subject.as_str(), r.hemi.as_str()),
        ("AD01.rh", "AD01", "rh")
    );
    // FreeSurfer 7 names the pial surface ?h.pial.T1 when ?h.pial is missing.
    assert!(r.pial.ends_with("AD01/surf/rh.pial.T1"), "{:?}", r.pial);
}

#[test]
fn a_missing_file_or_label_row_is_one_error_naming_the_subject_and_the_file() {
    let d = tempfile::tempdir().unwrap();
    let (sd, labels) = subjects_dir(d.path());
    std::fs::remove_file(sd.join("CU01/surf/lh.sphere.reg")).unwrap();
    let e = manifest_from_subjects_dir(&sd, None, &["lh"], Some(&labels))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("subject CU01") && e.contains("CU01/surf/lh.sphere.reg"),
        "{e}"
    );
    std::fs::create_dir_all(sd.join("pilot1/surf")).unwrap();
    let e = manifest_from_subjects_dir(&sd, Some(&["pilot1".into()]), &["lh"], Some(&labels))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("pilot1") && e.contains("no row in the labels table"),
        "{e}"
    );
    let e = manifest_from_subjects_dir(&sd, Some(&["nobody".into()]), &["lh"], None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("nobody"), "{e}");
}
