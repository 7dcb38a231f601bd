//! Thickness at every input vertex whatever the decimation removed (docs/math.md §2.5), on
//! fsaverage5 (needs a TetGen executable; `.ci/run` installs Debian's).
use spdeshape_pipeline::thickness::thickness;
use spdeshape_pipeline::{gray_matter, read_surface, GmSettings, ThicknessMethod};
use spdeshape_testkit::data;
use spdeshape_thickness::{heat_field, GrayMatter, InputSurfaces, Label, Locate};

/// Per-input-vertex streamline thickness of fsaverage5 left, decimated to `faces` or not
/// (located vertices interpolated), the input cortex, which input vertices the mesh kept,
/// how many were located, and the same values with the located vertices traced from their
/// place instead.
type PerInput = (Vec<f64>, Vec<bool>, Vec<bool>, usize, Vec<f64>);

fn per_input(faces: Option<usize>) -> PerInput {
    let (p, w) = (
        data("fsaverage5/pial_left.gii.gz"),
        data("fsaverage5/white_left.gii.gz"),
    );
    let s = GmSettings {
        faces,
        max_volume: Some(20.0),
        ..Default::default()
    };
    let (mesh, _) = gray_matter(&p, &w, &s, &mut |_| {}).unwrap();
    let gm = GrayMatter::new(&mesh).unwrap();
    let heat = heat_field(&gm).unwrap();
    let th = thickness(
        &gm,
        &heat,
        ThicknessMethod::Streamline,
        &[Label::Pial, Label::White],
    )
    .unwrap();
    let (ps, ws) = (read_surface(&p).unwrap(), read_surface(&w).unwrap());
    let inputs = InputSurfaces {
        pial: ps.vertices(),
        white: ws.vertices(),
    };
    let mut kept = vec![false; gm.input_vertices];
    for &s in &gm.source {
        if s >= 0 {
            kept[s as usize] = true;
        }
    }
    if faces.is_some() {
        // A decimated mesh cannot say all without its input surfaces.
        let e = th
            .per_input_vertex(&gm, ThicknessMethod::Streamline, 5.0, None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("--pial"), "{e}");
    }
    let r = th
        .per_input_vertex(&gm, ThicknessMethod::Streamline, 5.0, Some(inputs))
        .unwrap();
    let traced = gm
        .per_input_located(&th.values, Some(inputs), Locate::Trace(&heat))
        .unwrap();
    assert_eq!(traced.located, r.located);
    // Nearly every trace from a located place reaches the other surface.
    assert!(
        traced.interpolated <= 2 + r.located / 10,
        "{} traces failed",
        traced.interpolated
    );
    (r.values, gm.cortex(), kept, r.located, traced.values)
}

#[test]
fn every_cortex_vertex_of_a_decimated_mesh_gets_a_thickness_close_to_the_full_one() {
    if spdeshape_testkit::tetgen(
        "every_cortex_vertex_of_a_decimated_mesh_gets_a_thickness_close_to_the_full_one",
    )
    .is_none()
    {
        return;
    }
    let (full, cortex, kept_full, located_full, _) = per_input(None);
    // Undecimated, the mesh keeps every cortex vertex (those the cut leaves out of a pinched
    // border count as medial wall).
    assert_eq!(located_full, 0);
    let (half, cortex_h, kept, located, traced) = per_input(Some(10_240));
    // The cortex is the mask less the few border vertices each mesh's cut leaves out, so
    // the two meshes' differ only there.
    let differ = (0..cortex.len())
        .filter(|&v| cortex[v] != cortex_h[v])
        .count();
    assert!(differ * 100 < cortex.len(), "{differ} vertices differ");
    let n = full.len();
    assert!(located > n / 3, "{located} of {n} located");
    for v in 0..n {
        // NaN marks the medial wall and nothing else.
        assert_eq!(half[v].is_nan(), !cortex_h[v], "vertex {v}: {}", half[v]);
        assert!(!cortex_h[v] || half[v] > 0.0, "vertex {v}: {}", half[v]);
        assert_eq!(full[v].is_nan(), !cortex[v], "vertex {v}");
        assert!(kept_full[v] || !cortex[v]);
    }
    // Against the undecimated mesh, the mean absolute difference over the vertices both
    // meshes kept (the decimation's own change of the geometry) and over the located ones.
    let mad = |vals: &[f64], pick: &dyn Fn(usize) -> bool| {
        let d: Vec<f64> = (0..n)
            .filter(|&v| pick(v) && full[v].is_finite() && vals[v].is_finite())
            .map(|v| (full[v] - vals[v]).abs())
            .collect();
        (d.iter().sum::<f64>() / d.len() as f64, d.len())
    };
    let (mad_kept, nk) = mad(&half, &|v| kept[v]);
    let (mad_located, nl) = mad(&half, &|v| cortex_h[v] && !kept[v]);
    let (mad_traced, _) = mad(&traced, &|v| cortex_h[v] && !kept[v]);
    // The scale of what interpolation can do: how much the full thickness changes from a
    // located vertex to its neighbours on the input surface (taking a neighbour's value).
    let ps = read_surface(&data("fsaverage5/pial_left.gii.gz")).unwrap();
    let mut nb: Vec<Vec<usize>> = vec![Vec::new(); n];
    for f in ps.faces() {
        for k in 0..3 {
            nb[f[k] as usize].push(f[(k + 1) % 3] as usize);
            nb[f[(k + 1) % 3] as usize].push(f[k] as usize);
        }
    }
    let d: Vec<f64> = (0..n)
        .filter(|&v| cortex_h[v] && !kept[v] && full[v].is_finite())
        .flat_map(|v| {
            let full = &full;
            nb[v]
                .iter()
                .filter(move |&&u| full[u].is_finite())
                .map(move |&u| (full[v] - full[u]).abs())
        })
        .collect();
    let mad_neighbour = d.iter().sum::<f64>() / d.len() as f64;
    eprintln!("a neighbour's value instead: {mad_neighbour:.4} mm");
    let mean = full.iter().filter(|x| x.is_finite()).sum::<f64>()
        / full.iter().filter(|x| x.is_finite()).count() as f64;
    eprintln!("mean full thickness {mean:.3} mm; |full - decimated|: kept {mad_kept:.4} mm ({nk}), located and interpolated {mad_located:.4} mm ({nl}), located and traced {mad_traced:.4} mm");
    // The stated tolerance (docs/math.md §2.5): a located vertex is at most 60 % as far from
    // the full resolution's value as a neighbour's value would be, and within 5 % of the
    // mean thickness; tracing from the place does no better than interpolating there.
    for (name, m) in [("interpolated", mad_located), ("traced", mad_traced)] {
        assert!(
            m <= 0.6 * mad_neighbour,
            "{name} {m} against a neighbour's {mad_neighbour}"
        );
        assert!(m < 0.05 * mean, "{name} {m} against a mean of {mean}");
    }
    assert!(
        mad_located <= 1.1 * mad_traced,
        "{mad_located} against {mad_traced}"
    );
    assert!(
        mad_kept < mad_located,
        "the located vertices carry the decimation's geometry change and the interpolation"
    );
}
