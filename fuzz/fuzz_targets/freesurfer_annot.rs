#![no_main]
//! Any bytes given to the FreeSurfer annotation parser must give an annotation or an error,
//! never a panic or a hang.
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = spdeshape_io::parse_annot(data);
});
