//! Interrupted runs (SIGINT, SIGTERM) leave no partial output, no temporary file or folder,
//! and no child process, and end with one line and status 128 + the signal.
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::data;

fn start(args: &[&dyn AsRef<std::ffi::OsStr>], env: &[(&str, &str)]) -> Child {
    let mut c = Command::new(env!("CARGO_BIN_EXE_spdeshape"));
    for a in args {
        c.arg(a);
    }
    for (k, v) in env {
        c.env(k, v);
    }
    c.stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn signal(child: &Child, sig: &str) {
    let st = Command::new("kill")
        .args([sig, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
}

/// Waits (up to 60 s) until `cond` holds.
fn wait_for(what: &str, cond: impl Fn() -> bool) {
    let t = Instant::now();
    while !cond() {
        assert!(
            t.elapsed() < Duration::from_secs(60),
            "timed out waiting for {what}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn entries(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    v.sort();
    v
}

/// The one line on stderr and the exit code.
fn finish(child: Child) -> (String, Option<i32>) {
    let out = child.wait_with_output().unwrap();
    let e = String::from_utf8_lossy(&out.stderr).to_string();
    (e, out.status.code())
}

#[test]
fn an_interrupted_write_leaves_neither_the_outputs_nor_their_temporaries() {
    let d = tempfile::tempdir().unwrap();
    let mesh = data("cgal/bunny00.ply.gz");
    let base = d.path().join("s");
    for (sig, code) in [("-INT", 130), ("-TERM", 143)] {
        // The three spectrum files are written to temporaries, then the pause, then the
        // renames: the signal falls between the two.
        let child = start(
            &[&"spectrum", &mesh, &"-k", &"3", &"-o", &base, &"--quiet"],
            &[("SPDESHAPE_PAUSE_BEFORE_RENAME_MS", "20000")],
        );
        wait_for("the temporaries", || entries(d.path()).len() == 3);
        assert!(entries(d.path()).iter().all(|p| p
            .file_name()
            .unwrap()
            .to_string_lossy()
            .starts_with(".spdeshape-")));
        signal(&child, sig);
        let (e, status) = finish(child);
        assert_eq!(status, Some(code), "{e}");
        assert_eq!(e.lines().count(), 1, "{e}");
        assert!(
            e.contains("interrupted by SIG") && e.contains("no partial output"),
            "{e}"
        );
        assert_eq!(entries(d.path()), Vec::<PathBuf>::new());
    }
}

#[test]
fn an_interrupted_solve_leaves_nothing_and_an_old_output_untouched() {
    let d = tempfile::tempdir().unwrap();
    let mesh = data("cgal/bunny00.ply.gz");
    let out = d.path().join("lm.tsv");
    std::fs::write(&out, "an earlier result\n").unwrap();
    // 2,000 landmarks on 37,706 vertices take seconds: stopped while computing.
    let child = start(&[&"landmarks", &mesh, &"-n", &"2000", &"-o", &out], &[]);
    std::thread::sleep(Duration::from_millis(300));
    signal(&child, "-TERM");
    let (e, status) = finish(child);
    assert_eq!(status, Some(143), "{e}");
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        "an earlier result\n"
    );
    assert_eq!(entries(d.path()), vec![out]);
}

#[test]
fn an_interrupted_tetgen_is_stopped_and_its_folder_removed() {
    if spdeshape_testkit::tetgen("an_interrupted_tetgen_is_stopped_and_its_folder_removed")
        .is_none()
    {
        return;
    }
    let d = tempfile::tempdir().unwrap();
    // A stand-in for TetGen that records its pid and waits: the signal reaches spdeshape
    // while its child runs.
    let marker = d.path().join("tetgen.pid");
    let fake = d.path().join("slow-tetgen");
    std::fs::write(
        &fake,
        format!(
            "#!/bin/sh\necho $$ > '{}'\nexec sleep 60\n",
            marker.display()
        ),
    )
    .unwrap();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    }
    let out = d.path().join("gm.vtu");
    let child = start(
        &[
            &"gm-mesh",
            &"--pial",
            &data("fsaverage5/pial_left.gii.gz"),
            &"--white",
            &data("fsaverage5/white_left.gii.gz"),
            &"--tetgen",
            &fake,
            &"-o",
            &out,
            &"--quiet",
        ],
        &[],
    );
    let pid = child.id();
    wait_for("TetGen to start", || {
        std::fs::read_to_string(&marker).is_ok_and(|s| s.trim().parse::<u32>().is_ok())
    });
    let tetgen: u32 = std::fs::read_to_string(&marker)
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    let folders = || {
        entries(&std::env::temp_dir())
            .into_iter()
            .filter(|p| {
                p.file_name()
                    .unwrap()
                    .to_string_lossy()
                    .starts_with(&format!(".spdeshape-{pid}-"))
            })
            .count()
    };
    assert_eq!(folders(), 1);
    signal(&child, "-TERM");
    let (e, status) = finish(child);
    assert_eq!(status, Some(143), "{e}");
    assert_eq!(folders(), 0);
    assert!(!out.exists());
    // The stand-in is gone (killed; /proc has no such process, or only its zombie entry
    // until init reaps it).
    wait_for("TetGen to stop", || {
        std::fs::read_to_string(format!("/proc/{tetgen}/stat"))
            .map_or(true, |s| s.split_whitespace().nth(2) == Some("Z"))
    });
}
