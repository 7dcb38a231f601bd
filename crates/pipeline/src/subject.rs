//! The one-subject pipeline: gray-matter mesh → spectrum → heat field and thickness → tHFS
//! → SIWKS → landmarks, every output under one folder.
//!
//! Each stage writes its files, then a record `.stages/STAGE.json` holding its key (its
//! settings and the size and modification time of its inputs) and its details. A stage
//! whose record has the same key and whose outputs all exist is skipped, so rerunning after
//! a failure or a change redoes only what is affected. [`run_subject`] writes
//! `summary.json` (what ran, how long, every warning) at the end and returns the same
//! [`Summary`].

use spdeshape_names::Named;
use std::cell::OnceCell;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde_json::{json, Value};
use spdeshape_fem::{FemOperators, FemParams};
use spdeshape_io::{Data, WriteOptions};
use spdeshape_landmarks::{GreedyParams, KernelSpec, Method};
use spdeshape_mesh::{Field, MeshRef, TetMesh};
use spdeshape_spectrum::store::{matrix_field, path_with};
use spdeshape_spectrum::{eigenpairs, EigenRequest, Spectrum, SpectrumHeader};
use spdeshape_thickness::trace::{trace_all, Method as TraceMethod};
use spdeshape_thickness::{heat_field_with, GrayMatter, Label};

use crate::error::file_err;
use crate::gm::{gray_matter, read_tet, write_gray_matter, GmSettings};
use crate::landmarks::{landmark_fields, write_selection};
use crate::layout::{StageRecord, SubjectOutputs, Summary};
use crate::PipelineError;

/// Settings of [`run_subject`]. [`SubjectSettings::new`] gives the documented defaults.
#[derive(Clone, Debug, PartialEq)]
pub struct SubjectSettings {
    /// Pial surface (FreeSurfer, GIFTI, any surface format).
    pub pial: PathBuf,
    /// White surface, vertex-corresponding to the pial one.
    pub white: PathBuf,
    /// Output folder.
    pub outdir: PathBuf,
    /// Gray-matter meshing.
    pub gm: GmSettings,
    /// Non-null eigenpairs of the spectrum (50); the null ones are stored before them.
    pub eigenpairs: usize,
    /// The mass matrix of the spectrum, the tHFS and the SIWKS (consistent; the thesis's
    /// Tables 2-3 also report the lumped mass). The heat field and thickness use the
    /// stiffness alone and do not depend on it.
    pub mass: spdeshape_fem::MassKind,
    /// tHFS times (25).
    pub thfs_steps: usize,
    /// SIWKS energies (100).
    pub siwks_energies: usize,
    /// Landmarks (200).
    pub landmarks: usize,
    /// The landmark kernel (PPD with its defaults).
    pub kernel: KernelSpec,
    /// Run the spectrum beside the heat field, thickness and landmarks (`true`) instead of
    /// one stage at a time (`false`, the default). The outputs are the same. On 2 cores
    /// (docs/benchmarks.md, "Subject pipeline") the overlap saved about 6 % of the time after
    /// the mesh at 120k faces and nothing measurable at full resolution, for 41-48 % more
    /// peak memory: it is for machines with more cores than the spectrum keeps busy.
    pub concurrent: bool,
}

impl SubjectSettings {
    /// The defaults for a pial/white pair and an output folder.
    pub fn new(pial: PathBuf, white: PathBuf, outdir: PathBuf) -> Self {
        SubjectSettings {
            pial,
            white,
            outdir,
            gm: GmSettings::default(),
            eigenpairs: 50,
            mass: spdeshape_fem::MassKind::Consistent,
            thfs_steps: 25,
            siwks_energies: 100,
            landmarks: 200,
            kernel: KernelSpec::new(Method::Ppd),
            concurrent: false,
        }
    }

    /// The files every stage writes, in the output folder ([`SubjectOutputs::in_folder`]).
    pub fn outputs(&self) -> SubjectOutputs {
        SubjectOutputs::in_folder(&self.outdir)
    }
}

/// The key part of an input file: its path, size and modification time.
pub(crate) fn fingerprint(p: &Path) -> Value {
    match std::fs::metadata(p) {
        Ok(m) => json!({
            "path": p.display().to_string(),
            "bytes": m.len(),
            "modified": m.modified().ok().and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok()).map(|d| d.as_nanos() as f64),
        }),
        Err(_) => json!({ "path": p.display().to_string(), "missing": true }),
    }
}

pub(crate) struct Stages<'a> {
    pub(crate) dir: PathBuf,
    pub(crate) records: Vec<StageRecord>,
    pub(crate) observer: &'a mut dyn FnMut(&StageRecord),
}

impl Stages<'_> {
    fn record_path(&self, name: &str) -> PathBuf {
        self.dir.join(".stages").join(format!("{name}.json"))
    }

    /// The stored details of `name` when it is done: its record matches `key` and all
    /// `outputs` exist.
    pub(crate) fn done(&self, name: &str, key: &Value, outputs: &[&Path]) -> Option<Value> {
        let text = std::fs::read_to_string(self.record_path(name)).ok()?;
        let v = serde_json::from_str::<Value>(&text).ok()?;
        (v.get("key") == Some(key) && outputs.iter().all(|o| o.exists()))
            .then(|| v.get("extra").cloned().unwrap_or(Value::Null))
    }

    pub(crate) fn skipped(&mut self, stage: &'static str, details: Value) {
        self.push(StageRecord {
            stage,
            status: "skipped (done before)",
            ran: false,
            seconds: None,
            details,
        });
    }

    pub(crate) fn ran(
        &mut self,
        stage: &'static str,
        key: Value,
        seconds: f64,
        details: Value,
    ) -> Result<(), PipelineError> {
        let body =
            serde_json::to_vec_pretty(&json!({ "key": key, "seconds": seconds, "extra": details }))
                .map_err(|e| file_err(&self.record_path(stage), e))?;
        spdeshape_io::write_bytes(&self.record_path(stage), &body)?;
        self.push(StageRecord {
            stage,
            status: "ran",
            ran: true,
            seconds: Some(seconds),
            details,
        });
        Ok(())
    }

    fn push(&mut self, r: StageRecord) {
        (self.observer)(&r);
        self.records.push(r);
    }
}

fn write_fields(path: &Path, field: Field) -> Result<(), PipelineError> {
    crate::sidecar::write_fields(path, vec![field], "subject", &[])
}

/// A stage that ran beside another: its seconds, details and warnings, recorded later.
struct Ran {
    seconds: f64,
    details: Value,
    warnings: Vec<String>,
}

/// The heat field and the streamlines from both surfaces, with the seconds they took.
struct Traced<'m> {
    gm: GrayMatter<'m>,
    heat: spdeshape_thickness::HeatField,
    pial: Vec<spdeshape_thickness::trace::Trajectory>,
    white: Vec<spdeshape_thickness::trace::Trajectory>,
    seconds: f64,
}

fn trace<'m>(mesh: &'m TetMesh, ops: &FemOperators) -> Result<Traced<'m>, PipelineError> {
    let t = Instant::now();
    let gm = GrayMatter::new(mesh).map_err(|e| PipelineError::from(e).in_stage("thickness"))?;
    let heat = heat_field_with(&gm, &ops.stiffness)
        .map_err(|e| PipelineError::from(e).in_stage("thickness"))?;
    let pial = trace_all(&gm, &heat, Label::Pial, TraceMethod::Streamline);
    let white = trace_all(&gm, &heat, Label::White, TraceMethod::Streamline);
    Ok(Traced {
        gm,
        heat,
        pial,
        white,
        seconds: t.elapsed().as_secs_f64(),
    })
}

/// Stage 3: thickness per input vertex and the tet mesh with `heat` and `thickness`.
fn write_thickness(
    mesh: &TetMesh,
    tr: &Traced<'_>,
    s: &SubjectSettings,
    out: &SubjectOutputs,
) -> Result<Ran, PipelineError> {
    let t = Instant::now();
    let mut warnings = Vec::new();
    let th = crate::Thickness::of_trajectories(tr.pial.iter().chain(tr.white.iter()));
    let method = crate::ThicknessMethod::Streamline;
    // Failed both ways: no finite length (a fallback that failed too).
    let failed = th.values.iter().filter(|v| !v.1.is_finite()).count();
    let fallback = th.fallback;
    if fallback > 0 {
        warnings.push(format!("thickness: {fallback} streamlines failed and were replaced by the edge walk (point field trajectory_outcome = 1 in thickness.vtu)"));
    }
    if failed > 0 {
        warnings.push(format!(
            "thickness: {failed} trajectories failed both ways (NaN, left out of the per-vertex mean)"
        ));
    }
    // Input vertices that the decimation removed are located on the mesh from the input
    // surfaces (read only when there are such vertices).
    let surfaces = if tr.gm.missing_cortex().is_empty() {
        None
    } else {
        Some((
            crate::gm::read_surface(&s.pial)?,
            crate::gm::read_surface(&s.white)?,
        ))
    };
    let inputs = surfaces
        .as_ref()
        .map(|(p, w)| spdeshape_thickness::InputSurfaces::of(p, w));
    let per_input = th
        .per_input_vertex(&tr.gm, method, f64::INFINITY, inputs)
        .map_err(|e| e.in_stage("thickness"))?;
    let per = per_input.values;
    write_fields(&out.thickness, Field::scalar("thickness", per.clone()))?;
    crate::sidecar::write(
        &out.thickness,
        "subject",
        &[
            ("method", "streamline from both surfaces".into()),
            ("fallback", "edge-walk (drop)".into()),
            ("fallbacks", fallback.to_string()),
            ("failed", failed.to_string()),
            ("medial_wall", "NaN".into()),
            ("medial_wall_vertices", per_input.medial.to_string()),
            ("located", per_input.located.to_string()),
            (
                "located_rule",
                "input vertices without a mesh vertex: located on the mesh's pial and white triangles (closest point) and interpolated there (docs/math.md §2.5)".into(),
            ),
        ],
    )?;
    let m = th.mesh_with_fields(mesh, &tr.heat, method, f64::INFINITY, false)?;
    spdeshape_io::write(&out.thickness_mesh, &Data::Tet(m), &WriteOptions::default())?;
    let cortex: Vec<f64> = per.iter().copied().filter(|x| x.is_finite()).collect();
    let mean = cortex.iter().sum::<f64>() / cortex.len().max(1) as f64;
    Ok(Ran {
        seconds: tr.seconds + t.elapsed().as_secs_f64(),
        details: json!({ "method": "streamline", "fallback_method": "edge-walk", "mean": mean,
                         "fallback": fallback, "failed": failed, "located": per_input.located,
                         "medial_wall": per_input.medial }),
        warnings,
    })
}

/// Stage 6: the landmarks and the mesh with the saliency fields.
fn select_landmarks(
    mesh: &TetMesh,
    s: &SubjectSettings,
    out: &SubjectOutputs,
) -> Result<Ran, PipelineError> {
    let t = Instant::now();
    let shape = spdeshape_mesh::ShapeRef::Tet(mesh);
    let lm = spdeshape_landmarks::select(
        shape,
        &s.kernel,
        &GreedyParams {
            count: s.landmarks,
            ..Default::default()
        },
    )
    .map_err(|e| PipelineError::from(e).in_stage("landmarks"))?;
    let warnings = lm.notes.iter().map(|n| format!("landmarks: {n}")).collect();
    let data = landmark_fields(Data::Tet(mesh.clone()), &lm)?;
    spdeshape_io::write(&out.saliency, &data, &WriteOptions::default())?;
    write_selection(&out.landmarks, &lm.selection)?;
    Ok(Ran {
        seconds: t.elapsed().as_secs_f64(),
        details: json!({ "method": s.kernel.method.name(), "count": lm.selection.landmarks.len() }),
        warnings,
    })
}

/// Runs the one-subject pipeline of `s`, skipping stages done before with the same key.
/// `observer` hears each stage as it finishes or is skipped.
///
/// # Errors
/// The first failing stage's error, as [`PipelineError::Stage`]; the outputs of the stages
/// before it stay, so a rerun resumes there.
pub fn run_subject(
    s: &SubjectSettings,
    observer: &mut dyn FnMut(&StageRecord),
) -> Result<Summary, PipelineError> {
    if s.eigenpairs < 2 || s.thfs_steps == 0 || s.siwks_energies == 0 {
        return Err(PipelineError::Setting(format!(
            "the subject pipeline needs at least 2 non-null eigenpairs, 1 tHFS step and 1 SIWKS energy (got {}, {}, {})",
            s.eigenpairs, s.thfs_steps, s.siwks_energies
        )));
    }
    let out = s.outputs();
    let stages_dir = s.outdir.join(".stages");
    std::fs::create_dir_all(&stages_dir).map_err(|e| file_err(&stages_dir, e))?;
    let mut st = Stages {
        dir: s.outdir.clone(),
        records: Vec::new(),
        observer,
    };
    let mut warnings: Vec<String> = Vec::new();
    let t_all = Instant::now();

    // 1. Gray-matter mesh (TetGen is located before anything is read, so a missing TetGen
    // fails at once; a folder whose mesh is done needs no TetGen).
    let key = json!({
        "pial": fingerprint(&s.pial), "white": fingerprint(&s.white),
        "mask": s.gm.mask.as_deref().map(fingerprint), "faces": s.gm.faces,
        "max_volume": s.gm.max_volume, "radius_edge": s.gm.radius_edge, "rounds": s.gm.rounds,
        "push": s.gm.push, "wall_tol": s.gm.wall_tol, "escalate": s.gm.escalate,
        "max_move": s.gm.max_move, "remesh": s.gm.remesh,
        // 2: the mesh records the input cortex (spdeshape:input_cortex) that the thickness
        // of every input vertex needs; folders made before are meshed again.
        "layout": 2,
    });
    let mut fresh: Option<TetMesh> = None;
    if let Some(prev) = st.done("gm-mesh", &key, &[&out.gm, &out.gm_report]) {
        st.skipped("gm-mesh", prev);
    } else {
        let t = Instant::now();
        let (mesh, rep) = gray_matter(&s.pial, &s.white, &s.gm, &mut |_| {})
            .map_err(|e| e.in_stage("gm-mesh"))?;
        let written = write_gray_matter(mesh, &rep, &out.gm, &out.gm_report)?;
        let min_quality = written.qualities().into_iter().reduce(f64::min);
        fresh = Some(written);
        let gm_warnings: Vec<String> = rep
            .warnings
            .iter()
            .map(|w| format!("gm-mesh: {w}"))
            .collect();
        warnings.extend(gm_warnings.iter().cloned());
        st.ran(
            "gm-mesh",
            key,
            t.elapsed().as_secs_f64(),
            json!({ "vertices": rep.vertices, "tets": rep.tets, "volume": rep.volume,
                    "repair_rounds": rep.rounds.len(), "min_quality": min_quality,
                    "warnings": gm_warnings }),
        )?;
    }
    let gm_key = fingerprint(&out.gm);
    // The mesh just made is the one written (VTU stores f64 exactly); read it only when the
    // stage was done before.
    let mesh = match fresh {
        Some(m) => m,
        None => read_tet(&out.gm)?,
    };

    let fem_params = FemParams {
        mass: s.mass,
        ..FemParams::default()
    };
    // The operators are assembled on first need: a rerun whose stages are all done skips it.
    let ops_cell: OnceCell<FemOperators> = OnceCell::new();
    let ops = || -> Result<&FemOperators, PipelineError> {
        if let Some(o) = ops_cell.get() {
            return Ok(o);
        }
        let o = spdeshape_fem::assemble_tet(&mesh, &fem_params)?;
        Ok(ops_cell.get_or_init(|| o))
    };

    // After the mesh the stages form a graph (docs/reference.md, `subject`): the spectrum
    // on one side, the heat field with thickness and the landmarks on the other, neither
    // needing the other; tHFS and SIWKS need the spectrum (and tHFS the trajectories). With
    // `s.concurrent` the two sides run side by side (the spectrum alone keeps about 1.4 of
    // 2 cores busy), and each stage's output is the same as when run alone (the test
    // `stages_side_by_side_write_the_same_files_as_one_at_a_time`). Records and warnings are
    // kept in the stage order.
    let spec_files = [
        path_with(&out.spectrum, "tsv"),
        path_with(&out.spectrum, "npy"),
        path_with(&out.spectrum, "json"),
    ];
    let spec_refs: Vec<&Path> = spec_files.iter().map(|p| p.as_path()).collect();
    let key_s = json!({ "mesh": gm_key, "k": s.eigenpairs, "mass": fem_params.mass.name() });
    let prev_s = st.done("spectrum", &key_s, &spec_refs);
    // "per_input" 2: every cortex input vertex located and valued, NaN on the medial wall.
    let key_t = json!({ "mesh": gm_key, "per_input": 2 });
    let prev_t = st.done("thickness", &key_t, &[&out.thickness, &out.thickness_mesh]);
    let key_l = json!({ "mesh": gm_key, "method": s.kernel.method.name(), "n": s.landmarks,
                        "kernel": format!("{:?}", s.kernel) });
    let prev_l = st.done("landmarks", &key_l, &[&out.landmarks, &out.saliency]);
    // Both sides read the operators: assembled once, before they start.
    let shared_ops = if prev_s.is_none() || prev_t.is_none() {
        Some(ops()?)
    } else {
        None
    };
    let spectrum_side = || -> Result<(Spectrum, Option<Ran>), PipelineError> {
        if prev_s.is_some() {
            let spec = spdeshape_spectrum::read_spectrum(&out.spectrum, Some(MeshRef::Tet(&mesh)))
                .map_err(|e| PipelineError::from(e).in_stage("spectrum"))?
                .0;
            return Ok((spec, None));
        }
        let t = Instant::now();
        let ops = shared_ops.expect("assembled when the spectrum runs");
        let (spec, info) = eigenpairs(
            ops,
            &EigenRequest::beyond_null(s.eigenpairs),
            &mut |_, _| {},
        )
        .map_err(|e| PipelineError::from(e).in_stage("spectrum"))?;
        let header = SpectrumHeader::new(MeshRef::Tet(&mesh), &fem_params, &spec, &info);
        spdeshape_spectrum::write_spectrum(
            &out.spectrum,
            &spec,
            &info.diagnostics.residuals,
            &header,
        )?;
        let mut warnings = Vec::new();
        if info.diagnostics.zero_eigenvalues > 1 {
            warnings.push(format!(
                "spectrum: {} zero eigenvalues: the mesh has that many pieces",
                info.diagnostics.zero_eigenvalues
            ));
        }
        let details = json!({ "non_null_eigenpairs": s.eigenpairs, "null_eigenpairs": info.diagnostics.zero_eigenvalues, "max_residual": info.diagnostics.max_residual, "lambda_max": spec.values.last() });
        let ran = Ran {
            seconds: t.elapsed().as_secs_f64(),
            details,
            warnings,
        };
        Ok((spec, Some(ran)))
    };
    let thickness_side = || -> Result<Option<(Traced<'_>, Ran)>, PipelineError> {
        if prev_t.is_some() {
            return Ok(None);
        }
        let traced = trace(&mesh, shared_ops.expect("assembled when thickness runs"))?;
        let ran = write_thickness(&mesh, &traced, s, &out)?;
        Ok(Some((traced, ran)))
    };
    let landmarks_side = || -> Result<Option<Ran>, PipelineError> {
        match prev_l {
            Some(_) => Ok(None),
            None => select_landmarks(&mesh, s, &out).map(Some),
        }
    };
    // One at a time: spectrum, thickness here, landmarks last (the stage order). Side by
    // side: the landmarks are made here too, and recorded last.
    let (spec_res, thick_res, early_landmarks) = if s.concurrent {
        std::thread::scope(|scope| {
            let h = scope.spawn(spectrum_side);
            let thick = thickness_side();
            let lm = landmarks_side();
            let spec = h
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
            (spec, thick, Some(lm))
        })
    } else {
        let spec = spectrum_side()?;
        (Ok(spec), thickness_side(), None)
    };
    // A stage that finished is recorded even when one beside it failed, so that a rerun
    // does not redo it; the first failure in stage order is the error.
    let record_landmarks =
        |st: &mut Stages, lm: &Result<Option<Ran>, PipelineError>| match (&prev_l, lm) {
            (_, Err(_)) => Ok(()),
            (Some(prev), _) => {
                st.skipped("landmarks", prev.clone());
                Ok(())
            }
            (None, Ok(Some(r))) => st.ran("landmarks", key_l.clone(), r.seconds, r.details.clone()),
            (None, Ok(None)) => unreachable!("landmarks run when they are not done"),
        };
    let (spec, spec_ran) = match spec_res {
        Ok(x) => x,
        Err(e) => {
            if let Ok(Some((_, r))) = &thick_res {
                st.ran("thickness", key_t.clone(), r.seconds, r.details.clone())?;
            }
            if let Some(lm) = &early_landmarks {
                record_landmarks(&mut st, lm)?;
            }
            return Err(e);
        }
    };
    match spec_ran {
        None => st.skipped("spectrum", prev_s.clone().unwrap_or_default()),
        Some(r) => {
            warnings.extend(r.warnings);
            st.ran("spectrum", key_s, r.seconds, r.details)?;
        }
    }
    let mut traced = match thick_res {
        Err(e) => {
            if let Some(lm) = &early_landmarks {
                record_landmarks(&mut st, lm)?;
            }
            return Err(e);
        }
        Ok(None) => {
            st.skipped("thickness", prev_t.clone().unwrap_or_default());
            None
        }
        Ok(Some((tr, r))) => {
            warnings.extend(r.warnings);
            st.ran("thickness", key_t.clone(), r.seconds, r.details)?;
            Some(tr)
        }
    };
    let spec_key = fingerprint(&spec_files[1]);

    // 4. tHFS (the trajectories of the thickness stage, traced now if that stage was done).
    let key_f = json!({ "mesh": gm_key, "spectrum": spec_key, "steps": s.thfs_steps });
    if let Some(prev) = st.done("thfs", &key_f, &[&out.thfs, &out.thfs_vector]) {
        st.skipped("thfs", prev);
    } else {
        let t = Instant::now();
        let traced = match traced.take() {
            Some(tr) => tr,
            None => trace(&mesh, ops()?)?,
        };
        let params = spdeshape_thickness::thfs::ThfsParams {
            steps: s.thfs_steps,
            ..Default::default()
        };
        let (f, _) = spdeshape_thickness::thfs::thfs(&spec, &mesh, &traced.pial, &params)
            .map_err(|e| PipelineError::from(e).in_stage("thfs"))?;
        let v = spdeshape_thickness::thfs::vector_form(&f, 2)
            .map_err(|e| PipelineError::from(e).in_stage("thfs"))?;
        write_fields(&out.thfs, matrix_field("thfs", &f))?;
        write_fields(&out.thfs_vector, Field::scalar("thfs_vector", v))?;
        let set = [
            ("mass", fem_params.mass.name().to_string()),
            ("non_null_eigenpairs", s.eigenpairs.to_string()),
            ("steps", s.thfs_steps.to_string()),
            ("dt_factor", params.dt_factor.to_string()),
            ("trajectories", "streamline from pial".to_string()),
        ];
        crate::sidecar::write(&out.thfs, "subject", &set)?;
        crate::sidecar::write(&out.thfs_vector, "subject", &set)?;
        st.ran(
            "thfs",
            key_f,
            t.elapsed().as_secs_f64(),
            json!({ "pairs": f.nrows(), "steps": f.ncols() }),
        )?;
    }
    drop(traced);

    // 5. SIWKS.
    let key = json!({ "mesh": gm_key, "spectrum": spec_key, "energies": s.siwks_energies });
    if let Some(prev) = st.done("siwks", &key, &[&out.siwks]) {
        st.skipped("siwks", prev);
    } else {
        let t = Instant::now();
        let w = spdeshape_descriptors::siwks(
            &spec,
            3,
            ops()?.info.measure,
            spdeshape_descriptors::SiwksNorm::LambdaPow,
            &spdeshape_descriptors::WksParams {
                n_energies: s.siwks_energies,
                ..Default::default()
            },
        )
        .map_err(|e| PipelineError::from(e).in_stage("siwks"))?;
        let cols = w.values.ncols();
        write_fields(&out.siwks, matrix_field("siwks", &w.values))?;
        crate::sidecar::write(
            &out.siwks,
            "subject",
            &[
                ("mass", fem_params.mass.name().to_string()),
                ("non_null_eigenpairs", s.eigenpairs.to_string()),
                ("siwks_norm", "lambda_K^(-d/2)".into()),
                ("energies", s.siwks_energies.to_string()),
            ],
        )?;
        st.ran(
            "siwks",
            key,
            t.elapsed().as_secs_f64(),
            json!({ "energies": cols }),
        )?;
    }

    // 6. Landmarks (already made when they ran beside the spectrum).
    let lm = match early_landmarks {
        Some(lm) => lm,
        None => landmarks_side(),
    };
    record_landmarks(&mut st, &lm)?;
    if let Some(r) = lm? {
        warnings.extend(r.warnings);
    }
    let k = &s.kernel;
    let settings = json!({
        "gm_mesh": serde_json::to_value(&s.gm).unwrap_or(Value::Null),
        "mass": fem_params.mass.name(),
        "stiffness_scale": fem_params.stiffness_scale,
        "non_null_eigenpairs": s.eigenpairs,
        "thfs_steps": s.thfs_steps,
        "trajectories": "streamline, edge-walk fallback",
        "siwks_norm": "lambda_K^(-d/2)",
        "siwks_energies": s.siwks_energies,
        "landmarks": {
            "count": s.landmarks,
            "method": k.method.name(),
            "neighbours": k.neighbours.unwrap_or(k.method.default_neighbours()),
            "ppd_variant": format!("{:?}", k.ppd_variant),
            "weight": format!("{:?}", k.weight),
            "normalize": k.normalize,
            "direct": k.direct,
            "geodesic": k.geodesic,
        },
    });
    let mut summary = Summary {
        pial: s.pial.clone(),
        white: s.white.clone(),
        outdir: s.outdir.clone(),
        settings,
        stages: st.records,
        seconds: t_all.elapsed().as_secs_f64(),
        warnings,
    };
    // The report reads every output again and draws five pictures: redone only when a
    // stage ran (or the page is missing), not on a rerun that skipped everything.
    let stale = summary.stages.iter().any(|r| r.ran) || !out.report.exists();
    if stale {
        if let Err(e) = crate::report::write_subject_report(&summary, &out, &out.report) {
            summary.warnings.push(e.to_string());
        }
    }
    let body = serde_json::to_vec_pretty(&summary).map_err(|e| file_err(&out.summary, e))?;
    spdeshape_io::write_bytes(&out.summary, &body)?;
    Ok(summary)
}
