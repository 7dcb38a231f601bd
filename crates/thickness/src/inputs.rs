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

use crate::closest::{side_faces_of_tets, Closest, Soup};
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

impl<'a> InputSurfaces<'a> {
    /// The vertex positions of a pial and a white surface.
    pub fn of(pial: &'a spdeshape_mesh::TriMesh, white: &'a spdeshape_mesh::TriMesh) -> Self {
        InputSurfaces {
            pial: pial.vertices(),
            white: white.vertices(),
        }
    }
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
        let inputs = self.checked_inputs(inputs, &missing)?;
        let mut per_mesh = vec![f64::NAN; self.mesh.n_vertices()];
        for &(v, x) in values {
            per_mesh[v as usize] = x;
        }
        // Per located vertex: its value on one side and whether it was interpolated.
        let side = |label: Label, at: &[Point]| -> Result<Vec<(f64, bool)>, ThicknessError> {
            let places = self.locate(label, at, &missing)?;
            Ok(places
                .par_iter()
                .map(|(c, t)| {
                    if let Locate::Trace(heat) = how {
                        let v = self.mesh.vertices();
                        let p = [0, 1, 2].map(|k| {
                            (0..3)
                                .map(|j| c.weights[j] * v[c.face[j] as usize][k])
                                .sum::<f64>()
                        });
                        if let Some(l) =
                            crate::trace::streamline_from_point(self, heat, *t as usize, &p, label)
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

    /// `inputs`, checked to be the mesh's input surfaces; an error naming the first of
    /// `missing` when they are needed and not given.
    fn checked_inputs<'i>(
        &self,
        inputs: Option<InputSurfaces<'i>>,
        missing: &[usize],
    ) -> Result<InputSurfaces<'i>, ThicknessError> {
        let Some(inputs) = inputs else {
            return Err(ThicknessError::Parameter(format!(
                "{} cortex vertices of the input surfaces (first: {}) have no vertex in the mesh (the decimation or the remeshing removed them); give the input pial and white surfaces so they are located on the mesh (`thickness --pial P --white W`; in Python `pial=` and `white=`), or write the mesh with its fields (.vtu) instead",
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
        Ok(inputs)
    }

    /// The places of the input vertices `which` (positions `at`) on the mesh's `label`
    /// boundary triangles: the closest point and the tet the triangle bounds.
    fn locate(
        &self,
        label: Label,
        at: &[Point],
        which: &[usize],
    ) -> Result<Vec<(Closest, u32)>, ThicknessError> {
        let (faces, tets) = side_faces_of_tets(self, label);
        let soup = Soup::new(self.mesh.vertices().to_vec(), faces)?;
        Ok(which
            .par_iter()
            .map(|&i| {
                let c = soup.closest(&at[i]);
                (c, tets[c.index as usize])
            })
            .collect())
    }

    /// For each input vertex of `which`, the mesh vertices and weights (summing to 1) that
    /// make its value from a per-mesh-vertex field, by the rule of
    /// [`GrayMatter::per_input_located`] with [`Locate::Interpolate`]: its copies, equally;
    /// a removed cortex vertex half from the corners of its place on the pial side and half
    /// from those on the white side; empty on the medial wall. For fields that every mesh
    /// vertex has (descriptors, eigenvectors), so no corner is left out.
    ///
    /// # Errors
    /// As [`GrayMatter::per_input_located`]; an index of `which` beyond the input vertices.
    pub fn input_weights(
        &self,
        which: &[usize],
        inputs: Option<InputSurfaces<'_>>,
    ) -> Result<Vec<Vec<(u32, f64)>>, ThicknessError> {
        if let Some(&bad) = which.iter().find(|&&i| i >= self.input_vertices) {
            return Err(ThicknessError::Parameter(format!(
                "input vertex {bad} is beyond the mesh's {} input vertices",
                self.input_vertices
            )));
        }
        let cortex = self.cortex();
        let mut copies: Vec<Vec<u32>> = vec![Vec::new(); self.input_vertices];
        for (v, &s) in self.source.iter().enumerate() {
            if s >= 0 && (s as usize) < copies.len() {
                copies[s as usize].push(v as u32);
            }
        }
        let missing: Vec<usize> = which
            .iter()
            .copied()
            .filter(|&i| cortex[i] && copies[i].is_empty())
            .collect();
        let mut placed: std::collections::HashMap<usize, Vec<(u32, f64)>> = Default::default();
        if !missing.is_empty() {
            let inputs = self.checked_inputs(inputs, &missing)?;
            let p = self.locate(Label::Pial, inputs.pial, &missing)?;
            let w = self.locate(Label::White, inputs.white, &missing)?;
            for (k, &i) in missing.iter().enumerate() {
                let mut ws = Vec::with_capacity(6);
                for (c, _) in [&p[k], &w[k]] {
                    for j in 0..3 {
                        if c.weights[j] > 0.0 {
                            ws.push((c.face[j], 0.5 * c.weights[j]));
                        }
                    }
                }
                placed.insert(i, ws);
            }
        }
        Ok(which
            .iter()
            .map(|&i| {
                if !cortex[i] {
                    Vec::new()
                } else if let Some(ws) = placed.get(&i) {
                    ws.clone()
                } else {
                    let k = copies[i].len() as f64;
                    copies[i].iter().map(|&v| (v, 1.0 / k)).collect()
                }
            })
            .collect())
    }
}
