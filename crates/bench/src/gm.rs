//! `spdeshape-bench gm-mesh`: gray-matter meshing, one pair or the stress corpus.
use anyhow::Result;
use clap::Args;
use spdeshape_meshgen::{CortexMask, GmParams, TetParams};
use spdeshape_pipeline::{read_surface, GmSettings};
use std::path::{Path, PathBuf};

/// Options of `spdeshape bench gm-mesh`.
#[derive(Args)]
pub struct BenchGmArgs {
    /// Pial surface.
    #[arg(long, default_value = "bench-data/pycortex_S1/pia_lh.gii")]
    pial: PathBuf,
    /// White surface.
    #[arg(long, default_value = "bench-data/pycortex_S1/wm_lh.gii")]
    white: PathBuf,
    /// Maximum tet volume.
    #[arg(long, default_value_t = 0.8)]
    max_volume: f64,
    /// Decimate to this many faces per surface first.
    #[arg(long)]
    faces: Option<usize>,
    /// The stress corpus instead: every hemisphere found (fsaverage5 left and right from
    /// tests/data, pycortex S1 left from bench-data at full resolution and at 120k faces)
    /// as it is and perturbed (jitter along the normals, folds pushed through each other,
    /// nearly coincident sheets, pial vertices moved past a neighbour); per case the
    /// rounds, escalation and remeshing steps, moves, time and success.
    #[arg(long)]
    corpus: bool,
    /// With --corpus: only the cases whose name contains this text.
    #[arg(long)]
    only: Option<String>,
    /// Only the paired decimation (to --faces, default 120,000), `--runs` times: seconds,
    /// collapses and a fingerprint of the faces kept (equal fingerprints: the same mesh).
    #[arg(long)]
    decimation: bool,
    /// Runs of --decimation.
    #[arg(long, default_value_t = 3)]
    runs: usize,
}

/// `spdeshape bench gm-mesh`: one meshing run with each stage's time.
pub fn bench(a: BenchGmArgs) -> Result<()> {
    if a.corpus {
        return corpus(&a);
    }
    if a.decimation {
        return decimation(&a);
    }
    let (pial, white, max_volume, faces): (&Path, &Path, f64, Option<usize>) =
        (&a.pial, &a.white, a.max_volume, a.faces);
    let tet = GmSettings::default().tetgen()?;
    let t = std::time::Instant::now();
    let (p, w) = (read_surface(pial)?, read_surface(white)?);
    let read = t.elapsed().as_secs_f64();
    let params = GmParams {
        target_faces: faces,
        tet: TetParams {
            max_volume: (max_volume > 0.0).then_some(max_volume),
            ..TetParams::default()
        },
        ..GmParams::default()
    };
    let t = std::time::Instant::now();
    let (mesh, r) = spdeshape_meshgen::generate(
        &p,
        &w,
        &CortexMask::Auto { wall_tol: None },
        &params,
        &tet,
        &mut |_| {},
    )?;
    let total = t.elapsed().as_secs_f64();
    println!(
        "{} + {}: {} vertices, {} faces per surface; read in {read:.2} s",
        pial.display(),
        white.display(),
        r.input_vertices,
        r.input_faces
    );
    println!(
        "  medial wall {} vertices, {} band loops, {} cortex vertices left out",
        r.mask.medial, r.band_loops, r.dropped_cortex
    );
    for (i, round) in r.rounds.iter().enumerate() {
        println!(
            "  round {}: {} intersecting pairs (pial-pial {}, white-white {}, pial-white {}, band {}), moved {} pial and {} white vertices",
            i + 1,
            round.found.pairs,
            round.found.pial_pial,
            round.found.white_white,
            round.found.pial_white,
            round.found.band,
            round.pial_moved,
            round.white_moved
        );
    }
    println!(
        "  largest move: pial {:.3}, white {:.3}",
        r.pial_moved.1, r.white_moved.1
    );
    for (stage, s) in &r.seconds {
        println!("  {stage:<16} {s:8.2} s");
    }
    println!(
        "  total            {total:8.2} s: {} vertices ({} added), {} tets, volume {:.1}",
        mesh.n_vertices(),
        r.steiner_points,
        mesh.n_tets(),
        r.volume
    );
    Ok(())
}

/// `bench gm-mesh --decimation`: the paired decimation alone, timed.
fn decimation(a: &BenchGmArgs) -> Result<()> {
    let target = a.faces.unwrap_or(120_000);
    let (p, w) = (read_surface(&a.pial)?, read_surface(&a.white)?);
    let pair = spdeshape_meshgen::SurfacePair::new(&p, &w)?;
    let cortex = pair.auto_cortex(pair.default_wall_tol());
    let mut times = Vec::new();
    for run in 1..=a.runs.max(1) {
        let t = std::time::Instant::now();
        let (out, c2, rep) = spdeshape_meshgen::decimate::decimate(&pair, &cortex, target)?;
        let s = t.elapsed().as_secs_f64();
        // FNV-1a over the kept faces and the cortex mask: equal for equal meshes.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let words = out.faces.iter().flatten().copied();
        let mask = c2.iter().map(|&c| c as u32);
        for x in words.chain(mask) {
            for b in x.to_le_bytes() {
                h = (h ^ b as u64).wrapping_mul(0x100_0000_01b3);
            }
        }
        println!(
            "run {run}: {s:.3} s, {} collapses ({:.1} us each), {} -> {} faces, fingerprint {h:016x}",
            rep.vertices_removed,
            1e6 * s / rep.vertices_removed.max(1) as f64,
            rep.faces_before,
            rep.faces_after
        );
        times.push(s);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "median {:.3} s over {} runs",
        times[times.len() / 2],
        times.len()
    );
    Ok(())
}

/// The stress corpus's cases: (name, pial, white, decimate to, perturbation, seed).
type Case = (
    String,
    PathBuf,
    PathBuf,
    Option<usize>,
    Option<spdeshape_meshgen::stress::Perturbation>,
    u64,
);

fn corpus_cases(a: &BenchGmArgs) -> Vec<Case> {
    use spdeshape_meshgen::stress::{Perturbation, Surfaces};
    let mut bases: Vec<(String, PathBuf, PathBuf, Option<usize>)> = Vec::new();
    for side in ["left", "right"] {
        bases.push((
            format!("fsaverage5 {side}"),
            PathBuf::from(format!("tests/data/fsaverage5/pial_{side}.gii.gz")),
            PathBuf::from(format!("tests/data/fsaverage5/white_{side}.gii.gz")),
            None,
        ));
    }
    if a.pial.exists() && a.white.exists() {
        bases.push(("S1 left".into(), a.pial.clone(), a.white.clone(), None));
        bases.push((
            "S1 left 120k".into(),
            a.pial.clone(),
            a.white.clone(),
            Some(120_000),
        ));
        // The right hemisphere beside the default left one, when it is there.
        let right = |p: &Path| {
            let name = p.file_name()?.to_str()?.replace("_lh", "_rh");
            Some(p.with_file_name(name)).filter(|q| q.exists() && q.as_path() != p)
        };
        if let (Some(p), Some(w)) = (right(&a.pial), right(&a.white)) {
            bases.push(("S1 right".into(), p, w, None));
        }
    }
    let kinds: Vec<(&str, Option<Perturbation>)> = vec![
        ("as is", None),
        (
            "jitter pial 0.2-0.5",
            Some(Perturbation::Jitter {
                patches: 20,
                radius: 10.0,
                amplitude: (0.2, 0.5),
                surfaces: Surfaces::Pial,
            }),
        ),
        (
            "jitter both 0.2-0.5",
            Some(Perturbation::Jitter {
                patches: 20,
                radius: 10.0,
                amplitude: (0.2, 0.5),
                surfaces: Surfaces::Both,
            }),
        ),
        (
            "folds 2 mm",
            Some(Perturbation::Fold {
                patches: 10,
                radius: 8.0,
                height: 2.0,
            }),
        ),
        (
            "sheets 0.05 mm",
            Some(Perturbation::Sheets {
                patches: 10,
                radius: 8.0,
                gap: 0.05,
            }),
        ),
        (
            "spikes",
            Some(Perturbation::Spikes {
                count: 50,
                past: 0.6,
            }),
        ),
    ];
    let mut out = Vec::new();
    for (i, (b, p, w, f)) in bases.iter().enumerate() {
        for (k, (kind, pert)) in kinds.iter().enumerate() {
            // The seed depends on the case alone, not on which cases run (the first five
            // kinds keep the seeds they had before the spikes were added).
            let seed = if k < 5 {
                1000 + (i * 5 + k) as u64
            } else {
                2000 + (i * kinds.len() + k) as u64
            };
            out.push((
                format!("{b}, {kind}"),
                p.clone(),
                w.clone(),
                *f,
                pert.clone(),
                seed,
            ));
        }
    }
    match &a.only {
        Some(t) => out
            .into_iter()
            .filter(|c| c.0.contains(t.as_str()))
            .collect(),
        None => out,
    }
}

/// `bench gm-mesh --corpus`.
fn corpus(a: &BenchGmArgs) -> Result<()> {
    use spdeshape_meshgen::{stress, SurfacePair};
    let tet = GmSettings::default().tetgen()?;
    let params = GmParams {
        tet: TetParams {
            max_volume: (a.max_volume > 0.0).then_some(a.max_volume),
            ..TetParams::default()
        },
        repair: spdeshape_meshgen::RepairParams {
            count_near: true,
            ..Default::default()
        },
        ..GmParams::default()
    };
    let cases = corpus_cases(a);
    println!("{} cases; repair {:?}", cases.len(), params.repair);
    let (mut ok, mut all) = (0, 0);
    for (name, pial, white, faces, pert, seed) in &cases {
        all += 1;
        let (p, w) = (read_surface(pial)?, read_surface(white)?);
        let (p, w) = match pert {
            None => (p, w),
            Some(pert) => {
                let pair = SurfacePair::new(&p, &w)?;
                let cortex = pair.auto_cortex(pair.default_wall_tol());
                let q = stress::perturb(&pair, &cortex, pert, *seed);
                (
                    spdeshape_mesh::TriMesh::new(q.pial, q.faces.clone())?,
                    spdeshape_mesh::TriMesh::new(q.white, q.faces)?,
                )
            }
        };
        let params = GmParams {
            target_faces: *faces,
            ..params.clone()
        };
        let t = std::time::Instant::now();
        let res = spdeshape_meshgen::generate(
            &p,
            &w,
            &CortexMask::Auto { wall_tol: None },
            &params,
            &tet,
            &mut |_| {},
        );
        let secs = t.elapsed().as_secs_f64();
        match res {
            Ok((mesh, r)) => {
                ok += 1;
                let steps = |s| spdeshape_meshgen::repair::rounds_of(&r.rounds, s);
                let mv = |m: &spdeshape_meshgen::MoveStats| {
                    format!(
                        "{} moved, >0.5/1/2 mm {}/{}/{}, p99 {:.2}, max {:.2}",
                        m.moved, m.over[0], m.over[1], m.over[2], m.p99, m.max
                    )
                };
                let near = format!(
                    "{}: pial-pial {}, white-white {}, pial-white {}, band {}",
                    r.near_contacts.pairs,
                    r.near_contacts.pial_pial,
                    r.near_contacts.white_white,
                    r.near_contacts.pial_white,
                    r.near_contacts.band
                );
                println!(
                    "{name}: ok in {secs:.1} s; {} defects; rounds push {} smooth {} towards {} remesh {} ({} vertices out); near contacts {}; tetgen runs {}{}; pial {}; white {}; {} tets",
                    r.defects_initial.pairs,
                    steps(spdeshape_meshgen::Step::Push),
                    steps(spdeshape_meshgen::Step::Smooth),
                    steps(spdeshape_meshgen::Step::Towards),
                    steps(spdeshape_meshgen::Step::Remesh),
                    r.remeshed.len(),
                    near,
                    r.tet_attempts.len(),
                    if r.boundary_steiner_points > 0 {
                        format!(" ({} points added on the surface)", r.boundary_steiner_points)
                    } else {
                        String::new()
                    },
                    mv(&r.pial_moves),
                    mv(&r.white_moves),
                    mesh.n_tets()
                );
            }
            Err(e) => println!("{name}: FAILED in {secs:.1} s: {e}"),
        }
    }
    println!("{ok} of {all} cases meshed");
    Ok(())
}
