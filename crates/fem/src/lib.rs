//! P1 finite-element operators on triangle surfaces and tetrahedral volumes (docs/math.md §0-§1).
//!
//! # Conventions
//! * **Stiffness** `K` is symmetric positive semidefinite: `K_ij = ∫ ∇φ_i · ∇φ_j` for the P1
//!   hat functions, so off-diagonals are `<= 0` on well-shaped meshes, rows sum to zero
//!   (`K·1 = 0`) and the diagonal is positive. This is the sign of LaPy and
//!   robust-laplacians, and the opposite of libigl's `cotmatrix`.
//!   - triangle `(i, j, k)`: `K_ij = -½ cot γ_k`, `γ_k` the angle at `k`;
//!   - tetrahedron: `K_ij = -(1/6) ℓ_kl cot θ_kl`, `(k, l)` the edge opposite `(i, j)` and
//!     `θ_kl` the dihedral angle there; computed as `|V| ∇λ_i · ∇λ_j`, the same number.
//! * **Mass** `M` is symmetric positive definite ([`MassKind`]): consistent
//!   (`|V|/20 (1 + δ_ij)`, triangles `A/12 (1 + δ_ij)`), lumped (`|V|/4`, `A/3`), and the two
//!   thesis variants docs/math.md §1 describes, for tetrahedra only.
//! * The generalized eigenproblem is `K φ = λ M φ`; `Δ ≈ -M⁻¹K`.
//!
//! Matrices are `#V by #V` `faer::sparse::SparseColMat<usize, f64>` with both triangles
//! stored, sorted row indices, and the diagonal always present (also for vertices no
//! element uses, where it is zero).
//!
//! Degenerate elements (zero area or volume) contribute nothing; their count is reported in
//! [`FemInfo`], never hidden.
#![doc(html_no_source)]

mod assemble;

pub use assemble::{
    assemble, assemble_tet, assemble_tri, lumped_laplacian, restrict, row_sums, tet_gradients,
    tri_gradients, FemInfo, FemOperators, FemParams, MassKind, MeshRef,
};

/// Why operators could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FemError {
    /// A mass variant that exists only for tetrahedra was asked for a surface.
    #[error("the mass matrix {0} is defined for tetrahedral meshes only (docs/math.md §1); use consistent or lumped on surfaces")]
    TetOnlyMass(&'static str),
    /// A parameter out of range.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// The mesh has no elements.
    #[error("the mesh has no elements; operators need triangles or tetrahedra")]
    Empty,
    /// faer could not allocate or build the matrix.
    #[error("building the sparse matrix failed: {0}")]
    Sparse(String),
}
