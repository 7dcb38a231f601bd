//! Pictures checked against what they must show: silhouettes of known area, the colours of
//! known values, the section of a shell, landmarks where they project.
use spdeshape_mesh::shapes::{icosphere, spherical_shell};
use spdeshape_render::{render, Colormap, Plane, RenderSettings, Scene, View, ViewName};

fn px(f: &spdeshape_render::Frame, x: u32, y: u32) -> [u8; 3] {
    let k = 3 * (y as usize * f.width as usize + x as usize);
    [f.rgb[k], f.rgb[k + 1], f.rgb[k + 2]]
}

fn close(a: [u8; 3], b: [u8; 3], tol: i32) -> bool {
    (0..3).all(|k| (a[k] as i32 - b[k] as i32).abs() <= tol)
}

fn sphere_by_z(view: View) -> (spdeshape_render::Rendered, RenderSettings) {
    let m = icosphere(5, 1.0);
    let z: Vec<f64> = m.vertices().iter().map(|p| p[2]).collect();
    let s = RenderSettings {
        width: 800,
        height: 700,
        view: Some(view),
        field_name: Some("z".into()),
        units: Some("mm".into()),
        ..RenderSettings::default()
    };
    (
        render(&Scene::of_tri(&m, Some(&z)).unwrap(), &s).unwrap(),
        s,
    )
}

#[test]
fn a_unit_sphere_covers_pi_r_squared_and_shows_its_top_colour() {
    let (r, _) = sphere_by_z(View::Named(ViewName::Front));
    let f = &r.frame;
    let radius_px = r.camera.scale; // r = 1
    let expected = std::f64::consts::PI * radius_px * radius_px;
    let covered = f.covered() as f64;
    assert!(
        (covered / expected - 1.0).abs() < 0.01,
        "{covered} pixels for {expected}"
    );
    // the topmost covered row shows the largest values, coloured as the map's top (shaded)
    let top_row = (0..f.height)
        .find(|&y| (0..f.width).any(|x| f.depth[(y * f.width + x) as usize].is_finite()))
        .unwrap();
    let x = (0..f.width)
        .find(|&x| f.depth[(top_row * f.width + x) as usize].is_finite())
        .unwrap();
    let v = f.value[(top_row * f.width + x) as usize];
    assert!(v > 0.99, "value at the top {v}");
    let top = Colormap::Viridis.rgb(1.0);
    let c = px(f, x, top_row);
    let norm = |a: [f32; 3]| (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let cf = [c[0] as f32, c[1] as f32, c[2] as f32];
    let cos = (0..3).map(|k| cf[k] * top[k]).sum::<f32>() / (norm(cf) * norm(top));
    assert!(
        cos > 0.995,
        "top pixel {c:?} is not the map's top colour {top:?}"
    );
    // seen from above, the pole faces the camera: exactly the map's top colour
    let (r, _) = sphere_by_z(View::Named(ViewName::Top));
    let (cx, cy) = (r.camera.cx as u32, r.camera.cy as u32);
    assert!(
        close(px(&r.frame, cx, cy), Colormap::Viridis.rgb8(1.0), 2),
        "{:?}",
        px(&r.frame, cx, cy)
    );
}

#[test]
fn the_colour_bar_spans_the_map() {
    let (r, _) = sphere_by_z(View::Named(ViewName::Front));
    let (x0, y0, x1, y1) = r.colorbar.unwrap();
    let y = (y0 + y1) / 2;
    assert_eq!(px(&r.frame, x0, y), Colormap::Viridis.rgb8(0.0));
    assert_eq!(px(&r.frame, x1 - 1, y), Colormap::Viridis.rgb8(1.0));
    let mid = px(&r.frame, (x0 + x1) / 2, y);
    assert!(close(mid, Colormap::Viridis.rgb8(0.5), 3), "{mid:?}");
    let (lo, hi) = r.range.unwrap();
    assert!((lo + 1.0).abs() < 1e-9 && (hi - 1.0).abs() < 1e-9);
    // the labels are drawn: dark pixels under and above the bar
    let dark = |ys: std::ops::Range<u32>| {
        ys.flat_map(|y| (0..r.frame.width).map(move |x| (x, y)))
            .filter(|&(x, y)| px(&r.frame, x, y).iter().all(|&c| c < 100))
            .count()
    };
    assert!(dark(y1..r.frame.height) > 50, "no tick labels");
    assert!(dark(r.frame.height - 200..y0) > 20, "no field name");
}

#[test]
fn the_same_input_gives_the_same_bytes() {
    let (a, _) = sphere_by_z(View::Named(ViewName::Lateral));
    let (b, _) = sphere_by_z(View::Named(ViewName::Lateral));
    assert_eq!(
        spdeshape_render::encode_png(&a.frame).unwrap(),
        spdeshape_render::encode_png(&b.frame).unwrap()
    );
}

#[test]
fn a_cut_through_a_shell_is_an_annulus_with_the_heat_field_rising_outwards() {
    let (r_in, r_out) = (0.5, 1.0);
    let m = spherical_shell(3, 6, r_in, r_out);
    let gm = spdeshape_thickness::GrayMatter::new(&m).unwrap();
    let h = spdeshape_thickness::heat_field(&gm).unwrap().h;
    let plane = Plane {
        point: [0.0, 0.0, 0.0],
        normal: [0.0, 0.0, 1.0],
    };
    let scene = Scene::of_tet(&m, Some(&h), Some(plane), true).unwrap();
    let s = RenderSettings {
        width: 900,
        height: 900,
        view: Some(View::Named(ViewName::Top)),
        field_name: Some("heat".into()),
        ..RenderSettings::default()
    };
    let r = render(&scene, &s).unwrap();
    let f = &r.frame;
    let scale = r.camera.scale;
    let annulus = std::f64::consts::PI * (r_out * r_out - r_in * r_in) * scale * scale;
    let covered = f.covered() as f64;
    // the polygonal rings lie inside the circles: a little less than the exact annulus
    assert!(
        (covered / annulus - 1.0).abs() < 0.03,
        "{covered} for {annulus}"
    );
    let (cx, cy) = (r.camera.cx, r.camera.cy);
    // along four rays: nothing in the hole, the field rising from inner to outer ring
    for (dx, dy) in [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.7, -0.7)] {
        let mut last = f32::NEG_INFINITY;
        let mut seen = 0;
        for i in 0..(scale * 1.2) as i64 {
            let (x, y) = ((cx + dx * i as f64) as u32, (cy + dy * i as f64) as u32);
            let v = f.value[(y * f.width + x) as usize];
            let rad = i as f64 / scale;
            if rad < 0.9 * r_in || rad > 1.02 * r_out {
                assert!(v.is_nan(), "value {v} at radius {rad}");
            } else if rad > 1.05 * r_in && rad < 0.97 * r_out {
                assert!(
                    v >= last - 1e-6,
                    "heat falls from {last} to {v} at radius {rad}"
                );
                last = v;
                seen += 1;
            }
        }
        assert!(seen > 100 && last > 0.9, "{seen} samples, last {last}");
    }
}

#[test]
fn landmarks_appear_where_they_project_and_hide_behind_the_surface() {
    let m = icosphere(4, 1.0);
    let front = [0.0, 1.02, 0.0]; // facing a camera at +y
    let side = [0.6, 0.8, 0.0];
    let back = [-0.4, -0.95, 0.3]; // behind the sphere
    let s = RenderSettings {
        width: 600,
        height: 600,
        view: Some(View::Named(ViewName::Front)),
        landmarks: vec![front, side, back],
        ..RenderSettings::default()
    };
    let r = render(&Scene::of_tri(&m, None).unwrap(), &s).unwrap();
    for (i, p) in [front, side].iter().enumerate() {
        let (x, y) = r.landmark_pixels[i];
        let proj = r.camera.project(p);
        assert!((x - proj[0]).abs() < 1e-9 && (y - proj[1]).abs() < 1e-9);
        let c = spdeshape_render::landmark_colour(i, 3).map(|x| (x * 255.0).round() as u8);
        assert!(
            close(px(&r.frame, x as u32, y as u32), c, 6),
            "landmark {i}: {:?} vs {c:?}",
            px(&r.frame, x as u32, y as u32)
        );
    }
    // the third is behind the sphere: its pixel shows the grey surface
    let (x, y) = r.landmark_pixels[2];
    let c = px(&r.frame, x as u32, y as u32);
    assert!(
        c[0] == c[1] && c[1] == c[2],
        "the hidden landmark shows: {c:?}"
    );
}

#[test]
fn malformed_inputs_are_errors() {
    let m = icosphere(2, 1.0);
    let n = m.n_vertices();
    let e = Scene::of_tri(&m, Some(&vec![0.0; n - 1]))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("values for") && e.contains(&n.to_string()),
        "{e}"
    );
    assert!(Scene::of_tri(&m, Some(&vec![f64::NAN; n]))
        .unwrap_err()
        .to_string()
        .contains("NaN"));
    let mut inf = vec![0.0; n];
    inf[7] = f64::INFINITY;
    assert!(Scene::of_tri(&m, Some(&inf))
        .unwrap_err()
        .to_string()
        .contains("vertex 7"));
    let ok = Scene::of_tri(&m, Some(&vec![1.0; n])).unwrap();
    let bad = RenderSettings {
        range: Some((2.0, 1.0)),
        ..RenderSettings::default()
    };
    assert!(render(&ok, &bad).unwrap_err().to_string().contains("A < B"));
    let nan_lm = RenderSettings {
        landmarks: vec![[f64::NAN, 0.0, 0.0]],
        ..RenderSettings::default()
    };
    assert!(render(&ok, &nan_lm)
        .unwrap_err()
        .to_string()
        .contains("landmark 0"));
    let shell = spherical_shell(1, 1, 0.5, 1.0);
    let miss = Plane {
        point: [0.0, 0.0, 5.0],
        normal: [0.0, 0.0, 1.0],
    };
    assert!(Scene::of_tet(&shell, None, Some(miss), false)
        .unwrap_err()
        .to_string()
        .contains("misses"));
    // partly NaN fields are drawn, the NaN part grey
    let mut part = vec![0.5; n];
    part[0] = f64::NAN;
    part[1] = 1.0;
    assert!(render(
        &Scene::of_tri(&m, Some(&part)).unwrap(),
        &RenderSettings::default()
    )
    .is_ok());
}
