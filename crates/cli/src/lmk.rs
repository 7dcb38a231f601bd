//! `spdeshape landmarks` and `spdeshape bench landmarks`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_landmarks::kernels::{
    curvature_weight, gao, mgp, normalize, twt, Base, Neighbours, Weight,
};
use spdeshape_landmarks::{greedy, FeatureMap, GreedyParams, Kernel, Selection};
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

/// Builds the kernel of `method` on `data`.
pub fn build_kernel(
    data: &Data,
    method: &str,
    neighbours: Option<usize>,
    ppd_variant: &str,
    weight: &str,
    unit: Option<bool>,
) -> Result<FeatureMap> {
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
    let nb = Neighbours::knn(&pts, b)?;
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
        return Ok(twt(&nb, &base, weight)?);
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
        "hk" => Ok(gao(&nb, &pts, eps, area)?),
        "wgp" => {
            let Data::Tri(m) = data else {
                bail!("wgp weighs by surface curvature: it needs a triangle mesh");
            };
            let scaled = spdeshape_mesh::TriMesh::new(pts.clone(), m.faces().to_vec())?;
            let c = spdeshape_descriptors::curvatures(&scaled);
            let w = curvature_weight(&area, &c.gaussian, &c.mean);
            Ok(gao(&nb, &pts, eps, area.iter().zip(&w).map(|(a, w)| a * w).collect())?)
        }
        "mgp" => {
            let Data::Tet(m) = data else {
                bail!("mgp needs a gray-matter tet mesh (its heat-flow entropy comes from the pial/white heat field)");
            };
            let gm = spdeshape_thickness::GrayMatter::new(m)?;
            let heat = spdeshape_thickness::heat_field(&gm)?;
            let hfe = spdeshape_descriptors::heat_flow_entropy(&m.vertex_adjacency(), &heat.h)?;
            let ops = spdeshape_fem::assemble_tet(m, &Default::default())?;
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
            Ok(mgp(&rows, &hfe)?)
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
    let k = build_kernel(
        &loaded.data,
        &a.method,
        a.neighbours,
        &a.ppd_variant,
        &a.weight,
        a.normalize,
    )
    .with_context(|| a.mesh.display().to_string())?;
    let prior = k.diag();
    let sel = greedy(
        &k,
        &GreedyParams {
            count: a.count,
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
        let k = build_kernel(&data, "ppd", Some(bb), "code", "abs", None)?;
        let t_kernel = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let sel = greedy(
            &k,
            &GreedyParams {
                count,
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
    }
    Ok(())
}
