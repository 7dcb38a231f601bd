#![no_main]
//! Random small triangle meshes (degenerate, duplicate, inverted and non-manifold faces
//! on purpose: corners on a 5×5×5 grid, indices reduced modulo the vertex count) through
//! `--repair`, the operators, the spectrum, the heat method and landmarks. A panic, a NaN
//! in an output that was returned as a success, or a hang (libFuzzer's -timeout) fails.
use libfuzzer_sys::arbitrary::{self, Arbitrary};
use libfuzzer_sys::fuzz_target;
use spdeshape_fem::{assemble_tri, FemParams};
use spdeshape_mesh::repair::{repair_tri, RepairOptions};
use spdeshape_mesh::{ShapeRef, TriMesh};

#[derive(Arbitrary, Debug)]
struct Input {
    corners: Vec<[u8; 3]>,
    faces: Vec<[u8; 3]>,
    /// Power of ten of the coordinates' unit, from 1e-6 to 1e6.
    scale: u8,
    repair: bool,
}

fuzz_target!(|input: Input| {
    let n = input.corners.len().clamp(0, 40);
    if n < 3 {
        return;
    }
    let unit = 10f64.powi(i32::from(input.scale % 13) - 6);
    let v: Vec<[f64; 3]> = input.corners[..n]
        .iter()
        .map(|c| c.map(|x| f64::from(x % 5) * unit))
        .collect();
    let f: Vec<[u32; 3]> = input
        .faces
        .iter()
        .take(80)
        .map(|t| t.map(|i| u32::from(i) % n as u32))
        .collect();
    let Ok(mut mesh) = TriMesh::new(v, f) else {
        return;
    };
    if input.repair {
        let Ok((m, report)) = repair_tri(&mesh, &RepairOptions::default()) else {
            return;
        };
        assert_eq!(report.vertex_map.len(), n);
        assert!(report
            .vertex_map
            .iter()
            .flatten()
            .all(|&j| (j as usize) < m.n_vertices()));
        mesh = m;
    }
    if let Ok(ops) = assemble_tri(&mesh, &FemParams::default()) {
        let k = 2.min(mesh.n_vertices().saturating_sub(2)).max(1);
        if let Ok((s, info)) =
            spdeshape_spectrum::eigenpairs(&ops, &spdeshape_spectrum::EigenRequest::beyond_null(k), &mut |_, _| {})
        {
            assert!(s.values.iter().all(|l| l.is_finite()), "{:?}", s.values);
            assert!(info.diagnostics.residuals.iter().all(|r| r.is_finite()));
        }
    }
    if let Ok(g) = spdeshape_descriptors::HeatGeodesics::for_tri(&mesh, 1.0) {
        if let Ok(d) = g.distance(&[0]) {
            assert!(d.iter().all(|x| !x.is_nan()), "{d:?}");
        }
    }
    let params = spdeshape_landmarks::GreedyParams {
        count: 3,
        ..Default::default()
    };
    for method in [
        spdeshape_landmarks::Method::Ppd,
        spdeshape_landmarks::Method::Rbf,
    ] {
        let spec = spdeshape_landmarks::KernelSpec::new(method);
        if let Ok(l) = spdeshape_landmarks::select(ShapeRef::Tri(&mesh), &spec, &params) {
            assert!(l.selection.variances.iter().all(|x| !x.is_nan()));
        }
    }
});
