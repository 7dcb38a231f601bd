use std::fmt;
use std::path::PathBuf;

use spdeshape_mesh::MeshError;

/// Where in a file an error was found.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// 1-based line of a text file.
    Line(usize),
    /// 0-based byte offset of a binary file (or of decoded binary data, see the message).
    Byte(u64),
}

/// What went wrong, with enough detail to fix the file.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The operating system refused (missing file, permission, disk full).
    Io(String),
    /// Something other than what the format allows here.
    Syntax {
        /// What the format expects.
        expected: String,
        /// What was there.
        found: String,
    },
    /// The data ends before what the header promised.
    Truncated {
        /// What was being read.
        what: String,
    },
    /// A count from a header that the file cannot hold.
    CountTooLarge {
        /// What is counted.
        what: String,
        /// The count as read.
        count: u64,
        /// The largest count the remaining bytes could hold.
        max: u64,
    },
    /// NaN or infinity where a coordinate must be finite.
    NonFinite {
        /// What was being read.
        what: String,
    },
    /// An element refers to a vertex that does not exist.
    IndexOutOfRange {
        /// Which element and corner.
        what: String,
        /// The index as read (after converting to 0-based).
        index: i64,
        /// Number of vertices.
        n_vertices: usize,
    },
    /// An encoding, data type or compression this reader does not know.
    UnknownEncoding(String),
    /// A valid file that holds something spdeshape cannot represent.
    Unsupported(String),
    /// The format could not be told from the file name or contents.
    UnknownFormat(String),
    /// The data cannot be stored in the requested format.
    CannotHold(String),
    /// The mesh read is invalid (see the mesh error for the element).
    Mesh(MeshError),
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ErrorKind::Io(m) => write!(f, "{m}"),
            ErrorKind::Syntax { expected, found } => {
                write!(f, "expected {expected}, found {found}; the file is malformed")
            }
            ErrorKind::Truncated { what } => write!(
                f,
                "the data ends while reading {what}; the file is truncated (re-export or re-copy it)"
            ),
            ErrorKind::CountTooLarge { what, count, max } => write!(
                f,
                "the header announces {count} {what} but the rest of the file can hold at most \
                 {max}; the file is truncated or its header is wrong"
            ),
            ErrorKind::NonFinite { what } => write!(
                f,
                "{what} is not a finite number (NaN or infinity); fix the value in the source"
            ),
            ErrorKind::IndexOutOfRange {
                what,
                index,
                n_vertices,
            } => write!(
                f,
                "{what} refers to vertex {index} but there are {n_vertices} vertices (0-based \
                 after conversion); check the vertex count and the index base"
            ),
            ErrorKind::UnknownEncoding(m) => write!(f, "unknown encoding: {m}"),
            ErrorKind::Unsupported(m) => write!(f, "{m}"),
            ErrorKind::UnknownFormat(m) => write!(
                f,
                "cannot tell the format of {m}; use a known extension or pass the format \
                 explicitly (see `spdeshape convert --help` for the list)"
            ),
            ErrorKind::CannotHold(m) => write!(f, "{m}"),
            ErrorKind::Mesh(e) => write!(f, "{e}"),
        }
    }
}

/// An I/O error: the file, where in it, and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    /// The file, when known.
    pub path: Option<PathBuf>,
    /// Line or byte offset, when known.
    pub location: Option<Location>,
    /// What is wrong.
    pub kind: ErrorKind,
}

impl Error {
    pub(crate) fn new(kind: ErrorKind) -> Self {
        Error {
            path: None,
            location: None,
            kind,
        }
    }
    pub(crate) fn at(kind: ErrorKind, location: Location) -> Self {
        Error {
            path: None,
            location: Some(location),
            kind,
        }
    }
    pub(crate) fn line(line: usize, kind: ErrorKind) -> Self {
        Self::at(kind, Location::Line(line))
    }
    pub(crate) fn byte(offset: u64, kind: ErrorKind) -> Self {
        Self::at(kind, Location::Byte(offset))
    }
    pub(crate) fn syntax(
        loc: Location,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Self {
        Self::at(
            ErrorKind::Syntax {
                expected: expected.into(),
                found: found.into(),
            },
            loc,
        )
    }
    pub(crate) fn unsupported(msg: impl Into<String>) -> Self {
        Self::new(ErrorKind::Unsupported(msg.into()))
    }
    pub(crate) fn cannot_hold(msg: impl Into<String>) -> Self {
        Self::new(ErrorKind::CannotHold(msg.into()))
    }
    /// Attaches the file path (kept if already set).
    pub fn with_path(mut self, path: impl Into<PathBuf>) -> Self {
        if self.path.is_none() {
            self.path = Some(path.into());
        }
        self
    }
    pub(crate) fn io(e: std::io::Error) -> Self {
        Self::new(ErrorKind::Io(e.to_string()))
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = &self.path {
            write!(f, "{}: ", p.display())?;
        }
        match self.location {
            Some(Location::Line(l)) => write!(f, "line {l}: ")?,
            Some(Location::Byte(b)) => write!(f, "byte {b}: ")?,
            None => {}
        }
        write!(f, "{}", self.kind)
    }
}

impl std::error::Error for Error {}

impl From<MeshError> for Error {
    fn from(e: MeshError) -> Self {
        Error::new(ErrorKind::Mesh(e))
    }
}

/// Shorthand.
pub type Result<T> = std::result::Result<T, Error>;
