//! TetGen (Hang Si, AGPL-3.0) as a [`Tetrahedralizer`] for `spdeshape-meshgen`.
//!
//! This crate does not link TetGen and contains none of its code: it writes the surface as
//! a `.poly` file, runs the TetGen 1.5 executable (an AGPL-3.0 program the user installs,
//! e.g. Debian's package `tetgen`) as a separate process with a time limit, and reads back
//! `.node` and `.ele`. Running a separate program does not make this crate a derivative of
//! it, so the crate is MIT OR Apache-2.0 like the rest of spdeshape. A crash or abort of
//! TetGen (which it does on some bad inputs) ends only the child, and becomes an error
//! naming what TetGen printed. [`TetgenExe::locate`] checks that the program exists before
//! any work is done.
//!
//! Switches: `-p` (a PLC), `-q<radius-edge>`, `-a<max volume>`, `-Y` (no point added on the
//! surface, so the boundary stays the input triangles), `-z` (0-based), `-Q` (quiet), and with
//! `-Y` also `-F` (no `.face` and `.edge` output, which is then not read). Without
//! `-Y` TetGen may split boundary triangles; their pieces come back from its `.face` file with
//! the marker of the triangle they lie in.

use spdeshape_meshgen::{MeshgenError, Plc, TetParams, Tetrahedralization, Tetrahedralizer};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The TetGen executable, run once per surface in a fresh temporary folder.
#[derive(Clone, Debug)]
pub struct TetgenExe {
    /// Program to run: `tetgen` on the `PATH` by default, or `SPDESHAPE_TETGEN`.
    pub program: PathBuf,
}

impl Default for TetgenExe {
    fn default() -> Self {
        TetgenExe {
            program: std::env::var_os("SPDESHAPE_TETGEN")
                .map(PathBuf::from)
                .unwrap_or_else(|| PathBuf::from("tetgen")),
        }
    }
}

/// How to install TetGen, for error messages.
pub const INSTALL_HINT: &str = "install TetGen 1.5 (Debian/Ubuntu: `sudo apt-get install tetgen`; elsewhere build it from https://wias-berlin.de/software/tetgen/), or pass its path with --tetgen or the SPDESHAPE_TETGEN variable";

impl TetgenExe {
    /// The executable this will run: `program` itself when it names a path (it contains a
    /// `/`), else the first executable file of that name in the `PATH`'s folders. Fails with
    /// a message saying how to install TetGen when there is none, so a caller can check
    /// before doing any work.
    pub fn locate(&self) -> Result<PathBuf, MeshgenError> {
        let is_exe = |p: &Path| -> bool {
            let Ok(m) = std::fs::metadata(p) else {
                return false;
            };
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                m.is_file() && m.permissions().mode() & 0o111 != 0
            }
            #[cfg(not(unix))]
            {
                m.is_file()
            }
        };
        let prog = &self.program;
        if prog.components().count() > 1 || prog.is_absolute() {
            return if is_exe(prog) {
                Ok(prog.clone())
            } else {
                Err(MeshgenError::Tetrahedralize(format!(
                    "TetGen was not found at '{}' (no executable file there); {INSTALL_HINT}",
                    prog.display()
                )))
            };
        }
        let path = std::env::var_os("PATH").unwrap_or_default();
        for dir in std::env::split_paths(&path) {
            let cand = dir.join(prog);
            if is_exe(&cand) {
                return Ok(cand);
            }
            #[cfg(windows)]
            if is_exe(&cand.with_extension("exe")) {
                return Ok(cand.with_extension("exe"));
            }
        }
        Err(MeshgenError::Tetrahedralize(format!(
            "TetGen is not installed: no '{}' on the PATH; {INSTALL_HINT}",
            prog.display()
        )))
    }
}

fn err(s: String) -> MeshgenError {
    MeshgenError::Tetrahedralize(s)
}

impl TetgenExe {
    /// The switches for `params` (without the file name).
    pub fn switches(params: &TetParams) -> Result<String, MeshgenError> {
        if !(params.radius_edge.is_finite() && params.radius_edge >= 1.0) {
            return Err(MeshgenError::Parameter(format!(
                "the radius-edge bound must be at least 1 (TetGen may not terminate below that), got {}",
                params.radius_edge
            )));
        }
        let mut s = format!("-pq{}", params.radius_edge);
        if let Some(a) = params.max_volume {
            if !(a.is_finite() && a > 0.0) {
                return Err(MeshgenError::Parameter(format!(
                    "the maximum tet volume must be positive, got {a}"
                )));
            }
            write!(s, "a{a}").expect("write to a String");
        }
        if params.preserve_boundary {
            s.push('Y');
            if params.suppress_level != 2 {
                if params.suppress_level > 9 {
                    return Err(MeshgenError::Parameter(format!(
                        "TetGen's Steiner-point suppression level is 0-9, got {}",
                        params.suppress_level
                    )));
                }
                write!(s, "/{}", params.suppress_level).expect("write to a String");
            }
        }
        s.push_str("zQ");
        Ok(s)
    }
}

/// Writes the `.poly` file TetGen reads: 0-based nodes with 17 significant digits (exact
/// for `f64`), one triangle facet per face with its marker, the hole points, no regions.
pub fn write_poly(plc: &Plc, path: &Path) -> std::io::Result<()> {
    let mut s = String::with_capacity(64 * (plc.points.len() + plc.faces.len()));
    let _ = writeln!(
        s,
        "# spdeshape gray-matter surface\n{} 3 0 0",
        plc.points.len()
    );
    for (i, p) in plc.points.iter().enumerate() {
        let _ = writeln!(s, "{i} {:.17e} {:.17e} {:.17e}", p[0], p[1], p[2]);
    }
    let _ = writeln!(s, "{} 1", plc.faces.len());
    for (f, m) in plc.faces.iter().zip(&plc.markers) {
        let _ = writeln!(s, "1 0 {m}\n3 {} {} {}", f[0], f[1], f[2]);
    }
    let _ = writeln!(s, "{}", plc.holes.len());
    for (i, h) in plc.holes.iter().enumerate() {
        let _ = writeln!(s, "{i} {:.17e} {:.17e} {:.17e}", h[0], h[1], h[2]);
    }
    let _ = writeln!(s, "0");
    std::fs::write(path, s)
}

/// Reads TetGen's output (`.ele` and its `.node`) with spdeshape-io's TetGen reader, and
/// with `faces` its `.face` file (the boundary triangles and their markers).
fn read_output(ele: &Path, faces: bool) -> Result<Tetrahedralization, MeshgenError> {
    let loaded = spdeshape_io::read(ele, &spdeshape_io::ReadOptions::default())
        .map_err(|e| err(format!("TetGen's output does not read back: {e}")))?;
    match loaded.data {
        spdeshape_io::Data::Tet(m) => Ok(Tetrahedralization {
            boundary: if faces {
                let path = ele.with_extension("face");
                let bytes = std::fs::read(&path)
                    .map_err(|e| err(format!("cannot read TetGen's {}: {e}", path.display())))?;
                parse_face(&bytes, m.n_vertices())
                    .map_err(|e| err(format!("TetGen's {}: {e}", path.display())))?
            } else {
                Vec::new()
            },
            points: m.vertices().to_vec(),
            tets: m.tets().to_vec(),
        }),
        other => Err(err(format!(
            "TetGen's output {} holds a {}, not tets",
            ele.display(),
            other.kind_name()
        ))),
    }
}

/// Parses a 0-based TetGen `.face` file with markers: per row `index a b c marker` (TetGen
/// may add adjacent tets after the marker; they are ignored). Written by hand because the
/// reader of spdeshape-io builds a triangle mesh from a `.face` file, and this needs the
/// raw rows on the tet mesh's points.
///
/// # Errors
/// A message naming the row at fault: a count the file cannot hold, a missing marker, an
/// index outside `0..points`.
pub fn parse_face(bytes: &[u8], points: usize) -> Result<Vec<([u32; 3], u8)>, String> {
    let text = std::str::from_utf8(bytes).map_err(|_| "the file is not text".to_string())?;
    let mut rows = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("").trim()))
        .filter(|(_, l)| !l.is_empty());
    let (line, head) = rows.next().ok_or("the file is empty")?;
    let head: Vec<&str> = head.split_whitespace().collect();
    let count: usize = head
        .first()
        .and_then(|t| t.parse().ok())
        .ok_or(format!("line {line}: the face count is not a number"))?;
    if head.get(1).map(|t| t.trim()) != Some("1") {
        return Err(format!(
            "line {line}: the faces have no boundary markers (rerun TetGen without -B)"
        ));
    }
    // Each row holds at least "i a b c m" with separators: 9 bytes.
    if count > bytes.len() / 9 {
        return Err(format!(
            "line {line}: {count} faces cannot fit in {} bytes",
            bytes.len()
        ));
    }
    let mut out = Vec::with_capacity(count);
    for (line, row) in rows.take(count) {
        let t: Vec<&str> = row.split_whitespace().collect();
        if t.len() < 5 {
            return Err(format!(
                "line {line}: a face row needs an index, three corners and a marker"
            ));
        }
        let mut f = [0u32; 3];
        for c in 0..3 {
            f[c] = t[1 + c]
                .parse::<u32>()
                .ok()
                .filter(|&v| (v as usize) < points)
                .ok_or(format!(
                    "line {line}: corner '{}' is not a point index below {points}",
                    t[1 + c]
                ))?;
        }
        let m: i64 = t[4]
            .parse()
            .map_err(|_| format!("line {line}: marker '{}' is not an integer", t[4]))?;
        let m = u8::try_from(m).map_err(|_| format!("line {line}: marker {m} is not 0-255"))?;
        out.push((f, m));
    }
    if out.len() != count {
        return Err(format!(
            "the header says {count} faces but {} rows follow",
            out.len()
        ));
    }
    Ok(out)
}

impl TetgenExe {
    /// Runs TetGen with `switches` on `input` in `dir` until `deadline`, its output in
    /// `dir/tetgen.log`; the mesh it writes must be `dir/<output>.node` and `.ele`.
    fn run(
        &self,
        dir: &Path,
        switches: &str,
        input: &str,
        output: &str,
        deadline: Instant,
        time_limit: f64,
    ) -> Result<(), MeshgenError> {
        let log = dir.join("tetgen.log");
        let logf = std::fs::File::create(&log)
            .map_err(|e| err(format!("cannot write {}: {e}", log.display())))?;
        let (mut child, _registered) = spdeshape_io::cleanup::spawn(
            Command::new(&self.program)
                .arg(switches)
                .arg(input)
                .current_dir(dir)
                .stdin(Stdio::null())
                .stdout(logf.try_clone().map_err(|e| err(e.to_string()))?)
                .stderr(logf),
        )
        .map_err(|e| {
            err(format!(
                "cannot run '{}': {e}; {INSTALL_HINT}",
                self.program.display()
            ))
        })?;
        let status = loop {
            match child.try_wait() {
                Ok(Some(s)) => break s,
                Ok(None) if Instant::now() > deadline => {
                    let _ = child.kill();
                    let _ = child.wait();
                    return Err(err(format!(
                        "TetGen did not finish within {time_limit} s and was stopped; raise the time limit or --max-volume"
                    )));
                }
                Ok(None) => std::thread::sleep(Duration::from_millis(20)),
                Err(e) => return Err(err(format!("waiting for TetGen: {e}"))),
            }
        };
        let said = std::fs::read_to_string(&log).unwrap_or_default();
        let tail: Vec<&str> = said
            .lines()
            .rev()
            .filter(|l| !l.trim().is_empty())
            .take(3)
            .collect();
        let tail = tail.into_iter().rev().collect::<Vec<_>>().join(" / ");
        if !status.success() {
            return Err(err(format!(
                "TetGen {switches} failed ({status}): {}",
                if tail.is_empty() {
                    "it printed nothing"
                } else {
                    &tail
                }
            )));
        }
        for ext in ["node", "ele"] {
            if !dir.join(format!("{output}.{ext}")).exists() {
                return Err(err(format!(
                    "TetGen {switches} wrote no mesh ({output}.{ext} is missing): {tail}"
                )));
            }
        }
        Ok(())
    }
}

impl Tetrahedralizer for TetgenExe {
    fn name(&self) -> String {
        format!("TetGen executable {}", self.program.display())
    }

    fn tetrahedralize(
        &self,
        plc: &Plc,
        params: &TetParams,
    ) -> Result<Tetrahedralization, MeshgenError> {
        let switches = Self::switches(params)?;
        // Registered, so that an interrupted run removes it (and stops TetGen).
        let mut dir = spdeshape_io::cleanup::TempDir::new()
            .map_err(|e| err(format!("cannot make a temporary folder: {e}")))?;
        // For debugging TetGen on a given surface: keep its folder (.poly, output, log).
        if std::env::var_os("SPDESHAPE_TETGEN_KEEP").is_some() {
            dir.keep();
            eprintln!("TetGen folder kept: {}", dir.path().display());
        }
        let poly = dir.path().join("gm.poly");
        write_poly(plc, &poly).map_err(|e| err(format!("cannot write {}: {e}", poly.display())))?;
        let deadline = Instant::now() + Duration::from_secs_f64(params.time_limit.max(0.0));
        let ele = if params.preserve_boundary {
            // `-F`: no `.face` and `.edge` files, which this path does not read (a third of
            // what TetGen writes; the `.node` and `.ele` files are the same).
            let (input, output) = ("gm.poly", "gm.1");
            self.run(
                dir.path(),
                &format!("{switches}F"),
                input,
                output,
                deadline,
                params.time_limit,
            )?;
            dir.path().join("gm.1.ele")
        } else {
            // Points on the surface only where TetGen's boundary recovery needs them: first
            // the constrained tetrahedralization alone (`-p`, no quality bound, so no surface
            // triangle is split for quality), then its quality refinement (`-r`) keeping that
            // recovered boundary (`-Y`). Refining with `-q` and without `-Y` in one run splits
            // most surface triangles of a cortex: 16 times the points on fsaverage5. `-M`: no
            // merging of coplanar facets (which flips the edges between them and so moves the
            // boundary: 1.5e-8 of the volume on fsaverage5).
            let t = params.time_limit;
            self.run(dir.path(), "-pMzQ", "gm.poly", "gm.1", deadline, t)?;
            let keep = Self::switches(&TetParams {
                preserve_boundary: true,
                suppress_level: 2,
                ..params.clone()
            })?;
            let refine = format!("-r{}M", &keep[2..]);
            self.run(dir.path(), &refine, "gm.1", "gm.2", deadline, t)?;
            dir.path().join("gm.2.ele")
        };
        read_output(&ele, !params.preserve_boundary)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn switches_spell_the_parameters() {
        let p = TetParams::default();
        assert_eq!(TetgenExe::switches(&p).unwrap(), "-pq1.2a0.8YzQ");
        let p4 = TetParams {
            suppress_level: 4,
            max_volume: None,
            ..TetParams::default()
        };
        assert_eq!(TetgenExe::switches(&p4).unwrap(), "-pq1.2Y/4zQ");
        let free = TetParams {
            preserve_boundary: false,
            ..TetParams::default()
        };
        assert_eq!(TetgenExe::switches(&free).unwrap(), "-pq1.2a0.8zQ");
        for bad in [
            TetParams {
                suppress_level: 10,
                ..TetParams::default()
            },
            TetParams {
                radius_edge: 0.9,
                ..TetParams::default()
            },
        ] {
            assert!(matches!(
                TetgenExe::switches(&bad),
                Err(MeshgenError::Parameter(_))
            ));
        }
    }

    #[test]
    fn face_files_parse_and_bad_ones_name_the_line() {
        let ok = b"# TetGen\n2 1\n0 0 1 2 1\n1 1 2 3 2 -1 4\n";
        assert_eq!(
            parse_face(ok, 4).unwrap(),
            vec![([0, 1, 2], 1), ([1, 2, 3], 2)]
        );
        for (bad, says) in [
            (&b"2 0\n0 0 1 2\n1 1 2 3\n"[..], "no boundary markers"),
            (
                b"2 1\n0 0 1 2 1\n# a comment, no row\n",
                "2 faces but 1 rows",
            ),
            (b"2 1\n0 0 1 9 1\n1 1 2 3 2\n", "line 2: corner '9'"),
            (b"1 1\n0 0 1 2 300\n", "marker 300"),
            (b"99999999 1\n0 0 1 2 1\n", "cannot fit"),
            (b"1 1\n0 0 1 2\n", "needs an index"),
        ] {
            let e = parse_face(bad, 4).unwrap_err();
            assert!(e.contains(says), "{e}");
        }
    }

    #[test]
    fn locate_finds_programs_on_the_path_and_names_the_fix_otherwise() {
        let sh = TetgenExe {
            program: PathBuf::from("sh"),
        };
        let found = sh.locate().expect("sh is on every Unix PATH");
        assert!(found.is_absolute() && found.ends_with("sh"), "{found:?}");
        for missing in ["/nonexistent/tetgen", "spdeshape-no-such-program"] {
            let e = TetgenExe {
                program: PathBuf::from(missing),
            }
            .locate()
            .unwrap_err()
            .to_string();
            assert!(e.contains("apt-get install tetgen"), "{e}");
            assert!(e.contains(missing), "{e}");
        }
        // A folder is not a program.
        let e = TetgenExe {
            program: std::env::temp_dir(),
        }
        .locate()
        .unwrap_err();
        assert!(e.to_string().contains("no executable file"), "{e}");
    }
}
