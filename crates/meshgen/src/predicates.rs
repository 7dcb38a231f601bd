//! Exact intersection tests for triangles, on Shewchuk's adaptive predicates (`robust`).
//!
//! Every answer is exact for the `f64` inputs: no epsilon. Triangles that share vertices
//! (by index) are tested for contact *other than* through what they share, so a manifold
//! mesh's neighbouring faces never count as intersecting, while a fold (two faces on one
//! edge lying flat on each other) does.

use robust::{orient2d, orient3d, Coord, Coord3D};
use spdeshape_mesh::Point;

#[inline]
fn c3(p: &Point) -> Coord3D<f64> {
    Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

/// Shewchuk's error bound of the plain `orient3d` determinant, `(7 + 56ε)ε` with
/// `ε = 2⁻⁵³`: a determinant larger than this times its permanent has the exact sign.
const O3D_ERRBOUND_A: f64 = (7.0 + 56.0 * f64::EPSILON / 2.0) * (f64::EPSILON / 2.0);

/// Sign of `orient3d(a, b, c, d)`: +1, 0 or -1 (positive when `d` lies below the plane
/// through `a b c`, seen with `a b c` counter-clockwise).
///
/// Shewchuk's static filter first (the determinant in floating point, certain when it
/// exceeds `O3D_ERRBOUND_A` times its permanent), then `robust`'s adaptive exact
/// predicate: the sign is always the exact one, and most calls (points not nearly
/// coplanar) stop at the filter without the call and conversions.
#[inline]
pub fn orient(a: &Point, b: &Point, c: &Point, d: &Point) -> i8 {
    let (adx, bdx, cdx) = (a[0] - d[0], b[0] - d[0], c[0] - d[0]);
    let (ady, bdy, cdy) = (a[1] - d[1], b[1] - d[1], c[1] - d[1]);
    let (adz, bdz, cdz) = (a[2] - d[2], b[2] - d[2], c[2] - d[2]);
    let (bdxcdy, cdxbdy) = (bdx * cdy, cdx * bdy);
    let (cdxady, adxcdy) = (cdx * ady, adx * cdy);
    let (adxbdy, bdxady) = (adx * bdy, bdx * ady);
    let det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    let permanent = (bdxcdy.abs() + cdxbdy.abs()) * adz.abs()
        + (cdxady.abs() + adxcdy.abs()) * bdz.abs()
        + (adxbdy.abs() + bdxady.abs()) * cdz.abs();
    let bound = O3D_ERRBOUND_A * permanent;
    if det > bound {
        return 1;
    }
    if -det > bound {
        return -1;
    }
    let v = orient3d(c3(a), c3(b), c3(c), c3(d));
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

/// The coordinate plane to project exactly coplanar points on: drop the axis along which
/// the triangle's normal is largest (the projection keeps orientation up to one sign).
fn drop_axis(a: &Point, b: &Point, c: &Point) -> usize {
    let u = spdeshape_mesh::vec3::sub(b, a);
    let v = spdeshape_mesh::vec3::sub(c, a);
    let n = spdeshape_mesh::vec3::cross(&u, &v);
    let (x, y, z) = (n[0].abs(), n[1].abs(), n[2].abs());
    if x >= y && x >= z {
        0
    } else if y >= z {
        1
    } else {
        2
    }
}

#[inline]
fn c2(p: &Point, drop: usize) -> Coord<f64> {
    match drop {
        0 => Coord { x: p[1], y: p[2] },
        1 => Coord { x: p[2], y: p[0] },
        _ => Coord { x: p[0], y: p[1] },
    }
}

#[inline]
fn o2(a: &Point, b: &Point, c: &Point, drop: usize) -> i8 {
    let v = orient2d(c2(a, drop), c2(b, drop), c2(c, drop));
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

/// Closed 2-D segment-segment test on the projection `drop` (points exactly coplanar).
fn seg_seg_2d(a: &Point, b: &Point, c: &Point, d: &Point, drop: usize) -> bool {
    let d1 = o2(a, b, c, drop);
    let d2 = o2(a, b, d, drop);
    let d3 = o2(c, d, a, drop);
    let d4 = o2(c, d, b, drop);
    if d1 * d2 < 0 && d3 * d4 < 0 {
        return true;
    }
    let on = |p: &Point, q: &Point, r: &Point| -> bool {
        // r collinear with p q: inside the segment's box (exact comparisons).
        let (pp, qq, rr) = (c2(p, drop), c2(q, drop), c2(r, drop));
        rr.x >= pp.x.min(qq.x)
            && rr.x <= pp.x.max(qq.x)
            && rr.y >= pp.y.min(qq.y)
            && rr.y <= pp.y.max(qq.y)
    };
    (d1 == 0 && on(a, b, c))
        || (d2 == 0 && on(a, b, d))
        || (d3 == 0 && on(c, d, a))
        || (d4 == 0 && on(c, d, b))
}

/// Closed 2-D point-in-triangle test on the projection `drop`.
fn point_in_tri_2d(p: &Point, t: [&Point; 3], drop: usize) -> bool {
    let s0 = o2(t[0], t[1], p, drop);
    let s1 = o2(t[1], t[2], p, drop);
    let s2 = o2(t[2], t[0], p, drop);
    let has_neg = s0 < 0 || s1 < 0 || s2 < 0;
    let has_pos = s0 > 0 || s1 > 0 || s2 > 0;
    !(has_neg && has_pos)
}

/// Whether the closed segment `a b` meets the closed triangle `t` (exact).
///
/// A degenerate (zero-area) triangle is treated as its three edges.
pub fn segment_meets_triangle(a: &Point, b: &Point, t: [&Point; 3]) -> bool {
    let sa = orient(t[0], t[1], t[2], a);
    let sb = orient(t[0], t[1], t[2], b);
    if sa * sb > 0 {
        return false;
    }
    if sa == 0 && sb == 0 {
        // Coplanar (or the triangle is degenerate): decide in the plane.
        let drop = drop_axis(t[0], t[1], t[2]);
        if orient_is_degenerate(t) {
            return segment_meets_degenerate(a, b, t);
        }
        return point_in_tri_2d(a, t, drop)
            || point_in_tri_2d(b, t, drop)
            || seg_seg_2d(a, b, t[0], t[1], drop)
            || seg_seg_2d(a, b, t[1], t[2], drop)
            || seg_seg_2d(a, b, t[2], t[0], drop);
    }
    // The segment crosses (or touches) the plane at one point; it lies in the triangle iff
    // the line a b passes on the same side of all three edges (zeros are the boundary).
    let s0 = orient(a, b, t[0], t[1]);
    let s1 = orient(a, b, t[1], t[2]);
    let s2 = orient(a, b, t[2], t[0]);
    let has_neg = s0 < 0 || s1 < 0 || s2 < 0;
    let has_pos = s0 > 0 || s1 > 0 || s2 > 0;
    !(has_neg && has_pos)
}

/// Whether the three points are collinear (the triangle has zero area), exactly.
fn orient_is_degenerate(t: [&Point; 3]) -> bool {
    (0..3).all(|drop| o2(t[0], t[1], t[2], drop) == 0)
}

fn segment_meets_degenerate(a: &Point, b: &Point, t: [&Point; 3]) -> bool {
    // Both a and b lie in every plane through the collinear t: test the segment against
    // the triangle's edges as 3-D segments on every projection where they are not points.
    (0..3).any(|e| {
        let (p, q) = (t[e], t[(e + 1) % 3]);
        // Coplanar segments: a b p q all lie in one plane (they span at most a plane).
        if orient(a, b, p, q) != 0 {
            return false;
        }
        (0..3).all(|drop| seg_seg_2d(a, b, p, q, drop))
    })
}

/// Whether triangles `t` and `u` intersect beyond the vertices they share.
///
/// `shared` lists the shared vertices as (position in `t`, position in `u`) pairs, as
/// found by comparing vertex indices (0, 1 or 2 of them; 3 means a duplicated face, which
/// is always reported). With no shared vertex this is the closed test: touching counts.
pub fn triangles_intersect(t: [&Point; 3], u: [&Point; 3], shared: &[(usize, usize)]) -> bool {
    match shared.len() {
        0 => {
            // Either triangle strictly on one side of the other's plane: apart (the common
            // exit, three orientations instead of the edge tests' twelve).
            let apart = |a: [&Point; 3], b: [&Point; 3]| {
                let s = b.map(|p| orient(a[0], a[1], a[2], p));
                (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0)
            };
            if apart(t, u) || apart(u, t) {
                return false;
            }
            (0..3).any(|e| segment_meets_triangle(t[e], t[(e + 1) % 3], u))
                || (0..3).any(|e| segment_meets_triangle(u[e], u[(e + 1) % 3], t))
        }
        1 => {
            // Their intersection is convex and contains the shared vertex v; it is more than
            // v iff the edge of one opposite v meets the other triangle.
            let (i, j) = shared[0];
            segment_meets_triangle(t[(i + 1) % 3], t[(i + 2) % 3], u)
                || segment_meets_triangle(u[(j + 1) % 3], u[(j + 2) % 3], t)
        }
        2 => {
            // Sharing the edge p q: only a flat fold (the third vertices coplanar with the
            // edge and on the same side of it) overlaps.
            let i0 = shared[0].0;
            let i1 = shared[1].0;
            let p = t[i0];
            let q = t[i1];
            let r = t[3 - i0 - i1];
            let s = u[3 - shared[0].1 - shared[1].1];
            if orient(p, q, r, s) != 0 {
                return false;
            }
            let drop = drop_axis(p, q, r);
            let a = o2(p, q, r, drop);
            let b = o2(p, q, s, drop);
            // A zero here is a degenerate (collinear) face: reported, never hidden.
            a == 0 || b == 0 || a == b
        }
        _ => true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [Point; 3] {
        [a, b, c]
    }
    fn r(t: &[Point; 3]) -> [&Point; 3] {
        [&t[0], &t[1], &t[2]]
    }

    #[test]
    fn the_filtered_orientation_is_the_exact_one() {
        // Random points, points nearly on the plane (the filter's uncertain band) and exactly
        // coplanar ones: the sign always equals the adaptive exact predicate's.
        use rand::{Rng, SeedableRng};
        let exact = |a: &Point, b: &Point, c: &Point, d: &Point| {
            let v = orient3d(c3(a), c3(b), c3(c), c3(d));
            (v > 0.0) as i8 - (v < 0.0) as i8
        };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut p = || -> Point {
            [
                rng.random_range(-50.0..50.0),
                rng.random_range(-50.0..50.0),
                rng.random_range(-50.0..50.0),
            ]
        };
        let (mut zeros, mut near) = (0, 0);
        for k in 0..20_000 {
            let (a, b, c) = (p(), p(), p());
            let d = match k % 3 {
                0 => p(),
                _ => {
                    let (s, t) = ((k % 7) as f64 / 7.0, (k % 11) as f64 / 11.0);
                    let e = if k % 3 == 1 {
                        1e-13 * (k % 5) as f64
                    } else {
                        0.0
                    };
                    let mut d = [0.0; 3];
                    for i in 0..3 {
                        d[i] = a[i] + s * (b[i] - a[i]) + t * (c[i] - a[i]) + e;
                    }
                    near += 1;
                    d
                }
            };
            let want = exact(&a, &b, &c, &d);
            zeros += (want == 0) as usize;
            assert_eq!(orient(&a, &b, &c, &d), want, "{a:?} {b:?} {c:?} {d:?}");
        }
        // Integer points on one plane are exactly coplanar.
        for k in 0..1000 {
            let q = |i: i32, j: i32| -> Point { [i as f64, j as f64, (3 * i - 2 * j + k) as f64] };
            let (a, b, c, d) = (q(0, 0), q(k, 1), q(-1, k), q(k - 3, 2 * k));
            assert_eq!(exact(&a, &b, &c, &d), 0);
            assert_eq!(orient(&a, &b, &c, &d), 0);
            zeros += 1;
        }
        assert!(zeros > 1000 && near > 10_000, "{zeros} {near}");
    }

    #[test]
    fn crossing_and_separate() {
        let a = tri([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let b = tri([0.2, 0.2, -1.0], [0.2, 0.2, 1.0], [0.3, 0.25, 1.0]);
        assert!(triangles_intersect(r(&a), r(&b), &[]));
        let c = tri([0.2, 0.2, 0.5], [0.2, 0.3, 1.0], [0.3, 0.25, 1.0]);
        assert!(!triangles_intersect(r(&a), r(&c), &[]));
        // Touching at one point counts when nothing is shared.
        let d = tri([1.0, 0.0, 0.0], [2.0, 0.0, 1.0], [2.0, 1.0, 1.0]);
        assert!(triangles_intersect(r(&a), r(&d), &[]));
        // Coplanar overlap and coplanar disjoint.
        let e = tri([0.1, 0.1, 0.0], [2.0, 0.1, 0.0], [0.1, 2.0, 0.0]);
        assert!(triangles_intersect(r(&a), r(&e), &[]));
        let f = tri([1.0, 1.0, 0.0], [2.0, 1.0, 0.0], [1.0, 2.0, 0.0]);
        assert!(!triangles_intersect(r(&a), r(&f), &[]));
    }

    #[test]
    fn shared_vertex_and_edge() {
        let o = [0.0, 0.0, 0.0];
        let a = tri(o, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        // Neighbour in a fan: meets only at o.
        let b = tri(o, [0.0, -1.0, 0.0], [-1.0, 0.0, 0.5]);
        assert!(!triangles_intersect(r(&a), r(&b), &[(0, 0)]));
        // Through the other one: its opposite edge pierces a.
        let c = tri(o, [0.3, 0.3, 1.0], [0.3, 0.3, -1.0]);
        assert!(triangles_intersect(r(&a), r(&c), &[(0, 0)]));
        // Flat overlap at a shared vertex.
        let d = tri(o, [0.5, 0.1, 0.0], [0.1, 0.5, 0.0]);
        assert!(triangles_intersect(r(&a), r(&d), &[(0, 0)]));
        // Shared edge: a hinge is fine, a flat fold is not.
        let e = tri(o, [1.0, 0.0, 0.0], [0.5, -0.5, 0.3]);
        assert!(!triangles_intersect(r(&a), r(&e), &[(0, 0), (1, 1)]));
        let f = tri(o, [1.0, 0.0, 0.0], [0.2, 0.5, 0.0]);
        assert!(triangles_intersect(r(&a), r(&f), &[(0, 0), (1, 1)]));
        let g = tri(o, [1.0, 0.0, 0.0], [0.2, -0.5, 0.0]);
        assert!(!triangles_intersect(r(&a), r(&g), &[(0, 0), (1, 1)]));
    }
}
