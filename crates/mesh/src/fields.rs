use std::collections::BTreeMap;

use crate::MeshError;

/// Free-form key/value metadata that travels with a mesh (for example the FreeSurfer
/// volume-geometry footer under keys `freesurfer:*`, or GIFTI `MetaData` entries under
/// `gifti:*`). Keys are kept sorted.
pub type Metadata = BTreeMap<String, String>;

/// The values of one field: one row per vertex (or element).
#[derive(Clone, Debug, PartialEq)]
pub enum FieldValues {
    /// One number per row.
    Scalar(Vec<f64>),
    /// `dim` numbers per row, row-major (`#rows by dim`).
    Vector {
        /// Components per row (>= 1).
        dim: usize,
        /// `rows * dim` values, row-major.
        data: Vec<f64>,
    },
}

impl FieldValues {
    /// Number of rows.
    pub fn rows(&self) -> usize {
        match self {
            FieldValues::Scalar(v) => v.len(),
            FieldValues::Vector { dim, data } => data.len().checked_div(*dim).unwrap_or(0),
        }
    }
    /// Components per row (1 for a scalar).
    pub fn dim(&self) -> usize {
        match self {
            FieldValues::Scalar(_) => 1,
            FieldValues::Vector { dim, .. } => *dim,
        }
    }
    /// All values, row-major.
    pub fn as_slice(&self) -> &[f64] {
        match self {
            FieldValues::Scalar(v) => v,
            FieldValues::Vector { data, .. } => data,
        }
    }
}

/// A named field. `integer` records that the values came from (or are meant for) an
/// integer type, so writers that can store integers do.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    /// Name, unique within its [`Fields`].
    pub name: String,
    /// The values.
    pub values: FieldValues,
    /// Values are integers (labels, ids, counts).
    pub integer: bool,
}

impl Field {
    /// A floating-point scalar field.
    pub fn scalar(name: impl Into<String>, values: Vec<f64>) -> Self {
        Field {
            name: name.into(),
            values: FieldValues::Scalar(values),
            integer: false,
        }
    }
    /// A floating-point vector field of `dim` components per row (row-major data).
    pub fn vector(name: impl Into<String>, dim: usize, data: Vec<f64>) -> Self {
        Field {
            name: name.into(),
            values: FieldValues::Vector { dim, data },
            integer: false,
        }
    }
    /// Marks the field as integer-valued.
    pub fn integer(mut self) -> Self {
        self.integer = true;
        self
    }
}

/// An ordered set of named fields, all with the same number of rows (the number of
/// vertices, or of elements, of the mesh that owns them).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Fields {
    rows: usize,
    items: Vec<Field>,
    per_vertex: bool,
}

impl Fields {
    /// An empty set for `rows` vertices (`per_vertex = true`) or elements.
    pub fn new(rows: usize, per_vertex: bool) -> Self {
        Fields {
            rows,
            items: Vec::new(),
            per_vertex,
        }
    }
    /// Rows every field must have.
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Number of fields.
    pub fn len(&self) -> usize {
        self.items.len()
    }
    /// No fields.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
    /// Fields in insertion order.
    pub fn iter(&self) -> std::slice::Iter<'_, Field> {
        self.items.iter()
    }
    /// The field with this name.
    pub fn get(&self, name: &str) -> Option<&Field> {
        self.items.iter().find(|f| f.name == name)
    }
    /// Removes and returns the field with this name.
    pub fn remove(&mut self, name: &str) -> Option<Field> {
        let pos = self.items.iter().position(|f| f.name == name)?;
        Some(self.items.remove(pos))
    }
    /// Inserts a field, replacing one with the same name (in place, keeping order).
    ///
    /// # Errors
    /// [`MeshError::FieldShape`] for a zero dimension or a data length that is not a multiple
    /// of it; [`MeshError::FieldLength`] when the row count differs from [`Fields::rows`].
    pub fn insert(&mut self, field: Field) -> Result<(), MeshError> {
        if let FieldValues::Vector { dim, data } = &field.values {
            if *dim == 0 || data.len() % dim != 0 {
                return Err(MeshError::FieldShape {
                    name: field.name.clone(),
                    len: data.len(),
                    dim: *dim,
                });
            }
        }
        if field.values.rows() != self.rows {
            let (per, per_one) = if self.per_vertex {
                ("vertices", "vertex")
            } else {
                ("elements", "element")
            };
            return Err(MeshError::FieldLength {
                name: field.name.clone(),
                expected: self.rows,
                got: field.values.rows(),
                per,
                per_one,
            });
        }
        match self.items.iter_mut().find(|f| f.name == field.name) {
            Some(slot) => *slot = field,
            None => self.items.push(field),
        }
        Ok(())
    }
}

impl<'a> IntoIterator for &'a Fields {
    type Item = &'a Field;
    type IntoIter = std::slice::Iter<'a, Field>;
    fn into_iter(self) -> Self::IntoIter {
        self.items.iter()
    }
}

/// A vertex set as the text of a metadata value: ascending, comma-separated ranges
/// `a-b` (inclusive) or single indices, e.g. `0-1023,1100,1102-2000`; empty for none.
/// Used for per-input-vertex masks that a mesh carries in its metadata (the gray-matter
/// mesh's `spdeshape:input_cortex`).
pub fn encode_ranges(set: &[bool]) -> String {
    let mut out = Vec::new();
    let mut i = 0;
    while i < set.len() {
        if !set[i] {
            i += 1;
            continue;
        }
        let a = i;
        while i + 1 < set.len() && set[i + 1] {
            i += 1;
        }
        out.push(if a == i {
            a.to_string()
        } else {
            format!("{a}-{i}")
        });
        i += 1;
    }
    out.join(",")
}

/// The inverse of [`encode_ranges`] for a set of `n` vertices.
///
/// # Errors
/// A piece that is not an index or a range, or an index `>= n`, as a message naming it.
pub fn decode_ranges(text: &str, n: usize) -> Result<Vec<bool>, String> {
    let mut set = vec![false; n];
    for piece in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let (a, b) = match piece.split_once('-') {
            Some((a, b)) => (a.trim().parse::<usize>(), b.trim().parse::<usize>()),
            None => (piece.parse::<usize>(), piece.parse::<usize>()),
        };
        let (Ok(a), Ok(b)) = (a, b) else {
            return Err(format!("{piece:?} is not an index or a range a-b"));
        };
        if a > b || b >= n {
            return Err(format!("range {piece} is empty or outside 0..{n}"));
        }
        set[a..=b].iter_mut().for_each(|x| *x = true);
    }
    Ok(set)
}

#[cfg(test)]
mod range_tests {
    use super::*;

    #[test]
    fn ranges_round_trip_and_refuse_what_is_outside() {
        let set = [true, true, false, true, false, false, true, true, true];
        let t = encode_ranges(&set);
        assert_eq!(t, "0-1,3,6-8");
        assert_eq!(decode_ranges(&t, 9).unwrap(), set);
        assert_eq!(encode_ranges(&[false; 4]), "");
        assert_eq!(decode_ranges("", 4).unwrap(), [false; 4]);
        assert!(decode_ranges("3-9", 9).unwrap_err().contains("outside"));
        assert!(decode_ranges("a", 9).unwrap_err().contains("not an index"));
    }
}
