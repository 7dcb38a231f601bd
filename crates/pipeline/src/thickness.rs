//! Cortical thickness of a gray-matter tet mesh by any of the four estimators, in one call
//! shared by `spdeshape thickness` and the Python package (docs/math.md §2).
use spdeshape_thickness::closest::closest_point;
use spdeshape_thickness::eulerian::eulerian;
use spdeshape_thickness::trace::{trace_all, Method, Outcome, Score, Trajectory};
use spdeshape_thickness::{GrayMatter, HeatField, InputSurfaces, Label, Locate, PerInput};

use spdeshape_mesh::{Field, Fields};

use crate::PipelineError;

/// How thickness is measured.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ThicknessMethod {
    /// RK4 streamlines of the heat gradient, falling back to the edge walk (drop score).
    Streamline,
    /// The thesis's edge walk with the given score.
    EdgeWalk(Score),
    /// The FreeSurfer-style closest-point baseline (no heat field needed, no trajectories).
    ClosestPoint,
    /// Yezzi and Prince's Eulerian lengths `L0 + L1` on the heat field (no tracing).
    Eulerian,
}

impl ThicknessMethod {
    /// The name used in field names, settings and messages: `streamline`, `edge-walk`,
    /// `closest-point`, `eulerian`.
    pub fn name(&self) -> &'static str {
        match self {
            ThicknessMethod::Streamline => "streamline",
            ThicknessMethod::EdgeWalk(_) => "edge-walk",
            ThicknessMethod::ClosestPoint => "closest-point",
            ThicknessMethod::Eulerian => "eulerian",
        }
    }

    /// The trajectory method, `None` for the two estimators that trace nothing.
    pub fn trajectory(&self) -> Option<Method> {
        match *self {
            ThicknessMethod::Streamline => Some(Method::Streamline),
            ThicknessMethod::EdgeWalk(s) => Some(Method::EdgeWalk(s)),
            ThicknessMethod::ClosestPoint | ThicknessMethod::Eulerian => None,
        }
    }
}

/// The four estimators by name ([`ThicknessMethod`] without the edge walk's score).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum ThicknessEstimator {
    /// RK4 streamlines of the heat gradient (falls back to the edge walk).
    #[default]
    Streamline,
    /// The thesis's edge walk.
    EdgeWalk,
    /// The FreeSurfer-style closest-point baseline.
    ClosestPoint,
    /// Yezzi and Prince's Eulerian lengths `L0 + L1` on the same heat field (no tracing).
    Eulerian,
}

spdeshape_names::named!(ThicknessEstimator, "thickness method" {
    ThicknessEstimator::Streamline => "streamline": "RK4 streamlines of the heat gradient (falls back to the edge walk)",
    ThicknessEstimator::EdgeWalk => "edge-walk": "The thesis's edge walk",
    ThicknessEstimator::ClosestPoint => "closest-point": "The FreeSurfer-style closest-point baseline",
    ThicknessEstimator::Eulerian => "eulerian": "Yezzi and Prince's Eulerian lengths L0 + L1 on the same heat field (no tracing)",
});

impl ThicknessMethod {
    /// The method of an estimator, the edge walk with `score`.
    pub fn new(estimator: ThicknessEstimator, score: Score) -> Self {
        match estimator {
            ThicknessEstimator::Streamline => ThicknessMethod::Streamline,
            ThicknessEstimator::EdgeWalk => ThicknessMethod::EdgeWalk(score),
            ThicknessEstimator::ClosestPoint => ThicknessMethod::ClosestPoint,
            ThicknessEstimator::Eulerian => ThicknessMethod::Eulerian,
        }
    }
}

/// Thickness at the boundary vertices of the chosen sides.
#[derive(Clone, Debug, Default)]
pub struct Thickness {
    /// `(mesh vertex, thickness)`, uncapped, in the order of the sides asked for.
    pub values: Vec<(u32, f64)>,
    /// `(mesh vertex, end point)` of each trajectory (empty for the untraced estimators).
    pub ends: Vec<(u32, [f64; 3])>,
    /// `(mesh vertex, outcome)` of each trajectory (empty for the untraced estimators).
    pub outcomes: Vec<(u32, Outcome)>,
    /// Values by the fallback method (trajectories) or the fallback sweep (Eulerian).
    pub fallback: usize,
    /// Values that could not be measured (non-finite or failed trajectories).
    pub failed: usize,
}

/// The surfaces trajectories start from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Sides {
    /// Pial and white (each input vertex the mean of its two starts).
    #[default]
    Both,
    /// Pial only.
    Pial,
    /// White only.
    White,
}

spdeshape_names::named!(Sides, "starting side" {
    Sides::Both => "both": "Pial and white",
    Sides::Pial => "pial": "Pial only",
    Sides::White => "white": "White only",
});

impl Sides {
    /// The labels of the starting surfaces, pial first.
    pub fn labels(self) -> Vec<Label> {
        match self {
            Sides::Both => vec![Label::Pial, Label::White],
            Sides::Pial => vec![Label::Pial],
            Sides::White => vec![Label::White],
        }
    }
}

/// Thickness of `gm` by `method` from the vertices of each side in `from` (pial starts
/// descend to white, white starts ascend to pial). `heat` is the Dirichlet heat field of
/// `gm` (unused by the closest-point baseline).
///
/// # Errors
/// [`PipelineError::Thickness`] when a side has no boundary triangle (closest point).
pub fn thickness(
    gm: &GrayMatter<'_>,
    heat: &HeatField,
    method: ThicknessMethod,
    from: &[Label],
) -> Result<Thickness, PipelineError> {
    let mut out = Thickness::default();
    if let Some(m) = method.trajectory() {
        let traced: Vec<Trajectory> = from
            .iter()
            .flat_map(|&side| trace_all(gm, heat, side, m))
            .collect();
        return Ok(Thickness::of_trajectories(&traced));
    } else if method == ThicknessMethod::Eulerian {
        let e = eulerian(gm, heat);
        for &side in from {
            out.values.extend(e.of_side(gm, side));
        }
        out.fallback = e.fallbacks;
    } else {
        // Uncapped here: FreeSurfer caps the mean of both directions (`per_input_vertex`).
        for &side in from {
            out.values.extend(closest_point(gm, side, f64::INFINITY)?);
        }
    }
    if out.outcomes.is_empty() {
        out.failed = out.values.iter().filter(|v| !v.1.is_finite()).count();
    }
    Ok(out)
}

impl Thickness {
    /// The thickness of traced trajectories, in their order: each one's length, end point
    /// and outcome, and the counts of fallbacks and failures.
    pub fn of_trajectories<'a>(traced: impl IntoIterator<Item = &'a Trajectory>) -> Thickness {
        let mut out = Thickness::default();
        for t in traced {
            match t.outcome {
                Outcome::Fallback => out.fallback += 1,
                Outcome::Failed => out.failed += 1,
                Outcome::Ok => {}
            }
            out.values.push((t.start, t.length));
            out.ends.push((t.start, t.end));
            out.outcomes.push((t.start, t.outcome));
        }
        out
    }

    /// `mesh` with the thickness as point fields: `heat`, `thickness` (one value per mesh
    /// vertex, [`Thickness::per_mesh_vertex`]) and, for the traced methods,
    /// `trajectory_end` (3 per vertex) and `trajectory_outcome`
    /// ([`Outcome::code`]; NaN where nothing started); with `cells`, also the cell fields
    /// `heat_gradient` and `heat_flux` (3 per tet). The one assembly of `spdeshape thickness`
    /// and the subject pipeline.
    ///
    /// # Errors
    /// [`PipelineError::Mesh`] when a field does not fit the mesh.
    pub fn mesh_with_fields(
        &self,
        mesh: &spdeshape_mesh::TetMesh,
        heat: &HeatField,
        method: ThicknessMethod,
        cap: f64,
        cells: bool,
    ) -> Result<spdeshape_mesh::TetMesh, PipelineError> {
        use spdeshape_mesh::Field;
        let mut m = mesh.clone();
        let n = m.n_vertices();
        // The mesh field is one direction per vertex; the cap applies to it as such.
        let t = self.per_mesh_vertex(n, method, cap);
        let pf = m.point_fields_mut();
        pf.insert(Field::scalar("heat", heat.h.clone()))?;
        pf.insert(Field::scalar("thickness", t))?;
        if !self.ends.is_empty() {
            let mut e = vec![f64::NAN; 3 * n];
            for &(v, p) in &self.ends {
                e[3 * v as usize..3 * v as usize + 3].copy_from_slice(&p);
            }
            pf.insert(Field::vector("trajectory_end", 3, e))?;
            let mut o = vec![f64::NAN; n];
            for &(v, oc) in &self.outcomes {
                o[v as usize] = oc.code();
            }
            pf.insert(Field::scalar("trajectory_outcome", o))?;
        }
        if cells {
            let cf = m.cell_fields_mut();
            cf.insert(Field::vector(
                "heat_gradient",
                3,
                heat.tet_gradient.iter().flatten().copied().collect(),
            ))?;
            cf.insert(Field::vector(
                "heat_flux",
                3,
                heat.flux().iter().flatten().copied().collect(),
            ))?;
        }
        Ok(m)
    }

    /// One value per mesh vertex (`n` of them), NaN where nothing was measured; the
    /// closest-point distances capped at `cap` one direction at a time.
    pub fn per_mesh_vertex(&self, n: usize, method: ThicknessMethod, cap: f64) -> Vec<f64> {
        let mut t = vec![f64::NAN; n];
        for &(v, x) in &self.values {
            t[v as usize] = if method == ThicknessMethod::ClosestPoint {
                x.min(cap)
            } else {
                x
            };
        }
        t
    }

    /// One value per vertex of the input surfaces (`gm.input_vertices` of them): the mean of
    /// the pial and white starts of each input vertex, a cortex vertex that the decimation
    /// removed located on the mesh's surfaces from its `inputs` positions and interpolated
    /// there ([`GrayMatter::per_input_located`] with [`Locate::Interpolate`], docs/math.md
    /// §2.5);
    /// for the closest-point baseline the mean capped at `cap` (FreeSurfer's rule). NaN on
    /// the medial wall.
    ///
    /// # Errors
    /// [`PipelineError::Thickness`] when cortex vertices have no copy in the mesh and no
    /// input surfaces are given, or those have another vertex count.
    pub fn per_input_vertex(
        &self,
        gm: &GrayMatter<'_>,
        method: ThicknessMethod,
        cap: f64,
        inputs: Option<InputSurfaces<'_>>,
    ) -> Result<PerInput, PipelineError> {
        let mut p = gm.per_input_located(&self.values, inputs, Locate::Interpolate)?;
        if method == ThicknessMethod::ClosestPoint {
            p.values
                .iter_mut()
                .filter(|x| !x.is_nan())
                .for_each(|x| *x = x.min(cap));
        }
        Ok(p)
    }

    /// The per-input-vertex thickness file ([`Thickness::per_input_vertex`]) with what its
    /// JSON sidecar records: `thickness`, and with `outcomes` (for formats that hold more
    /// than one array) `thickness_outcome`, the largest [`Outcome::code`] of each input
    /// vertex's starts (0 the requested method, 1 a fallback, 2 a failure; NaN where
    /// nothing was traced). `from` is recorded as given.
    ///
    /// # Errors
    /// As [`Thickness::per_input_vertex`].
    pub fn per_input_file(
        &self,
        gm: &GrayMatter<'_>,
        method: ThicknessMethod,
        cap: f64,
        from: Sides,
        inputs: Option<InputSurfaces<'_>>,
        outcomes: bool,
    ) -> Result<PerInputFile, PipelineError> {
        let per_input = self.per_input_vertex(gm, method, cap, inputs)?;
        let (located, medial) = (per_input.located, per_input.medial);
        let per = per_input.values;
        let mut fields = Fields::new(per.len(), true);
        fields.insert(Field::scalar("thickness", per))?;
        if outcomes && !self.outcomes.is_empty() {
            let mut oc = vec![f64::NAN; gm.input_vertices];
            for &(v, o) in &self.outcomes {
                let s = gm.source[v as usize];
                if s >= 0 && (s as usize) < oc.len() {
                    let c = &mut oc[s as usize];
                    *c = if c.is_nan() {
                        o.code()
                    } else {
                        c.max(o.code())
                    };
                }
            }
            fields.insert(Field::scalar("thickness_outcome", oc))?;
        }
        let mut settings = vec![
            ("method", method.name().to_string()),
            ("from", format!("{from:?}")),
            (
                "per_input_vertex",
                "mean of the pial and white starts; input vertices without a mesh vertex located on the mesh's surfaces and interpolated there (docs/math.md §2.5)".to_string(),
            ),
            ("located", located.to_string()),
            ("medial_wall", "NaN".to_string()),
            ("medial_wall_vertices", medial.to_string()),
        ];
        match method {
            ThicknessMethod::EdgeWalk(score) => settings.push(("score", format!("{score:?}"))),
            ThicknessMethod::Streamline => {
                settings.push(("fallback", "edge-walk (drop)".into()));
                settings.push(("fallbacks", self.fallback.to_string()));
            }
            ThicknessMethod::ClosestPoint => settings.push(("cap", cap.to_string())),
            ThicknessMethod::Eulerian => settings.push(("fallbacks", self.fallback.to_string())),
        }
        settings.push(("failed", self.failed.to_string()));
        Ok(PerInputFile { fields, settings })
    }
}

/// A per-input-vertex thickness file ([`Thickness::per_input_file`]).
#[derive(Clone, Debug)]
pub struct PerInputFile {
    /// `thickness` (and `thickness_outcome`), one value per input vertex.
    pub fields: Fields,
    /// What the sidecar records ([`crate::sidecar::write`]).
    pub settings: Vec<(&'static str, String)>,
}
