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

/// Distance from `p` to triangle `a b c` (closest-point regions, Ericson 2005 §5.1.5).
pub fn point_triangle(p: &Point, a: &Point, b: &Point, c: &Point) -> f64 {
    dist(p, &closest_on_triangle(p, a, b, c).0)
}

/// The point of triangle `a b c` closest to `p` and its barycentric coordinates
/// `[wa, wb, wc]` (non-negative, summing to 1; a corner or an edge gets zero weights off
/// it), by the closest-point regions of Ericson 2005 §5.1.5. Degenerate triangles are
/// handled by the same regions (a corner or an edge wins).
pub fn closest_on_triangle(p: &Point, a: &Point, b: &Point, c: &Point) -> (Point, [f64; 3]) {
    let ab = sub(b, a);
    let ac = sub(c, a);
    let ap = sub(p, a);
    let d1 = dot(&ab, &ap);
    let d2 = dot(&ac, &ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return (*a, [1.0, 0.0, 0.0]);
    }
    let bp = sub(p, b);
    let d3 = dot(&ab, &bp);
    let d4 = dot(&ac, &bp);
    if d3 >= 0.0 && d4 <= d3 {
        return (*b, [0.0, 1.0, 0.0]);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        let q = [a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]];
        return (q, [1.0 - v, v, 0.0]);
    }
    let cp = sub(p, c);
    let d5 = dot(&ab, &cp);
    let d6 = dot(&ac, &cp);
    if d6 >= 0.0 && d5 <= d6 {
        return (*c, [0.0, 0.0, 1.0]);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        let q = [a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]];
        return (q, [1.0 - w, 0.0, w]);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        let bc = sub(c, b);
        let q = [b[0] + w * bc[0], b[1] + w * bc[1], b[2] + w * bc[2]];
        return (q, [0.0, 1.0 - w, w]);
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    let q = [
        a[0] + ab[0] * v + ac[0] * w,
        a[1] + ab[1] * v + ac[1] * w,
        a[2] + ab[2] * v + ac[2] * w,
    ];
    (q, [1.0 - v - w, v, w])
}

/// Area of triangle `(a, b, c)`: `|(b - a) x (c - a)| / 2`.
#[inline]
pub fn triangle_area(a: &Point, b: &Point, c: &Point) -> f64 {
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
