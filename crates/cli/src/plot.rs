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
