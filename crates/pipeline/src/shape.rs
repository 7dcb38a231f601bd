//! The one-shape pipeline of a shape collection (docs/shapes.md): any mesh a file holds
//! (triangle surface, tet mesh, point cloud) → spectrum → SIWKS, WKS and SIHKS → landmarks
//! and saliency → a point sample, every output under one folder.
//!
//! As [`crate::run_subject`], each stage writes its files and then a record
//! `.stages/STAGE.json` with its key (settings, and the size and modification time of its
//! inputs); a rerun skips a stage whose key and outputs are unchanged. [`run_shape`] writes
//! `summary.json` last, so a folder with it is a finished shape ([`ShapeOutputs::is_finished`]).
//!
//! A point cloud has no Laplace-Beltrami operator here (there is no point-cloud Laplacian in
//! spdeshape): its spectrum and spectral descriptors are not computed, which the summary
//! says (`"spectral": false`); its landmarks use the Euclidean kernels.

use std::path::{Path, PathBuf};
use std::time::Instant;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use serde_json::{json, Value};
use spdeshape_descriptors::{sihks, siwks, wks, SihksParams, SiwksNorm, WksParams};
use spdeshape_fem::{FemParams, MassKind};
use spdeshape_io::{Data, WriteOptions};
use spdeshape_landmarks::{GreedyParams, KernelSpec, Method};
use spdeshape_mesh::{Field, MeshRef, Point, ShapeRef, TriMesh};
use spdeshape_names::Named;
use spdeshape_spectrum::store::{matrix_field, path_with};
use spdeshape_spectrum::{eigenpairs, EigenRequest, SpectrumHeader};

use crate::error::file_err;
use crate::landmarks::{landmark_fields, write_selection};
use crate::layout::StageRecord;
use crate::subject::{fingerprint, Stages};
use crate::PipelineError;

/// Settings of [`run_shape`]. [`ShapeSettings::new`] gives the documented defaults.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeSettings {
    /// The shape: a triangle surface, a tet mesh or a point cloud, in any format we read.
    pub mesh: PathBuf,
    /// Output folder.
    pub outdir: PathBuf,
    /// Non-null eigenpairs of the spectrum (30: the thesis's SIWKS of 30 eigenvalues,
    /// docs/shapes.md); the null ones are stored before them.
    pub eigenpairs: usize,
    /// The mass matrix of the spectrum (consistent).
    pub mass: MassKind,
    /// WKS and SIWKS energies (100, Aubry's).
    pub energies: usize,
    /// Landmarks (250: the most of Tables 6-7's counts 50/80/100/250).
    pub landmarks: usize,
    /// The landmark kernel (PPD with its defaults).
    pub kernel: KernelSpec,
    /// Points sampled for point networks (1024; 0: none): uniformly by area on a surface or
    /// on a tet mesh's boundary; a point cloud's own points, farthest-point subsampled.
    pub points: usize,
    /// Seed of the point sample (0).
    pub seed: u64,
}

impl ShapeSettings {
    /// The defaults for a shape and an output folder.
    pub fn new(mesh: PathBuf, outdir: PathBuf) -> Self {
        ShapeSettings {
            mesh,
            outdir,
            eigenpairs: 30,
            mass: MassKind::Consistent,
            energies: 100,
            landmarks: 250,
            kernel: KernelSpec::new(Method::Ppd),
            points: 1024,
            seed: 0,
        }
    }
}

/// File names of a shape folder.
pub mod names {
    /// Spectrum base name: `spectrum.tsv`, `.npy`, `.json`.
    pub const SPECTRUM: &str = "spectrum";
    /// SIWKS, vertices by energies.
    pub const SIWKS: &str = "siwks.npy";
    /// WKS, vertices by energies.
    pub const WKS: &str = "wks.npy";
    /// SIHKS, vertices by frequencies.
    pub const SIHKS: &str = "sihks.npy";
    /// Landmarks: order, vertex, variance.
    pub const LANDMARKS: &str = "landmarks.tsv";
    /// The shape with the saliency fields.
    pub const SALIENCY: &str = "saliency.vtu";
    /// The point sample, points by 3.
    pub const POINTS: &str = "points.npy";
    /// The summary, written last.
    pub const SUMMARY: &str = "summary.json";
}

/// Where [`run_shape`] writes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShapeOutputs {
    /// Spectrum base name.
    pub spectrum: PathBuf,
    /// SIWKS (`λ_K^{−d/2}` normalization), vertices by energies.
    pub siwks: PathBuf,
    /// WKS, vertices by energies.
    pub wks: PathBuf,
    /// SIHKS, vertices by frequencies.
    pub sihks: PathBuf,
    /// Landmarks.
    pub landmarks: PathBuf,
    /// The shape with the saliency fields.
    pub saliency: PathBuf,
    /// The point sample (`points × 3`).
    pub points: PathBuf,
    /// The summary.
    pub summary: PathBuf,
}

impl ShapeOutputs {
    /// The files of a shape folder.
    pub fn in_folder(dir: &Path) -> Self {
        let o = |n: &str| dir.join(n);
        ShapeOutputs {
            spectrum: o(names::SPECTRUM),
            siwks: o(names::SIWKS),
            wks: o(names::WKS),
            sihks: o(names::SIHKS),
            landmarks: o(names::LANDMARKS),
            saliency: o(names::SALIENCY),
            points: o(names::POINTS),
            summary: o(names::SUMMARY),
        }
    }

    /// Whether [`run_shape`] finished here (it writes the summary last).
    pub fn is_finished(&self) -> bool {
        self.summary.is_file()
    }
}

/// What [`run_shape`] did (also `summary.json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShapeSummary {
    /// The input.
    pub mesh: PathBuf,
    /// Output folder.
    pub outdir: PathBuf,
    /// `triangle surface`, `tetrahedral mesh` or `point cloud`.
    pub kind: &'static str,
    /// Vertices (points).
    pub vertices: usize,
    /// Area or volume (0 for a point cloud).
    pub measure: f64,
    /// Whether the spectrum and the spectral descriptors were computed (not for a point
    /// cloud).
    pub spectral: bool,
    /// Every setting.
    pub settings: Value,
    /// The stages.
    pub stages: Vec<StageRecord>,
    /// Seconds of the whole run.
    pub seconds: f64,
    /// Warnings.
    pub warnings: Vec<String>,
}

/// `count` points uniformly distributed (by area) on the surface, from the generator `rng`:
/// a face with probability proportional to its area, then a uniform point in it
/// (`√r₁` barycentric trick), `count × 3` row-major. A surface without area gives no
/// points.
pub fn sample_surface(mesh: &TriMesh, count: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let v = mesh.vertices();
    let mut cum = Vec::with_capacity(mesh.faces().len());
    let mut total = 0.0;
    let sub = |a: Point, b: Point| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    for f in mesh.faces() {
        let (a, b, c) = (v[f[0] as usize], v[f[1] as usize], v[f[2] as usize]);
        let (u, w) = (sub(b, a), sub(c, a));
        let n = [
            u[1] * w[2] - u[2] * w[1],
            u[2] * w[0] - u[0] * w[2],
            u[0] * w[1] - u[1] * w[0],
        ];
        total += 0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        cum.push(total);
    }
    let mut out = Vec::with_capacity(3 * count);
    if cum.is_empty() || !(total > 0.0) {
        return out;
    }
    for _ in 0..count {
        let t = rng.random::<f64>() * total;
        let i = cum.partition_point(|&x| x < t).min(cum.len() - 1);
        let f = mesh.faces()[i];
        let (a, b, c) = (v[f[0] as usize], v[f[1] as usize], v[f[2] as usize]);
        let (r1, r2) = (rng.random::<f64>().sqrt(), rng.random::<f64>());
        let (wa, wb, wc) = (1.0 - r1, r1 * (1.0 - r2), r1 * r2);
        for k in 0..3 {
            out.push(wa * a[k] + wb * b[k] + wc * c[k]);
        }
    }
    out
}

/// `count` points of a cloud by farthest-point sampling from its first point (all of them,
/// in order, when it has exactly `count`); `None` when it has fewer.
fn subsample_points(points: &[Point], count: usize) -> Option<Vec<f64>> {
    if points.len() < count {
        return None;
    }
    let mut chosen = Vec::with_capacity(count);
    if points.len() == count {
        chosen.extend(0..count);
    } else {
        let d2 = |a: Point, b: Point| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>();
        let mut dist = vec![f64::INFINITY; points.len()];
        let mut cur = 0;
        for _ in 0..count {
            chosen.push(cur);
            // The next point is the farthest from the chosen ones (ties to the lowest index).
            let mut far = 0;
            for i in 0..dist.len() {
                dist[i] = dist[i].min(d2(points[i], points[cur]));
                if dist[i] > dist[far] {
                    far = i;
                }
            }
            cur = far;
        }
    }
    Some(
        chosen
            .into_iter()
            .flat_map(|i| points[i].into_iter())
            .collect(),
    )
}

fn kind_of(data: &Data) -> &'static str {
    match data {
        Data::Tri(_) => "triangle surface",
        Data::Tet(_) => "tetrahedral mesh",
        _ => "point cloud",
    }
}

/// Runs one shape (module docs): reads `s.mesh`, writes every output under `s.outdir`, and
/// returns the summary. `observer` sees each stage's record as it ends.
///
/// # Errors
/// [`PipelineError`] naming the file or the stage: an unreadable file, fields without a
/// mesh, a mesh whose spectrum or landmarks fail, a point cloud with fewer points than
/// `s.points`, an output that cannot be written.
pub fn run_shape(
    s: &ShapeSettings,
    observer: &mut dyn FnMut(&StageRecord),
) -> Result<ShapeSummary, PipelineError> {
    if s.eigenpairs < 2 || s.energies == 0 || s.landmarks == 0 {
        return Err(PipelineError::Setting(format!(
            "a shape needs at least 2 non-null eigenpairs, 1 energy and 1 landmark (got {}, {}, {})",
            s.eigenpairs, s.energies, s.landmarks
        )));
    }
    let t_all = Instant::now();
    let loaded = spdeshape_io::read(&s.mesh, &Default::default())?;
    let data = loaded.data;
    let name = s.mesh.display().to_string();
    let shape = match &data {
        Data::Tri(m) => ShapeRef::Tri(m),
        Data::Tet(m) => ShapeRef::Tet(m),
        Data::Points(p) => ShapeRef::Points(p),
        other => {
            return Err(PipelineError::Setting(format!(
                "{name}: a shape must be a triangle surface, a tet mesh or a point cloud, not {}",
                other.kind_name()
            )))
        }
    };
    let n = shape.vertices().len();
    let out = ShapeOutputs::in_folder(&s.outdir);
    let stages_dir = s.outdir.join(".stages");
    std::fs::create_dir_all(&stages_dir).map_err(|e| file_err(&stages_dir, e))?;
    let mut st = Stages {
        dir: s.outdir.clone(),
        records: Vec::new(),
        observer,
    };
    let mut warnings: Vec<String> = loaded.info.notes.clone();
    let mesh_key = fingerprint(&s.mesh);
    let fem_params = FemParams {
        mass: s.mass,
        ..FemParams::default()
    };
    let spectral = !matches!(shape, ShapeRef::Points(_));
    let mut measure = 0.0;
    if spectral {
        let ops = crate::operators(&data, &name, &fem_params)?;
        measure = ops.info.measure;
        let spec_files = [
            path_with(&out.spectrum, "tsv"),
            path_with(&out.spectrum, "npy"),
            path_with(&out.spectrum, "json"),
        ];
        let refs: Vec<&Path> = spec_files.iter().map(|p| p.as_path()).collect();
        let key = json!({ "mesh": mesh_key, "k": s.eigenpairs, "mass": fem_params.mass.name() });
        let mesh_ref = match &data {
            Data::Tri(m) => MeshRef::Tri(m),
            Data::Tet(m) => MeshRef::Tet(m),
            _ => unreachable!("spectral shapes are meshes"),
        };
        let spec = if let Some(prev) = st.done("spectrum", &key, &refs) {
            st.skipped("spectrum", prev);
            spdeshape_spectrum::read_spectrum(&out.spectrum, Some(mesh_ref))
                .map_err(|e| PipelineError::from(e).in_stage("spectrum"))?
                .0
        } else {
            let t = Instant::now();
            let (spec, info) = eigenpairs(
                &ops,
                &EigenRequest::beyond_null(s.eigenpairs),
                &mut |_, _| {},
            )
            .map_err(|e| PipelineError::from(e).in_stage("spectrum"))?;
            let header = SpectrumHeader::new(mesh_ref, &fem_params, &spec, &info);
            spdeshape_spectrum::write_spectrum(
                &out.spectrum,
                &spec,
                &info.diagnostics.residuals,
                &header,
            )?;
            if info.diagnostics.zero_eigenvalues > 1 {
                warnings.push(format!(
                    "spectrum: {} zero eigenvalues: {name} has that many pieces",
                    info.diagnostics.zero_eigenvalues
                ));
            }
            st.ran(
                "spectrum",
                key,
                t.elapsed().as_secs_f64(),
                json!({ "non_null_eigenpairs": s.eigenpairs,
                        "null_eigenpairs": info.diagnostics.zero_eigenvalues,
                        "max_residual": info.diagnostics.max_residual }),
            )?;
            spec
        };
        let key = json!({ "spectrum": fingerprint(&spec_files[1]), "energies": s.energies,
                          "sihks": format!("{:?}", SihksParams::default()) });
        if let Some(prev) = st.done("descriptors", &key, &[&out.siwks, &out.wks, &out.sihks]) {
            st.skipped("descriptors", prev);
        } else {
            let t = Instant::now();
            let stage = |e: spdeshape_descriptors::DescriptorError| {
                PipelineError::from(e).in_stage("descriptors")
            };
            let wp = WksParams {
                n_energies: s.energies,
                ..Default::default()
            };
            let w =
                siwks(&spec, ops.info.dim, measure, SiwksNorm::LambdaPow, &wp).map_err(stage)?;
            let plain = wks(&spec, &wp).map_err(stage)?;
            let h = sihks(&spec, &SihksParams::default()).map_err(stage)?;
            let settings = [
                ("mass", fem_params.mass.name().to_string()),
                ("non_null_eigenpairs", s.eigenpairs.to_string()),
                ("energies", s.energies.to_string()),
                ("siwks_norm", "lambda_K^(-d/2)".to_string()),
                ("sihks", format!("{:?}", SihksParams::default())),
            ];
            for (path, field) in [
                (&out.siwks, matrix_field("siwks", &w.values)),
                (&out.wks, matrix_field("wks", &plain.values)),
                (&out.sihks, matrix_field("sihks", &h.values)),
            ] {
                crate::sidecar::write_fields(path, vec![field], "shapes run", &settings)?;
            }
            st.ran(
                "descriptors",
                key,
                t.elapsed().as_secs_f64(),
                json!({ "siwks": w.values.ncols(), "wks": plain.values.ncols(),
                        "sihks": h.values.ncols() }),
            )?;
        }
    }
    let count = s.landmarks.min(n);
    let key = json!({ "mesh": mesh_key, "method": s.kernel.method.name(), "n": count,
                      "kernel": format!("{:?}", s.kernel) });
    if let Some(prev) = st.done("landmarks", &key, &[&out.landmarks, &out.saliency]) {
        st.skipped("landmarks", prev);
    } else {
        let t = Instant::now();
        let lm = spdeshape_landmarks::select(
            shape,
            &s.kernel,
            &GreedyParams {
                count,
                ..Default::default()
            },
        )
        .map_err(|e| PipelineError::from(e).in_stage("landmarks"))?;
        warnings.extend(lm.notes.iter().map(|n| format!("landmarks: {n}")));
        if lm.selection.landmarks.len() < count {
            warnings.push(format!(
                "landmarks: {} of {count} selected (the kernel's numerical rank)",
                lm.selection.landmarks.len()
            ));
        }
        let fields = landmark_fields(data.clone(), &lm)?;
        spdeshape_io::write(&out.saliency, &fields, &WriteOptions::default())?;
        write_selection(&out.landmarks, &lm.selection)?;
        st.ran(
            "landmarks",
            key,
            t.elapsed().as_secs_f64(),
            json!({ "method": s.kernel.method.name(), "count": lm.selection.landmarks.len() }),
        )?;
    }
    if s.points > 0 {
        let key = json!({ "mesh": mesh_key, "points": s.points, "seed": s.seed, "rule": 1 });
        if let Some(prev) = st.done("points", &key, &[&out.points]) {
            st.skipped("points", prev);
        } else {
            let t = Instant::now();
            let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
            let (values, rule) = match &data {
                Data::Tri(m) => (sample_surface(m, s.points, &mut rng), "uniform by area"),
                Data::Tet(m) => (
                    sample_surface(&m.boundary_mesh()?, s.points, &mut rng),
                    "uniform by area on the boundary",
                ),
                Data::Points(p) => (
                    subsample_points(p.points(), s.points).ok_or_else(|| {
                        PipelineError::Setting(format!(
                            "{name}: {} points, fewer than the {} asked for (lower --points)",
                            p.n_points(),
                            s.points
                        ))
                    })?,
                    "farthest-point subsample",
                ),
                _ => unreachable!("checked above"),
            };
            if values.len() != 3 * s.points {
                return Err(PipelineError::Setting(format!(
                    "{name}: no area to sample {} points from",
                    s.points
                )));
            }
            crate::sidecar::write_fields(
                &out.points,
                vec![Field::vector("points", 3, values)],
                "shapes run",
                &[("rule", rule.to_string()), ("seed", s.seed.to_string())],
            )?;
            st.ran(
                "points",
                key,
                t.elapsed().as_secs_f64(),
                json!({ "points": s.points, "rule": rule }),
            )?;
        }
    }
    let k = &s.kernel;
    let summary = ShapeSummary {
        mesh: s.mesh.clone(),
        outdir: s.outdir.clone(),
        kind: kind_of(&data),
        vertices: n,
        measure,
        spectral,
        settings: json!({
            "mass": fem_params.mass.name(),
            "non_null_eigenpairs": s.eigenpairs,
            "energies": s.energies,
            "siwks_norm": "lambda_K^(-d/2)",
            "landmarks": { "count": s.landmarks, "method": k.method.name(),
                           "kernel": format!("{k:?}") },
            "points": s.points,
            "seed": s.seed,
        }),
        stages: st.records,
        seconds: t_all.elapsed().as_secs_f64(),
        warnings,
    };
    let body = serde_json::to_vec_pretty(&summary).map_err(|e| file_err(&out.summary, e))?;
    spdeshape_io::write_bytes(&out.summary, &body)?;
    Ok(summary)
}
