//! A labelled shape set with a known answer, for the GP classifiers (docs/math.md §14.7): the
//! classes are template surfaces, the instances seeded near-isometric deformations of them,
//! and the features SIWKS at GAC-GP (PPD) landmarks, as the thesis's chapter 6 (docs/math.md §14.5,
//! §11.2).
//!
//! Instance `i` of a template (centroid `c`, bounding-box diagonal `D`, mean edge `e`), after
//! `parts` bends of parts at joints ([`bend_parts`], none by default):
//! 1. bending: each vertex is rotated about an axis `w` through `c` by the angle
//!    `β ((x − c)·u)/D`, `u ⟂ w` random unit vectors and `β ~ U(−bend, bend)`: a smooth field of
//!    rotations, close to isometric for small `β`;
//! 2. stretching by `1 + ε_j`, `ε_j ~ U(−stretch, stretch)`, along the axes of a random frame;
//! 3. a random rotation (uniform), uniform scale `e^{U(−ln 2, ln 2)}` and translation by up to
//!    `D` per axis;
//! 4. vertex jitter: `N(0, (jitter · e)²)` per coordinate.
//!
//! Then, per instance: the `eigenpairs` smallest Laplace-Beltrami pairs (consistent mass),
//! SIWKS (`λ_K^{−1}` normalization for surfaces, `energies` energies), PPD landmarks, and the
//! `m × energies` matrix of SIWKS rows at the first `m` landmarks as `concat` (the rows in
//! landmark order) and `pca_axes` (order-invariant) feature vectors.

use crate::CohortError;
use faer::Mat;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use spdeshape_learn::features::{shape_feature, Mode};
use spdeshape_mesh::{Point, TriMesh};

/// How the set is made.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShapeSetSettings {
    /// Instances per template.
    pub instances: usize,
    /// Landmark counts: one feature table per count and mode.
    pub landmarks: Vec<usize>,
    /// Non-null eigenpairs (docs/math.md §14.5: 30).
    pub eigenpairs: usize,
    /// SIWKS energies (Aubry's default 100).
    pub energies: usize,
    /// Largest bending angle `β` (radians across the diagonal).
    pub bend: f64,
    /// Largest relative stretch.
    pub stretch: f64,
    /// Vertex jitter, relative to the mean edge length.
    pub jitter: f64,
    /// Seed of every deformation.
    pub seed: u64,
    /// Points sampled from each instance's surface for point-cloud models (0: none).
    #[serde(default)]
    pub points: usize,
    /// Parts bent at a joint per instance, as poses bend limbs (0: none; see [`bend_parts`]).
    #[serde(default)]
    pub parts: usize,
    /// Largest angle of a part's bend (radians).
    #[serde(default = "default_part_bend")]
    pub part_bend: f64,
    /// Compute the feature tables (true); `false` makes the instances alone, for
    /// `shapes run` (docs/shapes.md).
    #[serde(default = "default_features")]
    pub features: bool,
    /// Poses as the classes (0: the templates are the classes). With `P` poses, pose `p` is
    /// one draw of the `parts` part bends per template (the same parts and angles in every
    /// instance of that pose and template), and every template gives `instances` instances
    /// of every pose, which differ by the other deformations: the templates play the
    /// subjects of SHREC'14, the poses its classes (docs/shapes.md).
    #[serde(default)]
    pub poses: usize,
}

fn default_features() -> bool {
    true
}

fn default_part_bend() -> f64 {
    0.6
}

impl Default for ShapeSetSettings {
    fn default() -> Self {
        Self {
            instances: 10,
            landmarks: vec![10, 20],
            eigenpairs: 30,
            energies: 100,
            bend: 0.4,
            stretch: 0.05,
            jitter: 0.02,
            seed: 0,
            points: 0,
            parts: 0,
            part_bend: default_part_bend(),
            features: true,
            poses: 0,
        }
    }
}

/// One feature table of the set: rows are instances, in the order of [`ShapeSet::labels`].
#[derive(Clone, Debug)]
pub struct FeatureTable {
    /// Landmarks used.
    pub landmarks: usize,
    /// `concat` or `pca_axes`.
    pub mode: Mode,
    /// Features per row.
    pub cols: usize,
    /// `rows × cols`, row-major.
    pub values: Vec<f64>,
}

/// The labelled set.
#[derive(Clone, Debug)]
pub struct ShapeSet {
    /// Template names (the classes), in class order.
    pub classes: Vec<String>,
    /// The class of each instance.
    pub labels: Vec<usize>,
    /// One table per landmark count and mode.
    pub tables: Vec<FeatureTable>,
    /// `instances × points × 3` points sampled uniformly (by area) from each instance's
    /// surface, row-major; empty when `points` is 0.
    pub clouds: Vec<f64>,
    /// The instances, in the order of [`ShapeSet::labels`].
    pub meshes: Vec<TriMesh>,
    /// The template of each instance (an index into the templates).
    pub sources: Vec<usize>,
}

pub use spdeshape_pipeline::shape::sample_surface;

fn sub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: Point, b: Point) -> Point {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(a: Point) -> Point {
    let n = dot(a, a).sqrt();
    [a[0] / n, a[1] / n, a[2] / n]
}

fn normal3(rng: &mut ChaCha8Rng) -> Point {
    use rand_distr::StandardNormal;
    [
        rng.sample(StandardNormal),
        rng.sample(StandardNormal),
        rng.sample(StandardNormal),
    ]
}

/// Rodrigues: `x` rotated by `angle` about the unit axis `w`.
fn rotate(x: Point, w: Point, angle: f64) -> Point {
    let (s, c) = angle.sin_cos();
    let wx = cross(w, x);
    let wd = dot(w, x) * (1.0 - c);
    [
        x[0] * c + wx[0] * s + w[0] * wd,
        x[1] * c + wx[1] * s + w[1] * wd,
        x[2] * c + wx[2] * s + w[2] * wd,
    ]
}

/// A random orthonormal frame (rows), uniform over rotations.
fn frame(rng: &mut ChaCha8Rng) -> [Point; 3] {
    let a = unit(normal3(rng));
    let mut b = normal3(rng);
    let p = dot(a, b);
    b = unit([b[0] - p * a[0], b[1] - p * a[1], b[2] - p * a[2]]);
    [a, b, cross(a, b)]
}

/// The rotation nearest (in Frobenius norm) to `V Uᵀ` for the 3 × 3 `s = U Σ Vᵀ`, with a
/// positive determinant: the local step of as-rigid-as-possible deformation.
fn nearest_rotation(s: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let m = Mat::<f64>::from_fn(3, 3, |i, j| s[i][j]);
    let Ok(svd) = m.svd() else {
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    };
    let (u, v) = (svd.U(), svd.V());
    let r = |flip: f64| -> [[f64; 3]; 3] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                (0..3)
                    .map(|k| v[(i, k)] * u[(j, k)] * if k == 2 { flip } else { 1.0 })
                    .sum()
            })
        })
    };
    let r1 = r(1.0);
    let det = r1[0][0] * (r1[1][1] * r1[2][2] - r1[1][2] * r1[2][1])
        - r1[0][1] * (r1[1][0] * r1[2][2] - r1[1][2] * r1[2][0])
        + r1[0][2] * (r1[1][0] * r1[2][1] - r1[1][1] * r1[2][0]);
    if det < 0.0 {
        r(-1.0)
    } else {
        r1
    }
}

/// Bends `parts` parts of `mesh` (centroid `c`, diagonal `diag`) at joints, as a pose bends
/// a limb, drawing from `rng`; returns the new vertex positions. Part `k`: a vertex `q`
/// drawn among the tenth of the vertices farthest from `c`, the direction
/// `d = (q − c)/|q − c|` and the joint `h = c + 0.75 (q − c)`. The part is the piece of the
/// surface beyond the joint that holds `q`: the vertices reached from `q` through vertices
/// with `t = (x − h)·d > −b`, `b = diag/12`; its vertices with `t ≥ b` turn rigidly about an
/// axis `a ⟂ d` through `h` by `γ ~ U(−max_angle, max_angle)`, every vertex outside it stays,
/// and its joint band `|t| < b` is solved as-rigid-as-possible (Sorkine and Alexa 2007:
/// cotangent weights, 10 alternations of the best rotation per vertex and the Dirichlet
/// solve with everything else fixed), from the rotation blended by a smoothstep across the
/// band. Outside the bands lengths are kept exactly.
///
/// # Errors
/// The stiffness assembly or the band's factorization failing (a degenerate template).
pub fn bend_parts(
    mesh: &TriMesh,
    c: Point,
    diag: f64,
    parts: usize,
    max_angle: f64,
    rng: &mut ChaCha8Rng,
) -> Result<Vec<Point>, CohortError> {
    let fail = |e: String| CohortError::Setting(format!("bending a part: {e}"));
    let mut x = mesh.vertices().to_vec();
    let n = x.len();
    let adj = mesh.vertex_adjacency();
    let b = diag / 12.0;
    let mut far: Vec<(f64, usize)> = x
        .iter()
        .enumerate()
        .map(|(i, p)| (dot(sub(*p, c), sub(*p, c)), i))
        .collect();
    far.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    far.truncate((n / 10).max(1));
    for _ in 0..parts {
        let qi = far[rng.random_range(0..far.len())].1;
        let angle = max_angle * (2.0 * rng.random::<f64>() - 1.0);
        let g = normal3(rng);
        let r = sub(x[qi], c);
        let len = dot(r, r).sqrt();
        let gd = dot(g, unit(r));
        let d = unit(r);
        let a = [g[0] - gd * d[0], g[1] - gd * d[1], g[2] - gd * d[2]];
        if !(len > 0.0 && dot(a, a) > 0.0) {
            continue;
        }
        let a = unit(a);
        let h = [c[0] + 0.75 * r[0], c[1] + 0.75 * r[1], c[2] + 0.75 * r[2]];
        // The rest shape of this bend is the shape after the bends before it.
        let rest = x.clone();
        let t: Vec<f64> = rest.iter().map(|p| dot(sub(*p, h), d)).collect();
        let mut in_part = vec![false; n];
        let mut stack = vec![qi];
        in_part[qi] = true;
        while let Some(i) = stack.pop() {
            for &j in adj.neighbours(i) {
                let j = j as usize;
                if !in_part[j] && t[j] > -b {
                    in_part[j] = true;
                    stack.push(j);
                }
            }
        }
        let turn = |p: Point, frac: f64| -> Point {
            let z = rotate(sub(p, h), a, angle * frac);
            [h[0] + z[0], h[1] + z[1], h[2] + z[2]]
        };
        let mut fixed = Vec::new();
        for i in 0..n {
            if !in_part[i] {
                fixed.push(i);
                continue;
            }
            let u = ((t[i] + b) / (2.0 * b)).clamp(0.0, 1.0);
            x[i] = turn(rest[i], u * u * (3.0 - 2.0 * u));
            if t[i] >= b {
                fixed.push(i);
            }
        }
        if fixed.len() == n {
            continue; // the part has no joint band
        }
        let current =
            TriMesh::new(rest.clone(), mesh.faces().to_vec()).map_err(|e| fail(e.to_string()))?;
        let ops = spdeshape_fem::assemble_tri(&current, &spdeshape_fem::FemParams::default())
            .map_err(|e| fail(e.to_string()))?;
        // Cotangent weights clamped at zero (obtuse pairs give negative ones, which let the
        // alternation fold triangles): `L = D − W`, `W_ij = max(−K_ij, 0)`.
        let kk = &ops.stiffness;
        let (kcp, kri, kval) = (kk.symbolic().col_ptr(), kk.symbolic().row_idx(), kk.val());
        let mut trip = Vec::new();
        for j in 0..n {
            let mut diag_sum = 0.0;
            for p in kcp[j]..kcp[j + 1] {
                let i = kri[p];
                if i != j {
                    let w = (-kval[p]).max(0.0);
                    trip.push(faer::sparse::Triplet::new(i, j, -w));
                    diag_sum += w;
                }
            }
            trip.push(faer::sparse::Triplet::new(j, j, diag_sum.max(1e-12)));
        }
        let lap = faer::sparse::SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &trip)
            .map_err(|e| fail(format!("{e:?}")))?;
        let k = &lap;
        let solver = spdeshape_sparse::DirichletSolver::new(k, &fixed, faer::Par::Seq)
            .map_err(|e| fail(e.to_string()))?;
        let sym = k.symbolic();
        let (cp, ri, val) = (sym.col_ptr(), sym.row_idx(), k.val());
        let fixed_values = Mat::<f64>::from_fn(fixed.len(), 3, |i, j| x[fixed[i]][j]);
        let harmonic = solver
            .solve_many(fixed_values.as_ref())
            .map_err(|e| fail(e.to_string()))?;
        let free: Vec<bool> = (0..n).map(|i| in_part[i] && t[i] < b).collect();
        for _ in 0..10 {
            // Local step: the best rotation of each vertex's edges (weights w_ij = −K_ij).
            let rots: Vec<[[f64; 3]; 3]> = (0..n)
                .map(|i| {
                    let mut s = [[0.0; 3]; 3];
                    for p in cp[i]..cp[i + 1] {
                        let j = ri[p];
                        if j == i {
                            continue;
                        }
                        let w = -val[p];
                        let (e, f) = (sub(rest[i], rest[j]), sub(x[i], x[j]));
                        for (m, row) in s.iter_mut().enumerate() {
                            for (l, v) in row.iter_mut().enumerate() {
                                *v += w * e[m] * f[l];
                            }
                        }
                    }
                    nearest_rotation(&s)
                })
                .collect();
            // Global step: K x = Σ_j w_ij (R_i + R_j)/2 (p_i − p_j), all but the band fixed.
            let mut rhs = vec![vec![0.0; n]; 3];
            for i in (0..n).filter(|&i| free[i]) {
                for p in cp[i]..cp[i + 1] {
                    let j = ri[p];
                    if j == i {
                        continue;
                    }
                    let w = -val[p] / 2.0;
                    let e = sub(rest[i], rest[j]);
                    for (m, col) in rhs.iter_mut().enumerate() {
                        col[i] += w
                            * (0..3)
                                .map(|l| (rots[i][m][l] + rots[j][m][l]) * e[l])
                                .sum::<f64>();
                    }
                }
            }
            for (m, col) in rhs.iter().enumerate() {
                let y = solver
                    .solve_zero_boundary(col)
                    .map_err(|e| fail(e.to_string()))?;
                for i in (0..n).filter(|&i| free[i]) {
                    x[i][m] = harmonic[(i, m)] + y[i];
                }
            }
        }
    }
    Ok(x)
}

/// Instance `seed` of `mesh` (the module's four steps, after the parts' bends of
/// [`bend_parts`] when `s.parts > 0`), same faces and vertex order.
pub fn deform(mesh: &TriMesh, s: &ShapeSetSettings, seed: u64) -> Result<TriMesh, CohortError> {
    deform_posed(mesh, s, seed, seed ^ 0x7061_7274)
}

/// [`deform`] with the part bends drawn from `part_seed` (one pose).
fn deform_posed(
    mesh: &TriMesh,
    s: &ShapeSetSettings,
    seed: u64,
    part_seed: u64,
) -> Result<TriMesh, CohortError> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let v = mesh.vertices();
    if mesh.faces().is_empty() {
        return Err(CohortError::Setting(
            "a template needs at least one triangle".into(),
        ));
    }
    let n = v.len() as f64;
    let c = v.iter().fold([0.0; 3], |a, p| {
        [a[0] + p[0] / n, a[1] + p[1] / n, a[2] + p[2] / n]
    });
    let (lo, hi) = v
        .iter()
        .fold(([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), |(l, h), p| {
            (
                [l[0].min(p[0]), l[1].min(p[1]), l[2].min(p[2])],
                [h[0].max(p[0]), h[1].max(p[1]), h[2].max(p[2])],
            )
        });
    let diag = dot(sub(hi, lo), sub(hi, lo)).sqrt();
    if !(diag > 0.0 && diag.is_finite()) {
        return Err(CohortError::Setting(
            "a template's vertices all coincide".into(),
        ));
    }
    let mut edge = 0.0;
    for f in mesh.faces() {
        for k in 0..3 {
            let d = sub(v[f[k] as usize], v[f[(k + 1) % 3] as usize]);
            edge += dot(d, d).sqrt();
        }
    }
    edge /= (3 * mesh.faces().len()).max(1) as f64;
    let [u, w, _] = frame(&mut rng);
    let beta = s.bend * (2.0 * rng.random::<f64>() - 1.0);
    let st = frame(&mut rng);
    let eps: Vec<f64> = (0..3)
        .map(|_| s.stretch * (2.0 * rng.random::<f64>() - 1.0))
        .collect();
    let rot = frame(&mut rng);
    let scale = (std::f64::consts::LN_2 * (2.0 * rng.random::<f64>() - 1.0)).exp();
    let shift: Vec<f64> = (0..3)
        .map(|_| diag * (2.0 * rng.random::<f64>() - 1.0))
        .collect();
    // The parts draw from their own generator, so that sets without them stay as they were.
    let bent: Vec<Point>;
    let v = if s.parts > 0 {
        let mut prng = ChaCha8Rng::seed_from_u64(part_seed);
        bent = bend_parts(mesh, c, diag, s.parts, s.part_bend, &mut prng)?;
        &bent[..]
    } else {
        v
    };
    let mut out = Vec::with_capacity(v.len());
    for &p in v {
        let x = sub(p, c);
        let x = rotate(x, w, beta * dot(x, u) / diag);
        // Stretch in the frame `st`: x = Σ_j (1 + ε_j)(x·e_j) e_j.
        let mut y = [0.0; 3];
        for j in 0..3 {
            let a = (1.0 + eps[j]) * dot(x, st[j]);
            for t in 0..3 {
                y[t] += a * st[j][t];
            }
        }
        let r = [dot(rot[0], y), dot(rot[1], y), dot(rot[2], y)];
        let j = normal3(&mut rng);
        out.push([
            scale * r[0] + shift[0] + s.jitter * edge * scale * j[0],
            scale * r[1] + shift[1] + s.jitter * edge * scale * j[1],
            scale * r[2] + shift[2] + s.jitter * edge * scale * j[2],
        ]);
    }
    TriMesh::new(out, mesh.faces().to_vec()).map_err(|e| {
        CohortError::Setting(format!(
            "a deformed instance is not a valid mesh ({e}); lower the jitter"
        ))
    })
}

/// The SIWKS rows at the first landmarks of one instance, for each landmark count:
/// `(count, m × energies matrix)`.
fn instance_features(
    mesh: &TriMesh,
    s: &ShapeSetSettings,
) -> Result<Vec<(usize, Mat<f64>)>, CohortError> {
    let setting = |e: String| CohortError::Setting(e);
    let ops = spdeshape_fem::assemble_tri(mesh, &Default::default())
        .map_err(|e| setting(e.to_string()))?;
    let ep = spdeshape_spectrum::EigenRequest::smallest(s.eigenpairs);
    let (spec, _) = spdeshape_spectrum::eigenpairs(&ops, &ep, &mut |_, _| {})
        .map_err(|e| setting(e.to_string()))?;
    let w = spdeshape_descriptors::siwks(
        &spec,
        2,
        ops.info.measure,
        spdeshape_descriptors::SiwksNorm::LambdaPow,
        &spdeshape_descriptors::WksParams {
            n_energies: s.energies,
            ..Default::default()
        },
    )
    .map_err(|e| setting(e.to_string()))?;
    let most = s.landmarks.iter().copied().max().unwrap_or(0);
    let lm = spdeshape_landmarks::select(
        spdeshape_mesh::ShapeRef::Tri(mesh),
        &spdeshape_landmarks::KernelSpec::new(spdeshape_landmarks::Method::Ppd),
        &spdeshape_landmarks::GreedyParams {
            count: most,
            ..Default::default()
        },
    )
    .map_err(|e| setting(e.to_string()))?;
    let order = &lm.selection.landmarks;
    let p = w.values.ncols();
    Ok(s.landmarks
        .iter()
        .map(|&m| {
            let m = m.min(order.len());
            (
                m,
                Mat::from_fn(m, p, |i, j| w.values[(order[i] as usize, j)]),
            )
        })
        .collect())
}

/// Builds the set from named templates; `progress(done, total)` after each instance.
pub fn shape_set(
    templates: &[(String, TriMesh)],
    s: &ShapeSetSettings,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<ShapeSet, CohortError> {
    if templates.len() < 2 || s.instances == 0 || (s.features && s.landmarks.is_empty()) {
        return Err(CohortError::Setting(
            "a shape set needs at least two templates, one instance and one landmark count".into(),
        ));
    }
    if s.features && s.landmarks.iter().any(|&m| m < 2) {
        return Err(CohortError::Setting(
            "pca_axes needs at least 2 landmarks".into(),
        ));
    }
    let modes = [Mode::Concat, Mode::PcaAxes];
    let mut tables: Vec<FeatureTable> = s
        .landmarks
        .iter()
        .flat_map(|&m| {
            modes.iter().map(move |&mode| FeatureTable {
                landmarks: m,
                mode,
                cols: 0,
                values: Vec::new(),
            })
        })
        .collect();
    if !s.features {
        tables.clear();
    }
    let mut labels = Vec::new();
    let mut clouds = Vec::new();
    let mut meshes = Vec::new();
    if s.poses > 0 && s.parts == 0 {
        return Err(CohortError::Setting(
            "poses are part bends: give --parts (at least 1) with --poses".into(),
        ));
    }
    let poses = s.poses.max(1);
    let total = templates.len() * s.instances * poses;
    let mut sources = Vec::new();
    for (c, (name, mesh)) in templates.iter().enumerate() {
        for (p, i) in (0..poses).flat_map(|p| (0..s.instances).map(move |i| (p, i))) {
            let seed = s
                .seed
                .wrapping_mul(1_000_003)
                .wrapping_add((c * 100_000 + p * 1_000 + i) as u64);
            let inst = if s.poses > 0 {
                let pose_seed = s
                    .seed
                    .wrapping_mul(1_000_033)
                    .wrapping_add((c * 1_000 + p) as u64)
                    ^ 0x706f_7365;
                deform_posed(mesh, s, seed, pose_seed)
            } else {
                deform(mesh, s, seed)
            }
            .map_err(|e| CohortError::Setting(format!("template {name}: {e}")))?;
            if s.points > 0 {
                let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x706f_696e);
                let cloud = sample_surface(&inst, s.points, &mut rng);
                if cloud.is_empty() {
                    return Err(CohortError::Setting(format!(
                        "template {name}: its surface has no area to sample points from"
                    )));
                }
                clouds.extend(cloud);
            }
            let feats = if s.features {
                instance_features(&inst, s).map_err(|e| {
                    CohortError::Setting(format!("template {name}, instance {i}: {e}"))
                })?
            } else {
                Vec::new()
            };
            for (k, (m, f)) in feats.iter().enumerate() {
                for (t, &mode) in modes.iter().enumerate() {
                    let v = shape_feature(f.as_ref(), mode)?;
                    let table = &mut tables[k * modes.len() + t];
                    if table.values.is_empty() {
                        table.cols = v.len();
                    } else if table.cols != v.len() {
                        return Err(CohortError::Setting(format!(
                            "template {name}, instance {i}: {} features at {m} landmarks, {} before (a template with fewer vertices than landmarks?)",
                            v.len(),
                            table.cols
                        )));
                    }
                    table.values.extend(v);
                }
            }
            labels.push(if s.poses > 0 { p } else { c });
            sources.push(c);
            meshes.push(inst);
            progress(labels.len(), total);
        }
    }
    Ok(ShapeSet {
        classes: if s.poses > 0 {
            (0..s.poses).map(|p| format!("pose{p}")).collect()
        } else {
            templates.iter().map(|t| t.0.clone()).collect()
        },
        labels,
        tables,
        clouds,
        meshes,
        sources,
    })
}
