use std::path::Path;

/// A file format.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// Object File Format (`.off`).
    Off,
    /// Wavefront OBJ (`.obj`): vertices and faces.
    Obj,
    /// Stanford PLY (`.ply`).
    Ply,
    /// Stereolithography (`.stl`).
    Stl,
    /// VTK legacy (`.vtk`).
    Vtk,
    /// VTK XML unstructured grid (`.vtu`).
    Vtu,
    /// MEDIT / INRIA (`.mesh`).
    Medit,
    /// TetGen `.node` / `.ele` / `.face`.
    TetGen,
    /// FreeSurfer binary triangle surface (`lh.pial`, `lh.white`, `.inflated`, `.sphere`, ...).
    FreeSurferSurface,
    /// FreeSurfer per-vertex "curv" file (`lh.thickness`, `lh.curv`, `lh.sulc`, ...).
    FreeSurferCurv,
    /// GIFTI (`.gii`, `.surf.gii`, `.shape.gii`, `.func.gii`, `.gii.gz`).
    Gifti,
    /// Point cloud text (`.xyz`, `.pts`): `x y z [nx ny nz]` per line.
    Xyz,
    /// NumPy array (`.npy`): one per-vertex field.
    Npy,
    /// Tab-separated per-vertex fields (`.tsv`), header row of names.
    Tsv,
}

/// Every format with its names on the command line.
pub(crate) const NAMES: &[(Format, &str)] = &[
    (Format::Off, "off"),
    (Format::Obj, "obj"),
    (Format::Ply, "ply"),
    (Format::Stl, "stl"),
    (Format::Vtk, "vtk"),
    (Format::Vtu, "vtu"),
    (Format::Medit, "mesh"),
    (Format::TetGen, "tetgen"),
    (Format::FreeSurferSurface, "fs-surf"),
    (Format::FreeSurferCurv, "fs-curv"),
    (Format::Gifti, "gifti"),
    (Format::Xyz, "xyz"),
    (Format::Npy, "npy"),
    (Format::Tsv, "tsv"),
];

const FS_SURFACES: &[&str] = &[
    "pial",
    "white",
    "orig",
    "inflated",
    "sphere",
    "smoothwm",
    "qsphere",
    "midthickness",
    "graymid",
    "reg",
    "nofix",
    "surf",
];
const FS_CURVS: &[&str] = &[
    "thickness",
    "curv",
    "sulc",
    "area",
    "volume",
    "jacobian_white",
    "avg_curv",
    "h",
    "k",
];

impl Format {
    /// The format's short name (as accepted by `--from`/`--to`).
    pub fn name(&self) -> &'static str {
        NAMES
            .iter()
            .find(|(f, _)| f == self)
            .map(|(_, n)| *n)
            .unwrap_or("?")
    }
    /// Parses a short name (case-insensitive); also accepts common extensions.
    pub fn from_name(name: &str) -> Option<Self> {
        let n = name.trim_start_matches('.').to_ascii_lowercase();
        NAMES
            .iter()
            .find(|(_, s)| *s == n)
            .map(|(f, _)| *f)
            .or_else(|| Self::from_extension(&n))
    }
    /// All short names.
    pub fn names() -> impl Iterator<Item = &'static str> {
        NAMES.iter().map(|(_, n)| *n)
    }

    fn from_extension(ext: &str) -> Option<Self> {
        Some(match ext {
            "off" => Format::Off,
            "obj" => Format::Obj,
            "ply" => Format::Ply,
            "stl" => Format::Stl,
            "vtk" => Format::Vtk,
            "vtu" => Format::Vtu,
            "mesh" => Format::Medit,
            "node" | "ele" | "face" => Format::TetGen,
            "gii" => Format::Gifti,
            "xyz" | "pts" => Format::Xyz,
            "npy" => Format::Npy,
            "tsv" => Format::Tsv,
            e if FS_SURFACES.contains(&e) => Format::FreeSurferSurface,
            e if FS_CURVS.contains(&e) => Format::FreeSurferCurv,
            _ => return None,
        })
    }

    /// The format told by a file name: its extension (`.gz` looked through), or a
    /// FreeSurfer name such as `lh.pial` or `rh.thickness`.
    pub fn from_path(path: &Path) -> Option<Self> {
        let name = path.file_name()?.to_str()?.to_ascii_lowercase();
        let name = name.strip_suffix(".gz").unwrap_or(&name);
        let ext = name.rsplit_once('.').map(|(_, e)| e)?;
        Self::from_extension(ext)
    }

    /// Guesses the format from the first bytes (used when the name tells nothing).
    pub fn sniff(bytes: &[u8]) -> Option<Self> {
        let head = &bytes[..bytes.len().min(512)];
        if head.starts_with(&[0xff, 0xff, 0xfe]) {
            return Some(Format::FreeSurferSurface);
        }
        if head.starts_with(&[0xff, 0xff, 0xff]) {
            return Some(Format::FreeSurferCurv);
        }
        if head.starts_with(b"\x93NUMPY") {
            return Some(Format::Npy);
        }
        let text = String::from_utf8_lossy(head);
        let t = text.trim_start();
        if t.starts_with("ply") {
            Some(Format::Ply)
        } else if t.starts_with("OFF") || t.starts_with("COFF") || t.starts_with("NOFF") {
            Some(Format::Off)
        } else if t.starts_with("# vtk") {
            Some(Format::Vtk)
        } else if t.starts_with("MeshVersionFormatted") {
            Some(Format::Medit)
        } else if t.contains("<GIFTI") {
            Some(Format::Gifti)
        } else if t.contains("<VTKFile") {
            Some(Format::Vtu)
        } else if t.starts_with("solid") {
            Some(Format::Stl)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn names_and_paths() {
        for (f, n) in NAMES {
            assert_eq!(Format::from_name(n), Some(*f));
        }
        assert_eq!(
            Format::from_path("lh.pial".as_ref()),
            Some(Format::FreeSurferSurface)
        );
        assert_eq!(
            Format::from_path("rh.thickness".as_ref()),
            Some(Format::FreeSurferCurv)
        );
        assert_eq!(
            Format::from_path("a/b/pial_left.gii.gz".as_ref()),
            Some(Format::Gifti)
        );
        assert_eq!(
            Format::from_path("x.SURF.GII".as_ref()),
            Some(Format::Gifti)
        );
        assert_eq!(Format::from_path("mesh.ele".as_ref()), Some(Format::TetGen));
        assert_eq!(Format::from_path("noext".as_ref()), None);
        assert_eq!(
            Format::sniff(&[0xff, 0xff, 0xfe, 0]),
            Some(Format::FreeSurferSurface)
        );
    }
}
