//! Local remeshing, the repair's last step (docs/math.md §12, step 3): paired half-edge
//! collapses of the smallest triangles still involved in an intersection.
//!
//! What the push rounds, the smoothing and the fold step leave is usually a knot of a few
//! tiny or needle-shaped triangles whose vertices cannot move far enough within the move
//! cap. Collapsing one of their edges takes a vertex out and re-fans its ring from a
//! neighbour that stays where it is. The same collapse is made on the pial and on the white
//! surface, so the two keep one triangulation and vertex `i` of one still matches vertex
//! `i` of the other; a removed vertex stays in the arrays, unused and out of the cortex
//! (the decimation's convention), and is reported.

use crate::decimate::{quality, MIN_QUALITY};
use crate::fans::Fans;
use crate::pair::SurfacePair;
use spdeshape_mesh::vec3;

/// One collapse: input vertex `removed` was taken out and its triangles re-fanned at
/// `into` (on both surfaces).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Collapse {
    /// The vertex taken out of both surfaces.
    pub removed: u32,
    /// Its neighbour that took over its triangles.
    pub into: u32,
}

/// Collapses, on both surfaces alike, one edge in each knot of `pairs` (each entry: the
/// surface triangles, as triples of surface vertices, of one remaining intersecting pair;
/// a medial-band face is left out). A knot is a connected set of such triangles: two
/// triangles of one pair, or two sharing a vertex, are in the same knot. In each knot the
/// vertex to take out is the one in the most of its triangles (ties: the one in the
/// smallest triangle, by the smaller of its pial and white areas, then the lower index),
/// into its neighbour along the shortest edge (by the longer of its pial and white
/// lengths); the next candidates follow in that order until one collapse is allowed. A
/// collapse `u -> v` is made only when
/// - `u` and every neighbour of `u` are cortex (the cut loops and the medial wall stay
///   as they are);
/// - the link condition holds (`u` and `v` share exactly the two vertices opposite their
///   edge, `v` and those two keep at least three neighbours): the surfaces stay closed
///   manifolds;
/// - on each surface every re-fanned triangle faces the same side as the ring around the
///   edge (positive dot product of its normal with the area-weighted normal of all
///   triangles around `u` and `v`; the folded triangles being removed are too few to turn
///   that normal) and has quality `4√3·area / Σ edge²` at least 0.1.
///
/// One collapse per knot and call: what it leaves is judged by the next detection.
/// Updates `pair.faces` (two triangles fewer per collapse) and sets `cortex[u] = false`.
/// Returns the collapses made, in order.
pub fn collapse_involved(
    pair: &mut SurfacePair,
    cortex: &mut [bool],
    pairs: &[Vec<[u32; 3]>],
) -> Vec<Collapse> {
    let mut fans = Fans::new(pair.n_vertices(), &pair.faces);
    let xs = [&pair.pial, &pair.white];
    let area = |t: &[u32; 3]| -> f64 {
        xs.iter()
            .map(|x| vec3::triangle_area(&x[t[0] as usize], &x[t[1] as usize], &x[t[2] as usize]))
            .fold(f64::INFINITY, f64::min)
    };
    let length = |a: u32, b: u32| -> f64 {
        xs.iter()
            .map(|x| vec3::dist(&x[a as usize], &x[b as usize]))
            .fold(0.0, f64::max)
    };
    // Knots: union-find over the triangles, joined by pair and by shared vertex.
    let mut tris: Vec<[u32; 3]> = pairs.iter().flatten().copied().collect();
    tris.sort_unstable();
    tris.dedup();
    let id = |t: &[u32; 3]| tris.binary_search(t).expect("listed");
    let mut parent: Vec<usize> = (0..tris.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let join = |parent: &mut Vec<usize>, a: usize, b: usize| {
        let (ra, rb) = (root(parent, a), root(parent, b));
        if ra != rb {
            parent[ra.max(rb)] = ra.min(rb);
        }
    };
    for p in pairs {
        for w in p.windows(2) {
            join(&mut parent, id(&w[0]), id(&w[1]));
        }
    }
    let mut first_at: std::collections::HashMap<u32, usize> = Default::default();
    for (i, t) in tris.iter().enumerate() {
        for &v in t {
            if let Some(&j) = first_at.get(&v) {
                join(&mut parent, i, j);
            } else {
                first_at.insert(v, i);
            }
        }
    }
    let mut knots: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for i in 0..tris.len() {
        let r = root(&mut parent, i);
        knots.entry(r).or_default().push(i);
    }
    let mut done = Vec::new();
    for members in knots.values() {
        // Candidates to take out: (triangles of the knot it is in, smallest such area).
        let mut count: std::collections::BTreeMap<u32, (usize, f64)> = Default::default();
        for &i in members {
            let a = area(&tris[i]);
            for &v in &tris[i] {
                let e = count.entry(v).or_insert((0, f64::INFINITY));
                e.0 += 1;
                e.1 = e.1.min(a);
            }
        }
        let mut cands: Vec<(u32, usize, f64)> =
            count.into_iter().map(|(v, (k, a))| (v, k, a)).collect();
        cands.sort_by(|x, y| y.1.cmp(&x.1).then(x.2.total_cmp(&y.2)).then(x.0.cmp(&y.0)));
        'cands: for &(u, _, _) in &cands {
            let u = u as usize;
            if !cortex[u] {
                continue;
            }
            let nu = fans.neighbours(u);
            if nu.iter().any(|&w| !cortex[w as usize]) {
                continue;
            }
            let mut ring = nu.clone();
            ring.sort_by(|&a, &b| {
                length(u as u32, a)
                    .total_cmp(&length(u as u32, b))
                    .then(a.cmp(&b))
            });
            'ring: for v in ring {
                let v = v as usize;
                let nv = fans.neighbours(v);
                let Some(shared) = fans.link(u, v, &nu, &nv) else {
                    continue;
                };
                // After the collapse v has nu + nv - 4 neighbours and each of the two
                // vertices opposite the edge one fewer: all must keep at least three.
                let opposite_ok = shared.iter().all(|&f| {
                    fans.faces[f as usize]
                        .iter()
                        .filter(|&&w| w as usize != u && w as usize != v)
                        .all(|&w| fans.neighbours(w as usize).len() >= 4)
                });
                if nu.len() + nv.len() < 7 || !opposite_ok {
                    continue;
                }
                let refanned: Vec<[u32; 3]> = fans.vf[u]
                    .iter()
                    .filter(|&&f| !shared.contains(&f))
                    .map(|&f| {
                        fans.faces[f as usize].map(|w| if w as usize == u { v as u32 } else { w })
                    })
                    .collect();
                for x in &xs {
                    let p = |w: u32| &x[w as usize];
                    let mut normal = [0.0; 3];
                    for &f in fans.vf[u].iter().chain(&fans.vf[v]) {
                        let g = fans.faces[f as usize];
                        let nf =
                            vec3::cross(&vec3::sub(p(g[1]), p(g[0])), &vec3::sub(p(g[2]), p(g[0])));
                        normal = [0, 1, 2].map(|c| normal[c] + nf[c]);
                    }
                    for m in &refanned {
                        let (n1, q1) = quality(p(m[0]), p(m[1]), p(m[2]));
                        if vec3::dot(&n1, &normal) <= 0.0 || q1 < MIN_QUALITY {
                            continue 'ring;
                        }
                    }
                }
                fans.collapse(u, v, &shared);
                cortex[u] = false;
                done.push(Collapse {
                    removed: u as u32,
                    into: v as u32,
                });
                break 'cands;
            }
        }
    }
    pair.faces = fans.into_faces();
    done
}
