//! The self-contained HTML viewer: one file holding the mesh, its fields and landmarks
//! (little-endian `float32`/`uint32` arrays in base64) and the viewer's script
//! (`viewer/src/main.js` with three.js, bundled by `scripts/build-viewer.sh` into
//! `assets/viewer.js`). Opening it needs no network and no server.
use base64::Engine;
use spdeshape_mesh::{FieldValues, Fields, Point, TetMesh, TriMesh};

use crate::{scalar_values, RenderError};

const SCRIPT: &str = include_str!("../assets/viewer.js");
const THREE_LICENSE: &str = include_str!("../assets/THREE_LICENSE");
const THREE_VERSION: &str = include_str!("../assets/THREE_VERSION");

/// What the viewer shows.
#[derive(Clone, Debug, Default)]
pub struct ViewerInput<'a> {
    /// The page title (the mesh file's name).
    pub title: String,
    /// Vertex positions (sent as `float32`).
    pub vertices: &'a [Point],
    /// Surface triangles: a surface's faces or a tet mesh's boundary.
    pub triangles: &'a [[u32; 3]],
    /// Tets, for the cutting plane (none for a surface).
    pub tets: Option<&'a [[u32; 4]]>,
    /// Per-vertex fields by name (sent as `float32`; NaN is drawn grey).
    pub fields: Vec<(String, Vec<f64>)>,
    /// Landmark vertices, in order.
    pub landmarks: &'a [usize],
}

/// Every point field by name, vectors as their magnitude (`NAME (magnitude)`).
fn field_list(fields: &Fields) -> Vec<(String, Vec<f64>)> {
    fields
        .iter()
        .map(|f| {
            let name = match f.values {
                FieldValues::Scalar(_) => f.name.clone(),
                FieldValues::Vector { .. } => format!("{} (magnitude)", f.name),
            };
            (name, scalar_values(f))
        })
        .collect()
}

/// The viewer page of a triangle surface with its point fields and `landmarks`.
///
/// # Errors
/// As [`viewer_html`].
pub fn tri_page(mesh: &TriMesh, landmarks: &[usize], title: String) -> Result<String, RenderError> {
    viewer_html(&ViewerInput {
        title,
        vertices: mesh.vertices(),
        triangles: mesh.faces(),
        tets: None,
        fields: field_list(mesh.point_fields()),
        landmarks,
    })
}

/// The viewer page of a tet mesh (its boundary drawn, its tets for the cutting plane) with
/// its point fields and `landmarks`.
///
/// # Errors
/// As [`viewer_html`].
pub fn tet_page(mesh: &TetMesh, landmarks: &[usize], title: String) -> Result<String, RenderError> {
    let boundary = mesh.topology().boundary.triangles;
    viewer_html(&ViewerInput {
        title,
        vertices: mesh.vertices(),
        triangles: &boundary,
        tets: Some(mesh.tets()),
        fields: field_list(mesh.point_fields()),
        landmarks,
    })
}

fn b64<T: Copy, const N: usize>(
    items: impl Iterator<Item = T>,
    to: impl Fn(T) -> [u8; N],
) -> String {
    let mut bytes = Vec::new();
    for x in items {
        bytes.extend_from_slice(&to(x));
    }
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The viewer page.
///
/// # Errors
/// A field of the wrong length, infinite somewhere or NaN everywhere; a landmark or cell
/// index out of range; no triangles.
pub fn viewer_html(v: &ViewerInput<'_>) -> Result<String, RenderError> {
    let n = v.vertices.len();
    let p = |m: String| Err(RenderError::Parameter(m));
    if v.triangles.is_empty() {
        return p("nothing to show: no triangles".into());
    }
    if let Some(i) = v
        .vertices
        .iter()
        .position(|q| q.iter().any(|x| !x.is_finite()))
    {
        return p(format!("vertex {i} has a non-finite coordinate"));
    }
    let bad_index = |i: u32| i as usize >= n;
    if let Some(t) = v
        .triangles
        .iter()
        .position(|t| t.iter().any(|&i| bad_index(i)))
    {
        return p(format!(
            "triangle {t} refers to a vertex beyond the {n} vertices"
        ));
    }
    if let Some(t) = v
        .tets
        .and_then(|ts| ts.iter().position(|t| t.iter().any(|&i| bad_index(i))))
    {
        return p(format!(
            "tet {t} refers to a vertex beyond the {n} vertices"
        ));
    }
    if let Some((k, &l)) = v.landmarks.iter().enumerate().find(|(_, &l)| l >= n) {
        return p(format!(
            "landmark {} is vertex {l}, but the mesh has {n} vertices (0-based)",
            k + 1
        ));
    }
    let mut fields = Vec::new();
    for (name, values) in &v.fields {
        crate::check_field(&format!("field {name:?}"), values, n)?;
        let finite = values.iter().copied().filter(|x| x.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
        fields.push(serde_json::json!({
            "name": name,
            "min": lo,
            "max": hi,
            "values": b64(values.iter(), |&x| (x as f32).to_le_bytes()),
        }));
    }
    let data = serde_json::json!({
        "title": v.title,
        "vertices": b64(v.vertices.iter().flatten(), |&x| (x as f32).to_le_bytes()),
        "triangles": b64(v.triangles.iter().flatten(), |&i: &u32| i.to_le_bytes()),
        "tets": v.tets.map(|t| b64(t.iter().flatten(), |&i: &u32| i.to_le_bytes())),
        "fields": fields,
        "landmarks": v.landmarks,
        // The renderer's colour maps and missing-value grey: the script has no copy.
        "colormaps": <crate::colormap::Colormap as spdeshape_names::Named>::ALL
            .iter()
            .map(|&m| (spdeshape_names::Named::name(m).to_string(), serde_json::json!(m.anchors())))
            .collect::<serde_json::Map<String, serde_json::Value>>(),
        "no_value": crate::raster::NO_VALUE,
    });
    // `</` cannot close the data element once escaped as `<\/` (still valid JSON).
    let json = data.to_string().replace("</", "<\\/");
    let title = escape_html(&v.title);
    let three = escape_html(THREE_VERSION.trim());
    let licence = escape_html(THREE_LICENSE);
    Ok(format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="spdeshape {version}">
<title>{title}</title>
<style>
html, body {{ margin: 0; height: 100%; overflow: hidden; font: 13px sans-serif; background: #fff; }}
#canvas {{ position: absolute; inset: 0; }}
#panel {{ position: absolute; top: 8px; left: 8px; background: rgba(255,255,255,0.9); padding: 6px 8px; border-radius: 4px; box-shadow: 0 1px 4px rgba(0,0,0,0.25); }}
#panel label {{ margin-right: 8px; }}
#panel input[type=number] {{ width: 6em; }}
#bar {{ vertical-align: middle; border: 1px solid #999; }}
#info {{ position: absolute; bottom: 28px; left: 8px; background: rgba(255,255,255,0.9); padding: 2px 6px; }}
#foot {{ position: absolute; bottom: 4px; left: 8px; color: #666; font-size: 11px; }}
#status {{ position: absolute; top: 8px; right: 8px; color: #666; }}
</style>
</head>
<body data-status="loading">
<div id="canvas"></div>
<div id="panel">
<b>{title}</b><br>
<label>field <select id="field"></select></label>
<label>colours <select id="colormap"></select></label>
<input id="lo" type="number" step="any" title="value at the bottom of the map"> <canvas id="bar" width="120" height="12"></canvas> <input id="hi" type="number" step="any" title="value at the top of the map">
<button id="reset" title="the field's own range">range</button>
<span id="lmbox"><label><input id="landmarks" type="checkbox" checked> landmarks</label></span>
<span id="cutbox"><br><label><input id="cut" type="checkbox"> cut</label>
<select id="axis"><option>x</option><option>y</option><option>z</option></select>
<input id="at" type="range" min="0" max="1000" value="500" title="where the plane cuts, across the bounding box"></span>
</div>
<div id="status">loading</div>
<div id="info">click the surface: a vertex and its values</div>
<div id="foot">spdeshape {version} viewer; {three} (<a href="https://threejs.org">threejs.org</a>), MIT licence: <details style="display:inline"><summary>text</summary><pre style="white-space:pre-wrap;max-width:60em">{licence}</pre></details></div>
<script id="spdeshape-data" type="application/json">{json}</script>
<script>
{script}
</script>
</body>
</html>
"#,
        version = env!("CARGO_PKG_VERSION"),
        script = SCRIPT,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri() -> (Vec<Point>, Vec<[u32; 3]>) {
        (
            vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            vec![[0, 1, 2]],
        )
    }

    #[test]
    fn the_page_holds_the_data_the_script_and_the_licence() {
        let (v, t) = tri();
        let page = viewer_html(&ViewerInput {
            title: "a <b> & c".into(),
            vertices: &v,
            triangles: &t,
            fields: vec![("x</script>".into(), vec![0.0, 1.0, f64::NAN])],
            landmarks: &[2],
            ..Default::default()
        })
        .unwrap();
        assert!(page.contains("a &lt;b&gt; &amp; c"));
        assert!(page.contains(THREE_VERSION.trim()) && page.contains("MIT"));
        assert_eq!(
            page.matches("</script>").count(),
            2,
            "a field name closed a script"
        );
        let data = page
            .split("type=\"application/json\">")
            .nth(1)
            .unwrap()
            .split("</script>")
            .next()
            .unwrap();
        let j: serde_json::Value = serde_json::from_str(data).unwrap();
        assert_eq!(j["fields"][0]["name"], "x</script>");
        assert_eq!(j["fields"][0]["max"], 1.0);
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(j["vertices"].as_str().unwrap())
            .unwrap();
        assert_eq!(bytes.len(), 9 * 4);
        assert_eq!(f32::from_le_bytes(bytes[12..16].try_into().unwrap()), 1.0);
        assert!(
            !page.contains("<script src") && !page.contains("<link"),
            "the page loads nothing"
        );
    }

    #[test]
    fn malformed_inputs_are_errors() {
        let (v, t) = tri();
        let base = ViewerInput {
            title: "t".into(),
            vertices: &v,
            triangles: &t,
            ..Default::default()
        };
        let e = |i: ViewerInput<'_>| viewer_html(&i).unwrap_err().to_string();
        assert!(e(ViewerInput {
            fields: vec![("f".into(), vec![0.0; 2])],
            ..base.clone()
        })
        .contains("2 values for 3"));
        assert!(e(ViewerInput {
            fields: vec![("f".into(), vec![f64::NAN; 3])],
            ..base.clone()
        })
        .contains("NaN"));
        assert!(e(ViewerInput {
            landmarks: &[3],
            ..base.clone()
        })
        .contains("landmark 1 is vertex 3"));
        let bad = [[0u32, 1, 5]];
        assert!(e(ViewerInput {
            triangles: &bad,
            ..base.clone()
        })
        .contains("triangle 0"));
    }
}
