//! The meshing steps before tetrahedralization: shell topology, the automatic medial wall,
//! paired decimation, and the defect detector against a brute-force count.

use spdeshape_mesh::{shapes::icosphere, TriMesh};
use spdeshape_meshgen::intersect::self_intersections;
use spdeshape_meshgen::pair::{signed_volume, SurfacePair};
use spdeshape_meshgen::predicates::triangles_intersect;
use spdeshape_meshgen::{decimate::decimate, Shell};

fn sphere_pair(level: usize, wall_z: Option<f64>) -> SurfacePair {
    let s = icosphere(level, 1.0);
    let white: Vec<[f64; 3]> = s
        .vertices()
        .iter()
        .map(|p| {
            let r = match wall_z {
                Some(z) if p[2] > z => 1.0,
                _ => 0.6,
            };
            [r * p[0], r * p[1], r * p[2]]
        })
        .collect();
    let w = TriMesh::new(white, s.faces().to_vec()).unwrap();
    SurfacePair::new(&s, &w).unwrap()
}

fn closed_and_oriented(v: Vec<[f64; 3]>, f: Vec<[u32; 3]>) -> TriMesh {
    let m = TriMesh::new(v, f).unwrap();
    let t = m.topology();
    assert!(t.is_closed() && t.is_manifold() && t.is_consistently_oriented());
    m
}

#[test]
fn shell_without_wall_is_two_spheres_enclosing_the_shell_volume() {
    let pair = sphere_pair(3, None);
    let shell = Shell::build(&pair, &vec![true; pair.n_vertices()]).unwrap();
    let m = closed_and_oriented(shell.positions(&pair), shell.faces.clone());
    assert_eq!(m.topology().components.count, 2);
    let want = signed_volume(&pair.pial, &pair.faces) - signed_volume(&pair.white, &pair.faces);
    let got = signed_volume(m.vertices(), m.faces());
    assert!((got - want).abs() < 1e-13 * want);
    assert!(self_intersections(m.vertices(), m.faces()).is_empty());
}

#[test]
fn shell_with_a_wall_is_one_closed_surface_of_genus_zero() {
    let pair = sphere_pair(3, Some(0.7));
    let cortex = pair.auto_cortex(pair.default_wall_tol());
    let wall = pair.pial.iter().filter(|p| p[2] > 0.7).count();
    assert_eq!(cortex.iter().filter(|&&c| !c).count(), wall);
    let shell = Shell::build(&pair, &cortex).unwrap();
    assert_eq!(shell.loops, 1);
    let m = closed_and_oriented(shell.positions(&pair), shell.faces.clone());
    let t = m.topology();
    assert_eq!(t.components.count, 1);
    assert_eq!(t.genus(), Some(0));
    assert!(signed_volume(m.vertices(), m.faces()) > 0.0);
}

#[test]
fn an_isolated_thin_spot_stays_cortex() {
    // Make pial = white at one vertex far from the wall: a thin spot, not a wall.
    let mut pair = sphere_pair(3, Some(0.7));
    let v = (0..pair.n_vertices())
        .min_by(|&a, &b| pair.pial[a][2].total_cmp(&pair.pial[b][2]))
        .unwrap();
    pair.white[v] = pair.pial[v];
    let cortex = pair.auto_cortex(pair.default_wall_tol());
    assert!(cortex[v]);
}

#[test]
fn paired_decimation_keeps_both_surfaces_valid_and_corresponding() {
    let pair = sphere_pair(4, None);
    let before = pair.faces.len();
    let (d, cortex, rep) = decimate(&pair, &vec![true; pair.n_vertices()], 1000).unwrap();
    assert!(rep.faces_after <= 1000 && rep.faces_after >= 900, "{rep:?}");
    assert_eq!(before - d.faces.len(), 2 * rep.vertices_removed);
    // Kept vertices are input vertices at their input positions; removed ones are unused.
    assert_eq!(d.pial, pair.pial);
    assert_eq!(d.white, pair.white);
    let used: std::collections::BTreeSet<u32> = d.faces.iter().flatten().copied().collect();
    assert_eq!(used.len(), pair.n_vertices() - rep.vertices_removed);
    assert!(used.iter().all(|&v| cortex[v as usize]));
    for x in [&d.pial, &d.white] {
        let m = closed_and_oriented(x.clone(), d.faces.clone());
        // Euler characteristic on the used vertices: still a sphere.
        let edges = m.topology().edges.len() as i64;
        assert_eq!(used.len() as i64 - edges + d.faces.len() as i64, 2);
        assert!(self_intersections(m.vertices(), m.faces()).is_empty());
        // Still a sphere: the volume changes by a few percent at most.
        let v0 = signed_volume(x, &pair.faces);
        assert!((signed_volume(x, &d.faces) / v0 - 1.0).abs() < 0.05);
    }
    // Deterministic.
    let again = decimate(&pair, &vec![true; pair.n_vertices()], 1000)
        .unwrap()
        .0;
    assert_eq!(again.faces, d.faces);
}

#[test]
fn detector_agrees_with_brute_force_on_a_crumpled_sphere() {
    let s = icosphere(2, 1.0);
    // Deterministic crumpling: 3-D offsets about the edge length fold the surface (radial
    // noise alone never does: a star-shaped surface stays embedded).
    let v: Vec<[f64; 3]> = s
        .vertices()
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let u = |k: usize| (((i * 7919 + k * 104729) % 211) as f64 / 210.0 - 0.5) * 0.7;
            [p[0] + u(1), p[1] + u(2), p[2] + u(3)]
        })
        .collect();
    let f = s.faces();
    let fast = self_intersections(&v, f);
    let mut slow = Vec::new();
    for a in 0..f.len() {
        for b in a + 1..f.len() {
            let mut shared = Vec::new();
            for i in 0..3 {
                for j in 0..3 {
                    if f[a][i] == f[b][j] {
                        shared.push((i, j));
                    }
                }
            }
            let p = |t: [u32; 3]| [&v[t[0] as usize], &v[t[1] as usize], &v[t[2] as usize]];
            if triangles_intersect(p(f[a]), p(f[b]), &shared) {
                slow.push((a as u32, b as u32));
            }
        }
    }
    assert!(!slow.is_empty());
    assert_eq!(fast, slow);
}

#[test]
fn remeshing_collapses_the_folded_spikes_on_both_surfaces_alike() {
    use spdeshape_meshgen::remesh::collapse_involved;
    use spdeshape_meshgen::stress::{perturb, Perturbation};
    let before = sphere_pair(3, None);
    let mut cortex = vec![true; before.n_vertices()];
    let spikes = Perturbation::Spikes {
        count: 4,
        past: 0.6,
    };
    let mut pair = perturb(&before, &cortex, &spikes, 3);
    let spiked = pair.clone();
    // The spikes: the moved vertex, and the neighbour it was moved past.
    let made: Vec<(u32, u32)> = (0..pair.n_vertices())
        .filter(|&u| pair.pial[u] != before.pial[u])
        .map(|u| {
            let v = pair
                .faces
                .iter()
                .flatten()
                .copied()
                .find(|&v| {
                    let (a, b, c) = (before.pial[u], before.pial[v as usize], pair.pial[u]);
                    v as usize != u
                        && (0..3).all(|k| (c[k] - (b[k] + 0.6 * (b[k] - a[k]))).abs() < 1e-12)
                })
                .unwrap();
            (u as u32, v)
        })
        .collect();
    assert_eq!(made.len(), 4);
    let shell = Shell::build(&pair, &cortex).unwrap();
    let hits = self_intersections(&shell.positions(&pair), &shell.faces);
    assert!(hits.len() >= 4, "{} pairs", hits.len());
    // Rounds as gm-mesh runs them: collapse in each knot of what detection finds, detect again.
    let mut done = Vec::new();
    for _ in 0..4 {
        let shell = Shell::build(&pair, &cortex).unwrap();
        let hits = self_intersections(&shell.positions(&pair), &shell.faces);
        if hits.is_empty() {
            break;
        }
        let involved: Vec<Vec<[u32; 3]>> = hits
            .iter()
            .map(|&(f, g)| {
                [f, g]
                    .map(|f| shell.faces[f as usize].map(|v| shell.source[v as usize].1))
                    .to_vec()
            })
            .collect();
        let round = collapse_involved(&mut pair, &mut cortex, &involved);
        // One collapse per knot: the spikes are apart, so at most one near each.
        assert!(!round.is_empty() && round.len() <= made.len(), "{round:?}");
        done.extend(round);
    }
    // One vertex taken out per spike, and it is one of the folded edge's two ends (both
    // are in every triangle of its knot's fan): the rest of the sphere is untouched.
    assert_eq!(done.len(), made.len(), "{done:?}");
    for &(u, v) in &made {
        let at: Vec<_> = done
            .iter()
            .filter(|c| c.removed == u || c.removed == v)
            .collect();
        assert_eq!(at.len(), 1, "spike {u}-{v}: {done:?}");
    }
    assert_eq!(pair.faces.len(), before.faces.len() - 2 * done.len());
    for c in &done {
        assert!(!cortex[c.removed as usize]);
        assert!(pair.faces.iter().all(|f| !f.contains(&c.removed)));
    }
    // Collapses move no vertex.
    assert_eq!((&pair.pial, &pair.white), (&spiked.pial, &spiked.white));
    // Still one triangulation for both closed, oriented surfaces, positive volumes, and no
    // intersection left.
    let used: Vec<usize> = (0..pair.n_vertices()).filter(|&v| cortex[v]).collect();
    let mut index = vec![u32::MAX; pair.n_vertices()];
    for (i, &v) in used.iter().enumerate() {
        index[v] = i as u32;
    }
    let faces: Vec<[u32; 3]> = pair
        .faces
        .iter()
        .map(|f| f.map(|v| index[v as usize]))
        .collect();
    for x in [&pair.pial, &pair.white] {
        let v: Vec<[f64; 3]> = used.iter().map(|&i| x[i]).collect();
        let m = closed_and_oriented(v.clone(), faces.clone());
        assert!(signed_volume(m.vertices(), m.faces()) > 0.0);
        assert!(self_intersections(&v, &faces).is_empty());
    }
    let shell = Shell::build(&pair, &cortex).unwrap();
    assert!(self_intersections(&shell.positions(&pair), &shell.faces).is_empty());
    // Nothing involved, nothing done; and a vertex on the cortex border is never taken out.
    let mut c2 = cortex.clone();
    assert!(collapse_involved(&mut pair.clone(), &mut c2, &[]).is_empty());
    let mut walled = sphere_pair(3, Some(0.8));
    let mut wc = walled.auto_cortex(walled.default_wall_tol());
    let border: Vec<Vec<[u32; 3]>> = walled
        .faces
        .iter()
        .filter(|f| f.iter().any(|&v| wc[v as usize]) && f.iter().any(|&v| !wc[v as usize]))
        .map(|f| vec![*f])
        .collect();
    assert!(!border.is_empty());
    let wc0 = wc.clone();
    for c in collapse_involved(&mut walled, &mut wc, &border) {
        let ring: Vec<u32> = walled
            .faces
            .iter()
            .filter(|f| f.contains(&c.into))
            .flat_map(|f| *f)
            .collect();
        assert!(ring.iter().all(|&w| wc0[w as usize]), "{c:?}");
        assert!(wc0[c.removed as usize]);
    }
}
