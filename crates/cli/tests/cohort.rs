//! `spdeshape simulate cohort`, `cohort run|summarize|classify` and the Snakemake workflow,
//! as a user runs them: faults recorded, a killed run resumed to identical results, the
//! workflow run locally and dry-run on Slurm. Needs TetGen (`.ci/run` installs Debian's) and,
//! for the workflow, Snakemake in `target/pyenv` (`.ci/run` installs it) or
//! `$SPDESHAPE_SNAKEMAKE`.
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use spdeshape_testkit::data;

const SUBJECT_OPTIONS: [&str; 6] = ["--max-volume", "20", "-k", "12", "--landmarks", "20"];

fn exe() -> &'static str {
    env!("CARGO_BIN_EXE_spdeshape")
}

fn run(args: &[&str]) -> Output {
    Command::new(exe()).args(args).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn simulate(dir: &Path, per_group: usize) -> PathBuf {
    let o = run(&[
        "-q",
        "simulate",
        "cohort",
        "--pial",
        data("fsaverage5/pial_right.gii.gz").to_str().unwrap(),
        "--white",
        data("fsaverage5/white_right.gii.gz").to_str().unwrap(),
        "-o",
        dir.to_str().unwrap(),
        "--per-group",
        &per_group.to_string(),
        "--effect",
        "0.4",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    dir.join("manifest.tsv")
}

fn cohort_run(manifest: &Path, out: &Path, jobs: usize) -> Command {
    let mut c = Command::new(exe());
    c.args(["-q", "cohort", "run"])
        .arg(manifest)
        .arg("-o")
        .arg(out)
        .args(["--jobs", &jobs.to_string(), "--"])
        .args(SUBJECT_OPTIONS);
    c
}

#[test]
fn failing_subjects_are_recorded_the_rest_finish_and_the_exit_says_so() {
    if spdeshape_testkit::tetgen(
        "failing_subjects_are_recorded_the_rest_finish_and_the_exit_says_so",
    )
    .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let truncated = d.path().join("truncated.gii");
    let full = std::fs::read(data("fsaverage5/pial_right.gii.gz")).unwrap();
    std::fs::write(&truncated, &full[..full.len() / 2]).unwrap();
    let manifest = d.path().join("cohort.tsv");
    std::fs::write(
        &manifest,
        format!(
            "id\tpial\twhite\tlabel\tsite\ngood\t{}\t{}\tCU\tA\ncorrupt\t{}\t{}\tAD\tB\nmismatched\t{}\t{}\tAD\tC\n",
            data("fsaverage5/pial_right.gii.gz").display(),
            data("fsaverage5/white_right.gii.gz").display(),
            truncated.display(),
            data("fsaverage5/white_right.gii.gz").display(),
            data("fsaverage5/pial_left.gii.gz").display(),
            data("fsaverage5/white_right.gii.gz").display(),
        ),
    )
    .unwrap();
    let out = d.path().join("c");
    // A subject whose output folder cannot be made (a file is in the way).
    let mut text = std::fs::read_to_string(&manifest).unwrap();
    text.push_str(&format!(
        "blocked\t{}\t{}\tCU\tD\n",
        data("fsaverage5/pial_right.gii.gz").display(),
        data("fsaverage5/white_right.gii.gz").display()
    ));
    std::fs::write(&manifest, text).unwrap();
    std::fs::create_dir_all(out.join("subjects")).unwrap();
    std::fs::write(out.join("subjects/blocked"), "in the way").unwrap();
    let o = cohort_run(&manifest, &out, 2).output().unwrap();
    assert!(!o.status.success());
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("error: 3 of 4 subjects did not finish (corrupt: "),
        "{err}"
    );
    let tsv = std::fs::read_to_string(out.join("cohort.tsv")).unwrap();
    let rows: Vec<Vec<&str>> = tsv.lines().map(|l| l.split('\t').collect()).collect();
    assert_eq!(rows[0][..5], ["id", "label", "status", "seconds", "error"]);
    assert_eq!(*rows[0].last().unwrap(), "site");
    assert_eq!(
        (rows[1][2], rows[2][2], rows[3][2]),
        ("done", "failed", "failed")
    );
    assert!(rows[2][4].contains("truncated.gii"), "{}", rows[2][4]);
    assert!(rows[3][4].contains("do not correspond"), "{}", rows[3][4]);
    assert_eq!(*rows[3].last().unwrap(), "C");
    assert_eq!(rows[4][2], "failed");
    assert!(rows[4][4].contains("cannot create"), "{}", rows[4][4]);
    // The good subject's QC figures are filled in and its outputs are complete.
    assert!(rows[1][5].parse::<u64>().unwrap() > 10_000);
    assert!(out.join("subjects/good/landmarks.tsv").is_file());
    // The cohort page shows the same: one row per subject, the failures with their errors.
    let page = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert_eq!(page.matches("<td>failed</td>").count(), 3);
    assert!(page.contains("truncated.gii") && page.contains("subjects/good/report.html"));
}

#[test]
fn bad_options_and_an_unwritable_folder_fail_before_any_work() {
    if spdeshape_testkit::tetgen("bad_options_and_an_unwritable_folder_fail_before_any_work")
        .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let manifest = d.path().join("m.tsv");
    std::fs::write(&manifest, "id\tpial\twhite\ns1\tp.gii\tw.gii\n").unwrap();
    let file = d.path().join("a_file");
    std::fs::write(&file, "x").unwrap();
    for (args, want) in [
        (vec!["--bogus"], "subject options after --"),
        (vec!["--pial", "x"], "comes from the manifest"),
    ] {
        let mut c = Command::new(exe());
        c.args(["cohort", "run"])
            .arg(&manifest)
            .arg("-o")
            .arg(d.path().join("o"))
            .arg("--")
            .args(&args);
        let o = c.output().unwrap();
        assert!(!o.status.success());
        assert!(
            stderr(&o).contains(want) && stderr(&o).lines().count() == 1,
            "{}",
            stderr(&o)
        );
        assert!(!d.path().join("o").exists());
    }
    let o = Command::new(exe())
        .args(["cohort", "run"])
        .arg(&manifest)
        .arg("-o")
        .arg(file.join("sub"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("cannot create the cohort folder"),
        "{}",
        stderr(&o)
    );
    // A malformed manifest names its line.
    std::fs::write(&manifest, "id\tpial\twhite\ns1\tp.gii\n").unwrap();
    let o = Command::new(exe())
        .args(["cohort", "run"])
        .arg(&manifest)
        .arg("-o")
        .arg(d.path().join("o"))
        .output()
        .unwrap();
    assert!(
        stderr(&o).contains("m.tsv: line 2: has 2 tab-separated fields"),
        "{}",
        stderr(&o)
    );
}

fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    // Every subject output (not timing records) as bytes, sorted by path.
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir.join("subjects")).unwrap() {
        let sd = e.unwrap().path();
        for f in [
            "gm.vtu",
            "spectrum.npy",
            "thickness.shape.gii",
            "thfs.npy",
            "siwks.npy",
            "landmarks.tsv",
            "saliency.vtu",
        ] {
            let p = sd.join(f);
            out.push((
                p.strip_prefix(dir).unwrap().display().to_string(),
                std::fs::read(&p).unwrap(),
            ));
        }
    }
    out.sort();
    out
}

#[cfg(unix)]
#[test]
fn a_killed_run_resumes_to_the_same_results_without_redoing_finished_subjects() {
    if spdeshape_testkit::tetgen(
        "a_killed_run_resumes_to_the_same_results_without_redoing_finished_subjects",
    )
    .is_none()
    {
        return;
    }
    use std::os::unix::process::CommandExt;
    let d = tempfile::tempdir().unwrap();
    let manifest = simulate(&d.path().join("sim"), 2);
    // A clean run for reference.
    let clean = d.path().join("clean");
    let o = cohort_run(&manifest, &clean, 2).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    // The same cohort, one subject at a time, killed (with its child) once the first subject
    // has finished.
    let out = d.path().join("killed");
    let mut child = cohort_run(&manifest, &out, 1)
        .process_group(0)
        .spawn()
        .unwrap();
    let first = out.join("status/AD01.json");
    let t0 = std::time::Instant::now();
    while !first.exists() {
        assert!(
            t0.elapsed().as_secs() < 300,
            "the first subject never finished"
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    std::thread::sleep(std::time::Duration::from_millis(500));
    let pgid = child.id().to_string();
    let killed = Command::new("kill")
        .args(["-s", "KILL", "--", &format!("-{pgid}")])
        .status()
        .unwrap();
    assert!(killed.success());
    let _ = child.wait();
    assert!(
        !out.join("cohort.tsv").exists(),
        "the killed run wrote no summary"
    );
    let stamp = std::fs::metadata(&first).unwrap().modified().unwrap();
    let summary_stamp = std::fs::metadata(out.join("subjects/AD01/summary.json"))
        .unwrap()
        .modified()
        .unwrap();
    let o = cohort_run(&manifest, &out, 2).output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    // The finished subject was not run again.
    assert_eq!(
        std::fs::metadata(&first).unwrap().modified().unwrap(),
        stamp
    );
    assert_eq!(
        std::fs::metadata(out.join("subjects/AD01/summary.json"))
            .unwrap()
            .modified()
            .unwrap(),
        summary_stamp
    );
    // Identical outputs, byte for byte.
    assert_eq!(files(&clean), files(&out));
    let status = |dir: &Path| {
        std::fs::read_to_string(dir.join("cohort.tsv"))
            .unwrap()
            .lines()
            .map(|l| l.split('\t').take(3).collect::<Vec<_>>().join("\t"))
            .collect::<Vec<_>>()
    };
    assert_eq!(status(&clean), status(&out));
    // The classification of the two folders is the same report.
    let classify = |dir: &Path| {
        let o = run(&[
            "-q",
            "cohort",
            "classify",
            dir.to_str().unwrap(),
            "--features",
            "thickness,siwks",
            "--landmarks",
            "0,10",
            "--groups",
            "AD,CU",
            "--folds",
            "2",
            "--repeats",
            "2",
            "-o",
            dir.join("report").to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        for ext in ["json", "png", "thickness_t.npy"] {
            assert!(dir.join(format!("report.{ext}")).is_file(), "{ext}");
        }
        // the cohort page: every subject linked to its own report, then the four results
        let page = std::fs::read_to_string(dir.join("report.html")).unwrap();
        let results = &page[page
            .find("<h2>Classification</h2>")
            .expect("results on the page")..];
        assert_eq!(results.matches("<tr><td>").count(), 4, "{results}");
        assert!(results.contains("<td>thickness</td>") && results.contains("<td>siwks</td>"));
        let links = page.matches("/report.html\">").count();
        assert_eq!(
            links,
            page[..page.find("<h2>Classification</h2>").unwrap()]
                .matches("<td>done</td>")
                .count()
        );
        assert!(links >= 4, "{links} subject links");
        std::fs::read_to_string(dir.join("report.tsv")).unwrap()
    };
    let report = classify(&clean);
    assert_eq!(report, classify(&out));
    assert_eq!(report.lines().count(), 5, "{report}");
    // The same tables exported for other learners, and a deep GP cross-validated on one.
    let tables = d.path().join("tables");
    let o = run(&[
        "cohort",
        "features",
        clean.to_str().unwrap(),
        "--features",
        "thickness,siwks",
        "--landmarks",
        "0,10",
        "--groups",
        "AD,CU",
        "-o",
        tables.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(
        said.contains("4 subjects (0 excluded), 4 feature tables"),
        "{said}"
    );
    assert_eq!(
        std::fs::read_to_string(tables.join("labels.txt")).unwrap(),
        "AD\nAD\nCU\nCU\n"
    );
    assert_eq!(
        std::fs::read_to_string(tables.join("subjects.txt")).unwrap(),
        "AD01\nAD02\nCU01\nCU02\n"
    );
    for name in ["thickness_L0", "thickness_L10", "siwks_L0", "siwks_L10"] {
        assert!(
            tables.join(format!("features_{name}.npy")).is_file(),
            "{name}"
        );
    }
    let o = run(&[
        "-q",
        "gp",
        "cv",
        tables.join("features_thickness_L10.npy").to_str().unwrap(),
        "--labels",
        tables.join("labels.txt").to_str().unwrap(),
        "--layers",
        "rbf",
        "--inducing",
        "2",
        "--folds",
        "2",
        "--epochs",
        "5",
        "-o",
        d.path().join("gp.json").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let gp: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.path().join("gp.json")).unwrap()).unwrap();
    assert_eq!(gp["labels"], serde_json::json!(["AD", "CU"]));
    // An unknown group: one line, no folder.
    let bad = d.path().join("bad");
    let o = run(&[
        "cohort",
        "features",
        clean.to_str().unwrap(),
        "--features",
        "thickness",
        "--groups",
        "AD,XX",
        "-o",
        bad.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("group XX has 0 finished subjects"),
        "{}",
        stderr(&o)
    );
    assert!(!bad.exists());
}

fn snakemake() -> PathBuf {
    if let Ok(p) = std::env::var("SPDESHAPE_SNAKEMAKE") {
        return PathBuf::from(p);
    }
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/pyenv/bin/snakemake");
    assert!(
        p.exists(),
        "no Snakemake for the workflow test: run `bash .ci/run` once (it installs Snakemake and \
         its Slurm plugin into target/pyenv) or set SPDESHAPE_SNAKEMAKE"
    );
    p
}

#[test]
fn the_snakemake_workflow_runs_locally_and_dry_runs_on_slurm() {
    if spdeshape_testkit::tetgen("the_snakemake_workflow_runs_locally_and_dry_runs_on_slurm")
        .is_none()
    {
        return;
    }
    let smk = snakemake();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let d = tempfile::tempdir().unwrap();
    let manifest = simulate(&d.path().join("sim"), 2);
    let out = d.path().join("results");
    let cfg = d.path().join("cohort.yaml");
    std::fs::write(
        &cfg,
        format!(
            "manifest: {}\noutput: {}\nspdeshape: {}\nsubject_options: \"{}\"\nclassify_options: \"--features thickness --landmarks 0 --groups AD,CU --folds 2 --repeats 1\"\n",
            manifest.display(),
            out.display(),
            exe(),
            SUBJECT_OPTIONS.join(" ")
        ),
    )
    .unwrap();
    let snake = |profile: &str, extra: &[&str]| {
        Command::new(&smk)
            .arg("-s")
            .arg(root.join("workflow/Snakefile"))
            .arg("--configfile")
            .arg(&cfg)
            .arg("--profile")
            .arg(root.join("workflow/profiles").join(profile))
            .args(["--cores", "2"])
            .args(extra)
            .current_dir(d.path())
            .output()
            .unwrap()
    };
    let o = snake("local", &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let tsv = std::fs::read_to_string(out.join("cohort.tsv")).unwrap();
    assert_eq!(
        tsv.lines().filter(|l| l.contains("\tdone\t")).count(),
        4,
        "{tsv}"
    );
    let report = std::fs::read_to_string(out.join("report.tsv")).unwrap();
    assert!(
        report.lines().nth(1).unwrap().starts_with("thickness\t0\t"),
        "{report}"
    );
    assert!(out.join("report.png").is_file());
    // The subject jobs ran `cohort run --subject`: each left its status record (what the
    // cohort job's `cohort run` found done) and its log in its own folder.
    for line in tsv.lines().skip(1) {
        let id = line.split('\t').next().unwrap();
        let status =
            std::fs::read_to_string(out.join("status").join(format!("{id}.json"))).unwrap();
        let status: serde_json::Value = serde_json::from_str(&status).unwrap();
        assert_eq!(status["status"], "done", "{status}");
        assert!(out
            .join("subjects")
            .join(id)
            .join("logs/subject.log")
            .is_file());
    }
    // Nothing to redo.
    let o = snake("local", &[]);
    assert!(
        o.status.success() && stderr(&o).contains("Nothing to be done"),
        "{}",
        stderr(&o)
    );
    // The Slurm profile plans one job per subject and the cohort job, submitting nothing.
    let o = snake(
        "slurm",
        &[
            "-n",
            "--config",
            &format!("output={}", d.path().join("slurm").display()),
        ],
    );
    let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), stderr(&o));
    assert!(o.status.success(), "{text}");
    assert!(text.contains("This was a dry-run"), "{text}");
    assert!(
        text.lines()
            .any(|l| l.trim_start().starts_with("subject") && l.trim_end().ends_with('4')),
        "{text}"
    );
    assert!(text.contains("slurm_partition=your_partition"), "{text}");
    // Each subject job asks for the memory `cohort resources` estimates for it, and for the
    // cores of subject_threads.
    let o = Command::new(exe())
        .args(["cohort", "resources"])
        .arg(&manifest)
        .arg("--")
        .args(SUBJECT_OPTIONS)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let table = String::from_utf8(o.stdout).unwrap();
    let header: Vec<&str> = table.lines().next().unwrap().split('\t').collect();
    let col = header.iter().position(|h| *h == "mem_mb").unwrap();
    for row in table.lines().skip(1) {
        let mem = row.split('\t').nth(col).unwrap();
        assert!(mem.parse::<u64>().unwrap() > 0, "{table}");
        assert!(
            text.contains(&format!("mem_mb={mem},")),
            "mem_mb={mem} not in\n{text}"
        );
    }
    assert!(text.contains("cpus_per_task=2"), "{text}");
    assert!(!d.path().join("slurm").join("cohort.tsv").exists());
}

/// The walk-through of docs/cohorts.md on a native simulated cohort: `simulate cohort
/// --native`, `cohort manifest`, `cohort run` with decimation, `cohort classify --template`.
#[test]
fn a_freesurfer_subjects_dir_goes_through_manifest_run_and_classify_on_a_template() {
    if spdeshape_testkit::tetgen(
        "a_freesurfer_subjects_dir_goes_through_manifest_run_and_classify_on_a_template",
    )
    .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let sim = d.path().join("sim");
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let o = run(&[
        "-q",
        "simulate",
        "cohort",
        "--pial",
        &s(&data("fsaverage5/pial_left.gii.gz")),
        "--white",
        &s(&data("fsaverage5/white_left.gii.gz")),
        "--sphere",
        &s(&data("fsaverage5/sphere_left.gii.gz")),
        "--native",
        "--per-group",
        "3",
        "--effect",
        "0.4",
        "-o",
        &s(&sim),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // FreeSurfer's template folder beside the subjects is left out and named.
    std::fs::create_dir_all(sim.join("subjects/fsaverage/surf")).unwrap();
    let manifest = d.path().join("cohort.tsv");
    let mf = |labels: &Path, out: &Path| {
        run(&[
            "cohort",
            "manifest",
            "--subjects-dir",
            &s(&sim.join("subjects")),
            "--labels",
            &s(labels),
            "-o",
            &s(out),
        ])
    };
    let o = mf(&sim.join("labels.tsv"), &manifest);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("left out fsaverage"), "{}", stderr(&o));
    // A subject with a missing file: one line naming it and the file, and no manifest.
    std::fs::rename(
        sim.join("subjects/CU02/label/lh.cortex.label"),
        sim.join("cortex.label"),
    )
    .unwrap();
    let bad = d.path().join("bad.tsv");
    let o = mf(&sim.join("labels.tsv"), &bad);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert_eq!(e.trim().lines().count(), 1, "{e}");
    assert!(e.contains("CU02") && e.contains("lh.cortex.label"), "{e}");
    assert!(!bad.exists());
    std::fs::rename(
        sim.join("cortex.label"),
        sim.join("subjects/CU02/label/lh.cortex.label"),
    )
    .unwrap();
    let out = d.path().join("study");
    let o = Command::new(exe())
        .args(["-q", "cohort", "run"])
        .arg(&manifest)
        .arg("-o")
        .arg(&out)
        .args(["--jobs", "2", "--", "--faces", "8000"])
        .args(SUBJECT_OPTIONS)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    // Without a template: one line saying to pass one, and no report file.
    let base = out.join("report");
    let classify = |extra: &[&str]| {
        let mut args = vec![
            "-q",
            "cohort",
            "classify",
            out.to_str().unwrap(),
            "--features",
            "thickness",
            "--landmarks",
            "0",
            "--groups",
            "AD,CU",
            "--folds",
            "3",
            "--repeats",
            "1",
            "-o",
            base.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        run(&args)
    };
    let page = std::fs::read(out.join("report.html")).unwrap();
    let o = classify(&[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--template"), "{}", stderr(&o));
    assert_eq!(stderr(&o).trim().lines().count(), 1, "{}", stderr(&o));
    for ext in ["tsv", "json", "png", "thickness_t.npy"] {
        assert!(!out.join(format!("report.{ext}")).exists(), "{ext}");
    }
    assert_eq!(page, std::fs::read(out.join("report.html")).unwrap());
    let template = sim.join("template");
    let o = classify(&["--template", template.to_str().unwrap(), "--fwhm", "5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let t = spdeshape_io::read(&out.join("report.thickness_t.npy"), &Default::default()).unwrap();
    assert_eq!(
        t.data.point_fields().iter().next().unwrap().values.rows(),
        10242
    );
    let side = std::fs::read_to_string(out.join("report.thickness_t.settings.json")).unwrap();
    assert!(
        side.contains("template") && side.contains("FWHM 5"),
        "{side}"
    );
    // Where the groups differ, with age in the model: the maps on the template and the
    // cluster table.
    let stats = out.join("stats");
    let o = run(&[
        "-q",
        "cohort",
        "stats",
        out.to_str().unwrap(),
        "--groups",
        "AD,CU",
        "--covariates",
        "age",
        "--template",
        template.to_str().unwrap(),
        "--permutations",
        "100",
        "-o",
        stats.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for map in ["t", "p", "p_fwe", "tfce", "tfce_p_fwe", "d"] {
        let f = out.join(format!("stats.{map}.shape.gii"));
        let v = spdeshape_io::read(&f, &Default::default()).unwrap();
        assert_eq!(
            v.data.point_fields().iter().next().unwrap().values.rows(),
            10242,
            "{map}"
        );
        let side = std::fs::read_to_string(out.join(format!("stats.{map}.settings.json"))).unwrap();
        assert!(
            side.contains("spdeshape:holds") && side.contains("NaN"),
            "{side}"
        );
    }
    let tsv = std::fs::read_to_string(out.join("stats.clusters.tsv")).unwrap();
    assert!(tsv.starts_with("cluster\tsign\themi\tpeak_vertex"), "{tsv}");
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("stats.json")).unwrap()).unwrap();
    // Every subject's design row is its own (ages differ): 6! = 720 distinct permutations.
    assert_eq!(
        (json["permutations"].as_u64(), json["exhaustive"].as_bool()),
        (Some(100), Some(false))
    );
    assert_eq!(json["distinct_permutations"], "720");
    assert_eq!(json["design_columns"][1], "age");
    // Without covariates, 3 + 3 subjects have C(6, 3) = 20 distinct relabellings, fewer
    // than asked: all of them are run.
    let o = run(&[
        "-q",
        "cohort",
        "stats",
        out.to_str().unwrap(),
        "--groups",
        "AD,CU",
        "--template",
        template.to_str().unwrap(),
        "-o",
        stats.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("stats.json")).unwrap()).unwrap();
    assert_eq!(
        (json["permutations"].as_u64(), json["exhaustive"].as_bool()),
        (Some(20), Some(true))
    );
    // One group only: one line, no files.
    let o = run(&[
        "-q",
        "cohort",
        "stats",
        out.to_str().unwrap(),
        "--groups",
        "AD",
        "-o",
        out.join("bad").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("two groups"), "{}", stderr(&o));
    assert!(!out.join("bad.json").exists());
}

/// The resident memory of process `pid` and all its descendants, bytes (Linux `/proc`), as
/// Slurm's job accounting adds it up.
fn tree_rss(pid: u32) -> u64 {
    let rss = std::fs::read_to_string(format!("/proc/{pid}/status"))
        .ok()
        .and_then(|s| {
            let l = s.lines().find(|l| l.starts_with("VmRSS:"))?.to_string();
            l.split_whitespace().nth(1)?.parse::<u64>().ok()
        })
        .unwrap_or(0)
        * 1024;
    let children: u64 = std::fs::read_dir(format!("/proc/{pid}/task"))
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|t| std::fs::read_to_string(t.path().join("children")).ok())
        .flat_map(|c| {
            c.split_whitespace()
                .filter_map(|p| p.parse::<u32>().ok())
                .collect::<Vec<_>>()
        })
        .map(tree_rss)
        .sum();
    rss + children
}

/// Runs `cmd` and returns its exit success and the peak resident memory of it and its
/// children (TetGen among them), bytes, sampled every 10 ms.
fn run_measured(cmd: &mut Command) -> (bool, u64) {
    let mut child = cmd
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut peak = 0;
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return (status.success(), peak);
        }
        peak = peak.max(tree_rss(child.id()));
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
}

/// `cohort resources` asks for at least the memory a subject uses, and not absurdly more: on
/// fsaverage5 with the defaults, a decimation and the small test options, the measured peak
/// memory is below the estimated peak and above a quarter of it, and the request covers the
/// estimate.
#[test]
fn the_resource_estimate_covers_the_measured_peak_memory() {
    if spdeshape_testkit::tetgen("the_resource_estimate_covers_the_measured_peak_memory").is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let (pial, white) = (
        data("fsaverage5/pial_right.gii.gz"),
        data("fsaverage5/white_right.gii.gz"),
    );
    let manifest = d.path().join("m.tsv");
    std::fs::write(
        &manifest,
        format!(
            "id\tpial\twhite\nR\t{}\t{}\n",
            pial.display(),
            white.display()
        ),
    )
    .unwrap();
    let small: Vec<&str> = SUBJECT_OPTIONS.to_vec();
    for (i, options) in [vec![], vec!["--faces", "8000"], small].iter().enumerate() {
        let o = Command::new(exe())
            .args(["cohort", "resources"])
            .arg(&manifest)
            .arg("--")
            .args(options)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        let table = String::from_utf8(o.stdout).unwrap();
        let mut lines = table.lines();
        let header: Vec<&str> = lines.next().unwrap().split('\t').collect();
        let row: Vec<&str> = lines.next().unwrap().split('\t').collect();
        let cell = |name: &str| -> f64 {
            row[header.iter().position(|h| *h == name).unwrap()]
                .parse()
                .unwrap()
        };
        let (ok, peak) = run_measured(
            Command::new(exe())
                .args(["--quiet", "subject", "--pial"])
                .arg(&pial)
                .arg("--white")
                .arg(&white)
                .arg("-o")
                .arg(d.path().join(format!("run{i}")))
                .args(options),
        );
        assert!(ok, "subject {options:?} failed");
        let estimate = cell("peak_mb") * 1e6;
        let peak = peak as f64;
        assert!(
            peak <= estimate && peak >= estimate / 4.0,
            "{options:?}: measured peak {peak:.0} B against the estimate {estimate:.0} B\n{table}"
        );
        assert!(cell("mem_mb") * 1e6 >= estimate, "{table}");
        // The time estimate is calibrated in docs/reference.md; timings stay out of tests.
        assert!(cell("runtime_min") >= 10.0, "{table}");
    }
}
