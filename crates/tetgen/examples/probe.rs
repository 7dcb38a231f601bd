//! Probe.
use spdeshape_meshgen::{pair::SurfacePair, repair, shell::Shell};
fn load(p: &str) -> spdeshape_mesh::TriMesh {
    match spdeshape_io::read(p.as_ref(), &Default::default())
        .unwrap()
        .data
    {
        spdeshape_io::Data::Tri(m) => m,
        _ => panic!(),
    }
}
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let pial = load(&a[1]);
    let white = load(&a[2]);
    let rounds: usize = a.get(3).map(|s| s.parse().unwrap()).unwrap_or(3);
    let push: f64 = a.get(4).map(|s| s.parse().unwrap()).unwrap_or(0.5);
    let smooth: usize = a.get(5).map(|s| s.parse().unwrap()).unwrap_or(3);
    let mut pair = SurfacePair::new(&pial, &white).unwrap();
    let tol = pair.default_wall_tol();
    let cortex = pair.auto_cortex(tol);
    println!(
        "mean edge {} medial {}",
        pair.mean_edge(),
        cortex.iter().filter(|c| !**c).count()
    );
    let shell = Shell::build(&pair, &cortex).unwrap();
    println!(
        "loops {} dropped {}",
        shell.loops,
        shell.dropped_cortex.len()
    );
    let t = std::time::Instant::now();
    let (_, c, _) = repair::detect(&pair, &shell);
    println!("detect {:.2}s {:?}", t.elapsed().as_secs_f64(), c);
    let out = repair::repair(
        &mut pair,
        &shell,
        &repair::RepairParams {
            rounds,
            push,
            smooth,
            ..Default::default()
        },
    );
    for r in &out.rounds {
        println!("{:?} moved {} {}", r.found, r.pial_moved, r.white_moved);
    }
    println!("remaining {:?}", out.remaining);
}
