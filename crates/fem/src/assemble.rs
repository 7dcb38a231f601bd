use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use rayon::prelude::*;
use spdeshape_mesh::vec3::{cross, dot, sub};
use spdeshape_mesh::{Point, TetMesh, TriMesh};
use spdeshape_names::Named;

use crate::FemError;

/// Which mass matrix to assemble (docs/math.md §1).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum MassKind {
    /// Galerkin P1 mass: tets `|V|/10` diagonal, `|V|/20` off; triangles `A/6`, `A/12`.
    /// Total mass = volume (area). The default.
    #[default]
    Consistent,
    /// Row-summed (diagonal) mass: `|V|/4` (`A/3`) to each vertex of each element; the
    /// `D` of the thesis's baseline operator `D⁻¹S`.
    Lumped,
    /// Thesis Eq. 4.5 taken literally (tets only): lumped diagonal `|V|/4` on top of the
    /// consistent off-diagonals `|V|/20`, i.e. `M_c + 0.6 M_L` per tet. SPD but its total is
    /// `1.6 |Ω|`: not a Galerkin mass matrix. For reproducing the thesis only.
    ThesisEq4_5,
    /// Thesis Eq. 4.14 / Appendix A "barycentric" mass, per-tet reading (tets only):
    /// diagonal `|V|/20`, off-diagonal `|V|/168`; total `19/70 |Ω|`. SPD, not a Galerkin mass
    /// matrix; inflates eigenvalues about 3.7x. For reproducing the thesis only.
    ThesisEq4_14,
}

spdeshape_names::named!(MassKind, "mass matrix" {
    MassKind::Consistent => "consistent": "Galerkin P1 mass",
    MassKind::Lumped => "lumped": "Row sums on the diagonal",
    MassKind::ThesisEq4_5 => "thesis-eq4.5": "The thesis's Eq. 4.5 (tets only; for reproducing the thesis)",
    MassKind::ThesisEq4_14 => "thesis-eq4.14": "The thesis's Eq. 4.14 (tets only; for reproducing the thesis)",
});

impl MassKind {
    /// (diagonal, off-diagonal) entries of the element mass matrix per unit measure.
    fn element(self, dim: usize) -> (f64, f64) {
        match (self, dim) {
            (MassKind::Consistent, 3) => (1.0 / 10.0, 1.0 / 20.0),
            (MassKind::Consistent, _) => (1.0 / 6.0, 1.0 / 12.0),
            (MassKind::Lumped, 3) => (1.0 / 4.0, 0.0),
            (MassKind::Lumped, _) => (1.0 / 3.0, 0.0),
            (MassKind::ThesisEq4_5, _) => (1.0 / 4.0, 1.0 / 20.0),
            (MassKind::ThesisEq4_14, _) => (1.0 / 20.0, 1.0 / 168.0),
        }
    }
}

/// Assembly parameters.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct FemParams {
    /// Mass matrix variant.
    pub mass: MassKind,
    /// Multiplies the stiffness. `1.0` is the P1 constant (1/6 for tets). The thesis's Eqs.
    /// 4.1/4.13 use 1/12, i.e. `0.5` here, which halves every eigenvalue (docs/math.md §1).
    pub stiffness_scale: f64,
    /// When an element is degenerate (skipped and counted): the mesh crate's
    /// [`Tolerances`](spdeshape_mesh::Tolerances), measure at most
    /// `degenerate_relative * h^d`, `h` its longest edge (default `1e-12`), so assembly and
    /// mesh construction agree on which elements are degenerate.
    pub tolerances: spdeshape_mesh::Tolerances,
}

impl Default for FemParams {
    fn default() -> Self {
        FemParams {
            mass: MassKind::Consistent,
            stiffness_scale: 1.0,
            tolerances: spdeshape_mesh::Tolerances::default(),
        }
    }
}

/// What assembly found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FemInfo {
    /// 2 for triangles, 3 for tets.
    pub dim: usize,
    /// Number of elements.
    pub n_elements: usize,
    /// Elements skipped as degenerate.
    pub degenerate_elements: usize,
    /// The first (up to 10) degenerate element ids.
    pub first_degenerate: Vec<usize>,
    /// Sum of element areas (volumes) that were assembled.
    pub measure: f64,
}

/// Stiffness and mass matrices of a mesh.
#[derive(Clone, Debug)]
pub struct FemOperators {
    /// `K`, `#V by #V`, symmetric PSD, `K·1 = 0`.
    pub stiffness: SparseColMat<usize, f64>,
    /// `M`, `#V by #V`, symmetric positive (semi)definite; zero rows for unused vertices.
    pub mass: SparseColMat<usize, f64>,
    /// Which mass.
    pub mass_kind: MassKind,
    /// What assembly found.
    pub info: FemInfo,
}

/// Gradients of the four barycentric coordinates of a tet and its (unsigned) volume;
/// `None` for a zero determinant. `∇λ_1..3` are the rows of the inverse Jacobian
/// `[x_1−x_0, x_2−x_0, x_3−x_0]⁻¹` and `∇λ_0 = −(∇λ_1 + ∇λ_2 + ∇λ_3)`.
pub fn tet_gradients(x: [&Point; 4]) -> Option<([Point; 4], f64)> {
    let (a, b, c) = (sub(x[1], x[0]), sub(x[2], x[0]), sub(x[3], x[0]));
    let det = dot(&a, &cross(&b, &c));
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let g1 = cross(&b, &c).map(|v| v / det);
    let g2 = cross(&c, &a).map(|v| v / det);
    let g3 = cross(&a, &b).map(|v| v / det);
    let g0 = [
        -(g1[0] + g2[0] + g3[0]),
        -(g1[1] + g2[1] + g3[1]),
        -(g1[2] + g2[2] + g3[2]),
    ];
    Some(([g0, g1, g2, g3], det.abs() / 6.0))
}

/// Gradients of the three barycentric coordinates of a triangle (in its plane) and its
/// area; `None` for a zero area. `∇λ_a = n × e_a / (2A)`, `e_a` the edge opposite `a`
/// oriented counter-clockwise, `n` the unit normal.
pub fn tri_gradients(x: [&Point; 3]) -> Option<([Point; 3], f64)> {
    let nf = cross(&sub(x[1], x[0]), &sub(x[2], x[0]));
    let twice = dot(&nf, &nf).sqrt();
    if twice == 0.0 || !twice.is_finite() {
        return None;
    }
    let nu = nf.map(|c| c / twice);
    let g = std::array::from_fn(|a| {
        cross(&nu, &sub(x[(a + 2) % 3], x[(a + 1) % 3])).map(|c| c / twice)
    });
    Some((g, 0.5 * twice))
}

/// Tet element stiffness `|V| ∇λ_i·∇λ_j` (unscaled) and volume; `None` when degenerate.
#[inline]
pub(crate) fn tet_element(x: [&Point; 4], rel: f64) -> Option<([[f64; 4]; 4], f64)> {
    let (a, b, c) = (sub(x[1], x[0]), sub(x[2], x[0]), sub(x[3], x[0]));
    let det = dot(&a, &cross(&b, &c));
    let mut h2: f64 = 0.0;
    for i in 0..4 {
        for j in i + 1..4 {
            let e = sub(x[i], x[j]);
            h2 = h2.max(dot(&e, &e));
        }
    }
    let vol = det.abs() / 6.0;
    if h2 == 0.0 || vol <= rel * h2 * h2.sqrt() {
        return None;
    }
    let g = tet_gradients(x)?.0;
    let mut k = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in i + 1..4 {
            let v = vol * dot(&g[i], &g[j]);
            k[i][j] = v;
            k[j][i] = v;
        }
    }
    // Diagonal from the off-diagonals so every element row sums to exactly zero.
    for i in 0..4 {
        k[i][i] = -(0..4).filter(|&j| j != i).map(|j| k[i][j]).sum::<f64>();
    }
    Some((k, vol))
}

/// Triangle element stiffness (cotangent form) and area; `None` when degenerate.
#[inline]
pub(crate) fn tri_element(x: [&Point; 3], rel: f64) -> Option<([[f64; 3]; 3], f64)> {
    let n = cross(&sub(x[1], x[0]), &sub(x[2], x[0]));
    let twice = dot(&n, &n).sqrt();
    let mut h2: f64 = 0.0;
    for i in 0..3 {
        let e = sub(x[i], x[(i + 1) % 3]);
        h2 = h2.max(dot(&e, &e));
    }
    let area = 0.5 * twice;
    if h2 == 0.0 || area <= rel * h2 {
        return None;
    }
    let mut k = [[0.0; 3]; 3];
    for c in 0..3 {
        // cot of the angle at corner c, between edges to the other two corners.
        let (i, j) = ((c + 1) % 3, (c + 2) % 3);
        let (u, v) = (sub(x[i], x[c]), sub(x[j], x[c]));
        let cot = dot(&u, &v) / twice;
        k[i][j] = -0.5 * cot;
        k[j][i] = -0.5 * cot;
    }
    for i in 0..3 {
        k[i][i] = -(0..3).filter(|&j| j != i).map(|j| k[i][j]).sum::<f64>();
    }
    Some((k, area))
}

/// The symmetric pattern: each column holds the diagonal and the vertex's neighbours,
/// sorted. Returns (col_ptr, row_idx).
fn pattern(n: usize, adjacency: &spdeshape_mesh::Adjacency) -> (Vec<usize>, Vec<usize>) {
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut row_idx = Vec::with_capacity(adjacency.indices.len() + n);
    col_ptr.push(0);
    for j in 0..n {
        let nb = adjacency.neighbours(j);
        let split = nb.partition_point(|&i| (i as usize) < j);
        row_idx.extend(nb[..split].iter().map(|&i| i as usize));
        row_idx.push(j);
        row_idx.extend(nb[split..].iter().map(|&i| i as usize));
        col_ptr.push(row_idx.len());
    }
    (col_ptr, row_idx)
}

/// Generic assembly over elements of `N` vertices: each worker scatters into its own value
/// arrays (one pass, no per-entry allocation), then the arrays are summed.
fn assemble_generic<const N: usize>(
    vertices: &[Point],
    elements: &[[u32; N]],
    adjacency: spdeshape_mesh::Adjacency,
    params: &FemParams,
    element: impl Fn([&Point; N], f64) -> Option<([[f64; N]; N], f64)> + Sync,
) -> Result<FemOperators, FemError> {
    if elements.is_empty() {
        return Err(FemError::Empty);
    }
    if !(params.stiffness_scale.is_finite() && params.stiffness_scale > 0.0) {
        return Err(FemError::Parameter(format!(
            "stiffness_scale must be positive, got {}",
            params.stiffness_scale
        )));
    }
    let dim = N - 1;
    if dim == 2 && matches!(params.mass, MassKind::ThesisEq4_5 | MassKind::ThesisEq4_14) {
        return Err(FemError::TetOnlyMass(params.mass.name()));
    }
    let n = vertices.len();
    let (col_ptr, row_idx) = pattern(n, &adjacency);
    let nnz = row_idx.len();
    let (md, mo) = params.mass.element(dim);
    let threads = rayon::current_num_threads().max(1);
    let chunk = elements.len().div_ceil(threads);
    let find = |i: usize, j: usize| -> usize {
        let col = &row_idx[col_ptr[j]..col_ptr[j + 1]];
        col_ptr[j] + col.partition_point(|&r| r < i)
    };
    struct Part {
        k: Vec<f64>,
        m: Vec<f64>,
        degenerate: Vec<usize>,
        measure: f64,
    }
    // Visit elements by their smallest vertex: consecutive elements then write to nearby
    // columns, which matters for meshes numbered without locality (TetGen's Steiner
    // points). The sum does not depend on the order beyond round-off.
    // The keys (smallest vertex, element) are sorted as one u64 each, and each worker
    // gathers its elements in blocks of 1024 before computing them: the sort and the loop
    // then read memory as a stream instead of missing the cache at each element (on a
    // 645k-tet mesh those misses were a third of the assembly), with 16 KiB of buffer.
    let mut order: Vec<u64> = elements
        .par_iter()
        .enumerate()
        .map(|(e, el)| ((el.iter().copied().min().unwrap_or(0) as u64) << 32) | e as u64)
        .collect();
    order.par_sort_unstable();
    let parts: Vec<Part> = order
        .par_chunks(chunk.max(1))
        .map(|keys| {
            let mut p = Part {
                k: vec![0.0; nnz],
                m: vec![0.0; nnz],
                degenerate: Vec::new(),
                measure: 0.0,
            };
            let mut block: Vec<[u32; N]> = Vec::with_capacity(1024);
            for ks in keys.chunks(1024) {
                block.clear();
                block.extend(ks.iter().map(|&k| elements[k as u32 as usize]));
                for (&k, el) in ks.iter().zip(&block) {
                    let e = k as u32;
                    let x: [&Point; N] = std::array::from_fn(|a| &vertices[el[a] as usize]);
                    let Some((ke, meas)) = element(x, params.tolerances.degenerate_relative) else {
                        p.degenerate.push(e as usize);
                        continue;
                    };
                    p.measure += meas;
                    for a in 0..N {
                        for b in 0..N {
                            let pos = find(el[a] as usize, el[b] as usize);
                            p.k[pos] += params.stiffness_scale * ke[a][b];
                            p.m[pos] += meas * if a == b { md } else { mo };
                        }
                    }
                }
            }
            p
        })
        .collect();
    let mut parts = parts.into_iter();
    let mut total = parts.next().ok_or(FemError::Empty)?;
    for p in parts {
        total.k.iter_mut().zip(&p.k).for_each(|(a, b)| *a += b);
        total.m.iter_mut().zip(&p.m).for_each(|(a, b)| *a += b);
        total.degenerate.extend(p.degenerate);
        total.measure += p.measure;
    }
    total.degenerate.sort_unstable();
    let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
    let stiffness = SparseColMat::new(symbolic.clone(), total.k);
    let mass = SparseColMat::new(symbolic, total.m);
    Ok(FemOperators {
        stiffness,
        mass,
        mass_kind: params.mass,
        info: FemInfo {
            dim,
            n_elements: elements.len(),
            degenerate_elements: total.degenerate.len(),
            first_degenerate: total.degenerate.iter().take(10).copied().collect(),
            measure: total.measure,
        },
    })
}

/// Assembles `K` and `M` on a triangle surface.
///
/// # Errors
/// [`FemError::Empty`] without faces; [`FemError::TetOnlyMass`] for a thesis mass;
/// [`FemError::Parameter`] for a non-positive stiffness scale.
///
/// # Example
/// ```
/// use spdeshape_mesh::TriMesh;
/// let m = TriMesh::new(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], vec![[0, 1, 2]]).unwrap();
/// let ops = spdeshape_fem::assemble_tri(&m, &Default::default()).unwrap();
/// // The right angle at vertex 0 has cot 0: no coupling between vertices 1 and 2.
/// assert_eq!(ops.stiffness.get(1, 2), Some(&0.0));
/// assert!((ops.info.measure - 0.5).abs() < 1e-15);
/// ```
pub fn assemble_tri(mesh: &TriMesh, params: &FemParams) -> Result<FemOperators, FemError> {
    assemble_generic(
        mesh.vertices(),
        mesh.faces(),
        mesh.vertex_adjacency(),
        params,
        tri_element,
    )
}

/// Assembles `K` and `M` on a tetrahedral mesh (either orientation of each tet).
///
/// # Errors
/// [`FemError::Empty`] without tets; [`FemError::Parameter`] for a bad stiffness scale.
pub fn assemble_tet(mesh: &TetMesh, params: &FemParams) -> Result<FemOperators, FemError> {
    assemble_generic(
        mesh.vertices(),
        mesh.tets(),
        mesh.vertex_adjacency(),
        params,
        tet_element,
    )
}

/// Assembles operators for whichever mesh is given.
///
/// # Errors
/// As [`assemble_tri`] / [`assemble_tet`].
pub fn assemble(mesh: MeshRef<'_>, params: &FemParams) -> Result<FemOperators, FemError> {
    match mesh {
        MeshRef::Tri(m) => assemble_tri(m, params),
        MeshRef::Tet(m) => assemble_tet(m, params),
    }
}

pub use spdeshape_mesh::MeshRef;

/// The row sums of a sparse matrix (`#rows`): of the mass matrix, the lumped vertex masses.
pub fn row_sums(a: &SparseColMat<usize, f64>) -> Vec<f64> {
    let mut d = vec![0.0; a.nrows()];
    let s = a.symbolic();
    for j in 0..a.ncols() {
        for p in s.col_ptr()[j]..s.col_ptr()[j + 1] {
            d[s.row_idx()[p]] += a.val()[p];
        }
    }
    d
}

/// The thesis's baseline operator `D⁻¹ K` (G. Wang & Y. Wang 2017; thesis Eqs. 4.18-4.19),
/// `D` the row sums of the mass matrix (for [`MassKind::Lumped`], its diagonal `|V|/4`).
/// Not symmetric; rows of vertices with zero mass are left zero.
pub fn lumped_laplacian(ops: &FemOperators) -> SparseColMat<usize, f64> {
    let d = row_sums(&ops.mass);
    let mut out = ops.stiffness.clone();
    let rows: Vec<usize> = out.symbolic().row_idx().to_vec();
    for (v, i) in out.val_mut().iter_mut().zip(rows) {
        *v = if d[i] > 0.0 { *v / d[i] } else { 0.0 };
    }
    out
}

/// The operators restricted to a vertex subset (rows and columns `keep`, in that order):
/// with `keep` the interior vertices this gives the Dirichlet (zero boundary value)
/// eigenproblem `K_II φ = λ M_II φ`.
///
/// # Errors
/// [`FemError::Parameter`] for an out-of-range or repeated vertex.
pub fn restrict(ops: &FemOperators, keep: &[usize]) -> Result<FemOperators, FemError> {
    let n = ops.stiffness.nrows();
    let mut pos = vec![usize::MAX; n];
    for (p, &v) in keep.iter().enumerate() {
        if v >= n || pos[v] != usize::MAX {
            return Err(FemError::Parameter(format!(
                "vertex {v} is out of range or repeated in the subset"
            )));
        }
        pos[v] = p;
    }
    let sub = |a: &SparseColMat<usize, f64>| {
        let s = a.symbolic();
        let mut col_ptr = vec![0usize];
        let mut rows = Vec::new();
        let mut vals = Vec::new();
        for &j in keep {
            let mut col: Vec<(usize, f64)> = (s.col_ptr()[j]..s.col_ptr()[j + 1])
                .filter(|&p| pos[s.row_idx()[p]] != usize::MAX)
                .map(|p| (pos[s.row_idx()[p]], a.val()[p]))
                .collect();
            col.sort_unstable_by_key(|e| e.0);
            for (r, v) in col {
                rows.push(r);
                vals.push(v);
            }
            col_ptr.push(rows.len());
        }
        let m = keep.len();
        SparseColMat::new(
            SymbolicSparseColMat::new_checked(m, m, col_ptr, None, rows),
            vals,
        )
    };
    Ok(FemOperators {
        stiffness: sub(&ops.stiffness),
        mass: sub(&ops.mass),
        mass_kind: ops.mass_kind,
        info: ops.info.clone(),
    })
}
