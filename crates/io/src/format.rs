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

/// What one format is: its files and what it holds (one row of `spdeshape formats`).
struct Capabilities {
    files: &'static str,
    holds: &'static str,
    /// Keeps every per-vertex field (else only those [`Format::keeps_point_field`] names).
    point_fields: bool,
}

impl Format {
    /// Every format, in the order `spdeshape formats` lists them.
    pub const ALL: [Format; 14] = [
        Format::Off,
        Format::Obj,
        Format::Ply,
        Format::Stl,
        Format::Vtk,
        Format::Vtu,
        Format::Medit,
        Format::TetGen,
        Format::FreeSurferSurface,
        Format::FreeSurferCurv,
        Format::Gifti,
        Format::Xyz,
        Format::Npy,
        Format::Tsv,
    ];

    fn capabilities(&self) -> Capabilities {
        let c = |files, holds, point_fields| Capabilities {
            files,
            holds,
            point_fields,
        };
        match self {
            Format::Off => c(
                "`.off`",
                "triangles (polygons fan-split on read), points",
                false,
            ),
            Format::Obj => c("`.obj`", "triangles (polygons fan-split), points", false),
            Format::Ply => c(
                "`.ply` ascii, binary LE, binary BE",
                "triangles, points, per-vertex and per-face scalars",
                true,
            ),
            Format::Stl => c(
                "`.stl` ascii, binary",
                "triangles (one vertex per corner, or --weld to merge identical corners)",
                false,
            ),
            Format::Vtk => c(
                "`.vtk` legacy ascii/binary",
                "triangles, tets, point and cell data",
                true,
            ),
            Format::Vtu => c(
                "`.vtu` ascii, base64, appended raw/base64, zlib",
                "triangles, tets, point and cell data",
                true,
            ),
            Format::Medit => c(
                "MEDIT `.mesh`",
                "triangles or tets, references as `medit:ref`",
                false,
            ),
            Format::TetGen => c(
                "`.node` `.ele` `.face`",
                "tets or triangles, markers, attributes",
                false,
            ),
            Format::FreeSurferSurface => c(
                "`lh.pial`, `lh.white`, `.inflated`, `.sphere`, ...",
                "triangles (float32), volume-geometry footer as `freesurfer:*`",
                false,
            ),
            Format::FreeSurferCurv => c(
                "`lh.thickness`, `lh.curv`, `lh.sulc`, ...",
                "one per-vertex scalar (float32)",
                true,
            ),
            Format::Gifti => c(
                "`.gii`, `.surf.gii`, `.shape.gii`, `.gii.gz`",
                "triangles, per-vertex arrays (ASCII, Base64, GZip, external; float32/64, ints)",
                true,
            ),
            Format::Xyz => c("`.xyz`, `.pts`", "points, optional normals", false),
            Format::Npy => c("`.npy`", "one per-vertex field, `#V` or `#V by d`", true),
            Format::Tsv => c("`.tsv`", "per-vertex fields, one column each", true),
        }
    }

    /// The files of this format, for people (`.ply` ascii, binary LE, ...).
    pub fn files(&self) -> &'static str {
        self.capabilities().files
    }

    /// What a file of this format holds, for people.
    pub fn holds(&self) -> &'static str {
        self.capabilities().holds
    }

    /// Whether [`crate::write`] in this format stores the per-vertex field `name`. Formats
    /// without general fields still keep their own (`medit:ref`, `tetgen:*`, the normals of
    /// `.xyz`).
    pub fn keeps_point_field(&self, name: &str) -> bool {
        self.capabilities().point_fields
            || match self {
                Format::Medit => name == "medit:ref",
                Format::TetGen => name.starts_with("tetgen:"),
                Format::Xyz => name == "normals",
                _ => false,
            }
    }

    /// The per-vertex fields of `data` that writing it in this format loses, in order.
    pub fn dropped_point_fields(&self, data: &crate::Data) -> Vec<String> {
        data.point_fields()
            .iter()
            .filter(|f| !self.keeps_point_field(&f.name))
            .map(|f| f.name.clone())
            .collect()
    }

    /// The table of every format as Markdown: name, files, read, write, what it holds
    /// (what `spdeshape formats` prints and docs/formats.md holds).
    pub fn table() -> String {
        let mut s =
            String::from("| name | files | read | write | holds |\n|---|---|---|---|---|\n");
        for f in Self::ALL {
            s.push_str(&format!(
                "| {} | {} | yes | yes | {} |\n",
                f.name(),
                f.files(),
                f.holds()
            ));
        }
        s
    }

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

    #[test]
    fn every_format_is_listed_once_with_its_name() {
        assert_eq!(Format::ALL.len(), NAMES.len());
        for (f, n) in NAMES {
            assert_eq!(Format::ALL.iter().filter(|g| *g == f).count(), 1);
            assert!(Format::table().contains(&format!("| {n} |")), "{n}");
        }
    }

    #[test]
    fn field_capabilities() {
        assert!(Format::Vtu.keeps_point_field("anything"));
        assert!(!Format::Off.keeps_point_field("thickness"));
        assert!(Format::Medit.keeps_point_field("medit:ref"));
        assert!(!Format::Medit.keeps_point_field("thickness"));
        assert!(Format::TetGen.keeps_point_field("tetgen:marker"));
        assert!(Format::Xyz.keeps_point_field("normals"));
        assert!(!Format::Stl.keeps_point_field("normals"));
    }
}
