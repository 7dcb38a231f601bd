//! `DIR/report.html` of a cohort folder: the per-subject QC table (with a link to each
//! subject's own report), then the sections the cohort steps left: the classification
//! results (`cohort classify`) and the group maps with their clusters (`cohort stats`).
//! Each step keeps its section in `DIR/.report/` and the page is put together from all of
//! them, so a later step does not take an earlier one's results off the page.
use std::path::Path;

use spdeshape_pipeline::report::{escape, STYLE};

use crate::classify::ClassifyReport;
use crate::qc::Qc;
use crate::summary::CohortSummary;
use crate::CohortError;

fn pm(v: &(f64, f64)) -> String {
    if v.1.is_nan() {
        format!("{:.3}", v.0)
    } else {
        format!("{:.3} ± {:.3}", v.0, v.1)
    }
}

/// The sections the steps keep, in page order.
const SECTIONS: [&str; 2] = ["classification", "stats"];

/// Keeps the HTML `section` (one of the page's sections: `classification`, `stats`) for
/// `dir/report.html`.
///
/// # Errors
/// [`CohortError::File`] when it cannot be written.
pub fn keep_section(dir: &Path, section: &str, html: &str) -> Result<(), CohortError> {
    let folder = dir.join(".report");
    std::fs::create_dir_all(&folder).map_err(|e| crate::file_err(&folder, e))?;
    Ok(spdeshape_io::write_bytes(
        &folder.join(format!("{section}.html")),
        html.as_bytes(),
    )?)
}

/// Rewrites `dir/report.html` from the folder's `cohort.json` and every kept section (and
/// `classification` when given). Callers treat a failure as a warning: the page is a view of
/// results already written.
///
/// # Errors
/// The summary cannot be read, or the page cannot be written.
pub fn refresh(dir: &Path, classification: Option<&ClassifyReport>) -> Result<(), CohortError> {
    let summary = CohortSummary::read(dir)?;
    write_cohort_report(dir, &summary, classification)
}

/// Writes `dir/report.html` from `summary`, with `classification` when given (kept as the
/// page's classification section), and every section kept before.
///
/// # Errors
/// [`CohortError::File`] when the page cannot be written.
pub fn write_cohort_report(
    dir: &Path,
    summary: &CohortSummary,
    classification: Option<&ClassifyReport>,
) -> Result<(), CohortError> {
    if let Some(c) = classification {
        keep_section(dir, "classification", &classification_html(c))?;
    }
    let done = summary.rows.iter().filter(|r| r.status == "done").count();
    let mut h = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>spdeshape cohort</title>\n<style>{STYLE}</style></head><body>\n<h1>Cohort</h1>\n<p>manifest {}<br>{} subjects, {done} done, {} not</p>\n<h2>Subjects</h2>\n<table><tr><th>id</th><th>label</th><th>status</th><th>seconds</th>",
        escape(&summary.manifest.display().to_string()),
        summary.rows.len(),
        summary.rows.len() - done
    );
    for c in Qc::COLUMNS {
        h.push_str(&format!("<th>{c}</th>"));
    }
    h.push_str("<th>error</th></tr>\n");
    for r in &summary.rows {
        let id = escape(&r.id);
        let link = if r.status == "done" {
            format!("<a href=\"subjects/{id}/report.html\">{id}</a>")
        } else {
            id
        };
        h.push_str(&format!(
            "<tr><td>{link}</td><td>{}</td><td>{}</td><td>{:.1}</td>",
            escape(r.label.as_deref().unwrap_or("")),
            escape(&r.status),
            r.seconds
        ));
        for c in r.qc.cells() {
            // six significant digits are plenty on a page
            let short = c.parse::<f64>().map(|x| format!("{x:.4}")).unwrap_or(c);
            h.push_str(&format!("<td>{}</td>", escape(&short)));
        }
        h.push_str(&format!(
            "<td>{}</td></tr>\n",
            escape(r.error.as_deref().unwrap_or(""))
        ));
    }
    h.push_str("</table>\n");
    for section in SECTIONS {
        if let Ok(part) =
            std::fs::read_to_string(dir.join(".report").join(format!("{section}.html")))
        {
            h.push_str(&part);
        }
    }
    h.push_str("</body></html>\n");
    Ok(spdeshape_io::write_bytes(
        &dir.join("report.html"),
        h.as_bytes(),
    )?)
}

/// The classification section.
fn classification_html(c: &ClassifyReport) -> String {
    let mut h = String::new();
    {
        h.push_str("<h2>Classification</h2>\n<table><tr><th>features</th><th>landmarks</th><th>classifier</th><th>positive</th><th>negative</th><th>n</th><th>ACC</th><th>SEN</th><th>SPE</th><th>AUC</th></tr>\n");
        for r in &c.rows {
            h.push_str(&format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                escape(r.features),
                r.landmarks,
                escape(&r.recipe),
                escape(&r.positive),
                escape(&r.negative),
                r.n,
                pm(&r.acc),
                pm(&r.sen),
                pm(&r.spe),
                pm(&r.auc)
            ));
        }
        h.push_str("</table>\n<p>mean ± standard deviation over the repetitions; SEN is the positive group's recall, SPE the other's.</p>\n");
        if !c.excluded.is_empty() {
            h.push_str("<p>Left out:</p><ul>\n");
            for (id, why) in &c.excluded {
                h.push_str(&format!("<li>{}: {}</li>\n", escape(id), escape(why)));
            }
            h.push_str("</ul>\n");
        }
        h.push_str(&format!(
            "<p>Settings: <code>{}</code></p>\n",
            escape(&c.settings.to_string())
        ));
    }
    h
}
