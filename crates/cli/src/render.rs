//! `spdeshape render` (a PNG of a mesh and a field) and `spdeshape view` (the HTML viewer).
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Args;
use spdeshape_io::{Data, ReadOptions};
use spdeshape_mesh::Point;
use spdeshape_render::{render, Colormap, Plane, RenderSettings, Scene, View};

use crate::args::{ColormapArg, ViewArg};

/// Options shared by `render` and `view`: the mesh and what to show on it.
#[derive(Args, Clone, Debug)]
pub struct ShowArgs {
    /// Mesh file (triangle surface or tet mesh; any format with or without fields).
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// A file with per-vertex fields for the mesh (a mesh file with point data, .npy, .tsv,
    /// .curv, .shape.gii); its fields are added to the mesh's own.
    #[arg(long)]
    pub fields: Option<PathBuf>,
    /// Landmark table (.tsv with a vertex column, as `landmarks` writes it).
    #[arg(long)]
    pub landmarks: Option<PathBuf>,
}

/// Options of `spdeshape render`.
#[derive(Args)]
pub struct RenderArgs {
    #[command(flatten)]
    show: ShowArgs,
    /// The point field to colour by (default: the first field of --fields, else none).
    #[arg(long)]
    field: Option<String>,
    /// Units shown after the field's name on the colour bar.
    #[arg(long)]
    units: Option<String>,
    /// Named view (RAS coordinates; lateral and medial from the side of the mesh's centroid).
    #[arg(long, value_enum)]
    view: Option<ViewArg>,
    /// View from azimuth,elevation in degrees (z up), instead of --view.
    #[arg(
        long,
        value_name = "AZ,EL",
        allow_hyphen_values = true,
        conflicts_with = "view"
    )]
    camera: Option<String>,
    /// Cut a tet mesh by the plane AXIS=VALUE (x=0.3, an absolute coordinate) or
    /// AXIS=PERCENT% (y=50%, across the bounding box); shows the part below the plane closed
    /// by the section, seen facing the cut.
    #[arg(long, value_name = "AXIS=VALUE", conflicts_with = "cut_plane")]
    cut: Option<String>,
    /// Cut by the plane through point P with normal N: PX,PY,PZ,NX,NY,NZ.
    #[arg(long, value_name = "P,N", allow_hyphen_values = true)]
    cut_plane: Option<String>,
    /// With a cut, draw the section alone.
    #[arg(long)]
    section_only: bool,
    /// Colour map.
    #[arg(long, value_enum, default_value = "viridis")]
    colormap: ColormapArg,
    /// Value range A,B of the colour map (default: the values drawn, min to max).
    #[arg(long, value_name = "A,B", allow_hyphen_values = true)]
    range: Option<String>,
    /// Picture size, WIDTHxHEIGHT.
    #[arg(long, default_value = "1600x1200")]
    size: String,
    /// Output PNG.
    #[arg(short, long)]
    output: PathBuf,
}

/// The mesh, its fields and its landmarks, read and checked.
pub struct Shown {
    /// The mesh data (triangle or tet mesh) with the fields of --fields added.
    pub data: Data,
    /// Landmark vertices, in order.
    pub landmarks: Vec<usize>,
    /// The names of the fields --fields added, in its order.
    pub extra: Vec<String>,
}

fn numbers(s: &str, n: usize, what: &str) -> Result<Vec<f64>> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("{what} {s:?}: expected {n} comma-separated numbers"))?;
    if v.len() != n || v.iter().any(|x| !x.is_finite()) {
        bail!("{what} {s:?}: expected {n} comma-separated finite numbers");
    }
    Ok(v)
}

/// Reads the mesh, adds the fields of `--fields`, reads the landmarks.
pub fn load(a: &ShowArgs) -> Result<Shown> {
    let mut data = spdeshape_io::read(&a.mesh, &ReadOptions::default())?.data;
    let n = match &data {
        Data::Tri(m) => m.n_vertices(),
        Data::Tet(m) => m.n_vertices(),
        other => bail!(
            "{}: pictures need a triangle or tetrahedral mesh, the file holds a {}",
            a.mesh.display(),
            other.kind_name()
        ),
    };
    let mut extra = Vec::new();
    if let Some(f) = &a.fields {
        let file = spdeshape_io::read(f, &ReadOptions::default())?.data;
        let fields = file.point_fields();
        if fields.is_empty() {
            bail!("{}: holds no per-vertex field", f.display());
        }
        if fields.rows() != n {
            bail!(
                "{}: its fields have {} rows but {} has {n} vertices; give fields of this mesh",
                f.display(),
                fields.rows(),
                a.mesh.display()
            );
        }
        let own = data.point_fields_mut().context("checked above")?;
        for field in fields.iter() {
            own.remove(&field.name);
            extra.push(field.name.clone());
            own.insert(field.clone())
                .with_context(|| format!("{}: field {:?}", f.display(), field.name))?;
        }
    }
    let landmarks = match &a.landmarks {
        Some(p) => spdeshape_pipeline::read_selection(p, n)?,
        None => Vec::new(),
    };
    Ok(Shown {
        data,
        landmarks,
        extra,
    })
}

/// A scalar point field by name (a vector field's magnitude).
pub fn scalar_field(data: &Data, name: &str, mesh: &Path) -> Result<Vec<f64>> {
    let f = data.point_fields().get(name).with_context(|| {
        let names: Vec<&str> = data
            .point_fields()
            .iter()
            .map(|f| f.name.as_str())
            .collect();
        format!(
            "{}: no point field {name:?}; the fields are: {}",
            mesh.display(),
            if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            }
        )
    })?;
    Ok(spdeshape_render::html::scalar_values(f))
}

fn plane(a: &RenderArgs, data: &Data) -> Result<Option<Plane>> {
    if let Some(p) = &a.cut_plane {
        let v = numbers(p, 6, "--cut-plane")?;
        if v[3..].iter().all(|&x| x == 0.0) {
            bail!("--cut-plane {p:?}: the normal is zero");
        }
        return Ok(Some(Plane {
            point: [v[0], v[1], v[2]],
            normal: [v[3], v[4], v[5]],
        }));
    }
    let Some(c) = &a.cut else { return Ok(None) };
    let (axis, value) = c
        .split_once('=')
        .with_context(|| format!("--cut {c:?}: write AXIS=VALUE, e.g. x=0.3 or z=50%"))?;
    let k = match axis.trim() {
        "x" => 0,
        "y" => 1,
        "z" => 2,
        other => bail!("--cut {c:?}: the axis {other:?} is not x, y or z"),
    };
    let verts = data.vertices().context("checked by load")?;
    let at = match value.trim().strip_suffix('%') {
        Some(pct) => {
            let f: f64 = pct
                .trim()
                .parse()
                .with_context(|| format!("--cut {c:?}: bad percentage"))?;
            let lo = verts.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
            let hi = verts.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
            lo + f / 100.0 * (hi - lo)
        }
        None => value
            .trim()
            .parse()
            .with_context(|| format!("--cut {c:?}: bad value"))?,
    };
    if !at.is_finite() {
        bail!("--cut {c:?}: the value is not finite");
    }
    let mut point = [0.0; 3];
    point[k] = at;
    let mut normal = [0.0; 3];
    normal[k] = 1.0;
    Ok(Some(Plane { point, normal }))
}

/// `spdeshape render`.
pub fn run(a: RenderArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let (w, h) = a
        .size
        .split_once('x')
        .and_then(|(w, h)| Some((w.trim().parse::<u32>().ok()?, h.trim().parse::<u32>().ok()?)))
        .with_context(|| format!("--size {:?}: write WIDTHxHEIGHT, e.g. 1600x1200", a.size))?;
    let range = match &a.range {
        Some(r) => {
            let v = numbers(r, 2, "--range")?;
            Some((v[0], v[1]))
        }
        None => None,
    };
    let view = match (&a.camera, a.view) {
        (Some(c), _) => {
            let v = numbers(c, 2, "--camera")?;
            Some(View::Angles {
                azimuth: v[0],
                elevation: v[1],
            })
        }
        (None, Some(v)) => Some(v.into()),
        (None, None) => None,
    };
    let shown = load(&a.show)?;
    let name = a.field.clone().or_else(|| shown.extra.first().cloned());
    let values = match &name {
        Some(n) => Some(scalar_field(&shown.data, n, &a.show.mesh)?),
        None => None,
    };
    let cut = plane(&a, &shown.data)?;
    let scene = match &shown.data {
        Data::Tri(m) => {
            if cut.is_some() {
                bail!(
                    "--cut needs a tet mesh; {} is a triangle surface",
                    a.show.mesh.display()
                );
            }
            Scene::of_tri(m, values.as_deref())
        }
        Data::Tet(m) => Scene::of_tet(m, values.as_deref(), cut, a.section_only),
        _ => unreachable!("checked by load"),
    }
    .with_context(|| a.show.mesh.display().to_string())?;
    let verts: &[Point] = shown.data.vertices().context("checked by load")?;
    let s = RenderSettings {
        width: w,
        height: h,
        view,
        colormap: Colormap::from(a.colormap),
        range,
        field_name: name.clone(),
        units: a.units.clone(),
        landmarks: shown.landmarks.iter().map(|&i| verts[i]).collect(),
    };
    let r = render(&scene, &s).with_context(|| a.show.mesh.display().to_string())?;
    spdeshape_render::write_png(&a.output, &r.frame)?;
    if !quiet {
        let grey = if values.is_some() {
            let n = values
                .as_ref()
                .map_or(0, |v| v.iter().filter(|x| x.is_nan()).count());
            if n > 0 {
                format!(", {n} vertices without a value drawn grey")
            } else {
                String::new()
            }
        } else {
            String::new()
        };
        println!(
            "{}: {}x{} picture of {}{}{}{}",
            a.output.display(),
            w,
            h,
            a.show.mesh.display(),
            name.map(|n| format!(" coloured by {n}"))
                .unwrap_or_default(),
            if shown.landmarks.is_empty() {
                String::new()
            } else {
                format!(" with {} landmarks", shown.landmarks.len())
            },
            grey
        );
    }
    Ok(())
}

/// Options of `spdeshape view`.
#[derive(Args)]
pub struct ViewArgs {
    #[command(flatten)]
    show: ShowArgs,
    /// Output HTML file.
    #[arg(short, long)]
    output: PathBuf,
}

/// `spdeshape view`.
pub fn view(a: ViewArgs, quiet: bool) -> Result<()> {
    crate::args::output_dir_exists(&a.output)?;
    let shown = load(&a.show)?;
    let title = a
        .show
        .mesh
        .file_name()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    let page = match &shown.data {
        Data::Tri(m) => spdeshape_render::html::tri_page(m, &shown.landmarks, title),
        Data::Tet(m) => spdeshape_render::html::tet_page(m, &shown.landmarks, title),
        _ => unreachable!("checked by load"),
    }
    .with_context(|| a.show.mesh.display().to_string())?;
    spdeshape_io::write_bytes(&a.output, page.as_bytes())?;
    if !quiet {
        println!(
            "{}: viewer of {} ({:.1} MB, {} fields{})",
            a.output.display(),
            a.show.mesh.display(),
            page.len() as f64 / 1e6,
            shown.data.point_fields().len(),
            if shown.landmarks.is_empty() {
                String::new()
            } else {
                format!(", {} landmarks", shown.landmarks.len())
            }
        );
    }
    Ok(())
}
