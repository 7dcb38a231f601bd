//! Find and repair defects of the shell: self-intersections of each surface, crossings
//! between them (white outside pial), and contacts with the medial band.

use crate::intersect::self_intersections;
use crate::pair::{vertex_normals, Side, SurfacePair};
use crate::shell::{Shell, BAND};
use spdeshape_mesh::{vec3, Point};

/// Repair settings. Lengths are in the surfaces' units (mm for FreeSurfer).
#[derive(Clone, Debug, serde::Serialize)]
pub struct RepairParams {
    /// Rounds of detect, move, smooth (the authors' pipeline: 3).
    pub rounds: usize,
    /// How far a marked vertex moves along its normal per round (white inwards, pial
    /// outwards; the authors use 0.5 mm).
    pub push: f64,
    /// Rings of neighbours around a defect's vertices that move with them.
    pub rings: usize,
    /// Laplacian smoothing passes over the moved vertices after each push (step 1/2).
    pub smooth: usize,
    /// Escalation rounds of each kind after the push rounds leave defects (docs/math.md
    /// §12): first capped Taubin smoothing of the faces still involved and their rings, then
    /// moving the offending vertices towards the other surface. 0 turns escalation off.
    pub escalate: usize,
    /// The most a push round or a smoothing step may move a vertex away from where it
    /// started (surface units; 2 mm, below the cortex's mean thickness of about 2.5 mm):
    /// after each such step a vertex further away is put back on the sphere of this radius
    /// around its start. Only [`Step::Towards`] on a fold may move further (it is bounded
    /// by the distance to the other surface instead).
    pub max_move: f64,
    /// Rounds of local remeshing ([`Step::Remesh`], docs/math.md §12) when the push
    /// rounds and the escalation leave defects: each collapses an edge of every smallest
    /// triangle still involved (on both surfaces alike, [`crate::remesh::collapse_involved`])
    /// and runs the whole repair again on the new triangulation, moves still measured from
    /// the input positions and capped by `max_move`. 0 turns it off.
    pub remesh: usize,
    /// Also count the near contacts of the repaired shell for the report (a diagnostic:
    /// about 0.2 s on a 120k-face pair; `bench gm-mesh --corpus` turns it on).
    pub count_near: bool,
}

impl Default for RepairParams {
    fn default() -> Self {
        RepairParams {
            rounds: 3,
            push: 0.5,
            rings: 1,
            smooth: 5,
            escalate: 8,
            max_move: 2.0,
            remesh: 4,
            count_near: false,
        }
    }
}

/// The escalation steps, in the order they are tried.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Step {
    /// A push round (white inwards, pial outwards, or towards the other surface for a
    /// self-intersection; then Laplacian smoothing).
    Push,
    /// Taubin smoothing (λ = 0.5, μ = −0.53, 10 passes) of the involved vertices and two
    /// rings, each vertex kept within `max_move` of where it started.
    Smooth,
    /// The vertices of a self-intersecting fold moved a quarter of the way to their
    /// counterpart on the other surface (pial folds inwards, white blades outwards), one ring
    /// half as far; crossings pushed apart by half the push.
    Towards,
    /// Local remeshing: one edge of each smallest triangle still involved collapsed on
    /// both surfaces (the removed vertices are reported), then the repair from its start.
    Remesh,
}

/// Defects found by one detection pass, by kind of face pair.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct DefectCounts {
    /// Intersecting face pairs in all.
    pub pairs: usize,
    /// Pial face against pial face.
    pub pial_pial: usize,
    /// White face against white face.
    pub white_white: usize,
    /// Pial against white (white outside pial).
    pub pial_white: usize,
    /// Any pair with a medial-band face.
    pub band: usize,
    /// Surface vertices touched by a defect, pial and white counted apart.
    pub vertices: usize,
}

/// What one repair round did.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RoundReport {
    /// Which step the round ran.
    pub step: Step,
    /// Defects found at the start of the round.
    pub found: DefectCounts,
    /// Pial vertices moved in this round.
    pub pial_moved: usize,
    /// White vertices moved in this round.
    pub white_moved: usize,
    /// Vertices taken out of both surfaces in this round ([`Step::Remesh`]; 0 otherwise).
    pub removed: usize,
    /// Whether the round's moves were kept. Each escalation step runs all its rounds and
    /// then goes back to the state with the fewest intersecting pairs it has seen (the one
    /// it started from included): the rounds after that state are undone. Push rounds are
    /// always kept.
    pub kept: bool,
}

impl RoundReport {
    /// A kept round of `step` that moved `moved` (pial, white) vertices, with what detection
    /// `found` at its start.
    fn moving(step: Step, found: &DefectCounts, moved: [usize; 2]) -> Self {
        RoundReport {
            step,
            found: found.clone(),
            pial_moved: moved[0],
            white_moved: moved[1],
            removed: 0,
            kept: true,
        }
    }
}

/// The rounds of one step in `rounds`: their count, with how many were undone ("8 (2
/// undone)"), or "0".
pub fn rounds_of(rounds: &[RoundReport], step: Step) -> String {
    let of: Vec<bool> = rounds
        .iter()
        .filter(|x| x.step == step)
        .map(|x| x.kept)
        .collect();
    match of.iter().filter(|&&k| !k).count() {
        0 => of.len().to_string(),
        u => format!("{} ({u} undone)", of.len()),
    }
}

/// What the rounds did, step by step: "push 3, smoothing 8 (8 undone), fold 4, remesh 1
/// (2 vertices out)".
pub fn summary(rounds: &[RoundReport]) -> String {
    let removed: usize = rounds.iter().map(|r| r.removed).sum();
    format!(
        "push {}, smoothing {}, fold {}, remesh {} ({removed} vertices out)",
        rounds_of(rounds, Step::Push),
        rounds_of(rounds, Step::Smooth),
        rounds_of(rounds, Step::Towards),
        rounds_of(rounds, Step::Remesh),
    )
}

/// Per-vertex defect marks of one detection pass (`#V` each).
#[derive(Clone, Debug)]
pub struct DefectMap {
    /// Number of intersecting face pairs touching each pial vertex.
    pub pial: Vec<u32>,
    /// The same for the white vertices.
    pub white: Vec<u32>,
    /// Direction votes per pial vertex: +1 outwards for each crossing with the white
    /// surface or the band, -1 inwards for each pial self-intersection.
    pub pial_vote: Vec<i32>,
    /// Direction votes per white vertex: -1 inwards for each crossing, +1 outwards for each
    /// white self-intersection.
    pub white_vote: Vec<i32>,
}

/// Detects the intersecting face pairs of `shell` at the pair's current positions.
pub fn detect(pair: &SurfacePair, shell: &Shell) -> (Vec<(u32, u32)>, DefectCounts, DefectMap) {
    let pos = shell.positions(pair);
    let hits = self_intersections(&pos, &shell.faces);
    let (c, map) = classify(pair, shell, &hits);
    (hits, c, map)
}

/// The near contacts of `shell` (non-adjacent faces closer than [`NEAR`] times their mean
/// edge, not intersecting), counted and marked as [`detect`] does intersections.
pub fn detect_near(
    pair: &SurfacePair,
    shell: &Shell,
) -> (Vec<(u32, u32)>, DefectCounts, DefectMap) {
    let pos = shell.positions(pair);
    let hits = crate::intersect::near_contacts(&pos, &shell.faces, NEAR);
    let (c, map) = classify(pair, shell, &hits);
    (hits, c, map)
}

/// The separation below which two non-adjacent shell faces are a near contact, relative to
/// their mean edge length: an exact intersection test passes them; the report counts them.
pub const NEAR: f64 = 0.05;

fn classify(pair: &SurfacePair, shell: &Shell, hits: &[(u32, u32)]) -> (DefectCounts, DefectMap) {
    let n = pair.n_vertices();
    let mut map = DefectMap {
        pial: vec![0; n],
        white: vec![0; n],
        pial_vote: vec![0; n],
        white_vote: vec![0; n],
    };
    let mut c = DefectCounts {
        pairs: hits.len(),
        ..Default::default()
    };
    for &(f, g) in hits {
        let (lf, lg) = (shell.labels[f as usize], shell.labels[g as usize]);
        if lf == BAND || lg == BAND {
            c.band += 1;
        } else if lf != lg {
            c.pial_white += 1;
        } else if lf == Side::Pial as u8 {
            c.pial_pial += 1;
        } else {
            c.white_white += 1;
        }
        // A self-intersection of one surface (sulcal banks of the pial surface touching,
        // gyral blades of the white surface touching) is undone by moving that surface
        // towards the other; a crossing by moving them apart.
        let own = lf == lg && lf != BAND;
        for face in [f, g] {
            for &v in &shell.faces[face as usize] {
                let (s, i) = shell.source[v as usize];
                match s {
                    Side::Pial => {
                        map.pial[i as usize] += 1;
                        map.pial_vote[i as usize] += if own { -1 } else { 1 };
                    }
                    Side::White => {
                        map.white[i as usize] += 1;
                        map.white_vote[i as usize] += if own { 1 } else { -1 };
                    }
                }
            }
        }
    }
    c.vertices = map
        .pial
        .iter()
        .chain(&map.white)
        .filter(|&&k| k > 0)
        .count();
    (c, map)
}

/// Summary statistics of how far the vertices of one surface moved.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct MoveStats {
    /// Vertices that moved at all.
    pub moved: usize,
    /// Vertices that moved more than 0.5, 1 and 2 surface units (mm).
    pub over: [usize; 3],
    /// The 99th percentile of the moves of the vertices that moved.
    pub p99: f64,
    /// The largest move.
    pub max: f64,
}

impl MoveStats {
    /// The statistics of per-vertex moves.
    pub fn of(moves: &[f64]) -> Self {
        let mut m: Vec<f64> = moves.iter().copied().filter(|&d| d > 0.0).collect();
        m.sort_by(f64::total_cmp);
        let over = [0.5, 1.0, 2.0].map(|t| m.iter().filter(|&&d| d > t).count());
        let p99 = if m.is_empty() {
            0.0
        } else {
            m[((m.len() - 1) as f64 * 0.99).round() as usize]
        };
        MoveStats {
            moved: m.len(),
            over,
            p99,
            max: m.last().copied().unwrap_or(0.0),
        }
    }
}

/// The outcome of [`repair`].
#[derive(Clone, Debug)]
pub struct RepairOutcome {
    /// One report per round run (a last detection that found nothing ends the loop).
    pub rounds: Vec<RoundReport>,
    /// Defects left after the last round (zero when repaired).
    pub remaining: DefectCounts,
    /// Near contacts of the repaired shell (non-adjacent faces closer than [`NEAR`] times
    /// their mean edge length), counted for the report with `count_near`; zero otherwise and
    /// when defects remain.
    pub near_left: DefectCounts,
    /// The remaining pairs, as shell face indices.
    pub remaining_pairs: Vec<(u32, u32)>,
    /// How far each pial vertex ended up from where it started (`#V`).
    pub pial_moved: Vec<f64>,
    /// The same for the white vertices.
    pub white_moved: Vec<f64>,
    /// Defect marks of the first detection (before any repair).
    pub initial: DefectMap,
}

/// Detect, move and smooth, up to `params.rounds` times. Marked vertices are those of the
/// intersecting faces plus `params.rings` rings of neighbours on their surface (only shell
/// vertices move). For a crossing (white outside pial, or a band contact) pial vertices
/// move `push` outwards along the vertex normal and white ones inwards, as the authors do;
/// for a self-intersection of one surface that surface moves towards the other (pial
/// inwards where sulcal banks touch, white outwards where gyral blades touch), since
/// moving it outwards would push the touching banks further into each other. A vertex in
/// both kinds moves by the sign of its votes. Each moved neighbourhood is then smoothed (`smooth` passes of
/// `x <- x + (mean of neighbours - x) / 2`, neighbours outside the set fixed).
pub fn repair(pair: &mut SurfacePair, shell: &Shell, params: &RepairParams) -> RepairOutcome {
    let start = (pair.pial.clone(), pair.white.clone());
    repair_from(pair, shell, params, (&start.0, &start.1))
}

/// [`repair`] with the moves measured from, and capped around, `start` (pial and white
/// positions, `#V` each) instead of the pair's current positions: the repair again after
/// a [`Step::Remesh`], whose moves add to those before it.
pub fn repair_from(
    pair: &mut SurfacePair,
    shell: &Shell,
    params: &RepairParams,
    start: (&[Point], &[Point]),
) -> RepairOutcome {
    let n = pair.n_vertices();
    let (start_p, start_w) = start;
    let adj = adjacency(n, &pair.faces);
    let mut in_shell = vec![false; n];
    for &(_, v) in &shell.source {
        in_shell[v as usize] = true;
    }
    let mut rounds = Vec::new();
    let (mut hits, mut found, initial) = detect(pair, shell);
    let mut map = initial.clone();
    for _ in 0..params.rounds {
        if hits.is_empty() {
            break;
        }
        let mut moved = [0usize; 2];
        for (k, side) in [Side::Pial, Side::White].into_iter().enumerate() {
            let (marks, votes) = if side == Side::Pial {
                (&map.pial, &map.pial_vote)
            } else {
                (&map.white, &map.white_vote)
            };
            let level = ring_levels(marks, &adj, params.rings);
            // Direction per vertex (+1 along the outward normal): the sign of its votes;
            // a ring vertex takes the sign of the total of the ring inside it.
            let mut dir: Vec<f64> = votes
                .iter()
                .map(|&v| match v.signum() {
                    0 => 0.0,
                    s => s as f64,
                })
                .collect();
            for r in 1..=params.rings {
                let grow: Vec<(usize, f64)> = (0..n)
                    .filter(|&v| level[v] == Some(r))
                    .map(|v| {
                        let t: f64 = adj[v].iter().map(|&u| dir[u as usize]).sum();
                        (v, t.signum())
                    })
                    .collect();
                for (v, d) in grow {
                    dir[v] = d;
                }
            }
            let ids: Vec<usize> = (0..n)
                .filter(|&v| level[v].is_some() && in_shell[v])
                .collect();
            if ids.is_empty() {
                continue;
            }
            moved[k] = ids.len();
            let x = match side {
                Side::Pial => &mut pair.pial,
                Side::White => &mut pair.white,
            };
            let normals = vertex_normals(x, &pair.faces);
            for &v in &ids {
                for c in 0..3 {
                    x[v][c] += dir[v] * params.push * normals[v][c];
                }
            }
            smooth(x, &adj, &ids, params.smooth);
            let origin = if side == Side::Pial { start_p } else { start_w };
            for &v in &ids {
                clamp_move(&mut x[v], &origin[v], params.max_move);
            }
        }
        rounds.push(RoundReport::moving(Step::Push, &found, moved));
        (hits, found, map) = detect(pair, shell);
    }
    for step in [Step::Smooth, Step::Towards] {
        if hits.is_empty() || params.escalate == 0 {
            break;
        }
        // The best state of this step (its start included): the positions, what detection
        // found there, and the number of rounds that led to it.
        let mut best = (
            (pair.pial.clone(), pair.white.clone()),
            (hits.clone(), found.clone(), map.clone()),
            rounds.len(),
        );
        for _ in 0..params.escalate {
            if hits.is_empty() {
                break;
            }
            let ctx = Escalation {
                start: (start_p, start_w),
                adj: &adj,
                in_shell: &in_shell,
                map: &map,
                params,
            };
            let moved = if step == Step::Smooth {
                ctx.smooth(pair)
            } else {
                ctx.towards(pair)
            };
            rounds.push(RoundReport::moving(step, &found, moved));
            (hits, found, map) = detect(pair, shell);
            if found.pairs < best.1 .1.pairs {
                best = (
                    (pair.pial.clone(), pair.white.clone()),
                    (hits.clone(), found.clone(), map.clone()),
                    rounds.len(),
                );
            }
        }
        // Back to the best state: smoothing a sulcus can press its banks into each other
        // (pycortex S1 right: 6 pairs became 8, 24, then 34 over four smoothing rounds).
        if rounds.len() > best.2 {
            (pair.pial, pair.white) = best.0;
            (hits, found, map) = best.1;
            for r in &mut rounds[best.2..] {
                r.kept = false;
            }
        }
    }
    // Near contacts are counted, not moved: a separation step on them (moving their
    // vertices apart) was tried on a jittered pycortex S1 and created intersections, and
    // TetGen's failure there was not at them (docs/math.md §12).
    let near_left = if hits.is_empty() && params.count_near {
        detect_near(pair, shell).1
    } else {
        DefectCounts::default()
    };
    let dist = |a: &[Point], b: &[Point]| -> Vec<f64> {
        a.iter().zip(b).map(|(p, q)| vec3::dist(p, q)).collect()
    };
    RepairOutcome {
        rounds,
        near_left,
        remaining: found,
        remaining_pairs: hits,
        pial_moved: dist(&pair.pial, start_p),
        white_moved: dist(&pair.white, start_w),
        initial,
    }
}

/// For each vertex, the ring around the marked vertices it lies in (0 = marked, up to
/// `rings`), or `None` beyond.
fn ring_levels(marks: &[u32], adj: &[Vec<u32>], rings: usize) -> Vec<Option<usize>> {
    let n = marks.len();
    let mut level: Vec<Option<usize>> = marks.iter().map(|&m| (m > 0).then_some(0)).collect();
    for r in 1..=rings {
        let grow: Vec<usize> = (0..n)
            .filter(|&v| {
                level[v].is_none() && adj[v].iter().any(|&u| level[u as usize] == Some(r - 1))
            })
            .collect();
        for v in grow {
            level[v] = Some(r);
        }
    }
    level
}

/// What an escalation round works from: the start positions, the triangulation, the defect
/// marks of the last detection.
struct Escalation<'a> {
    start: (&'a [Point], &'a [Point]),
    adj: &'a [Vec<u32>],
    in_shell: &'a [bool],
    map: &'a DefectMap,
    params: &'a RepairParams,
}

impl Escalation<'_> {
    /// The marks, votes and start positions of one surface.
    fn side(&self, side: Side) -> (&[u32], &[i32], &[Point]) {
        match side {
            Side::Pial => (&self.map.pial, &self.map.pial_vote, self.start.0),
            Side::White => (&self.map.white, &self.map.white_vote, self.start.1),
        }
    }

    /// Shell vertices within `rings` rings of the marks, with their ring.
    fn set(&self, marks: &[u32], rings: usize) -> Vec<(usize, usize)> {
        ring_levels(marks, self.adj, rings)
            .into_iter()
            .enumerate()
            .filter(|&(v, _)| self.in_shell[v])
            .filter_map(|(v, l)| l.map(|l| (v, l)))
            .collect()
    }

    /// [`Step::Smooth`] on both surfaces; the vertices moved per surface.
    fn smooth(&self, pair: &mut SurfacePair) -> [usize; 2] {
        let mut moved = [0usize; 2];
        for (k, side) in [Side::Pial, Side::White].into_iter().enumerate() {
            let (marks, _, origin) = self.side(side);
            let ids: Vec<usize> = self.set(marks, 2).into_iter().map(|(v, _)| v).collect();
            let x = match side {
                Side::Pial => &mut pair.pial,
                Side::White => &mut pair.white,
            };
            taubin(x, self.adj, &ids, 10);
            // The push rounds kept every vertex within max_move too, so this never pulls
            // back a move they made.
            for &v in &ids {
                clamp_move(&mut x[v], &origin[v], self.params.max_move);
            }
            moved[k] = ids.len();
        }
        moved
    }

    /// [`Step::Towards`] on both surfaces; the vertices moved per surface.
    fn towards(&self, pair: &mut SurfacePair) -> [usize; 2] {
        let mut moved = [0usize; 2];
        for (k, side) in [Side::Pial, Side::White].into_iter().enumerate() {
            let (marks, votes, _) = self.side(side);
            let set = self.set(marks, 1);
            // A vertex's direction: its own votes, or for a ring vertex its marked
            // neighbours'.
            let vote = |v: usize| -> i32 {
                if marks[v] > 0 {
                    votes[v]
                } else {
                    self.adj[v].iter().map(|&u| votes[u as usize]).sum()
                }
            };
            let normals = match side {
                Side::Pial => vertex_normals(&pair.pial, &pair.faces),
                Side::White => vertex_normals(&pair.white, &pair.faces),
            };
            for &(v, ring) in &set {
                let weight = if ring == 0 { 1.0 } else { 0.5 };
                let (own, out) = match side {
                    Side::Pial => (vote(v) < 0, 1.0),
                    Side::White => (vote(v) > 0, -1.0),
                };
                let (p, w) = (pair.pial[v], pair.white[v]);
                let (x, other) = match side {
                    Side::Pial => (&mut pair.pial[v], w),
                    Side::White => (&mut pair.white[v], p),
                };
                for c in 0..3 {
                    x[c] += if own {
                        // A fold of this surface: a quarter of the way to the other one.
                        0.25 * weight * (other[c] - x[c])
                    } else {
                        // A crossing: apart, half the push.
                        out * 0.5 * weight * self.params.push * normals[v][c]
                    };
                }
            }
            moved[k] = set.len();
        }
        moved
    }
}

/// Puts `x` back on the sphere of radius `limit` around `origin` when it is further away.
fn clamp_move(x: &mut Point, origin: &Point, limit: f64) {
    let d = vec3::sub(x, origin);
    let l = vec3::norm(&d);
    if l > limit {
        // A hair inside, so that rounding never reports a move above the cap.
        let f = limit * (1.0 - 1e-12) / l;
        *x = [0, 1, 2].map(|c| origin[c] + d[c] * f);
    }
}

/// The mean of the neighbours of each vertex of `ids` (`None` for a vertex without any).
fn neighbour_means(x: &[Point], adj: &[Vec<u32>], ids: &[usize]) -> Vec<Option<Point>> {
    ids.iter()
        .map(|&v| {
            let nb = &adj[v];
            if nb.is_empty() {
                return None;
            }
            let mut m = [0.0; 3];
            for &u in nb {
                for c in 0..3 {
                    m[c] += x[u as usize][c];
                }
            }
            let k = nb.len() as f64;
            Some([m[0] / k, m[1] / k, m[2] / k])
        })
        .collect()
}

/// Taubin's λ|μ smoothing (λ = 0.5, μ = −0.53): shrinks far less than Laplacian smoothing.
fn taubin(x: &mut [Point], adj: &[Vec<u32>], ids: &[usize], passes: usize) {
    for _ in 0..passes {
        for f in [0.5, -0.53] {
            let means = neighbour_means(x, adj, ids);
            for (&v, m) in ids.iter().zip(means) {
                if let Some(m) = m {
                    x[v] = [0, 1, 2].map(|c| x[v][c] + f * (m[c] - x[v][c]));
                }
            }
        }
    }
}

/// `passes` of `x ← (x + mean of neighbours) / 2` over `ids`, the others fixed.
fn smooth(x: &mut [Point], adj: &[Vec<u32>], ids: &[usize], passes: usize) {
    for _ in 0..passes {
        let means = neighbour_means(x, adj, ids);
        for (&v, m) in ids.iter().zip(means) {
            if let Some(m) = m {
                x[v] = [0, 1, 2].map(|c| 0.5 * (x[v][c] + m[c]));
            }
        }
    }
}

/// Sorted vertex neighbours of a triangulation.
pub(crate) fn adjacency(n: usize, faces: &[[u32; 3]]) -> Vec<Vec<u32>> {
    let mut adj = vec![Vec::new(); n];
    for f in faces {
        for k in 0..3 {
            let (a, b) = (f[k], f[(k + 1) % 3]);
            adj[a as usize].push(b);
            adj[b as usize].push(a);
        }
    }
    for a in &mut adj {
        a.sort_unstable();
        a.dedup();
    }
    adj
}
