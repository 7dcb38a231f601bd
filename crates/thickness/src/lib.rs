//! Cortical thickness and the tetrahedral heat-flow signature (thesis §4.1.1, §4.1.3;
//! docs/math.md §2, §3).
//!
//! * [`GrayMatter`]: a tet mesh whose boundary vertices are labelled pial (1) or white (2),
//!   as `spdeshape gm-mesh` writes it (point field `source_surface`).
//! * [`heat_field`]: the steady heat `K_II h_I = −K_IP·1` (pial 1, white 0, the medial band
//!   free), per-tet gradients and the flux `−∇h`.
//! * [`trace`]: thickness from heat-flow trajectories, by streamline (RK4 on the
//!   interpolated direction field, the default) or by the thesis's edge walk; each keeps the
//!   end point on the other surface.
//! * [`eulerian`]: Yezzi and Prince's Eulerian thickness `L0 + L1` by upwind sweeps on
//!   the same heat field.
//! * [`closest`]: the FreeSurfer-style baseline (mean closest-point distance between the
//!   surfaces).
//! * [`thfs`]: the single tHFS and its vector form (the grouped tHFS and SCC are in
//!   `spdeshape-learn`).

pub mod closest;
mod domain;
mod error;
pub mod eulerian;
mod heat;
mod inputs;
pub mod thfs;
pub mod trace;

pub use domain::{GrayMatter, Label};
pub use error::ThicknessError;
pub use heat::{heat_field, heat_field_with, HeatField};
pub use inputs::{InputSurfaces, Locate, PerInput};
