//! k-means for inducing-point and anchor initialization (docs/math.md §14.5: `kmeans2(X, M,
//! minit='points')`): the initial centres are `M` distinct training rows drawn with the given
//! seed, then Lloyd iterations until no assignment changes (at most 100). An emptied cluster
//! keeps its previous centre, as SciPy's `kmeans2` does by default (`missing='warn'`).
//!
//! Written here because it is thirty lines over row-major slices; linfa-clustering would add
//! ndarray conversions and its own initializations, none of which is `minit='points'`.

use rand::seq::index::sample;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// `m` centres of the `n × d` row-major points `x`, row-major `m × d`. With `m ≥ n` the points
/// themselves are returned (then repeated cyclically up to `m`).
pub fn kmeans(x: &[f64], d: usize, m: usize, seed: u64) -> Vec<f64> {
    let n = x.len().checked_div(d).unwrap_or(0);
    if n == 0 || m == 0 {
        return vec![0.0; m * d];
    }
    if m >= n {
        return (0..m)
            .flat_map(|i| x[(i % n) * d..(i % n + 1) * d].to_vec())
            .collect();
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let picks = sample(&mut rng, n, m).into_vec();
    let mut c: Vec<f64> = picks
        .iter()
        .flat_map(|&i| x[i * d..(i + 1) * d].to_vec())
        .collect();
    let mut assign = vec![usize::MAX; n];
    for _ in 0..100 {
        let mut changed = false;
        for i in 0..n {
            let p = &x[i * d..(i + 1) * d];
            let mut best = (f64::INFINITY, 0);
            for j in 0..m {
                let s: f64 = p
                    .iter()
                    .zip(&c[j * d..(j + 1) * d])
                    .map(|(a, b)| (a - b).powi(2))
                    .sum();
                if s < best.0 {
                    best = (s, j);
                }
            }
            if assign[i] != best.1 {
                assign[i] = best.1;
                changed = true;
            }
        }
        if !changed {
            break;
        }
        let mut sum = vec![0.0; m * d];
        let mut count = vec![0usize; m];
        for i in 0..n {
            count[assign[i]] += 1;
            for p in 0..d {
                sum[assign[i] * d + p] += x[i * d + p];
            }
        }
        for j in 0..m {
            if count[j] > 0 {
                for p in 0..d {
                    c[j * d + p] = sum[j * d + p] / count[j] as f64;
                }
            }
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_centres_are_a_lloyd_fixed_point_and_the_seed_fixes_them() {
        // Three tight clusters around (0,0), (10,0), (0,10).
        let mut x = Vec::new();
        for (cx, cy) in [(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)] {
            for k in 0..20 {
                let t = k as f64 * 0.3;
                x.extend([cx + 0.1 * t.cos(), cy + 0.1 * t.sin()]);
            }
        }
        for seed in 0..5 {
            let c = kmeans(&x, 2, 3, seed);
            assert_eq!(c, kmeans(&x, 2, 3, seed));
            // Every centre is the mean of the points nearest to it.
            let nearest = |p: &[f64]| {
                (0..3)
                    .min_by(|&a, &b| {
                        let da = (p[0] - c[2 * a]).powi(2) + (p[1] - c[2 * a + 1]).powi(2);
                        let db = (p[0] - c[2 * b]).powi(2) + (p[1] - c[2 * b + 1]).powi(2);
                        da.total_cmp(&db)
                    })
                    .unwrap()
            };
            for j in 0..3 {
                let mine: Vec<&[f64]> = x.chunks(2).filter(|p| nearest(p) == j).collect();
                assert!(!mine.is_empty());
                let mx = mine.iter().map(|p| p[0]).sum::<f64>() / mine.len() as f64;
                let my = mine.iter().map(|p| p[1]).sum::<f64>() / mine.len() as f64;
                assert!((mx - c[2 * j]).abs() < 1e-12 && (my - c[2 * j + 1]).abs() < 1e-12);
            }
        }
        assert_eq!(&kmeans(&x, 2, 60, 1)[..], &x[..]);
        assert_eq!(kmeans(&x, 2, 61, 1).len(), 122);
    }
}
