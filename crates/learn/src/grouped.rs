//! The grouped tHFS (docs/math.md §3): subject vectors cut into segments, a dictionary
//! learned by SCC over all (subject, segment) samples of the training subjects, every
//! subject's segments coded under that dictionary.
use crate::scc::{encode, scc, SccParams};
use crate::LearnError;
use faer::{Mat, MatRef};

/// How a subject's segment codes become one feature vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pooling {
    /// The `segments` codes concatenated (`segments × atoms` values; the default).
    Concat,
    /// The largest `|code|` of each atom over the segments (`atoms` values).
    Max,
}

spdeshape_names::named!(Pooling, "pooling" {
    Pooling::Concat => "concat": "The segment codes concatenated",
    Pooling::Max => "max": "The largest |code| per atom",
});

/// Settings of the grouped tHFS (docs/math.md §3).
#[derive(Clone, Debug)]
pub struct GroupedParams {
    /// Segments per subject vector (default 5).
    pub segments: usize,
    /// Dictionary atoms (default 4 × the segment length).
    pub atoms: Option<usize>,
    /// How codes are pooled.
    pub pooling: Pooling,
    /// SCC settings.
    pub scc: SccParams,
}

impl Default for GroupedParams {
    fn default() -> Self {
        GroupedParams {
            segments: 5,
            atoms: None,
            pooling: Pooling::Concat,
            scc: SccParams::default(),
        }
    }
}

/// A dictionary learned on some subjects, ready to code any subject.
#[derive(Clone, Debug)]
pub struct GroupedModel {
    /// `segment length by atoms`, unit-norm columns.
    pub dictionary: Mat<f64>,
    /// The settings it was learned with (`scc.atoms` resolved).
    pub params: GroupedParams,
    /// SCC's objective after each epoch.
    pub objective: Vec<f64>,
}

impl GroupedModel {
    /// Learns the dictionary from the rows of `subjects` (`n by P`, `P` divisible by
    /// `segments`): each row is cut into `segments` contiguous pieces of length `P/segments`
    /// and every (subject, piece) is one SCC sample.
    ///
    /// # Errors
    /// [`LearnError::Parameter`] for `P` not divisible by `segments`, no subjects, or SCC's
    /// own parameter errors.
    pub fn fit(subjects: MatRef<'_, f64>, params: &GroupedParams) -> Result<Self, LearnError> {
        let len = segment_len(subjects.ncols(), params.segments)?;
        let q = params.segments;
        let samples = Mat::<f64>::from_fn(len, subjects.nrows() * q, |i, j| {
            subjects[(j / q, (j % q) * len + i)]
        });
        let mut p = params.clone();
        p.scc.atoms = params.atoms.unwrap_or(4 * len);
        p.atoms = Some(p.scc.atoms);
        let res = scc(samples.as_ref(), &p.scc)?;
        Ok(GroupedModel {
            dictionary: res.dictionary,
            params: p,
            objective: res.objective,
        })
    }

    /// The feature rows of `subjects` (`m by P`): each segment coded by [`encode`] under the
    /// learned dictionary, pooled as the settings say.
    ///
    /// # Errors
    /// [`LearnError::Parameter`] when `P` differs from the training subjects'.
    pub fn transform(&self, subjects: MatRef<'_, f64>) -> Result<Mat<f64>, LearnError> {
        let q = self.params.segments;
        let len = self.dictionary.nrows();
        if subjects.ncols() != q * len {
            return Err(LearnError::Parameter(format!(
                "the grouped tHFS dictionary was learned on vectors of length {} but these have {}",
                q * len,
                subjects.ncols()
            )));
        }
        let k = self.dictionary.ncols();
        let width = match self.params.pooling {
            Pooling::Concat => q * k,
            Pooling::Max => k,
        };
        let mut out = Mat::<f64>::zeros(subjects.nrows(), width);
        for s in 0..subjects.nrows() {
            for g in 0..q {
                let seg: Vec<f64> = (0..len).map(|i| subjects[(s, g * len + i)]).collect();
                let z = encode(self.dictionary.as_ref(), &seg, &self.params.scc);
                for (a, v) in z.into_iter().enumerate() {
                    match self.params.pooling {
                        Pooling::Concat => out[(s, g * k + a)] = v,
                        Pooling::Max => out[(s, a)] = out[(s, a)].max(v.abs()),
                    }
                }
            }
        }
        Ok(out)
    }
}

fn segment_len(p: usize, q: usize) -> Result<usize, LearnError> {
    if q == 0 || p == 0 || p % q != 0 {
        return Err(LearnError::Parameter(format!(
            "grouped tHFS needs subject vectors whose length ({p}) is a positive multiple of the {q} segments"
        )));
    }
    Ok(p / q)
}
