//! `spdeshape landmarks` and `spdeshape bench landmarks`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_landmarks::kernels::{
    curvature_weight, gao, mgp, normalize, twt, Base, Neighbours, Weight,
};
use spdeshape_landmarks::{greedy, GreedyParams, Kernel, Selection};
use spdeshape_mesh::{Field, Fields, Point};

/// Options of `spdeshape landmarks`.
pub struct LandmarkArgs {
    pub mesh: PathBuf,
    pub method: String,
    pub count: usize,
    pub neighbours: Option<usize>,
    pub ppd_variant: String,
    pub weight: String,
    pub normalize: Option<bool>,
    pub direct: bool,
    pub geodesic: bool,
    pub drop: f64,
    pub output: PathBuf,
    pub fields: Option<PathBuf>,
    pub quiet: bool,
}

/// Vertex measures (lumped): a third of the incident triangle areas, a quarter of the
/// incident tet volumes, or `1/N` for a point cloud.
fn vertex_measure(data: &Data) -> Vec<f64> {
    match data {
        Data::Tri(m) => {
            let mut a = vec![0.0; m.n_vertices()];
            for (f, ar) in m.faces().iter().zip(m.face_areas()) {
                for &v in f {
                    a[v as usize] += ar / 3.0;
                }
            }
            a
        }
        Data::Tet(m) => {
            let mut a = vec![0.0; m.n_vertices()];
            for (t, vol) in m.tets().iter().zip(m.signed_volumes()) {
                for &v in t {
                    a[v as usize] += vol.abs() / 4.0;
                }
            }
            a
        }
        Data::Points(p) => vec![1.0 / p.n_points().max(1) as f64; p.n_points()],
        _ => Vec::new(),
    }
}

/// How to build a kernel (the landmarks options).
#[derive(Clone, Copy)]
pub struct KernelOptions<'a> {
    pub method: &'a str,
    pub neighbours: Option<usize>,
    pub ppd_variant: &'a str,
    pub weight: &'a str,
    pub unit: Option<bool>,
    pub direct: bool,
    pub geodesic: bool,
}

impl<'a> KernelOptions<'a> {
    /// The defaults for `method` with `neighbours`.
    pub fn of(method: &'a str, neighbours: Option<usize>) -> Self {
        KernelOptions {
            method,
            neighbours,
            ppd_variant: "code",
            weight: "abs",
            unit: None,
            direct: false,
            geodesic: false,
        }
    }
}

/// Builds the kernel of `o.method` on `data`.
pub fn build_kernel(data: &Data, o: &KernelOptions<'_>) -> Result<Box<dyn Kernel>> {
    let KernelOptions {
        method,
        neighbours,
        ppd_variant,
        weight,
        unit,
        direct,
        geodesic,
    } = *o;
    let mut pts: Vec<Point> = data
        .vertices()
        .context("landmarks need a mesh or a point cloud")?
        .to_vec();
    let n = pts.len();
    // Surfaces are centred and scaled to unit area (the authors' code); tets and point
    // clouds keep their units unless asked.
    let (measure, dim) = match data {
        Data::Tri(m) => (m.total_area(), 2),
        Data::Tet(m) => (m.total_volume(), 3),
        _ => (0.0, 3),
    };
    let unit = unit.unwrap_or(matches!(data, Data::Tri(_)));
    let scale = if unit && measure > 0.0 {
        normalize(&mut pts, measure, dim)
    } else {
        1.0
    };
    let default_b = match method {
        "hk" => 100,
        "wgp" => 500,
        _ => 50,
    };
    let b = neighbours.unwrap_or(default_b).min(n.saturating_sub(1));
    let nb = if geodesic {
        use spdeshape_landmarks::kernels::MeshRef;
        match data {
            Data::Tri(m) => {
                let scaled = spdeshape_mesh::TriMesh::new(pts.clone(), m.faces().to_vec())?;
                Neighbours::geodesic(MeshRef::Tri(&scaled), b)?
            }
            Data::Tet(m) => {
                let scaled = spdeshape_mesh::TetMesh::new(pts.clone(), m.tets().to_vec())?;
                Neighbours::geodesic(MeshRef::Tet(&scaled), b)?
            }
            _ => {
                bail!("geodesic neighbourhoods need a mesh; a point cloud has Euclidean ones only")
            }
        }
    } else {
        Neighbours::knn(&pts, b)?
    };
    let rbar = nb.mean_distance();
    let weight = match weight {
        "abs" => Weight::AbsRowSum,
        "signed-mean" => Weight::SignedMean,
        other => bail!("unknown --weight \"{other}\"; use abs or signed-mean"),
    };
    let base = match method {
        "ppd" => match ppd_variant {
            "code" => Some(Base::PpdCode),
            "thesis" => Some(Base::PpdThesis { frequencies: 5 }),
            "physical" => Some(Base::PpdPhysical { r_min: 0.5 * rbar }),
            other => bail!("unknown --ppd-variant \"{other}\"; use code, thesis or physical"),
        },
        "rbf" => Some(Base::Rbf { ell: rbar }),
        "matern" => Some(Base::Matern52 { ell: rbar }),
        "periodic" => Some(Base::Periodic),
        "sm" => Some(Base::SpectralMixture { r_bar: rbar }),
        _ => None,
    };
    if let Some(base) = base {
        if direct {
            if method == "ppd" {
                bail!("direct mode is for the baselines (sm, periodic, rbf, matern); the PPD base T is not PSD, use K = TWT");
            }
            let k = spdeshape_landmarks::kernels::Direct::new(&nb, &base);
            if k.shift > 0.0 {
                eprintln!(
                    "note: the truncated {method} kernel is indefinite (smallest eigenvalue about {:.4e}); its diagonal was raised by {:.4e}",
                    k.lambda_min, k.shift
                );
            }
            return Ok(Box::new(k));
        }
        return Ok(Box::new(twt(&nb, &base, weight)?));
    }
    if direct {
        bail!("direct mode is for the baselines sm, periodic, rbf and matern");
    }
    let area: Vec<f64> = vertex_measure(data)
        .iter()
        .map(|a| a * scale.powi(dim as i32))
        .collect();
    let eps = {
        let e: Vec<f64> = match data {
            Data::Tri(m) => m.edge_lengths(),
            Data::Tet(m) => m.edge_lengths(),
            _ => nb.directed.iter().map(|l| l[0].1 / scale).collect(),
        };
        scale * e.iter().sum::<f64>() / e.len().max(1) as f64 / 5.0
    };
    match method {
        "hk" => Ok(Box::new(gao(&nb, &pts, eps, area)?)),
        "wgp" => {
            let Data::Tri(m) = data else {
                bail!("wgp weighs by surface curvature: it needs a triangle mesh");
            };
            let scaled = spdeshape_mesh::TriMesh::new(pts.clone(), m.faces().to_vec())?;
            let c = spdeshape_descriptors::curvatures(&scaled);
            let w = curvature_weight(&area, &c.gaussian, &c.mean);
            Ok(Box::new(gao(
                &nb,
                &pts,
                eps,
                area.iter().zip(&w).map(|(a, w)| a * w).collect(),
            )?))
        }
        "mgp" => {
            let Data::Tet(m) = data else {
                bail!("mgp needs a gray-matter tet mesh (its heat-flow entropy comes from the pial/white heat field)");
            };
            let gm = spdeshape_thickness::GrayMatter::new(m)?;
            let ops = spdeshape_fem::assemble_tet(m, &Default::default())?;
            let heat = spdeshape_thickness::heat_field_with(&gm, &ops.stiffness)?;
            let hfe = spdeshape_descriptors::heat_flow_entropy(&m.vertex_adjacency(), &heat.h)?;
            let (spec, _) = spdeshape_spectrum::smallest_eigenpairs(
                &ops,
                &spdeshape_spectrum::EigenParams {
                    k: 50,
                    ..Default::default()
                },
                &mut |_, _| {},
            )?;
            let w = spdeshape_descriptors::siwks(
                &spec,
                3,
                ops.info.measure,
                spdeshape_descriptors::SiwksNorm::LambdaPow,
                &Default::default(),
            )?;
            let s = spdeshape_descriptors::siwks_distance_map(m.vertices(), &w, b)?;
            let sym = s.symbolic();
            let rows: Vec<Vec<(u32, f64)>> = (0..n)
                .map(|j| {
                    (sym.col_ptr()[j]..sym.col_ptr()[j + 1])
                        .filter(|&p| sym.row_idx()[p] != j)
                        .map(|p| (sym.row_idx()[p] as u32, s.val()[p]))
                        .collect()
                })
                .collect();
            Ok(Box::new(mgp(&rows, &hfe)?))
        }
        other => bail!(
            "unknown landmark method \"{other}\"; use ppd, mgp, hk, wgp, sm, periodic, rbf or matern"
        ),
    }
}

fn write_selection(path: &Path, sel: &Selection) -> Result<()> {
    let m = sel.landmarks.len();
    let mut fs = Fields::new(m, false);
    fs.insert(Field::scalar("order", (0..m).map(|i| i as f64).collect()).integer())?;
    fs.insert(
        Field::scalar("vertex", sel.landmarks.iter().map(|&v| v as f64).collect()).integer(),
    )?;
    fs.insert(Field::scalar("variance", sel.variances.clone()))?;
    spdeshape_io::write(path, &Data::Fields(fs), &WriteOptions::default())?;
    Ok(())
}

pub fn landmarks(a: LandmarkArgs) -> Result<()> {
    let loaded = spdeshape_io::read(&a.mesh, &ReadOptions::default())?;
    if a.method == "saliency" {
        let Data::Tri(m) = &loaded.data else {
            bail!("{}: mesh saliency needs a triangle mesh", a.mesh.display());
        };
        let s = spdeshape_landmarks::saliency::mesh_saliency(m, &Default::default())?;
        let lm = spdeshape_landmarks::saliency::saliency_landmarks(&s, a.count);
        let sel = Selection {
            variances: lm.iter().map(|&v| s[v as usize]).collect(),
            landmarks: lm,
            residual: s.clone(),
            columns: Vec::new(),
            step_seconds: Vec::new(),
            stopped: "count",
        };
        if let Some(f) = &a.fields {
            let mut m2 = m.clone();
            m2.point_fields_mut()
                .insert(Field::scalar("mesh_saliency", s))?;
            spdeshape_io::write(f, &Data::Tri(m2), &WriteOptions::default())?;
        }
        write_selection(&a.output, &sel)?;
        if !a.quiet {
            println!(
                "{}: {} mesh-saliency landmarks",
                a.output.display(),
                sel.landmarks.len()
            );
        }
        return Ok(());
    }
    let k = build_kernel(
        &loaded.data,
        &KernelOptions {
            method: &a.method,
            neighbours: a.neighbours,
            ppd_variant: &a.ppd_variant,
            weight: &a.weight,
            unit: a.normalize,
            direct: a.direct,
            geodesic: a.geodesic,
        },
    )
    .with_context(|| a.mesh.display().to_string())?;
    let prior = k.diag();
    if !(a.drop >= 0.0 && a.drop < 1.0) {
        bail!("--drop must be in [0, 1), got {}", a.drop);
    }
    let sel = greedy(
        k.as_ref(),
        &GreedyParams {
            count: a.count,
            drop: a.drop,
            ..Default::default()
        },
    )?;
    if let Some(f) = &a.fields {
        let mut d = loaded.data.clone();
        let n = prior.len();
        let mut order = vec![-1.0; n];
        for (i, &v) in sel.landmarks.iter().enumerate() {
            order[v as usize] = i as f64;
        }
        let pf = match &mut d {
            Data::Tri(m) => m.point_fields_mut(),
            Data::Tet(m) => m.point_fields_mut(),
            Data::Points(p) => p.point_fields_mut(),
            _ => bail!("--fields needs a mesh or point cloud"),
        };
        pf.insert(Field::scalar("saliency", sel.residual.clone()))?;
        pf.insert(Field::scalar("prior_variance", prior))?;
        pf.insert(Field::scalar("landmark_order", order).integer())?;
        spdeshape_io::write(f, &d, &WriteOptions::default())?;
    }
    write_selection(&a.output, &sel)?;
    if !a.quiet {
        println!(
            "{}: {} {} landmarks (stopped by {}), first variance {:.4e}, last {:.4e}",
            a.output.display(),
            sel.landmarks.len(),
            a.method,
            sel.stopped,
            sel.variances.first().copied().unwrap_or(0.0),
            sel.variances.last().copied().unwrap_or(0.0)
        );
    }
    Ok(())
}

/// `spdeshape bench landmarks`: PPD on a tet mesh and on a surface, with the time per step.
pub fn bench(
    tet: &Path,
    surface: &Path,
    tet_count: usize,
    surface_count: usize,
    b: usize,
    drop: f64,
) -> Result<()> {
    for (path, count, bb) in [(surface, surface_count, 50), (tet, tet_count, b)] {
        if !path.exists() {
            bail!(
                "{} does not exist; see the README's Speed section to make it",
                path.display()
            );
        }
        let data = spdeshape_io::read(path, &ReadOptions::default())?.data;
        let n = data.vertices().map_or(0, |v| v.len());
        let t = Instant::now();
        let k = build_kernel(&data, &KernelOptions::of("ppd", Some(bb)))?;
        let t_kernel = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let sel = greedy(
            k.as_ref(),
            &GreedyParams {
                count,
                keep_columns: true,
                drop,
                ..Default::default()
            },
        )?;
        let t_sel = t.elapsed().as_secs_f64();
        println!(
            "{}: {n} points, PPD with B = {bb}: kernel (neighbours, T, W) {t_kernel:.2} s, {} landmarks in {t_sel:.3} s",
            path.display(),
            sel.landmarks.len()
        );
        let at = |i: usize| {
            // Mean over a window of steps around i (single steps are microseconds).
            let lo = i.saturating_sub(5).min(sel.step_seconds.len());
            let hi = (i + 5).min(sel.step_seconds.len());
            let w = &sel.step_seconds[lo..hi];
            w.iter().sum::<f64>() / w.len().max(1) as f64
        };
        for i in [1usize, 100, 1000, 5000] {
            if i <= sel.step_seconds.len() {
                println!("  step {i:>5}: {:8.1} µs", 1e6 * at(i - 1));
            }
        }
        let nnz = |r: std::ops::Range<usize>| {
            let c = &sel.columns[r.start.min(sel.columns.len())..r.end.min(sel.columns.len())];
            c.iter().map(|x| x.len()).sum::<usize>() as f64 / c.len().max(1) as f64
        };
        println!(
            "  entries per Cholesky column: {:.0} (first 100 landmarks), {:.0} (last 100)",
            nnz(0..100),
            nnz(sel.columns.len().saturating_sub(100)..sel.columns.len())
        );
    }
    Ok(())
}

/// Selects `count` landmarks by `method` (a GP kernel, or `saliency`).
fn select(data: &Data, method: &str, count: usize, neighbours: Option<usize>) -> Result<Vec<u32>> {
    if method == "saliency" {
        let Data::Tri(m) = data else {
            bail!("mesh saliency needs a triangle mesh");
        };
        let s = spdeshape_landmarks::saliency::mesh_saliency(m, &Default::default())?;
        return Ok(spdeshape_landmarks::saliency::saliency_landmarks(&s, count));
    }
    let k = build_kernel(data, &KernelOptions::of(method, neighbours))?;
    Ok(greedy(
        k.as_ref(),
        &GreedyParams {
            count,
            ..Default::default()
        },
    )?
    .landmarks)
}

/// Options of `spdeshape ac`.
pub struct AcArgs {
    pub mesh: PathBuf,
    pub methods: String,
    pub count: usize,
    pub neighbours: Option<usize>,
    pub output: PathBuf,
    pub table: Option<PathBuf>,
    pub quiet: bool,
}

/// `spdeshape ac`: the accumulated-curvature curve of each method's selection, with the
/// greedy-by-curvature reference, as TSV and PNG.
pub fn ac(a: AcArgs) -> Result<()> {
    let loaded = spdeshape_io::read(&a.mesh, &ReadOptions::default())?;
    let Data::Tri(mesh) = &loaded.data else {
        bail!(
            "{}: the AC curve needs a triangle mesh (it sums surface curvatures)",
            a.mesh.display()
        );
    };
    let score = spdeshape_landmarks::saliency::ac_score(mesh);
    let count = a.count.min(mesh.n_vertices());
    let mut curves: Vec<(String, Vec<f64>)> = vec![(
        "max (by curvature)".into(),
        spdeshape_landmarks::saliency::ac_curve(
            &score,
            &spdeshape_landmarks::saliency::ac_reference(&score, count),
        ),
    )];
    for method in a
        .methods
        .split(',')
        .map(str::trim)
        .filter(|m| !m.is_empty())
    {
        let lm = select(&loaded.data, method, count, a.neighbours)
            .with_context(|| format!("{} with {method}", a.mesh.display()))?;
        curves.push((
            method.to_string(),
            spdeshape_landmarks::saliency::ac_curve(&score, &lm),
        ));
    }
    // Table: k, then one column per curve.
    let rows = curves.iter().map(|c| c.1.len()).max().unwrap_or(0);
    let mut fs = Fields::new(rows, false);
    fs.insert(Field::scalar("k", (1..=rows).map(|k| k as f64).collect()).integer())?;
    for (name, c) in &curves {
        let mut v = c.clone();
        v.resize(rows, f64::NAN);
        fs.insert(Field::scalar(name.replace(' ', "_"), v))?;
    }
    let table = a
        .table
        .clone()
        .unwrap_or_else(|| a.output.with_extension("tsv"));
    spdeshape_io::write(&table, &Data::Fields(fs), &WriteOptions::default())?;
    let name = a
        .mesh
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    plot(&a.output, &name, &curves)?;
    if !a.quiet {
        for (name, c) in &curves {
            println!(
                "{name:<20} AC at {}: {:.4}",
                c.len(),
                c.last().copied().unwrap_or(f64::NAN)
            );
        }
        println!("{} and {}", a.output.display(), table.display());
    }
    Ok(())
}

/// Draws the curves into a PNG (written to a temporary file, then renamed into place).
fn plot(path: &Path, title: &str, curves: &[(String, Vec<f64>)]) -> Result<()> {
    use plotters::prelude::*;
    static FONT: std::sync::Once = std::sync::Once::new();
    FONT.call_once(|| {
        // DejaVu Sans, embedded: no system fonts needed.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let tmp = tempfile::Builder::new()
        .prefix(".spdeshape-")
        .suffix(".png")
        .tempfile_in(&dir)?;
    let tmp_path = tmp.path().to_path_buf();
    {
        let n = curves.iter().map(|c| c.1.len()).max().unwrap_or(1).max(2);
        let (lo, hi) = curves
            .iter()
            .flat_map(|c| c.1.iter().copied().filter(|x| x.is_finite()))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
        let (lo, hi) = if lo < hi { (lo, hi) } else { (0.0, 1.0) };
        let root = BitMapBackend::new(&tmp_path, (900, 600)).into_drawing_area();
        let err = |e: &dyn std::fmt::Display| anyhow::anyhow!("drawing {}: {e}", path.display());
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("Accumulated curvature: {title}"),
                ("sans-serif", 20),
            )
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(1f64..n as f64, lo..hi + 0.02 * (hi - lo))
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("landmarks")
            .y_desc("AC = ln sum(|z GC| + |z MC|)")
            .draw()
            .map_err(|e| err(&e))?;
        for (i, (name, c)) in curves.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    c.iter().enumerate().map(|(k, &y)| ((k + 1) as f64, y)),
                    color.stroke_width(2),
                ))
                .map_err(|e| err(&e))?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    tmp.persist(path)
        .map_err(|e| anyhow::anyhow!("cannot write {}: {}", path.display(), e.error))?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o644))?;
    }
    Ok(())
}
