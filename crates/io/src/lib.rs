//! Readers and writers for the mesh, point-cloud and per-vertex field formats spdeshape
//! accepts. The format is chosen from the file name (see [`Format::from_path`]) or given
//! explicitly; files with an unknown extension are sniffed by their first bytes.
//!
//! | format | read | write | holds |
//! |---|---|---|---|
//! | OFF | yes | yes | triangles (polygons fan-split on read), points |
//! | OBJ | yes | yes | triangles (polygons fan-split), points |
//! | PLY ascii / binary LE / BE | yes | yes | triangles, points, per-vertex and per-face scalars |
//! | STL ascii / binary | yes | yes | triangles (one vertex per corner, or welded on request) |
//! | VTK legacy | yes | yes (ascii) | triangles, tets (quads, polygons, hexahedra, wedges, pyramids split on read), point and cell data |
//! | VTU | yes | yes | as VTK; ascii, base64 inline, appended raw/base64, zlib |
//! | MEDIT `.mesh` | yes | yes | triangles or tets with references |
//! | TetGen `.node/.ele/.face` | yes | yes | tets, points, markers and attributes |
//! | FreeSurfer surface | yes | yes | triangles + volume-geometry footer (`freesurfer:*` metadata) |
//! | FreeSurfer curv | yes | yes | one per-vertex scalar |
//! | GIFTI `.gii`, `.gii.gz` | yes | yes | triangles, per-vertex arrays; ASCII, Base64Binary, GZipBase64Binary, external |
//! | `.xyz` | yes | yes | points (+ normals) |
//! | `.npy` | yes | yes | one per-vertex field (`#V` or `#V by d`) |
//! | TSV | yes | yes | per-vertex fields, one column each, named by the header row |
//!
//! Every error names the file, the line (text) or byte offset (binary) and what is wrong.
//! Counts read from headers are checked against the bytes left before anything is
//! allocated. Writes are atomic: data go to a temporary file in the target directory, which
//! is then renamed over the target.
#![doc(html_no_source)]

mod cells;
pub mod cleanup;
mod cursor;
mod error;
mod format;
mod freesurfer;
mod gifti;
mod medit;
mod npy;
mod obj;
mod off;
mod ply;
mod stl;
mod tetgen;
mod tsv;
mod vtk;
mod vtu;
mod xml;
mod xyz;

use std::io::Write;
use std::path::{Path, PathBuf};

pub use error::{Error, ErrorKind, Location, Result};
pub use format::Format;
pub use freesurfer::Annotation;
use spdeshape_mesh::{
    BuildInfo, BuildOptions, Field, Fields, Metadata, Point, PointCloud, TetMesh, TriMesh,
};

/// What a file holds.
#[derive(Clone, Debug, PartialEq)]
pub enum Data {
    /// A triangle surface.
    Tri(TriMesh),
    /// A tetrahedral volume.
    Tet(TetMesh),
    /// Points without connectivity.
    Points(PointCloud),
    /// Per-vertex fields only (curvature files, `.npy`, TSV, GIFTI shape files).
    Fields(Fields),
}

impl Data {
    /// A short name of the kind: `"triangle mesh"`, `"tetrahedral mesh"`, `"point cloud"`,
    /// `"per-vertex fields"`.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Data::Tri(_) => "triangle mesh",
            Data::Tet(_) => "tetrahedral mesh",
            Data::Points(_) => "point cloud",
            Data::Fields(_) => "per-vertex fields",
        }
    }
    /// The vertex positions, if any.
    pub fn vertices(&self) -> Option<&[Point]> {
        self.shape().map(|s| s.vertices())
    }
    /// The shape, unless this holds fields only.
    pub fn shape(&self) -> Option<spdeshape_mesh::ShapeRef<'_>> {
        use spdeshape_mesh::ShapeRef;
        match self {
            Data::Tri(m) => Some(ShapeRef::Tri(m)),
            Data::Tet(m) => Some(ShapeRef::Tet(m)),
            Data::Points(p) => Some(ShapeRef::Points(p)),
            Data::Fields(_) => None,
        }
    }
    /// The mesh, if this is a triangle or tet mesh.
    pub fn mesh(&self) -> Option<spdeshape_mesh::MeshRef<'_>> {
        self.shape().and_then(|s| s.mesh())
    }
    /// The per-vertex fields, mutable (`None` for [`Data::Fields`], whose fields have no
    /// shape to stay with).
    pub fn point_fields_mut(&mut self) -> Option<&mut Fields> {
        match self {
            Data::Tri(m) => Some(m.point_fields_mut()),
            Data::Tet(m) => Some(m.point_fields_mut()),
            Data::Points(p) => Some(p.point_fields_mut()),
            Data::Fields(_) => None,
        }
    }
    /// The per-vertex fields.
    pub fn point_fields(&self) -> &Fields {
        match self {
            Data::Tri(m) => m.point_fields(),
            Data::Tet(m) => m.point_fields(),
            Data::Points(p) => p.point_fields(),
            Data::Fields(f) => f,
        }
    }
    /// Metadata, mutable (`None` for [`Data::Fields`]).
    pub fn metadata_mut(&mut self) -> Option<&mut Metadata> {
        match self {
            Data::Tri(m) => Some(&mut m.metadata),
            Data::Tet(m) => Some(&mut m.metadata),
            Data::Points(p) => Some(&mut p.metadata),
            Data::Fields(_) => None,
        }
    }
    /// Metadata (empty for [`Data::Fields`]).
    pub fn metadata(&self) -> Option<&Metadata> {
        match self {
            Data::Tri(m) => Some(&m.metadata),
            Data::Tet(m) => Some(&m.metadata),
            Data::Points(p) => Some(&p.metadata),
            Data::Fields(_) => None,
        }
    }
}

/// How to read.
#[derive(Clone, Debug, Default)]
pub struct ReadOptions {
    /// Overrides the format told by the file name.
    pub format: Option<Format>,
    /// STL only: merge vertices with bit-identical coordinates (in first-seen order). Off by
    /// default: STL stores each corner separately and welding changes the vertex count.
    pub weld: bool,
    /// Checks and repairs applied when the mesh is built.
    pub build: BuildOptions,
}

/// What reading found besides the data.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadInfo {
    /// The format that was read.
    pub format: Option<Format>,
    /// What mesh construction found (degenerate, inverted, flipped elements).
    pub build: BuildInfo,
    /// Changes made while reading (polygons split, triangles not kept, ...), one sentence each.
    pub notes: Vec<String>,
}

/// A file's data and what reading it found.
#[derive(Clone, Debug, PartialEq)]
pub struct Loaded {
    /// The data.
    pub data: Data,
    /// What was found and done.
    pub info: ReadInfo,
}

/// Binary or text flavour for writers that have both.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub enum Encoding {
    /// The format's usual choice: binary little-endian PLY, binary STL, base64 VTU,
    /// GZipBase64Binary GIFTI, ASCII for the text-only formats.
    #[default]
    Default,
    /// Text.
    Ascii,
    /// Binary, little-endian where there is a choice.
    Binary,
    /// Binary big-endian (PLY only).
    BinaryBigEndian,
}

spdeshape_names::named!(Encoding, "encoding" {
    Encoding::Default => "default": "The format's usual encoding",
    Encoding::Ascii => "ascii": "Text",
    Encoding::Binary => "binary": "Binary, little-endian",
    Encoding::BinaryBigEndian => "big-endian": "Binary, big-endian (PLY)",
});

/// How to write.
#[derive(Clone, Debug, Default)]
pub struct WriteOptions {
    /// Overrides the format told by the file name.
    pub format: Option<Format>,
    /// Text or binary.
    pub encoding: Encoding,
}

/// Reads a file.
///
/// # Errors
/// An [`Error`] naming the file and, where it applies, the line or byte offset.
///
/// # Example
/// ```no_run
/// let loaded = spdeshape_io::read("lh.pial".as_ref(), &Default::default()).unwrap();
/// println!("{}", loaded.data.kind_name());
/// ```
pub fn read(path: &Path, options: &ReadOptions) -> Result<Loaded> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(e).with_path(path))?;
    let format = match options.format {
        Some(f) => f,
        None => Format::from_path(path)
            .or_else(|| Format::sniff(&bytes))
            .ok_or_else(|| {
                Error::new(ErrorKind::UnknownFormat(format!("\"{}\"", path.display())))
                    .with_path(path)
            })?,
    };
    parse_inner(&bytes, format, options, Some(path)).map_err(|e| e.with_path(path))
}

/// Reads a FreeSurfer ASCII label file (`lh.cortex.label`): its 0-based vertex numbers, in
/// file order (the coordinates and values in it are not used).
///
/// # Errors
/// An [`Error`] with the file and line: not text, a bad count (checked against the file
/// size before allocating), a malformed or missing vertex line.
pub fn read_label(path: &Path) -> Result<Vec<u32>> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(e).with_path(path))?;
    parse_label(&bytes).map_err(|e| e.with_path(path))
}

/// Writes a FreeSurfer ASCII label (what [`read_label`] reads): `vertices` (0-based) with
/// their `positions`, value 0, the header naming `subject`; atomically.
///
/// # Errors
/// Write errors.
pub fn write_label(
    path: &Path,
    vertices: &[u32],
    positions: &[spdeshape_mesh::Point],
    subject: &str,
) -> Result<()> {
    write_bytes(path, &freesurfer::label_bytes(vertices, positions, subject))
}

/// Reads a FreeSurfer annotation (`lh.aparc.annot`) or a GIFTI label file
/// (`lh.aparc.label.gii`, by its name): per vertex its region (an index into the names, -1
/// for none) and the regions' names and colours.
///
/// # Errors
/// An [`Error`] with the file and byte offset: a truncated file, a count larger than the
/// bytes left, a vertex number out of range, no colour table.
pub fn read_annot(path: &Path) -> Result<Annotation> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(e).with_path(path))?;
    let gifti = path
        .file_name()
        .is_some_and(|n| n.to_string_lossy().to_ascii_lowercase().ends_with(".gii"));
    if gifti {
        gifti::parse_labels(&bytes, Some(path)).map_err(|e| e.with_path(path))
    } else {
        parse_annot(&bytes).map_err(|e| e.with_path(path))
    }
}

/// [`read_annot`] on bytes in memory (what the fuzz target calls).
///
/// # Errors
/// As [`read_annot`], without the path.
pub fn parse_annot(bytes: &[u8]) -> Result<Annotation> {
    freesurfer::parse_annot(bytes)
}

/// [`read_label`] on bytes in memory.
///
/// # Errors
/// As [`read_label`], without the path.
pub fn parse_label(bytes: &[u8]) -> Result<Vec<u32>> {
    freesurfer::parse_label(bytes)
}

/// Parses bytes already in memory as `format` (what the fuzz targets call). TetGen `.ele`
/// files need their `.node` file and GIFTI external data needs its file: both are found
/// only through [`read`].
///
/// # Errors
/// As [`read`], without the path.
pub fn parse(bytes: &[u8], format: Format, options: &ReadOptions) -> Result<Loaded> {
    parse_inner(bytes, format, options, None)
}

fn parse_inner(
    bytes: &[u8],
    format: Format,
    options: &ReadOptions,
    path: Option<&Path>,
) -> Result<Loaded> {
    let unzipped;
    let bytes = if bytes.starts_with(&[0x1f, 0x8b]) {
        unzipped = gunzip(bytes)?;
        &unzipped[..]
    } else {
        bytes
    };
    let raw = match format {
        Format::Off => off::parse(bytes)?,
        Format::Obj => obj::parse(bytes)?,
        Format::Ply => ply::parse(bytes)?,
        Format::Stl => stl::parse(bytes, options.weld)?,
        Format::Vtk => vtk::parse(bytes)?,
        Format::Vtu => vtu::parse(bytes)?,
        Format::Medit => medit::parse(bytes)?,
        Format::TetGen => tetgen::parse(bytes, path)?,
        Format::FreeSurferSurface => freesurfer::parse_surface(bytes)?,
        Format::FreeSurferCurv => {
            let mut f = freesurfer::parse_curv(bytes)?;
            if let Some(name) = path
                .and_then(|p| p.file_name())
                .and_then(|n| n.to_str())
                .and_then(|n| n.rsplit_once('.'))
                .map(|(_, e)| e)
            {
                f[0].name = name.to_string();
            }
            return fields_only(f, format);
        }
        Format::Gifti => match gifti::parse(bytes, path)? {
            gifti::Parsed::Mesh(raw) => raw,
            gifti::Parsed::Fields(f) => return fields_only(f, format),
        },
        Format::Xyz => xyz::parse(bytes)?,
        Format::Npy => {
            let mut f = npy::parse(bytes)?;
            if let Some(stem) = path.and_then(|p| p.file_stem()).and_then(|n| n.to_str()) {
                f.name = stem.to_string();
            }
            return fields_only(vec![f], format);
        }
        Format::Tsv => return fields_only(tsv::parse(bytes)?, format),
    };
    let (data, info) = raw.finish(&options.build)?;
    Ok(Loaded {
        data,
        info: ReadInfo {
            format: Some(format),
            ..info
        },
    })
}

fn fields_only(fields: Vec<Field>, format: Format) -> Result<Loaded> {
    let rows = fields.first().map(|f| f.values.rows()).unwrap_or(0);
    let mut out = Fields::new(rows, true);
    for f in fields {
        out.insert(f)?;
    }
    Ok(Loaded {
        data: Data::Fields(out),
        info: ReadInfo {
            format: Some(format),
            ..Default::default()
        },
    })
}

fn gunzip(bytes: &[u8]) -> Result<Vec<u8>> {
    use std::io::Read;
    let mut out = Vec::new();
    flate2::read::MultiGzDecoder::new(bytes)
        .read_to_end(&mut out)
        .map_err(|e| {
            Error::new(ErrorKind::UnknownEncoding(format!(
                "the gzip stream is damaged ({e}); re-download or re-compress the file"
            )))
        })?;
    Ok(out)
}

/// Writes `data` to `path` atomically (temporary file in the same directory, then rename).
///
/// # Errors
/// [`ErrorKind::CannotHold`] when the format cannot store this kind of data (a tet mesh as
/// OFF, say); I/O errors name the file.
pub fn write(path: &Path, data: &Data, options: &WriteOptions) -> Result<()> {
    write_atomic(&files_of(path, data, options)?)
}

/// What [`write`] would write, as `(path, bytes)` pairs (TetGen's format has several
/// files), for [`write_all`].
///
/// # Errors
/// As [`write`], without I/O.
pub fn files_of(
    path: &Path,
    data: &Data,
    options: &WriteOptions,
) -> Result<Vec<(PathBuf, Vec<u8>)>> {
    let format = match options.format {
        Some(f) => f,
        None => Format::from_path(path).ok_or_else(|| {
            Error::new(ErrorKind::UnknownFormat(format!("\"{}\"", path.display()))).with_path(path)
        })?,
    };
    encode(path, data, format, options).map_err(|e| e.with_path(path))
}

/// Writes several files as one output: each to a temporary, then all renamed under one
/// lock, so a failure or an interruption leaves all of them or none (of the new ones).
///
/// # Errors
/// I/O errors, naming the file.
pub fn write_all(files: &[(PathBuf, Vec<u8>)]) -> Result<()> {
    write_atomic(files)
}

/// The files of a table of `values.len() / dim` rows by `dim` columns, one vector field
/// `name`, in the format of `path` (`.npy`, `.tsv`, ...), for [`write_all`].
///
/// # Errors
/// A `values` length that is not a multiple of `dim`; as [`files_of`].
pub fn table_files(
    path: &Path,
    name: &str,
    dim: usize,
    values: Vec<f64>,
) -> Result<Vec<(PathBuf, Vec<u8>)>> {
    let mut fs = spdeshape_mesh::Fields::new(values.len() / dim.max(1), false);
    fs.insert(spdeshape_mesh::Field::vector(name, dim, values))
        .map_err(|e| Error::from(e).with_path(path))?;
    files_of(path, &Data::Fields(fs), &WriteOptions::default())
}

/// A feature table of a fields file (`.npy`, `.tsv`, ...): every column of every field in
/// order, as `(values, rows, columns)` with the values row-major (`rows × columns`), as
/// [`table_files`] writes them and `gp train`/`gp cv` read them.
///
/// # Errors
/// The file holds a mesh or no values, or a value is not finite (the error names its row
/// and column).
pub fn read_table(path: &Path) -> Result<(Vec<f64>, usize, usize)> {
    let loaded = read(path, &ReadOptions::default())?;
    let Data::Fields(fields) = loaded.data else {
        return Err(Error::unsupported(format!(
            "features must be a table (.npy or .tsv), but the file holds a {}",
            loaded.data.kind_name()
        ))
        .with_path(path));
    };
    let n = fields.rows();
    let cols: Vec<(usize, &[f64])> = fields
        .iter()
        .map(|f| match &f.values {
            spdeshape_mesh::FieldValues::Scalar(v) => (1, v.as_slice()),
            spdeshape_mesh::FieldValues::Vector { dim, data } => (*dim, data.as_slice()),
        })
        .collect();
    let d: usize = cols.iter().map(|c| c.0).sum();
    if n == 0 || d == 0 {
        return Err(Error::unsupported("the feature table is empty").with_path(path));
    }
    let mut x = Vec::with_capacity(n * d);
    for i in 0..n {
        for (dim, v) in &cols {
            x.extend_from_slice(&v[i * dim..(i + 1) * dim]);
        }
    }
    if let Some(k) = x.iter().position(|v| !v.is_finite()) {
        return Err(Error::unsupported(format!(
            "row {} column {} is {}; remove or impute it",
            k / d,
            k % d,
            x[k]
        ))
        .with_path(path));
    }
    Ok((x, n, d))
}

/// The labels of a text file, one per line: `(line number, label)`, blank lines and lines
/// starting with `#` left out, each label trimmed.
///
/// # Errors
/// The file cannot be read.
pub fn read_labels(path: &Path) -> Result<Vec<(usize, String)>> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(e).with_path(path))?;
    Ok(text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim().to_string()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
        .collect())
}

/// Creates `dir` (and the subfolders of it the files name) and writes every file of `files`
/// into place together ([`write_all`]).
///
/// # Errors
/// I/O errors, naming the folder or the file.
pub fn write_folder(dir: &Path, files: &[(PathBuf, Vec<u8>)]) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(e).with_path(dir))?;
    // Subfolders of `dir` the files go into.
    for (p, _) in files {
        if let Some(parent) = p.parent().filter(|q| q.starts_with(dir) && *q != dir) {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(e).with_path(parent))?;
        }
    }
    write_all(files)
}

/// Writes raw bytes (a JSON report, say) atomically, like [`write`].
///
/// # Errors
/// I/O errors, naming the file.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic(&[(path.to_path_buf(), bytes.to_vec())])
}

/// Encodes `data` as `format`: the files to write and their bytes (TetGen writes several).
fn encode(
    path: &Path,
    data: &Data,
    format: Format,
    options: &WriteOptions,
) -> Result<Vec<(PathBuf, Vec<u8>)>> {
    let one = |b: Vec<u8>| Ok(vec![(path.to_path_buf(), b)]);
    let gz = path
        .file_name()
        .and_then(|n| n.to_str())
        .is_some_and(|n| n.to_ascii_lowercase().ends_with(".gz"));
    match format {
        Format::Off => one(off::write(data)?),
        Format::Obj => one(obj::write(data)?),
        Format::Ply => one(ply::write(data, options.encoding)?),
        Format::Stl => one(stl::write(data, options.encoding)?),
        Format::Vtk => one(vtk::write(data)?),
        Format::Vtu => one(vtu::write(data, options.encoding)?),
        Format::Medit => one(medit::write(data)?),
        Format::TetGen => tetgen::write(path, data),
        Format::FreeSurferSurface => one(freesurfer::write_surface(data)?),
        Format::FreeSurferCurv => one(freesurfer::write_curv(data)?),
        Format::Gifti => {
            let b = gifti::write(data, options.encoding)?;
            if gz {
                let mut enc =
                    flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
                enc.write_all(&b).map_err(Error::io)?;
                one(enc.finish().map_err(Error::io)?)
            } else {
                one(b)
            }
        }
        Format::Xyz => one(xyz::write(data)?),
        Format::Npy => one(npy::write(data)?),
        Format::Tsv => one(tsv::write(data)?),
    }
}

/// Writes every file to a temporary sibling, then renames them all into place under one
/// lock ([`cleanup::persist_all`]), so a failure or an interruption leaves no partial output.
///
/// `SPDESHAPE_PAUSE_BEFORE_RENAME_MS` (for the interruption tests) waits that long between
/// writing the temporaries and renaming them.
fn write_atomic(outputs: &[(PathBuf, Vec<u8>)]) -> Result<()> {
    let mut temps = Vec::with_capacity(outputs.len());
    for (path, bytes) in outputs {
        let mut tmp =
            cleanup::TempFile::beside(path, ".tmp").map_err(|e| Error::io(e).with_path(path))?;
        let file = tmp.file();
        file.write_all(bytes)
            .and_then(|_| file.sync_all())
            .map_err(|e| Error::io(e).with_path(path))?;
        // Give the output the permissions of the file it replaces, or the usual 0644 for a
        // new one.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(path)
                .map(|m| m.permissions().mode() & 0o7777)
                .unwrap_or(0o644);
            std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(mode))
                .map_err(|e| Error::io(e).with_path(path))?;
        }
        temps.push((tmp, path.clone()));
    }
    if let Some(ms) = std::env::var("SPDESHAPE_PAUSE_BEFORE_RENAME_MS")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
    {
        std::thread::sleep(std::time::Duration::from_millis(ms));
    }
    cleanup::persist_all(temps).map_err(|(e, path)| Error::io(e).with_path(&path))
}

/// What a parser produced, before the mesh is built.
#[derive(Default)]
pub(crate) struct Raw {
    pub vertices: Vec<Point>,
    pub tris: Vec<[u32; 3]>,
    pub tets: Vec<[u32; 4]>,
    pub point_fields: Vec<Field>,
    pub tri_fields: Vec<Field>,
    pub tet_fields: Vec<Field>,
    pub metadata: Metadata,
    pub notes: Vec<String>,
}

impl Raw {
    /// Builds the mesh: tets if there are any, else triangles, else a point cloud.
    fn finish(self, build: &BuildOptions) -> Result<(Data, ReadInfo)> {
        let mut info = ReadInfo {
            notes: self.notes,
            ..Default::default()
        };
        let data = if !self.tets.is_empty() {
            if !self.tris.is_empty() {
                info.notes.push(format!(
                    "the file also holds {} triangles (boundary faces); the tetrahedral mesh \
                     does not keep them (its boundary is recomputed from the tets)",
                    self.tris.len()
                ));
            }
            let (mut m, b) = TetMesh::with_options(self.vertices, self.tets, build)?;
            info.build = b;
            for f in self.point_fields {
                m.point_fields_mut().insert(f)?;
            }
            for f in self.tet_fields {
                m.cell_fields_mut().insert(f)?;
            }
            m.metadata = self.metadata;
            Data::Tet(m)
        } else if !self.tris.is_empty() {
            let (mut m, b) = TriMesh::with_options(self.vertices, self.tris, build)?;
            info.build = b;
            for f in self.point_fields {
                m.point_fields_mut().insert(f)?;
            }
            for f in self.tri_fields {
                m.face_fields_mut().insert(f)?;
            }
            m.metadata = self.metadata;
            Data::Tri(m)
        } else {
            let mut p = PointCloud::new(self.vertices)?;
            for f in self.point_fields {
                p.point_fields_mut().insert(f)?;
            }
            p.metadata = self.metadata;
            Data::Points(p)
        };
        Ok((data, info))
    }
}

/// Splits `data` into (vertices, triangles, tets) for writers; fields-only data has none.
pub(crate) fn parts(data: &Data) -> (&[Point], &[[u32; 3]], &[[u32; 4]]) {
    match data {
        Data::Tri(m) => (m.vertices(), m.faces(), &[]),
        Data::Tet(m) => (m.vertices(), &[], m.tets()),
        Data::Points(p) => (p.points(), &[], &[]),
        Data::Fields(_) => (&[], &[], &[]),
    }
}

/// The per-element fields of a mesh (faces or tets), if any.
pub(crate) fn element_fields(data: &Data) -> Option<&Fields> {
    match data {
        Data::Tri(m) => Some(m.face_fields()),
        Data::Tet(m) => Some(m.cell_fields()),
        _ => None,
    }
}

/// Fails for data without vertices (fields only) in a mesh format.
pub(crate) fn need_vertices(data: &Data, format: &str) -> Result<()> {
    if let Data::Fields(_) = data {
        return Err(Error::cannot_hold(format!(
            "{format} stores a mesh or points, but this data is per-vertex fields only; write \
             them as .npy, .tsv, .shape.gii or a FreeSurfer curv file"
        )));
    }
    Ok(())
}

/// Fails for tet meshes in a surface-only format.
pub(crate) fn no_tets(data: &Data, format: &str) -> Result<()> {
    need_vertices(data, format)?;
    if let Data::Tet(_) = data {
        return Err(Error::cannot_hold(format!(
            "{format} cannot store tetrahedra; write a tetrahedral mesh as .vtu, .vtk, .mesh or \
             TetGen .node/.ele"
        )));
    }
    Ok(())
}

/// A name with whitespace replaced by `_` (PLY property and legacy VTK array names are
/// single tokens).
pub(crate) fn no_whitespace(name: &str) -> String {
    name.chars()
        .map(|c| if c.is_whitespace() { '_' } else { c })
        .collect()
}

/// Formats `x y z`, each so it reads back to the same value.
pub(crate) fn fmt_point(p: &Point, out: &mut String) {
    fmt_f64(p[0], out);
    out.push(' ');
    fmt_f64(p[1], out);
    out.push(' ');
    fmt_f64(p[2], out);
}

/// Formats a float so it reads back to the same value (shortest round-trip form).
pub(crate) fn fmt_f64(x: f64, out: &mut String) {
    use std::fmt::Write as _;
    let _ = write!(out, "{x:?}");
}
