//! Scale robustness of the heat method: a mesh scaled by any power of ten from 1e-6 to
//! 1e6 gives the same distances relative to its size, and parts of a mesh whose sizes
//! differ by 1e4 each get the distances they would get alone (heat time and
//! regularisation set per component).
use spdeshape_descriptors::{GeodesicParams, GeodesicPrecision, HeatGeodesics};
use spdeshape_mesh::{shapes, Point, TetMesh, TriMesh};

fn scale(v: &[Point], s: f64) -> Vec<Point> {
    v.iter().map(|p| p.map(|x| x * s)).collect()
}

fn max_rel(a: &[f64], b: &[f64], s: f64) -> f64 {
    let big = a.iter().copied().fold(0.0, f64::max);
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y / s).abs() / big)
        .fold(0.0, f64::max)
}

#[test]
fn distances_scale_with_the_mesh_from_1e_minus_6_to_1e6() {
    let sphere = shapes::icosphere(3, 1.0);
    let cube = shapes::kuhn_box([8; 3], [1.0, 1.2, 0.9]);
    let d_tri = HeatGeodesics::for_tri(&sphere, 1.0)
        .unwrap()
        .distance(&[0])
        .unwrap();
    let d_tet = HeatGeodesics::for_tet(&cube, 1.0)
        .unwrap()
        .distance(&[0])
        .unwrap();
    for e in [-6, -3, 3, 6] {
        let s = 10f64.powi(e);
        let m = TriMesh::new(scale(sphere.vertices(), s), sphere.faces().to_vec()).unwrap();
        let d = HeatGeodesics::for_tri(&m, 1.0)
            .unwrap()
            .distance(&[0])
            .unwrap();
        assert!(
            max_rel(&d_tri, &d, s) < 1e-9,
            "surface at {s:e}: {:e}",
            max_rel(&d_tri, &d, s)
        );
        let m = TetMesh::new(scale(cube.vertices(), s), cube.tets().to_vec()).unwrap();
        for precision in [GeodesicPrecision::Double, GeodesicPrecision::Mixed] {
            let p = GeodesicParams {
                precision,
                ..Default::default()
            };
            let d = HeatGeodesics::for_tet_with(&m, &p)
                .unwrap()
                .distance(&[0])
                .unwrap();
            assert!(
                max_rel(&d_tet, &d, s) < 1e-9,
                "tets at {s:e} ({precision:?}): {:e}",
                max_rel(&d_tet, &d, s)
            );
        }
    }
}

#[test]
fn components_differing_in_size_by_1e4_get_their_own_heat_time() {
    let big = shapes::icosphere(3, 1.0);
    let small = shapes::icosphere(3, 1e-4);
    let nb = big.n_vertices();
    let mut v = big.vertices().to_vec();
    v.extend(small.vertices().iter().map(|p| [p[0] + 5.0, p[1], p[2]]));
    let mut f = big.faces().to_vec();
    f.extend(small.faces().iter().map(|t| t.map(|i| i + nb as u32)));
    let two = TriMesh::new(v, f).unwrap();
    let g = HeatGeodesics::for_tri(&two, 1.0).unwrap();
    assert_eq!(g.times.len(), 2);
    assert!(
        (g.times[0] / g.times[1] - 1e8).abs() < 1e-3 * 1e8,
        "{:?}",
        g.times
    );
    let alone_big = HeatGeodesics::for_tri(&big, 1.0)
        .unwrap()
        .distance(&[0])
        .unwrap();
    let alone_small = HeatGeodesics::for_tri(&small, 1.0)
        .unwrap()
        .distance(&[0])
        .unwrap();
    let d = g.distance(&[0, nb]).unwrap();
    assert!(max_rel(&alone_big, &d[..nb], 1.0) < 1e-9);
    assert!(max_rel(&alone_small, &d[nb..], 1.0) < 1e-9);
    // A source on one part only: the other part is unreachable.
    let d = g.distance(&[nb]).unwrap();
    assert!(d[..nb].iter().all(|x| x.is_infinite()));
    assert!(max_rel(&alone_small, &d[nb..], 1.0) < 1e-9);
}
