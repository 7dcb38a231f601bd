//! Correspondence through spherical registration (docs/cohorts.md, docs/math.md §11.3):
//! every subject's per-vertex values resampled from its own registered sphere
//! (`surf/?h.sphere.reg`) onto the vertices of a template (fsaverage, an fs_LR sphere or a
//! subject), and smoothed there.
//!
//! * [`SphereLocator`] finds, for a point direction, the triangle of a subject's sphere that
//!   the ray from the centre crosses, with its barycentric coordinates: a k-d tree on the
//!   unit-sphere vertices gives candidate triangles around the nearest vertices, the ray
//!   test is exact up to rounding (a point on an edge or a vertex belongs to every triangle
//!   that has it, with zero weights elsewhere), and the candidate set grows when no
//!   candidate contains the point (the fallback across the nearest triangles), ending at the
//!   least-outside triangle.
//! * [`Resampler`] holds those weights for every template vertex: barycentric
//!   interpolation, or the nearest subject vertex (`Resample::Nearest`, FreeSurfer
//!   `mri_surf2surf --mapmethod nnf`). NaN (the medial wall) stays NaN: a template vertex
//!   with a NaN corner of positive weight is NaN.
//! * [`Template`] is the template's sphere, cortex and the surface its smoothing and
//!   landmarks use; [`Template::smooth`] is the FEM heat equation for a FWHM in mm.
use std::num::NonZero;
use std::path::{Path, PathBuf};

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use spdeshape_mesh::{Point, TriMesh};

use crate::CohortError;

/// How values move from a subject's sphere onto the template's vertices.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum Resample {
    /// Barycentric interpolation in the subject's spherical triangle (the default).
    #[default]
    Barycentric,
    /// The value of the subject vertex nearest on the sphere (FreeSurfer's
    /// nearest-neighbour forward mapping, `mri_surf2surf --mapmethod nnf`).
    Nearest,
}

spdeshape_names::named!(Resample, "resampling" {
    Resample::Barycentric => "barycentric": "Barycentric interpolation in the subject's spherical triangle",
    Resample::Nearest => "nearest": "The nearest subject vertex on the sphere (mri_surf2surf --mapmethod nnf)",
});

impl Resample {}

fn unit(p: &Point) -> Option<Point> {
    let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    (n > 0.0 && n.is_finite()).then(|| [p[0] / n, p[1] / n, p[2] / n])
}

fn det(a: &Point, b: &Point, c: &Point) -> f64 {
    spdeshape_mesh::vec3::dot(a, &spdeshape_mesh::vec3::cross(b, c))
}

/// Where a direction meets a subject's sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Location {
    /// The triangle's vertices.
    pub face: [u32; 3],
    /// Barycentric coordinates of the crossing point (sum 1; all `>= 0` inside).
    pub weights: [f64; 3],
    /// Whether the ray crosses the triangle (`false`: no candidate contained it, the least
    /// outside one is given; its weights are clamped to `>= 0` and renormalized).
    pub inside: bool,
}

/// How far outside a triangle (in barycentric weight) a point still counts as inside it:
/// rounding of points on an edge or a vertex.
const INSIDE_TOL: f64 = 1e-12;

/// `loc` with its weights clamped to `>= 0` and renormalized.
fn clamped(mut loc: Location) -> Location {
    let w = loc.weights.map(|x| x.max(0.0));
    let s = w[0] + w[1] + w[2];
    loc.weights = if s > 0.0 {
        w.map(|x| x / s)
    } else {
        [1.0, 0.0, 0.0]
    };
    loc
}

/// Point location on a registered sphere (module docs).
pub struct SphereLocator {
    points: Vec<Point>,
    faces: Vec<[u32; 3]>,
    vertex_faces: Vec<Vec<u32>>,
    tree: ImmutableKdTree<f64, 3>,
}

impl SphereLocator {
    /// The locator of the sphere `sphere` (any radius, centred at the origin), read from
    /// `path` (for messages).
    ///
    /// # Errors
    /// A vertex at the centre, or a sphere without faces.
    pub fn new(sphere: &TriMesh, path: &Path) -> Result<Self, CohortError> {
        let mut points = Vec::with_capacity(sphere.n_vertices());
        for (i, p) in sphere.vertices().iter().enumerate() {
            points.push(unit(p).ok_or_else(|| CohortError::File {
                path: path.into(),
                message: format!("vertex {i} lies at the centre of the sphere; a registered sphere (?h.sphere.reg) has every vertex on a sphere around the origin"),
            })?);
        }
        if sphere.faces().is_empty() {
            return Err(CohortError::File {
                path: path.into(),
                message: "the sphere has no triangles".into(),
            });
        }
        let mut vertex_faces = vec![Vec::new(); points.len()];
        for (f, t) in sphere.faces().iter().enumerate() {
            for &v in t {
                vertex_faces[v as usize].push(f as u32);
            }
        }
        let tree = ImmutableKdTree::new_from_slice(&points).map_err(|e| CohortError::File {
            path: path.into(),
            message: format!("cannot build the k-d tree of the sphere: {e}"),
        })?;
        Ok(SphereLocator {
            points,
            faces: sphere.faces().to_vec(),
            vertex_faces,
            tree,
        })
    }

    /// Vertex count of the sphere.
    pub fn n_vertices(&self) -> usize {
        self.points.len()
    }

    /// The sphere vertex nearest to the direction of `q` (ties to the lower index).
    pub fn nearest(&self, q: &Point) -> u32 {
        let q = unit(q).unwrap_or([0.0, 0.0, 1.0]);
        let near = self
            .tree
            .query(&q)
            .nearest_n::<SquaredEuclidean<f64>>(NonZero::new(2).expect("2 > 0"))
            .execute();
        // Ties by the lower index, whatever order the tree returns equal distances in.
        let best = near
            .iter()
            .filter(|n| n.distance == near[0].distance)
            .map(|n| n.item)
            .min()
            .unwrap_or(near[0].item);
        best
    }

    /// The triangle the ray from the centre through `q` crosses (module docs).
    pub fn locate(&self, q: &Point) -> Location {
        let q = unit(q).unwrap_or([0.0, 0.0, 1.0]);
        let mut k = 8usize.min(self.points.len());
        let mut best: Option<(f64, Location)> = None;
        loop {
            let near = self
                .tree
                .query(&q)
                .nearest_n::<SquaredEuclidean<f64>>(NonZero::new(k).expect("k > 0"))
                .execute();
            for nn in &near {
                for &f in &self.vertex_faces[nn.item as usize] {
                    let t = self.faces[f as usize];
                    let [a, b, c] = t.map(|v| &self.points[v as usize]);
                    let d = [det(&q, b, c), det(a, &q, c), det(a, b, &q)];
                    let sum = d[0] + d[1] + d[2];
                    // The ray crosses the plane on the near side when the three
                    // sub-determinants sum to the sign of det(a, b, c).
                    let whole = det(a, b, c);
                    if sum == 0.0 || sum * whole <= 0.0 {
                        continue;
                    }
                    let w = d.map(|x| x / sum);
                    let worst = w[0].min(w[1]).min(w[2]);
                    if best.as_ref().is_none_or(|(s, _)| worst > *s) {
                        best = Some((
                            worst,
                            Location {
                                face: t,
                                weights: w,
                                // A point on an edge or a vertex may come out a rounding
                                // error outside.
                                inside: worst >= -INSIDE_TOL,
                            },
                        ));
                    }
                }
            }
            if let Some((_, loc)) = best {
                if loc.inside {
                    return clamped(loc);
                }
            }
            if k >= self.points.len() || k >= 512 {
                break;
            }
            k = (k * 4).min(self.points.len());
        }
        match best {
            Some((_, loc)) => clamped(loc),
            None => {
                let v = self.nearest(&q);
                Location {
                    face: [v, v, v],
                    weights: [1.0, 0.0, 0.0],
                    inside: false,
                }
            }
        }
    }
}

/// Weights that take a subject's per-vertex values onto the template's vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct Resampler {
    /// Per template vertex, up to three (subject vertex, weight) pairs.
    pub rows: Vec<[(u32, f64); 3]>,
    /// Subject vertex count.
    pub n_source: usize,
    /// Template vertices whose direction no candidate triangle contained (given the least
    /// outside one; a hole or a fold in the subject's sphere).
    pub outside: usize,
}

impl Resampler {
    /// The resampler from the subject's sphere (`locator`) to the template's sphere points.
    pub fn new(locator: &SphereLocator, template: &[Point], how: Resample) -> Self {
        use rayon::prelude::*;
        let rows: Vec<([(u32, f64); 3], bool)> = template
            .par_iter()
            .map(|q| match how {
                Resample::Nearest => ([(locator.nearest(q), 1.0), (0, 0.0), (0, 0.0)], true),
                Resample::Barycentric => {
                    let l = locator.locate(q);
                    (
                        [
                            (l.face[0], l.weights[0]),
                            (l.face[1], l.weights[1]),
                            (l.face[2], l.weights[2]),
                        ],
                        l.inside,
                    )
                }
            })
            .collect();
        Resampler {
            outside: rows.iter().filter(|r| !r.1).count(),
            rows: rows.into_iter().map(|r| r.0).collect(),
            n_source: locator.n_vertices(),
        }
    }

    /// `values` (one per subject vertex) on the template's vertices; NaN where a corner of
    /// positive weight is NaN.
    ///
    /// # Errors
    /// `values` of another length than the subject's sphere, naming `what`.
    pub fn apply(&self, values: &[f64], what: &Path) -> Result<Vec<f64>, CohortError> {
        if values.len() != self.n_source {
            return Err(CohortError::File {
                path: what.into(),
                message: format!(
                    "holds {} values but the subject's sphere has {} vertices; was it computed on another surface?",
                    values.len(),
                    self.n_source
                ),
            });
        }
        Ok(self
            .rows
            .iter()
            .map(|r| {
                r.iter()
                    .filter(|(_, w)| *w > 0.0)
                    .map(|&(v, w)| w * values[v as usize])
                    .sum()
            })
            .collect())
    }
}

/// Reads a subject's registered sphere and checks that it has as many vertices as the
/// subject's pial surface.
///
/// # Errors
/// Unreadable files, or vertex counts that differ (naming both files).
pub fn subject_sphere(
    sphere: &Path,
    pial: &Path,
    pial_vertices: usize,
) -> Result<SphereLocator, CohortError> {
    let s = spdeshape_pipeline::read_surface(sphere)?;
    if s.n_vertices() != pial_vertices {
        return Err(CohortError::File {
            path: sphere.into(),
            message: format!(
                "the sphere has {} vertices but the pial surface {} has {pial_vertices}; the sphere must be the same subject's and hemisphere's ?h.sphere.reg",
                s.n_vertices(),
                pial.display()
            ),
        });
    }
    SphereLocator::new(&s, sphere)
}

/// The template the cohort is compared on.
#[derive(Clone, Debug)]
pub struct Template {
    /// The template's sphere file.
    pub sphere_path: PathBuf,
    /// Its vertex positions on the sphere (the resampling targets).
    pub sphere: TriMesh,
    /// Whether each template vertex is cortex (all, without a mask).
    pub cortex: Vec<bool>,
    /// The surface in millimetres that smoothing and template landmarks use: the template
    /// folder's `?h.white` (as FreeSurfer smooths on it), else the sphere itself.
    pub surface: TriMesh,
    /// The file of [`Template::surface`].
    pub surface_path: PathBuf,
}

impl Template {
    /// The template of `path` for hemisphere `hemi` (`lh` or `rh`): a FreeSurfer subject
    /// folder (such as `$SUBJECTS_DIR/fsaverage`: `surf/HEMI.sphere.reg`, else
    /// `surf/HEMI.sphere`, with `label/HEMI.cortex.label` and `surf/HEMI.white` when they
    /// exist) or a sphere file, with `mask` (a label or per-vertex file) for its cortex.
    ///
    /// # Errors
    /// Missing or unreadable files, a mask of another size.
    pub fn read(path: &Path, mask: Option<&Path>, hemi: &str) -> Result<Template, CohortError> {
        let missing = |p: &Path, what: &str| CohortError::File {
            path: p.into(),
            message: format!("the template folder has no {what}"),
        };
        let (sphere_path, folder_mask, surface_path) = if path.is_dir() {
            let surf = path.join("surf");
            let sphere = [format!("{hemi}.sphere.reg"), format!("{hemi}.sphere")]
                .iter()
                .map(|n| surf.join(n))
                .find(|p| p.exists())
                .ok_or_else(|| missing(&surf.join(format!("{hemi}.sphere.reg")), "sphere"))?;
            let label = path.join("label").join(format!("{hemi}.cortex.label"));
            let white = surf.join(format!("{hemi}.white"));
            (
                sphere.clone(),
                label.exists().then_some(label),
                if white.exists() { white } else { sphere },
            )
        } else if path.exists() {
            (path.to_path_buf(), None, path.to_path_buf())
        } else {
            return Err(CohortError::File {
                path: path.into(),
                message: "the template does not exist; give a sphere file (fsaverage's surf/lh.sphere.reg) or a FreeSurfer subject folder such as $SUBJECTS_DIR/fsaverage".into(),
            });
        };
        let sphere = spdeshape_pipeline::read_surface(&sphere_path)?;
        let surface = if surface_path == sphere_path {
            sphere.clone()
        } else {
            spdeshape_pipeline::read_surface(&surface_path)?
        };
        if surface.n_vertices() != sphere.n_vertices() {
            return Err(CohortError::File {
                path: surface_path,
                message: format!(
                    "has {} vertices but the template sphere {} has {}",
                    surface.n_vertices(),
                    sphere_path.display(),
                    sphere.n_vertices()
                ),
            });
        }
        let n = sphere.n_vertices();
        let cortex = match mask.map(Path::to_path_buf).or(folder_mask) {
            Some(m) => spdeshape_pipeline::read_cortex(&m, n)?,
            None => vec![true; n],
        };
        Ok(Template {
            sphere_path,
            sphere,
            cortex,
            surface,
            surface_path,
        })
    }

    /// Vertex count.
    pub fn n_vertices(&self) -> usize {
        self.sphere.n_vertices()
    }

    /// Each column of `columns` (one value per template vertex) smoothed on
    /// [`Template::surface`] inside the cortex by the heat equation `M u' = −K u` for the
    /// time `t = FWHM² / (16 ln 2)` (the heat kernel of time `t` is a Gaussian of variance
    /// `2t` per direction, whose full width at half maximum is `2 √(2 ln 2) √(2t)`;
    /// docs/math.md §11.3), by `steps` implicit Euler steps of `t / steps` on the P1 FEM of
    /// the cortex triangles (zero flux at the medial wall). Vertices outside the cortex, or
    /// NaN, stay NaN and do not enter their neighbours. Columns with the same NaN pattern
    /// share one factorization. `fwhm = 0` changes nothing.
    ///
    /// # Errors
    /// A negative or non-finite FWHM, a column of another length, a failed factorization.
    pub fn smooth(
        &self,
        columns: &mut [Vec<f64>],
        fwhm: f64,
        steps: usize,
    ) -> Result<(), CohortError> {
        if !(fwhm >= 0.0 && fwhm.is_finite()) {
            return Err(CohortError::Setting(format!(
                "--fwhm must be a finite number of millimetres >= 0, got {fwhm}"
            )));
        }
        let n = self.n_vertices();
        if let Some(c) = columns.iter().find(|c| c.len() != n) {
            return Err(CohortError::Setting(format!(
                "a column of {} values cannot be smoothed on the template's {n} vertices",
                c.len()
            )));
        }
        if fwhm == 0.0 {
            return Ok(());
        }
        let mut groups: std::collections::BTreeMap<Vec<bool>, Vec<usize>> = Default::default();
        for (j, c) in columns.iter().enumerate() {
            let live: Vec<bool> = (0..n).map(|i| self.cortex[i] && c[i].is_finite()).collect();
            groups.entry(live).or_default().push(j);
        }
        for (live, cols) in groups {
            let block: Vec<&[f64]> = cols.iter().map(|&j| columns[j].as_slice()).collect();
            let smoothed = smooth_heat(&self.surface, &live, &block, fwhm, steps.max(1))?;
            for (&j, s) in cols.iter().zip(smoothed) {
                columns[j] = s;
            }
        }
        Ok(())
    }
}

/// The heat-equation smoothing of [`Template::smooth`] of the columns `values` on `surface`
/// restricted to the vertices `live`; NaN elsewhere.
fn smooth_heat(
    surface: &TriMesh,
    live: &[bool],
    values: &[&[f64]],
    fwhm: f64,
    steps: usize,
) -> Result<Vec<Vec<f64>>, CohortError> {
    let n = surface.n_vertices();
    // The submesh of triangles with three live corners, on the live vertices.
    let mut index = vec![u32::MAX; n];
    let mut pts = Vec::new();
    for i in 0..n {
        if live[i] {
            index[i] = pts.len() as u32;
            pts.push(surface.vertices()[i]);
        }
    }
    let faces: Vec<[u32; 3]> = surface
        .faces()
        .iter()
        .filter(|f| f.iter().all(|&v| live[v as usize]))
        .map(|f| f.map(|v| index[v as usize]))
        .collect();
    let mut out = vec![vec![f64::NAN; n]; values.len()];
    if faces.is_empty() {
        return Ok(out);
    }
    let err = |e: &dyn std::fmt::Display| {
        CohortError::Setting(format!("smoothing on the template surface: {e}"))
    };
    let sub = TriMesh::new(pts, faces).map_err(|e| err(&e))?;
    let ops = spdeshape_fem::assemble_tri(&sub, &spdeshape_fem::FemParams::default())
        .map_err(|e| err(&e))?;
    let t = fwhm * fwhm / (16.0 * std::f64::consts::LN_2);
    let h = t / steps as f64;
    // (M + h K) u_{k+1} = M u_k. A live vertex in no live triangle has a zero row; it keeps
    // its value (a unit diagonal there).
    let m_diag: Vec<f64> = (0..sub.n_vertices())
        .map(|j| {
            let (cp, ri) = (ops.mass.symbolic().col_ptr(), ops.mass.symbolic().row_idx());
            (cp[j]..cp[j + 1])
                .filter(|&p| ri[p] == j)
                .map(|p| ops.mass.val()[p])
                .sum::<f64>()
        })
        .collect();
    let isolated: Vec<usize> = (0..m_diag.len()).filter(|&j| m_diag[j] == 0.0).collect();
    let mut a =
        spdeshape_sparse::combine(&ops.mass, &ops.stiffness, 1.0, h).map_err(|e| err(&e))?;
    if !isolated.is_empty() {
        let (cp, ri) = (
            a.symbolic().col_ptr().to_vec(),
            a.symbolic().row_idx().to_vec(),
        );
        let vals = a.val_mut();
        for &j in &isolated {
            for p in cp[j]..cp[j + 1] {
                if ri[p] == j {
                    vals[p] = 1.0;
                }
            }
        }
    }
    let f = spdeshape_sparse::Factorization::new(&a, faer::Par::Seq).map_err(|e| err(&e))?;
    let live_idx: Vec<usize> = (0..n).filter(|&i| live[i]).collect();
    let mut u =
        faer::Mat::<f64>::from_fn(live_idx.len(), values.len(), |r, c| values[c][live_idx[r]]);
    for _ in 0..steps {
        let mut rhs = &ops.mass * &u;
        for &j in &isolated {
            for c in 0..u.ncols() {
                rhs[(j, c)] = u[(j, c)];
            }
        }
        u = f.solve(rhs.as_ref());
    }
    for (c, o) in out.iter_mut().enumerate() {
        for (r, &i) in live_idx.iter().enumerate() {
            o[i] = u[(r, c)];
        }
    }
    Ok(out)
}
