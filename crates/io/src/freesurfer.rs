//! FreeSurfer binary triangle surfaces (`lh.pial`, `lh.white`, ...) and "new" curv files
//! (`lh.thickness`, `lh.curv`, ...). All numbers are big-endian.
//!
//! Surface: magic `FF FF FE`, a "created by" line ended by two newlines, `#V` and `#F`
//! (int32), `#V by 3` float32 coordinates, `#F by 3` int32 indices, then the optional
//! footer: `2 <useRealRAS> 20` (int32) or `20`, followed by the volume geometry lines
//! `valid`, `filename`, `volume`, `voxelsize`, `xras`, `yras`, `zras`, `cras`. Every footer
//! line is kept verbatim as metadata `freesurfer:<key>` (so `cras`, the centre of the
//! scanner RAS, survives a round trip); writing always emits a footer, with FreeSurfer's
//! invalid default geometry (`valid = 0`) when none is known.
use crate::cursor::{read_f32, read_i32, to_index, Bytes, Endian};
use crate::error::{Error, ErrorKind, Location, Result};
use crate::{parts, Data, Raw};
use spdeshape_mesh::{Field, FieldValues};

const E: Endian = Endian::Big;
const KEYS: [&str; 8] = [
    "valid",
    "filename",
    "volume",
    "voxelsize",
    "xras",
    "yras",
    "zras",
    "cras",
];

pub(crate) fn parse_surface(bytes: &[u8]) -> Result<Raw> {
    if !bytes.starts_with(&[0xff, 0xff, 0xfe]) {
        if bytes.starts_with(&[0xff, 0xff, 0xff]) {
            return Err(Error::byte(
                0,
                ErrorKind::Syntax {
                    expected: "a FreeSurfer surface (magic FF FF FE)".into(),
                    found: "a FreeSurfer curv file (magic FF FF FF); read it as per-vertex data"
                        .into(),
                },
            ));
        }
        return Err(Error::byte(
            0,
            ErrorKind::Syntax {
                expected: "the FreeSurfer triangle-surface magic FF FF FE".into(),
                found: format!("{:02X?}", &bytes[..bytes.len().min(3)]),
            },
        ));
    }
    let end = bytes[3..]
        .windows(2)
        .position(|w| w == b"\n\n")
        .map(|p| p + 3)
        .ok_or_else(|| {
            Error::byte(
                3,
                ErrorKind::Truncated {
                    what: "the \"created by\" line (it must end with two newlines)".into(),
                },
            )
        })?;
    let mut raw = Raw::default();
    raw.metadata.insert(
        "freesurfer:created_by".into(),
        String::from_utf8_lossy(&bytes[3..end]).trim().to_string(),
    );
    let mut c = Bytes::at(bytes, end + 2);
    let nv = read_i32(&mut c, E, "the vertex count")?;
    let nf = read_i32(&mut c, E, "the face count")?;
    if nv < 0 || nf < 0 {
        return Err(Error::byte(
            end as u64 + 2,
            ErrorKind::Syntax {
                expected: "non-negative vertex and face counts".into(),
                found: format!("{nv} and {nf}"),
            },
        ));
    }
    let (nv, nf) = (nv as usize, nf as usize);
    c.check_count(nv as u64, 12, "vertices")?;
    c.check_count(
        nv as u64 * 12 + nf as u64 * 12,
        1,
        "bytes of vertices and faces",
    )?;
    raw.vertices.reserve(nv);
    for i in 0..nv {
        let at = c.pos() as u64;
        let p = [
            read_f32(&mut c, E, "a vertex")? as f64,
            read_f32(&mut c, E, "a vertex")? as f64,
            read_f32(&mut c, E, "a vertex")? as f64,
        ];
        if !p.iter().all(|x| x.is_finite()) {
            return Err(Error::byte(
                at,
                ErrorKind::NonFinite {
                    what: format!("vertex {i}"),
                },
            ));
        }
        raw.vertices.push(p);
    }
    raw.tris.reserve(nf);
    for f in 0..nf {
        let mut t = [0u32; 3];
        for (k, slot) in t.iter_mut().enumerate() {
            let at = c.loc();
            let i = read_i32(&mut c, E, "a face")?;
            *slot = to_index(i as i64, nv, || format!("face {f} corner {k}"), at)?;
        }
        raw.tris.push(t);
    }
    // Optional volume-geometry footer.
    if c.remaining() >= 4 {
        let at = c.pos() as u64;
        let mut tag = read_i32(&mut c, E, "the footer tag")?;
        if tag == 2 && c.remaining() >= 8 {
            let real_ras = read_i32(&mut c, E, "useRealRAS")?;
            raw.metadata
                .insert("freesurfer:useRealRAS".into(), real_ras.to_string());
            tag = read_i32(&mut c, E, "the footer tag")?;
        }
        if tag == 20 {
            let rest = &bytes[c.pos()..];
            let mut lines = rest.split(|&b| b == b'\n');
            for key in KEYS {
                let line = lines.next().unwrap_or(b"");
                let line = String::from_utf8_lossy(line);
                let (k, v) = line.split_once('=').ok_or_else(|| {
                    Error::byte(
                        at,
                        ErrorKind::Syntax {
                            expected: format!("the footer line \"{key} = ...\""),
                            found: crate::cursor::quote(&line),
                        },
                    )
                })?;
                if k.trim() != key && !(key == "cras" && k.trim() == "c_ras") {
                    return Err(Error::byte(
                        at,
                        ErrorKind::Syntax {
                            expected: format!("the footer key {key}"),
                            found: crate::cursor::quote(k.trim()),
                        },
                    ));
                }
                raw.metadata
                    .insert(format!("freesurfer:{key}"), v.trim().to_string());
            }
        } else {
            raw.notes.push(format!(
                "unknown data after the faces (tag {tag}) was not read"
            ));
        }
    }
    Ok(raw)
}

pub(crate) fn write_surface(data: &Data) -> Result<Vec<u8>> {
    let m = match data {
        Data::Tri(m) => m,
        _ => {
            return Err(Error::cannot_hold(format!(
                "a FreeSurfer surface holds a triangle mesh, but this data is a {}",
                data.kind_name()
            )))
        }
    };
    let (v, f, _) = parts(data);
    let mut out = vec![0xff, 0xff, 0xfe];
    let created = m
        .metadata
        .get("freesurfer:created_by")
        .cloned()
        .unwrap_or_else(|| "created by spdeshape".into());
    out.extend_from_slice(created.replace('\n', " ").as_bytes());
    out.extend_from_slice(b"\n\n");
    out.extend_from_slice(&(v.len() as i32).to_be_bytes());
    out.extend_from_slice(&(f.len() as i32).to_be_bytes());
    for p in v {
        for x in p {
            out.extend_from_slice(&(*x as f32).to_be_bytes());
        }
    }
    for t in f {
        for &i in t {
            out.extend_from_slice(&(i as i32).to_be_bytes());
        }
    }
    let real_ras: i32 = m
        .metadata
        .get("freesurfer:useRealRAS")
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    for tag in [2, real_ras, 20] {
        out.extend_from_slice(&tag.to_be_bytes());
    }
    let defaults = [
        "0  # volume info invalid",
        "",
        "0 0 0",
        "1 1 1",
        "-1 0 0",
        "0 0 -1",
        "0 1 0",
        "0 0 0",
    ];
    for (key, default) in KEYS.iter().zip(defaults) {
        let val = m
            .metadata
            .get(&format!("freesurfer:{key}"))
            .map(|s| s.as_str())
            .unwrap_or(default);
        out.extend_from_slice(format!("{key:<6} = {val}\n").as_bytes());
    }
    Ok(out)
}

pub(crate) fn parse_curv(bytes: &[u8]) -> Result<Vec<Field>> {
    if !bytes.starts_with(&[0xff, 0xff, 0xff]) {
        return Err(Error::byte(
            0,
            ErrorKind::Syntax {
                expected:
                    "the FreeSurfer curv magic FF FF FF (old-format curv files are not supported)"
                        .into(),
                found: format!("{:02X?}", &bytes[..bytes.len().min(3)]),
            },
        ));
    }
    let mut c = Bytes::at(bytes, 3);
    let nv = read_i32(&mut c, E, "the vertex count")?;
    let _nf = read_i32(&mut c, E, "the face count")?;
    let per = read_i32(&mut c, E, "the values per vertex")?;
    if nv < 0 || per != 1 {
        return Err(Error::byte(
            3,
            ErrorKind::Syntax {
                expected: "a non-negative vertex count and 1 value per vertex".into(),
                found: format!("{nv} vertices, {per} values per vertex"),
            },
        ));
    }
    c.check_count(nv as u64, 4, "values")?;
    let mut v = Vec::with_capacity(nv as usize);
    for _ in 0..nv {
        v.push(read_f32(&mut c, E, "a value")? as f64);
    }
    Ok(vec![Field::scalar("curv", v)])
}

pub(crate) fn write_curv(data: &Data) -> Result<Vec<u8>> {
    let scalars: Vec<&Field> = data
        .point_fields()
        .iter()
        .filter(|f| matches!(f.values, FieldValues::Scalar(_)))
        .collect();
    let [field] = scalars.as_slice() else {
        return Err(Error::cannot_hold(format!(
            "a FreeSurfer curv file holds exactly one per-vertex scalar, but this data has {}; pick one field",
            scalars.len()
        )));
    };
    let nf = match data {
        Data::Tri(m) => m.n_faces(),
        _ => 0,
    };
    let vals = field.values.as_slice();
    let mut out = vec![0xff, 0xff, 0xff];
    out.extend_from_slice(&(vals.len() as i32).to_be_bytes());
    out.extend_from_slice(&(nf as i32).to_be_bytes());
    out.extend_from_slice(&1i32.to_be_bytes());
    for x in vals {
        out.extend_from_slice(&(*x as f32).to_be_bytes());
    }
    Ok(out)
}

/// A FreeSurfer ASCII label of `vertices` at `positions` (one per vertex), value 0, as
/// `mri_label2label` and `recon-all` write `lh.cortex.label`.
pub(crate) fn label_bytes(
    vertices: &[u32],
    positions: &[spdeshape_mesh::Point],
    subject: &str,
) -> Vec<u8> {
    let mut s = format!(
        "#!ascii label  , from subject {subject} vox2ras=TkReg\n{}\n",
        vertices.len()
    );
    for (&v, p) in vertices.iter().zip(positions) {
        s.push_str(&format!(
            "{v}  {:.3}  {:.3}  {:.3} 0.0000000000\n",
            p[0], p[1], p[2]
        ));
    }
    s.into_bytes()
}

/// Parses a FreeSurfer ASCII label (`#!ascii label ...`, a count line, then one
/// `vertex x y z value` line per vertex): the 0-based vertex indices, in file order.
pub(crate) fn parse_label(bytes: &[u8]) -> Result<Vec<u32>> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        Error::byte(
            e.valid_up_to() as u64,
            ErrorKind::Syntax {
                expected: "an ASCII FreeSurfer label".into(),
                found: "bytes that are not text".into(),
            },
        )
    })?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with('#') && !l.trim().is_empty());
    let (ln, head) = lines.next().ok_or_else(|| {
        Error::new(ErrorKind::Truncated {
            what: "the vertex count line".into(),
        })
    })?;
    let count: u64 = head.trim().parse().map_err(|_| {
        Error::syntax(
            Location::Line(ln + 1),
            "the number of label vertices",
            head.trim(),
        )
    })?;
    // A label line has at least 9 bytes ("0 0 0 0 0").
    let max = (bytes.len() / 9) as u64;
    if count > max {
        return Err(Error::line(
            ln + 1,
            ErrorKind::CountTooLarge {
                what: "label vertices".into(),
                count,
                max,
            },
        ));
    }
    let mut out = Vec::with_capacity(count as usize);
    for (i, l) in lines.by_ref().take(count as usize) {
        let t: Vec<&str> = l.split_whitespace().collect();
        if t.len() < 5 {
            return Err(Error::syntax(
                Location::Line(i + 1),
                "'vertex x y z value'",
                l.trim(),
            ));
        }
        let v: u32 = t[0].parse().map_err(|_| {
            Error::syntax(Location::Line(i + 1), "a non-negative vertex number", t[0])
        })?;
        out.push(v);
    }
    if out.len() as u64 != count {
        return Err(Error::new(ErrorKind::Truncated {
            what: format!("the label: {} of {count} vertex lines", out.len()),
        }));
    }
    Ok(out)
}

#[cfg(test)]
mod label_tests {
    use super::parse_label;

    #[test]
    fn label_reads_and_rejects() {
        let ok = b"#!ascii label  , from subject fsaverage5 vox2ras=TkReg\n3\n5  1.0 2.0 3.0 0.000\n7 0 0 0 0\n9 0 0 0 1\n";
        assert_eq!(parse_label(ok).unwrap(), vec![5, 7, 9]);
        let short = b"#!ascii label\n2\n5 1 2 3 0\n";
        assert!(parse_label(short)
            .unwrap_err()
            .to_string()
            .contains("1 of 2"));
        let huge = b"#!ascii label\n99999999\n5 1 2 3 0\n";
        assert!(parse_label(huge).is_err());
        let bad = b"#!ascii label\n1\n-5 1 2 3 0\n";
        assert!(parse_label(bad).unwrap_err().to_string().contains("line 3"));
    }
}

/// A FreeSurfer annotation (`lh.aparc.annot`): per vertex an index into `names` (`-1`: no
/// region), and each region's name and colour, the regions in the order of their
/// colour-table indices (unused indices of a sparse table take no place).
#[derive(Clone, Debug, PartialEq)]
pub struct Annotation {
    /// Per vertex (in vertex order), the region index or -1.
    pub labels: Vec<i32>,
    /// Region names, in colour-table order.
    pub names: Vec<String>,
    /// Region colours `[r, g, b, transparency]`.
    pub colors: Vec<[i32; 4]>,
}

/// Parses a FreeSurfer `.annot` (big-endian: the vertex count, `(vertex, value)` pairs, a
/// colour-table flag, then an old-format table (entry count, name, `(name, r, g, b, t)` per
/// entry) or a new-format one (`-2`, the largest index, name, entry count, `(index, name, r,
/// g, b, t)` per entry)). A vertex's value is its region's packed colour
/// `r + 256 g + 65536 b`; values matching no entry, and 0, are no region (-1), as nibabel
/// reads them.
pub(crate) fn parse_annot(bytes: &[u8]) -> Result<Annotation> {
    let mut c = Bytes::new(bytes);
    let nv = read_i32(&mut c, E, "the vertex count")?;
    if nv < 0 {
        return Err(Error::byte(
            0,
            ErrorKind::Syntax {
                expected: "a non-negative vertex count".into(),
                found: nv.to_string(),
            },
        ));
    }
    c.check_count(nv as u64, 8, "vertex entries")?;
    let mut pairs = Vec::with_capacity(nv as usize);
    for _ in 0..nv {
        let at = c.pos();
        let v = read_i32(&mut c, E, "a vertex number")?;
        let x = read_i32(&mut c, E, "an annotation value")?;
        if v < 0 || v >= nv {
            return Err(Error::byte(
                at as u64,
                ErrorKind::Syntax {
                    expected: format!("a vertex number below the count {nv}"),
                    found: v.to_string(),
                },
            ));
        }
        pairs.push((v as usize, x));
    }
    let flag_at = c.pos();
    if read_i32(&mut c, E, "the colour-table flag")? == 0 {
        return Err(Error::byte(
            flag_at as u64,
            ErrorKind::Syntax {
                expected: "a colour table (flag 1): the region names are in it".into(),
                found: "no colour table".into(),
            },
        ));
    }
    let string = |c: &mut Bytes<'_>, what: &str| -> Result<String> {
        let at = c.pos();
        let len = read_i32(c, E, what)?;
        if len < 0 {
            return Err(Error::byte(
                at as u64,
                ErrorKind::Syntax {
                    expected: format!("a non-negative length of {what}"),
                    found: len.to_string(),
                },
            ));
        }
        c.check_count(len as u64, 1, what)?;
        let b = c.take(len as usize, what)?;
        Ok(String::from_utf8_lossy(b)
            .trim_end_matches('\0')
            .to_string())
    };
    let version_at = c.pos();
    let n_or_version = read_i32(&mut c, E, "the colour-table entry count or version")?;
    let mut entries: Vec<(usize, String, [i32; 4])> = Vec::new();
    let rgbt = |c: &mut Bytes<'_>| -> Result<[i32; 4]> {
        Ok([
            read_i32(c, E, "a red value")?,
            read_i32(c, E, "a green value")?,
            read_i32(c, E, "a blue value")?,
            read_i32(c, E, "a transparency")?,
        ])
    };
    let size = if n_or_version > 0 {
        let n = n_or_version;
        string(&mut c, "the colour table's file name")?;
        c.check_count(n as u64, 20, "colour-table entries")?;
        for i in 0..n as usize {
            let name = string(&mut c, "a region name")?;
            entries.push((i, name, rgbt(&mut c)?));
        }
        n as usize
    } else if n_or_version == -2 {
        let at = c.pos();
        let max = read_i32(&mut c, E, "the largest region index")?;
        string(&mut c, "the colour table's file name")?;
        let n = read_i32(&mut c, E, "the colour-table entry count")?;
        if max < 0 || n < 0 {
            return Err(Error::byte(
                at as u64,
                ErrorKind::Syntax {
                    expected: "non-negative table sizes".into(),
                    found: format!("largest index {max}, {n} entries"),
                },
            ));
        }
        c.check_count(n as u64, 24, "colour-table entries")?;
        for _ in 0..n {
            let at = c.pos();
            let idx = read_i32(&mut c, E, "a region index")?;
            if idx < 0 || idx >= max {
                return Err(Error::byte(
                    at as u64,
                    ErrorKind::Syntax {
                        expected: format!("a region index below {max}"),
                        found: idx.to_string(),
                    },
                ));
            }
            let name = string(&mut c, "a region name")?;
            entries.push((idx as usize, name, rgbt(&mut c)?));
        }
        n as usize
    } else {
        return Err(Error::byte(
            version_at as u64,
            ErrorKind::Syntax {
                expected: "a colour-table entry count, or -2 for the new format".into(),
                found: n_or_version.to_string(),
            },
        ));
    };
    // The entries in index order, one position each: the header's largest index is not
    // bounded by the bytes, so it sizes nothing (indices may be sparse).
    debug_assert!(entries.len() <= size);
    entries.sort_by_key(|e| e.0);
    entries.dedup_by_key(|e| e.0);
    let mut names = Vec::with_capacity(entries.len());
    let mut colors = Vec::with_capacity(entries.len());
    let mut by_value: std::collections::HashMap<i64, i32> = Default::default();
    for (pos, (_, name, col)) in entries.into_iter().enumerate() {
        // In i64: a malformed colour must not overflow.
        let packed = i64::from(col[0]) + i64::from(col[1]) * 256 + i64::from(col[2]) * 65536;
        by_value.entry(packed).or_insert(pos as i32);
        names.push(name);
        colors.push(col);
    }
    let mut labels = vec![-1i32; nv as usize];
    for (v, x) in pairs {
        if x != 0 {
            labels[v] = by_value.get(&i64::from(x)).copied().unwrap_or(-1);
        }
    }
    Ok(Annotation {
        labels,
        names,
        colors,
    })
}

#[cfg(test)]
mod annot_tests {
    use super::*;

    fn be(v: &[i32]) -> Vec<u8> {
        v.iter().flat_map(|x| x.to_be_bytes()).collect()
    }

    #[test]
    fn a_malformed_colour_table_is_read_or_refused_without_overflow_or_huge_tables() {
        // 1 vertex of value 5; new-format table claiming 2^31 - 1 regions with one entry
        // whose colour overflows 32 bits when packed.
        let mut b = be(&[1, 0, 5, 1, -2, i32::MAX, 0, 1, 0, 1]);
        b.push(b'x');
        b.extend(be(&[i32::MAX, i32::MAX, i32::MAX, 0]));
        let a = parse_annot(&b).unwrap();
        assert_eq!((a.names.len(), a.labels.as_slice()), (1, &[-1][..]));
        // A sparse table: one entry at index 134,217,746 of a table said to hold 805 million.
        let mut b = be(&[0, 1, -2, 0x3000_0000, 0, 1, 0x0800_0012, 1]);
        b.push(b'y');
        b.extend(be(&[1, 2, 3, 0]));
        let a = parse_annot(&b).unwrap();
        assert_eq!(a.names, ["y"]);
        // A count beyond the bytes is an error before any allocation.
        let e = parse_annot(&be(&[1, 0, 5, 1, 1_000_000_000, 0])).unwrap_err();
        assert!(e.to_string().contains("byte"), "{e}");
    }
}
