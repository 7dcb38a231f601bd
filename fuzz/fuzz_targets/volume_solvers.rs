#![no_main]
//! Random small tet meshes with random pial/white labels (degenerate, duplicate, inverted
//! and non-manifold tets on purpose) through `--repair`, the operators, the spectrum, the
//! heat method, the heat field, trajectories (streamline and edge walk) and the Eulerian
//! estimator. A panic, a NaN in an output returned as a success, or a hang fails.
use libfuzzer_sys::arbitrary::{self, Arbitrary};
use libfuzzer_sys::fuzz_target;
use spdeshape_fem::{assemble_tet, FemParams};
use spdeshape_mesh::repair::{repair_tet, RepairOptions};
use spdeshape_mesh::{Field, TetMesh};
use spdeshape_thickness::trace::{trace_all, Method, Outcome, Score};
use spdeshape_thickness::{heat_field, GrayMatter, Label};

#[derive(Arbitrary, Debug)]
struct Input {
    corners: Vec<([u8; 3], u8)>,
    tets: Vec<[u8; 4]>,
    scale: u8,
    repair: bool,
}

fuzz_target!(|input: Input| {
    let n = input.corners.len().clamp(0, 40);
    if n < 4 {
        return;
    }
    let unit = 10f64.powi(i32::from(input.scale % 13) - 6);
    let v: Vec<[f64; 3]> = input.corners[..n]
        .iter()
        .map(|(c, _)| c.map(|x| f64::from(x % 4) * unit))
        .collect();
    // 1 pial, 2 white, 0 interior, as gm-mesh labels them.
    let labels: Vec<f64> = input.corners[..n]
        .iter()
        .map(|(_, l)| f64::from(l % 3))
        .collect();
    let t: Vec<[u32; 4]> = input
        .tets
        .iter()
        .take(60)
        .map(|t| t.map(|i| u32::from(i) % n as u32))
        .collect();
    let Ok(mut mesh) = TetMesh::new(v, t) else {
        return;
    };
    if mesh
        .point_fields_mut()
        .insert(Field::scalar("source_surface", labels).integer())
        .is_err()
    {
        return;
    }
    if input.repair {
        let Ok((m, _)) = repair_tet(&mesh, &RepairOptions::default()) else {
            return;
        };
        mesh = m;
    }
    if let Ok(ops) = assemble_tet(&mesh, &FemParams::default()) {
        if let Ok((s, _)) =
            spdeshape_spectrum::eigenpairs(&ops, &spdeshape_spectrum::EigenRequest::beyond_null(1), &mut |_, _| {})
        {
            assert!(s.values.iter().all(|l| l.is_finite()), "{:?}", s.values);
        }
    }
    if let Ok(g) = spdeshape_descriptors::HeatGeodesics::for_tet(&mesh, 1.0) {
        if let Ok(d) = g.distance(&[0]) {
            assert!(d.iter().all(|x| !x.is_nan()), "{d:?}");
        }
    }
    let Ok(gm) = GrayMatter::new(&mesh) else {
        return;
    };
    let Ok(heat) = heat_field(&gm) else {
        return;
    };
    assert!(heat.h.iter().all(|h| h.is_finite()), "{:?}", heat.h);
    for m in [Method::Streamline, Method::EdgeWalk(Score::Drop)] {
        // A trajectory's length is NaN exactly when it is marked failed (counted and
        // reported by the commands), a number otherwise.
        for t in trace_all(&gm, &heat, Label::Pial, m) {
            assert_eq!(t.length.is_nan(), t.outcome == Outcome::Failed, "{t:?}");
        }
    }
    // The Eulerian lengths are NaN, by their definition, where no upwind value exists
    // (unused vertices, parts without a pial or white vertex, characteristics that cross
    // no face with known values on folded tets); the commands count those as failed.
    // Every other value is a finite, non-negative length.
    let e = spdeshape_thickness::eulerian::eulerian(&gm, &heat);
    for (v, x) in e.thickness().iter().enumerate() {
        assert!(
            x.is_nan() || (x.is_finite() && *x >= 0.0),
            "vertex {v}: {x}"
        );
    }
});
