//! Mesh repair that users ask for by name (`--repair`), every change reported element by
//! element: weld duplicate vertices within a tolerance, drop zero-area (zero-volume)
//! elements, elements that welding collapsed and repeated elements, drop the vertices no
//! element uses any more, and orient consistently. Kept vertices keep their input order,
//! and [`RepairReport::vertex_map`] maps every input vertex to its output vertex, so
//! per-vertex outputs can be mapped back.
use std::collections::HashMap;

use kiddo::{ImmutableKdTree, SquaredEuclidean};

use crate::geometry::{bounding_box, cross, dot, sub};
use crate::{BuildOptions, Fields, MeshError, Point, Policy, TetMesh, TriMesh};

/// What [`repair_tri`] and [`repair_tet`] do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RepairOptions {
    /// Vertices closer than this fraction of the bounding-box diagonal are welded into the
    /// lowest-numbered of them; `0` welds only bit-identical coordinates. Default `1e-9`
    /// (duplicates from exporters that round differently, far below any element size).
    pub weld_tolerance: f64,
    /// Orient triangles consistently across manifold edges (closed components outward);
    /// flip inverted tetrahedra. Default on.
    pub orient: bool,
}

impl Default for RepairOptions {
    fn default() -> Self {
        RepairOptions {
            weld_tolerance: 1e-9,
            orient: true,
        }
    }
}

/// Why an element was dropped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DropReason {
    /// Zero (or near-zero, [`crate::Tolerances`]) area or volume.
    Degenerate,
    /// Welding made two of its corners one vertex.
    Collapsed,
    /// The same vertex set as an earlier element (given by its input index).
    Duplicate(usize),
}

impl std::fmt::Display for DropReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DropReason::Degenerate => f.write_str("zero area or volume"),
            DropReason::Collapsed => f.write_str("collapsed by welding"),
            DropReason::Duplicate(j) => write!(f, "duplicate of element {j}"),
        }
    }
}

/// Every change [`repair_tri`] or [`repair_tet`] made, in input numbering.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RepairReport {
    /// For each input vertex, its output vertex (`None`: dropped). Welded vertices map to
    /// the output vertex of the one they were welded into.
    pub vertex_map: Vec<Option<u32>>,
    /// `(vertex, into, distance)`: input vertex `vertex` was welded into input vertex `into`.
    pub welded: Vec<(u32, u32, f64)>,
    /// Input vertices dropped because no kept element uses them.
    pub dropped_vertices: Vec<u32>,
    /// `(element, reason)`, input element indices.
    pub dropped_elements: Vec<(usize, DropReason)>,
    /// Input elements whose orientation was reversed.
    pub flipped: Vec<usize>,
    /// Triangles that could not be made consistent with their neighbours (a non-orientable
    /// component, such as a Möbius strip): one per conflict found, left as given.
    pub orientation_conflicts: Vec<usize>,
    /// The weld tolerance in the mesh's units.
    pub weld_distance: f64,
}

impl RepairReport {
    /// True when the mesh was already clean.
    pub fn is_clean(&self) -> bool {
        self.welded.is_empty()
            && self.dropped_vertices.is_empty()
            && self.dropped_elements.is_empty()
            && self.flipped.is_empty()
    }

    /// One line per kind of change, with counts and the first ids (empty when clean).
    pub fn summary(&self, element: &str) -> Vec<String> {
        fn first<T: std::fmt::Display>(v: impl Iterator<Item = T>) -> String {
            let ids: Vec<String> = v.take(10).map(|x| x.to_string()).collect();
            ids.join(", ")
        }
        let plural = if element == "tetrahedron" {
            "tetrahedra".to_string()
        } else {
            format!("{element}s")
        };
        let mut out = Vec::new();
        if !self.welded.is_empty() {
            out.push(format!(
                "welded {} vertices into others within {:.3e} (first: {})",
                self.welded.len(),
                self.weld_distance,
                first(self.welded.iter().map(|w| format!("{}→{}", w.0, w.1)))
            ));
        }
        if !self.dropped_elements.is_empty() {
            out.push(format!(
                "dropped {} {plural} (first: {})",
                self.dropped_elements.len(),
                first(
                    self.dropped_elements
                        .iter()
                        .map(|d| format!("{} ({})", d.0, d.1))
                )
            ));
        }
        if !self.dropped_vertices.is_empty() {
            out.push(format!(
                "dropped {} vertices that no kept {element} uses (first: {})",
                self.dropped_vertices.len(),
                first(self.dropped_vertices.iter())
            ));
        }
        if !self.flipped.is_empty() {
            out.push(format!(
                "reversed the orientation of {} {plural} (first: {})",
                self.flipped.len(),
                first(self.flipped.iter())
            ));
        }
        if !self.orientation_conflicts.is_empty() {
            out.push(format!(
                "{} {plural} could not be oriented consistently (a non-orientable part; first: {})",
                self.orientation_conflicts.len(),
                first(self.orientation_conflicts.iter())
            ));
        }
        out
    }

    /// The report as a table, one change per row: `kind`, `index` (input numbering),
    /// `action`, `detail`, tab-separated with a header line.
    pub fn to_tsv(&self, element: &str) -> String {
        let mut s = String::from("kind\tindex\taction\tdetail\n");
        for &(v, into, d) in &self.welded {
            s += &format!("vertex\t{v}\twelded\tinto vertex {into} at distance {d:e}\n");
        }
        for &(e, r) in &self.dropped_elements {
            s += &format!("{element}\t{e}\tdropped\t{r}\n");
        }
        for &v in &self.dropped_vertices {
            s += &format!("vertex\t{v}\tdropped\tused by no kept {element}\n");
        }
        for &e in &self.flipped {
            s += &format!("{element}\t{e}\treversed\torientation\n");
        }
        for &e in &self.orientation_conflicts {
            s +=
                &format!("{element}\t{e}\tleft\tnot orientable consistently with its neighbours\n");
        }
        s
    }

    /// The vertex map as a table: `input_vertex`, `output_vertex` (`-1` for dropped),
    /// tab-separated with a header line.
    pub fn vertex_map_tsv(&self) -> String {
        let mut s = String::from("input_vertex\toutput_vertex\n");
        for (i, m) in self.vertex_map.iter().enumerate() {
            match m {
                Some(j) => s += &format!("{i}\t{j}\n"),
                None => s += &format!("{i}\t-1\n"),
            }
        }
        s
    }
}

/// `(vertex, into, distance)` of each weld.
type Welds = Vec<(u32, u32, f64)>;

/// The output of [`compact`]: vertices, elements (output numbering), input index of each.
type Compacted<const N: usize> = (Vec<Point>, Vec<[u32; N]>, Vec<usize>);

/// For each vertex, the lowest-numbered vertex it is welded into (itself if none):
/// vertices within `tol` of an earlier representative join it, in input order.
fn weld(vertices: &[Point], tol: f64) -> Result<(Vec<u32>, Welds), MeshError> {
    let n = vertices.len();
    let mut rep: Vec<u32> = (0..n as u32).collect();
    let mut welded = Vec::new();
    if n == 0 {
        return Ok((rep, welded));
    }
    if tol == 0.0 {
        // Bit-identical coordinates (with -0.0 equal to 0.0).
        let key = |p: &Point| p.map(|x| if x == 0.0 { 0u64 } else { x.to_bits() });
        let mut seen: HashMap<[u64; 3], u32> = HashMap::new();
        for (i, p) in vertices.iter().enumerate() {
            let r = *seen.entry(key(p)).or_insert(i as u32);
            if r != i as u32 {
                rep[i] = r;
                welded.push((i as u32, r, 0.0));
            }
        }
        return Ok((rep, welded));
    }
    // A k-d tree radius query per vertex; kiddo does this well and is already ours.
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(vertices)
        .map_err(|e| MeshError::Repair(format!("cannot index the vertices for welding: {e}")))?;
    for i in 0..n {
        let near = tree
            .query(&vertices[i])
            .within::<SquaredEuclidean<f64>>(tol * tol)
            .unsorted()
            .execute();
        // The earliest representative among the earlier vertices in reach.
        let best = near
            .iter()
            .map(|r| r.item as usize)
            .filter(|&j| j < i)
            .map(|j| rep[j])
            .min();
        if let Some(r) = best {
            rep[i] = r;
            let d = sub(&vertices[i], &vertices[r as usize]);
            welded.push((i as u32, r, dot(&d, &d).sqrt()));
        }
    }
    Ok((rep, welded))
}

/// The weld distance in the mesh's units for `options` (fraction of the diagonal).
fn weld_distance(vertices: &[Point], options: &RepairOptions) -> Result<f64, MeshError> {
    let t = options.weld_tolerance;
    if !(t >= 0.0 && t.is_finite()) {
        return Err(MeshError::Repair(format!(
            "the weld tolerance must be a non-negative fraction of the bounding-box diagonal, got {t}"
        )));
    }
    Ok(bounding_box(vertices).map_or(0.0, |b| b.diagonal()) * t)
}

/// Welds, drops and compacts: the shared part of both repairs. `elements` are in input
/// numbering; `degenerate` lists the input elements to drop as such. Returns the kept
/// elements (output numbering) with their input indices, and the output vertices.
fn compact<const N: usize>(
    vertices: &[Point],
    elements: &[[u32; N]],
    degenerate: &[usize],
    options: &RepairOptions,
    report: &mut RepairReport,
) -> Result<Compacted<N>, MeshError> {
    let n = vertices.len();
    report.weld_distance = weld_distance(vertices, options)?;
    let (rep, welded) = weld(vertices, report.weld_distance)?;
    report.welded = welded;
    let mut is_degenerate = vec![false; elements.len()];
    for &e in degenerate {
        is_degenerate[e] = true;
    }
    let mut seen: HashMap<[u32; N], usize> = HashMap::new();
    let mut kept: Vec<([u32; N], usize)> = Vec::new();
    for (i, el) in elements.iter().enumerate() {
        let mapped = el.map(|v| rep[v as usize]);
        let mut sorted = mapped;
        sorted.sort_unstable();
        let reason = if sorted.windows(2).any(|w| w[0] == w[1]) {
            Some(DropReason::Collapsed)
        } else if is_degenerate[i] {
            Some(DropReason::Degenerate)
        } else if let Some(&j) = seen.get(&sorted) {
            Some(DropReason::Duplicate(j))
        } else {
            seen.insert(sorted, i);
            None
        };
        match reason {
            Some(r) => report.dropped_elements.push((i, r)),
            None => kept.push((mapped, i)),
        }
    }
    let mut used = vec![false; n];
    for (el, _) in &kept {
        for &v in el {
            used[v as usize] = true;
        }
    }
    let mut new_index = vec![u32::MAX; n];
    let mut out_vertices = Vec::new();
    for v in 0..n {
        if used[v] {
            new_index[v] = out_vertices.len() as u32;
            out_vertices.push(vertices[v]);
        } else if rep[v] as usize == v {
            report.dropped_vertices.push(v as u32);
        }
    }
    report.vertex_map = (0..n)
        .map(|v| {
            let r = new_index[rep[v] as usize];
            (r != u32::MAX).then_some(r)
        })
        .collect();
    // A welded vertex whose representative was dropped is dropped too.
    for &(v, _, _) in &report.welded {
        if report.vertex_map[v as usize].is_none() {
            report.dropped_vertices.push(v);
        }
    }
    report.dropped_vertices.sort_unstable();
    let out_elements = kept
        .iter()
        .map(|(el, _)| el.map(|v| new_index[v as usize]))
        .collect();
    let sources = kept.iter().map(|&(_, i)| i).collect();
    Ok((out_vertices, out_elements, sources))
}

/// Point fields of the output vertices: each takes the row of the input vertex it came
/// from (the representative of a weld).
fn carry_points(fields: &Fields, report: &RepairReport, rows: usize) -> Result<Fields, MeshError> {
    // Input order: the first input vertex of each output vertex is its representative.
    let mut from = vec![usize::MAX; rows];
    for (i, m) in report.vertex_map.iter().enumerate() {
        if let Some(j) = m {
            if from[*j as usize] == usize::MAX {
                from[*j as usize] = i;
            }
        }
    }
    carry(fields, &from, rows, true)
}

/// `fields` restricted to the rows `from` (in that order).
fn carry(
    fields: &Fields,
    from: &[usize],
    rows: usize,
    per_vertex: bool,
) -> Result<Fields, MeshError> {
    let mut out = Fields::new(rows, per_vertex);
    for f in fields.iter() {
        let dim = f.values.dim();
        let data = f.values.as_slice();
        let values: Vec<f64> = from
            .iter()
            .flat_map(|&r| data[r * dim..(r + 1) * dim].iter().copied())
            .collect();
        let mut g = if dim == 1 && matches!(f.values, crate::FieldValues::Scalar(_)) {
            crate::Field::scalar(f.name.clone(), values)
        } else {
            crate::Field::vector(f.name.clone(), dim, values)
        };
        g.integer = f.integer;
        out.insert(g)?;
    }
    Ok(out)
}

/// Repairs a triangle mesh (see the module docs); the input is not changed.
///
/// Orientation: each connected component (across edges shared by exactly two kept
/// triangles) takes the orientation of its lowest-numbered triangle, spread by breadth-first
/// search; a closed component with negative signed volume is then reversed, so that its
/// normals point outward. Conflicts (non-orientable parts) are listed, not forced.
///
/// # Errors
/// [`MeshError`] for a bad tolerance or when the repaired mesh fails its checks.
pub fn repair_tri(
    mesh: &TriMesh,
    options: &RepairOptions,
) -> Result<(TriMesh, RepairReport), MeshError> {
    let (_, info) = TriMesh::with_options(
        mesh.vertices().to_vec(),
        mesh.faces().to_vec(),
        &BuildOptions::default(),
    )?;
    let mut report = RepairReport::default();
    let (v, mut f, sources) = compact(
        mesh.vertices(),
        mesh.faces(),
        &info.degenerate,
        options,
        &mut report,
    )?;
    if options.orient {
        orient_faces(&v, &mut f, &sources, &mut report);
    }
    let rows = v.len();
    let point_fields = carry_points(mesh.point_fields(), &report, rows)?;
    let face_fields = carry(mesh.face_fields(), &sources, f.len(), false)?;
    let mut out = TriMesh::new(v, f)?;
    *out.point_fields_mut() = point_fields;
    *out.face_fields_mut() = face_fields;
    out.metadata = mesh.metadata.clone();
    Ok((out, report))
}

/// Breadth-first consistent orientation of `f` (output numbering), closed components
/// outward; flips are recorded with the input index `sources[i]`.
fn orient_faces(v: &[Point], f: &mut [[u32; 3]], sources: &[usize], report: &mut RepairReport) {
    let mut edge_faces: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
    for (i, t) in f.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edge_faces.entry((a.min(b), a.max(b))).or_default().push(i);
        }
    }
    // Does `t` traverse the directed edge a → b?
    let has = |t: &[u32; 3], a: u32, b: u32| (0..3).any(|k| t[k] == a && t[(k + 1) % 3] == b);
    let mut flip = vec![false; f.len()];
    let mut done = vec![false; f.len()];
    for seed in 0..f.len() {
        if done[seed] {
            continue;
        }
        done[seed] = true;
        let mut component = vec![seed];
        let mut closed = true;
        let mut queue = std::collections::VecDeque::from([seed]);
        while let Some(i) = queue.pop_front() {
            let t = f[i];
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                // The edge as triangle i runs it after its own flip.
                let (a, b) = if flip[i] { (b, a) } else { (a, b) };
                let list = &edge_faces[&(a.min(b), a.max(b))];
                if list.len() != 2 {
                    closed = false;
                    continue;
                }
                let j = if list[0] == i { list[1] } else { list[0] };
                // Consistent neighbours run the shared edge the other way.
                let want_flip = has(&f[j], a, b);
                if done[j] {
                    if flip[j] != want_flip {
                        report.orientation_conflicts.push(sources[j]);
                    }
                    continue;
                }
                done[j] = true;
                flip[j] = want_flip;
                component.push(j);
                queue.push_back(j);
            }
        }
        if closed {
            // Signed volume by the divergence theorem, after the flips.
            let vol: f64 = component
                .iter()
                .map(|&i| {
                    let t = f[i];
                    let (a, b, c) = (&v[t[0] as usize], &v[t[1] as usize], &v[t[2] as usize]);
                    let s = dot(a, &cross(b, c));
                    if flip[i] {
                        -s
                    } else {
                        s
                    }
                })
                .sum();
            if vol < 0.0 {
                for &i in &component {
                    flip[i] = !flip[i];
                }
            }
        }
    }
    report.orientation_conflicts.sort_unstable();
    report.orientation_conflicts.dedup();
    for (i, t) in f.iter_mut().enumerate() {
        if flip[i] {
            t.swap(1, 2);
            report.flipped.push(sources[i]);
        }
    }
    report.flipped.sort_unstable();
}

/// Repairs a tet mesh (see the module docs): inverted tets are flipped (their last two
/// indices swapped) when `orient` is on.
///
/// # Errors
/// As [`repair_tri`].
pub fn repair_tet(
    mesh: &TetMesh,
    options: &RepairOptions,
) -> Result<(TetMesh, RepairReport), MeshError> {
    let (_, info) = TetMesh::with_options(
        mesh.vertices().to_vec(),
        mesh.tets().to_vec(),
        &BuildOptions::default(),
    )?;
    let mut report = RepairReport::default();
    let (v, t, sources) = compact(
        mesh.vertices(),
        mesh.tets(),
        &info.degenerate,
        options,
        &mut report,
    )?;
    let rows = v.len();
    let policy = if options.orient {
        Policy::Repair
    } else {
        Policy::Report
    };
    let (mut out, built) = TetMesh::with_options(
        v,
        t,
        &BuildOptions {
            policy,
            ..Default::default()
        },
    )?;
    report.flipped = built.flipped.iter().map(|&i| sources[i]).collect();
    report.flipped.sort_unstable();
    *out.point_fields_mut() = carry_points(mesh.point_fields(), &report, rows)?;
    *out.cell_fields_mut() = carry(mesh.cell_fields(), &sources, out.n_tets(), false)?;
    out.metadata = mesh.metadata.clone();
    Ok((out, report))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Field;

    use crate::tri::tests::octahedron_arrays as octahedron;

    fn signed_volume(m: &TriMesh) -> f64 {
        let v = m.vertices();
        m.faces()
            .iter()
            .map(|t| {
                dot(
                    &v[t[0] as usize],
                    &cross(&v[t[1] as usize], &v[t[2] as usize]),
                )
            })
            .sum::<f64>()
            / 6.0
    }

    #[test]
    fn a_clean_mesh_is_left_alone() {
        let (v, f) = octahedron();
        let m = TriMesh::new(v.clone(), f.clone()).unwrap();
        let (r, rep) = repair_tri(&m, &RepairOptions::default()).unwrap();
        assert!(rep.is_clean(), "{rep:?}");
        assert_eq!(r.vertices(), &v[..]);
        assert_eq!(r.faces(), &f[..]);
        assert_eq!(rep.vertex_map, (0..6).map(Some).collect::<Vec<_>>());
        assert!(rep.summary("triangle").is_empty());
    }

    #[test]
    fn a_triangle_soup_is_welded_and_fields_follow() {
        // Each face with its own three corners, the copies 1e-12 apart.
        let (v, f) = octahedron();
        let mut sv = Vec::new();
        let mut sf = Vec::new();
        for t in &f {
            let base = sv.len() as u32;
            for &c in t {
                let p = v[c as usize];
                sv.push([p[0] + 1e-12 * base as f64, p[1], p[2]]);
            }
            sf.push([base, base + 1, base + 2]);
        }
        let mut m = TriMesh::new(sv.clone(), sf).unwrap();
        let id: Vec<f64> = (0..sv.len()).map(|i| i as f64).collect();
        m.point_fields_mut()
            .insert(Field::scalar("id", id))
            .unwrap();
        let (r, rep) = repair_tri(&m, &RepairOptions::default()).unwrap();
        assert_eq!(r.n_vertices(), 6);
        assert_eq!(r.n_faces(), 8);
        assert_eq!(rep.welded.len(), 24 - 6);
        assert!(r.topology().is_closed() && r.topology().is_manifold());
        // Every input vertex maps to an output vertex at (almost) its position, and the
        // field holds the representative's value: the first copy in input order.
        for (i, m) in rep.vertex_map.iter().enumerate() {
            let j = m.unwrap() as usize;
            let d = sub(&sv[i], &r.vertices()[j]);
            assert!(dot(&d, &d).sqrt() < 1e-10);
            let src = r.point_fields().get("id").unwrap().values.as_slice()[j] as usize;
            assert!(src <= i && rep.vertex_map[src] == Some(j as u32));
        }
        // Tolerance 0 welds nothing here: every copy is shifted by its own face's offset.
        let exact = RepairOptions {
            weld_tolerance: 0.0,
            ..Default::default()
        };
        let (_, rep0) = repair_tri(&m, &exact).unwrap();
        assert!(rep0.welded.is_empty());
    }

    #[test]
    fn a_vertex_used_only_by_a_zero_area_face_goes_with_it() {
        // Vertex 6 at the midpoint of edge 0-2, used only by the flat triangle (0, 2, 6).
        let (mut v, mut f) = octahedron();
        v.push([0.5, 0.5, 0.0]);
        f.push([0, 2, 6]);
        v.push([5.0, 5.0, 5.0]); // 7: used by nothing
        let m = TriMesh::new(v, f).unwrap();
        let (r, rep) = repair_tri(&m, &RepairOptions::default()).unwrap();
        assert_eq!(rep.dropped_elements, vec![(8, DropReason::Degenerate)]);
        assert_eq!(rep.dropped_vertices, vec![6, 7]);
        assert_eq!(rep.vertex_map[6], None);
        assert_eq!(rep.vertex_map[7], None);
        assert_eq!(r.n_vertices(), 6);
        let tsv = rep.to_tsv("triangle");
        assert!(
            tsv.contains("triangle\t8\tdropped\tzero area or volume"),
            "{tsv}"
        );
        assert!(tsv.contains("vertex\t6\tdropped"), "{tsv}");
        assert!(rep.vertex_map_tsv().contains("\n6\t-1\n"));
    }

    #[test]
    fn flipped_faces_are_turned_back_and_closed_surfaces_face_outward() {
        let (v, f) = octahedron();
        for pattern in [0b0000_0110u32, 0b1111_1111, 0b1010_0101] {
            let g: Vec<[u32; 3]> = f
                .iter()
                .enumerate()
                .map(|(i, t)| {
                    if pattern >> i & 1 == 1 {
                        [t[0], t[2], t[1]]
                    } else {
                        *t
                    }
                })
                .collect();
            let m = TriMesh::new(v.clone(), g).unwrap();
            let (r, rep) = repair_tri(&m, &RepairOptions::default()).unwrap();
            let want: Vec<usize> = (0..8).filter(|i| pattern >> i & 1 == 1).collect();
            assert_eq!(rep.flipped, want, "pattern {pattern:b}");
            assert!(r.topology().is_consistently_oriented());
            assert!(signed_volume(&r) > 0.0);
        }
    }

    #[test]
    fn duplicate_and_collapsed_faces_are_dropped_and_a_moebius_strip_reported() {
        let (v, mut f) = octahedron();
        f.push([4, 2, 0]); // the same vertex set as face 0
        let m = TriMesh::new(v.clone(), f).unwrap();
        let (_, rep) = repair_tri(&m, &RepairOptions::default()).unwrap();
        assert_eq!(rep.dropped_elements, vec![(8, DropReason::Duplicate(0))]);
        // Two vertices 1e-13 apart in one face: welding collapses it.
        let mut w = v.clone();
        w.push([1.0 + 1e-13, 0.0, 0.0]);
        let mut g = octahedron().1;
        g.push([6, 2, 3]);
        g.push([0, 6, 2]);
        let (_, rep) = repair_tri(&TriMesh::new(w, g).unwrap(), &RepairOptions::default()).unwrap();
        assert_eq!(rep.welded.len(), 1);
        assert_eq!((rep.welded[0].0, rep.welded[0].1), (6, 0));
        assert!(rep.dropped_elements.contains(&(9, DropReason::Collapsed)));
        // A Möbius strip of 5 quads (10 triangles) cannot be oriented.
        let k = 5;
        let mut mv = Vec::new();
        for i in 0..k {
            let a = std::f64::consts::PI * 2.0 * i as f64 / k as f64;
            let (c, s) = ((a / 2.0).cos(), (a / 2.0).sin());
            for w in [-0.3, 0.3] {
                mv.push([(1.0 + w * c) * a.cos(), (1.0 + w * c) * a.sin(), w * s]);
            }
        }
        let mut mf = Vec::new();
        for i in 0..k as u32 {
            let (a, b) = (2 * i, 2 * i + 1);
            let (c, d) = if i + 1 == k as u32 {
                (1, 0)
            } else {
                (2 * i + 2, 2 * i + 3)
            };
            mf.push([a, c, b]);
            mf.push([b, c, d]);
        }
        let (_, rep) =
            repair_tri(&TriMesh::new(mv, mf).unwrap(), &RepairOptions::default()).unwrap();
        assert!(!rep.orientation_conflicts.is_empty());
        assert!(rep
            .summary("triangle")
            .iter()
            .any(|l| l.contains("non-orientable")));
    }

    #[test]
    fn a_flat_tet_and_its_own_vertex_are_dropped_and_inverted_tets_flipped() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
            [0.5, 0.5, 0.0], // 5: only in the flat tet
        ];
        let t = vec![[0, 1, 2, 3], [1, 2, 4, 3], [0, 1, 2, 5]];
        let mut m = TetMesh::new(v, t).unwrap();
        m.cell_fields_mut()
            .insert(Field::scalar("region", vec![1.0, 2.0, 3.0]))
            .unwrap();
        let (r, rep) = repair_tet(&m, &RepairOptions::default()).unwrap();
        assert_eq!(rep.dropped_elements, vec![(2, DropReason::Degenerate)]);
        assert_eq!(rep.dropped_vertices, vec![5]);
        assert_eq!(r.n_vertices(), 5);
        assert_eq!(r.n_tets(), 2);
        assert!(r.signed_volumes().iter().all(|&x| x > 0.0));
        let region = r
            .cell_fields()
            .get("region")
            .unwrap()
            .values
            .as_slice()
            .to_vec();
        assert_eq!(region, vec![1.0, 2.0]);
        // Tet 1 was inverted as given.
        assert_eq!(rep.flipped, vec![1]);
    }

    #[test]
    fn a_bad_tolerance_is_an_error() {
        let (v, f) = octahedron();
        let m = TriMesh::new(v, f).unwrap();
        for t in [-1.0, f64::NAN, f64::INFINITY] {
            let o = RepairOptions {
                weld_tolerance: t,
                ..Default::default()
            };
            assert!(matches!(repair_tri(&m, &o), Err(MeshError::Repair(_))));
        }
    }
}
