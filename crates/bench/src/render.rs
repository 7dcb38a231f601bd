//! `spdeshape-bench render`: a picture and a viewer page.
use anyhow::{bail, Context, Result};
use clap::Args;
use spdeshape_io::{Data, ReadOptions};
use spdeshape_render::{render, RenderSettings, Scene};
use std::path::PathBuf;

/// Options of `spdeshape bench render`.
#[derive(Args)]
pub struct BenchRenderArgs {
    /// The surface (pycortex S1's left pial, 152,893 vertices, from scripts/fetch-data.sh).
    #[arg(long, default_value = "bench-data/pycortex_S1/pia_lh.gii")]
    surface: PathBuf,
    /// Repetitions (the median is reported).
    #[arg(long, default_value_t = 5)]
    repeats: usize,
    /// Chromium, to time opening the viewer page (default: `chromium` on the PATH).
    #[arg(long)]
    chromium: Option<PathBuf>,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// `spdeshape bench render`: a 1600x1200 picture of a surface coloured by a field (the
/// render, the PNG encoding, the whole command), and the viewer page's size and the time a
/// headless browser takes to report it loaded.
pub fn bench(a: BenchRenderArgs) -> Result<()> {
    use std::time::Instant;
    let t = Instant::now();
    let data = spdeshape_io::read(&a.surface, &ReadOptions::default())?.data;
    let read_s = t.elapsed().as_secs_f64();
    let Data::Tri(m) = &data else {
        bail!("{}: not a triangle surface", a.surface.display());
    };
    let field: Vec<f64> = m.vertices().iter().map(|p| p[2]).collect();
    println!(
        "{}: {} vertices, {} faces (read {read_s:.3} s)",
        a.surface.display(),
        m.n_vertices(),
        m.faces().len()
    );
    let s = RenderSettings {
        field_name: Some("z".into()),
        units: Some("mm".into()),
        ..RenderSettings::default()
    };
    let (mut scene_t, mut draw_t, mut png_t) = (Vec::new(), Vec::new(), Vec::new());
    let mut png = Vec::new();
    for _ in 0..a.repeats.max(1) {
        let t = Instant::now();
        let scene = Scene::of_tri(m, Some(&field))?;
        scene_t.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let r = render(&scene, &s)?;
        draw_t.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        png = spdeshape_render::encode_png(&r.frame)?;
        png_t.push(t.elapsed().as_secs_f64());
    }
    let (sc, dr, pn) = (median(scene_t), median(draw_t), median(png_t));
    println!("render 1600x1200 (median of {}): scene {sc:.3} s, draw {dr:.3} s, PNG {pn:.3} s ({} KB); total {:.3} s", a.repeats.max(1), png.len() / 1024, sc + dr + pn);
    let t = Instant::now();
    let page = spdeshape_render::html::viewer_html(&spdeshape_render::html::ViewerInput {
        title: "bench".into(),
        vertices: m.vertices(),
        triangles: m.faces(),
        fields: vec![("z".into(), field.clone())],
        ..Default::default()
    })?;
    let html_s = t.elapsed().as_secs_f64();
    let dir = tempfile::tempdir()?;
    let path = dir.path().join("view.html");
    std::fs::write(&path, &page)?;
    println!(
        "viewer page: {:.2} MB (one field), built in {html_s:.3} s",
        page.len() as f64 / 1e6
    );
    let chromium = a
        .chromium
        .clone()
        .unwrap_or_else(|| PathBuf::from("chromium"));
    let open = |url: &str| -> Result<(f64, String)> {
        let t = Instant::now();
        let out = std::process::Command::new(&chromium)
            .args([
                "--headless",
                "--no-sandbox",
                "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader",
                "--virtual-time-budget=60000",
                "--dump-dom",
            ])
            .arg(url)
            .output()
            .with_context(|| format!("running {}", chromium.display()))?;
        Ok((
            t.elapsed().as_secs_f64(),
            String::from_utf8_lossy(&out.stdout).to_string(),
        ))
    };
    match open("about:blank") {
        Ok(_) => {
            let mut base = Vec::new();
            let mut full = Vec::new();
            for _ in 0..3 {
                base.push(open("about:blank")?.0);
                let (s, dom) = open(&format!("file://{}", path.display()))?;
                if !dom.contains("data-status=\"loaded\"") {
                    bail!("the viewer page did not report loaded in the browser");
                }
                full.push(s);
            }
            let (b, f) = (median(base), median(full));
            println!("browser (headless Chromium, software WebGL, median of 3): the page loaded in {f:.2} s, of which {b:.2} s is the browser's own start (about:blank): {:.2} s for the page", f - b);
        }
        Err(e) => println!("browser: not timed ({e})"),
    }
    Ok(())
}
