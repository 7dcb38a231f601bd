/// Why a gray-matter mesh could not be made. Each variant names the surface, vertex or face
/// at fault and says what to do about it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeshgenError {
    /// The two surfaces do not correspond vertex by vertex.
    #[error("pial and white do not correspond: {0}; give the pial and white surface of the same subject and hemisphere")]
    Mismatch(String),
    /// A surface is not a closed, consistently oriented manifold.
    #[error("{surface} surface: {problem}; repair it first (for example with FreeSurfer's mris_fix_topology or meshfix)")]
    NotClosed {
        /// "pial" or "white".
        surface: &'static str,
        /// What is wrong, with the first element at fault.
        problem: String,
    },
    /// The cortex mask does not fit the surfaces or leaves nothing.
    #[error("cortex mask: {0}")]
    Mask(String),
    /// Defects remained after every repair round.
    #[error("{remaining} intersecting face pairs remain after {rounds} repair rounds ({steps}; first at {first}); raise --rounds, --escalate or --remesh, or fix the surfaces before meshing")]
    Unrepaired {
        /// Intersecting face pairs left.
        remaining: usize,
        /// Rounds run.
        rounds: usize,
        /// The rounds by step ([`crate::repair::summary`]).
        steps: String,
        /// Where the first remaining defect is.
        first: String,
    },
    /// A parameter is out of range.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// The tetrahedralizer failed or its output breaks an invariant.
    #[error("tetrahedralization: {0}")]
    Tetrahedralize(String),
    /// Building a mesh type failed.
    #[error(transparent)]
    Mesh(#[from] spdeshape_mesh::MeshError),
}
