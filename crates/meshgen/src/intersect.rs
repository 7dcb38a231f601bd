//! All pairs of faces of a triangle soup that intersect beyond the vertices they share.

use crate::bvh::Bvh;
use crate::predicates::triangles_intersect;
use spdeshape_mesh::{vec3, Point};

/// Every pair `(f, g)`, `f < g`, of faces that intersect other than through shared vertices
/// (shared by index), sorted. Exact (see [`crate::predicates`]). `faces` index `vertices`.
pub fn self_intersections(vertices: &[Point], faces: &[[u32; 3]]) -> Vec<(u32, u32)> {
    let bvh = Bvh::new(vertices, faces);
    bvh.self_pairs(|a, b| {
        let (fa, fb) = (&faces[a as usize], &faces[b as usize]);
        let mut shared = [(0usize, 0usize); 3];
        let mut k = 0;
        for i in 0..3 {
            for j in 0..3 {
                if fa[i] == fb[j] {
                    shared[k] = (i, j);
                    k += 1;
                }
            }
        }
        let p = |f: &[u32; 3]| {
            [
                &vertices[f[0] as usize],
                &vertices[f[1] as usize],
                &vertices[f[2] as usize],
            ]
        };
        triangles_intersect(p(fa), p(fb), &shared[..k])
    })
}

/// Every pair `(f, g)`, `f < g`, of faces that share no vertex and do not intersect but
/// come closer than `ratio` times the mean edge length of the two faces (a near contact that
/// an exact intersection test passes but a tetrahedralizer may not), sorted.
pub fn near_contacts(vertices: &[Point], faces: &[[u32; 3]], ratio: f64) -> Vec<(u32, u32)> {
    let p = |v: u32| &vertices[v as usize];
    let mean_edge: Vec<f64> = faces
        .iter()
        .map(|f| {
            (vec3::dist(p(f[0]), p(f[1]))
                + vec3::dist(p(f[1]), p(f[2]))
                + vec3::dist(p(f[2]), p(f[0])))
                / 3.0
        })
        .collect();
    // Boxes grown by half of each face's separation: two faces closer than the mean of
    // their separations have overlapping boxes.
    let bvh = Bvh::with_margins(vertices, faces, |i| 0.5 * ratio * mean_edge[i]);
    bvh.self_pairs(|a, b| {
        let (fa, fb) = (&faces[a as usize], &faces[b as usize]);
        if fa.iter().any(|v| fb.contains(v)) {
            return false;
        }
        let limit = ratio * 0.5 * (mean_edge[a as usize] + mean_edge[b as usize]);
        let ta = [*p(fa[0]), *p(fa[1]), *p(fa[2])];
        let tb = [*p(fb[0]), *p(fb[1]), *p(fb[2])];
        let d = triangle_distance(&ta, &tb);
        d < limit && !triangles_intersect([&ta[0], &ta[1], &ta[2]], [&tb[0], &tb[1], &tb[2]], &[])
    })
}

/// The distance between two triangles that do not intersect: the least of the distances of
/// each one's corners to the other and of each pair of edges (for intersecting triangles it
/// can exceed 0). Point-triangle distances by [`vec3::point_triangle`], segment distances
/// after Ericson, Real-Time Collision Detection, 5.1.9.
pub fn triangle_distance(a: &[Point; 3], b: &[Point; 3]) -> f64 {
    let mut d = f64::INFINITY;
    for k in 0..3 {
        d = d.min(vec3::point_triangle(&a[k], &b[0], &b[1], &b[2]));
        d = d.min(vec3::point_triangle(&b[k], &a[0], &a[1], &a[2]));
        for l in 0..3 {
            d = d.min(segment_distance(
                &a[k],
                &a[(k + 1) % 3],
                &b[l],
                &b[(l + 1) % 3],
            ));
        }
    }
    d
}

/// The distance between segments `p1 q1` and `p2 q2` (Ericson 5.1.9).
fn segment_distance(p1: &Point, q1: &Point, p2: &Point, q2: &Point) -> f64 {
    let d1 = vec3::sub(q1, p1);
    let d2 = vec3::sub(q2, p2);
    let r = vec3::sub(p1, p2);
    let (a, e, f) = (vec3::dot(&d1, &d1), vec3::dot(&d2, &d2), vec3::dot(&d2, &r));
    let eps = 1e-300;
    let (s, t) = if a <= eps && e <= eps {
        (0.0, 0.0)
    } else if a <= eps {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = vec3::dot(&d1, &r);
        if e <= eps {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = vec3::dot(&d1, &d2);
            let denom = a * e - b * b;
            let mut s = if denom > 0.0 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t = (b * s + f) / e;
            if t < 0.0 {
                t = 0.0;
                s = (-c / a).clamp(0.0, 1.0);
            } else if t > 1.0 {
                t = 1.0;
                s = ((b - c) / a).clamp(0.0, 1.0);
            }
            (s, t)
        }
    };
    let c1 = [p1[0] + d1[0] * s, p1[1] + d1[1] * s, p1[2] + d1[2] * s];
    let c2 = [p2[0] + d2[0] * t, p2[1] + d2[1] * t, p2[2] + d2[2] * t];
    vec3::dist(&c1, &c2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use spdeshape_mesh::shapes::icosphere;

    #[test]
    fn clean_sphere_has_none_and_a_pushed_vertex_is_found() {
        let m = icosphere(3, 1.0);
        assert!(self_intersections(m.vertices(), m.faces()).is_empty());
        // Push one vertex through the opposite side of the sphere.
        let mut v = m.vertices().to_vec();
        v[0] = [-1.3 * v[0][0], -1.3 * v[0][1], -1.3 * v[0][2]];
        let hits = self_intersections(&v, m.faces());
        assert!(!hits.is_empty());
        // Every hit involves a face of vertex 0.
        for (a, b) in hits {
            let fa = m.faces()[a as usize];
            let fb = m.faces()[b as usize];
            assert!(fa.contains(&0) || fb.contains(&0));
        }
    }

    #[test]
    fn two_nested_spheres_do_not_intersect_but_crossing_ones_do() {
        let a = icosphere(2, 1.0);
        let nv = a.n_vertices() as u32;
        let mut v = a.vertices().to_vec();
        let mut f = a.faces().to_vec();
        v.extend(
            a.vertices()
                .iter()
                .map(|p| [0.5 * p[0], 0.5 * p[1], 0.5 * p[2]]),
        );
        f.extend(a.faces().iter().map(|t| [t[0] + nv, t[1] + nv, t[2] + nv]));
        assert!(self_intersections(&v, &f).is_empty());
        for p in v.iter_mut().skip(nv as usize) {
            p[0] += 0.7;
        }
        assert!(!self_intersections(&v, &f).is_empty());
    }
}
