//! Direct mode of the radial baselines: `K_ij = k(r_ij)` on the neighbour graph, with the
//! diagonal raised when truncation made it indefinite (docs/math.md §8). The smallest
//! eigenvalue is estimated by a short fully reorthogonalized Lanczos run on the sparse rows
//! (this matrix is standard: no mass matrix, no shift-invert, which `spdeshape-spectrum`'s
//! eigensolver is not built for), and the shift is then *certified*: a sparse Cholesky
//! factorization of `K + shift·I` must succeed, which proves it positive definite.
use super::{Base, Neighbours};
use faer::sparse::{SparseColMat, SymbolicSparseColMat};

/// A kernel evaluated directly, `K_ij = f(r_ij)` on the union neighbour graph and
/// `K_ii = f(0) + shift` (docs/math.md §8 "direct" mode for the baselines). Truncating a
/// kernel to a neighbour graph can make it indefinite. A Ritz value only bounds `λ_min`
/// from above, so it is not trusted alone: the shift is the smallest of
/// `1.01·|θ|, 1.1·|θ|, 2·|θ|` (`θ` the smallest Ritz value after 150 Lanczos steps) for
/// which `K + shift·I` has a Cholesky factorization (so is positive definite), and the
/// Gershgorin bound `max(0, −min_i (K_ii − Σ_{j≠i} |K_ij|))` (always sufficient) if none
/// has. A kernel whose own factorization succeeds gets no shift.
#[derive(Clone, Debug)]
pub struct Direct {
    rows: Vec<Vec<(u32, f64)>>,
    /// The diagonal shift added (0 when the truncated kernel was positive definite).
    pub shift: f64,
    /// The smallest Ritz value found before the shift (an upper bound of `λ_min`).
    pub lambda_min: f64,
    /// How the shift was proven sufficient: `"cholesky"` or `"gershgorin"`.
    pub certified_by: &'static str,
}

/// Proves `rows + shift·I` (symmetric, rows sorted, diagonal present) positive definite
/// for candidate shifts: the sparse Cholesky factorization of `rows + (shift − ε)·I` must
/// succeed, `ε = 1e-12 · max |K_ii|`, so a matrix that is only semidefinite (a zero pivot)
/// fails. The ordering and symbolic analysis are done once, on the first check; each shift
/// costs one numeric factorization.
struct Certifier {
    pattern: SymbolicSparseColMat<usize>,
    values: Vec<f64>,
    /// Positions of the diagonal entries in `values`.
    diagonal: Vec<usize>,
    eps: f64,
    analysis: Option<Option<spdeshape_sparse::Analysis>>,
}

impl Certifier {
    fn new(rows: &[Vec<(u32, f64)>]) -> Self {
        let n = rows.len();
        let mut col_ptr = Vec::with_capacity(n + 1);
        col_ptr.push(0usize);
        let (mut idx, mut values, mut diagonal) = (Vec::new(), Vec::new(), Vec::new());
        for (i, r) in rows.iter().enumerate() {
            for &(j, v) in r {
                if j as usize == i {
                    diagonal.push(values.len());
                }
                idx.push(j as usize);
                values.push(v);
            }
            col_ptr.push(idx.len());
        }
        let eps = 1e-12 * diagonal.iter().fold(0.0f64, |m, &p| m.max(values[p].abs()));
        Certifier {
            pattern: SymbolicSparseColMat::new_checked(n, n, col_ptr, None, idx),
            values,
            diagonal,
            eps,
            analysis: None,
        }
    }

    fn positive_definite(&mut self, shift: f64) -> bool {
        let mut v = self.values.clone();
        for &p in &self.diagonal {
            v[p] += shift - self.eps;
        }
        let mat = SparseColMat::new(self.pattern.clone(), v);
        let analysis = self
            .analysis
            .get_or_insert_with(|| spdeshape_sparse::Analysis::new(&mat).ok());
        match analysis {
            Some(a) => a.factor_many(&[&mat], faer::Par::Seq).is_ok(),
            None => false,
        }
    }
}

/// The Gershgorin lower bound of the smallest eigenvalue: `min_i (K_ii − Σ_{j≠i} |K_ij|)`.
fn gershgorin(rows: &[Vec<(u32, f64)>]) -> f64 {
    rows.iter()
        .enumerate()
        .map(|(i, r)| {
            r.iter()
                .map(|&(j, v)| if j as usize == i { v } else { -v.abs() })
                .sum::<f64>()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Smallest Ritz value of the symmetric sparse matrix `rows` after up to `steps` Lanczos
/// steps with full reorthogonalization.
fn smallest_ritz(rows: &[Vec<(u32, f64)>], steps: usize) -> f64 {
    let n = rows.len();
    let mul = |x: &[f64]| -> Vec<f64> {
        rows.iter()
            .map(|r| r.iter().map(|&(j, v)| v * x[j as usize]).sum())
            .collect()
    };
    let mut q: Vec<Vec<f64>> = Vec::new();
    let mut v: Vec<f64> = (0..n)
        .map(|i| 1.0 + ((i * 7919) % 1009) as f64 / 1009.0)
        .collect();
    let nv = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    v.iter_mut().for_each(|x| *x /= nv);
    let (mut alpha, mut beta) = (Vec::new(), Vec::new());
    for _ in 0..steps.min(n) {
        let mut w = mul(&v);
        let a: f64 = w.iter().zip(&v).map(|(x, y)| x * y).sum();
        alpha.push(a);
        q.push(v.clone());
        for _ in 0..2 {
            for u in &q {
                let c: f64 = w.iter().zip(u).map(|(x, y)| x * y).sum();
                w.iter_mut().zip(u).for_each(|(x, y)| *x -= c * y);
            }
        }
        let b = w.iter().map(|x| x * x).sum::<f64>().sqrt();
        if b < 1e-12 * a.abs().max(1.0) {
            break;
        }
        beta.push(b);
        v = w.iter().map(|x| x / b).collect();
    }
    let m = alpha.len();
    let t = faer::Mat::<f64>::from_fn(m, m, |i, j| {
        if i == j {
            alpha[i]
        } else if i + 1 == j || j + 1 == i {
            beta[i.min(j)]
        } else {
            0.0
        }
    });
    t.self_adjoint_eigenvalues(faer::Side::Lower)
        .map(|e| e[0])
        .unwrap_or(f64::NAN)
}

impl Direct {
    /// Builds it from the neighbour lists and a base function.
    pub fn new(nb: &Neighbours, base: &Base) -> Self {
        let k0 = base.eval(0.0);
        let mut rows: Vec<Vec<(u32, f64)>> = nb
            .union
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let mut r: Vec<(u32, f64)> = l.iter().map(|&(j, d)| (j, base.eval(d))).collect();
                r.push((i as u32, k0));
                r.sort_by_key(|e| e.0);
                r
            })
            .collect();
        let lambda_min = smallest_ritz(&rows, 150);
        let mut cert = Certifier::new(&rows);
        let (shift, certified_by) = if cert.positive_definite(0.0) {
            (0.0, "cholesky")
        } else {
            let theta = lambda_min.min(0.0).abs();
            [1.01, 1.1, 2.0]
                .iter()
                .map(|f| f * theta)
                .find(|&s| s > 0.0 && cert.positive_definite(s))
                .map(|s| (s, "cholesky"))
                .unwrap_or(((-gershgorin(&rows)).max(0.0), "gershgorin"))
        };
        if shift > 0.0 {
            for (i, r) in rows.iter_mut().enumerate() {
                for e in r.iter_mut() {
                    if e.0 as usize == i {
                        e.1 += shift;
                    }
                }
            }
        }
        Direct {
            rows,
            shift,
            lambda_min,
            certified_by,
        }
    }
}

impl crate::Kernel for Direct {
    fn n(&self) -> usize {
        self.rows.len()
    }
    fn diag(&self) -> Vec<f64> {
        self.rows
            .iter()
            .enumerate()
            .map(|(i, r)| r.iter().find(|e| e.0 as usize == i).map_or(0.0, |e| e.1))
            .collect()
    }
    fn column(&self, p: usize, out: &mut Vec<(u32, f64)>, _work: &mut [f64]) {
        // Symmetric: column p is row p.
        out.clear();
        out.extend_from_slice(&self.rows[p]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gershgorin_and_the_cholesky_certificate() {
        // [[1, 2], [2, 1]]: eigenvalues 3 and −1; Gershgorin gives 1 − 2 = −1 (tight).
        let rows = vec![vec![(0, 1.0), (1, 2.0)], vec![(0, 2.0), (1, 1.0)]];
        assert_eq!(gershgorin(&rows), -1.0);
        let mut c = Certifier::new(&rows);
        assert!(!c.positive_definite(0.0));
        assert!(!c.positive_definite(1.0)); // singular, not definite
        assert!(!c.positive_definite(1.0 - 1e-6));
        assert!(c.positive_definite(1.0 + 1e-9));
        assert!(c.positive_definite(-gershgorin(&rows) + 1e-9));
    }
}
