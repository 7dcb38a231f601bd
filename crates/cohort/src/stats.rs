//! Where do the groups differ: vertex-wise GLM with permutation inference on the template
//! (docs/cohorts.md "Where do the groups differ?", docs/math.md §15). The features come as in
//! [`crate::feature_tables`] (per-vertex thickness or a field, resampled onto the template
//! through each subject's sphere and smoothed), the statistics from `spdeshape-stats`.
use spdeshape_names::Named;
use std::path::{Path, PathBuf};

use faer::Mat;
use spdeshape_stats::{permutation_inference, Design, Graph, Inference, InferenceSettings};

use crate::classify::{
    covariate_matrix, hemispheres, vertex_table, ClassifySettings, TemplateSource,
};
use crate::features::FeatureKind;
use crate::{CohortError, Resample};
use spdeshape_pipeline::report::escape;

/// Settings of [`group_stats`]. [`StatsSettings::new`] gives the documented defaults.
#[derive(Clone, Debug)]
pub struct StatsSettings {
    /// `thickness` or `field`.
    pub feature: FeatureKind,
    /// The per-vertex file of [`FeatureKind::Field`].
    pub field: Option<String>,
    /// For a descriptor feature (`siwks`, `wks`, `sihks`), which of its columns (energies
    /// or frequencies, 0-based) is mapped at every template vertex (0).
    pub column: usize,
    /// The two groups: the contrast is the first minus the second.
    pub groups: Vec<String>,
    /// Manifest columns in the model (numeric as they are, others one-hot).
    pub covariates: Vec<String>,
    /// The template (as `cohort classify --template`); `None` for subjects sharing one
    /// triangulation.
    pub template: Option<TemplateSource>,
    /// Resampling onto the template.
    pub resample: Resample,
    /// Smoothing FWHM in mm on the template (0).
    pub fwhm: f64,
    /// A manifest column whose values are exchangeability blocks (permutations stay inside
    /// them), e.g. `site`.
    pub blocks: Option<String>,
    /// Permutations, TFCE and clusters.
    pub inference: InferenceSettings,
    /// An annotation on the template for the region of each cluster's peak (as
    /// `ClassifySettings::annot`).
    pub annot: Option<PathBuf>,
}

impl StatsSettings {
    /// The defaults for a feature and two groups.
    pub fn new(feature: FeatureKind, groups: Vec<String>) -> Self {
        StatsSettings {
            feature,
            field: None,
            column: 0,
            groups,
            covariates: Vec::new(),
            template: None,
            resample: Resample::Barycentric,
            fwhm: 0.0,
            blocks: None,
            inference: InferenceSettings::default(),
            annot: None,
        }
    }
}

/// One hemisphere's share of the result.
#[derive(Clone, Debug)]
pub struct HemiMaps {
    /// `lh` or `rh`.
    pub hemi: String,
    /// Template vertices.
    pub vertices: usize,
    /// Offset of its vertices in the joint numbering of [`StatsResult::inference`].
    pub offset: usize,
    /// The surface the maps are drawn on (the template surface, or the first subject's pial
    /// surface for a shared triangulation): positions and triangles.
    pub points: Vec<spdeshape_mesh::Point>,
    /// Its triangles.
    pub faces: Vec<[u32; 3]>,
}

/// What [`group_stats`] found.
#[derive(Clone, Debug)]
pub struct StatsResult {
    /// The joint analysis of all hemispheres (maps on the template vertices, lh then rh).
    pub inference: Inference,
    /// The hemispheres, in order.
    pub hemis: Vec<HemiMaps>,
    /// Subjects per group.
    pub group_sizes: (usize, usize),
    /// The design's column names.
    pub columns: Vec<String>,
    /// How vertices were put in correspondence.
    pub pairing: String,
    /// Vertices in the analysis (cortex, finite in every subject).
    pub analysed: usize,
    /// Subjects left out, with the reason.
    pub excluded: Vec<(String, String)>,
}

/// The vertex-wise GLM of `s.feature` between `s.groups` over the finished subjects of the
/// cohort folder `dir`, with permutation inference (module docs); `progress` hears the
/// permutations done. Both hemispheres, when the cohort has them, are one analysis (the FWE
/// correction is over all vertices).
///
/// # Errors
/// Not exactly two groups, fewer than 2 subjects in a group, a design of deficient rank, and
/// the errors of [`crate::feature_tables`] for reading the features.
pub fn group_stats(
    dir: &Path,
    s: &StatsSettings,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<StatsResult, CohortError> {
    if s.groups.len() != 2 {
        return Err(CohortError::Setting(format!(
            "cohort stats compares two groups (got {:?}); name the first (the contrast's positive side) first, e.g. AD,CU",
            s.groups
        )));
    }
    let name = match (s.feature, s.field.as_deref()) {
        (FeatureKind::Thickness, _) => spdeshape_pipeline::layout::THICKNESS.to_string(),
        (FeatureKind::Field, Some(f)) => f.to_string(),
        (FeatureKind::Field, None) => {
            return Err(CohortError::Setting(
                "the field feature needs the name of a per-vertex file in the subject folders (--field)".into(),
            ))
        }
        (k, _) if k.uses_landmarks() => String::new(),
        (k, _) => {
            return Err(CohortError::Setting(format!(
                "cohort stats maps per-vertex features (thickness, field, siwks, wks, sihks), not {}",
                k.name()
            )))
        }
    };
    let (summary, samples, excluded) =
        crate::classify::finished_samples(dir, &s.groups, "cohort stats")?;
    let mut cs = ClassifySettings::new(vec![s.feature], s.groups.clone());
    cs.template = s.template.clone();
    cs.resample = s.resample;
    cs.fwhm = s.fwhm;
    cs.field = s.field.clone();
    let (cov, cov_names) = covariate_matrix(&samples, &s.covariates)?;
    let first: Vec<bool> = samples.iter().map(|m| m.group == 0).collect();
    let design = Design::new(&first, cov.as_ref(), &cov_names)
        .map_err(|e| CohortError::Setting(e.to_string()))?;
    let blocks: Option<Vec<usize>> = match &s.blocks {
        None => None,
        Some(col) => {
            let mut labels: Vec<String> = Vec::new();
            let mut ids = Vec::new();
            for m in &samples {
                let v = m
                    .extra
                    .iter()
                    .find(|(k, _)| k == col)
                    .map(|(_, v)| v.clone())
                    .filter(|v| !v.is_empty())
                    .ok_or_else(|| {
                        CohortError::Setting(format!(
                            "subject {} has no value in the manifest column {col:?} named by --blocks",
                            m.subject
                        ))
                    })?;
                let id = match labels.iter().position(|l| *l == v) {
                    Some(i) => i,
                    None => {
                        labels.push(v);
                        labels.len() - 1
                    }
                };
                ids.push(id);
            }
            Some(ids)
        }
    };
    // Every hemisphere on its template, joined into one surface.
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); samples.len()];
    let (mut points, mut faces, mut live) = (Vec::new(), Vec::new(), Vec::new());
    let mut hemis = Vec::new();
    for hemi in hemispheres(&samples) {
        let vt = if s.feature.uses_landmarks() {
            crate::classify::descriptor_vertex_table(
                dir, &summary, &samples, &hemi, s.feature, s.column, &cs,
            )?
        } else {
            vertex_table(dir, &summary, &samples, &hemi, &name, &cs)?
        };
        let offset = points.len();
        for (acc, v) in values.iter_mut().zip(&vt.values) {
            acc.extend_from_slice(v);
        }
        faces.extend(vt.faces.iter().map(|f| f.map(|v| v + offset as u32)));
        live.extend(
            (0..vt.points.len())
                .map(|i| vt.cortex[i] && vt.values.iter().all(|v| v[i].is_finite())),
        );
        points.extend_from_slice(&vt.points);
        hemis.push(HemiMaps {
            hemi: hemi.clone(),
            vertices: vt.points.len(),
            offset,
            points: vt.points.clone(),
            faces: vt.faces.clone(),
        });
    }
    let graph =
        Graph::new(&points, &faces, &live).map_err(|e| CohortError::Setting(e.to_string()))?;
    let y = Mat::<f64>::from_fn(samples.len(), points.len(), |i, v| values[i][v]);
    let inference = permutation_inference(
        &design,
        y.as_ref(),
        &graph,
        blocks.as_deref(),
        &s.inference,
        progress,
    )
    .map_err(|e| CohortError::Setting(e.to_string()))?;
    Ok(StatsResult {
        inference,
        hemis,
        group_sizes: design.group_sizes,
        columns: design.names.clone(),
        pairing: crate::classify::pairing_of(&cs),
        analysed: live.iter().filter(|&&l| l).count(),
        excluded,
    })
}

/// What [`write_stats`] wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct Written {
    /// The files, maps first.
    pub files: Vec<PathBuf>,
    /// What went wrong without failing (the cohort page that could not be redrawn).
    pub warnings: Vec<String>,
}

/// Writes the maps of `r` as `BASE.MAP.shape.gii` (one hemisphere) or
/// `BASE.HEMI.MAP.shape.gii` (two), each with its `.settings.json` saying what it holds,
/// `BASE.clusters.tsv`, `BASE.json` and `BASE.png` ([`stats_picture`]); all renamed into
/// place together. With `cohort`, the cohort folder's `report.html` gains the picture and the
/// cluster table (a page that cannot be redrawn is a warning). Returns the paths.
///
/// # Errors
/// Write errors, an annotation of another size than the template.
pub fn write_stats(
    base: &Path,
    s: &StatsSettings,
    r: &StatsResult,
    cohort: Option<&Path>,
) -> Result<Written, CohortError> {
    let mut warnings = Vec::new();
    let inf = &r.inference;
    let maps: [(&str, &Vec<f64>, &str); 6] = [
        (
            "t",
            &inf.maps.t,
            "t of the group contrast (first group minus second), GLM at every vertex",
        ),
        ("p", &inf.maps.p, "two-sided parametric p of t"),
        (
            "p_fwe",
            &inf.p_fwe,
            "FWE-corrected p of |t| by the permutation distribution of the maximum |t|",
        ),
        ("tfce", &inf.tfce, "signed TFCE of t"),
        (
            "tfce_p_fwe",
            &inf.tfce_p_fwe,
            "FWE-corrected p of |TFCE| by the permutation distribution of the maximum |TFCE|",
        ),
        ("d", &inf.maps.d, "Cohen's d: t sqrt(1/n1 + 1/n2)"),
    ];
    let with = |b: &Path, ext: &str| -> PathBuf {
        let mut s = b.as_os_str().to_owned();
        s.push(format!(".{ext}"));
        PathBuf::from(s)
    };
    let mut files: Vec<(PathBuf, Vec<u8>)> = Vec::new();
    for h in &r.hemis {
        let prefix = if r.hemis.len() > 1 {
            with(base, &h.hemi)
        } else {
            base.to_path_buf()
        };
        for (name, vals, what) in &maps {
            let path = with(&prefix, &format!("{name}.shape.gii"));
            let part = vals[h.offset..h.offset + h.vertices].to_vec();
            let mut fs = spdeshape_mesh::Fields::new(part.len(), true);
            fs.insert(spdeshape_mesh::Field::scalar(*name, part))
                .map_err(|e| CohortError::Setting(e.to_string()))?;
            files.extend(spdeshape_io::files_of(
                &path,
                &spdeshape_io::Data::Fields(fs),
                &Default::default(),
            )?);
            let side = serde_json::json!({
                "made_by": "spdeshape cohort stats",
                "spdeshape:map": name, "spdeshape:holds": what,
                "spdeshape:medial_wall": "NaN (and vertices NaN in any subject)",
                "spdeshape:vertices": r.pairing, "spdeshape:hemi": h.hemi,
                "spdeshape:groups": s.groups, "spdeshape:covariates": s.covariates,
                "spdeshape:permutations": inf.permutations,
            });
            files.push((
                spdeshape_pipeline::sidecar::path_of(&path),
                serde_json::to_vec_pretty(&side).map_err(|e| crate::file_err(&path, e))?,
            ));
        }
    }
    let annots = match &s.annot {
        Some(a) => Some(
            r.hemis
                .iter()
                .map(|h| crate::classify::annot_for(Some(a), &h.hemi, h.vertices, r.hemis.len()))
                .collect::<Result<Vec<_>, _>>()?,
        ),
        None => None,
    };
    let mut tsv = String::from(
        "cluster\tsign\themi\tpeak_vertex\tpeak_t\tsize_vertices\tarea_mm2\tmass\tp_fwe",
    );
    tsv.push_str(if annots.is_some() { "\tregion\n" } else { "\n" });
    for (i, c) in inf.clusters.iter().enumerate() {
        let (hi, h) = r
            .hemis
            .iter()
            .enumerate()
            .rev()
            .find(|(_, h)| c.peak as usize >= h.offset)
            .expect("a hemisphere");
        tsv.push_str(&format!(
            "{}\t{}\t{}\t{}\t{:.6}\t{}\t{:.4}\t{:.6}\t{:.6}",
            i + 1,
            if c.sign > 0 { "+" } else { "-" },
            h.hemi,
            c.peak as usize - h.offset,
            c.peak_t,
            c.size,
            c.area,
            c.mass,
            c.p_fwe
        ));
        if let Some(a) = &annots {
            let l = a[hi].labels[c.peak as usize - h.offset];
            tsv.push('\t');
            tsv.push_str(if l >= 0 {
                a[hi].names[l as usize].as_str()
            } else {
                "none"
            });
        }
        tsv.push('\n');
    }
    files.push((with(base, "clusters.tsv"), tsv.clone().into_bytes()));
    let json = serde_json::json!({
        "feature": s.feature.name(), "field": s.field, "column": s.column, "groups": s.groups, "annot": s.annot,
        "group_sizes": [r.group_sizes.0, r.group_sizes.1],
        "design_columns": r.columns, "covariates": s.covariates, "blocks": s.blocks,
        "contrast": "the group column (1 for the first group): first group minus second",
        "model": "GLM at every vertex: feature ~ intercept + covariates + group; t, two-sided parametric p, Cohen's d",
        "permutation_scheme": "Freedman-Lane (Winkler et al. 2014): reduced-model residuals permuted, refitted against the full model",
        "df": inf.maps.df, "vertices_analysed": r.analysed,
        "correspondence": r.pairing, "fwhm": s.fwhm, "resample": s.resample.name(),
        "settings": s.inference, "tfce_dh": inf.tfce_dh, "cluster_forming_t": inf.cluster_t,
        "cluster_mass": "sum of |t| over the cluster's vertices",
        "permutations": inf.permutations, "exhaustive": inf.exhaustive, "distinct_permutations": inf.distinct,
        "clusters": inf.clusters, "excluded": r.excluded,
        "hemispheres": r.hemis.iter().map(|h| serde_json::json!({"hemi": h.hemi, "vertices": h.vertices})).collect::<Vec<_>>(),
        "maxima_columns": ["max |t|", "max |TFCE|", "max cluster mass"],
        "maxima": inf.maxima,
    });
    files.push((
        with(base, "json"),
        serde_json::to_vec_pretty(&json).map_err(|e| crate::file_err(base, e))?,
    ));
    let png = stats_picture(r)?;
    files.push((with(base, "png"), png.clone()));
    spdeshape_io::write_all(&files)?;
    if let Some(dir) = cohort {
        let mut h = format!(
            "<h2>Where the groups differ: {} minus {}</h2>\n<p>{} at {} vertices, {} + {} subjects, covariates [{}], {} permutations{} (Freedman-Lane); maps in <code>{}.*</code>.</p>\n<img alt=\"t where FWE p < 0.05\" src=\"data:image/png;base64,{}\">\n",
            escape(&s.groups[0]),
            escape(&s.groups[1]),
            escape(s.feature.name()),
            r.analysed,
            r.group_sizes.0,
            r.group_sizes.1,
            escape(&s.covariates.join(", ")),
            inf.permutations,
            if inf.exhaustive { " (all distinct ones)" } else { "" },
            escape(&base.display().to_string()),
            base64_encode(&png)
        );
        h.push_str("<table><tr><th>cluster</th><th>sign</th><th>hemi</th><th>peak vertex</th><th>peak t</th><th>vertices</th><th>mm²</th><th>mass</th><th>FWE p</th>");
        if annots.is_some() {
            h.push_str("<th>region</th>");
        }
        h.push_str("</tr>\n");
        for line in tsv.lines().skip(1) {
            h.push_str("<tr>");
            for c in line.split('\t') {
                h.push_str(&format!("<td>{}</td>", escape(c)));
            }
            h.push_str("</tr>\n");
        }
        h.push_str("</table>\n");
        // The page is a view: a failure to draw it is a warning (docs/cohorts.md).
        if let Err(e) = crate::report::keep_section(dir, "stats", &h)
            .and_then(|_| crate::report::refresh(dir, None))
        {
            warnings.push(format!("report.html was not updated: {e}"));
        }
    }
    Ok(Written {
        files: files.into_iter().map(|f| f.0).collect(),
        warnings,
    })
}

/// The picture of `r`: per hemisphere its lateral and medial views of t where the FWE p of
/// the maximum |t| is below 0.05 (grey elsewhere), on a diverging colour map symmetric about
/// 0; hemispheres one under the other. PNG bytes.
///
/// # Errors
/// A rendering error.
pub fn stats_picture(r: &StatsResult) -> Result<Vec<u8>, CohortError> {
    let inf = &r.inference;
    let (w, h) = (800u32, 600u32);
    let sig: Vec<f64> = inf
        .maps
        .t
        .iter()
        .zip(&inf.p_fwe)
        .map(|(&t, &p)| if p < 0.05 { t } else { f64::NAN })
        .collect();
    let max = sig
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let mut rgb = vec![255u8; (2 * w * h * r.hemis.len() as u32 * 3) as usize];
    let err = |e: spdeshape_render::RenderError| CohortError::Setting(format!("the picture: {e}"));
    for (k, hm) in r.hemis.iter().enumerate() {
        let values = sig[hm.offset..hm.offset + hm.vertices].to_vec();
        let any = values.iter().any(|x| x.is_finite());
        let scene = spdeshape_render::Scene {
            vertices: hm.points.clone(),
            triangles: hm.faces.clone(),
            values: if any { values } else { Vec::new() },
            cut: None,
            section_start: 0,
        };
        for (j, view) in [
            spdeshape_render::View::Named(spdeshape_render::ViewName::Lateral),
            spdeshape_render::View::Named(spdeshape_render::ViewName::Medial),
        ]
        .into_iter()
        .enumerate()
        {
            let settings = spdeshape_render::RenderSettings {
                width: w,
                height: h,
                view: Some(view),
                colormap: spdeshape_render::Colormap::Coolwarm,
                range: any.then_some((-max, max)),
                field_name: Some(format!("{} t, FWE p < 0.05", hm.hemi)),
                ..Default::default()
            };
            let f = spdeshape_render::render(&scene, &settings)
                .map_err(err)?
                .frame;
            // Tile (row k, column j) of a 2-wide grid.
            for y in 0..h as usize {
                let src = &f.rgb[y * w as usize * 3..(y + 1) * w as usize * 3];
                let row = k * h as usize + y;
                let start = (row * 2 * w as usize + j * w as usize) * 3;
                rgb[start..start + w as usize * 3].copy_from_slice(src);
            }
        }
    }
    let frame = spdeshape_render::Frame {
        width: 2 * w,
        height: h * r.hemis.len() as u32,
        rgb,
        depth: Vec::new(),
        value: Vec::new(),
    };
    spdeshape_render::encode_png(&frame).map_err(err)
}

/// Standard base64 with padding (for the picture inside the report page).
fn base64_encode(bytes: &[u8]) -> String {
    use base64::Engine;
    base64::engine::general_purpose::STANDARD.encode(bytes)
}
