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
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let mut manifest = String::from("id\tpial\twhite\tlabel\teffect\n");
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
    let mut meta = serde_json::to_value(s).unwrap_or_default();
    meta["center_vertex"] = c.into();
    crate::write_atomic(
        &s.outdir.join("simulate.json"),
        &serde_json::to_vec_pretty(&meta).unwrap_or_default(),
    )?;
    let mpath = s.outdir.join("manifest.tsv");
    crate::write_atomic(&mpath, manifest.as_bytes())?;
    Ok(mpath)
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
