//! What `spdeshape render` and `spdeshape view` draw: a mesh with the per-vertex fields of
//! another file added, its landmarks, a field by name, and a cut plane from its short form.
use std::path::Path;

use spdeshape_io::{Data, ReadOptions};
use spdeshape_mesh::Point;
use spdeshape_render::Plane;

use crate::PipelineError;

/// A mesh to draw, read and checked ([`Shown::read`]).
#[derive(Clone, Debug)]
pub struct Shown {
    /// The mesh (triangle or tet mesh) with the added fields.
    pub data: Data,
    /// Landmark vertices, in order.
    pub landmarks: Vec<usize>,
    /// The names of the added fields, in their file's order.
    pub extra: Vec<String>,
}

impl Shown {
    /// Reads `mesh` (a triangle or tet mesh), adds the per-vertex fields of `fields` (a
    /// field of the same name is replaced), and reads the landmark table `landmarks` (a
    /// `vertex` column, [`crate::read_selection`]).
    ///
    /// # Errors
    /// [`PipelineError::Input`] for a file that is not a triangle or tet mesh, a fields
    /// file without per-vertex fields or with another row count; read errors.
    pub fn read(
        mesh: &Path,
        fields: Option<&Path>,
        landmarks: Option<&Path>,
    ) -> Result<Shown, PipelineError> {
        let input = |path: &Path, message: String| PipelineError::Input {
            path: path.to_path_buf(),
            message,
        };
        let mut data = spdeshape_io::read(mesh, &ReadOptions::default())?.data;
        let n = match &data {
            Data::Tri(m) => m.n_vertices(),
            Data::Tet(m) => m.n_vertices(),
            other => {
                return Err(input(
                    mesh,
                    format!(
                        "pictures need a triangle or tetrahedral mesh, the file holds a {}",
                        other.kind_name()
                    ),
                ))
            }
        };
        let mut extra = Vec::new();
        if let Some(f) = fields {
            let file = spdeshape_io::read(f, &ReadOptions::default())?.data;
            let added = file.point_fields();
            if added.is_empty() {
                return Err(input(f, "holds no per-vertex field".into()));
            }
            if added.rows() != n {
                return Err(input(
                    f,
                    format!(
                        "its fields have {} rows but {} has {n} vertices; give fields of this mesh",
                        added.rows(),
                        mesh.display()
                    ),
                ));
            }
            let own = data
                .point_fields_mut()
                .ok_or_else(|| input(mesh, "the mesh holds no per-vertex fields".into()))?;
            for field in added.iter() {
                own.remove(&field.name);
                extra.push(field.name.clone());
                own.insert(field.clone())
                    .map_err(|e| input(f, format!("field {:?}: {e}", field.name)))?;
            }
        }
        let landmarks = match landmarks {
            Some(p) => crate::read_selection(p, n)?,
            None => Vec::new(),
        };
        Ok(Shown {
            data,
            landmarks,
            extra,
        })
    }

    /// The point field `name` as one value per vertex (a vector field's magnitude).
    /// `mesh` names the file in the error.
    ///
    /// # Errors
    /// [`PipelineError::Input`] naming the fields there are.
    pub fn scalar_field(&self, name: &str, mesh: &Path) -> Result<Vec<f64>, PipelineError> {
        let fields = self.data.point_fields();
        let f = fields.get(name).ok_or_else(|| {
            let names: Vec<&str> = fields.iter().map(|f| f.name.as_str()).collect();
            PipelineError::Input {
                path: mesh.to_path_buf(),
                message: format!(
                    "no point field {name:?}; the fields are: {}",
                    if names.is_empty() {
                        "none".to_string()
                    } else {
                        names.join(", ")
                    }
                ),
            }
        })?;
        Ok(spdeshape_render::scalar_values(f))
    }
}

/// `n` comma-separated finite numbers; `what` names the option in the error.
///
/// # Errors
/// [`PipelineError::Setting`] for another count or a value that is not a finite number.
pub fn numbers(s: &str, n: usize, what: &str) -> Result<Vec<f64>, PipelineError> {
    let v: Option<Vec<f64>> = s.split(',').map(|x| x.trim().parse::<f64>().ok()).collect();
    match v {
        Some(v) if v.len() == n && v.iter().all(|x| x.is_finite()) => Ok(v),
        _ => Err(PipelineError::Setting(format!(
            "{what} {s:?}: expected {n} comma-separated finite numbers"
        ))),
    }
}

/// The cut plane of `--cut AXIS=VALUE` (normal along the axis `x`, `y` or `z`; VALUE a
/// coordinate, or `P%` of the way across `vertices`' extent on that axis) or of
/// `--cut-plane PX,PY,PZ,NX,NY,NZ` (a point and a non-zero normal); `None` for neither.
///
/// # Errors
/// [`PipelineError::Setting`] naming the option and what is wrong.
pub fn cut_plane(
    cut: Option<&str>,
    plane: Option<&str>,
    vertices: &[Point],
) -> Result<Option<Plane>, PipelineError> {
    let bad = |m: String| Err(PipelineError::Setting(m));
    if let Some(p) = plane {
        let v = numbers(p, 6, "--cut-plane")?;
        if v[3..].iter().all(|&x| x == 0.0) {
            return bad(format!("--cut-plane {p:?}: the normal is zero"));
        }
        return Ok(Some(Plane {
            point: [v[0], v[1], v[2]],
            normal: [v[3], v[4], v[5]],
        }));
    }
    let Some(c) = cut else { return Ok(None) };
    let Some((axis, value)) = c.split_once('=') else {
        return bad(format!(
            "--cut {c:?}: write AXIS=VALUE, e.g. x=0.3 or z=50%"
        ));
    };
    let k = match axis.trim() {
        "x" => 0,
        "y" => 1,
        "z" => 2,
        other => return bad(format!("--cut {c:?}: the axis {other:?} is not x, y or z")),
    };
    let at = match value.trim().strip_suffix('%') {
        Some(pct) => {
            let Ok(f) = pct.trim().parse::<f64>() else {
                return bad(format!("--cut {c:?}: bad percentage"));
            };
            let lo = vertices.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
            let hi = vertices
                .iter()
                .map(|p| p[k])
                .fold(f64::NEG_INFINITY, f64::max);
            lo + f / 100.0 * (hi - lo)
        }
        None => match value.trim().parse::<f64>() {
            Ok(v) => v,
            Err(_) => return bad(format!("--cut {c:?}: bad value")),
        },
    };
    if !at.is_finite() {
        return bad(format!("--cut {c:?}: the value is not finite"));
    }
    let mut point = [0.0; 3];
    point[k] = at;
    let mut normal = [0.0; 3];
    normal[k] = 1.0;
    Ok(Some(Plane { point, normal }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cuts_by_coordinate_percentage_or_point_and_normal() {
        let v = [[0.0, 0.0, -1.0], [2.0, 4.0, 3.0]];
        let p = cut_plane(Some("z=50%"), None, &v).unwrap().unwrap();
        assert_eq!((p.point, p.normal), ([0.0, 0.0, 1.0], [0.0, 0.0, 1.0]));
        let p = cut_plane(Some("x=0.3"), None, &v).unwrap().unwrap();
        assert_eq!(p.point, [0.3, 0.0, 0.0]);
        let p = cut_plane(None, Some("1,2,3,0,1,0"), &v).unwrap().unwrap();
        assert_eq!((p.point, p.normal), ([1.0, 2.0, 3.0], [0.0, 1.0, 0.0]));
        assert!(cut_plane(None, None, &v).unwrap().is_none());
        for bad in ["w=1", "x", "x=a", "x=b%", "x=inf"] {
            assert!(cut_plane(Some(bad), None, &v).is_err(), "{bad}");
        }
        assert!(cut_plane(None, Some("0,0,0,0,0,0"), &v).is_err());
        assert!(numbers("1,2", 3, "--range").is_err());
    }
}
