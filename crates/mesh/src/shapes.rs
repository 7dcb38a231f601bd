//! Meshes of simple shapes with known spectra, for tests and benchmarks: a box split into
//! Kuhn tetrahedra, a ball, an icosphere, a rectangle and a disk.
use crate::{BuildOptions, Point, Policy, TetMesh, TriMesh};

/// The box `[0,a] x [0,b] x [0,c]` with `nx x ny x nz` cells, each split into the 6 Kuhn
/// tetrahedra around its main diagonal (conforming, all positively oriented).
/// `(nx+1)(ny+1)(nz+1)` vertices, `6 nx ny nz` tets; vertex `(i, j, k)` has index
/// `i + (nx+1)(j + (ny+1) k)`.
///
/// # Panics
/// If a cell count is zero or the vertex count exceeds `u32` (a programming error).
pub fn kuhn_box(n: [usize; 3], size: [f64; 3]) -> TetMesh {
    let [nx, ny, nz] = n;
    assert!(nx > 0 && ny > 0 && nz > 0, "cell counts must be positive");
    let id = |i: usize, j: usize, k: usize| (i + (nx + 1) * (j + (ny + 1) * k)) as u32;
    let mut v = Vec::with_capacity((nx + 1) * (ny + 1) * (nz + 1));
    for k in 0..=nz {
        for j in 0..=ny {
            for i in 0..=nx {
                v.push([
                    size[0] * i as f64 / nx as f64,
                    size[1] * j as f64 / ny as f64,
                    size[2] * k as f64 / nz as f64,
                ]);
            }
        }
    }
    let mut t = Vec::with_capacity(6 * nx * ny * nz);
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                let c = |a: usize, b: usize, d: usize| id(i + a, j + b, k + d);
                let (p0, p7) = (c(0, 0, 0), c(1, 1, 1));
                // Six monotone paths 000 -> 111, each with the orientation that makes the
                // tet positive.
                t.push([p0, c(1, 0, 0), c(1, 1, 0), p7]);
                t.push([p0, c(1, 0, 1), c(1, 0, 0), p7]);
                t.push([p0, c(1, 1, 0), c(0, 1, 0), p7]);
                t.push([p0, c(0, 1, 0), c(0, 1, 1), p7]);
                t.push([p0, c(0, 0, 1), c(1, 0, 1), p7]);
                t.push([p0, c(0, 1, 1), c(0, 0, 1), p7]);
            }
        }
    }
    TetMesh::with_options(v, t, &BuildOptions::with_policy(Policy::Repair))
        .expect("a box mesh is valid")
        .0
}

/// A ball of radius `r`: the Kuhn cube `[-1,1]^3` with `n` cells a side, each point moved
/// radially by `p -> r p |p|_inf / |p|_2`, which maps the cube's surface onto the sphere.
pub fn ball(n: usize, r: f64) -> TetMesh {
    let cube = kuhn_box([n, n, n], [2.0, 2.0, 2.0]);
    let v: Vec<Point> = cube
        .vertices()
        .iter()
        .map(|p| {
            let q = [p[0] - 1.0, p[1] - 1.0, p[2] - 1.0];
            let inf = q.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let two = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
            if two == 0.0 {
                [0.0; 3]
            } else {
                q.map(|x| r * x * inf / two)
            }
        })
        .collect();
    TetMesh::with_options(
        v,
        cube.tets().to_vec(),
        &BuildOptions::with_policy(Policy::Repair),
    )
    .expect("the mapped cube is valid")
    .0
}

/// An icosphere of radius `r`: the icosahedron with each triangle split into 4, `level`
/// times, and the vertices projected onto the sphere. `10·4^level + 2` vertices.
pub fn icosphere(level: usize, r: f64) -> TriMesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<Point> = vec![
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let mut f: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let norm = |p: Point| {
        let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        [p[0] / l, p[1] / l, p[2] / l]
    };
    for p in v.iter_mut() {
        *p = norm(*p);
    }
    for _ in 0..level {
        let mut mid = std::collections::HashMap::new();
        let mut nf = Vec::with_capacity(f.len() * 4);
        let mut midpoint = |a: u32, b: u32, v: &mut Vec<Point>| -> u32 {
            let key = (a.min(b), a.max(b));
            *mid.entry(key).or_insert_with(|| {
                let (p, q) = (v[a as usize], v[b as usize]);
                v.push(norm([
                    (p[0] + q[0]) / 2.0,
                    (p[1] + q[1]) / 2.0,
                    (p[2] + q[2]) / 2.0,
                ]));
                (v.len() - 1) as u32
            })
        };
        for tri in &f {
            let [a, b, c] = *tri;
            let ab = midpoint(a, b, &mut v);
            let bc = midpoint(b, c, &mut v);
            let ca = midpoint(c, a, &mut v);
            nf.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = nf;
    }
    let v = v.into_iter().map(|p| p.map(|x| r * x)).collect();
    TriMesh::new(v, f).expect("an icosphere is valid")
}

/// The rectangle `[0,a] x [0,b]` (z = 0) with `nx x ny` cells, each split into two
/// triangles along alternating diagonals (a "union jack"-free criss pattern).
pub fn rectangle(n: [usize; 2], size: [f64; 2]) -> TriMesh {
    let [nx, ny] = n;
    assert!(nx > 0 && ny > 0, "cell counts must be positive");
    let id = |i: usize, j: usize| (i + (nx + 1) * j) as u32;
    let mut v = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            v.push([
                size[0] * i as f64 / nx as f64,
                size[1] * j as f64 / ny as f64,
                0.0,
            ]);
        }
    }
    let mut f = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            if (i + j) % 2 == 0 {
                f.extend([[a, b, c], [a, c, d]]);
            } else {
                f.extend([[a, b, d], [b, c, d]]);
            }
        }
    }
    TriMesh::new(v, f).expect("a rectangle mesh is valid")
}

/// The disk of radius `r` (z = 0): a centre vertex and `rings` concentric rings, ring `k`
/// holding `6k` equally spaced vertices, consecutive rings zipped together by angle.
pub fn disk(rings: usize, r: f64) -> TriMesh {
    assert!(rings > 0, "at least one ring");
    let mut v: Vec<Point> = vec![[0.0, 0.0, 0.0]];
    let mut start = vec![0usize];
    for k in 1..=rings {
        start.push(v.len());
        let m = 6 * k;
        for i in 0..m {
            let a = 2.0 * std::f64::consts::PI * i as f64 / m as f64;
            let rad = r * k as f64 / rings as f64;
            v.push([rad * a.cos(), rad * a.sin(), 0.0]);
        }
    }
    let mut f = Vec::new();
    for i in 0..6u32 {
        f.push([0, 1 + i, 1 + (i + 1) % 6]);
    }
    for k in 2..=rings {
        let (m, p) = (6 * (k - 1), 6 * k);
        let (s_in, s_out) = (start[k - 1] as u32, start[k] as u32);
        let (mut i, mut j) = (0usize, 0usize);
        while i < m || j < p {
            // Advance along whichever ring's next vertex comes first in angle.
            let next_in = (i + 1) as f64 / m as f64;
            let next_out = (j + 1) as f64 / p as f64;
            let a = s_in + (i % m) as u32;
            let b = s_out + (j % p) as u32;
            if j >= p || (i < m && next_in < next_out) {
                f.push([a, b, s_in + ((i + 1) % m) as u32]);
                i += 1;
            } else {
                f.push([a, b, s_out + ((j + 1) % p) as u32]);
                j += 1;
            }
        }
    }
    TriMesh::new(v, f).expect("a disk mesh is valid")
}

/// The spherical shell `r_in <= |x| <= r_out`: the icosphere of `level` extruded radially
/// in `layers` equal layers of prisms, each prism split into 3 tets by the global vertex
/// order (so neighbouring prisms agree on their shared quads). Layer `l` (0 = inner) holds
/// vertices `l·V .. (l+1)·V` with `V = 10·4^level + 2`. Point field `source_surface`:
/// 2 on the inner sphere ("white"), 1 on the outer ("pial"), 0 between, as
/// `spdeshape gm-mesh` labels a gray-matter mesh.
///
/// # Panics
/// If `layers` is zero or the radii are not `0 < r_in < r_out` (a programming error).
pub fn spherical_shell(level: usize, layers: usize, r_in: f64, r_out: f64) -> TetMesh {
    assert!(layers > 0 && 0.0 < r_in && r_in < r_out);
    let s = icosphere(level, 1.0);
    let nv = s.n_vertices();
    let mut v = Vec::with_capacity(nv * (layers + 1));
    for l in 0..=layers {
        let r = r_in + (r_out - r_in) * l as f64 / layers as f64;
        v.extend(s.vertices().iter().map(|p| [r * p[0], r * p[1], r * p[2]]));
    }
    let mut t = Vec::with_capacity(3 * layers * s.n_faces());
    for l in 0..layers {
        let (lo, hi) = ((l * nv) as u32, ((l + 1) * nv) as u32);
        for f in s.faces() {
            let mut f = *f;
            f.sort_unstable();
            let [a, b, c] = f;
            t.push([a + lo, b + lo, c + lo, a + hi]);
            t.push([b + lo, c + lo, a + hi, b + hi]);
            t.push([c + lo, a + hi, b + hi, c + hi]);
        }
    }
    let mut m = TetMesh::with_options(v, t, &BuildOptions::with_policy(Policy::Repair))
        .expect("a shell mesh is valid")
        .0;
    let labels: Vec<f64> = (0..nv * (layers + 1))
        .map(|i| match i / nv {
            0 => 2.0,
            l if l == layers => 1.0,
            _ => 0.0,
        })
        .collect();
    m.point_fields_mut()
        .insert(crate::Field::scalar("source_surface", labels).integer())
        .expect("one label per vertex");
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_have_the_right_topology_and_measure() {
        let b = kuhn_box([3, 2, 4], [1.0, 2.0, 3.0]);
        assert_eq!(b.n_tets(), 6 * 24);
        assert!((b.total_volume() - 6.0).abs() < 1e-12);
        assert!(b.signed_volumes().iter().all(|&v| v > 0.0));
        assert!(b.topology().inconsistent_faces.is_empty());
        let s = icosphere(3, 2.0);
        assert_eq!(s.n_vertices(), 10 * 64 + 2);
        let t = s.topology();
        assert!(t.is_closed() && t.is_manifold() && t.is_consistently_oriented());
        assert_eq!(t.euler_characteristic, 2);
        let area = 4.0 * std::f64::consts::PI * 4.0;
        assert!((s.total_area() / area - 1.0).abs() < 0.01);
        let d = disk(8, 1.0);
        let t = d.topology();
        assert_eq!(t.boundary_loops.len(), 1);
        assert_eq!(t.euler_characteristic, 1);
        assert!(t.is_consistently_oriented());
        assert!((d.total_area() / std::f64::consts::PI - 1.0).abs() < 0.03);
        let r = rectangle([4, 3], [2.0, 1.5]);
        assert!((r.total_area() - 3.0).abs() < 1e-12);
        assert_eq!(r.topology().euler_characteristic, 1);
        let ball = ball(6, 1.0);
        assert!(ball.signed_volumes().iter().all(|&v| v > 0.0));
        let vol = 4.0 / 3.0 * std::f64::consts::PI;
        assert!((ball.total_volume() / vol - 1.0).abs() < 0.1);
        let bt = ball.topology();
        assert_eq!(bt.boundary.components.len(), 1);
        assert!(bt.inconsistent_faces.is_empty());
    }
}
