//! A cohort manifest from a FreeSurfer `SUBJECTS_DIR` (docs/cohorts.md): per subject and
//! hemisphere `surf/?h.pial` (or `?h.pial.T1`), `surf/?h.white`, `surf/?h.sphere.reg` and
//! `label/?h.cortex.label`, with the group label and covariate columns of a labels table.
use std::path::{Path, PathBuf};

use crate::CohortError;

/// What [`manifest_from_subjects_dir`] made.
#[derive(Clone, Debug, PartialEq)]
pub struct FsManifest {
    /// The manifest text (TSV: `id subject hemi pial white sphere mask label` and the labels
    /// table's other columns).
    pub text: String,
    /// Subjects in it.
    pub subjects: usize,
    /// Rows (subjects × hemispheres).
    pub rows: usize,
    /// Subject folders left out, with the reason (no labels row, a template such as
    /// fsaverage).
    pub left_out: Vec<(String, String)>,
}

/// The labels table: `id`, `label` and other columns, tab-separated with a header row.
struct Labels {
    columns: Vec<String>,
    /// `(id, label, other values)`.
    rows: Vec<(String, String, Vec<String>)>,
}

fn read_labels(path: &Path) -> Result<Labels, CohortError> {
    let err = |line: usize, message: String| CohortError::Manifest {
        path: path.into(),
        line,
        message,
    };
    let text = std::fs::read_to_string(path).map_err(|e| err(0, format!("cannot read it: {e}")))?;
    let mut lines = crate::manifest::table_lines(&text);
    let (hl, header) = lines.next().ok_or_else(|| {
        err(
            0,
            "is empty; it needs a header row with id and label".into(),
        )
    })?;
    let cols: Vec<String> = header.split('\t').map(|c| c.trim().to_string()).collect();
    let (Some(ci), Some(cl)) = (
        cols.iter().position(|c| c == "id"),
        cols.iter().position(|c| c == "label"),
    ) else {
        return Err(err(
            hl,
            format!(
                "the header ({}) must name the columns id and label, separated by tabs",
                cols.join(", ")
            ),
        ));
    };
    let reserved = ["subject", "hemi", "pial", "white", "sphere", "mask"];
    if let Some(c) = cols.iter().find(|c| reserved.contains(&c.as_str())) {
        return Err(err(
            hl,
            format!("the column {c} is one the manifest writes itself; rename it"),
        ));
    }
    let others: Vec<usize> = (0..cols.len()).filter(|&i| i != ci && i != cl).collect();
    let mut rows: Vec<(String, String, Vec<String>)> = Vec::new();
    for (ln, line) in lines {
        let f = crate::manifest::table_row(line, cols.len()).map_err(|m| err(ln, m))?;
        if rows.iter().any(|r| r.0 == f[ci]) {
            return Err(err(ln, format!("id {} appears twice", f[ci])));
        }
        rows.push((
            f[ci].to_string(),
            f[cl].to_string(),
            others.iter().map(|&i| f[i].to_string()).collect(),
        ));
    }
    Ok(Labels {
        columns: others.iter().map(|&i| cols[i].clone()).collect(),
        rows,
    })
}

/// The files of one subject and hemisphere, checked to exist and open.
fn subject_files(dir: &Path, id: &str, hemi: &str) -> Result<[PathBuf; 4], CohortError> {
    let surf = dir.join(id).join("surf");
    let pial = [format!("{hemi}.pial"), format!("{hemi}.pial.T1")]
        .iter()
        .map(|n| surf.join(n))
        .find(|p| p.exists())
        .unwrap_or_else(|| surf.join(format!("{hemi}.pial")));
    let files = [
        pial,
        surf.join(format!("{hemi}.white")),
        surf.join(format!("{hemi}.sphere.reg")),
        dir.join(id)
            .join("label")
            .join(format!("{hemi}.cortex.label")),
    ];
    for f in &files {
        if let Err(e) = std::fs::File::open(f) {
            return Err(CohortError::File {
                path: f.clone(),
                message: format!(
                    "subject {id}: cannot read it ({e}); FreeSurfer's recon-all writes it (the sphere by mris_register, the cortex label at the end)"
                ),
            });
        }
    }
    Ok(files)
}

/// Which hemispheres a manifest holds: one row per subject, or two (`both`: a subject's
/// rows join their features).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Hemis {
    /// The left hemisphere (`lh`).
    #[default]
    Lh,
    /// The right hemisphere (`rh`).
    Rh,
    /// Both, two rows per subject.
    Both,
}

spdeshape_names::named!(Hemis, "hemisphere choice" {
    Hemis::Lh => "lh": "Left",
    Hemis::Rh => "rh": "Right",
    Hemis::Both => "both": "Both, two rows per subject",
});

impl Hemis {
    /// The hemisphere prefixes, in row order.
    pub fn prefixes(self) -> &'static [&'static str] {
        match self {
            Hemis::Lh => &["lh"],
            Hemis::Rh => &["rh"],
            Hemis::Both => &["lh", "rh"],
        }
    }
}

/// The manifest of the subjects of the FreeSurfer folder `subjects_dir` (module docs):
/// `only` those subjects (else every folder with a labels row, or without `labels` every
/// folder with a `surf` folder but FreeSurfer's `fsaverage*` templates), one row per
/// hemisphere of `hemis` (ids `ID` for one hemisphere, `ID.lh` and `ID.rh` for two, with the
/// `subject` column `ID`). Paths are absolute.
///
/// # Errors
/// An unreadable folder or labels table, a listed subject without a labels row, a missing or
/// unreadable file (naming the subject and the file), no subject at all.
pub fn manifest_from_subjects_dir(
    subjects_dir: &Path,
    only: Option<&[String]>,
    hemis: &[&str],
    labels: Option<&Path>,
) -> Result<FsManifest, CohortError> {
    let root = std::path::absolute(subjects_dir).unwrap_or_else(|_| subjects_dir.to_path_buf());
    let labels = labels.map(read_labels).transpose()?;
    let mut folders: Vec<String> = std::fs::read_dir(&root)
        .map_err(|e| crate::file_err(&root, format!("cannot read the SUBJECTS_DIR: {e}")))?
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("surf").is_dir())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    folders.sort();
    let mut left_out = Vec::new();
    let chosen: Vec<String> = match only {
        Some(ids) => {
            for id in ids {
                if !folders.contains(id) {
                    return Err(CohortError::File {
                        path: root.join(id),
                        message: format!(
                            "subject {id} has no folder with surf/ in the SUBJECTS_DIR"
                        ),
                    });
                }
            }
            ids.to_vec()
        }
        None => folders.clone(),
    };
    let mut rows = String::new();
    let extra = labels.as_ref().map_or(Vec::new(), |l| l.columns.clone());
    let mut header = vec![
        "id", "subject", "hemi", "pial", "white", "sphere", "mask", "label",
    ];
    header.extend(extra.iter().map(String::as_str));
    rows.push_str(&header.join("\t"));
    rows.push('\n');
    let (mut n_subjects, mut n_rows) = (0, 0);
    for id in &chosen {
        let row = labels.as_ref().map(|l| l.rows.iter().find(|r| &r.0 == id));
        let (label, others) = match row {
            Some(Some(r)) => (r.1.clone(), r.2.clone()),
            Some(None) => {
                if only.is_some() {
                    return Err(CohortError::Setting(format!(
                        "subject {id} was listed but has no row in the labels table; add it or leave it out of --subjects"
                    )));
                }
                left_out.push((id.clone(), "no row in the labels table".into()));
                continue;
            }
            None if only.is_none() && id.starts_with("fsaverage") => {
                left_out.push((id.clone(), "a FreeSurfer template, not a subject".into()));
                continue;
            }
            None => (String::new(), Vec::new()),
        };
        if !crate::manifest::valid_id(id) {
            return Err(CohortError::Setting(format!(
                "subject folder {id:?} cannot be a cohort id (letters, digits, '-', '_' and '.', not starting with '.'); rename it or leave it out with --subjects"
            )));
        }
        for hemi in hemis {
            let [pial, white, sphere, mask] = subject_files(&root, id, hemi)?;
            let rid = if hemis.len() > 1 {
                format!("{id}.{hemi}")
            } else {
                id.clone()
            };
            let mut cells: Vec<String> = vec![
                rid,
                id.clone(),
                hemi.to_string(),
                pial.display().to_string(),
                white.display().to_string(),
                sphere.display().to_string(),
                mask.display().to_string(),
                label.clone(),
            ];
            cells.extend(others.iter().cloned());
            rows.push_str(&cells.join("\t"));
            rows.push('\n');
            n_rows += 1;
        }
        n_subjects += 1;
    }
    if n_subjects == 0 {
        return Err(CohortError::Setting(format!(
            "no subject of {} made it into the manifest ({} folders left out); check the labels table's id column",
            root.display(),
            left_out.len()
        )));
    }
    Ok(FsManifest {
        text: rows,
        subjects: n_subjects,
        rows: n_rows,
        left_out,
    })
}
