use crate::Point;

/// Why a mesh could not be built. Each variant names the vertex or element at fault and
/// says how to fix the input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeshError {
    /// More vertices than a `u32` index can address.
    #[error("{count} vertices is more than the 4294967295 a mesh can index; split the mesh")]
    TooManyVertices {
        /// Number of vertices given.
        count: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error(
        "vertex {vertex} has a non-finite coordinate ({}, {}, {}); fix or remove it in the source",
        coords[0], coords[1], coords[2]
    )]
    NonFinite {
        /// 0-based vertex index.
        vertex: usize,
        /// Its coordinates as read.
        coords: Point,
    },
    /// A coordinate so large that the fourth powers of lengths (squared areas, the
    /// volumes' cofactors) overflow `f64`; see [`crate::MAX_COORDINATE`].
    #[error(
        "vertex {vertex} has the coordinate {value:e}, beyond ±{:e}: the squared areas and volumes computed from it would overflow double precision; rescale the mesh (for instance to millimetres)",
        crate::MAX_COORDINATE
    )]
    CoordinateOverflow {
        /// 0-based vertex index.
        vertex: usize,
        /// The coordinate.
        value: f64,
    },
    /// A mesh so small that the fourth powers of its lengths underflow `f64`; see
    /// [`crate::MIN_EXTENT`].
    #[error(
        "the mesh spans only {extent:e} (the largest side of its bounding box), below {:e}: the squared areas and volumes of its elements would underflow double precision; rescale the mesh (for instance to millimetres)",
        crate::MIN_EXTENT
    )]
    ExtentUnderflow {
        /// The largest side of the bounding box.
        extent: f64,
    },
    /// A repair could not be carried out (bad tolerance, index failure).
    #[error("repair: {0}")]
    Repair(String),
    /// An element refers to a vertex that does not exist.
    #[error(
        "{kind} {element} corner {corner} refers to vertex {index}, but there are only \
         {n_vertices} vertices (0-based); check the index base and the vertex count"
    )]
    IndexOutOfRange {
        /// "triangle" or "tetrahedron".
        kind: &'static str,
        /// 0-based element index.
        element: usize,
        /// Which corner of the element.
        corner: usize,
        /// The bad index.
        index: u64,
        /// Number of vertices.
        n_vertices: usize,
    },
    /// An element uses the same vertex twice.
    #[error(
        "{kind} {element} uses a vertex twice ({indices:?}); remove the element or fix its indices"
    )]
    RepeatedIndex {
        /// "triangle" or "tetrahedron".
        kind: &'static str,
        /// 0-based element index.
        element: usize,
        /// Its indices.
        indices: Vec<u32>,
    },
    /// A degenerate element under [`crate::Policy::Strict`].
    #[error(
        "{kind} {element} is degenerate (measure {measure:e}); remove it, or build with \
         Policy::Report to keep it"
    )]
    Degenerate {
        /// "triangle" or "tetrahedron".
        kind: &'static str,
        /// 0-based element index.
        element: usize,
        /// Its area or absolute volume.
        measure: f64,
    },
    /// An inverted tetrahedron under [`crate::Policy::Strict`].
    #[error(
        "tetrahedron {element} is inverted (signed volume {volume:e}); swap two of its indices, \
         or build with Policy::Repair to flip it"
    )]
    Inverted {
        /// 0-based tet index.
        element: usize,
        /// Its signed volume.
        volume: f64,
    },
    /// A field does not have one row per vertex (element).
    #[error("field \"{name}\" has {got} rows but the mesh has {expected} {per}; give one row per {per_one}")]
    FieldLength {
        /// Field name.
        name: String,
        /// Rows expected.
        expected: usize,
        /// Rows given.
        got: usize,
        /// "vertices" or "elements".
        per: &'static str,
        /// "vertex" or "element".
        per_one: &'static str,
    },
    /// A vector field whose data length is not a multiple of its dimension, or dimension 0.
    #[error("field \"{name}\" has {len} values, not a multiple of its dimension {dim}")]
    FieldShape {
        /// Field name.
        name: String,
        /// Number of values.
        len: usize,
        /// Declared dimension.
        dim: usize,
    },
}
