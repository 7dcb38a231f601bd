//! Gray-matter tetrahedral meshes from a pial and a white surface (thesis chapter 3,
//! docs/math.md §12: the authors' pipeline).
//!
//! 1. [`SurfacePair::new`] checks the two surfaces correspond vertex by vertex and are
//!    closed; the cortex mask is given or found ([`SurfacePair::auto_cortex`]: the medial
//!    wall is where pial and white coincide).
//! 2. Optional paired decimation ([`decimate::decimate`]) to a face count, collapsing the
//!    same edges on both surfaces so they keep corresponding.
//! 3. [`Shell::build`] cuts the medial wall from both surfaces and stitches the cut loops
//!    with a band: one closed, outward-oriented surface.
//! 4. [`repair::repair`] finds every intersecting face pair of that surface exactly
//!    ([`intersect::self_intersections`]: a bounding-box tree and Shewchuk's predicates,
//!    shared vertices and edges handled), moves white vertices inwards and pial vertices
//!    outwards along their normals, smooths locally, and checks again, up to 3 rounds.
//! 5. A [`Tetrahedralizer`] (TetGen, in the AGPL crate `spdeshape-tetgen`) fills the
//!    surface; [`tetra::check`] verifies the result (no inverted or flat tet, the boundary
//!    is the surface, the volume is the enclosed volume) and labels it.
//!
//! Units are the surfaces' (mm for FreeSurfer). Every length default follows the authors
//! (0.5 mm push, 0.8 mm³ maximum volume, radius-edge 1.2).

mod bvh;
pub mod decimate;
mod error;
mod fans;
pub mod intersect;
pub mod pair;
pub mod predicates;
mod queue;
pub mod remesh;
pub mod repair;
pub mod shell;
pub mod stress;
pub mod tetra;

pub use error::MeshgenError;
pub use pair::{Side, SurfacePair};
pub use repair::{DefectCounts, MoveStats, RepairParams, RoundReport, Step};
pub use shell::Shell;
pub use tetra::{Plc, TetParams, Tetrahedralization, Tetrahedralizer};

use spdeshape_mesh::{Field, TetMesh, TriMesh, TET_FACES};
use std::time::Instant;

/// Where the cortex mask comes from.
#[derive(Clone, Debug)]
pub enum CortexMask {
    /// [`SurfacePair::auto_cortex`] with `wall_tol` (default
    /// [`SurfacePair::default_wall_tol`], a quarter of the mean pial edge length).
    Auto {
        /// Distance at or below which a vertex belongs to the medial wall; `None` for the
        /// default.
        wall_tol: Option<f64>,
    },
    /// A per-vertex mask (`true` = cortex) and a description of its source for the report.
    Given(Vec<bool>, String),
}

/// All settings of [`generate`].
#[derive(Clone, Debug, Default)]
pub struct GmParams {
    /// Decimate both surfaces to about this many faces each, first (the thesis: 120,000).
    pub target_faces: Option<usize>,
    /// Repair settings.
    pub repair: RepairParams,
    /// Tetrahedralization settings.
    pub tet: TetParams,
}

impl Default for CortexMask {
    fn default() -> Self {
        CortexMask::Auto { wall_tol: None }
    }
}

/// Counts of the cortex mask.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MaskReport {
    /// "auto (pial = white within 0.0031)", or the mask file.
    pub source: String,
    /// Cortex vertices.
    pub cortex: usize,
    /// Medial-wall (masked out) vertices.
    pub medial: usize,
    /// Border vertices taken out of the cortex so the cut loops are simple.
    pub unpinched: usize,
}

/// What [`generate`] did, for the JSON report.
#[derive(Clone, Debug, serde::Serialize)]
pub struct GmReport {
    /// Vertices of each input surface.
    pub input_vertices: usize,
    /// Triangles of each input surface.
    pub input_faces: usize,
    /// The cortex mask.
    pub mask: MaskReport,
    /// Decimation, when asked for.
    pub decimation: Option<decimate::DecimateReport>,
    /// Shell vertices (pial and white).
    pub shell_vertices: usize,
    /// Shell triangles: pial, white, band.
    pub shell_faces: [usize; 3],
    /// Closed band loops.
    pub band_loops: usize,
    /// Cortex vertices that no kept triangle uses (not in the mesh; listed in warnings).
    pub dropped_cortex: usize,
    /// Defects before any repair.
    pub defects_initial: DefectCounts,
    /// One entry per repair round.
    pub rounds: Vec<RoundReport>,
    /// The collapses of local remeshing ([`Step::Remesh`]), in order: input vertex
    /// `removed` was taken out of both surfaces and its triangles re-fanned at `into`
    /// (empty unless the moves left defects).
    pub remeshed: Vec<remesh::Collapse>,
    /// Near contacts of the repaired shell: non-adjacent faces closer than 0.05 of their mean
    /// edge length that do not intersect (counted with `RepairParams::count_near`, not moved).
    pub near_contacts: DefectCounts,
    /// Pial vertices moved by the repair, and the largest move.
    pub pial_moved: (usize, f64),
    /// White vertices moved by the repair, and the largest move.
    pub white_moved: (usize, f64),
    /// How far the repair moved the pial vertices: counts over 0.5, 1 and 2 mm, 99th
    /// percentile, largest.
    pub pial_moves: repair::MoveStats,
    /// The same for the white vertices.
    pub white_moves: repair::MoveStats,
    /// The tetrahedralizer used.
    pub tetrahedralizer: String,
    /// Each run of the tetrahedralizer: its radius-edge bound, seconds, and the error of a
    /// failed run (a later run with a looser bound follows it).
    pub tet_attempts: Vec<TetAttempt>,
    /// Its settings.
    pub tet_params: TetParams,
    /// Output vertices.
    pub vertices: usize,
    /// Of which added by the tetrahedralizer (inside, and on the surface when the boundary
    /// could not be kept).
    pub steiner_points: usize,
    /// Of the added points, those on the surface (0 unless every run that keeps the boundary
    /// failed; they lie in the surface's triangles, which they split).
    pub boundary_steiner_points: usize,
    /// Output tets.
    pub tets: usize,
    /// Boundary faces by label: pial, white, band.
    pub boundary_faces: [usize; 3],
    /// Gray-matter volume (sum of tets; equals the enclosed volume).
    pub volume: f64,
    /// Seconds per stage, in order.
    pub seconds: Vec<(String, f64)>,
    /// Anything a user should know.
    pub warnings: Vec<String>,
}

/// One run of the tetrahedralizer in [`generate`].
#[derive(Clone, Debug, serde::Serialize)]
pub struct TetAttempt {
    /// The radius-edge bound of the run.
    pub radius_edge: f64,
    /// Whether the run kept the boundary triangles as they are (TetGen `-Y`).
    pub preserve_boundary: bool,
    /// Its Steiner-point suppression level ([`TetParams::suppress_level`]).
    pub suppress_level: u8,
    /// Seconds it took.
    pub seconds: f64,
    /// Why it failed (its message, or the check that its output did not pass); `None` for
    /// the run whose mesh is the result.
    pub error: Option<String>,
}

/// The radius-edge bounds tried after the requested one fails: TetGen's quality refinement
/// is where it aborts on nearly degenerate input (its `flip41` assertion), and a looser bound
/// refines less. Before them the requested bound is retried at [`RETRY_SUPPRESS_LEVEL`]
/// (TetGen's boundary recovery, where it also aborts, then takes another path), and after
/// them once more with points allowed on the surface (TetGen without `-Y`, which can split
/// segments and facets to recover the boundary).
pub const RETRY_RADIUS_EDGE: [f64; 2] = [1.5, 2.0];

/// The Steiner-point suppression level of the first retry ([`TetParams::suppress_level`]).
pub const RETRY_SUPPRESS_LEVEL: u8 = 4;

/// Makes the gray-matter tet mesh of a pial and white surface pair.
///
/// Output point fields: `source_surface` (1 pial, 2 white, 0 added inside; a point the
/// tetrahedralizer added on the surface takes the surface it lies on, 0 inside a band face),
/// `source_vertex` (index in the input surfaces, -1 for added points), `boundary` (0 inside,
/// 1 pial, 2 white, 3 on a medial-band loop or face), `moved` (distance the repair moved the
/// vertex), `defects` (intersecting face pairs touching the vertex before any repair). Tet fields: `region` (1, gray matter) and `face_labels` (4 per tet, face `i`
/// opposite corner `i` as in [`spdeshape_mesh::TET_FACES`]: 0 inside, 1 pial, 2 white,
/// 3 medial band). Metadata `spdeshape:input_vertices` holds the input surfaces' vertex
/// count. `progress` is told each stage's name as it starts.
///
/// # Errors
/// Any [`MeshgenError`]: mismatched or open surfaces, a mask that removes everything,
/// defects left after every round, a failed or invalid tetrahedralization.
pub fn generate(
    pial: &TriMesh,
    white: &TriMesh,
    mask: &CortexMask,
    params: &GmParams,
    tetrahedralizer: &dyn Tetrahedralizer,
    progress: &mut dyn FnMut(&str),
) -> Result<(TetMesh, GmReport), MeshgenError> {
    let mut seconds = Vec::new();
    let mut warnings = Vec::new();
    let mut clock = Instant::now();
    let mut lap = |name: &str, seconds: &mut Vec<(String, f64)>| {
        seconds.push((name.to_string(), clock.elapsed().as_secs_f64()));
        clock = Instant::now();
    };
    progress("checking the surfaces");
    let mut pair = SurfacePair::new(pial, white)?;
    let (vp, vw) = (
        pair::signed_volume(&pair.pial, &pair.faces),
        pair::signed_volume(&pair.white, &pair.faces),
    );
    if vw > vp {
        return Err(MeshgenError::Mismatch(format!(
            "the white surface encloses more volume ({vw:.6e}) than the pial surface ({vp:.6e}): are the pial and white surfaces swapped?"
        )));
    }
    let (input_vertices, input_faces) = (pair.n_vertices(), pair.faces.len());
    let (cortex, source) = match mask {
        CortexMask::Auto { wall_tol } => {
            let tol = wall_tol.unwrap_or_else(|| pair.default_wall_tol());
            if !(tol >= 0.0 && tol.is_finite()) {
                return Err(MeshgenError::Parameter(format!(
                    "the medial-wall tolerance must be finite and >= 0, got {tol}"
                )));
            }
            (
                pair.auto_cortex(tol),
                format!("auto (groups of vertices where pial and white are within {tol:.4} are medial wall)"),
            )
        }
        CortexMask::Given(m, s) => {
            if m.len() != pair.n_vertices() {
                return Err(MeshgenError::Mask(format!(
                    "{s} has {} entries but the surfaces have {} vertices",
                    m.len(),
                    pair.n_vertices()
                )));
            }
            (m.clone(), s.clone())
        }
    };
    lap("check", &mut seconds);
    let mut cortex = cortex;
    // Mask counts are of the input (decimation then takes removed vertices out).
    let input_cortex = cortex.iter().filter(|&&c| c).count();
    let input_mask = cortex.clone();
    let mut decimation = None;
    if let Some(target) = params.target_faces {
        progress("decimating");
        let (p2, c2, rep) = decimate::decimate(&pair, &cortex, target)?;
        if rep.faces_after > target {
            warnings.push(format!(
                "decimation stopped at {} faces, above the target {target}: no further collapse keeps both surfaces valid",
                rep.faces_after
            ));
        }
        pair = p2;
        cortex = c2;
        decimation = Some(rep);
        lap("decimate", &mut seconds);
    }
    progress("cutting the medial wall");
    let mut shell = Shell::build(&pair, &cortex)?;
    let n_cortex = cortex.iter().filter(|&&c| c).count();
    let in_shell_cortex = shell.n_vertices() / 2;
    let unpinched = n_cortex - in_shell_cortex - shell.dropped_cortex.len();
    lap("cut and stitch", &mut seconds);
    progress("finding and repairing intersections");
    // Moves are measured from here (decimation keeps every surviving vertex where it was).
    let start = (pair.pial.clone(), pair.white.clone());
    let mut outcome = repair::repair_from(&mut pair, &shell, &params.repair, (&start.0, &start.1));
    let mut remeshed = Vec::new();
    for _ in 0..params.repair.remesh {
        if outcome.remaining.pairs == 0 {
            break;
        }
        // The surface triangles of each remaining pair, on surface vertices.
        let involved: Vec<Vec<[u32; 3]>> = outcome
            .remaining_pairs
            .iter()
            .map(|&(f, g)| {
                [f, g]
                    .into_iter()
                    .filter(|&f| shell.labels[f as usize] != shell::BAND)
                    .map(|f| shell.faces[f as usize].map(|v| shell.source[v as usize].1))
                    .collect()
            })
            .collect();
        progress("remeshing around what is left");
        let done = remesh::collapse_involved(&mut pair, &mut cortex, &involved);
        if done.is_empty() {
            break;
        }
        shell = Shell::build(&pair, &cortex)?;
        let next = repair::repair_from(&mut pair, &shell, &params.repair, (&start.0, &start.1));
        let mut rounds = std::mem::take(&mut outcome.rounds);
        rounds.push(RoundReport {
            step: Step::Remesh,
            found: outcome.remaining.clone(),
            pial_moved: 0,
            white_moved: 0,
            removed: done.len(),
            kept: true,
        });
        rounds.extend(next.rounds);
        outcome = repair::RepairOutcome {
            rounds,
            initial: outcome.initial,
            ..next
        };
        remeshed.extend(done);
    }
    lap("repair", &mut seconds);
    if !remeshed.is_empty() {
        let list: Vec<String> = remeshed
            .iter()
            .take(10)
            .map(|c| format!("{} into {}", c.removed, c.into))
            .collect();
        warnings.push(format!(
            "local remeshing took {} vertices out of both surfaces to remove intersections the moves could not (first: {}; all in the report's remeshed list; the mesh has no point for them)",
            remeshed.len(),
            list.join(", ")
        ));
    }
    if !shell.dropped_cortex.is_empty() {
        let list: Vec<String> = shell
            .dropped_cortex
            .iter()
            .take(10)
            .map(|v| v.to_string())
            .collect();
        warnings.push(format!(
            "{} cortex vertices have no triangle inside the cortex and are left out of the mesh (first: {})",
            shell.dropped_cortex.len(),
            list.join(", ")
        ));
    }
    if outcome.remaining.pairs > 0 {
        let (f, g) = outcome.remaining_pairs[0];
        // A face by its surface and its input vertices (a band face joins both surfaces).
        let name = |face: u32| {
            let vs = shell.faces[face as usize].map(|v| shell.source[v as usize]);
            let side = |s: Side| if s == Side::Pial { "pial" } else { "white" };
            if shell.labels[face as usize] == shell::BAND {
                let list: Vec<String> = vs
                    .iter()
                    .map(|&(s, i)| format!("{i} ({})", side(s)))
                    .collect();
                format!("medial band face of vertices {}", list.join(", "))
            } else {
                format!(
                    "{} face of vertices {}, {}, {}",
                    side(vs[0].0),
                    vs[0].1,
                    vs[1].1,
                    vs[2].1
                )
            }
        };
        return Err(MeshgenError::Unrepaired {
            remaining: outcome.remaining.pairs,
            rounds: outcome.rounds.len(),
            steps: repair::summary(&outcome.rounds),
            first: format!("{} against {}", name(f), name(g)),
        });
    }
    let points = shell.positions(&pair);
    let holes = tetra::hole_points(&points, &shell.faces);
    let plc = Plc {
        points,
        faces: shell.faces.clone(),
        markers: shell.labels.clone(),
        holes,
    };
    progress("tetrahedralizing");
    // The requested bound, then looser ones while the tetrahedralizer fails (an abort, a
    // time-out, an output that fails the checks); parameter errors are not retried.
    // (radius-edge bound, boundary kept, suppression level)
    let (r0, keep, level) = (
        params.tet.radius_edge,
        params.tet.preserve_boundary,
        params.tet.suppress_level,
    );
    let mut runs = vec![(r0, keep, level)];
    if keep && level != RETRY_SUPPRESS_LEVEL {
        runs.push((r0, true, RETRY_SUPPRESS_LEVEL));
    }
    runs.extend(
        RETRY_RADIUS_EDGE
            .iter()
            .filter(|&&b| b > r0)
            .map(|&b| (b, keep, level)),
    );
    if keep {
        runs.push((r0, false, level));
    }
    let mut tet_attempts: Vec<TetAttempt> = Vec::new();
    let mut k = 0;
    // The time limit is for all runs together: a retry gets what is left.
    let budget = Instant::now();
    let checked = loop {
        let (radius_edge, preserve_boundary, suppress_level) = runs[k];
        let tp = TetParams {
            radius_edge,
            preserve_boundary,
            suppress_level,
            time_limit: (params.tet.time_limit - budget.elapsed().as_secs_f64()).max(0.0),
            ..params.tet.clone()
        };
        let t = Instant::now();
        let out = tetrahedralizer
            .tetrahedralize(&plc, &tp)
            .and_then(|raw| tetra::check(&plc, raw, tp.preserve_boundary));
        let seconds = t.elapsed().as_secs_f64();
        let e = match out {
            Ok(c) => {
                tet_attempts.push(TetAttempt {
                    radius_edge,
                    preserve_boundary,
                    suppress_level,
                    seconds,
                    error: None,
                });
                break c;
            }
            Err(e @ MeshgenError::Parameter(_)) => return Err(e),
            Err(MeshgenError::Tetrahedralize(m)) => m,
            Err(other) => other.to_string(),
        };
        tet_attempts.push(TetAttempt {
            radius_edge,
            preserve_boundary,
            suppress_level,
            seconds,
            error: Some(e.clone()),
        });
        k += 1;
        if budget.elapsed().as_secs_f64() >= params.tet.time_limit {
            k = runs.len();
        }
        let run = |(b, p, l): (f64, bool, u8)| match (p, l) {
            (false, _) => format!("radius-edge bound {b} with points allowed on the surface"),
            (true, 2) => format!("radius-edge bound {b}"),
            (true, l) => format!("radius-edge bound {b} at suppression level {l}"),
        };
        if k == runs.len() {
            let tried: Vec<String> = tet_attempts
                .iter()
                .map(|a| run((a.radius_edge, a.preserve_boundary, a.suppress_level)))
                .collect();
            return Err(MeshgenError::Tetrahedralize(format!(
                "{e} (tried {}; the surface has no intersecting faces but the tetrahedralizer cannot recover it as it is: smooth or remesh the surfaces)",
                tried.join("; ")
            )));
        }
        progress(match runs[k] {
            (_, false, _) => "tetrahedralizing again with points allowed on the surface",
            (b, _, _) if b > radius_edge => "tetrahedralizing again with a looser quality bound",
            _ => "tetrahedralizing again with another boundary recovery",
        });
        warnings.push(format!(
            "the tetrahedralization with {} failed ({e}); retried with {}",
            run(runs[k - 1]),
            run(runs[k])
        ));
    };
    lap("tetrahedralize", &mut seconds);
    progress("checking the tetrahedra");
    let nv = checked.points.len();
    let ns = shell.n_vertices();
    let mut surf = vec![0.0; nv];
    let mut srcv = vec![-1.0; nv];
    let mut boundary = vec![0.0; nv];
    let mut moved = vec![0.0; nv];
    let mut defects = vec![0.0; nv];
    for (i, &(s, v)) in shell.source.iter().enumerate() {
        surf[i] = s as u8 as f64;
        srcv[i] = v as f64;
        boundary[i] = s as u8 as f64;
        (moved[i], defects[i]) = match s {
            Side::Pial => (
                outcome.pial_moved[v as usize],
                outcome.initial.pial[v as usize] as f64,
            ),
            Side::White => (
                outcome.white_moved[v as usize],
                outcome.initial.white[v as usize] as f64,
            ),
        };
    }
    for (f, &l) in shell.faces.iter().zip(&shell.labels) {
        if l == shell::BAND {
            for &v in f {
                boundary[v as usize] = shell::BAND as f64;
            }
        }
    }
    // Points the tetrahedralizer added on the surface: the labels of the boundary faces
    // around them (a bit per label), then the surface they lie on.
    let mut on = vec![0u8; nv - ns];
    for (tet, fl) in checked.tets.iter().zip(&checked.face_labels) {
        for (i, &l) in fl.iter().enumerate() {
            if l > 0 {
                for c in TET_FACES[i] {
                    let v = tet[c] as usize;
                    if v >= ns {
                        on[v - ns] |= 1 << l;
                    }
                }
            }
        }
    }
    let (pial_bit, white_bit, band_bit) = (1u8 << 1, 1u8 << 2, 1u8 << shell::BAND);
    for (j, &bits) in on.iter().enumerate() {
        if bits == 0 {
            continue;
        }
        let v = ns + j;
        if bits & pial_bit != 0 && bits & white_bit != 0 {
            return Err(MeshgenError::Tetrahedralize(format!(
                "added point {v} at {:?} lies on both the pial and the white surface",
                checked.points[v]
            )));
        }
        surf[v] = if bits & pial_bit != 0 {
            1.0
        } else if bits & white_bit != 0 {
            2.0
        } else {
            0.0
        };
        boundary[v] = if bits & band_bit != 0 {
            shell::BAND as f64
        } else {
            surf[v]
        };
    }
    let boundary_steiner_points = on.iter().filter(|&&b| b != 0).count();
    if boundary_steiner_points > 0 {
        warnings.push(format!(
            "the tetrahedralizer added {boundary_steiner_points} points on the surface (in its triangles, which they split; they take the label of the surface they lie on and belong to no input vertex)"
        ));
    }
    let mut boundary_faces = [0usize; 3];
    for fl in &checked.face_labels {
        for &l in fl {
            if (1..=3).contains(&l) {
                boundary_faces[l as usize - 1] += 1;
            }
        }
    }
    let ntets = checked.tets.len();
    let labels: Vec<f64> = checked
        .face_labels
        .iter()
        .flat_map(|l| l.iter().map(|&x| x as f64))
        .collect();
    // The input cortex the mesh stands for: the mask, less the vertices the cut of the
    // medial wall left out although the decimation kept them (pinched borders, warned about
    // above); a vertex the decimation or the remeshing removed stays cortex, to be located
    // on the mesh (docs/math.md §2.5).
    let mut in_shell = vec![false; input_vertices];
    for &(_, v) in &shell.source {
        in_shell[v as usize] = true;
    }
    let mut alive = vec![false; input_vertices];
    for f in &pair.faces {
        for &v in f {
            alive[v as usize] = true;
        }
    }
    let mesh_cortex: Vec<bool> = (0..input_vertices)
        .map(|i| input_mask[i] && (in_shell[i] || !alive[i]))
        .collect();
    let input_cortex_set = spdeshape_mesh::encode_ranges(&mesh_cortex);
    let (volume, points, tets) = (checked.volume, checked.points, checked.tets);
    let mut mesh = TetMesh::new(points, tets)?;
    // What later steps need to map results back to the input surfaces.
    mesh.metadata.insert(
        "spdeshape:input_vertices".into(),
        input_vertices.to_string(),
    );
    mesh.metadata
        .insert("spdeshape:mesh".into(), "gray-matter".into());
    // The input cortex (the mask before decimation): which input vertices must get a value
    // (docs/math.md §2.5), whether or not the mesh kept them.
    mesh.metadata
        .insert("spdeshape:input_cortex".into(), input_cortex_set);
    let pf = mesh.point_fields_mut();
    pf.insert(Field::scalar("source_surface", surf).integer())?;
    pf.insert(Field::scalar("source_vertex", srcv).integer())?;
    pf.insert(Field::scalar("boundary", boundary).integer())?;
    pf.insert(Field::scalar("moved", moved))?;
    pf.insert(Field::scalar("defects", defects).integer())?;
    let cf = mesh.cell_fields_mut();
    cf.insert(Field::scalar("region", vec![1.0; ntets]).integer())?;
    cf.insert(Field::vector("face_labels", 4, labels).integer())?;
    lap("check tets", &mut seconds);
    let count_max = |m: &[f64]| {
        (
            m.iter().filter(|&&d| d > 0.0).count(),
            m.iter().copied().fold(0.0, f64::max),
        )
    };
    let band_faces = shell.labels.iter().filter(|&&l| l == shell::BAND).count();
    let report = GmReport {
        input_vertices,
        input_faces,
        mask: MaskReport {
            source,
            cortex: input_cortex,
            medial: cortex.len() - input_cortex,
            unpinched,
        },
        decimation,
        shell_vertices: ns,
        shell_faces: [
            (shell.faces.len() - band_faces) / 2,
            (shell.faces.len() - band_faces) / 2,
            band_faces,
        ],
        band_loops: shell.loops,
        dropped_cortex: shell.dropped_cortex.len(),
        defects_initial: outcome
            .rounds
            .first()
            .map(|r| r.found.clone())
            .unwrap_or_default(),
        rounds: outcome.rounds,
        remeshed,
        pial_moved: count_max(&outcome.pial_moved),
        white_moved: count_max(&outcome.white_moved),
        near_contacts: outcome.near_left.clone(),
        pial_moves: repair::MoveStats::of(&outcome.pial_moved),
        white_moves: repair::MoveStats::of(&outcome.white_moved),
        tetrahedralizer: tetrahedralizer.name(),
        tet_attempts,
        tet_params: params.tet.clone(),
        vertices: nv,
        steiner_points: nv - ns,
        boundary_steiner_points,
        tets: ntets,
        boundary_faces,
        volume,
        seconds,
        warnings,
    };
    Ok((mesh, report))
}
