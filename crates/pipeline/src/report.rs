//! `report.html` of a subject folder: the stage table, the warnings, and pictures of the
//! gray-matter mesh (the heat field on a cutting plane), the thickness on the pial surface,
//! the tHFS curves, the landmarks and their AC curve. Every picture is a PNG embedded in
//! the page, so the file stands alone.
use std::path::Path;

use base64::Engine;
use spdeshape_io::{Data, ReadOptions};
use spdeshape_landmarks::saliency::{ac_curve, ac_reference, ac_score};
use spdeshape_mesh::{FieldValues, Fields, TetMesh, TriMesh};
use spdeshape_render::{render, Frame, Plane, RenderSettings, Scene, View, ViewName};

use crate::layout::{SubjectOutputs, Summary};
use crate::PipelineError;

const W: u32 = 800;
const H: u32 = 600;

fn perr(what: &str, e: impl std::fmt::Display) -> PipelineError {
    PipelineError::Setting(format!("report: {what}: {e}"))
}

/// `text` with the HTML specials escaped.
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A PNG as an `<img>` with a caption.
pub fn figure(frame: &Frame, caption: &str) -> Result<String, PipelineError> {
    let png = spdeshape_render::encode_png(frame).map_err(|e| perr(caption, e))?;
    Ok(format!(
        "<figure><img alt=\"{c}\" src=\"data:image/png;base64,{}\"><figcaption>{c}</figcaption></figure>\n",
        base64::engine::general_purpose::STANDARD.encode(png),
        c = escape(caption)
    ))
}

/// A scalar point field's values (borrowed: the meshes here are large).
fn field<'a>(fields: &'a Fields, name: &str) -> Option<&'a [f64]> {
    match &fields.get(name)?.values {
        FieldValues::Scalar(v) => Some(v),
        FieldValues::Vector { .. } => None,
    }
}

fn read(path: &Path) -> Result<Data, PipelineError> {
    Ok(spdeshape_io::read(path, &ReadOptions::default())?.data)
}

fn pictures(
    summary: &Summary,
    out: &SubjectOutputs,
    html: &mut String,
) -> Result<(), PipelineError> {
    let settings = |name: &str, units: Option<&str>, view: Option<View>| RenderSettings {
        width: W,
        height: H,
        view,
        field_name: Some(name.to_string()),
        units: units.map(str::to_string),
        ..RenderSettings::default()
    };
    let draw =
        |scene: &Scene, s: &RenderSettings, caption: &str| -> Result<String, PipelineError> {
            let r = render(scene, s).map_err(|e| perr(caption, e))?;
            figure(&r.frame, caption)
        };
    // The gray-matter mesh: the heat field on the plane halfway along y.
    let Data::Tet(gm) = read(&out.thickness_mesh)? else {
        return Err(perr("thickness.vtu", "not a tet mesh"));
    };
    let heat =
        field(gm.point_fields(), "heat").ok_or_else(|| perr("thickness.vtu", "no heat field"))?;
    let (lo, hi) = gm
        .vertices()
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| {
            (a.0.min(p[1]), a.1.max(p[1]))
        });
    let plane = Plane {
        point: [0.0, 0.5 * (lo + hi), 0.0],
        normal: [0.0, 1.0, 0.0],
    };
    html.push_str("<h2>Gray matter</h2>\n");
    let scene =
        Scene::of_tet(&gm, Some(heat), Some(plane), false).map_err(|e| perr("gm cut", e))?;
    html.push_str(&draw(
        &scene,
        &settings("heat", None, None),
        "the heat field (pial 1, white 0) on the plane halfway along y",
    )?);
    // Thickness on the pial surface.
    let Data::Tri(pial) = read(&summary.pial)? else {
        return Err(perr("pial", "not a triangle surface"));
    };
    let thick_file = read(&out.thickness)?;
    let thick = field(thick_file.point_fields(), "thickness")
        .ok_or_else(|| perr("thickness", "no thickness field"))?;
    let shown: Vec<f64> = thick
        .iter()
        .map(|&t| if t > 0.0 { t } else { f64::NAN })
        .collect();
    html.push_str("<h2>Thickness</h2>\n");
    let scene = Scene::of_tri(&pial, Some(&shown)).map_err(|e| perr("thickness", e))?;
    // the colour map spans the 1st to 99th percentile, so a few outliers do not wash it out
    let mut sorted: Vec<f64> = shown.iter().copied().filter(|x| x.is_finite()).collect();
    sorted.sort_by(f64::total_cmp);
    let range = (sorted.len() > 10)
        .then(|| {
            (
                sorted[sorted.len() / 100],
                sorted[sorted.len() - 1 - sorted.len() / 100],
            )
        })
        .filter(|r| r.0 < r.1);
    for (view, name) in [
        (View::Named(ViewName::Lateral), "lateral"),
        (View::Named(ViewName::Medial), "medial"),
    ] {
        let mut st = settings("thickness", Some("mm"), Some(view));
        st.range = range;
        html.push_str(&draw(&scene, &st, &format!("thickness on the pial surface, {name} (grey: medial wall; colours span the 1st to 99th percentile)"))?);
    }
    // tHFS: the median and the 10 % and 90 % quantiles over the trajectories at each time.
    html.push_str("<h2>tHFS</h2>\n");
    html.push_str(&thfs_figure(&out.thfs)?);
    // Landmarks on the gray-matter boundary, and their AC curve on the pial surface.
    let lm = crate::read_selection(&out.landmarks, gm.n_vertices())?;
    html.push_str("<h2>Landmarks</h2>\n");
    let sal = read(&out.saliency)?;
    let prior = field(sal.point_fields(), "prior_variance")
        .or_else(|| field(sal.point_fields(), "saliency"));
    let scene = Scene::of_tet(&gm, prior, None, false).map_err(|e| perr("landmarks", e))?;
    let mut s = settings("prior variance", None, None);
    s.landmarks = lm.iter().map(|&i| gm.vertices()[i]).collect();
    html.push_str(&draw(
        &scene,
        &s,
        &format!("{} landmarks in order (red first, yellow last)", lm.len()),
    )?);
    html.push_str(&ac_figure(&gm, &pial, &lm)?);
    Ok(())
}

fn thfs_figure(path: &Path) -> Result<String, PipelineError> {
    let d = read(path)?;
    let f = d
        .point_fields()
        .iter()
        .next()
        .ok_or_else(|| perr("thfs", "empty"))?;
    let (rows, cols) = (f.values.rows(), f.values.dim());
    let v = f.values.as_slice();
    let mut curves = vec![
        ("10 %".to_string(), [120, 160, 220], Vec::new()),
        ("median".to_string(), [20, 60, 160], Vec::new()),
        ("90 %".to_string(), [120, 160, 220], Vec::new()),
    ];
    for s in 0..cols {
        let mut col: Vec<f64> = (0..rows)
            .map(|r| v[r * cols + s])
            .filter(|x| x.is_finite())
            .collect();
        col.sort_by(f64::total_cmp);
        if col.is_empty() {
            continue;
        }
        for (c, q) in curves.iter_mut().zip([0.1, 0.5, 0.9]) {
            c.2.push((
                (s + 1) as f64,
                col[((col.len() - 1) as f64 * q).round() as usize],
            ));
        }
    }
    let frame = spdeshape_render::chart::lines(
        "tHFS over the trajectories",
        "time step s",
        "F(p, s)",
        &curves,
    )
    .map_err(|e| perr("the tHFS curves", e))?;
    figure(
        &frame,
        &format!("tHFS of {rows} pial trajectories at {cols} times: median and 10-90 % band"),
    )
}

fn ac_figure(gm: &TetMesh, pial: &TriMesh, lm: &[usize]) -> Result<String, PipelineError> {
    let (Some(src), Some(side)) = (
        field(gm.point_fields(), "source_vertex"),
        field(gm.point_fields(), "source_surface"),
    ) else {
        return Ok(
            "<p>No AC curve: the mesh does not say which pial vertex each vertex comes from.</p>\n"
                .into(),
        );
    };
    let on_pial: Vec<u32> = lm
        .iter()
        .filter(|&&v| {
            v < src.len()
                && side[v] == 1.0
                && src[v] >= 0.0
                && (src[v] as usize) < pial.n_vertices()
        })
        .map(|&v| src[v] as u32)
        .collect();
    if on_pial.is_empty() {
        return Ok("<p>No AC curve: no landmark lies on the pial surface.</p>\n".into());
    }
    let score = ac_score(pial);
    let pts = |c: Vec<f64>| {
        c.into_iter()
            .enumerate()
            .map(|(k, y)| ((k + 1) as f64, y))
            .collect()
    };
    let curves = vec![
        (
            "max (by curvature)".to_string(),
            [150, 150, 150],
            pts(ac_curve(&score, &ac_reference(&score, on_pial.len()))),
        ),
        (
            "landmarks".to_string(),
            [200, 30, 30],
            pts(ac_curve(&score, &on_pial)),
        ),
    ];
    let frame =
        spdeshape_render::chart::lines("accumulated curvature", "landmarks k", "AC_k", &curves)
            .map_err(|e| perr("the AC curve", e))?;
    figure(
        &frame,
        &format!("AC curve of the {} landmarks on the pial surface (of {}), with the greedy-by-curvature reference", on_pial.len(), lm.len()),
    )
}

/// Writes `report.html` into the subject folder of `summary`. A picture that cannot be
/// made (an output missing) becomes a line in the page saying why.
///
/// # Errors
/// The page cannot be written.
pub fn write_subject_report(
    summary: &Summary,
    out: &SubjectOutputs,
    path: &Path,
) -> Result<(), PipelineError> {
    let mut h = String::new();
    h.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>spdeshape subject {t}</title>\n<style>{STYLE}</style></head><body>\n<h1>Subject {t}</h1>\n<p>pial {p}<br>white {w}<br>{s:.1} s in all</p>\n",
        t = escape(&summary.outdir.file_name().map(|s| s.to_string_lossy().to_string()).unwrap_or_default()),
        p = escape(&summary.pial.display().to_string()),
        w = escape(&summary.white.display().to_string()),
        s = summary.seconds
    ));
    h.push_str("<h2>Stages</h2>\n<table><tr><th>stage</th><th>status</th><th>seconds</th><th>details</th></tr>\n");
    for r in &summary.stages {
        h.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td><code>{}</code></td></tr>\n",
            r.stage,
            r.status,
            r.seconds.map(|s| format!("{s:.2}")).unwrap_or_default(),
            escape(&r.details.to_string())
        ));
    }
    h.push_str("</table>\n<h2>Warnings</h2>\n");
    if summary.warnings.is_empty() {
        h.push_str("<p>none</p>\n");
    } else {
        h.push_str("<ul>\n");
        for w in &summary.warnings {
            h.push_str(&format!("<li>{}</li>\n", escape(w)));
        }
        h.push_str("</ul>\n");
    }
    if let Err(e) = pictures(summary, out, &mut h) {
        h.push_str(&format!(
            "<p class=\"error\">Pictures stopped: {}</p>\n",
            escape(&e.to_string())
        ));
    }
    h.push_str("</body></html>\n");
    spdeshape_io::write_bytes(path, h.as_bytes()).map_err(|e| crate::error::file_err(path, e))
}

/// The page style shared by the subject and cohort reports.
pub const STYLE: &str = "body{font:14px sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}code{font-size:12px}figure{display:inline-block;margin:0.5em}img{max-width:540px;border:1px solid #eee}.error{color:#b00}";
