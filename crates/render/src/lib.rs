//! Pictures of meshes and their fields without a GPU or a display (docs/reference.md,
//! "render" and "view").
//!
//! * [`render`]: a [`Scene`] (a triangle surface, the boundary of a tet mesh, or a tet
//!   mesh cut by a [`Plane`] with the field interpolated on the section) drawn by the
//!   z-buffer rasteriser of [`raster`] from a [`View`], coloured through a [`Colormap`],
//!   with a colour bar naming the field and its units and landmarks as shaded spheres
//!   coloured by their order (red first, yellow last).
//! * [`encode_png`] and [`write_png`]: the picture as PNG bytes (the same input gives the
//!   same bytes), written to a temporary file and renamed.
//! * [`html`]: the self-contained HTML viewer (three.js bundled in).
//!
//! Coordinates are the mesh's (RAS for FreeSurfer surfaces: x right, y anterior, z up).
use std::path::{Path, PathBuf};

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use spdeshape_mesh::{Point, TetMesh, TriMesh};

pub mod chart;
pub mod colormap;
pub mod cut;
#[cfg(feature = "viewer")]
pub mod html;
pub mod raster;

pub use colormap::Colormap;
pub use cut::{section, Plane, Section};
pub use raster::{Camera, Frame};

/// Why a picture could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// A setting or an input array is wrong; the message says which and how to fix it.
    #[error("{0}")]
    Parameter(String),
    /// The picture could not be written.
    #[error("{}: {message}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// The system's message.
        message: String,
    },
}

/// Where the camera looks from. Named views assume RAS coordinates; `Lateral` and
/// `Medial` look from the side of the hemisphere's centroid (`x < 0`: a left hemisphere,
/// seen from `−x` laterally).
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum View {
    /// A named view ([`ViewName`]: lateral, the default, medial, front, back, top,
    /// bottom).
    Named(ViewName),
    /// From the direction `(cos e cos a, cos e sin a, sin e)`, azimuth `a` and elevation `e`
    /// in degrees, `z` up.
    Angles {
        /// Azimuth, degrees from `+x` towards `+y`.
        azimuth: f64,
        /// Elevation, degrees above the `xy` plane.
        elevation: f64,
    },
    /// Facing the cut plane (the default with a cut): looking along `−normal`.
    FacingCut,
}

impl View {
    /// The eye direction (from the scene towards the eye) and screen up for a scene whose
    /// centroid has abscissa `cx`.
    pub fn eye(&self, cx: f64, cut: Option<&Plane>) -> (Point, Point) {
        let side = if cx < 0.0 { -1.0 } else { 1.0 };
        let z = [0.0, 0.0, 1.0];
        match *self {
            View::Named(ViewName::Lateral) => ([side, 0.0, 0.0], z),
            View::Named(ViewName::Medial) => ([-side, 0.0, 0.0], z),
            View::Named(ViewName::Front) => ([0.0, 1.0, 0.0], z),
            View::Named(ViewName::Back) => ([0.0, -1.0, 0.0], z),
            View::Named(ViewName::Top) => ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
            View::Named(ViewName::Bottom) => ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0]),
            View::Angles { azimuth, elevation } => {
                let (a, e) = (azimuth.to_radians(), elevation.to_radians());
                ([e.cos() * a.cos(), e.cos() * a.sin(), e.sin()], z)
            }
            View::FacingCut => match cut {
                Some(p) => (raster::normalize(p.normal), z),
                None => ([side, 0.0, 0.0], z),
            },
        }
    }
}

/// The named views of [`View`] (`Angles` and `FacingCut` have no name).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum ViewName {
    /// From outside the hemisphere (the default).
    #[default]
    Lateral,
    /// From the midline.
    Medial,
    /// From anterior (`+y`).
    Front,
    /// From posterior (`−y`).
    Back,
    /// From above (`+z`), anterior up.
    Top,
    /// From below (`−z`), anterior up.
    Bottom,
}

spdeshape_names::named!(ViewName, "view" {
    ViewName::Lateral => "lateral": "From outside the hemisphere (the side of the mesh's centroid)",
    ViewName::Medial => "medial": "From the midline",
    ViewName::Front => "front": "From anterior (+y)",
    ViewName::Back => "back": "From posterior (-y)",
    ViewName::Top => "top": "From above (+z), anterior up",
    ViewName::Bottom => "bottom": "From below (-z), anterior up",
});

impl From<ViewName> for View {
    fn from(v: ViewName) -> Self {
        View::Named(v)
    }
}

impl Default for View {
    fn default() -> Self {
        View::Named(ViewName::Lateral)
    }
}

/// Triangles to draw, with one value per vertex (or none).
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// Vertex positions.
    pub vertices: Vec<Point>,
    /// Triangles.
    pub triangles: Vec<[u32; 3]>,
    /// One value per vertex, or empty for a grey surface; NaN values are drawn grey.
    pub values: Vec<f64>,
    /// The cut plane, when the scene is a section.
    pub cut: Option<Plane>,
    /// With a cut, the first vertex of the section (the vertices from it on lie on the
    /// plane); unused otherwise.
    pub section_start: usize,
}

/// Checks a per-vertex field of `what` (`the field`, `field "t"`): one value per vertex,
/// none infinite, not NaN everywhere (partly NaN is drawn grey).
pub(crate) fn check_field(what: &str, v: &[f64], n: usize) -> Result<(), RenderError> {
    if v.len() != n {
        return Err(RenderError::Parameter(format!(
            "{what} has {} values for {n} vertices; give one value per vertex",
            v.len()
        )));
    }
    if let Some(i) = v.iter().position(|x| x.is_infinite()) {
        return Err(RenderError::Parameter(format!(
            "{what} is infinite at vertex {i} ({}); clip it or pass --range",
            v[i]
        )));
    }
    if !v.is_empty() && v.iter().all(|x| x.is_nan()) {
        return Err(RenderError::Parameter(format!(
            "{what} is NaN at every vertex: nothing to colour"
        )));
    }
    Ok(())
}

fn check_values(values: Option<&[f64]>, n: usize) -> Result<Vec<f64>, RenderError> {
    match values {
        Some(v) => check_field("the field", v, n).map(|_| v.to_vec()),
        None => Ok(Vec::new()),
    }
}

impl Scene {
    /// A triangle surface with an optional field.
    ///
    /// # Errors
    /// A field of the wrong length, infinite somewhere, or NaN everywhere.
    pub fn of_tri(mesh: &TriMesh, values: Option<&[f64]>) -> Result<Scene, RenderError> {
        Ok(Scene {
            values: check_values(values, mesh.n_vertices())?,
            vertices: mesh.vertices().to_vec(),
            triangles: mesh.faces().to_vec(),
            cut: None,
            section_start: 0,
        })
    }

    /// A tet mesh: its boundary surface, or with `cut` the part of the boundary on the
    /// plane's negative side closed by the section (or the section alone with
    /// `section_only`).
    ///
    /// # Errors
    /// As [`Scene::of_tri`]; a plane that misses the mesh.
    pub fn of_tet(
        mesh: &TetMesh,
        values: Option<&[f64]>,
        cut: Option<Plane>,
        section_only: bool,
    ) -> Result<Scene, RenderError> {
        let v = check_values(values, mesh.n_vertices())?;
        let boundary = mesh.topology().boundary.triangles;
        let Some(plane) = cut else {
            return Ok(Scene {
                vertices: mesh.vertices().to_vec(),
                triangles: boundary,
                values: v,
                cut: None,
                section_start: 0,
            });
        };
        if !(plane.normal.iter().any(|&x| x != 0.0)
            && plane
                .normal
                .iter()
                .chain(&plane.point)
                .all(|x| x.is_finite()))
        {
            return Err(RenderError::Parameter(
                "the cut plane needs a finite point and a non-zero normal".into(),
            ));
        }
        let s = section(mesh, &v, &plane);
        if s.triangles.is_empty() {
            return Err(RenderError::Parameter(format!(
                "the cut plane through {:?} with normal {:?} misses the mesh; choose a point inside its bounding box",
                plane.point, plane.normal
            )));
        }
        let mut scene = Scene {
            vertices: mesh.vertices().to_vec(),
            triangles: Vec::new(),
            values: if v.is_empty() { Vec::new() } else { v },
            cut: Some(plane),
            section_start: mesh.n_vertices(),
        };
        if !section_only {
            let side = |i: u32| {
                let p = mesh.vertices()[i as usize];
                (0..3)
                    .map(|k| (p[k] - plane.point[k]) * plane.normal[k])
                    .sum::<f64>()
                    < 0.0
            };
            scene.triangles = boundary
                .into_iter()
                .filter(|t| t.iter().all(|&i| side(i)))
                .collect();
        }
        let base = scene.vertices.len() as u32;
        scene.vertices.extend_from_slice(&s.vertices);
        if !scene.values.is_empty() {
            scene.values.extend_from_slice(&s.values);
        }
        scene
            .triangles
            .extend(s.triangles.iter().map(|t| t.map(|i| i + base)));
        Ok(scene)
    }
}

/// How to draw.
#[derive(Clone, Debug)]
pub struct RenderSettings {
    /// Picture width in pixels (1600).
    pub width: u32,
    /// Picture height in pixels (1200).
    pub height: u32,
    /// Where from (lateral; facing the cut for sections).
    pub view: Option<View>,
    /// Colour map (viridis).
    pub colormap: Colormap,
    /// Value range of the colour map; `None`: the finite values drawn, min to max.
    pub range: Option<(f64, f64)>,
    /// The field's name on the colour bar.
    pub field_name: Option<String>,
    /// Its units, after the name.
    pub units: Option<String>,
    /// Landmark positions, in order.
    pub landmarks: Vec<Point>,
}

impl Default for RenderSettings {
    fn default() -> Self {
        RenderSettings {
            width: 1600,
            height: 1200,
            view: None,
            colormap: Colormap::Viridis,
            range: None,
            field_name: None,
            units: None,
            landmarks: Vec::new(),
        }
    }
}

/// A drawn picture and where things went in it.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// The pixels, depths and values.
    pub frame: Frame,
    /// The colour map's range.
    pub range: Option<(f64, f64)>,
    /// The camera used.
    pub camera: Camera,
    /// Each landmark's centre pixel `(column, row)`.
    pub landmark_pixels: Vec<(f64, f64)>,
    /// The colour bar's pixel box `(x0, y0, x1, y1)`, when there is one.
    pub colorbar: Option<(u32, u32, u32, u32)>,
}

/// The colour of the `i`-th of `n` landmarks: red for the first to yellow for the last.
pub fn landmark_colour(i: usize, n: usize) -> [f32; 3] {
    let t = if n > 1 {
        i as f32 / (n - 1) as f32
    } else {
        0.0
    };
    [0.86, 0.08 + 0.80 * t, 0.08]
}

/// Registers the embedded DejaVu Sans as plotters' `sans-serif` (no system fonts needed).
pub fn register_font() {
    static FONT: std::sync::Once = std::sync::Once::new();
    FONT.call_once(|| {
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

fn label(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let a = x.abs();
    if (1e-3..1e5).contains(&a) {
        let s = format!("{:.4}", x);
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        format!("{x:.3e}")
    }
}

/// Draws `scene` with `s`.
///
/// # Errors
/// A picture smaller than 64 × 64 or larger than 16384 on a side, a bad range, a
/// non-finite landmark, an empty scene.
pub fn render(scene: &Scene, s: &RenderSettings) -> Result<Rendered, RenderError> {
    if !(64..=16384).contains(&s.width) || !(64..=16384).contains(&s.height) {
        return Err(RenderError::Parameter(format!(
            "the picture size {}x{} is outside 64..16384 on a side",
            s.width, s.height
        )));
    }
    if scene.triangles.is_empty() {
        return Err(RenderError::Parameter(
            "nothing to draw: the scene has no triangles".into(),
        ));
    }
    if let Some(i) = s
        .landmarks
        .iter()
        .position(|p| p.iter().any(|x| !x.is_finite()))
    {
        return Err(RenderError::Parameter(format!(
            "landmark {i} has a non-finite position"
        )));
    }
    let used: Vec<usize> = {
        let mut u = vec![false; scene.vertices.len()];
        for t in &scene.triangles {
            for &i in t {
                u[i as usize] = true;
            }
        }
        (0..u.len()).filter(|&i| u[i]).collect()
    };
    let has_field = !scene.values.is_empty();
    let range = if has_field {
        let r = match s.range {
            Some((a, b)) => {
                if !(a.is_finite() && b.is_finite() && a < b) {
                    return Err(RenderError::Parameter(format!(
                        "the range {a},{b} needs finite A < B"
                    )));
                }
                (a, b)
            }
            None => {
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for &i in &used {
                    let x = scene.values[i];
                    if x.is_finite() {
                        lo = lo.min(x);
                        hi = hi.max(x);
                    }
                }
                if !(lo <= hi) {
                    return Err(RenderError::Parameter(
                        "the field has no finite value on what is drawn".into(),
                    ));
                }
                if lo == hi {
                    let d = if lo == 0.0 { 1.0 } else { lo.abs() * 1e-6 };
                    (lo - d, hi + d)
                } else {
                    (lo, hi)
                }
            }
        };
        Some(r)
    } else {
        None
    };
    // the plot area leaves a band at the bottom for the colour bar
    let band = if has_field {
        (s.height as f64 * 0.14).round() as u32
    } else {
        0
    };
    let plot_h = s.height - band;
    let pts: Vec<&Point> = used
        .iter()
        .map(|&i| &scene.vertices[i])
        .chain(s.landmarks.iter())
        .collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in &pts {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let centre = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
    let diag = ((0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f64>()).sqrt();
    let cx = pts.iter().map(|p| p[0]).sum::<f64>() / pts.len() as f64;
    let view = s.view.unwrap_or(if scene.cut.is_some() {
        View::FacingCut
    } else {
        View::Named(ViewName::Lateral)
    });
    let (eye, up) = view.eye(cx, scene.cut.as_ref());
    let mut camera = Camera::fit(
        [-eye[0], -eye[1], -eye[2]],
        up,
        centre,
        0.5 * diag,
        s.width,
        plot_h,
    );
    // fit what is drawn, as seen from this side, into 92 % of the plot area
    let (mut u0, mut u1, mut v0, mut v1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in &pts {
        let d = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
        let u = d[0] * camera.right[0] + d[1] * camera.right[1] + d[2] * camera.right[2];
        let v = d[0] * camera.up[0] + d[1] * camera.up[1] + d[2] * camera.up[2];
        (u0, u1, v0, v1) = (u0.min(u), u1.max(u), v0.min(v), v1.max(v));
    }
    let (du, dv) = (u1 - u0, v1 - v0);
    if du > 0.0 || dv > 0.0 {
        let (mu, mv) = (0.5 * (u0 + u1), 0.5 * (v0 + v1));
        camera.centre = [0, 1, 2].map(|k| centre[k] + mu * camera.right[k] + mv * camera.up[k]);
        let margin = 0.02 * diag; // room for the landmark spheres
        camera.scale =
            0.92 * (s.width as f64 / (du + 2.0 * margin)).min(plot_h as f64 / (dv + 2.0 * margin));
    }
    let mut frame = Frame::new(s.width, s.height);
    let mut normals = raster::vertex_normals(&scene.vertices, &scene.triangles);
    if let Some(p) = &scene.cut {
        // the section is flat: its corners (from `section_start` on) take the plane's normal
        let pn = raster::normalize(p.normal);
        for n in &mut normals[scene.section_start.min(scene.vertices.len())..] {
            *n = pn;
        }
    }
    let surface = raster::Surface {
        vertices: &scene.vertices,
        triangles: &scene.triangles,
        values: if has_field { Some(&scene.values) } else { None },
        normals: &normals,
    };
    raster::draw_surface(
        &mut frame,
        &camera,
        &surface,
        s.colormap,
        range.unwrap_or((0.0, 1.0)),
    );
    let radius = 0.012 * diag;
    let n = s.landmarks.len();
    let landmark_pixels = s
        .landmarks
        .iter()
        .enumerate()
        .map(|(i, p)| raster::draw_sphere(&mut frame, &camera, p, radius, landmark_colour(i, n)))
        .collect();
    let colorbar = match range {
        Some(r) => Some(colour_bar(&mut frame, band, r, s)?),
        None => None,
    };
    Ok(Rendered {
        frame,
        range,
        camera,
        landmark_pixels,
        colorbar,
    })
}

/// Draws the colour bar in the bottom `band` rows: the gradient, three tick labels, the name.
fn colour_bar(
    frame: &mut Frame,
    band: u32,
    r: (f64, f64),
    s: &RenderSettings,
) -> Result<(u32, u32, u32, u32), RenderError> {
    let (w, h) = (frame.width, frame.height);
    let x0 = (w as f64 * 0.2) as u32;
    let x1 = (w as f64 * 0.8) as u32;
    let y0 = h - band + (band as f64 * 0.42) as u32;
    let y1 = y0 + (band as f64 * 0.2).max(4.0) as u32;
    for x in x0..x1 {
        let c = s
            .colormap
            .rgb8((x - x0) as f64 / (x1 - 1 - x0).max(1) as f64);
        for y in y0..y1 {
            let k = 3 * (y as usize * w as usize + x as usize);
            frame.rgb[k..k + 3].copy_from_slice(&c);
        }
    }
    register_font();
    let px = (band as f64 * 0.2).max(10.0);
    let err =
        |e: &dyn std::fmt::Display| RenderError::Parameter(format!("drawing the colour bar: {e}"));
    {
        let root = BitMapBackend::with_buffer(&mut frame.rgb, (w, h)).into_drawing_area();
        let style = |hp| {
            ("sans-serif", px)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(hp, VPos::Top))
        };
        let ly = (y1 + 4) as i32;
        for (t, hp, x) in [
            (r.0, HPos::Left, x0 as i32),
            (0.5 * (r.0 + r.1), HPos::Center, ((x0 + x1) / 2) as i32),
            (r.1, HPos::Right, x1 as i32),
        ] {
            root.draw_text(&label(t), &style(hp), (x, ly))
                .map_err(|e| err(&e))?;
        }
        let name = match (&s.field_name, &s.units) {
            (Some(n), Some(u)) => format!("{n} ({u})"),
            (Some(n), None) => n.clone(),
            (None, Some(u)) => u.clone(),
            (None, None) => String::new(),
        };
        if !name.is_empty() {
            let st = ("sans-serif", px)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Bottom));
            root.draw_text(&name, &st, (((x0 + x1) / 2) as i32, y0 as i32 - 4))
                .map_err(|e| err(&e))?;
        }
        root.present().map_err(|e| err(&e))?;
    }
    Ok((x0, y0, x1, y1))
}

/// The frame as PNG bytes (8-bit RGB, default compression: deterministic).
pub fn encode_png(frame: &Frame) -> Result<Vec<u8>, RenderError> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, frame.width, frame.height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut wr = enc
            .write_header()
            .map_err(|e| RenderError::Parameter(format!("PNG header: {e}")))?;
        wr.write_image_data(&frame.rgb)
            .map_err(|e| RenderError::Parameter(format!("PNG data: {e}")))?;
    }
    Ok(out)
}

/// Writes the frame as a PNG file, atomically ([`spdeshape_io::write_bytes`]: through a
/// temporary file in the same folder, renamed into place).
pub fn write_png(path: &Path, frame: &Frame) -> Result<(), RenderError> {
    spdeshape_io::write_bytes(path, &encode_png(frame)?).map_err(|e| RenderError::File {
        path: path.to_path_buf(),
        message: e.kind.to_string(),
    })
}

/// A field's values as one number per row: itself for a scalar, the magnitude for a vector.
pub fn scalar_values(field: &spdeshape_mesh::Field) -> Vec<f64> {
    match &field.values {
        spdeshape_mesh::FieldValues::Scalar(v) => v.clone(),
        spdeshape_mesh::FieldValues::Vector { dim, data } => data
            .chunks(*dim)
            .map(|c| c.iter().map(|x| x * x).sum::<f64>().sqrt())
            .collect(),
    }
}
