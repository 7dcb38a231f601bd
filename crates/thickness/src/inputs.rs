//! A value at every cortex vertex of the input surfaces, whatever the decimation removed
//! (docs/math.md §2.5).
//!
//! A gray-matter mesh keeps a copy of each input vertex that survived decimation (point field
//! `source_vertex`). An input cortex vertex without a copy (removed by the decimation, the
//! remeshing or the cut) is *located*: its input pial position is projected on the mesh's
//! pial boundary triangles (the exact closest point). There, with [`Locate::Trace`], a
//! streamline is traced from that point to the white surface
//! ([`crate::trace::streamline_from_point`], a measurement at that place); with
//! [`Locate::Interpolate`] (and where the trace fails) the per-mesh-vertex values of the pial
//! starts are interpolated there barycentrically. The same on the white side from its input
//! white position; its value is the mean of the two, as for a kept vertex (the mean of its
//! pial and white starts). Medial-wall vertices are NaN.
use rayon::prelude::*;
use spdeshape_mesh::Point;

use crate::closest::{side_faces_of_tets, Soup};
use crate::{GrayMatter, HeatField, Label, ThicknessError};

/// How a located input vertex gets its value (module docs).
#[derive(Clone, Copy, Debug)]
pub enum Locate<'h> {
    /// Interpolate the values of the mesh vertices around its place.
    Interpolate,
    /// Trace a streamline of this heat field from its place (interpolation where it fails).
    Trace(&'h HeatField),
}

/// The input surfaces a gray-matter mesh was made from (`#input vertices` rows each).
#[derive(Clone, Copy, Debug)]
pub struct InputSurfaces<'a> {
    /// Pial positions.
    pub pial: &'a [Point],
    /// White positions.
    pub white: &'a [Point],
}

/// Values per input-surface vertex.
#[derive(Clone, Debug, PartialEq)]
pub struct PerInput {
    /// One value per input vertex; NaN on the medial wall (and where nothing could be
    /// measured).
    pub values: Vec<f64>,
    /// Cortex vertices without a copy in the mesh, given a value at their location on the
    /// mesh's surfaces.
    pub located: usize,
    /// Of the located starts (one per side and located vertex), those whose value was
    /// interpolated (with [`Locate::Trace`]: where the trace failed).
    pub interpolated: usize,
    /// Medial-wall (non-cortex) vertices.
    pub medial: usize,
}

impl GrayMatter<'_> {
    /// Whether each input vertex is cortex: the mesh's `spdeshape:input_cortex`, else
    /// whether the vertex has a copy in the mesh.
    pub fn cortex(&self) -> Vec<bool> {
        self.input_cortex.clone().unwrap_or_else(|| {
            let mut c = vec![false; self.input_vertices];
            for &s in &self.source {
                if s >= 0 && (s as usize) < c.len() {
                    c[s as usize] = true;
                }
            }
            c
        })
    }

    /// Cortex input vertices that have no copy in the mesh.
    pub fn missing_cortex(&self) -> Vec<usize> {
        let mut has = vec![false; self.input_vertices];
        for &s in &self.source {
            if s >= 0 && (s as usize) < has.len() {
                has[s as usize] = true;
            }
        }
        let cortex = self.cortex();
        (0..self.input_vertices)
            .filter(|&i| cortex[i] && !has[i])
            .collect()
    }

    /// One value per input vertex from per-mesh-vertex `values` (`(mesh vertex, value)`,
    /// as the pial and white starts give them): the mean over the vertex's copies, and for
    /// a cortex vertex without a copy the mean of the values traced from or interpolated at
    /// its location on the pial and the white side, as `how` says (module docs). NaN on the
    /// medial wall.
    ///
    /// # Errors
    /// [`ThicknessError::Parameter`] when cortex vertices have no copy and `inputs` is
    /// `None`, or the input surfaces have another vertex count than the mesh's inputs.
    pub fn per_input_located(
        &self,
        values: &[(u32, f64)],
        inputs: Option<InputSurfaces<'_>>,
        how: Locate<'_>,
    ) -> Result<PerInput, ThicknessError> {
        let cortex = self.cortex();
        let mut out = self.per_input(values);
        for (x, &c) in out.iter_mut().zip(&cortex) {
            if !c {
                *x = f64::NAN;
            }
        }
        let medial = cortex.iter().filter(|&&c| !c).count();
        let missing = self.missing_cortex();
        if missing.is_empty() {
            return Ok(PerInput {
                values: out,
                located: 0,
                interpolated: 0,
                medial,
            });
        }
        let Some(inputs) = inputs else {
            return Err(ThicknessError::Parameter(format!(
                "{} cortex vertices of the input surfaces (first: {}) have no vertex in the mesh (the decimation, the remeshing or the cut of the medial wall removed them); give the input pial and white surfaces so they are located on the mesh (`thickness --pial P --white W`; in Python `pial=` and `white=`), or write the mesh with its fields (.vtu) instead",
                missing.len(),
                missing[0]
            )));
        };
        for (name, s) in [("pial", inputs.pial), ("white", inputs.white)] {
            if s.len() != self.input_vertices {
                return Err(ThicknessError::Parameter(format!(
                    "the input {name} surface has {} vertices but the mesh was made from surfaces of {}; give the surfaces it was made from",
                    s.len(),
                    self.input_vertices
                )));
            }
        }
        let mut per_mesh = vec![f64::NAN; self.mesh.n_vertices()];
        for &(v, x) in values {
            per_mesh[v as usize] = x;
        }
        // Per located vertex: its value on one side and whether it was interpolated.
        let side = |label: Label, at: &[Point]| -> Result<Vec<(f64, bool)>, ThicknessError> {
            let (faces, tets) = side_faces_of_tets(self, label);
            let soup = Soup::new(self.mesh.vertices().to_vec(), faces)?;
            Ok(missing
                .par_iter()
                .map(|&i| {
                    let c = soup.closest(&at[i]);
                    if let Locate::Trace(heat) = how {
                        let v = self.mesh.vertices();
                        let p = [0, 1, 2].map(|k| {
                            (0..3)
                                .map(|j| c.weights[j] * v[c.face[j] as usize][k])
                                .sum::<f64>()
                        });
                        let t = tets[c.index as usize] as usize;
                        if let Some(l) =
                            crate::trace::streamline_from_point(self, heat, t, &p, label)
                        {
                            if l.is_finite() {
                                return (l, false);
                            }
                        }
                    }
                    // Corners without a value (a failed start) are left out of the weights.
                    let (mut s, mut w) = (0.0, 0.0);
                    for k in 0..3 {
                        let x = per_mesh[c.face[k] as usize];
                        if x.is_finite() {
                            s += c.weights[k] * x;
                            w += c.weights[k];
                        }
                    }
                    (if w > 0.0 { s / w } else { f64::NAN }, true)
                })
                .collect())
        };
        let p = side(Label::Pial, inputs.pial)?;
        let w = side(Label::White, inputs.white)?;
        let interpolated = p.iter().chain(&w).filter(|x| x.1).count();
        let p: Vec<f64> = p.into_iter().map(|x| x.0).collect();
        let w: Vec<f64> = w.into_iter().map(|x| x.0).collect();
        for (k, &i) in missing.iter().enumerate() {
            out[i] = match (p[k].is_finite(), w[k].is_finite()) {
                (true, true) => 0.5 * (p[k] + w[k]),
                (true, false) => p[k],
                (false, true) => w[k],
                (false, false) => f64::NAN,
            };
        }
        Ok(PerInput {
            values: out,
            located: missing.len(),
            interpolated,
            medial,
        })
    }
}
