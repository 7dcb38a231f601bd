//! QC figures of a finished subject, read from its folder: what the meshing repaired, the
//! mesh quality, the eigen residuals and the thickness range.
use spdeshape_pipeline::SubjectOutputs;
use std::path::Path;

use serde_json::Value;

/// One subject's QC figures (`None` where a file does not say).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Qc {
    /// Tet mesh vertices.
    pub vertices: Option<u64>,
    /// Tets.
    pub tets: Option<u64>,
    /// Intersecting face pairs found before any repair.
    pub defects: Option<u64>,
    /// Repair rounds used.
    pub repair_rounds: Option<u64>,
    /// Largest distance the repair moved a vertex (mesh units, mm).
    pub max_move: Option<f64>,
    /// Smallest tet mean-ratio quality (1 regular, 0 flat).
    pub min_quality: Option<f64>,
    /// Largest relative residual of the stored eigenpairs.
    pub max_residual: Option<f64>,
    /// Smallest thickness over the cortex (mm).
    pub thickness_min: Option<f64>,
    /// Mean thickness over the cortex (mm).
    pub thickness_mean: Option<f64>,
    /// Largest thickness over the cortex (mm).
    pub thickness_max: Option<f64>,
}

impl Qc {
    /// The column names of [`Qc::cells`].
    pub const COLUMNS: [&'static str; 10] = [
        "vertices",
        "tets",
        "defects",
        "repair_rounds",
        "max_move",
        "min_quality",
        "max_residual",
        "thickness_min",
        "thickness_mean",
        "thickness_max",
    ];

    /// The figures as table cells (empty where unknown).
    pub fn cells(&self) -> Vec<String> {
        let u = |v: Option<u64>| v.map_or(String::new(), |x| x.to_string());
        let f = |v: Option<f64>| v.map_or(String::new(), |x| format!("{x:.6e}"));
        vec![
            u(self.vertices),
            u(self.tets),
            u(self.defects),
            u(self.repair_rounds),
            f(self.max_move),
            f(self.min_quality),
            f(self.max_residual),
            f(self.thickness_min),
            f(self.thickness_mean),
            f(self.thickness_max),
        ]
    }
}

fn json(path: &Path) -> Option<Value> {
    serde_json::from_slice(&std::fs::read(path).ok()?).ok()
}

/// The QC figures of the subject folder `dir` (what its `summary.json`, `gm.json` and
/// `thickness.shape.gii` hold); missing files leave their figures `None`.
pub fn subject_qc(dir: &Path) -> Qc {
    let mut q = Qc::default();
    if let Some(gm) = json(&SubjectOutputs::in_folder(dir).gm_report) {
        q.vertices = gm["vertices"].as_u64();
        q.tets = gm["tets"].as_u64();
        q.defects = gm["defects_initial"]["pairs"].as_u64();
        q.repair_rounds = gm["rounds"].as_array().map(|r| r.len() as u64);
        let mv = |k: &str| {
            gm[k]
                .as_array()
                .and_then(|a| a.get(1))
                .and_then(Value::as_f64)
        };
        q.max_move = match (mv("pial_moved"), mv("white_moved")) {
            (Some(a), Some(b)) => Some(a.max(b)),
            (a, b) => a.or(b),
        };
    }
    if let Some(sum) = json(&SubjectOutputs::in_folder(dir).summary) {
        for st in sum["stages"].as_array().into_iter().flatten() {
            match st["stage"].as_str() {
                Some("gm-mesh") => q.min_quality = st["details"]["min_quality"].as_f64(),
                Some("spectrum") => q.max_residual = st["details"]["max_residual"].as_f64(),
                _ => {}
            }
        }
    }
    if let Ok(l) = spdeshape_io::read(
        &SubjectOutputs::in_folder(dir).thickness,
        &Default::default(),
    ) {
        if let Some(f) = l.data.point_fields().get("thickness") {
            // The medial wall holds 0; NaN marks failed trajectories.
            let c: Vec<f64> = f
                .values
                .as_slice()
                .iter()
                .copied()
                .filter(|&x| x > 0.0)
                .collect();
            if !c.is_empty() {
                q.thickness_min = c.iter().copied().reduce(f64::min);
                q.thickness_max = c.iter().copied().reduce(f64::max);
                q.thickness_mean = Some(c.iter().sum::<f64>() / c.len() as f64);
            }
        }
    }
    q
}
