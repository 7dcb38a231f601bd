//! Pictures from Python: the renderer of `spdeshape render` (an RGB array, or a PNG file)
//! and the viewer page of `spdeshape view` (docs/reference.md, "Pictures").
use std::path::PathBuf;

use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;

use spdeshape_io::Data;
use spdeshape_render::{render as draw, Colormap, Plane, RenderSettings, Scene, View};

use crate::convert::{indices, mesh_of, vector};
use crate::error::{parameter, IntoPy};

/// The picture as a `(height, width, 3) uint8` array; written as PNG to `output` too when given.
#[pyfunction]
#[pyo3(signature = (mesh, values=None, field_name=None, units=None, landmarks=None, view=None, camera=None, cut=None, section_only=false, colormap="viridis", range=None, size=(1600, 1200), output=None))]
#[allow(clippy::too_many_arguments)]
pub fn render<'py>(
    py: Python<'py>,
    mesh: &Bound<'py, PyAny>,
    values: Option<&Bound<'py, PyAny>>,
    field_name: Option<String>,
    units: Option<String>,
    landmarks: Option<Vec<i64>>,
    view: Option<&str>,
    camera: Option<(f64, f64)>,
    cut: Option<([f64; 3], [f64; 3])>,
    section_only: bool,
    colormap: &str,
    range: Option<(f64, f64)>,
    size: (u32, u32),
    output: Option<PathBuf>,
) -> PyResult<Bound<'py, PyAny>> {
    let data = mesh_of(mesh)?;
    let v = values.map(|v| vector(v, "values")).transpose()?;
    let map = colormap.parse::<Colormap>().py()?;
    let view = match camera {
        Some((azimuth, elevation)) => Some(View::Angles { azimuth, elevation }),
        // No view: the renderer's default (lateral, or facing the cut), as the CLI's.
        None => match view {
            None => None,
            Some(view) => Some(view.parse::<spdeshape_render::ViewName>().py()?.into()),
        },
    };
    let plane = cut.map(|(point, normal)| Plane { point, normal });
    let verts = data.vertices().map(|v| v.to_vec()).unwrap_or_default();
    let lm = indices(&landmarks.unwrap_or_default(), verts.len(), "landmark")?;
    let scene = match &data {
        Data::Tri(m) if plane.is_none() => Scene::of_tri(m, v.as_deref()),
        Data::Tri(_) => return Err(parameter("cut needs a tetrahedral mesh")),
        Data::Tet(m) => Scene::of_tet(m, v.as_deref(), plane, section_only),
        other => {
            return Err(parameter(format!(
                "render needs a triangle or tet mesh, got a {}",
                other.kind_name()
            )))
        }
    }
    .py()?;
    let s = RenderSettings {
        width: size.0,
        height: size.1,
        view,
        colormap: map,
        range,
        field_name,
        units,
        landmarks: lm.iter().map(|&i| verts[i]).collect(),
    };
    let frame = py.detach(|| {
        let r = draw(&scene, &s).py()?;
        if let Some(path) = &output {
            spdeshape_render::write_png(path, &r.frame).py()?;
        }
        PyResult::Ok(r.frame)
    })?;
    let (w, h) = (frame.width as usize, frame.height as usize);
    Ok(PyArray1::from_vec(py, frame.rgb)
        .reshape([h, w, 3])?
        .into_any())
}

/// Writes the self-contained viewer page of `mesh` with its point fields and `landmarks`.
#[pyfunction]
#[pyo3(signature = (mesh, output, landmarks=None, title=None))]
pub fn view(
    py: Python<'_>,
    mesh: &Bound<'_, PyAny>,
    output: PathBuf,
    landmarks: Option<Vec<i64>>,
    title: Option<String>,
) -> PyResult<()> {
    let data = mesh_of(mesh)?;
    let n = data.vertices().map_or(0, |v| v.len());
    let lm = indices(&landmarks.unwrap_or_default(), n, "landmark")?;
    let title = title.unwrap_or_else(|| "spdeshape".into());
    let page = match &data {
        Data::Tri(m) => spdeshape_render::html::tri_page(m, &lm, title),
        Data::Tet(m) => spdeshape_render::html::tet_page(m, &lm, title),
        other => {
            return Err(parameter(format!(
                "view needs a triangle or tet mesh, got a {}",
                other.kind_name()
            )))
        }
    }
    .py()?;
    py.detach(|| spdeshape_io::write_bytes(&output, page.as_bytes()).py())?;
    Ok(())
}
