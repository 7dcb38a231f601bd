//! The cohort runner: every subject of a manifest through a [`SubjectRunner`] into
//! `DIR/subjects/ID/`, `jobs` at a time, a status record per subject, and the cohort summary.
//!
//! Resuming: a subject whose status record says done, with the same runner settings and the
//! same inputs (size and modification time), and whose `summary.json` exists, is skipped; any
//! other subject is run again, and the subject pipeline itself skips the stages it finished
//! before. A failing subject (its error, a panic, a killed process) is recorded and the others
//! go on; [`run_cohort`] returns the summary and the caller decides the exit status.
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Instant, UNIX_EPOCH};

use serde::{Deserialize, Serialize};
use spdeshape_pipeline::{run_subject, SubjectOutputs, SubjectSettings};

use crate::manifest::{Manifest, Subject};
use crate::qc::{subject_qc, Qc};
use crate::summary::{subject_dir, CohortRow, CohortSummary};
use crate::{file_err, CohortError};

/// Runs one subject. Implementations: [`InProcess`] (the library pipeline in this process) and
/// [`ChildProcess`] (`spdeshape subject` in a child process, so that a crash or kill of one
/// subject cannot take the cohort down).
pub trait SubjectRunner: Sync {
    /// Runs `subject` into `outdir`; the error is one line.
    ///
    /// # Errors
    /// The subject's failure, as a message.
    fn run(&self, subject: &Subject, outdir: &Path) -> Result<(), String>;
    /// The settings the outputs depend on, recorded in each status: a change reruns the
    /// subject (whose own stage records then decide what to redo).
    fn settings(&self) -> String;
}

/// The library pipeline ([`run_subject`]) in this process, with `template`'s settings (its
/// surfaces, mask and output folder are replaced by each subject's).
#[derive(Clone, Debug)]
pub struct InProcess {
    /// Settings shared by all subjects.
    pub template: SubjectSettings,
}

impl SubjectRunner for InProcess {
    fn run(&self, subject: &Subject, outdir: &Path) -> Result<(), String> {
        let mut s = self.template.clone();
        s.pial = subject.pial.clone();
        s.white = subject.white.clone();
        s.outdir = outdir.to_path_buf();
        s.gm.mask = subject.mask.clone();
        run_subject(&s, &mut |_| {})
            .map(|_| ())
            .map_err(|e| e.to_string())
    }
    fn settings(&self) -> String {
        let mut s = self.template.clone();
        s.pial = PathBuf::new();
        s.white = PathBuf::new();
        s.outdir = PathBuf::new();
        s.gm.mask = None;
        format!("{s:?}")
    }
}

/// Runs each subject as `spdeshape subject` in a child process: a crash, an abort or a kill
/// (out of memory) of one subject is that subject's failure, not the cohort's. The error is
/// the child's last line of standard error, or the signal that killed it.
#[derive(Clone, Debug)]
pub struct ChildProcess {
    /// The `spdeshape` executable.
    pub exe: PathBuf,
    /// Options after `spdeshape subject --pial P --white W [--mask M] -o DIR`.
    pub options: Vec<String>,
}

impl SubjectRunner for ChildProcess {
    fn run(&self, s: &Subject, outdir: &Path) -> Result<(), String> {
        let mut c = std::process::Command::new(&self.exe);
        c.arg("--quiet")
            .arg("subject")
            .arg("--pial")
            .arg(&s.pial)
            .arg("--white")
            .arg(&s.white);
        if let Some(m) = &s.mask {
            c.arg("--mask").arg(m);
        }
        c.arg("-o").arg(outdir).args(&self.options);
        let out = c
            .stdin(std::process::Stdio::null())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .output()
            .map_err(|e| format!("cannot start {}: {e}", self.exe.display()))?;
        if out.status.success() {
            return Ok(());
        }
        let text = String::from_utf8_lossy(&out.stderr);
        let last = text
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .map(|l| l.trim().trim_start_matches("error: ").to_string());
        #[cfg(unix)]
        {
            use std::os::unix::process::ExitStatusExt;
            if let Some(sig) = out.status.signal() {
                return Err(format!(
                    "the subject process was killed by signal {sig}{}",
                    if sig == 9 {
                        " (out of memory, or killed by hand)"
                    } else {
                        ""
                    }
                ));
            }
        }
        Err(last.unwrap_or_else(|| format!("the subject process exited with {}", out.status)))
    }
    fn settings(&self) -> String {
        self.options.join(" ")
    }
}

/// What the runner reports as it goes.
#[derive(Clone, Debug)]
pub enum Event<'a> {
    /// A subject starts.
    Start {
        /// Its id.
        id: &'a str,
    },
    /// A subject ended (or was skipped as done).
    Done {
        /// Its id.
        id: &'a str,
        /// Whether it succeeded.
        ok: bool,
        /// Whether it was skipped as finished before.
        skipped: bool,
        /// Seconds it took (0 when skipped).
        seconds: f64,
    },
}

#[derive(Clone, Debug, Serialize, Deserialize)]
struct Status {
    id: String,
    status: String,
    seconds: f64,
    error: Option<String>,
    settings: String,
    inputs: Vec<(String, u64, u64)>,
}

fn status_path(outdir: &Path, id: &str) -> PathBuf {
    outdir.join("status").join(format!("{id}.json"))
}

fn inputs(s: &Subject) -> Vec<(String, u64, u64)> {
    let paths: Vec<&Path> = [Some(&s.pial), Some(&s.white), s.mask.as_ref()]
        .into_iter()
        .flatten()
        .map(|p| p.as_path())
        .collect();
    fingerprints(&paths)
}

/// Each input's path, size and modification time (0, 0 when it cannot be read).
pub(crate) fn fingerprints(paths: &[&Path]) -> Vec<(String, u64, u64)> {
    paths
        .iter()
        .map(|p| {
            let (size, mtime) = std::fs::metadata(p)
                .map(|m| {
                    let t = m
                        .modified()
                        .ok()
                        .and_then(|t| t.duration_since(UNIX_EPOCH).ok());
                    (m.len(), t.map_or(0, |d| d.as_nanos() as u64))
                })
                .unwrap_or((0, 0));
            (p.display().to_string(), size, mtime)
        })
        .collect()
}

fn read_status(outdir: &Path, id: &str) -> Option<Status> {
    serde_json::from_slice(&std::fs::read(status_path(outdir, id)).ok()?).ok()
}

/// Runs every subject of `manifest` into `outdir` with `jobs` subjects at a time
/// ([`run_subjects`]), then writes and returns the summary ([`summarize`]).
///
/// # Errors
/// [`CohortError::File`] when the cohort folder cannot be created or written (before any
/// subject runs) or the summary cannot be written. Subject failures are not errors: they are
/// in the summary.
pub fn run_cohort(
    manifest: &Manifest,
    outdir: &Path,
    runner: &dyn SubjectRunner,
    jobs: usize,
    observer: &(dyn Fn(&Event) + Sync),
) -> Result<CohortSummary, CohortError> {
    run_subjects(manifest, outdir, runner, jobs, &[], observer)?;
    summarize(manifest, outdir)
}

/// How one subject of [`run_subjects`] ended.
#[derive(Clone, Debug, PartialEq)]
pub struct SubjectRun {
    /// Its id.
    pub id: String,
    /// `None` when it is done (now, or skipped as done before); else its error, one line.
    pub error: Option<String>,
    /// Whether it was skipped as done before.
    pub skipped: bool,
}

/// Whether subject `s` of a cohort in `outdir` is done for a runner with `settings`: its
/// status record says done, with these settings and the inputs as they are now (size and
/// modification time), and its folder holds `summary.json`. The one definition of a
/// finished subject that [`run_subjects`] skips on (and so `cohort run`, and the workflow's
/// rules, which run `cohort run`).
pub fn is_done(outdir: &Path, s: &Subject, settings: &str) -> bool {
    done_with(outdir, s, settings, &inputs(s))
}

/// [`is_done`] with the inputs' sizes and times already read.
fn done_with(outdir: &Path, s: &Subject, settings: &str, inp: &[(String, u64, u64)]) -> bool {
    status_done(outdir, &s.id, settings, inp)
        && SubjectOutputs::in_folder(&subject_dir(outdir, &s.id)).is_finished()
}

/// Whether the status record of `id` says done with these settings and inputs.
pub(crate) fn status_done(
    outdir: &Path,
    id: &str,
    settings: &str,
    inp: &[(String, u64, u64)],
) -> bool {
    read_status(outdir, id)
        .is_some_and(|st| st.status == "done" && st.settings == settings && st.inputs == inp)
}

/// One item of [`run_items`]: its id, its folder, and the inputs its record fingerprints.
pub(crate) struct Item<'a> {
    pub id: &'a str,
    pub dir: PathBuf,
    pub inputs: Vec<&'a Path>,
}

/// The runner shared by cohorts and shape collections (docs/cohorts.md, docs/shapes.md):
/// the items `jobs` at a time, each skipped when its status record says done with
/// `settings` and its inputs and `finished(dir)` holds, else run by `run(index, dir)`
/// (a panic is its failure), its status record `outdir/status/ID.json` written after.
pub(crate) fn run_items(
    items: &[Item<'_>],
    outdir: &Path,
    settings: &str,
    jobs: usize,
    finished: &(dyn Fn(&Path) -> bool + Sync),
    run: &(dyn Fn(usize, &Path) -> Result<(), String> + Sync),
    observer: &(dyn Fn(&Event) + Sync),
) -> Result<Vec<SubjectRun>, CohortError> {
    if jobs == 0 {
        return Err(CohortError::Setting("--jobs must be at least 1".into()));
    }
    let status = outdir.join("status");
    std::fs::create_dir_all(&status)
        .map_err(|e| file_err(&status, format!("cannot create the output folder: {e}")))?;
    // Fail now, not after hours of work, if the folder is not writable.
    spdeshape_io::write_bytes(&status.join(".writable"), b"")?;
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<SubjectRun>>> = Mutex::new(vec![None; items.len()]);
    let first_error: Mutex<Option<CohortError>> = Mutex::new(None);
    let work = || loop {
        let i = next.fetch_add(1, Ordering::SeqCst);
        let Some(item) = items.get(i) else {
            break;
        };
        let id = item.id;
        let dir = &item.dir;
        // The inputs as they were when the run began are what its record says it used.
        let inp = fingerprints(&item.inputs);
        if status_done(outdir, id, settings, &inp) && finished(dir) {
            results.lock().unwrap_or_else(|p| p.into_inner())[i] = Some(SubjectRun {
                id: id.to_string(),
                error: None,
                skipped: true,
            });
            observer(&Event::Done {
                id,
                ok: true,
                skipped: true,
                seconds: 0.0,
            });
            continue;
        }
        observer(&Event::Start { id });
        let t = Instant::now();
        let res = std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))
            .and_then(|_| {
                std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(i, dir)))
                    .unwrap_or_else(|p| {
                        let msg = p
                            .downcast_ref::<String>()
                            .cloned()
                            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                            .unwrap_or_default();
                        Err(format!("the pipeline panicked: {msg}"))
                    })
            });
        let seconds = t.elapsed().as_secs_f64();
        let st = Status {
            id: id.to_string(),
            status: if res.is_ok() { "done" } else { "failed" }.into(),
            seconds,
            error: res.as_ref().err().map(|e| e.replace('\n', " ")),
            settings: settings.to_string(),
            inputs: inp,
        };
        results.lock().unwrap_or_else(|p| p.into_inner())[i] = Some(SubjectRun {
            id: id.to_string(),
            error: st.error.clone(),
            skipped: false,
        });
        let path = status_path(outdir, id);
        if let Err(e) = crate::write_json(&path, &st) {
            first_error
                .lock()
                .unwrap_or_else(|p| p.into_inner())
                .get_or_insert(e);
        }
        observer(&Event::Done {
            id,
            ok: res.is_ok(),
            skipped: false,
            seconds,
        });
    };
    std::thread::scope(|sc| {
        for _ in 0..jobs.min(items.len()) {
            sc.spawn(work);
        }
    });
    if let Some(e) = first_error.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    Ok(results
        .into_inner()
        .unwrap_or_else(|p| p.into_inner())
        .into_iter()
        .flatten()
        .collect())
}

/// The status, seconds and error a summary row shows for item `id` whose folder is
/// `finished` or not: a failed record, a done one, a finished folder without a record
/// (filled by hand or by another tool; `fallback_seconds`), or missing.
pub(crate) fn row_status(
    outdir: &Path,
    id: &str,
    finished: bool,
    fallback_seconds: &dyn Fn() -> f64,
) -> (&'static str, f64, Option<String>) {
    match read_status(outdir, id) {
        Some(st) if st.status == "failed" => ("failed", st.seconds, st.error),
        Some(st) if finished => ("done", st.seconds, None),
        None if finished => ("done", fallback_seconds(), None),
        _ => ("missing", 0.0, None),
    }
}

/// Runs the subjects of `manifest` into `outdir/subjects/ID/` with `jobs` at a time, the
/// subjects named in `only` (all when it is empty), writing each one's status record
/// `outdir/status/ID.json`; a subject that [`is_done`] is skipped. Writes no summary, so
/// that jobs running different subjects of one cohort at the same time (a workflow engine's)
/// do not race on it. Returns one [`SubjectRun`] per subject run, in manifest order.
///
/// # Errors
/// [`CohortError::Setting`] for `jobs == 0` or an id in `only` that the manifest does not
/// have; [`CohortError::File`] when the cohort folder cannot be created or written (before
/// any subject runs) or a status record cannot be written. Subject failures are not errors:
/// they are in the returned list and the status records.
pub fn run_subjects(
    manifest: &Manifest,
    outdir: &Path,
    runner: &dyn SubjectRunner,
    jobs: usize,
    only: &[String],
    observer: &(dyn Fn(&Event) + Sync),
) -> Result<Vec<SubjectRun>, CohortError> {
    if let Some(id) = only
        .iter()
        .find(|id| !manifest.subjects.iter().any(|s| &s.id == *id))
    {
        return Err(CohortError::Setting(format!(
            "subject {id} is not in {} (check the id column)",
            manifest.path.display()
        )));
    }
    let chosen: Vec<&Subject> = manifest
        .subjects
        .iter()
        .filter(|s| only.is_empty() || only.contains(&s.id))
        .collect();
    let subjects = outdir.join("subjects");
    std::fs::create_dir_all(&subjects)
        .map_err(|e| file_err(&subjects, format!("cannot create the cohort folder: {e}")))?;
    let items: Vec<Item> = chosen
        .iter()
        .map(|s| Item {
            id: &s.id,
            dir: subject_dir(outdir, &s.id),
            inputs: [Some(&s.pial), Some(&s.white), s.mask.as_ref()]
                .into_iter()
                .flatten()
                .map(|p| p.as_path())
                .collect(),
        })
        .collect();
    run_items(
        &items,
        outdir,
        &runner.settings(),
        jobs,
        &|dir| SubjectOutputs::in_folder(dir).is_finished(),
        &|i, dir| runner.run(chosen[i], dir),
        observer,
    )
}

/// The cohort summary of `outdir` for `manifest`, from the status records and the subject
/// folders (a folder with `summary.json` and no failed status counts as done, so folders
/// filled by `spdeshape subject` under a workflow engine summarize too); writes
/// `DIR/cohort.tsv` and `DIR/cohort.json`.
///
/// # Errors
/// [`CohortError::File`] when the summary cannot be written.
pub fn summarize(manifest: &Manifest, outdir: &Path) -> Result<CohortSummary, CohortError> {
    let rows: Vec<CohortRow> = manifest
        .subjects
        .iter()
        .map(|s| {
            let dir = subject_dir(outdir, &s.id);
            let finished = SubjectOutputs::in_folder(&dir).is_finished();
            let (status, seconds, error) =
                row_status(outdir, &s.id, finished, &|| summary_seconds(&dir));
            CohortRow {
                id: s.id.clone(),
                label: s.label.clone(),
                subject: s.subject.clone(),
                hemi: s.hemi.clone(),
                status: status.into(),
                seconds,
                error,
                qc: if status == "done" {
                    subject_qc(&dir)
                } else {
                    Qc::default()
                },
                extra: s.extra.clone(),
            }
        })
        .collect();
    let mut summary = CohortSummary {
        // Absolute, so the summary is usable from any working directory.
        manifest: std::path::absolute(&manifest.path).unwrap_or_else(|_| manifest.path.clone()),
        outdir: std::path::absolute(outdir).unwrap_or_else(|_| outdir.to_path_buf()),
        rows,
        warnings: Vec::new(),
    };
    // The page is a view of what is written: a failure to draw it is a warning, as for a
    // subject's report (docs/cohorts.md).
    if let Err(e) = crate::report::write_cohort_report(outdir, &summary, None) {
        summary
            .warnings
            .push(format!("report.html was not updated: {e}"));
    }
    crate::write_json(&outdir.join("cohort.json"), &summary)?;
    let mut tsv = String::from("id\tlabel\tstatus\tseconds\terror");
    for c in Qc::COLUMNS
        .iter()
        .map(|c| c.to_string())
        .chain(manifest.extra_columns.iter().cloned())
    {
        tsv.push('\t');
        tsv.push_str(&c);
    }
    tsv.push('\n');
    for r in &summary.rows {
        let mut cells = vec![
            r.id.clone(),
            r.label.clone().unwrap_or_default(),
            r.status.clone(),
            format!("{:.3}", r.seconds),
            r.error.clone().unwrap_or_default().replace('\t', " "),
        ];
        cells.extend(r.qc.cells());
        cells.extend(r.extra.iter().map(|(_, v)| v.clone()));
        tsv.push_str(&cells.join("\t"));
        tsv.push('\n');
    }
    spdeshape_io::write_bytes(&outdir.join("cohort.tsv"), tsv.as_bytes())?;
    Ok(summary)
}

fn summary_seconds(dir: &Path) -> f64 {
    std::fs::read(SubjectOutputs::in_folder(dir).summary)
        .ok()
        .and_then(|b| serde_json::from_slice::<serde_json::Value>(&b).ok())
        .and_then(|v| v["seconds"].as_f64())
        .unwrap_or(0.0)
}

/// The estimated needs ([`spdeshape_pipeline::estimate_resources`]) of every subject of
/// `manifest` run with `template`'s settings (its surfaces and mask replaced by each
/// subject's), in manifest order, the surfaces read in parallel; a subject whose surfaces
/// cannot be read has its error (one line) in place of an estimate.
pub fn estimate_cohort(
    manifest: &Manifest,
    template: &SubjectSettings,
) -> Vec<(String, Result<spdeshape_pipeline::SubjectResources, String>)> {
    use rayon::prelude::*;
    manifest
        .subjects
        .par_iter()
        .map(|subject| {
            let mut s = template.clone();
            s.pial = subject.pial.clone();
            s.white = subject.white.clone();
            s.gm.mask = subject.mask.clone();
            let r = spdeshape_pipeline::estimate_resources(&s).map_err(|e| e.to_string());
            (subject.id.clone(), r)
        })
        .collect()
}
