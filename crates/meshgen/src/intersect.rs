//! All pairs of faces of a triangle soup that intersect beyond the vertices they share.

use crate::bvh::Bvh;
use crate::predicates::triangles_intersect;
use spdeshape_mesh::Point;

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
