//! Small vector helpers and element measures (shared by all mesh types, and re-exported as
//! [`crate::vec3`] for the crates above).
use crate::Point;

/// `a − b`.
#[inline]
pub fn sub(a: &Point, b: &Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
/// `a × b`.
#[inline]
pub fn cross(a: &Point, b: &Point) -> Point {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
/// `a · b`.
#[inline]
pub fn dot(a: &Point, b: &Point) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// `‖a‖`.
#[inline]
pub fn norm(a: &Point) -> f64 {
    dot(a, a).sqrt()
}
/// `‖a − b‖`.
#[inline]
pub fn dist(a: &Point, b: &Point) -> f64 {
    norm(&sub(a, b))
}

/// Area of triangle `(a, b, c)`: `|(b - a) x (c - a)| / 2`.
#[inline]
pub(crate) fn triangle_area(a: &Point, b: &Point, c: &Point) -> f64 {
    0.5 * norm(&cross(&sub(b, a), &sub(c, a)))
}

/// Signed volume `det[b - a, c - a, d - a] / 6`.
#[inline]
pub(crate) fn tet_signed_volume(a: &Point, b: &Point, c: &Point, d: &Point) -> f64 {
    dot(&sub(b, a), &cross(&sub(c, a), &sub(d, a))) / 6.0
}

/// Longest edge of a simplex given by its corners.
pub(crate) fn longest_edge(p: &[&Point]) -> f64 {
    let mut h: f64 = 0.0;
    for i in 0..p.len() {
        for j in i + 1..p.len() {
            h = h.max(dist(p[i], p[j]));
        }
    }
    h
}

/// Axis-aligned bounding box.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct BoundingBox {
    /// Smallest x, y, z.
    pub min: Point,
    /// Largest x, y, z.
    pub max: Point,
}

impl BoundingBox {
    /// `max - min` per axis.
    pub fn extent(&self) -> Point {
        sub(&self.max, &self.min)
    }
    /// Length of the diagonal.
    pub fn diagonal(&self) -> f64 {
        norm(&self.extent())
    }
}

/// The bounding box of a point set; `None` when it is empty.
pub fn bounding_box(points: &[Point]) -> Option<BoundingBox> {
    let first = points.first()?;
    let mut b = BoundingBox {
        min: *first,
        max: *first,
    };
    for p in points {
        for ((lo, hi), x) in b.min.iter_mut().zip(b.max.iter_mut()).zip(p) {
            *lo = lo.min(*x);
            *hi = hi.max(*x);
        }
    }
    Some(b)
}
