//! Helpers shared by spdeshape's tests (a dev-dependency only).
//!
//! * [`rng`]: the one seeded generator of the project (ChaCha8, as the library uses for
//!   its own seeded choices), so every test's random input is reproducible from its seed;
//! * [`data`]: a file of the repository's fixture folder `tests/data` (origins and licences
//!   in `tests/data/README.md`).

use std::path::PathBuf;

pub use rand::Rng;
use rand::SeedableRng;
pub use rand_chacha::ChaCha8Rng;

/// The seeded generator: the same seed gives the same numbers on every platform.
pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// The path of `rel` inside the repository's `tests/data`.
pub fn data(rel: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data")).join(rel)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_reproduce_and_differ() {
        let a: Vec<f64> = (0..4).map(|_| rng(3).random::<f64>()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        let mut r = rng(3);
        let mut s = rng(4);
        assert_ne!(r.random::<u64>(), s.random::<u64>());
        assert!(data("README.md").exists());
    }
}
