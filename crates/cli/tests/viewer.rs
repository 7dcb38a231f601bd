//! The viewer in a real browser: `spdeshape view` writes the page, headless Chromium opens
//! it (software WebGL), the page reports that the mesh is loaded, and screenshots show the
//! mesh where it must be and change when the field does.
//!
//! Chromium comes from `$SPDESHAPE_CHROMIUM`, else `chromium` on the PATH (`.ci/run`
//! installs Debian's). Without it the test fails and says how to install it.
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use spdeshape_io::{read, write, Data, ReadOptions, WriteOptions};
use spdeshape_mesh::Field;

fn chromium() -> PathBuf {
    spdeshape_testkit::chromium("the viewer test").expect("checked at the start of the test")
}

fn browser(page: &Path, hash: &str, extra: &[&str]) -> std::process::Output {
    let url = format!("file://{}#{hash}", page.display());
    let out = Command::new(chromium())
        .args([
            "--headless",
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
        ])
        .args([
            "--virtual-time-budget=20000",
            "--window-size=640,480",
            "--hide-scrollbars",
        ])
        .args(extra)
        .arg(url)
        .output()
        .expect("chromium runs");
    assert!(
        out.status.success(),
        "chromium failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn screenshot(page: &Path, hash: &str, to: &Path) -> (u32, u32, Vec<u8>) {
    let arg = format!("--screenshot={}", to.display());
    browser(page, hash, &[&arg]);
    let dec = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(to).unwrap()));
    let mut r = dec.read_info().unwrap();
    let mut buf = vec![0; r.output_buffer_size()];
    let info = r.next_frame(&mut buf).unwrap();
    let ch = info.color_type.samples();
    let rgb = buf[..info.buffer_size()]
        .chunks(ch)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    (info.width, info.height, rgb)
}

#[test]
fn the_viewer_loads_in_a_browser_and_switching_the_field_changes_the_picture() {
    if spdeshape_testkit::chromium(
        "the_viewer_loads_in_a_browser_and_switching_the_field_changes_the_picture",
    )
    .is_none()
    {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let pial = common::data("fsaverage5/pial_left.gii.gz");
    let Data::Tri(mut m) = read(&pial, &ReadOptions::default()).unwrap().data else {
        panic!("a surface")
    };
    let z: Vec<f64> = m.vertices().iter().map(|p| p[2]).collect();
    let y: Vec<f64> = m.vertices().iter().map(|p| -p[1]).collect();
    m.point_fields_mut().insert(Field::scalar("z", z)).unwrap();
    m.point_fields_mut()
        .insert(Field::scalar("minus_y", y))
        .unwrap();
    let mesh = dir.path().join("lh.vtu");
    write(&mesh, &Data::Tri(m), &WriteOptions::default()).unwrap();
    let page = dir.path().join("view.html");
    common::ok(&common::run(&[&"view", &mesh, &"-o", &page]));

    let dom = String::from_utf8(browser(&page, "", &["--dump-dom"]).stdout).unwrap();
    assert!(
        dom.contains("data-status=\"loaded\""),
        "the page did not report loaded: {}",
        &dom[..dom.len().min(400)]
    );

    let (w, h, a) = screenshot(&page, "field=z", &dir.path().join("a.png"));
    let (_, _, b) = screenshot(&page, "field=minus_y", &dir.path().join("b.png"));
    // the mesh: non-white pixels below the control panel, in the middle of the window
    let mesh_px = |img: &[u8], x: u32, y: u32| {
        let k = 3 * (y * w + x) as usize;
        img[k..k + 3].iter().any(|&c| c < 235)
    };
    let (y0, y1) = (h / 4, h - h / 8);
    let region: Vec<(u32, u32)> = (y0..y1).flat_map(|y| (0..w).map(move |x| (x, y))).collect();
    let covered =
        region.iter().filter(|&&(x, y)| mesh_px(&a, x, y)).count() as f64 / region.len() as f64;
    assert!(
        (0.2..0.8).contains(&covered),
        "the mesh covers {covered:.2} of the view"
    );
    // the hemisphere is centred: its left and right halves are both covered
    let half = |lo: u32, hi: u32| {
        region
            .iter()
            .filter(|&&(x, y)| x >= lo && x < hi && mesh_px(&a, x, y))
            .count()
    };
    assert!(half(0, w / 2) > region.len() / 20 && half(w / 2, w) > region.len() / 20);
    let differ = region
        .iter()
        .filter(|&&(x, y)| {
            let k = 3 * (y * w + x) as usize;
            mesh_px(&a, x, y) && (0..3).any(|c| (a[k + c] as i32 - b[k + c] as i32).abs() > 20)
        })
        .count() as f64;
    let on_mesh = region.iter().filter(|&&(x, y)| mesh_px(&a, x, y)).count() as f64;
    assert!(
        differ > 0.3 * on_mesh,
        "switching the field changed {differ} of {on_mesh} mesh pixels"
    );
}
