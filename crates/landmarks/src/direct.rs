//! Direct mode of the radial baselines: `K_ij = k(r_ij)` on the neighbour graph, with the
//! diagonal raised when truncation made it indefinite (docs/math.md §8). The smallest
//! eigenvalue comes from a short fully reorthogonalized Lanczos run on the sparse rows:
//! this matrix is standard (no mass matrix, no shift-invert), which `spdeshape-spectrum`'s
//! solver is not built for.
use crate::kernels::{Base, Neighbours};

/// A kernel evaluated directly, `K_ij = f(r_ij)` on the union neighbour graph and
/// `K_ii = f(0) + shift` (docs/math.md §8 "direct" mode for the baselines). Truncating a kernel to a
/// neighbour graph can make it indefinite; then `shift = 1.01·|λ_min|`, with `λ_min`
/// estimated by 150 steps of Lanczos (fully reorthogonalized, deterministic start): the
/// smallest Ritz value is never below `λ_min`, so the 1 % margin covers what Lanczos has
/// not yet converged, and the greedy's tolerance stops at any round-off remainder.
#[derive(Clone, Debug)]
pub struct Direct {
    rows: Vec<Vec<(u32, f64)>>,
    /// The diagonal shift added (0 when the truncated kernel was PSD).
    pub shift: f64,
    /// The estimated smallest eigenvalue before the shift.
    pub lambda_min: f64,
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
        let shift = if lambda_min < 0.0 {
            -1.01 * lambda_min
        } else {
            0.0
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
