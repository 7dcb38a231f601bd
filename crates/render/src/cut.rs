//! The section of a tet mesh by a plane, with a per-vertex field interpolated linearly
//! (exactly the P1 field) on it: the thesis's cutting-plane figures.
use spdeshape_mesh::{Point, TetMesh};

/// A plane `{x : (x − point)·normal = 0}`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// A point of the plane.
    pub point: Point,
    /// Its normal (any length but zero).
    pub normal: Point,
}

/// The cut: triangles on the plane with the field at their corners.
#[derive(Clone, Debug, Default)]
pub struct Section {
    /// Corner positions (each corner is on a tet edge crossing the plane).
    pub vertices: Vec<Point>,
    /// Triangles, three or four corners per cut tet fanned into one or two.
    pub triangles: Vec<[u32; 3]>,
    /// The field at each corner (NaN without a field).
    pub values: Vec<f64>,
}

const EDGES: [[usize; 2]; 6] = [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]];

/// Cuts `mesh` by `plane`; `values` has one entry per mesh vertex, or is empty. Vertices on
/// the plane count as on its positive side, so a tet touching it at a face or edge adds no
/// sliver.
pub fn section(mesh: &TetMesh, values: &[f64], plane: &Plane) -> Section {
    let v = mesh.vertices();
    let n = plane.normal;
    let dist: Vec<f64> = v
        .iter()
        .map(|p| (0..3).map(|k| (p[k] - plane.point[k]) * n[k]).sum())
        .collect();
    let mut out = Section::default();
    for t in mesh.tets() {
        let d = t.map(|i| dist[i as usize]);
        let below = d.iter().filter(|&&x| x < 0.0).count();
        if below == 0 || below == 4 {
            continue;
        }
        let mut pts: Vec<(Point, f64)> = Vec::with_capacity(4);
        for [a, b] in EDGES {
            if (d[a] < 0.0) != (d[b] < 0.0) {
                let s = d[a] / (d[a] - d[b]);
                let (pa, pb) = (v[t[a] as usize], v[t[b] as usize]);
                let p = [0, 1, 2].map(|k| pa[k] + s * (pb[k] - pa[k]));
                let f = if values.is_empty() {
                    f64::NAN
                } else {
                    values[t[a] as usize] + s * (values[t[b] as usize] - values[t[a] as usize])
                };
                pts.push((p, f));
            }
        }
        if pts.len() == 4 {
            // A quadrilateral: order its corners around their centroid in the plane.
            let c = [0, 1, 2].map(|k| pts.iter().map(|p| p.0[k]).sum::<f64>() / 4.0);
            let u = crate::raster::normalize([0, 1, 2].map(|k| pts[0].0[k] - c[k]));
            let w = crate::raster::normalize([
                n[1] * u[2] - n[2] * u[1],
                n[2] * u[0] - n[0] * u[2],
                n[0] * u[1] - n[1] * u[0],
            ]);
            let angle = |p: &Point| {
                let d = [0, 1, 2].map(|k| p[k] - c[k]);
                let (x, y) = (
                    d[0] * u[0] + d[1] * u[1] + d[2] * u[2],
                    d[0] * w[0] + d[1] * w[1] + d[2] * w[2],
                );
                y.atan2(x)
            };
            pts.sort_by(|a, b| angle(&a.0).total_cmp(&angle(&b.0)));
        }
        let base = out.vertices.len() as u32;
        for (p, f) in &pts {
            out.vertices.push(*p);
            out.values.push(*f);
        }
        out.triangles.push([base, base + 1, base + 2]);
        if pts.len() == 4 {
            out.triangles.push([base, base + 2, base + 3]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_section_of_a_box_is_its_cross_section_with_the_linear_field() {
        let m = spdeshape_mesh::shapes::kuhn_box([4, 4, 4], [1.0, 2.0, 3.0]);
        // field f = x + 2y + 3z, linear: exact on the section
        let f: Vec<f64> = m
            .vertices()
            .iter()
            .map(|p| p[0] + 2.0 * p[1] + 3.0 * p[2])
            .collect();
        let s = section(
            &m,
            &f,
            &Plane {
                point: [0.0, 0.0, 1.1],
                normal: [0.0, 0.0, 1.0],
            },
        );
        let area: f64 = s
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| s.vertices[i as usize]);
                let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]);
                0.5 * (u[0] * v[1] - u[1] * v[0]).abs()
            })
            .sum();
        assert!((area - 2.0).abs() < 1e-12, "{area}");
        for (p, v) in s.vertices.iter().zip(&s.values) {
            assert!((p[2] - 1.1).abs() < 1e-12);
            assert!((v - (p[0] + 2.0 * p[1] + 3.0 * p[2])).abs() < 1e-12);
        }
        // a plane outside the box cuts nothing
        let none = section(
            &m,
            &f,
            &Plane {
                point: [0.0, 0.0, 5.0],
                normal: [0.0, 0.0, 1.0],
            },
        );
        assert!(none.triangles.is_empty());
    }
}
