//! Validated mesh types for spdeshape: [`TriMesh`] (triangle surfaces), [`TetMesh`]
//! (tetrahedral volumes) and [`PointCloud`], over `f64` coordinates, with named
//! per-vertex and per-element [`Fields`] that travel with the mesh through I/O.
//!
//! # Invariants checked at construction
//! Every constructor checks, and returns a [`MeshError`] naming the offending vertex or
//! element when it fails:
//! * every coordinate is finite;
//! * every element index is `< n_vertices` (and the vertex count fits in `u32`);
//! * no element repeats a vertex index.
//!
//! Degenerate elements (area or volume `<= rel * h^d`, `h` the element's longest edge,
//! `rel = Tolerances::degenerate_relative`) and inverted tetrahedra (negative signed volume)
//! are found and put in a [`BuildInfo`]. The [`Policy`] chosen by the caller decides what
//! happens to them: `Report` keeps them and lists them, `Strict` fails, `Repair` flips inverted
//! tets (swapping their last two indices) and lists each flip. Vertices are never dropped or
//! reordered.
//!
//! # Conventions
//! * A vertex is a row `[x, y, z]`; `vertices()` is `#V by 3`, `faces()` is `#F by 3`,
//!   `tets()` is `#T by 4`, all indices 0-based.
//! * Signed tet volume `V_t = det[x_b - x_a, x_c - x_a, x_d - x_a] / 6`; a tet is
//!   positively oriented when `V_t > 0`. Its outward faces are then
//!   `(b,c,d), (a,d,c), (a,b,d), (a,c,b)` ([`TET_FACES`]).
//! * A triangle `(a,b,c)` has normal `(x_b - x_a) x (x_c - x_a)` (counter-clockwise seen from
//!   the side the normal points to).
#![doc(html_no_source)]

mod error;
mod fields;
mod geometry;
mod points;
pub mod repair;
#[cfg(feature = "fixtures")]
pub mod shapes;
mod tet;
mod topology;
mod tri;

pub use error::MeshError;
pub use fields::{decode_ranges, encode_ranges, Field, FieldValues, Fields, Metadata};
pub use geometry::{bounding_box, BoundingBox};

/// Vector helpers on [`Point`]s.
pub mod vec3 {
    pub use crate::geometry::{
        closest_on_triangle, cross, dist, dot, norm, point_triangle, sub, triangle_area,
    };
}
pub use points::PointCloud;
pub use tet::{BoundaryComponent, BoundarySurface, TetMesh, TetTopology, TET_FACES};
pub use topology::{Adjacency, Components};
pub use tri::{TriMesh, TriTopology};

/// A point or vector in R^3.
pub type Point = [f64; 3];

/// What construction does with degenerate and inverted elements.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum Policy {
    /// Keep every element as given; list degenerate and inverted ones in [`BuildInfo`].
    #[default]
    Report,
    /// Fail with [`MeshError::Degenerate`] or [`MeshError::Inverted`] on the first one.
    Strict,
    /// Flip inverted tetrahedra (swap their last two indices) and list each flip in
    /// [`BuildInfo::flipped`]; degenerate elements cannot be repaired and are listed.
    Repair,
}

/// Named tolerances used by construction.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Tolerances {
    /// An element is degenerate when its area (volume) is at most
    /// `degenerate_relative * h^2` (`h^3`), `h` its longest edge. Default `1e-12`.
    /// A zero-length longest edge (all corners coincide) is always degenerate.
    pub degenerate_relative: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            degenerate_relative: 1e-12,
        }
    }
}

/// Options for checked construction.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct BuildOptions {
    /// What to do with degenerate and inverted elements.
    pub policy: Policy,
    /// Thresholds for "degenerate".
    pub tolerances: Tolerances,
}

impl BuildOptions {
    /// Options with the given policy and default tolerances.
    pub fn with_policy(policy: Policy) -> Self {
        BuildOptions {
            policy,
            tolerances: Tolerances::default(),
        }
    }
}

/// What construction found and did. Element indices are 0-based positions in the input.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BuildInfo {
    /// Elements with (near) zero area or volume, in increasing order.
    pub degenerate: Vec<usize>,
    /// Tetrahedra with negative signed volume as given (before any repair).
    pub inverted: Vec<usize>,
    /// Tetrahedra whose last two indices were swapped by [`Policy::Repair`].
    pub flipped: Vec<usize>,
}

impl BuildInfo {
    /// True when nothing was found.
    pub fn is_clean(&self) -> bool {
        self.degenerate.is_empty() && self.inverted.is_empty() && self.flipped.is_empty()
    }
}

/// Checks the vertex array: count fits `u32`, every coordinate finite.
pub(crate) fn check_vertices(vertices: &[Point]) -> Result<(), MeshError> {
    if vertices.len() > u32::MAX as usize {
        return Err(MeshError::TooManyVertices {
            count: vertices.len(),
        });
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for (i, v) in vertices.iter().enumerate() {
        if !(v[0].is_finite() && v[1].is_finite() && v[2].is_finite()) {
            return Err(MeshError::NonFinite {
                vertex: i,
                coords: *v,
            });
        }
        for a in 0..3 {
            if v[a].abs() > MAX_COORDINATE {
                return Err(MeshError::CoordinateOverflow {
                    vertex: i,
                    value: v[a],
                });
            }
            lo[a] = lo[a].min(v[a]);
            hi[a] = hi[a].max(v[a]);
        }
    }
    let extent = (0..3).map(|a| hi[a] - lo[a]).fold(0.0, f64::max);
    if extent > 0.0 && extent < MIN_EXTENT {
        return Err(MeshError::ExtentUnderflow { extent });
    }
    Ok(())
}

/// The largest coordinate magnitude a mesh may have: `1e70`, so that the fourth powers
/// of lengths that areas and volumes form (`|a × b|²`, cofactors of the tet Jacobian)
/// stay below `f64::MAX ≈ 1.8e308`.
pub const MAX_COORDINATE: f64 = 1e70;

/// The smallest nonzero extent (largest side of the bounding box) a mesh may have:
/// `1e-70`, so that those fourth powers stay above the smallest normal `f64`, `2.2e-308`.
/// A mesh of a single point (extent zero) is allowed.
pub const MIN_EXTENT: f64 = 1e-70;

/// Checks that an element's indices are in range and distinct.
pub(crate) fn check_element<const N: usize>(
    kind: &'static str,
    element: usize,
    idx: &[u32; N],
    n_vertices: usize,
) -> Result<(), MeshError> {
    for (corner, &i) in idx.iter().enumerate() {
        if i as usize >= n_vertices {
            return Err(MeshError::IndexOutOfRange {
                kind,
                element,
                corner,
                index: i as u64,
                n_vertices,
            });
        }
    }
    for a in 0..N {
        for b in a + 1..N {
            if idx[a] == idx[b] {
                return Err(MeshError::RepeatedIndex {
                    kind,
                    element,
                    indices: idx.to_vec(),
                });
            }
        }
    }
    Ok(())
}

/// A borrowed triangle or tet mesh: what the operators and the heat method work on.
#[derive(Copy, Clone, Debug)]
pub enum MeshRef<'a> {
    /// A surface.
    Tri(&'a TriMesh),
    /// A volume.
    Tet(&'a TetMesh),
}

impl MeshRef<'_> {
    /// The vertices, `#V by 3`.
    pub fn vertices(&self) -> &[Point] {
        match self {
            MeshRef::Tri(m) => m.vertices(),
            MeshRef::Tet(m) => m.vertices(),
        }
    }
    /// Intrinsic dimension: 2 for a surface, 3 for a volume.
    pub fn dim(&self) -> usize {
        match self {
            MeshRef::Tri(_) => 2,
            MeshRef::Tet(_) => 3,
        }
    }

    /// A fingerprint of the geometry: 64-bit FNV-1a over the kind, the vertex count, the
    /// coordinates' bits and the element indices, as 16 hex digits. Equal meshes give equal
    /// fingerprints; any moved vertex or changed element changes it (up to hash collisions).
    /// Fields and metadata do not enter. Used to tie stored results to the mesh they came
    /// from.
    pub fn fingerprint(&self) -> String {
        // FNV-1a by hand: a dozen lines, stable across versions and platforms (std's
        // hasher is not guaranteed to be), and no dependency for it.
        const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
        const PRIME: u64 = 0x0000_0100_0000_01b3;
        let mut h = OFFSET;
        let mut eat = |bytes: &[u8]| {
            for &b in bytes {
                h = (h ^ b as u64).wrapping_mul(PRIME);
            }
        };
        eat(&[self.dim() as u8]);
        eat(&(self.vertices().len() as u64).to_le_bytes());
        for p in self.vertices() {
            for x in p {
                eat(&x.to_bits().to_le_bytes());
            }
        }
        match self {
            MeshRef::Tri(m) => m
                .faces()
                .iter()
                .flatten()
                .for_each(|i| eat(&i.to_le_bytes())),
            MeshRef::Tet(m) => m
                .tets()
                .iter()
                .flatten()
                .for_each(|i| eat(&i.to_le_bytes())),
        }
        format!("{h:016x}")
    }
}

/// A borrowed triangle mesh, tet mesh or point cloud: what landmarks are selected on.
#[derive(Copy, Clone, Debug)]
pub enum ShapeRef<'a> {
    /// A surface.
    Tri(&'a TriMesh),
    /// A volume.
    Tet(&'a TetMesh),
    /// Points without elements.
    Points(&'a PointCloud),
}

impl<'a> ShapeRef<'a> {
    /// The vertices (points), `#V by 3`.
    pub fn vertices(&self) -> &'a [Point] {
        match self {
            ShapeRef::Tri(m) => m.vertices(),
            ShapeRef::Tet(m) => m.vertices(),
            ShapeRef::Points(p) => p.points(),
        }
    }
    /// The mesh, unless this is a point cloud.
    pub fn mesh(&self) -> Option<MeshRef<'a>> {
        match *self {
            ShapeRef::Tri(m) => Some(MeshRef::Tri(m)),
            ShapeRef::Tet(m) => Some(MeshRef::Tet(m)),
            ShapeRef::Points(_) => None,
        }
    }
}

#[cfg(test)]
mod ref_tests {
    use super::*;

    #[test]
    fn fingerprints_follow_the_geometry_only() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let a = TetMesh::new(v.clone(), vec![[0, 1, 2, 3]]).unwrap();
        let mut b = a.clone();
        b.point_fields_mut()
            .insert(Field::scalar("x", vec![1.0; 4]))
            .unwrap();
        assert_eq!(
            MeshRef::Tet(&a).fingerprint(),
            MeshRef::Tet(&b).fingerprint()
        );
        let mut w = v.clone();
        w[3][2] = 1.0 + f64::EPSILON;
        let c = TetMesh::new(w, vec![[0, 1, 2, 3]]).unwrap();
        assert_ne!(
            MeshRef::Tet(&a).fingerprint(),
            MeshRef::Tet(&c).fingerprint()
        );
        let t = TriMesh::new(v, vec![[0, 1, 2]]).unwrap();
        assert_eq!(MeshRef::Tri(&t).fingerprint().len(), 16);
        assert_ne!(
            MeshRef::Tri(&t).fingerprint(),
            MeshRef::Tet(&a).fingerprint()
        );
    }
}
