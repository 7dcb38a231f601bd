//! The software rasteriser: an orthographic camera, z-buffered triangles with a scalar per
//! vertex interpolated per pixel, and shaded sphere impostors for landmarks.
//!
//! Written here rather than taken from a crate: tiny-skia and plotters draw 2D paths without
//! a depth buffer, and the 3D crates (wgpu, three-d, kiss3d) need a GPU or a window. A
//! z-buffer over triangles is about a hundred lines; sequential drawing in triangle order with
//! a strict depth test makes every picture the same bytes on every run.
use spdeshape_mesh::Point;

use crate::colormap::{to8, Colormap};

/// Fraction of the light that does not depend on the surface's angle to the viewer.
pub const AMBIENT: f32 = 0.35;
/// Grey of surfaces without a value (NaN, or no field).
pub const NO_VALUE: f32 = 0.78;

fn sub(a: &Point, b: &Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: &Point, b: &Point) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: &Point, b: &Point) -> Point {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
/// `a / |a|` (`a` itself when it is zero).
pub fn normalize(a: Point) -> Point {
    let n = dot(&a, &a).sqrt();
    if n > 0.0 {
        [a[0] / n, a[1] / n, a[2] / n]
    } else {
        a
    }
}

/// An orthographic camera: `forward` is the viewing direction (from the eye into the scene),
/// `up` the screen's up; a point `p` goes to pixel
/// `(cx + scale·(p − centre)·right, cy − scale·(p − centre)·up)` at depth
/// `(p − centre)·forward` (smaller is nearer).
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    /// Viewing direction, unit.
    pub forward: Point,
    /// Screen up, unit, orthogonal to `forward`.
    pub up: Point,
    /// Screen right, `forward × up`.
    pub right: Point,
    /// The scene point at the projection centre.
    pub centre: Point,
    /// Pixels per scene unit.
    pub scale: f64,
    /// Pixel column of `centre`.
    pub cx: f64,
    /// Pixel row of `centre`.
    pub cy: f64,
}

impl Camera {
    /// Looking along `forward` with `up` (made orthogonal to it), fitting the sphere of
    /// `radius` around `centre` into `width × height` pixels (90 % of the smaller side).
    pub fn fit(
        forward: Point,
        up: Point,
        centre: Point,
        radius: f64,
        width: u32,
        height: u32,
    ) -> Self {
        let f = normalize(forward);
        let mut u = sub(&up, &{
            let d = dot(&up, &f);
            [f[0] * d, f[1] * d, f[2] * d]
        });
        if dot(&u, &u) < 1e-24 {
            // up parallel to forward: any orthogonal direction
            u = if f[2].abs() < 0.9 {
                [0.0, 0.0, 1.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            let d = dot(&u, &f);
            u = sub(&u, &[f[0] * d, f[1] * d, f[2] * d]);
        }
        let u = normalize(u);
        let r = normalize(cross(&f, &u));
        let side = width.min(height) as f64;
        let radius = if radius > 0.0 && radius.is_finite() {
            radius
        } else {
            1.0
        };
        Camera {
            forward: f,
            up: u,
            right: r,
            centre,
            scale: 0.45 * side / radius,
            cx: width as f64 / 2.0,
            cy: height as f64 / 2.0,
        }
    }

    /// `(column, row, depth)` of `p`.
    pub fn project(&self, p: &Point) -> [f64; 3] {
        let d = sub(p, &self.centre);
        [
            self.cx + self.scale * dot(&d, &self.right),
            self.cy - self.scale * dot(&d, &self.up),
            dot(&d, &self.forward),
        ]
    }
}

/// An image being drawn: RGB bytes, a depth per pixel and the field value seen at each pixel
/// (NaN on the background, on landmarks and where the surface has no value).
#[derive(Clone, Debug)]
pub struct Frame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width · height · 3` bytes, row-major from the top.
    pub rgb: Vec<u8>,
    /// Depth of the nearest surface per pixel (`+inf` on the background).
    pub depth: Vec<f32>,
    /// The field value per pixel.
    pub value: Vec<f32>,
}

impl Frame {
    /// A white frame.
    pub fn new(width: u32, height: u32) -> Self {
        let n = width as usize * height as usize;
        Frame {
            width,
            height,
            rgb: vec![255; 3 * n],
            depth: vec![f32::INFINITY; n],
            value: vec![f32::NAN; n],
        }
    }

    /// Pixels covered by a surface or a landmark.
    pub fn covered(&self) -> usize {
        self.depth.iter().filter(|d| d.is_finite()).count()
    }
}

/// What to draw of a triangle set.
pub struct Surface<'a> {
    /// Vertex positions.
    pub vertices: &'a [Point],
    /// Triangles (any orientation: both sides are lit).
    pub triangles: &'a [[u32; 3]],
    /// One value per vertex, or none (a grey surface).
    pub values: Option<&'a [f64]>,
    /// Per-vertex normals (unit), same length as `vertices`.
    pub normals: &'a [Point],
}

/// Area-weighted vertex normals of a triangle set (zero for unused vertices).
pub fn vertex_normals(vertices: &[Point], triangles: &[[u32; 3]]) -> Vec<Point> {
    let mut n = vec![[0.0; 3]; vertices.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| vertices[i as usize]);
        let f = cross(&sub(&b, &a), &sub(&c, &a));
        for &i in t {
            for k in 0..3 {
                n[i as usize][k] += f[k];
            }
        }
    }
    n.into_iter().map(normalize).collect()
}

/// Draws `s` into `frame`: values mapped through `map` over `range` (`(lo, hi)`, `lo < hi`),
/// lit by a light at the eye (`AMBIENT + (1 − AMBIENT)·|n·forward|`).
pub fn draw_surface(
    frame: &mut Frame,
    cam: &Camera,
    s: &Surface<'_>,
    map: Colormap,
    range: (f64, f64),
) {
    let (w, h) = (frame.width as i64, frame.height as i64);
    let proj: Vec<[f64; 3]> = s.vertices.iter().map(|p| cam.project(p)).collect();
    let span = range.1 - range.0;
    for t in s.triangles {
        let [i0, i1, i2] = t.map(|i| i as usize);
        let (p0, p1, p2) = (proj[i0], proj[i1], proj[i2]);
        let area = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
        if area == 0.0 || !area.is_finite() {
            continue;
        }
        let x0 = p0[0].min(p1[0]).min(p2[0]).floor().max(0.0) as i64;
        let x1 = (p0[0].max(p1[0]).max(p2[0]).ceil() as i64).min(w - 1);
        let y0 = p0[1].min(p1[1]).min(p2[1]).floor().max(0.0) as i64;
        let y1 = (p0[1].max(p1[1]).max(p2[1]).ceil() as i64).min(h - 1);
        for y in y0..=y1 {
            let py = y as f64 + 0.5;
            for x in x0..=x1 {
                let px = x as f64 + 0.5;
                let b0 = ((p1[0] - px) * (p2[1] - py) - (p1[1] - py) * (p2[0] - px)) / area;
                let b1 = ((p2[0] - px) * (p0[1] - py) - (p2[1] - py) * (p0[0] - px)) / area;
                let b2 = 1.0 - b0 - b1;
                if b0 < 0.0 || b1 < 0.0 || b2 < 0.0 {
                    continue;
                }
                let z = (b0 * p0[2] + b1 * p1[2] + b2 * p2[2]) as f32;
                let k = (y * w + x) as usize;
                if !(z < frame.depth[k]) {
                    continue;
                }
                frame.depth[k] = z;
                let n = normalize([0, 1, 2].map(|c| {
                    b0 * s.normals[i0][c] + b1 * s.normals[i1][c] + b2 * s.normals[i2][c]
                }));
                let light = AMBIENT + (1.0 - AMBIENT) * dot(&n, &cam.forward).abs() as f32;
                let v = s
                    .values
                    .map(|v| b0 * v[i0] + b1 * v[i1] + b2 * v[i2])
                    .unwrap_or(f64::NAN);
                let c = if v.is_finite() {
                    map.rgb((v - range.0) / span)
                } else {
                    [NO_VALUE; 3]
                };
                frame.value[k] = v as f32;
                for ch in 0..3 {
                    frame.rgb[3 * k + ch] = to8(c[ch] * light);
                }
            }
        }
    }
}

/// Draws a shaded sphere of `radius` (scene units) at `centre` in `colour`; returns its
/// centre pixel `(column, row)`.
pub fn draw_sphere(
    frame: &mut Frame,
    cam: &Camera,
    centre: &Point,
    radius: f64,
    colour: [f32; 3],
) -> (f64, f64) {
    let c = cam.project(centre);
    let pr = radius * cam.scale;
    let (w, h) = (frame.width as i64, frame.height as i64);
    let x0 = ((c[0] - pr).floor() as i64).max(0);
    let x1 = ((c[0] + pr).ceil() as i64).min(w - 1);
    let y0 = ((c[1] - pr).floor() as i64).max(0);
    let y1 = ((c[1] + pr).ceil() as i64).min(h - 1);
    for y in y0..=y1 {
        for x in x0..=x1 {
            let dx = (x as f64 + 0.5 - c[0]) / pr;
            let dy = (y as f64 + 0.5 - c[1]) / pr;
            let d2 = dx * dx + dy * dy;
            if d2 > 1.0 {
                continue;
            }
            let nz = (1.0 - d2).sqrt();
            let z = (c[2] - radius * nz) as f32;
            let k = (y * w + x) as usize;
            if !(z < frame.depth[k]) {
                continue;
            }
            frame.depth[k] = z;
            frame.value[k] = f32::NAN;
            let light = AMBIENT + (1.0 - AMBIENT) * nz as f32;
            for ch in 0..3 {
                frame.rgb[3 * k + ch] = to8(colour[ch] * light);
            }
        }
    }
    (c[0], c[1])
}
