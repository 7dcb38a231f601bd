//! Per-subject feature vectors from a subject folder (docs/cohorts.md, docs/math.md §11.2).
//!
//! * `thfs`: the tHFS vector form (`thfs.vector.npy`, 2 principal axes × 25 steps); the
//!   classification recipe codes it by the grouped tHFS, fitted inside the training folds.
//! * `siwks`: `siwks.npy` at the subject's first `N` landmarks (`landmarks.tsv`), an `N by E`
//!   matrix, made one vector by [`shape_feature`] (`pca_axes` by default).
//! * `wks`, `sihks`: computed from the stored spectrum at the first `N` landmarks (WKS with 100
//!   energies and SIHKS with its defaults, docs/math.md §4), then as `siwks`.
//! * `thickness`: `thickness.shape.gii` on the input surface, resampled onto a template
//!   through each subject's registered sphere ([`crate::template`]), or paired by index when
//!   every subject has the same triangulation: all cortex vertices, or `N` template vertices
//!   chosen by farthest-point sampling on the template surface (see [`template_vertices`]).
//!   These are made by [`crate::feature_tables`], which sees all subjects at once.
//! * `field`: the same for any per-vertex file the subject folders hold (curvature, a
//!   thickness of another method, ...).
use spdeshape_names::Named;
use spdeshape_pipeline::SubjectOutputs;
use std::path::Path;

use faer::Mat;
use spdeshape_descriptors::{sihks, wks, SihksParams, WksParams};
use spdeshape_io::ReadOptions;
use spdeshape_learn::{shape_feature, Mode};
use spdeshape_spectrum::Spectrum;

use crate::CohortError;

/// Which per-subject feature.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum FeatureKind {
    /// The tHFS vector form (grouped tHFS in the recipe).
    Thfs,
    /// Thickness per input vertex, resampled onto the template through each subject's
    /// sphere (or paired by index for subjects sharing one triangulation).
    Thickness,
    /// Any per-vertex file of the subject folders (named by `ClassifySettings::field`) on the
    /// template, like thickness.
    Field,
    /// Mean thickness per region of an annotation (`--annot lh.aparc.annot`), on the
    /// template: FreeSurfer's aparcstats baseline.
    Regions,
    /// SIWKS at landmarks.
    Siwks,
    /// WKS at landmarks.
    Wks,
    /// SIHKS at landmarks.
    Sihks,
}

spdeshape_names::named!(FeatureKind, "feature kind" {
    FeatureKind::Thfs => "thfs": "The tHFS vector form, coded by the grouped tHFS",
    FeatureKind::Thickness => "thickness": "Thickness per input vertex, on the --template's vertices (or paired by index when every subject has one shared triangulation)",
    FeatureKind::Field => "field": "The per-vertex file named by --field, on the template like thickness",
    FeatureKind::Regions => "regions": "Mean thickness per region of --annot on the template (FreeSurfer's aparcstats)",
    FeatureKind::Siwks => "siwks": "SIWKS at the landmarks",
    FeatureKind::Wks => "wks": "WKS at the landmarks",
    FeatureKind::Sihks => "sihks": "SIHKS at the landmarks",
});

impl FeatureKind {
    /// Whether the feature is sampled at the subject's own landmarks.
    pub fn uses_landmarks(self) -> bool {
        matches!(
            self,
            FeatureKind::Siwks | FeatureKind::Wks | FeatureKind::Sihks
        )
    }
}

pub(crate) fn read_matrix(path: &Path) -> Result<Mat<f64>, CohortError> {
    let data = spdeshape_io::read(path, &ReadOptions::default())?.data;
    let f = data
        .point_fields()
        .iter()
        .next()
        .ok_or_else(|| CohortError::File {
            path: path.into(),
            message: "holds no values".into(),
        })?;
    let (n, d) = (f.values.rows(), f.values.dim());
    let v = f.values.as_slice();
    Ok(Mat::from_fn(n, d, |i, j| v[i * d + j]))
}

/// The subject's landmark vertices, in selection order (`landmarks.tsv`).
///
/// # Errors
/// An unreadable file, one without a `vertex` column, or a value that is not a vertex
/// index (each is checked against the subject's rows where they are used).
pub fn read_landmarks(dir: &Path) -> Result<Vec<usize>, CohortError> {
    Ok(spdeshape_pipeline::read_selection(
        &SubjectOutputs::in_folder(dir).landmarks,
        usize::MAX,
    )?)
}

/// The first column of the per-vertex file `name` (any fields format) in `dir`.
///
/// # Errors
/// An unreadable file.
pub fn read_field(dir: &Path, name: &str) -> Result<Vec<f64>, CohortError> {
    let m = read_matrix(&dir.join(name))?;
    Ok((0..m.nrows()).map(|i| m[(i, 0)]).collect())
}

/// The first `n` of the landmarks `lm`, or all `rows` vertices for `n = 0` (the "Global"
/// baseline).
fn first(dir: &Path, lm: &[usize], n: usize, rows: usize) -> Result<Vec<usize>, CohortError> {
    if n == 0 {
        return Ok((0..rows).collect());
    }
    if lm.len() < n {
        return Err(CohortError::Setting(format!(
            "{} holds {} landmarks but {n} were asked for; ask for at most {} or rerun the subjects with more (`subject --landmarks`)",
            SubjectOutputs::in_folder(dir).landmarks.display(),
            lm.len(),
            lm.len()
        )));
    }
    Ok(lm[..n].to_vec())
}

/// The feature vectors of the subject folder `dir`, one per landmark count in `counts`, from
/// one read of its files, for the features of one subject alone (`thfs` and the landmark
/// features; a count is `N` landmarks, 0 all vertices, the "Global" baseline). Per-vertex
/// features need every subject at once: [`crate::feature_tables`].
///
/// # Errors
/// Missing or unreadable files, too few landmarks, a landmark outside the mesh, a
/// per-vertex kind.
pub fn subject_features(
    dir: &Path,
    kind: FeatureKind,
    counts: &[usize],
    mode: Mode,
) -> Result<Vec<Vec<f64>>, CohortError> {
    let lm = if kind.uses_landmarks() && counts.iter().any(|&n| n > 0) {
        read_landmarks(dir)?
    } else {
        Vec::new()
    };
    match kind {
        FeatureKind::Thfs => {
            let m = read_matrix(&SubjectOutputs::in_folder(dir).thfs_vector)?;
            let v: Vec<f64> = (0..m.nrows())
                .flat_map(|i| (0..m.ncols()).map(move |j| (i, j)))
                .map(|(i, j)| m[(i, j)])
                .collect();
            Ok(counts.iter().map(|_| v.clone()).collect())
        }
        FeatureKind::Thickness | FeatureKind::Field | FeatureKind::Regions => Err(CohortError::Setting(format!(
            "{} is a per-vertex feature: it needs every subject at once, on a template (feature_tables)",
            kind.name()
        ))),
        FeatureKind::Siwks | FeatureKind::Wks | FeatureKind::Sihks => {
            // The descriptor once, on every vertex a count needs: all of them if one count
            // is 0, else the longest landmark prefix; each count then takes its rows.
            let all = counts.contains(&0);
            let longest = counts.iter().copied().max().unwrap_or(0);
            let d = if all {
                descriptor_rows(dir, kind, None)?
            } else {
                // `first` with a count above 0 does not look at the row count.
                descriptor_rows(dir, kind, Some(&first(dir, &lm, longest, 0)?))?
            };
            let nv = d.nrows();
            counts
                .iter()
                .map(|&n| {
                    let r: Vec<usize> = match (n, all) {
                        (0, _) => (0..d.nrows()).collect(),
                        // Rows of `d` are vertices when all were computed, else the prefix.
                        (n, true) => first(dir, &lm, n, nv)?,
                        (n, false) => (0..n).collect(),
                    };
                    let m = Mat::from_fn(r.len(), d.ncols(), |i, j| d[(r[i], j)]);
                    Ok(shape_feature(m.as_ref(), mode)?)
                })
                .collect()
        }
    }
}

/// The descriptor `kind` (`siwks` from `siwks.npy`; `wks` with 100 energies or `sihks`
/// with its defaults from the stored spectrum, docs/math.md §4) of the subject folder `dir`
/// at the gray-matter mesh vertices `rows` (all with `None`): `rows.len() by E`.
///
/// # Errors
/// Missing or unreadable files, a row outside the mesh, a kind that is no descriptor.
pub fn descriptor_rows(
    dir: &Path,
    kind: FeatureKind,
    rows: Option<&[usize]>,
) -> Result<Mat<f64>, CohortError> {
    let at = |m: &Mat<f64>, what: &Path| -> Result<Mat<f64>, CohortError> {
        let Some(rows) = rows else {
            return Ok(m.to_owned());
        };
        if let Some(&bad) = rows.iter().find(|&&r| r >= m.nrows()) {
            return Err(CohortError::File {
                path: what.into(),
                message: format!("vertex {bad} is outside its {} rows; was the subject recomputed without its landmarks?", m.nrows()),
            });
        }
        Ok(Mat::from_fn(rows.len(), m.ncols(), |i, j| m[(rows[i], j)]))
    };
    match kind {
        FeatureKind::Siwks => {
            let p = SubjectOutputs::in_folder(dir).siwks;
            let m = read_matrix(&p)?;
            match rows {
                None => Ok(m),
                Some(_) => at(&m, &p),
            }
        }
        FeatureKind::Wks | FeatureKind::Sihks => {
            let base = SubjectOutputs::in_folder(dir).spectrum;
            let (spec, _) = spdeshape_spectrum::read_spectrum(&base, None)
                .map_err(|e| CohortError::Setting(e.to_string()))?;
            let sub = match rows {
                None => spec,
                Some(_) => Spectrum {
                    vectors: at(&spec.vectors, &base)?,
                    values: spec.values,
                },
            };
            let d = if kind == FeatureKind::Wks {
                wks(
                    &sub,
                    &WksParams {
                        n_energies: 100,
                        ..Default::default()
                    },
                )
            } else {
                sihks(&sub, &SihksParams::default())
            }
            .map_err(|e| CohortError::Setting(format!("{}: {e}", base.display())))?;
            Ok(d.values)
        }
        other => Err(CohortError::Setting(format!(
            "{} is not a descriptor",
            other.name()
        ))),
    }
}

/// `n` template vertices by farthest-point sampling on `points` restricted to `cortex`
/// (Euclidean; the first is the cortex vertex farthest from the cortex centroid, ties to the
/// lowest index). Deterministic and label-free, so choosing them before cross-validation
/// leaks nothing.
pub fn template_vertices(points: &[[f64; 3]], cortex: &[bool], n: usize) -> Vec<usize> {
    let idx: Vec<usize> = (0..points.len()).filter(|&i| cortex[i]).collect();
    if idx.is_empty() || n == 0 {
        return Vec::new();
    }
    let c = idx.iter().fold([0.0; 3], |a, &i| {
        [
            a[0] + points[i][0],
            a[1] + points[i][1],
            a[2] + points[i][2],
        ]
    });
    let c = c.map(|x| x / idx.len() as f64);
    let d2 = |a: &[f64; 3], b: &[f64; 3]| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>();
    let argmax = |dist: &[f64]| {
        let mut best = 0;
        for k in 1..dist.len() {
            if dist[k] > dist[best] {
                best = k;
            }
        }
        best
    };
    let mut dist: Vec<f64> = idx.iter().map(|&i| d2(&points[i], &c)).collect();
    let mut out = Vec::with_capacity(n.min(idx.len()));
    let mut k = argmax(&dist);
    dist.iter_mut().for_each(|d| *d = f64::INFINITY);
    while out.len() < n.min(idx.len()) {
        out.push(idx[k]);
        for (j, &i) in idx.iter().enumerate() {
            dist[j] = dist[j].min(d2(&points[i], &points[idx[k]]));
        }
        k = argmax(&dist);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn farthest_points_on_a_segment_halve_the_gaps() {
        let pts: Vec<[f64; 3]> = (0..=8).map(|i| [i as f64, 0.0, 0.0]).collect();
        let all = vec![true; 9];
        // Centroid 4: both ends tie, the lowest index (0) first; then 8, then 4, then 2, 6.
        assert_eq!(template_vertices(&pts, &all, 5), [0, 8, 4, 2, 6]);
        let mut some = all.clone();
        some[0] = false;
        assert_eq!(template_vertices(&pts, &some, 2), [1, 8]);
        assert_eq!(template_vertices(&pts, &all, 20).len(), 9);
    }
}
