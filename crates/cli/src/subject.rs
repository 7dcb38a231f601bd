//! `spdeshape subject`: the one-subject pipeline. Each stage writes its files under OUTDIR
//! and then a record `.stages/STAGE.json` (its settings and the size and modification time
//! of its inputs); a stage whose record matches is not run again.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use faer::Mat;
use serde_json::{json, Value};
use spdeshape_io::{Data, ReadOptions, WriteOptions};
use spdeshape_mesh::{Field, Fields, TetMesh};
use spdeshape_spectrum::{smallest_eigenpairs, EigenParams, Spectrum};
use spdeshape_thickness::trace::{trace_all, Method};
use spdeshape_thickness::{heat_field_with, GrayMatter, Label};

/// Options of `spdeshape subject`.
pub struct SubjectArgs {
    pub pial: PathBuf,
    pub white: PathBuf,
    pub mask: Option<PathBuf>,
    pub faces: Option<usize>,
    pub max_volume: f64,
    pub k: usize,
    pub landmarks: usize,
    pub method: String,
    pub neighbours: Option<usize>,
    pub outdir: PathBuf,
    pub quiet: bool,
}

fn fingerprint(p: &Path) -> Value {
    match std::fs::metadata(p) {
        Ok(m) => json!({
            "path": p.display().to_string(),
            "bytes": m.len(),
            "modified": m.modified().ok().and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok()).map(|d| d.as_nanos() as f64),
        }),
        Err(_) => json!({ "path": p.display().to_string(), "missing": true }),
    }
}

struct Stages {
    dir: PathBuf,
    summary: Vec<Value>,
    quiet: bool,
}

impl Stages {
    /// The stored details of `name` when it is done: its record matches `key` and all
    /// `outputs` exist.
    fn done(&self, name: &str, key: &Value, outputs: &[&Path]) -> Option<Value> {
        let rec = self.dir.join(".stages").join(format!("{name}.json"));
        let text = std::fs::read_to_string(&rec).ok()?;
        let v = serde_json::from_str::<Value>(&text).ok()?;
        (v.get("key") == Some(key) && outputs.iter().all(|o| o.exists()))
            .then(|| v.get("extra").cloned().unwrap_or(Value::Null))
    }

    fn record(
        &mut self,
        name: &str,
        key: Value,
        seconds: f64,
        ran: bool,
        extra: Value,
    ) -> Result<()> {
        let rec = self.dir.join(".stages").join(format!("{name}.json"));
        if ran {
            let body = serde_json::to_vec_pretty(
                &json!({ "key": key, "seconds": seconds, "extra": extra }),
            )?;
            spdeshape_io::write_bytes(&rec, &body)?;
        }
        if !self.quiet {
            if ran {
                println!("  {name:<12} {seconds:8.2} s");
            } else {
                println!("  {name:<12} done before, skipped");
            }
        }
        self.summary.push(json!({
            "stage": name,
            "status": if ran { "ran" } else { "skipped (done before)" },
            "seconds": if ran { json!(seconds) } else { Value::Null },
            "details": extra,
        }));
        Ok(())
    }
}

fn read_tet(p: &Path) -> Result<TetMesh> {
    match spdeshape_io::read(p, &ReadOptions::default())?.data {
        Data::Tet(m) => Ok(m),
        other => bail!(
            "{}: expected a tet mesh, found a {}",
            p.display(),
            other.kind_name()
        ),
    }
}

/// Reads back `spectrum.tsv` and `spectrum.npy`.
fn read_spectrum(base: &Path) -> Result<Spectrum> {
    let tsv = PathBuf::from(format!("{}.tsv", base.display()));
    let npy = PathBuf::from(format!("{}.npy", base.display()));
    let values = match spdeshape_io::read(&tsv, &ReadOptions::default())?.data {
        Data::Fields(f) => f
            .get("eigenvalue")
            .context("spectrum.tsv has no eigenvalue column")?
            .values
            .as_slice()
            .to_vec(),
        _ => bail!("{} is not a table", tsv.display()),
    };
    let vecs = match spdeshape_io::read(&npy, &ReadOptions::default())?.data {
        Data::Fields(f) => f.iter().next().context("empty eigenvector file")?.clone(),
        _ => bail!("{} is not an array", npy.display()),
    };
    let (rows, k) = (vecs.values.rows(), vecs.values.dim());
    if k != values.len() {
        bail!(
            "{}: {k} eigenvectors for {} eigenvalues",
            npy.display(),
            values.len()
        );
    }
    let d = vecs.values.as_slice();
    Ok(Spectrum {
        values,
        vectors: Mat::<f64>::from_fn(rows, k, |i, j| d[i * k + j]),
    })
}

pub fn subject(a: SubjectArgs) -> Result<()> {
    std::fs::create_dir_all(a.outdir.join(".stages"))
        .with_context(|| format!("cannot create {}", a.outdir.display()))?;
    let mut st = Stages {
        dir: a.outdir.clone(),
        summary: Vec::new(),
        quiet: a.quiet,
    };
    let mut warnings: Vec<String> = Vec::new();
    let t_all = Instant::now();
    if !a.quiet {
        println!("subject {} -> {}", a.pial.display(), a.outdir.display());
    }
    // 1. Gray-matter mesh.
    let gm_path = a.outdir.join("gm.vtu");
    let gm_report = a.outdir.join("gm.json");
    let key = json!({
        "pial": fingerprint(&a.pial), "white": fingerprint(&a.white),
        "mask": a.mask.as_deref().map(fingerprint), "faces": a.faces, "max_volume": a.max_volume,
    });
    if let Some(prev) = st.done("gm-mesh", &key, &[&gm_path, &gm_report]) {
        st.record("gm-mesh", key, 0.0, false, prev)?;
    } else {
        let t = Instant::now();
        crate::gm::gm_mesh(crate::gm::GmArgs {
            pial: a.pial.clone(),
            white: a.white.clone(),
            mask: a.mask.clone(),
            wall_tol: None,
            faces: a.faces,
            max_volume: a.max_volume,
            radius_edge: 1.2,
            rounds: 3,
            push: 0.5,
            time_limit: 1800.0,
            tetgen: None,
            output: gm_path.clone(),
            report: Some(gm_report.clone()),
            quiet: true,
        })?;
        let rep: Value = serde_json::from_slice(&std::fs::read(&gm_report)?)?;
        let gm_warnings: Vec<String> = rep
            .get("warnings")
            .and_then(|w| w.as_array())
            .map(|w| {
                w.iter()
                    .filter_map(|x| x.as_str().map(|s| format!("gm-mesh: {s}")))
                    .collect()
            })
            .unwrap_or_default();
        warnings.extend(gm_warnings.iter().cloned());
        st.record(
            "gm-mesh",
            key,
            t.elapsed().as_secs_f64(),
            true,
            json!({ "vertices": rep["vertices"], "tets": rep["tets"], "volume": rep["volume"], "repair_rounds": rep["rounds"].as_array().map(|r| r.len()), "warnings": gm_warnings }),
        )?;
    }
    let gm_key = fingerprint(&gm_path);
    let mesh = read_tet(&gm_path)?;
    // 2. Spectrum.
    let spec_base = a.outdir.join("spectrum");
    let (spec_tsv, spec_npy) = (a.outdir.join("spectrum.tsv"), a.outdir.join("spectrum.npy"));
    let key = json!({ "mesh": gm_key, "k": a.k });
    let mut spectrum: Option<Spectrum> = None;
    // The operators are assembled on first need: a rerun whose stages are all done skips it.
    let ops_cell = std::cell::OnceCell::new();
    let ops = || -> Result<&spdeshape_fem::FemOperators> {
        if let Some(o) = ops_cell.get() {
            return Ok(o);
        }
        let o = spdeshape_fem::assemble_tet(&mesh, &Default::default())?;
        Ok(ops_cell.get_or_init(|| o))
    };
    if let Some(prev) = st.done("spectrum", &key, &[&spec_tsv, &spec_npy]) {
        st.record("spectrum", key, 0.0, false, prev)?;
    } else {
        let t = Instant::now();
        let (spec, info) = smallest_eigenpairs(
            ops()?,
            &EigenParams {
                k: a.k,
                ..Default::default()
            },
            &mut |_, _| {},
        )?;
        crate::spectrum::write_spectrum(&spec_base, &spec, &info)?;
        if info.zero_eigenvalues > 1 {
            warnings.push(format!(
                "spectrum: {} zero eigenvalues: the mesh has that many pieces",
                info.zero_eigenvalues
            ));
        }
        st.record(
            "spectrum",
            key,
            t.elapsed().as_secs_f64(),
            true,
            json!({ "k": a.k, "max_residual": info.max_residual, "lambda_max": spec.values.last() }),
        )?;
        spectrum = Some(spec);
    }
    let spec = match spectrum {
        Some(s) => s,
        None => read_spectrum(&spec_base)?,
    };
    // 3. Heat field and thickness; 4. tHFS (both need the trajectories).
    let thick = a.outdir.join("thickness.shape.gii");
    let thick_mesh = a.outdir.join("thickness.vtu");
    let thfs_path = a.outdir.join("thfs.npy");
    let thfs_vec = a.outdir.join("thfs.vector.npy");
    let key_t = json!({ "mesh": gm_key });
    let key_f = json!({ "mesh": gm_key, "spectrum": fingerprint(&spec_npy), "steps": 25 });
    let prev_t = st.done("thickness", &key_t, &[&thick, &thick_mesh]);
    let prev_f = st.done("thfs", &key_f, &[&thfs_path, &thfs_vec]);
    let (need_t, need_f) = (prev_t.is_none(), prev_f.is_none());
    // The trajectories serve both stages; trace them only if one of them runs.
    let traced = if need_t || need_f {
        let t = Instant::now();
        let gm = GrayMatter::new(&mesh)?;
        let heat = heat_field_with(&gm, &ops()?.stiffness)?;
        let pial = trace_all(&gm, &heat, Label::Pial, Method::Streamline);
        let white = trace_all(&gm, &heat, Label::White, Method::Streamline);
        Some((gm, heat, pial, white, t.elapsed().as_secs_f64()))
    } else {
        None
    };
    if let Some(prev) = prev_t {
        st.record("thickness", key_t, 0.0, false, prev)?;
    } else if let Some((gm, heat, pial, white, t_traj)) = &traced {
        let t_traj = *t_traj;
        let values: Vec<(u32, f64)> = pial
            .iter()
            .chain(white.iter())
            .map(|t| (t.start, t.length))
            .collect();
        let failed = values.iter().filter(|v| !v.1.is_finite()).count();
        if failed > 0 {
            warnings.push(format!("thickness: {failed} trajectories failed both ways (NaN, left out of the per-vertex mean)"));
        }
        let per = gm.per_input(&values);
        let mut fs = Fields::new(per.len(), true);
        fs.insert(Field::scalar("thickness", per.clone()))?;
        spdeshape_io::write(&thick, &Data::Fields(fs), &WriteOptions::default())?;
        let mut m = mesh.clone();
        let mut tv = vec![f64::NAN; m.n_vertices()];
        for &(v, x) in &values {
            tv[v as usize] = x;
        }
        m.point_fields_mut()
            .insert(Field::scalar("heat", heat.h.clone()))?;
        m.point_fields_mut()
            .insert(Field::scalar("thickness", tv))?;
        spdeshape_io::write(&thick_mesh, &Data::Tet(m), &WriteOptions::default())?;
        let cortex: Vec<f64> = per.iter().copied().filter(|&x| x > 0.0).collect();
        let mean = cortex.iter().sum::<f64>() / cortex.len().max(1) as f64;
        st.record(
            "thickness",
            key_t,
            t_traj,
            true,
            json!({ "method": "streamline", "mean": mean, "failed": failed }),
        )?;
    }
    if let Some(prev) = prev_f {
        st.record("thfs", key_f, 0.0, false, prev)?;
    } else if let Some((_, _, pial, _, t_traj)) = &traced {
        let t = Instant::now();
        let (f, _) = spdeshape_thickness::thfs::thfs(&spec, &mesh, pial, &Default::default())?;
        let v = spdeshape_thickness::thfs::vector_form(&f, 2)?;
        let mut fs = Fields::new(f.nrows(), true);
        fs.insert(crate::describe::matrix_field("thfs", &f))?;
        spdeshape_io::write(&thfs_path, &Data::Fields(fs), &WriteOptions::default())?;
        let mut fs = Fields::new(v.len(), true);
        fs.insert(Field::scalar("thfs_vector", v))?;
        spdeshape_io::write(&thfs_vec, &Data::Fields(fs), &WriteOptions::default())?;
        st.record(
            "thfs",
            key_f,
            t.elapsed().as_secs_f64() + if need_t { 0.0 } else { *t_traj },
            true,
            json!({ "pairs": f.nrows(), "steps": f.ncols() }),
        )?;
    }
    // 5. SIWKS.
    let siwks_path = a.outdir.join("siwks.npy");
    let key = json!({ "mesh": gm_key, "spectrum": fingerprint(&spec_npy), "energies": 100 });
    if let Some(prev) = st.done("siwks", &key, &[&siwks_path]) {
        st.record("siwks", key, 0.0, false, prev)?;
    } else {
        let t = Instant::now();
        let w = spdeshape_descriptors::siwks(
            &spec,
            3,
            ops()?.info.measure,
            spdeshape_descriptors::SiwksNorm::LambdaPow,
            &Default::default(),
        )?;
        let cols = w.values.ncols();
        let mut fs = Fields::new(w.values.nrows(), true);
        fs.insert(crate::describe::matrix_field("siwks", &w.values))?;
        spdeshape_io::write(&siwks_path, &Data::Fields(fs), &WriteOptions::default())?;
        st.record(
            "siwks",
            key,
            t.elapsed().as_secs_f64(),
            true,
            json!({ "energies": cols }),
        )?;
    }
    // 6. Landmarks.
    let lm_path = a.outdir.join("landmarks.tsv");
    let sal_path = a.outdir.join("saliency.vtu");
    let key =
        json!({ "mesh": gm_key, "method": a.method, "n": a.landmarks, "neighbours": a.neighbours });
    if let Some(prev) = st.done("landmarks", &key, &[&lm_path, &sal_path]) {
        st.record("landmarks", key, 0.0, false, prev)?;
    } else {
        let t = Instant::now();
        crate::lmk::landmarks(crate::lmk::LandmarkArgs {
            mesh: gm_path.clone(),
            method: a.method.clone(),
            count: a.landmarks,
            neighbours: a.neighbours,
            ppd_variant: "code".into(),
            weight: "abs".into(),
            normalize: None,
            direct: false,
            geodesic: false,
            drop: 1e-9,
            output: lm_path.clone(),
            fields: Some(sal_path.clone()),
            quiet: true,
        })?;
        st.record(
            "landmarks",
            key,
            t.elapsed().as_secs_f64(),
            true,
            json!({ "method": a.method, "count": a.landmarks }),
        )?;
    }
    let summary = json!({
        "pial": a.pial.display().to_string(),
        "white": a.white.display().to_string(),
        "outdir": a.outdir.display().to_string(),
        "stages": st.summary,
        "seconds": t_all.elapsed().as_secs_f64(),
        "warnings": warnings,
    });
    spdeshape_io::write_bytes(
        &a.outdir.join("summary.json"),
        &serde_json::to_vec_pretty(&summary)?,
    )?;
    if !a.quiet {
        for w in &warnings {
            eprintln!("warning: {w}");
        }
        println!(
            "  total        {:8.2} s; summary {}",
            t_all.elapsed().as_secs_f64(),
            a.outdir.join("summary.json").display()
        );
    }
    Ok(())
}
