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
    // The gm-mesh stage split as the table does: decimation, TetGen, the rest.
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&s.outputs().gm_report)?)?;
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
    for r in &summary.stages {
        let t = r.seconds.unwrap_or(0.0);
        if r.stage == "gm-mesh" {
            let (dec, tet) = (part("decimate"), part("tetrahedralize"));
            if faces > 0 {
                rows.push(("gm-mesh: decimation".to_string(), dec));
            }
            rows.push(("gm-mesh: TetGen".to_string(), tet));
            rows.push(("gm-mesh: rest".to_string(), (t - dec - tet).max(0.0)));
        } else {
            rows.push((r.stage.to_string(), t));
        }
    }
    let count = |k: &str| report[k].as_u64().unwrap_or(0) as usize;
    Ok(SubjectRun {
        rows,
        peaks,
        total: summary.seconds,
        peak_mib,
        vertices: count("vertices"),
        tets: count("tets"),
    })
}

/// `spdeshape bench subject`: the one-subject pipeline, from the surfaces to the
/// landmarks, at each size; seconds per stage (gm-mesh split into decimation, TetGen and
/// the rest), total and peak memory.
pub fn bench(a: BenchSubjectArgs) -> Result<()> {
    anyhow::ensure!(a.runs > 0, "--runs must be at least 1");
    for &faces in &a.faces {
        let size = if faces > 0 {
            format!("--faces {faces}")
        } else {
            "full resolution".to_string()
        };
        let mut runs = Vec::new();
        for k in 0..a.runs {
            let r = subject_once(&a, faces)?;
            println!(
                "{} + {} ({size}), run {}: {} vertices, {} tets, {:.2} s, peak {}",
                a.pial.display(),
                a.white.display(),
                k + 1,
                r.vertices,
                r.tets,
                r.total,
                r.peak_mib
                    .map_or("unknown".to_string(), |m| format!("{m:.0} MiB"))
            );
            runs.push(r);
        }
        println!("| stage ({size}) | median s | min-max s |");
        println!("|---|---|---|");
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
        // One table row per named figure of the first run: median and range over the runs.
        let rows = |pick: fn(&SubjectRun) -> &[(String, f64)], label: &str, digits: usize| {
            for (i, (name, _)) in pick(&runs[0]).iter().enumerate() {
                let mut v: Vec<f64> = runs
                    .iter()
                    .filter_map(|r| pick(r).get(i).map(|x| x.1))
                    .collect();
                let (m, lo, hi) = stats(&mut v);
                let name = label.replace("{}", name);
                println!("| {name} | {m:.digits$} | {lo:.digits$}-{hi:.digits$} |");
            }
        };
        rows(|r| &r.rows, "{}", 2);
        let mut v: Vec<f64> = runs.iter().map(|r| r.total).collect();
        let (m, lo, hi) = stats(&mut v);
        println!("| total | {m:.2} | {lo:.2}-{hi:.2} |");
        rows(|r| &r.peaks, "peak MiB until {} was recorded", 0);
        let mut p: Vec<f64> = runs.iter().filter_map(|r| r.peak_mib).collect();
        if !p.is_empty() {
            let (m, lo, hi) = stats(&mut p);
            println!("| peak memory, MiB | {m:.0} | {lo:.0}-{hi:.0} |");
        }
    }
    Ok(())
}
