//! `render` and `view` from the command line: pictures of real files, the same bytes twice,
//! and malformed inputs giving one clear error and no file.
mod common;

use common::{data, err, ok, run};
use spdeshape_io::{write, Data, WriteOptions};
use spdeshape_mesh::{Field, Fields};

#[test]
fn render_writes_the_same_png_twice_and_view_a_page() {
    let d = tempfile::tempdir().unwrap();
    let pial = data("fsaverage5/pial_left.gii.gz");
    let thick = data("fsaverage5/thick_left.gii.gz");
    let (a, b) = (d.path().join("a.png"), d.path().join("b.png"));
    for out in [&a, &b] {
        let o = ok(&run(&[
            &"render",
            &pial,
            &"--fields",
            &thick,
            &"--units",
            &"mm",
            &"--size",
            &"400x300",
            &"-o",
            out,
        ]));
        assert!(o.contains("coloured by"), "{o}");
    }
    let (pa, pb) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert_eq!(pa, pb);
    assert_eq!(&pa[1..4], b"PNG");
    let html = d.path().join("v.html");
    ok(&run(&[&"view", &pial, &"--fields", &thick, &"-o", &html]));
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("spdeshape-data") && page.contains("three 0."));
}

#[test]
fn malformed_inputs_give_one_error_and_no_file() {
    let d = tempfile::tempdir().unwrap();
    let pial = data("fsaverage5/pial_left.gii.gz");
    let short = d.path().join("short.npy");
    let mut f = Fields::new(10, true);
    f.insert(Field::scalar("t", vec![1.0; 10])).unwrap();
    write(&short, &Data::Fields(f), &WriteOptions::default()).unwrap();
    let nan = d.path().join("nan.npy");
    let mut f = Fields::new(10242, true);
    f.insert(Field::scalar("t", vec![f64::NAN; 10242])).unwrap();
    write(&nan, &Data::Fields(f), &WriteOptions::default()).unwrap();
    let lm = d.path().join("lm.tsv");
    std::fs::write(&lm, "order\tvertex\tvariance\n0\t5\t1\n1\t99999\t0.5\n").unwrap();
    let thick = data("fsaverage5/thick_left.gii.gz");
    let png = d.path().join("out.png");
    let html = d.path().join("out.html");
    for (cmd, extra, expect) in [
        (
            "render",
            vec![&"--fields" as &dyn AsRef<std::ffi::OsStr>, &short],
            "10 rows",
        ),
        ("view", vec![&"--fields", &short], "10 rows"),
        ("render", vec![&"--fields", &nan], "NaN at every vertex"),
        ("view", vec![&"--fields", &nan], "NaN at every vertex"),
        (
            "render",
            vec![&"--landmarks", &lm],
            "row 2: landmark vertex 99999",
        ),
        (
            "view",
            vec![&"--landmarks", &lm],
            "row 2: landmark vertex 99999",
        ),
        (
            "render",
            vec![&"--field", &"nope"],
            "no point field \"nope\"",
        ),
        ("render", vec![&"--cut", &"x=0"], "--cut needs a tet mesh"),
        (
            "render",
            vec![&"--fields", &thick, &"--range", &"3,1"],
            "finite A < B",
        ),
        ("render", vec![&"--size", &"10x10"], "outside 64..16384"),
    ] {
        let out: &dyn AsRef<std::ffi::OsStr> = if cmd == "render" { &png } else { &html };
        let mut args: Vec<&dyn AsRef<std::ffi::OsStr>> = vec![&cmd, &pial];
        args.extend(extra);
        args.extend([&"-o" as &dyn AsRef<std::ffi::OsStr>, out]);
        let e = err(&run(&args));
        assert!(e.contains(expect), "{cmd}: {e}");
        assert!(!png.exists() && !html.exists(), "{cmd} left a file");
    }
    let leftovers: Vec<_> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(leftovers.len(), 3, "{leftovers:?}");
}
