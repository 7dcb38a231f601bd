//! `spdeshape render` (a PNG of a mesh and a field) and `spdeshape view` (the HTML viewer).
use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::Args;
use spdeshape_io::Data;
use spdeshape_mesh::Point;
use spdeshape_pipeline::picture::{cut_plane, numbers, Shown};
use spdeshape_render::{render, Colormap, RenderSettings, Scene, View};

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
    #[arg(long, value_enum, default_value_t = ColormapArg(spdeshape_render::Colormap::default()))]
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
pub fn load(a: &ShowArgs) -> Result<Shown> {
    Ok(Shown::read(
        &a.mesh,
        a.fields.as_deref(),
        a.landmarks.as_deref(),
    )?)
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
        (None, Some(v)) => Some(v.0.into()),
        (None, None) => None,
    };
    let shown = load(&a.show)?;
    let name = a.field.clone().or_else(|| shown.extra.first().cloned());
    let values = match &name {
        Some(n) => Some(shown.scalar_field(n, &a.show.mesh)?),
        None => None,
    };
    let verts: &[Point] = shown.data.vertices().context("checked by load")?;
    let cut = cut_plane(a.cut.as_deref(), a.cut_plane.as_deref(), verts)?;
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
