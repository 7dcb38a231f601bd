use crate::geometry::{bounding_box, BoundingBox};
use crate::{check_vertices, Fields, MeshError, Metadata, Point};

/// A point cloud: `#V by 3` coordinates with per-point fields (normals, colours, ...).
#[derive(Clone, Debug, PartialEq)]
pub struct PointCloud {
    points: Vec<Point>,
    point_fields: Fields,
    /// Free-form metadata.
    pub metadata: Metadata,
}

impl PointCloud {
    /// Builds a point cloud.
    ///
    /// # Errors
    /// [`MeshError::NonFinite`] names the first point with a NaN or infinite coordinate.
    pub fn new(points: Vec<Point>) -> Result<Self, MeshError> {
        check_vertices(&points)?;
        let n = points.len();
        Ok(PointCloud {
            points,
            point_fields: Fields::new(n, true),
            metadata: Metadata::new(),
        })
    }
    /// Coordinates, `#V by 3`.
    pub fn points(&self) -> &[Point] {
        &self.points
    }
    /// Number of points.
    pub fn n_points(&self) -> usize {
        self.points.len()
    }
    /// Per-point fields.
    pub fn point_fields(&self) -> &Fields {
        &self.point_fields
    }
    /// Per-point fields, mutable.
    pub fn point_fields_mut(&mut self) -> &mut Fields {
        &mut self.point_fields
    }
    /// Bounding box.
    pub fn bounding_box(&self) -> Option<BoundingBox> {
        bounding_box(&self.points)
    }
}
