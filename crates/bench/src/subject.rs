//! `spdeshape-bench subject`: the one-subject pipeline, stage by stage.
use anyhow::Result;
use clap::Args;
use spdeshape_pipeline::{run_subject, SubjectSettings};
use std::path::PathBuf;

/// Options of `spdeshape bench subject`.
#[derive(Args)]
pub struct BenchSubjectArgs {
    /// Pial surface.
    #[arg(long, default_value = "bench-data/pycortex_S1/pia_lh.gii")]
    pial: PathBuf,
    /// White surface.
    #[arg(long, default_value = "bench-data/pycortex_S1/wm_lh.gii")]
    white: PathBuf,
    /// Sizes to run, as faces per surface after decimation (0: full resolution, no
    /// decimation). Default: the thesis's 120,000, then full resolution.
    #[arg(long, value_delimiter = ',', default_values_t = [120_000usize, 0])]
    faces: Vec<usize>,
    /// Runs of each size (median and spread printed when more than one).
    #[arg(long, default_value_t = 1)]
    runs: usize,
    /// Run the spectrum beside the heat field, thickness and landmarks (`subject
    /// --overlap`); the seconds of the stages run side by side then include sharing the
    /// cores, and a stage's peak is that of the whole overlapped part.
    #[arg(long)]
    overlap: bool,
    /// Compare builds instead: `spdeshape` executables, each run as `subject` in a child
    /// process, in turn (run 1 of each, then run 2 of each, ...), so that they share the
    /// machine's state of the moment; per build the stage table, and each build's median
    /// total over the first's. The peak is the child's `VmHWM`, read every 20 ms.
    #[arg(long, value_delimiter = ',')]
    builds: Vec<PathBuf>,
}

/// One run of `bench subject`: seconds per row of the table, peak memory.
struct SubjectRun {
    rows: Vec<(String, f64)>,
    /// Per stage record, the peak resident memory since the record before (MiB): a stage's
    /// own peak when the stages run one at a time.
    peaks: Vec<(String, f64)>,
    total: f64,
    peak_mib: Option<f64>,
    vertices: usize,
    tets: usize,
}

/// Resets this process's peak resident memory (Linux 4.0+: writing 5 to
/// `/proc/self/clear_refs`), so that `VmHWM` is the peak of what follows.
fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

fn subject_once(a: &BenchSubjectArgs, faces: usize) -> Result<SubjectRun> {
    let dir = tempfile::tempdir()?;
    let mut s = SubjectSettings::new(a.pial.clone(), a.white.clone(), dir.path().join("s"));
    s.gm.faces = (faces > 0).then_some(faces);
    s.concurrent = a.overlap;
    let peak_ok = reset_peak();
    let mut peaks = Vec::new();
    let summary = run_subject(&s, &mut |r| {
        if let Some(m) = spdeshape_sparse::memory::peak_mib().filter(|_| peak_ok) {
            peaks.push((r.stage.to_string(), m));
            reset_peak();
        }
    })?;
    // The run's peak: the largest of the stages' and of what followed the last record.
    let peak_mib = if peak_ok {
        spdeshape_sparse::memory::peak_mib()
            .map(|last| peaks.iter().map(|p| p.1).fold(last, f64::max))
    } else {
        None
    };
    let stages: Vec<(String, Option<f64>)> = summary
        .stages
        .iter()
        .map(|r| (r.stage.to_string(), r.seconds))
        .collect();
    let (rows, vertices, tets) = rows_of(&s.outputs().gm_report, &stages, faces)?;
    Ok(SubjectRun {
        rows,
        peaks,
        total: summary.seconds,
        peak_mib,
        vertices,
        tets,
    })
}

/// Named figures of one run, in table order.
type Rows = Vec<(String, f64)>;

/// The table's rows of one finished subject folder: each stage's seconds, the gm-mesh stage
/// split (from its report) into decimation, TetGen and the rest; and the mesh's counts.
fn rows_of(
    gm_report: &std::path::Path,
    stages: &[(String, Option<f64>)],
    faces: usize,
) -> Result<(Rows, usize, usize)> {
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(gm_report)?)?;
    let gm_seconds: Vec<(String, f64)> = report["seconds"]
        .as_array()
        .map(|v| {
            v.iter()
                .filter_map(|p| Some((p[0].as_str()?.to_string(), p[1].as_f64()?)))
                .collect()
        })
        .unwrap_or_default();
    let part = |name: &str| {
        gm_seconds
            .iter()
            .filter(|(n, _)| n == name)
            .map(|(_, t)| t)
            .fold(0.0, |a, b| a + b)
    };
    let mut rows = Vec::new();
    for (stage, seconds) in stages {
        let t = seconds.unwrap_or(0.0);
        if stage == "gm-mesh" {
            let (dec, tet) = (part("decimate"), part("tetrahedralize"));
            if faces > 0 {
                rows.push(("gm-mesh: decimation".to_string(), dec));
            }
            rows.push(("gm-mesh: TetGen".to_string(), tet));
            rows.push(("gm-mesh: rest".to_string(), (t - dec - tet).max(0.0)));
        } else {
            rows.push((stage.clone(), t));
        }
    }
    let count = |k: &str| report[k].as_u64().unwrap_or(0) as usize;
    Ok((rows, count("vertices"), count("tets")))
}

/// One `subject` run of the executable `exe` in a child process, in a fresh folder: its
/// rows (from `summary.json` and `gm.json`), total and peak.
fn subject_child(a: &BenchSubjectArgs, exe: &std::path::Path, faces: usize) -> Result<SubjectRun> {
    let dir = tempfile::tempdir()?;
    let out = dir.path().join("s");
    let mut cmd = std::process::Command::new(exe);
    cmd.arg("subject")
        .arg("--pial")
        .arg(&a.pial)
        .arg("--white")
        .arg(&a.white)
        .arg("-q")
        .arg("-o")
        .arg(&out);
    if faces > 0 {
        cmd.arg("--faces").arg(faces.to_string());
    }
    if a.overlap {
        cmd.arg("--overlap");
    }
    let mut child = cmd.spawn()?;
    let status_file = format!("/proc/{}/status", child.id());
    let mut peak_kb: Option<f64> = None;
    let status = loop {
        if let Some(st) = child.try_wait()? {
            break st;
        }
        if let Some(kb) = std::fs::read_to_string(&status_file).ok().and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        }) {
            peak_kb = Some(peak_kb.map_or(kb, |p| p.max(kb)));
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    anyhow::ensure!(
        status.success(),
        "{} subject failed: {status}",
        exe.display()
    );
    let o = spdeshape_pipeline::SubjectOutputs::in_folder(&out);
    let summary: serde_json::Value = serde_json::from_slice(&std::fs::read(&o.summary)?)?;
    let stages: Vec<(String, Option<f64>)> = summary["stages"]
        .as_array()
        .map(|v| {
            v.iter()
                .filter_map(|r| Some((r["stage"].as_str()?.to_string(), r["seconds"].as_f64())))
                .collect()
        })
        .unwrap_or_default();
    let (rows, vertices, tets) = rows_of(&o.gm_report, &stages, faces)?;
    Ok(SubjectRun {
        rows,
        peaks: Vec::new(),
        total: summary["seconds"].as_f64().unwrap_or(f64::NAN),
        peak_mib: peak_kb.map(|kb| kb / 1024.0),
        vertices,
        tets,
    })
}

/// `spdeshape bench subject`: the one-subject pipeline, from the surfaces to the
/// landmarks, at each size; seconds per stage (gm-mesh split into decimation, TetGen and
/// the rest), total and peak memory.
pub fn bench(a: BenchSubjectArgs) -> Result<()> {
    anyhow::ensure!(a.runs > 0, "--runs must be at least 1");
    // The builds: this one in-process, or each given executable in a child process.
    let labels: Vec<String> = if a.builds.is_empty() {
        vec!["this build".to_string()]
    } else {
        a.builds.iter().map(|b| b.display().to_string()).collect()
    };
    let stats = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let n = v.len();
        let med = if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        };
        (med, v[0], v[n - 1])
    };
    for &faces in &a.faces {
        let size = if faces > 0 {
            format!("--faces {faces}")
        } else {
            "full resolution".to_string()
        };
        let mut runs: Vec<Vec<SubjectRun>> = labels.iter().map(|_| Vec::new()).collect();
        for k in 0..a.runs {
            for (b, label) in labels.iter().enumerate() {
                let r = match a.builds.get(b) {
                    Some(exe) => subject_child(&a, exe, faces)?,
                    None => subject_once(&a, faces)?,
                };
                println!(
                    "{} + {} ({size}), {label}, run {}: {} vertices, {} tets, {:.2} s, peak {}",
                    a.pial.display(),
                    a.white.display(),
                    k + 1,
                    r.vertices,
                    r.tets,
                    r.total,
                    r.peak_mib
                        .map_or("unknown".to_string(), |m| format!("{m:.0} MiB"))
                );
                runs[b].push(r);
            }
        }
        // One row per named figure of any build's first run: median (min-max) per build.
        let mut names: Vec<String> = Vec::new();
        for r in &runs {
            for (n, _) in r[0].rows.iter().chain(&r[0].peaks) {
                if !names.contains(n) {
                    names.push(n.clone());
                }
            }
        }
        let cell = |v: &mut Vec<f64>, digits: usize| {
            if v.is_empty() {
                return "-".to_string();
            }
            let (m, lo, hi) = stats(v);
            format!("{m:.digits$} ({lo:.digits$}-{hi:.digits$})")
        };
        println!(
            "| stage ({size}), median (min-max) of {} runs | {} |",
            a.runs,
            labels.join(" | ")
        );
        println!("|---|{}", "---|".repeat(labels.len()));
        for name in &names {
            let mut line = format!("| {name} |");
            for r in &runs {
                let mut v: Vec<f64> = r
                    .iter()
                    .filter_map(|x| x.rows.iter().find(|p| &p.0 == name).map(|p| p.1))
                    .collect();
                line += &format!(" {} |", cell(&mut v, 2));
            }
            if runs.iter().any(|r| r[0].rows.iter().any(|p| &p.0 == name)) {
                println!("{line}");
            }
        }
        let mut totals = Vec::new();
        let mut line = "| **total** |".to_string();
        for r in &runs {
            let mut v: Vec<f64> = r.iter().map(|x| x.total).collect();
            totals.push(stats(&mut v.clone()).0);
            line += &format!(" **{}** |", cell(&mut v, 2));
        }
        println!("{line}");
        for name in &names {
            let mut line = format!("| peak MiB until {name} was recorded |");
            let mut any = false;
            for r in &runs {
                let mut v: Vec<f64> = r
                    .iter()
                    .filter_map(|x| x.peaks.iter().find(|p| &p.0 == name).map(|p| p.1))
                    .collect();
                any |= !v.is_empty();
                line += &format!(" {} |", cell(&mut v, 0));
            }
            if any {
                println!("{line}");
            }
        }
        let mut line = "| peak memory, MiB |".to_string();
        for r in &runs {
            let mut v: Vec<f64> = r.iter().filter_map(|x| x.peak_mib).collect();
            line += &format!(" {} |", cell(&mut v, 0));
        }
        println!("{line}");
        if labels.len() > 1 {
            let mut line = "| median total / the first build's |".to_string();
            for t in &totals {
                line += &format!(" **{:.3}** |", t / totals[0]);
            }
            println!("{line}");
        }
    }
    Ok(())
}
