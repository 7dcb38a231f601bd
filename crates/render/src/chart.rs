//! Charts (plotters, drawn into a [`Frame`] with the embedded font): the one place where
//! the project draws line charts, for the subject report, the cohort classification picture,
//! the AC curves and the GP training curve. Inputs are plain data; callers encode the frame
//! with [`crate::encode_png`] or write it with [`crate::write_png`].
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::{register_font, Frame, RenderError};

/// The drawing area of a chart.
type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

fn err(title: &str) -> impl Fn(&dyn std::fmt::Display) -> RenderError + '_ {
    move |e| RenderError::Parameter(format!("drawing {title}: {e}"))
}

/// A `size` frame drawn by `draw` on a white background.
fn on_frame(
    size: (u32, u32),
    title: &str,
    draw: impl FnOnce(&Area) -> Result<(), RenderError>,
) -> Result<Frame, RenderError> {
    register_font();
    let mut frame = Frame::new(size.0, size.1);
    {
        let root = BitMapBackend::with_buffer(&mut frame.rgb, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(title)(&e))?;
        draw(&root)?;
        root.present().map_err(|e| err(title)(&e))?;
    }
    Ok(frame)
}

/// A named curve of [`lines`] in one colour (RGB).
pub type Curve = (String, [u8; 3], Vec<(f64, f64)>);

/// A line chart of `curves` (`(name, colour, points)`, non-finite points left out) into an
/// 800 × 600 frame, the axes fitted to the points.
///
/// # Errors
/// [`RenderError::Parameter`] when plotters cannot draw.
pub fn lines(
    title: &str,
    x_label: &str,
    y_label: &str,
    curves: &[Curve],
) -> Result<Frame, RenderError> {
    let pts = curves
        .iter()
        .flat_map(|c| c.2.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in pts {
        (x0, x1, y0, y1) = (x0.min(p.0), x1.max(p.0), y0.min(p.1), y1.max(p.1));
    }
    if !(x0 < x1) {
        (x0, x1) = (x0.min(0.0), x0.max(0.0) + 1.0);
    }
    if !(y0 < y1) {
        (y0, y1) = (y0.min(0.0) - 1.0, y0.max(0.0) + 1.0);
    }
    let pad = 0.05 * (y1 - y0);
    on_frame((800, 600), title, |root| {
        let e = err(title);
        let mut c = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
            .map_err(|x| e(&x))?;
        c.configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|x| e(&x))?;
        for (name, colour, p) in curves {
            let col = RGBColor(colour[0], colour[1], colour[2]);
            c.draw_series(LineSeries::new(
                p.iter()
                    .copied()
                    .filter(|q| q.0.is_finite() && q.1.is_finite()),
                col.stroke_width(2),
            ))
            .map_err(|x| e(&x))?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2)));
        }
        c.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|x| e(&x))?;
        Ok(())
    })
}

/// Curves `(name, y)` over `x = 1, 2, ...` into a 900 × 600 frame with a caption, axis
/// names `(x, y)` and a legend (plotters' palette, in order).
///
/// # Errors
/// [`RenderError::Parameter`] when plotters cannot draw.
pub fn curves(
    caption: &str,
    axes: (&str, &str),
    curves: &[(String, Vec<f64>)],
) -> Result<Frame, RenderError> {
    on_frame((900, 600), caption, |root| {
        let err = err(caption);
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

/// One line of the accuracy panel of [`classification`]: `(x, mean, std)` points.
pub type AccuracyLine = (String, Vec<(f64, f64, f64)>);

/// The classification picture, 1400 × 600. Left: the ROC curves `(label, points)` over the
/// chance diagonal. Right: accuracy (mean ± std as error bars) against the landmark count,
/// one line per [`AccuracyLine`].
///
/// # Errors
/// [`RenderError::Parameter`] when plotters cannot draw.
pub fn classification(
    rocs: &[(String, Vec<(f64, f64)>)],
    accuracy: &[AccuracyLine],
) -> Result<Frame, RenderError> {
    let title = "the classification picture";
    on_frame((1400, 600), title, |root| {
        let err = err(title);
        let (left, right) = root.split_horizontally(700);
        let mut roc = ChartBuilder::on(&left)
            .caption(
                "ROC (first repetition, out-of-fold scores)",
                ("sans-serif", 18),
            )
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0f64..1f64, 0f64..1f64)
            .map_err(|e| err(&e))?;
        roc.configure_mesh()
            .x_desc("false positive rate")
            .y_desc("true positive rate")
            .draw()
            .map_err(|e| err(&e))?;
        roc.draw_series(LineSeries::new([(0.0, 0.0), (1.0, 1.0)], BLACK.mix(0.3)))
            .map_err(|e| err(&e))?;
        for (i, (label, points)) in rocs.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            roc.draw_series(LineSeries::new(
                points.iter().copied(),
                color.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
            .label(label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        }
        roc.configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| err(&e))?;
        let lmax = accuracy
            .iter()
            .flat_map(|l| l.1.iter().map(|p| p.0))
            .fold(1.0f64, f64::max);
        let mut acc = ChartBuilder::on(&right)
            .caption(
                "Accuracy against landmarks (mean ± std over repetitions)",
                ("sans-serif", 18),
            )
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0f64..lmax * 1.05, 0f64..1.02f64)
            .map_err(|e| err(&e))?;
        acc.configure_mesh()
            .x_desc("landmarks (0 = all vertices)")
            .y_desc("accuracy")
            .draw()
            .map_err(|e| err(&e))?;
        for (i, (label, pts)) in accuracy.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            acc.draw_series(LineSeries::new(
                pts.iter().map(|p| (p.0, p.1)),
                color.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
            .label(label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
            acc.draw_series(pts.iter().map(|p| {
                ErrorBar::new_vertical(p.0, p.1 - p.2, p.1, p.1 + p.2, color.stroke_width(1), 8)
            }))
            .map_err(|e| err(&e))?;
            acc.draw_series(
                pts.iter()
                    .map(|p| Circle::new((p.0, p.1), 4, color.filled())),
            )
            .map_err(|e| err(&e))?;
        }
        acc.configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(|e| err(&e))?;
        Ok(())
    })
}
