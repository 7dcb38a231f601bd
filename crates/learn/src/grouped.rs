//! The grouped tHFS (docs/math.md §3): subject vectors cut into segments, a dictionary
//! learned by SCC over all (subject, segment) samples, the sparse codes concatenated.
use crate::scc::{scc, SccParams, SccResult};
use crate::LearnError;
use faer::Mat;

/// Settings of the grouped tHFS (docs/math.md §3).
#[derive(Clone, Debug)]
pub struct GroupedParams {
    /// Segments per subject vector (default 5).
    pub segments: usize,
    /// Dictionary atoms (default 4 × the segment length).
    pub atoms: Option<usize>,
    /// SCC settings.
    pub scc: SccParams,
}

impl Default for GroupedParams {
    fn default() -> Self {
        GroupedParams {
            segments: 5,
            atoms: None,
            scc: SccParams::default(),
        }
    }
}

/// The grouped tHFS: each subject vector (all of one length `P`) is cut into `segments`
/// contiguous pieces; every (subject, piece) is an SCC sample; the subject's feature is the
/// concatenation of its pieces' sparse codes (`segments × atoms` values). Returns the
/// features (one row per subject) and the SCC result.
///
/// # Errors
/// [`LearnError::Parameter`] for unequal lengths or a length not divisible by
/// `segments`; SCC's own errors.
pub fn grouped(
    subjects: &[Vec<f64>],
    params: &GroupedParams,
) -> Result<(Vec<Vec<f64>>, SccResult), LearnError> {
    let p = subjects.first().map_or(0, |s| s.len());
    let q = params.segments;
    if q == 0 || p == 0 || p % q != 0 || subjects.iter().any(|s| s.len() != p) {
        return Err(LearnError::Parameter(format!(
            "grouped tHFS needs subject vectors of one length divisible by {q} segments"
        )));
    }
    let len = p / q;
    let atoms = params.atoms.unwrap_or(4 * len);
    let samples = Mat::<f64>::from_fn(len, subjects.len() * q, |i, j| {
        subjects[j / q][(j % q) * len + i]
    });
    let mut sp = params.scc.clone();
    sp.atoms = atoms;
    let res = scc(samples.as_ref(), &sp)?;
    let feats = (0..subjects.len())
        .map(|s| {
            let mut f = Vec::with_capacity(q * atoms);
            for g in 0..q {
                let col = s * q + g;
                f.extend((0..atoms).map(|a| res.codes[(a, col)]));
            }
            f
        })
        .collect();
    Ok((feats, res))
}
