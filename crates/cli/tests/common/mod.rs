//! The harness shared by the binary's end-to-end tests.
#![allow(dead_code)] // each test file uses its own subset

use std::process::{Command, Output};

#[allow(unused_imports)] // not every test file reads fixtures
pub use spdeshape_testkit::data;

/// Runs the `spdeshape` binary.
pub fn run(args: &[&dyn AsRef<std::ffi::OsStr>]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_spdeshape"));
    for a in args {
        c.arg(a);
    }
    c.output().expect("run spdeshape")
}

/// Asserts success; the standard output.
pub fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// A failure prints exactly one line, starting with "error:".
pub fn err(out: &Output) -> String {
    assert!(!out.status.success(), "should have failed");
    let e = String::from_utf8(out.stderr.clone()).unwrap();
    assert_eq!(e.lines().count(), 1, "one line: {e}");
    assert!(e.starts_with("error: "), "{e}");
    e
}
