#![no_main]
//! Any bytes given to the Stl parser must give data or an error, never a panic or a hang.
use libfuzzer_sys::fuzz_target;
use spdeshape_io::{parse, Format, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let _ = parse(data, Format::Stl, &ReadOptions::default());
});
