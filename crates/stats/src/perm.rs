//! Permutations of the subjects (docs/math.md §15.2).
//!
//! A permutation `π` gives the Freedman–Lane data `y*_i = r_{π(i)} + ŷ_i`. Two subjects with
//! the same design row are interchangeable (swapping their residuals gives the same fit), so
//! the distinct permutations are the assignments of residuals to the classes of identical
//! rows: `∏_blocks n_b! / ∏_classes m_c!` of them, within exchangeability blocks (a subject's
//! residual only moves inside its block). When at least as many permutations are asked for as
//! there are distinct ones, all of them are enumerated, each once, the identity first;
//! otherwise the identity and `N − 1` random ones (Fisher–Yates within each block, ChaCha8
//! from the seed), as PALM draws them.
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::StatsError;

/// The permutations of a test.
#[derive(Clone, Debug, PartialEq)]
pub struct Permutations {
    /// Each a map `i -> π(i)`; the first is the identity.
    pub list: Vec<Vec<u32>>,
    /// Whether `list` is every distinct permutation.
    pub exhaustive: bool,
    /// How many distinct permutations there are (saturating).
    pub distinct: u128,
}

fn factorial_ratio(counts: &[usize]) -> u128 {
    // n! / ∏ m_c! as a product of binomials, saturating.
    let mut total: u128 = 1;
    let mut n = 0usize;
    for &m in counts {
        for i in 1..=m {
            n += 1;
            // total *= n / i, exactly: multiply then divide (binomial steps are integral).
            total = match total.checked_mul(n as u128) {
                Some(t) => t / i as u128,
                None => return u128::MAX,
            };
        }
    }
    total
}

impl Permutations {
    /// `count` permutations of `n` subjects whose design-row classes are `class` (equal
    /// classes are interchangeable) within the exchangeability `blocks` (`None`: one block),
    /// from `seed`.
    ///
    /// # Errors
    /// `count` of 0, or inputs of other lengths than `n`.
    pub fn new(
        class: &[usize],
        blocks: Option<&[usize]>,
        count: usize,
        seed: u64,
    ) -> Result<Permutations, StatsError> {
        let n = class.len();
        if count == 0 {
            return Err(StatsError::Setting(
                "at least 1 permutation (the identity) is needed".into(),
            ));
        }
        let blocks: Vec<usize> = match blocks {
            Some(b) if b.len() != n => {
                return Err(StatsError::Setting(format!(
                    "{} block labels for {n} subjects",
                    b.len()
                )))
            }
            Some(b) => b.to_vec(),
            None => vec![0; n],
        };
        let mut ids: Vec<usize> = blocks.clone();
        ids.sort_unstable();
        ids.dedup();
        // Members of each block, ascending.
        let members: Vec<Vec<usize>> = ids
            .iter()
            .map(|&b| (0..n).filter(|&i| blocks[i] == b).collect())
            .collect();
        let mut distinct: u128 = 1;
        for m in &members {
            let mut cls: Vec<usize> = m.iter().map(|&i| class[i]).collect();
            cls.sort_unstable();
            let mut counts = Vec::new();
            let mut i = 0;
            while i < cls.len() {
                let j = (i..cls.len())
                    .find(|&j| cls[j] != cls[i])
                    .unwrap_or(cls.len());
                counts.push(j - i);
                i = j;
            }
            distinct = distinct.saturating_mul(factorial_ratio(&counts));
        }
        let identity: Vec<u32> = (0..n as u32).collect();
        if (count as u128) >= distinct {
            let list = enumerate(class, &members, n);
            return Ok(Permutations {
                list,
                exhaustive: true,
                distinct,
            });
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut list = vec![identity];
        while list.len() < count {
            let mut pi: Vec<u32> = (0..n as u32).collect();
            for m in &members {
                for k in (1..m.len()).rev() {
                    let j = rng.random_range(0..=k);
                    pi.swap(m[k], m[j]);
                }
            }
            list.push(pi);
        }
        Ok(Permutations {
            list,
            exhaustive: false,
            distinct,
        })
    }
}

/// Every distinct permutation (module docs): per block the multiset permutations of the
/// classes over its residuals, in lexicographic order from the identity's, combined across
/// blocks like an odometer.
fn enumerate(class: &[usize], members: &[Vec<usize>], n: usize) -> Vec<Vec<u32>> {
    // Per block, the list of assignments: seq[j] = the class residual members[j] goes to.
    let per_block: Vec<Vec<Vec<usize>>> = members
        .iter()
        .map(|m| {
            let mut seq: Vec<usize> = m.iter().map(|&i| class[i]).collect();
            let start = seq.clone();
            let mut sorted = seq.clone();
            sorted.sort_unstable();
            // All multiset permutations, starting from the sorted one, then rotated so the
            // identity's assignment comes first.
            seq.clone_from(&sorted);
            let mut all = vec![seq.clone()];
            while next_permutation(&mut seq) {
                all.push(seq.clone());
            }
            let at = all.iter().position(|s| *s == start).expect("the identity");
            all.rotate_left(at);
            all
        })
        .collect();
    let mut out = Vec::new();
    let mut digit = vec![0usize; members.len()];
    loop {
        let mut pi = vec![0u32; n];
        for (b, m) in members.iter().enumerate() {
            let seq = &per_block[b][digit[b]];
            // Rows of class c (in order) take the residuals j with seq[j] = c (in order).
            let mut rows_of: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
            for &i in m {
                rows_of.entry(class[i]).or_default().push(i);
            }
            let mut next: std::collections::BTreeMap<usize, usize> = Default::default();
            for (j, &c) in seq.iter().enumerate() {
                let k = next.entry(c).or_insert(0);
                let row = rows_of[&c][*k];
                *k += 1;
                pi[row] = m[j] as u32;
            }
        }
        out.push(pi);
        // Odometer.
        let mut b = 0;
        loop {
            if b == members.len() {
                return out;
            }
            digit[b] += 1;
            if digit[b] < per_block[b].len() {
                break;
            }
            digit[b] = 0;
            b += 1;
        }
    }
}

/// The next lexicographic permutation of `s` (false after the last).
fn next_permutation(s: &mut [usize]) -> bool {
    if s.len() < 2 {
        return false;
    }
    let mut i = s.len() - 1;
    while i > 0 && s[i - 1] >= s[i] {
        i -= 1;
    }
    if i == 0 {
        return false;
    }
    let mut j = s.len() - 1;
    while s[j] <= s[i - 1] {
        j -= 1;
    }
    s.swap(i - 1, j);
    s[i..].reverse();
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_distinct_permutations_are_enumerated_once_when_few() {
        // 3 + 2 subjects in two classes: C(5, 2) = 10 distinct assignments.
        let class = [0, 0, 0, 1, 1];
        let p = Permutations::new(&class, None, 1000, 0).unwrap();
        assert!(p.exhaustive);
        assert_eq!((p.distinct, p.list.len()), (10, 10));
        assert_eq!(p.list[0], [0, 1, 2, 3, 4]);
        // Distinct as label assignments: which residuals land on class-1 rows.
        let mut sets: Vec<Vec<u32>> = p
            .list
            .iter()
            .map(|pi| {
                let mut s = vec![pi[3], pi[4]];
                s.sort_unstable();
                s
            })
            .collect();
        sets.sort();
        sets.dedup();
        assert_eq!(sets.len(), 10);
        // Within two blocks {0, 1, 3} and {2, 4}: 3 (choose the class-1 residual in block 0) × 2.
        let p = Permutations::new(&class, Some(&[0, 0, 1, 0, 1]), 1000, 0).unwrap();
        assert_eq!((p.distinct, p.list.len()), (6, 6));
        for pi in &p.list {
            assert!(
                [0, 1, 3].contains(&pi[0]) && [2, 4].contains(&pi[2]),
                "{pi:?}"
            );
        }
    }

    #[test]
    fn random_permutations_are_seeded_and_stay_in_their_blocks() {
        let class: Vec<usize> = (0..30).collect();
        let blocks: Vec<usize> = (0..30).map(|i| i % 3).collect();
        let a = Permutations::new(&class, Some(&blocks), 50, 7).unwrap();
        let b = Permutations::new(&class, Some(&blocks), 50, 7).unwrap();
        assert_eq!(a, b);
        assert!(!a.exhaustive && a.list.len() == 50);
        assert_eq!(a.list[0], (0..30).collect::<Vec<u32>>());
        for pi in &a.list {
            for (i, &j) in pi.iter().enumerate() {
                assert_eq!(i % 3, j as usize % 3);
            }
        }
        assert_ne!(a.list[1], a.list[2]);
    }
}
