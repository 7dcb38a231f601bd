//! The malformed-file corpus (`tests/data/malformed`, made by its `make.py`): every file must
//! be refused with an error that names the file, the line or byte, and what is wrong. Then a
//! mutation sweep over real fixtures: truncated and corrupted copies must give errors, never
//! panics.
use std::path::PathBuf;

use spdeshape_io::{parse, read, Format, ReadOptions};

fn data_dir() -> PathBuf {
    spdeshape_testkit::data("")
}

#[test]
fn every_malformed_file_gives_its_error() {
    let dir = data_dir().join("malformed");
    let table = std::fs::read_to_string(dir.join("EXPECTED.tsv")).unwrap();
    let mut n = 0;
    let mut bad = Vec::new();
    for line in table.lines().skip(1) {
        let cols: Vec<&str> = line.split('\t').collect();
        let (file, loc, msg) = (cols[0], cols[1], cols[2]);
        n += 1;
        let text = match read(&dir.join(file), &ReadOptions::default()) {
            Ok(_) => {
                bad.push(format!("{file}: read without error"));
                continue;
            }
            Err(e) => e.to_string(),
        };
        let ok = text.contains(file)
            && (loc == "-" || text.contains(&loc.to_string()))
            && text.contains(msg)
            && !text.contains('\n');
        if !ok {
            bad.push(format!("{file}: expected [{loc}] \"{msg}\" in: {text}"));
        }
    }
    assert!(
        bad.is_empty(),
        "{} of {n} cases failed:\n{}",
        bad.len(),
        bad.join("\n")
    );
    assert!(n >= 50, "corpus has {n} cases");
}

use spdeshape_testkit::{rng, Rng};

#[test]
fn mutated_fixtures_never_panic() {
    let d = data_dir();
    let cases: &[(&str, Format)] = &[
        ("cgal/bones.off", Format::Off),
        ("cgal/colored_tetra.ply", Format::Ply),
        ("pyvista/pyvista_ant.ply", Format::Ply),
        ("cgal/hippo1.ply", Format::Ply),
        ("cgal/sphere.stl", Format::Stl),
        ("pyvista/pyvista_hexbeam.vtk", Format::Vtk),
        ("cgal_tet/sphere_demo.mesh", Format::Medit),
        ("nibabel/ascii.gii", Format::Gifti),
        ("nibabel/rh.aparc.annot.gii", Format::Gifti),
        ("fsaverage5/thick_left.gii.gz", Format::Gifti),
        ("cgal/kitten.xyz", Format::Xyz),
    ];
    let mut rng = rng(42);
    let mut errors = 0usize;
    let mut total = 0usize;
    for (name, fmt) in cases {
        let bytes = std::fs::read(d.join(name)).unwrap();
        // Gzip fixtures are mutated after decompression, where the parser sees them.
        let bytes = if bytes.starts_with(&[0x1f, 0x8b]) {
            use std::io::Read;
            let mut out = Vec::new();
            flate2::read::GzDecoder::new(&bytes[..])
                .read_to_end(&mut out)
                .unwrap();
            out
        } else {
            bytes
        };
        for k in 0..40 {
            let mut b = bytes.clone();
            if k % 2 == 0 {
                let cut = (rng.random::<u32>() as usize) % b.len();
                b.truncate(cut);
            } else {
                for _ in 0..1 + k % 5 {
                    let at = (rng.random::<u32>() as usize) % b.len();
                    b[at] = rng.random::<u32>() as u8;
                }
            }
            total += 1;
            if parse(&b, *fmt, &ReadOptions::default()).is_err() {
                errors += 1;
            }
        }
    }
    // Most truncations must be caught (not all mutations make a file invalid).
    assert!(
        errors * 3 > total,
        "{errors} of {total} mutated files were refused"
    );
}

#[test]
fn generated_freesurfer_and_vtu_mutations_never_panic() {
    use spdeshape_io::{write, Data, Encoding, WriteOptions};
    use spdeshape_mesh::{Field, TetMesh};
    let dir = tempfile::tempdir().unwrap();
    let v = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let mut t = TetMesh::new(v, vec![[0, 1, 2, 3]]).unwrap();
    t.point_fields_mut()
        .insert(Field::scalar("h", vec![0.0, 1.0, 2.0, 3.0]))
        .unwrap();
    let mut rng = rng(7);
    for (name, fmt, enc) in [
        ("t.vtu", Format::Vtu, Encoding::Binary),
        ("t.vtu", Format::Vtu, Encoding::Ascii),
        ("t.vtk", Format::Vtk, Encoding::Default),
        ("t.npy", Format::Npy, Encoding::Default),
    ] {
        let p = dir.path().join(name);
        let data = if fmt == Format::Npy {
            Data::Fields(t.point_fields().clone())
        } else {
            Data::Tet(t.clone())
        };
        write(
            &p,
            &data,
            &WriteOptions {
                format: None,
                encoding: enc,
            },
        )
        .unwrap();
        let bytes = std::fs::read(&p).unwrap();
        for cut in 0..bytes.len() {
            let _ = parse(&bytes[..cut], fmt, &ReadOptions::default());
        }
        for _ in 0..200 {
            let mut b = bytes.clone();
            let at = (rng.random::<u32>() as usize) % b.len();
            b[at] = rng.random::<u32>() as u8;
            let _ = parse(&b, fmt, &ReadOptions::default());
        }
    }
}
