//! PNG pictures with plotters: the embedded font, and the write through a temporary file
//! renamed into place (no partial picture is ever left).
use std::path::Path;

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The drawing area of a bitmap picture.
pub type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// Turns a plotters error into one line naming the picture.
pub fn err(path: &Path) -> impl Fn(&dyn std::fmt::Display) -> anyhow::Error + '_ {
    move |e| anyhow::anyhow!("drawing {}: {e}", path.display())
}

/// Draws a `size` picture with `draw` and writes it to `path` atomically.
pub fn write_png(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&Area) -> Result<()>,
) -> Result<()> {
    spdeshape_render::register_font();
    // The bitmap backend writes by name: a registered temporary (removed if anything fails
    // or the process is interrupted), then one rename.
    let tmp = spdeshape_io::cleanup::TempFile::beside(path, ".png")
        .map_err(|e| anyhow::anyhow!("cannot write {}: {e}", path.display()))?;
    let tmp_path = tmp.path().to_path_buf();
    {
        let root = BitMapBackend::new(&tmp_path, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(path)(&e))?;
        draw(&root)?;
        root.present().map_err(|e| err(path)(&e))?;
    }
    spdeshape_io::cleanup::persist_all(vec![(tmp, path.to_path_buf())])
        .map_err(|(e, p)| anyhow::anyhow!("cannot write {}: {e}", p.display()))?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o644))?;
    }
    Ok(())
}

/// Line curves `(name, y)` over `x = 1, 2, ...` into a 900 × 600 PNG with a caption, axis
/// names `(x, y)` and a legend (written to a temporary file, then renamed into place).
pub fn curves(
    path: &Path,
    caption: &str,
    axes: (&str, &str),
    curves: &[(String, Vec<f64>)],
) -> Result<()> {
    write_png(path, (900, 600), |root| {
        let err = err(path);
        let n = curves.iter().map(|c| c.1.len()).max().unwrap_or(1).max(2);
        let (lo, hi) = curves
            .iter()
            .flat_map(|c| c.1.iter().copied().filter(|x| x.is_finite()))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
        let (lo, hi) = if lo < hi { (lo, hi) } else { (0.0, 1.0) };
        let mut chart = ChartBuilder::on(root)
            .caption(caption, ("sans-serif", 20))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(1f64..n as f64, lo..hi + 0.02 * (hi - lo))
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc(axes.0)
            .y_desc(axes.1)
            .draw()
            .map_err(|e| err(&e))?;
        for (i, (name, c)) in curves.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    c.iter().enumerate().map(|(k, &y)| ((k + 1) as f64, y)),
                    color.stroke_width(2),
                ))
                .map_err(|e| err(&e))?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| err(&e))?;
        Ok(())
    })
}
