//! `spdeshape-bench classify|cohort|stats`: cross-validation, a simulated cohort, group statistics.
use anyhow::Result;
use clap::Args;
use spdeshape_cohort::{
    classify, run_cohort, simulate_cohort, thickness_t, ClassifyReport, ClassifySettings,
    FeatureKind, Manifest, SimulateSettings,
};
use spdeshape_learn::{Classifier, CvParams};
use std::path::PathBuf;

#[derive(Args)]
pub struct BenchClassifyArgs {
    /// Subjects (half positive).
    #[arg(long, default_value_t = 500)]
    subjects: usize,
    /// Features per subject.
    #[arg(long, default_value_t = 5000)]
    features: usize,
    /// Folds.
    #[arg(long, default_value_t = 10)]
    folds: usize,
    /// Repetitions.
    #[arg(long, default_value_t = 10)]
    repeats: usize,
}

/// `spdeshape bench classify`: repeated k-fold CV on synthetic features (uniform noise, the
/// positives shifted by 0.3 in 1% of the features), linear SVM and AdaBoost.
pub fn bench_classify(a: BenchClassifyArgs) -> Result<()> {
    use rand::{Rng, SeedableRng};
    let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let y: Vec<bool> = (0..a.subjects).map(|i| i % 2 == 0).collect();
    let informative = (a.features / 100).max(1);
    let x = faer::Mat::<f64>::from_fn(a.subjects, a.features, |i, j| {
        r.random_range(-1.0..1.0) + if y[i] && j < informative { 0.3 } else { 0.0 }
    });
    let cv = CvParams {
        folds: a.folds,
        repeats: a.repeats,
        ..Default::default()
    };
    println!(
        "{} subjects x {} features, {} x {}-fold stratified CV, {} threads",
        a.subjects,
        a.features,
        a.repeats,
        a.folds,
        rayon_threads()
    );
    for c in [Classifier::LINEAR_SVM, Classifier::ADABOOST] {
        let t = std::time::Instant::now();
        let rep =
            spdeshape_learn::cross_validate(x.as_ref(), &y, &spdeshape_learn::Recipe::new(c), &cv)?;
        println!(
            "  {:<55} {:8.2} s   ACC {:.3} ± {:.3}  AUC {:.3}",
            c.describe(),
            t.elapsed().as_secs_f64(),
            rep.mean.acc,
            rep.std.acc,
            rep.mean.auc
        );
    }
    Ok(())
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

#[derive(Args)]
pub struct BenchCohortArgs {
    /// Template pial surface.
    #[arg(long, default_value = "tests/data/fsaverage5/pial_left.gii.gz")]
    pial: PathBuf,
    /// Template white surface.
    #[arg(long, default_value = "tests/data/fsaverage5/white_left.gii.gz")]
    white: PathBuf,
    /// Subjects per group (AD thinned, CU not).
    #[arg(long, default_value_t = 20)]
    per_group: usize,
    /// Thinning at the region centre.
    #[arg(long, default_value_t = 0.3)]
    effect: f64,
    /// Subjects at a time.
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Cohort folder (kept; default: a temporary folder).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Subjects with triangulations of their own (`simulate cohort --native`), through
    /// `cohort manifest` and compared on the template through their spheres; needs
    /// --sphere.
    #[arg(long)]
    native: bool,
    /// The template's registered sphere, for --native.
    #[arg(long, default_value = "tests/data/fsaverage5/sphere_left.gii.gz")]
    sphere: PathBuf,
    /// Options for every subject after `--` (default: the subject defaults).
    #[arg(last = true)]
    subject_options: Vec<String>,
}

/// `spdeshape bench cohort`: simulate, `cohort run`, `cohort classify`; per-subject and total
/// times, and the thesis's Tables 2-5 in form on the simulated cohort.
pub fn bench_cohort(a: BenchCohortArgs) -> Result<()> {
    let tmp = tempfile::tempdir()?;
    let dir = a.output.clone().unwrap_or_else(|| tmp.path().to_path_buf());
    let t_all = std::time::Instant::now();
    let mut s = SimulateSettings::new(a.pial.clone(), a.white.clone(), dir.join("sim"));
    s.per_group = a.per_group;
    s.effect = a.effect;
    if a.native {
        s.native = Some(spdeshape_cohort::simulate::Native::new(a.sphere.clone()));
    }
    let written = simulate_cohort(&s)?;
    let t_sim = t_all.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let manifest = if a.native {
        let m = spdeshape_cohort::freesurfer::manifest_from_subjects_dir(
            &dir.join("sim").join("subjects"),
            None,
            &["lh"],
            Some(&written),
        )?;
        let path = dir.join("cohort.tsv");
        spdeshape_io::write_bytes(&path, m.text.as_bytes())?;
        Manifest::read(&path)?
    } else {
        Manifest::read(&written)?
    };
    let t_manifest = t.elapsed().as_secs_f64();
    let template = a.native.then(|| spdeshape_cohort::TemplateSource {
        path: dir.join("sim").join("template"),
        mask: None,
    });
    let runner = spdeshape_cohort::ChildProcess {
        exe: crate::spdeshape_exe()?,
        options: a.subject_options.clone(),
    };
    let out = dir.join("cohort");
    let t = std::time::Instant::now();
    let summary = run_cohort(&manifest, &out, &runner, a.jobs, &|_| {})?;
    let t_run = t.elapsed().as_secs_f64();
    println!(
        "{} subjects from {} ({} vertices per surface{}), --jobs {}, subject options [{}]",
        summary.rows.len(),
        a.pial.display(),
        summary
            .rows
            .first()
            .and_then(|_| spdeshape_pipeline::read_surface(&a.pial).ok())
            .map_or(0, |m| m.n_vertices()),
        if a.native {
            "; each subject re-triangulated, its own vertex count"
        } else {
            ""
        },
        a.jobs,
        a.subject_options.join(" ")
    );
    println!("\n| subject | status | seconds | input vertices | vertices | tets |\n|---|---|---|---|---|---|");
    for (r, m) in summary.rows.iter().zip(&manifest.subjects) {
        println!(
            "| {} | {} | {:.1} | {} | {} | {} |",
            r.id,
            r.status,
            r.seconds,
            spdeshape_pipeline::read_surface(&m.pial).map_or(0, |p| p.n_vertices()),
            r.qc.vertices.unwrap_or(0),
            r.qc.tets.unwrap_or(0)
        );
    }
    let times: Vec<f64> = summary.rows.iter().map(|r| r.seconds).collect();
    let mean = times.iter().sum::<f64>() / times.len().max(1) as f64;
    let t = std::time::Instant::now();
    let groups = vec!["AD".to_string(), "CU".to_string()];
    let settings = |features: Vec<FeatureKind>, landmarks: Vec<usize>| {
        let mut cs = ClassifySettings::new(features, groups.clone());
        cs.landmarks = landmarks;
        cs.template = template.clone();
        cs
    };
    let table = |features: Vec<FeatureKind>, landmarks: Vec<usize>| -> Result<ClassifyReport> {
        Ok(classify(&out, &settings(features, landmarks))?)
    };
    let mut tables = vec![
        (
            "Tables 2-3 in form: tHFS (grouped, AdaBoost) and thickness (linear SVM, all vertices)",
            table(vec![FeatureKind::Thfs, FeatureKind::Thickness], vec![0])?,
        ),
        (
            "Table 4 in form: SIWKS at PPD landmarks (linear SVM, pca_axes); 0 = Full",
            table(vec![FeatureKind::Siwks], vec![0, 100, 150, 200])?,
        ),
        (
            "Table 5 in form: WKS at PPD landmarks (linear SVM, pca_axes); 0 = Global",
            table(vec![FeatureKind::Wks], vec![0, 50, 100, 200])?,
        ),
    ];
    if a.native {
        let mut cs = settings(vec![FeatureKind::Siwks], vec![100, 200]);
        cs.descriptors_at = spdeshape_cohort::Sites::Template;
        cs.mode = spdeshape_learn::Mode::Concat;
        tables.push((
            "SIWKS at template vertices (linear SVM, concat)",
            classify(&out, &cs)?,
        ));
    }
    let t_classify = t.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let tmap = thickness_t(
        &out,
        &settings(vec![FeatureKind::Thickness], vec![0]),
        "AD",
        "CU",
    )?;
    let t_tmap = t.elapsed().as_secs_f64();
    for (title, rep) in &tables {
        println!("\n{title}\n\n| features | landmarks | ACC | SEN (AD) | SPE (CU) | AUC |\n|---|---|---|---|---|---|");
        for r in &rep.rows {
            println!(
                "| {} | {} | {:.3} ± {:.3} | {:.3} | {:.3} | {:.3} |",
                r.features, r.landmarks, r.acc.0, r.acc.1, r.sen.0, r.spe.0, r.auc.0
            );
        }
    }
    println!(
        "\nsimulate {t_sim:.1} s; manifest {t_manifest:.2} s; cohort run {t_run:.1} s ({mean:.1} s per subject, {} done); cohort classify ({} tables, 10 x 10-fold) {t_classify:.1} s; thickness t-map ({} vertices, {}) {t_tmap:.2} s; total {:.1} s",
        summary.rows.iter().filter(|r| r.status == "done").count(),
        tables.len(),
        tmap.len(),
        if a.native { "resampled through the spheres" } else { "paired by index" },
        t_all.elapsed().as_secs_f64()
    );
    Ok(())
}

#[derive(Args)]
pub struct BenchStatsArgs {
    /// Icosphere level of the surface (6: 40,962 vertices; 5: 10,242).
    #[arg(long, default_value_t = 6)]
    level: usize,
    /// Subjects (half in each group).
    #[arg(long, default_value_t = 40)]
    subjects: usize,
    /// Covariates in the model (random, driving the data).
    #[arg(long, default_value_t = 2)]
    covariates: usize,
    /// Permutations.
    #[arg(long, default_value_t = 5000)]
    permutations: usize,
    /// Also write the data (y.npy, faces.npy, design.npy) to this folder for
    /// scripts/bench-stats-peers.py, and time the two-group model without covariates
    /// there too (MNE's test has none).
    #[arg(long)]
    peer: Option<PathBuf>,
}

/// `spdeshape bench stats`: smooth noise on an icosphere of radius 100 mm (white noise
/// averaged over vertex neighbourhoods 8 times) plus a group effect in a cap, through
/// `permutation_inference`.
pub fn bench_stats(a: BenchStatsArgs) -> Result<()> {
    use rand::{Rng, SeedableRng};
    use spdeshape_stats::{permutation_inference, Design, Graph, InferenceSettings};
    let t0 = std::time::Instant::now();
    let sphere = spdeshape_mesh::shapes::icosphere(a.level, 100.0);
    let nv = sphere.n_vertices();
    let graph = Graph::new(sphere.vertices(), sphere.faces(), &vec![true; nv])?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let mut normal = || {
        let u: f64 = rng.random_range(f64::EPSILON..1.0);
        let v: f64 = rng.random_range(0.0..1.0);
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    };
    let n = a.subjects;
    let first: Vec<bool> = (0..n).map(|i| i < n / 2).collect();
    let cov = faer::Mat::<f64>::from_fn(n, a.covariates, |_, _| normal());
    let mut y = faer::Mat::<f64>::zeros(n, nv);
    for i in 0..n {
        let mut x: Vec<f64> = (0..nv).map(|_| normal()).collect();
        for _ in 0..8 {
            x = (0..nv)
                .map(|v| {
                    let nb = graph.of(v);
                    (x[v] + nb.iter().map(|&u| x[u as usize]).sum::<f64>()) / (1 + nb.len()) as f64
                })
                .collect();
        }
        for v in 0..nv {
            let p = sphere.vertices()[v];
            let cap = if p[2] > 80.0 && first[i] { -0.15 } else { 0.0 };
            let c: f64 = (0..a.covariates).map(|k| 0.05 * cov[(i, k)]).sum();
            y[(i, v)] = 2.5 + cap + c + x[v];
        }
    }
    let t_data = t0.elapsed().as_secs_f64();
    let names: Vec<String> = (0..a.covariates).map(|k| format!("c{k}")).collect();
    let run = |cov: faer::MatRef<'_, f64>,
               names: &[String]|
     -> Result<(f64, spdeshape_stats::Inference)> {
        let d = Design::new(&first, cov, names)?;
        let s = InferenceSettings {
            permutations: a.permutations,
            tfce_extent: spdeshape_stats::Extent::Count,
            ..Default::default()
        };
        let t = std::time::Instant::now();
        let r = permutation_inference(&d, y.as_ref(), &graph, None, &s, &|_| {})?;
        Ok((t.elapsed().as_secs_f64(), r))
    };
    let (secs, r) = run(cov.as_ref(), &names)?;
    let sig = |p: &[f64]| p.iter().filter(|&&x| x < 0.05).count();
    println!(
        "{nv} vertices x {n} subjects, {} covariates, {} permutations (TFCE H = 2, E = 1, 100 steps, vertex-count extent; cluster mass at p < 0.001), {} threads; linear algebra: faer's own kernels (no BLAS)",
        a.covariates,
        r.permutations,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "spdeshape: {secs:.2} s ({:.2} ms per permutation); FWE p < 0.05: {} vertices by max |t|, {} by TFCE; data {t_data:.1} s",
        1e3 * secs / r.permutations as f64,
        sig(&r.p_fwe),
        sig(&r.tfce_p_fwe)
    );
    if let Some(dir) = &a.peer {
        std::fs::create_dir_all(dir)?;
        let none = faer::Mat::<f64>::zeros(n, 0);
        let (secs0, r0) = run(none.as_ref(), &[])?;
        println!(
            "spdeshape, two groups without covariates (the peer's model): {secs0:.2} s ({:.2} ms per permutation)",
            1e3 * secs0 / r0.permutations as f64
        );
        let write = |name: &str, rows: usize, cols: usize, v: Vec<f64>| -> Result<()> {
            let mut fs = spdeshape_mesh::Fields::new(rows, true);
            fs.insert(spdeshape_mesh::Field::vector(name, cols, v))?;
            spdeshape_io::write(
                &dir.join(format!("{name}.npy")),
                &spdeshape_io::Data::Fields(fs),
                &Default::default(),
            )?;
            Ok(())
        };
        write(
            "y",
            n,
            nv,
            (0..n)
                .flat_map(|i| (0..nv).map(move |v| (i, v)))
                .map(|(i, v)| y[(i, v)])
                .collect(),
        )?;
        write(
            "faces",
            sphere.faces().len(),
            3,
            sphere.faces().iter().flatten().map(|&v| v as f64).collect(),
        )?;
        write(
            "group",
            n,
            1,
            first.iter().map(|&f| f64::from(u8::from(f))).collect(),
        )?;
        write("tfce0", nv, 1, r0.tfce.clone())?;
        println!("data for the peer in {} (tfce0.npy: our TFCE of the observed t without covariates, dh {})", dir.display(), r0.tfce_dh);
    }
    Ok(())
}
