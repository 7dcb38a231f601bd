//! Simulated cohorts with a known answer (docs/cohorts.md): from one real pial/white pair,
//! `N` subjects per group, each a smooth random deformation of the anatomy, and for the
//! patient group (the first) a regional thinning of known size.
//!
//! For subject `s` with seed-derived generator (ChaCha8, seed `seed`, subjects in order):
//! 1. Thinning (patients only): `pial' = pial + e_s w(v) (white − pial)` with the region weight
//!    `w(v) = exp(−‖white_v − c‖² / (2 r²))` (set to 0 below 0.01) around the centre vertex `c`,
//!    and `e_s = clamp(effect (1 + spread z_s), 0, 0.9)`, `z_s ~ N(0, 1)`: the cortex there
//!    loses the fraction `e_s w(v)` of its thickness.
//! 2. Deformation (everyone): `x ← x + A Σ_{k=1..4} a_k sin(ω_kᵀ x + φ_k) / 2` with random unit
//!    directions `a_k`, wave vectors `ω_k` of length `2π / L` in random directions and phases
//!    `φ_k`: smooth (strain about `A·2π/L`), the same function of position for both surfaces,
//!    so corresponding vertices stay corresponding and the medial wall (pial = white) stays put
//!    relative to itself.
//!
//! Outputs in the folder: `ID.pial.gii`, `ID.white.gii`, `manifest.tsv` (`id`, `pial`,
//! `white`, `label`, `effect` = `e_s`), `region.npy` (`w`, the true answer) and
//! `simulate.json` (the settings).
//!
//! With [`SimulateSettings::native`] every subject gets a triangulation of its own, as real
//! FreeSurfer subjects have (docs/cohorts.md, "A test cohort that is not circular"):
//! 3. Re-triangulation: the subject's pial/white pair is decimated by paired half-edge
//!    collapses (the gray-matter mesher's, [`spdeshape_meshgen::decimate`]) to a fraction
//!    `u_s ~ U(keep)` of the template's triangles, which keeps a vertex subset of its own
//!    (a different vertex count per subject, chosen by its own deformed geometry), and the
//!    kept vertices are put in a random order of their own, so that vertex `i` of two
//!    subjects are unrelated places.
//! 4. Registration: the subject's `?h.sphere.reg` is the template's sphere at the kept
//!    vertices (an exact registration) with the subject's triangles.
//!
//!    The output is a FreeSurfer SUBJECTS_DIR, `DIR/subjects/ID/surf/{pial,white,sphere.reg}`
//!    and `DIR/subjects/ID/label/cortex.label` (prefixed by the hemisphere), a labels table
//!    `DIR/labels.tsv` (`id`, `label`, `effect`, `age`: a covariate drawn independently of
//!    the group), and the template folder `DIR/template/` (`surf/?h.sphere.reg`,
//!    `surf/?h.white`, `label/?h.cortex.label`) on whose vertices `region.npy` is.
use std::path::{Path, PathBuf};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use spdeshape_io::{Data, WriteOptions};
use spdeshape_mesh::{Field, Fields, TriMesh};

use crate::CohortError;

/// Settings of [`simulate_cohort`].
#[derive(Clone, Debug, serde::Serialize)]
pub struct SimulateSettings {
    /// Template pial surface.
    pub pial: PathBuf,
    /// Template white surface.
    pub white: PathBuf,
    /// Output folder.
    pub outdir: PathBuf,
    /// Group labels; the first is thinned (`AD`, `CU`).
    pub groups: Vec<String>,
    /// Subjects per group (20).
    pub per_group: usize,
    /// Thickness fraction removed at the region centre (0.3).
    pub effect: f64,
    /// Per-subject relative spread of the effect (0.2).
    pub spread: f64,
    /// Region centre vertex; `None`: the vertex of smallest `z` where pial and white differ
    /// (on a left or right hemisphere in RAS coordinates, the inferior temporal lobe).
    pub center: Option<usize>,
    /// Region radius `r` (mm, 20).
    pub radius: f64,
    /// Deformation amplitude `A` (mm, 1.5).
    pub amplitude: f64,
    /// Deformation wavelength `L` (mm, 80).
    pub wavelength: f64,
    /// Seed (0).
    pub seed: u64,
    /// Subjects with triangulations of their own, in a FreeSurfer layout (module docs).
    pub native: Option<Native>,
}

/// Settings of a native simulated cohort (each subject its own triangulation).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Native {
    /// The template's registered sphere (vertex-corresponding to the template pial surface).
    pub sphere: PathBuf,
    /// Hemisphere name of the files (`lh`).
    pub hemi: String,
    /// Range of the fraction of the template's triangles each subject keeps (0.6 to 0.9).
    pub keep: (f64, f64),
}

impl Native {
    /// The defaults for a template sphere.
    pub fn new(sphere: PathBuf) -> Self {
        Native {
            sphere,
            hemi: "lh".into(),
            keep: (0.6, 0.9),
        }
    }
}

impl SimulateSettings {
    /// The defaults for a template pair and an output folder.
    pub fn new(pial: PathBuf, white: PathBuf, outdir: PathBuf) -> Self {
        SimulateSettings {
            pial,
            white,
            outdir,
            groups: vec!["AD".into(), "CU".into()],
            per_group: 20,
            effect: 0.3,
            spread: 0.2,
            center: None,
            radius: 20.0,
            amplitude: 1.5,
            wavelength: 80.0,
            seed: 0,
            native: None,
        }
    }
}

fn normal(r: &mut ChaCha8Rng) -> f64 {
    // Box-Muller (one of the pair).
    let u: f64 = r.random_range(f64::EPSILON..1.0);
    let v: f64 = r.random_range(0.0..1.0);
    (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
}

fn unit(r: &mut ChaCha8Rng) -> [f64; 3] {
    loop {
        let v = [normal(r), normal(r), normal(r)];
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 1e-9 {
            return v.map(|x| x / n);
        }
    }
}

/// Writes a simulated cohort; returns the manifest's path.
///
/// # Errors
/// Unreadable templates, pial and white of different sizes, a bad setting, write errors.
pub fn simulate_cohort(s: &SimulateSettings) -> Result<PathBuf, CohortError> {
    if s.groups.len() < 2
        || s.per_group == 0
        || !(0.0..1.0).contains(&s.effect)
        || !(s.radius > 0.0 && s.radius.is_finite())
        || !(s.wavelength > 0.0 && s.wavelength.is_finite())
        || !(s.amplitude >= 0.0)
        || !(s.spread >= 0.0)
    {
        return Err(CohortError::Setting(format!(
            "simulate needs 2+ groups, 1+ subjects per group, 0 <= effect < 1, spread >= 0, radius > 0, wavelength > 0, amplitude >= 0 (got {:?}, {}, {}, {}, {}, {}, {})",
            s.groups, s.per_group, s.effect, s.spread, s.radius, s.wavelength, s.amplitude
        )));
    }
    let pial = spdeshape_pipeline::read_surface(&s.pial)?;
    let white = spdeshape_pipeline::read_surface(&s.white)?;
    let n = pial.n_vertices();
    if white.n_vertices() != n || white.faces() != pial.faces() {
        return Err(CohortError::Setting(format!(
            "{} and {} must be vertex-corresponding surfaces with the same triangles",
            s.pial.display(),
            s.white.display()
        )));
    }
    let (p, w) = (pial.vertices(), white.vertices());
    let c = match s.center {
        Some(c) if c < n => c,
        Some(c) => {
            return Err(CohortError::Setting(format!(
                "region centre {c} is not a vertex (the surfaces have {n})"
            )))
        }
        None => (0..n)
            .filter(|&i| (0..3).any(|k| (p[i][k] - w[i][k]).abs() > 1e-6))
            .min_by(|&a, &b| w[a][2].total_cmp(&w[b][2]).then(a.cmp(&b)))
            .ok_or_else(|| {
                CohortError::Setting("pial and white are identical everywhere".into())
            })?,
    };
    let region: Vec<f64> = (0..n)
        .map(|i| {
            let d2: f64 = (0..3).map(|k| (w[i][k] - w[c][k]).powi(2)).sum();
            let g = (-d2 / (2.0 * s.radius * s.radius)).exp();
            if g < 0.01 {
                0.0
            } else {
                g
            }
        })
        .collect();
    std::fs::create_dir_all(&s.outdir).map_err(|e| crate::file_err(&s.outdir, e))?;
    let native = match &s.native {
        Some(nat) => Some(NativeTemplate::write(s, nat, &pial, &white)?),
        None => None,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let mut manifest = String::from("id\tpial\twhite\tlabel\teffect\n");
    let mut labels = String::from("id\tlabel\teffect\tage\n");
    let k_omega = 2.0 * std::f64::consts::PI / s.wavelength;
    for (gi, g) in s.groups.iter().enumerate() {
        for j in 0..s.per_group {
            let id = format!("{g}{:02}", j + 1);
            let e = if gi == 0 {
                (s.effect * (1.0 + s.spread * normal(&mut rng))).clamp(0.0, 0.9)
            } else {
                0.0
            };
            let waves: Vec<([f64; 3], [f64; 3], f64)> = (0..4)
                .map(|_| {
                    let a = unit(&mut rng);
                    let o = unit(&mut rng).map(|x| x * k_omega);
                    (a, o, rng.random_range(0.0..2.0 * std::f64::consts::PI))
                })
                .collect();
            let warp = |x: [f64; 3]| {
                let mut y = x;
                for (a, o, ph) in &waves {
                    let sn = (o[0] * x[0] + o[1] * x[1] + o[2] * x[2] + ph).sin();
                    for k in 0..3 {
                        y[k] += s.amplitude * a[k] * sn / 2.0;
                    }
                }
                y
            };
            let pv: Vec<[f64; 3]> = (0..n)
                .map(|i| {
                    let f = e * region[i];
                    warp([0, 1, 2].map(|k| p[i][k] + f * (w[i][k] - p[i][k])))
                })
                .collect();
            let wv: Vec<[f64; 3]> = (0..n).map(|i| warp(w[i])).collect();
            if let Some(t) = &native {
                let u = rng.random_range(t.keep.0..=t.keep.1);
                let age = rng.random_range(55.0..85.0);
                t.subject(s, &id, pv, wv, u, &mut rng)?;
                labels.push_str(&format!("{id}\t{g}\t{e:.6}\t{age:.1}\n"));
                continue;
            }
            for (suffix, v) in [("pial", pv), ("white", wv)] {
                let m = TriMesh::new(v, pial.faces().to_vec())
                    .map_err(|e| CohortError::Setting(format!("simulated {id} {suffix}: {e}")))?;
                let path = s.outdir.join(format!("{id}.{suffix}.gii"));
                spdeshape_io::write(&path, &Data::Tri(m), &WriteOptions::default())?;
            }
            manifest.push_str(&format!(
                "{id}\t{id}.pial.gii\t{id}.white.gii\t{g}\t{e:.6}\n"
            ));
        }
    }
    let mut fs = Fields::new(n, false);
    fs.insert(Field::scalar("region", region))
        .map_err(|e| CohortError::Setting(e.to_string()))?;
    spdeshape_io::write(
        &s.outdir.join("region.npy"),
        &Data::Fields(fs),
        &WriteOptions::default(),
    )?;
    let meta_path = s.outdir.join("simulate.json");
    let mut meta = serde_json::to_value(s)
        .map_err(|e| crate::file_err(&meta_path, format!("cannot encode the settings: {e}")))?;
    meta["center_vertex"] = c.into();
    crate::write_json(&meta_path, &meta)?;
    if native.is_some() {
        let lpath = s.outdir.join("labels.tsv");
        spdeshape_io::write_bytes(&lpath, labels.as_bytes())?;
        return Ok(lpath);
    }
    let mpath = s.outdir.join("manifest.tsv");
    spdeshape_io::write_bytes(&mpath, manifest.as_bytes())?;
    Ok(mpath)
}

/// The template of a native cohort: its sphere, cortex and faces.
struct NativeTemplate {
    sphere: Vec<[f64; 3]>,
    cortex: Vec<bool>,
    faces: Vec<[u32; 3]>,
    hemi: String,
    keep: (f64, f64),
}

impl NativeTemplate {
    /// Checks the sphere and writes the template folder `DIR/template`.
    fn write(
        s: &SimulateSettings,
        nat: &Native,
        pial: &TriMesh,
        white: &TriMesh,
    ) -> Result<Self, CohortError> {
        if !(0.0 < nat.keep.0 && nat.keep.0 <= nat.keep.1 && nat.keep.1 <= 1.0) {
            return Err(CohortError::Setting(format!(
                "the kept fraction of triangles must satisfy 0 < low <= high <= 1, got {:?}",
                nat.keep
            )));
        }
        if nat.hemi != "lh" && nat.hemi != "rh" {
            return Err(CohortError::Setting(format!(
                "the hemisphere must be lh or rh, got {:?}",
                nat.hemi
            )));
        }
        let sphere = spdeshape_pipeline::read_surface(&nat.sphere)?;
        if sphere.n_vertices() != pial.n_vertices() || sphere.faces() != pial.faces() {
            return Err(CohortError::File {
                path: nat.sphere.clone(),
                message: format!(
                    "the sphere must have the template pial surface's {} vertices and triangles ({} has {})",
                    pial.n_vertices(),
                    s.pial.display(),
                    sphere.n_vertices()
                ),
            });
        }
        let pair = spdeshape_meshgen::SurfacePair::new(pial, white)
            .map_err(|e| CohortError::Setting(format!("the template pair: {e}")))?;
        let cortex = pair.auto_cortex(pair.default_wall_tol());
        let dir = s.outdir.join("template");
        let h = &nat.hemi;
        for d in ["surf", "label"] {
            std::fs::create_dir_all(dir.join(d)).map_err(|e| crate::file_err(&dir.join(d), e))?;
        }
        spdeshape_io::write(
            &dir.join("surf").join(format!("{h}.sphere.reg")),
            &Data::Tri(sphere.clone()),
            &WriteOptions::default(),
        )?;
        spdeshape_io::write(
            &dir.join("surf").join(format!("{h}.white")),
            &Data::Tri(white.clone()),
            &WriteOptions::default(),
        )?;
        let cv: Vec<u32> = (0..cortex.len() as u32)
            .filter(|&i| cortex[i as usize])
            .collect();
        let cp: Vec<[f64; 3]> = cv.iter().map(|&i| white.vertices()[i as usize]).collect();
        spdeshape_io::write_label(
            &dir.join("label").join(format!("{h}.cortex.label")),
            &cv,
            &cp,
            "template",
        )?;
        Ok(NativeTemplate {
            sphere: sphere.vertices().to_vec(),
            cortex,
            faces: pial.faces().to_vec(),
            hemi: h.clone(),
            keep: nat.keep,
        })
    }

    /// Writes subject `id` from its template-vertex pial `pv` and white `wv`, re-triangulated
    /// to the fraction `u` of the faces, its kept vertices shuffled by `rng`.
    fn subject(
        &self,
        s: &SimulateSettings,
        id: &str,
        pv: Vec<[f64; 3]>,
        wv: Vec<[f64; 3]>,
        u: f64,
        rng: &mut ChaCha8Rng,
    ) -> Result<(), CohortError> {
        let err = |e: &dyn std::fmt::Display| CohortError::Setting(format!("simulated {id}: {e}"));
        let p = TriMesh::new(pv, self.faces.clone()).map_err(|e| err(&e))?;
        let w = TriMesh::new(wv, self.faces.clone()).map_err(|e| err(&e))?;
        let pair = spdeshape_meshgen::SurfacePair::new(&p, &w).map_err(|e| err(&e))?;
        let target = ((self.faces.len() as f64) * u).round() as usize;
        let (dec, cortex, _) = spdeshape_meshgen::decimate::decimate(&pair, &self.cortex, target)
            .map_err(|e| err(&e))?;
        let mut used = vec![false; dec.pial.len()];
        for f in &dec.faces {
            for &v in f {
                used[v as usize] = true;
            }
        }
        let mut kept: Vec<usize> = (0..used.len()).filter(|&i| used[i]).collect();
        // A random order of the subject's own (Fisher-Yates).
        for i in (1..kept.len()).rev() {
            let j = rng.random_range(0..=i);
            kept.swap(i, j);
        }
        let mut new = vec![u32::MAX; used.len()];
        for (k, &v) in kept.iter().enumerate() {
            new[v] = k as u32;
        }
        let faces: Vec<[u32; 3]> = dec
            .faces
            .iter()
            .map(|f| f.map(|v| new[v as usize]))
            .collect();
        let at = |x: &[[f64; 3]]| kept.iter().map(|&v| x[v]).collect::<Vec<_>>();
        let dir = s.outdir.join("subjects").join(id);
        for d in ["surf", "label"] {
            std::fs::create_dir_all(dir.join(d)).map_err(|e| crate::file_err(&dir.join(d), e))?;
        }
        let h = &self.hemi;
        for (name, x) in [
            ("pial", at(&dec.pial)),
            ("white", at(&dec.white)),
            ("sphere.reg", at(&self.sphere)),
        ] {
            let m = TriMesh::new(x, faces.clone()).map_err(|e| err(&e))?;
            spdeshape_io::write(
                &dir.join("surf").join(format!("{h}.{name}")),
                &Data::Tri(m),
                &WriteOptions::default(),
            )?;
        }
        let cv: Vec<u32> = (0..kept.len() as u32)
            .filter(|&k| cortex[kept[k as usize]])
            .collect();
        let cp: Vec<[f64; 3]> = cv.iter().map(|&k| dec.white[kept[k as usize]]).collect();
        spdeshape_io::write_label(
            &dir.join("label").join(format!("{h}.cortex.label")),
            &cv,
            &cp,
            id,
        )?;
        Ok(())
    }
}

/// The region weights `w` a simulated cohort in `dir` was thinned with (`region.npy`).
///
/// # Errors
/// An unreadable file.
pub fn read_region(dir: &Path) -> Result<Vec<f64>, CohortError> {
    let data = spdeshape_io::read(&dir.join("region.npy"), &Default::default())?.data;
    Ok(data
        .point_fields()
        .iter()
        .next()
        .map(|f| f.values.as_slice().to_vec())
        .unwrap_or_default())
}
