//! The cohort manifest: a tab-separated table with a header row, one subject per row.
//!
//! Required columns `id`, `pial`, `white`; optional `mask`, `sphere` (the subject's
//! registered sphere, FreeSurfer `surf/?h.sphere.reg`, through which `--template` resamples
//! its per-vertex values), `hemi` (`lh` or `rh`, default `lh`; which hemisphere of a template
//! folder serves it), `subject` (the subject a row belongs to, when a subject has one row per
//! hemisphere; default its id) and `label`; any other column is kept (covariates such as age
//! or sex) and copied into the cohort summary. Relative paths are relative to the manifest's
//! folder. Ids are unique and made of letters, digits, `-`, `_` and `.` (they name folders).
//! Blank lines and lines starting with `#` are skipped.
use std::path::{Path, PathBuf};

use crate::CohortError;

/// One subject of a manifest.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Subject {
    /// The subject's id (a folder name).
    pub id: String,
    /// Pial surface.
    pub pial: PathBuf,
    /// White surface.
    pub white: PathBuf,
    /// Cortex mask, if given.
    pub mask: Option<PathBuf>,
    /// The registered sphere (`?h.sphere.reg`), if given.
    pub sphere: Option<PathBuf>,
    /// Hemisphere (`lh` or `rh`; `lh` when the column is absent).
    pub hemi: String,
    /// The subject the row belongs to (its id when the column is absent): rows of one
    /// subject (its two hemispheres) join their features.
    pub subject: String,
    /// Group label (e.g. `AD`, `CU`), if given.
    pub label: Option<String>,
    /// Every other column, in manifest order.
    pub extra: Vec<(String, String)>,
}

/// A parsed manifest.
#[derive(Clone, Debug, PartialEq)]
pub struct Manifest {
    /// The file it was read from.
    pub path: PathBuf,
    /// The names of the extra columns, in order.
    pub extra_columns: Vec<String>,
    /// The subjects, in file order.
    pub subjects: Vec<Subject>,
}

impl Manifest {
    /// Reads and checks a manifest.
    ///
    /// # Errors
    /// [`CohortError::Manifest`] naming the file and line: no header, a missing required
    /// column, a row with another column count, an empty or duplicate or unsafe id, an
    /// empty path.
    pub fn read(path: &Path) -> Result<Manifest, CohortError> {
        Self::parse(&read_text(path)?, path)
    }

    /// Parses manifest text; relative paths resolve against `path`'s folder.
    ///
    /// # Errors
    /// As [`Manifest::read`].
    pub fn parse(text: &str, path: &Path) -> Result<Manifest, CohortError> {
        let t = Table::parse(text, path, &["id", "pial", "white"], "subjects")?;
        let [ci, cp, cw] = t.required;
        let (cm, cl) = (t.find("mask"), t.find("label"));
        let (cs, ch, cj) = (t.find("sphere"), t.find("hemi"), t.find("subject"));
        let extra_idx = t.others(&[Some(ci), Some(cp), Some(cw), cm, cl, cs, ch, cj]);
        let mut subjects: Vec<Subject> = Vec::new();
        for (ln, f) in &t.rows {
            let (ln, id) = (*ln, f[ci]);
            for (name, c) in [("pial", cp), ("white", cw)] {
                if f[c].is_empty() {
                    return Err(t.err(ln, format!("subject {id} has an empty {name} path")));
                }
            }
            let opt = |c: Option<usize>| c.map(|c| f[c]).filter(|v| !v.is_empty());
            let hemi = opt(ch).unwrap_or("lh");
            if hemi != "lh" && hemi != "rh" {
                return Err(t.err(
                    ln,
                    format!("subject {id} has hemi {hemi:?}; it must be lh or rh"),
                ));
            }
            subjects.push(Subject {
                id: id.to_string(),
                pial: t.resolve(f[cp]),
                white: t.resolve(f[cw]),
                mask: opt(cm).map(|s| t.resolve(s)),
                sphere: opt(cs).map(|s| t.resolve(s)),
                hemi: hemi.to_string(),
                subject: opt(cj).unwrap_or(id).to_string(),
                label: opt(cl).map(str::to_string),
                extra: extra_idx
                    .iter()
                    .map(|&i| (t.cols[i].clone(), f[i].to_string()))
                    .collect(),
            });
        }
        Ok(Manifest {
            path: path.into(),
            extra_columns: extra_idx.iter().map(|&i| t.cols[i].clone()).collect(),
            subjects,
        })
    }
}

/// A manifest's table, checked: the header names every `required` column, each row has the
/// header's count of fields, and each row's `id` is valid and unique. Errors name `path` and
/// the line.
pub(crate) struct Table<'a, const N: usize> {
    /// Column names, trimmed.
    pub cols: Vec<String>,
    /// The index of each required column, in the order asked.
    pub required: [usize; N],
    /// Each row's line number and fields.
    pub rows: Vec<(usize, Vec<&'a str>)>,
    path: &'a Path,
}

/// Reads a manifest file's text.
pub(crate) fn read_text(path: &Path) -> Result<String, CohortError> {
    std::fs::read_to_string(path).map_err(|e| CohortError::Manifest {
        path: path.into(),
        line: 0,
        message: format!("cannot read it: {e}"),
    })
}

impl<'a, const N: usize> Table<'a, N> {
    /// Parses `text` (the file `path`), whose rows are `what` (`subjects`, `shapes`).
    pub fn parse(
        text: &'a str,
        path: &'a Path,
        required: &[&str; N],
        what: &str,
    ) -> Result<Self, CohortError> {
        let err = |line: usize, message: String| CohortError::Manifest {
            path: path.into(),
            line,
            message,
        };
        let names = match required.split_last() {
            Some((last, [])) => last.to_string(),
            Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
            None => String::new(),
        };
        let mut lines = table_lines(text);
        let (hline, header) = lines
            .next()
            .ok_or_else(|| err(0, format!("is empty; it needs a header row with {names}")))?;
        let cols: Vec<String> = header.split('\t').map(|c| c.trim().to_string()).collect();
        let mut idx = [0usize; N];
        for (slot, name) in idx.iter_mut().zip(required) {
            *slot = cols.iter().position(|c| c == name).ok_or_else(|| {
                err(
                    hline,
                    format!(
                        "the header ({}) must name the columns {names}, separated by tabs",
                        cols.join(", ")
                    ),
                )
            })?;
        }
        let ci = cols.iter().position(|c| c == "id");
        let mut rows: Vec<(usize, Vec<&str>)> = Vec::new();
        for (ln, line) in lines {
            let f = table_row(line, cols.len()).map_err(|m| err(ln, m))?;
            if let Some(ci) = ci {
                let id = f[ci];
                if !valid_id(id) {
                    return Err(err(
                        ln,
                        format!("id {id:?} must be non-empty, not start with '.', and use only letters, digits, '-', '_' and '.'"),
                    ));
                }
                if rows.iter().any(|(_, r)| r[ci] == id) {
                    return Err(err(
                        ln,
                        format!("id {id} appears twice; ids must be unique"),
                    ));
                }
            }
            rows.push((ln, f));
        }
        if rows.is_empty() {
            return Err(err(hline, format!("has a header but no {what}")));
        }
        Ok(Table {
            cols,
            required: idx,
            rows,
            path,
        })
    }

    /// A manifest error at `line`.
    pub fn err(&self, line: usize, message: String) -> CohortError {
        CohortError::Manifest {
            path: self.path.into(),
            line,
            message,
        }
    }

    /// The columns other than `taken`, in order.
    pub fn others(&self, taken: &[Option<usize>]) -> Vec<usize> {
        (0..self.cols.len())
            .filter(|&i| !taken.contains(&Some(i)))
            .collect()
    }

    /// `s` as a path: as it is when absolute, else relative to the manifest's folder.
    pub fn resolve(&self, s: &str) -> PathBuf {
        let p = Path::new(s);
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            self.path.parent().unwrap_or(Path::new(".")).join(p)
        }
    }

    /// The named column, if the header has it.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.cols.iter().position(|c| c == name)
    }
}

/// The trimmed tab-separated fields of a table row of `n` columns; a message when the count
/// differs.
pub(crate) fn table_row(line: &str, n: usize) -> Result<Vec<&str>, String> {
    let f: Vec<&str> = line.split('\t').map(str::trim).collect();
    if f.len() != n {
        return Err(format!(
            "has {} tab-separated fields but the header has {n}",
            f.len()
        ));
    }
    Ok(f)
}

/// Whether `id` can name a subject folder: non-empty, not starting with `.`, letters,
/// digits, `-`, `_` and `.` only.
pub(crate) fn valid_id(id: &str) -> bool {
    !id.is_empty()
        && !id.starts_with('.')
        && id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
}

/// The lines of a tab-separated table with their 1-based numbers, blank lines and `#`
/// comments skipped, a Windows line end taken off.
pub(crate) fn table_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_in_any_order_extra_columns_kept_relative_paths_resolved() {
        let text = "# a cohort\nlabel\tid\twhite\tage\tpial\nAD\ts1\tw1.gii\t71\t/abs/p1.gii\n\nCU\ts2\tw2.gii\t68\tp2.gii\n";
        let m = Manifest::parse(text, Path::new("/data/c/cohort.tsv")).unwrap();
        assert_eq!(m.extra_columns, ["age"]);
        assert_eq!(m.subjects.len(), 2);
        let s = &m.subjects[0];
        assert_eq!((s.id.as_str(), s.label.as_deref()), ("s1", Some("AD")));
        assert_eq!(s.pial, Path::new("/abs/p1.gii"));
        assert_eq!(s.white, Path::new("/data/c/w1.gii"));
        assert_eq!(s.extra, [("age".to_string(), "71".to_string())]);
        assert_eq!(m.subjects[1].pial, Path::new("/data/c/p2.gii"));
    }

    #[test]
    fn errors_name_the_line_and_the_fix() {
        let p = Path::new("c.tsv");
        for (text, want) in [
            ("", "header row"),
            ("id\tpial\n", "must name the columns id, pial and white"),
            (
                "id\tpial\twhite\ns1\tp\n",
                "line 2: has 2 tab-separated fields",
            ),
            (
                "id\tpial\twhite\ns1\tp\tw\ns1\tp\tw\n",
                "line 3: id s1 appears twice",
            ),
            ("id\tpial\twhite\n../x\tp\tw\n", "only letters"),
            ("id\tpial\twhite\ns1\t\tw\n", "empty pial path"),
            ("id\tpial\twhite\n", "no subjects"),
        ] {
            let e = Manifest::parse(text, p).unwrap_err().to_string();
            assert!(e.contains(want), "{text:?}: {e}");
            assert!(e.contains("c.tsv"), "{e}");
        }
    }
}
