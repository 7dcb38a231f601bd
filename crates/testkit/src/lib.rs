//! Helpers shared by spdeshape's tests (a dev-dependency only).
//!
//! * [`rng`]: the one seeded generator of the project (ChaCha8, as the library uses for
//!   its own seeded choices), so every test's random input is reproducible from its seed;
//! * [`data`]: a file of the repository's fixture folder `tests/data` (origins and licences
//!   in `tests/data/README.md`);
//! * [`program`], [`tetgen`], [`chromium`]: the external programs some tests run; a test
//!   that needs a missing one prints one line saying so and returns (CI installs both).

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

/// The program `name` (the path in the variable `env` when set, else `name` on the `PATH`),
/// or `None` after printing one line: the test `test` is skipped and how to install it.
pub fn program(name: &str, env: &str, test: &str, install: &str) -> Option<PathBuf> {
    if let Some(p) = std::env::var_os(env) {
        let p = PathBuf::from(p);
        if p.is_file() {
            return Some(p);
        }
    }
    let found = std::env::var_os("PATH")
        .into_iter()
        .flat_map(|p| std::env::split_paths(&p).collect::<Vec<_>>())
        .map(|d| d.join(name))
        .find(|p| p.is_file());
    if found.is_none() {
        eprintln!("skipped {test}: {name} is not installed ({install}, or set {env})");
    }
    found
}

/// TetGen for the test `test` ([`program`]).
pub fn tetgen(test: &str) -> Option<PathBuf> {
    program("tetgen", "SPDESHAPE_TETGEN", test, "apt-get install tetgen")
}

/// Chromium for the test `test` ([`program`]).
pub fn chromium(test: &str) -> Option<PathBuf> {
    program(
        "chromium",
        "SPDESHAPE_CHROMIUM",
        test,
        "apt-get install chromium",
    )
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
