//! Dense `f64` Cholesky factorization and triangular solves as candle operations with
//! hand-written backward passes (candle has neither; docs/math.md §14.1).
//!
//! * [`cholesky`]: `A = L Lᵀ`, `A` an `n × n` symmetric positive definite matrix, `L` lower
//!   triangular with a positive diagonal. Only the lower triangle of `A` is read. The gradient is
//!   the symmetric one (Murray 2016, "Differentiation of the Cholesky decomposition", the form
//!   PyTorch uses): with `P = tril(Lᵀ L̄)` and `S = ½ (P + tril(P, −1)ᵀ)`,
//!   `Ā = L⁻ᵀ S L⁻¹`, a symmetric matrix, so that `⟨Ā, E⟩` is the derivative along any
//!   symmetric perturbation `E`.
//! * [`solve_lower`]: `X = L⁻¹ B` and [`solve_lower_t`]: `X = L⁻ᵀ B`, `L` `n × n` lower
//!   triangular, `B` `n × k`. Gradients: for `X = L⁻¹ B`, `B̄ = L⁻ᵀ X̄` and `L̄ = −tril(B̄ Xᵀ)`;
//!   for `X = L⁻ᵀ B`, `B̄ = L⁻¹ X̄` and `L̄ = −tril(X B̄ᵀ)`.
//!
//! The forward passes run faer's dense Cholesky and triangular solves on one thread (the
//! matrices here are the inducing-point sizes, tens to a few hundred).

use candle_core::backend::BackendStorage;
use candle_core::{CpuStorage, CustomOp1, CustomOp2, DType, Layout, Shape, Tensor};
use faer::{Mat, Par, Side};

/// The text every non-positive-definite failure of [`cholesky`] starts with, so that callers
/// can tell it from other errors and retry with more jitter.
pub const NOT_POSITIVE_DEFINITE: &str = "matrix is not positive definite";

/// The `f64` values of a contiguous CPU tensor; `op` names the operation in the error.
pub(crate) fn contiguous_f64<'a>(
    s: &'a CpuStorage,
    l: &Layout,
    op: &str,
) -> candle_core::Result<&'a [f64]> {
    let CpuStorage::F64(v) = s else {
        candle_core::bail!("{op}: the matrix must be f64, not {:?}", s.dtype());
    };
    let Some((start, end)) = l.contiguous_offsets() else {
        candle_core::bail!("{op}: the matrix must be contiguous");
    };
    Ok(&v[start..end])
}

fn square_dim(l: &Layout, op: &str) -> candle_core::Result<usize> {
    match l.dims() {
        [n, m] if n == m => Ok(*n),
        d => candle_core::bail!("{op}: expected a square matrix, got the shape {d:?}"),
    }
}

/// Row-major `n × k` slice to a faer matrix.
fn to_mat(a: &[f64], n: usize, k: usize) -> Mat<f64> {
    Mat::from_fn(n, k, |i, j| a[i * k + j])
}

/// A faer matrix to a row-major vector.
fn from_mat(m: &Mat<f64>) -> Vec<f64> {
    let (n, k) = (m.nrows(), m.ncols());
    let mut v = Vec::with_capacity(n * k);
    for i in 0..n {
        for j in 0..k {
            v.push(m[(i, j)]);
        }
    }
    v
}

struct Cholesky;

impl CustomOp1 for Cholesky {
    fn name(&self) -> &'static str {
        "cholesky"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> candle_core::Result<(CpuStorage, Shape)> {
        let n = square_dim(l, "cholesky")?;
        let a = contiguous_f64(s, l, "cholesky")?;
        if let Some(i) = a.iter().position(|x| !x.is_finite()) {
            candle_core::bail!(
                "{NOT_POSITIVE_DEFINITE}: entry ({}, {}) is {}",
                i / n.max(1),
                i % n.max(1),
                a[i]
            );
        }
        let m = to_mat(a, n, n);
        let llt = m
            .llt(Side::Lower)
            .map_err(|_| candle_core::Error::Msg(format!("{NOT_POSITIVE_DEFINITE} ({n} × {n})")))?;
        let lf = llt.L();
        let mut out = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..=i {
                out[i * n + j] = lf[(i, j)];
            }
        }
        Ok((CpuStorage::F64(out), Shape::from((n, n))))
    }

    fn bwd(
        &self,
        _arg: &Tensor,
        res: &Tensor,
        grad: &Tensor,
    ) -> candle_core::Result<Option<Tensor>> {
        let n = res.dim(0)?;
        let lower = Tensor::tril2(n, DType::F64, res.device())?;
        let strict = (&lower - Tensor::eye(n, DType::F64, res.device())?)?;
        let p = (res.t()?.matmul(grad)? * &lower)?;
        let s = ((&p + (&p * &strict)?.t()?)? * 0.5)?;
        let y = solve_t_no_bwd(res, &s.contiguous()?)?;
        let g = solve_t_no_bwd(res, &y.t()?.contiguous()?)?.t()?;
        Ok(Some(g.contiguous()?))
    }
}

struct TriSolve {
    /// Solve with `Lᵀ` instead of `L`.
    transpose: bool,
}

impl CustomOp2 for TriSolve {
    fn name(&self) -> &'static str {
        if self.transpose {
            "solve_lower_t"
        } else {
            "solve_lower"
        }
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> candle_core::Result<(CpuStorage, Shape)> {
        let name = self.name();
        let n = square_dim(l1, name)?;
        let (bn, k) = match l2.dims() {
            [a, b] => (*a, *b),
            d => candle_core::bail!("{name}: the right-hand side must be a matrix, got {d:?}"),
        };
        if bn != n {
            candle_core::bail!(
                "{name}: the factor is {n} × {n} but the right-hand side has {bn} rows"
            );
        }
        let lm = to_mat(contiguous_f64(s1, l1, name)?, n, n);
        let mut b = to_mat(contiguous_f64(s2, l2, name)?, n, k);
        if self.transpose {
            faer::linalg::triangular_solve::solve_upper_triangular_in_place(
                lm.transpose(),
                b.as_mut(),
                Par::Seq,
            );
        } else {
            faer::linalg::triangular_solve::solve_lower_triangular_in_place(
                lm.as_ref(),
                b.as_mut(),
                Par::Seq,
            );
        }
        Ok((CpuStorage::F64(from_mat(&b)), Shape::from((n, k))))
    }

    fn bwd(
        &self,
        l: &Tensor,
        _b: &Tensor,
        x: &Tensor,
        grad: &Tensor,
    ) -> candle_core::Result<(Option<Tensor>, Option<Tensor>)> {
        let n = l.dim(0)?;
        let lower = Tensor::tril2(n, DType::F64, l.device())?;
        let grad = grad.contiguous()?;
        if self.transpose {
            let gb = l.apply_op2_no_bwd(&grad, &TriSolve { transpose: false })?;
            let gl = (x.matmul(&gb.t()?)? * &lower)?.neg()?;
            Ok((Some(gl), Some(gb)))
        } else {
            let gb = solve_t_no_bwd(l, &grad)?;
            let gl = (gb.matmul(&x.t()?)? * &lower)?.neg()?;
            Ok((Some(gl), Some(gb)))
        }
    }
}

fn solve_t_no_bwd(l: &Tensor, b: &Tensor) -> candle_core::Result<Tensor> {
    l.apply_op2_no_bwd(b, &TriSolve { transpose: true })
}

/// `L` with `A = L Lᵀ` for a symmetric positive definite `n × n` `f64` tensor `A` (lower
/// triangle read), differentiable. Fails with a message starting with
/// [`NOT_POSITIVE_DEFINITE`] when the factorization breaks down.
pub fn cholesky(a: &Tensor) -> candle_core::Result<Tensor> {
    a.contiguous()?.apply_op1(Cholesky)
}

/// `L⁻¹ B` for a lower-triangular `n × n` `L` and an `n × k` `B`, differentiable in both.
pub fn solve_lower(l: &Tensor, b: &Tensor) -> candle_core::Result<Tensor> {
    l.contiguous()?
        .apply_op2(&b.contiguous()?, TriSolve { transpose: false })
}

/// `L⁻ᵀ B` for a lower-triangular `n × n` `L` and an `n × k` `B`, differentiable in both.
pub fn solve_lower_t(l: &Tensor, b: &Tensor) -> candle_core::Result<Tensor> {
    l.contiguous()?
        .apply_op2(&b.contiguous()?, TriSolve { transpose: true })
}

/// The diagonal of an `n × n` tensor as a vector of length `n` (differentiable).
pub fn diagonal(a: &Tensor) -> candle_core::Result<Tensor> {
    let n = a.dim(0)?;
    (a * Tensor::eye(n, a.dtype(), a.device())?)?.sum(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn random(n: usize, k: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
        (0..n * k)
            .map(|_| rng.random::<f64>() * 2.0 - 1.0)
            .collect()
    }

    /// A random SPD matrix `G Gᵀ + n I` as a row-major vector.
    fn spd(n: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
        let g = random(n, n, rng);
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                let mut s = 0.0;
                for t in 0..n {
                    s += g[i * n + t] * g[j * n + t];
                }
                a[i * n + j] = s + if i == j { 0.5 * n as f64 } else { 0.0 };
            }
        }
        a
    }

    fn scalar(t: &Tensor) -> f64 {
        t.to_scalar::<f64>().unwrap()
    }

    #[test]
    fn cholesky_reproduces_the_matrix_and_its_gradient_passes_finite_differences() {
        let dev = Device::Cpu;
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for n in [1, 2, 5, 17] {
            let a = spd(n, &mut rng);
            let w = random(n, n, &mut rng);
            let wt = Tensor::from_vec(w.clone(), (n, n), &dev).unwrap();
            // f(A) = Σ W ⊙ chol(A): a generic linear functional of L.
            let f = |a: &Tensor| (cholesky(a).unwrap() * &wt).unwrap().sum_all().unwrap();
            let av = Var::from_vec(a.clone(), (n, n), &dev).unwrap();
            let l = cholesky(av.as_tensor()).unwrap();
            let back = l.matmul(&l.t().unwrap()).unwrap();
            let diff = (back - av.as_tensor())
                .unwrap()
                .abs()
                .unwrap()
                .max_keepdim(0)
                .unwrap()
                .max_keepdim(1)
                .unwrap();
            assert!(diff.flatten_all().unwrap().to_vec1::<f64>().unwrap()[0] < 1e-12 * n as f64);
            let grads = f(av.as_tensor()).backward().unwrap();
            let g = grads.get(av.as_tensor()).unwrap().to_vec2::<f64>().unwrap();
            // Symmetric direction E; central differences.
            let e0 = random(n, n, &mut rng);
            let mut e = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    e[i * n + j] = 0.5 * (e0[i * n + j] + e0[j * n + i]);
                }
            }
            let h = 1e-6;
            let shifted = |s: f64| {
                let v: Vec<f64> = a.iter().zip(&e).map(|(x, y)| x + s * y).collect();
                scalar(&f(&Tensor::from_vec(v, (n, n), &dev).unwrap()))
            };
            let fd = (shifted(h) - shifted(-h)) / (2.0 * h);
            let an: f64 = (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|(i, j)| g[i][j] * e[i * n + j])
                .sum();
            assert!(
                (fd - an).abs() <= 1e-6 * an.abs().max(1e-3),
                "n = {n}: finite difference {fd}, analytic {an}"
            );
            // The gradient is symmetric.
            for i in 0..n {
                for j in 0..n {
                    assert!((g[i][j] - g[j][i]).abs() < 1e-12 * (1.0 + g[i][j].abs()));
                }
            }
        }
    }

    #[test]
    fn triangular_solves_and_their_gradients_pass_finite_differences() {
        let dev = Device::Cpu;
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for transpose in [false, true] {
            for (n, k) in [(1, 1), (4, 3), (12, 7)] {
                let a = spd(n, &mut rng);
                let lt = cholesky(&Tensor::from_vec(a, (n, n), &dev).unwrap()).unwrap();
                let l0 = lt.flatten_all().unwrap().to_vec1::<f64>().unwrap();
                let b0 = random(n, k, &mut rng);
                let w = Tensor::from_vec(random(n, k, &mut rng), (n, k), &dev).unwrap();
                let solve = |l: &Tensor, b: &Tensor| {
                    if transpose {
                        solve_lower_t(l, b).unwrap()
                    } else {
                        solve_lower(l, b).unwrap()
                    }
                };
                let f = |l: &Tensor, b: &Tensor| (solve(l, b) * &w).unwrap().sum_all().unwrap();
                let lv = Var::from_vec(l0.clone(), (n, n), &dev).unwrap();
                let bv = Var::from_vec(b0.clone(), (n, k), &dev).unwrap();
                // The solve is a solve: L X = B (or Lᵀ X = B).
                let x = solve(lv.as_tensor(), bv.as_tensor());
                let lx = if transpose {
                    lv.as_tensor().t().unwrap().matmul(&x).unwrap()
                } else {
                    lv.as_tensor().matmul(&x).unwrap()
                };
                let r = (lx - bv.as_tensor())
                    .unwrap()
                    .abs()
                    .unwrap()
                    .sum_all()
                    .unwrap();
                assert!(scalar(&r) < 1e-10);
                let grads = f(lv.as_tensor(), bv.as_tensor()).backward().unwrap();
                let gl = grads.get(lv.as_tensor()).unwrap().flatten_all().unwrap();
                let gb = grads.get(bv.as_tensor()).unwrap().flatten_all().unwrap();
                let (gl, gb) = (gl.to_vec1::<f64>().unwrap(), gb.to_vec1::<f64>().unwrap());
                // Directions: lower-triangular for L, any for B.
                let mut el = random(n, n, &mut rng);
                for i in 0..n {
                    for j in i + 1..n {
                        el[i * n + j] = 0.0;
                    }
                }
                let eb = random(n, k, &mut rng);
                let h = 1e-6;
                let at = |s: f64| {
                    let l: Vec<f64> = l0.iter().zip(&el).map(|(x, y)| x + s * y).collect();
                    let b: Vec<f64> = b0.iter().zip(&eb).map(|(x, y)| x + s * y).collect();
                    scalar(&f(
                        &Tensor::from_vec(l, (n, n), &dev).unwrap(),
                        &Tensor::from_vec(b, (n, k), &dev).unwrap(),
                    ))
                };
                let fd = (at(h) - at(-h)) / (2.0 * h);
                let an: f64 = gl.iter().zip(&el).map(|(g, e)| g * e).sum::<f64>()
                    + gb.iter().zip(&eb).map(|(g, e)| g * e).sum::<f64>();
                assert!(
                    (fd - an).abs() <= 1e-6 * an.abs().max(1e-3),
                    "transpose {transpose}, {n} × {k}: finite difference {fd}, analytic {an}"
                );
            }
        }
    }

    #[test]
    fn an_indefinite_matrix_is_reported_not_factored() {
        let dev = Device::Cpu;
        let a = Tensor::from_vec(vec![1.0, 2.0, 2.0, 1.0], (2, 2), &dev).unwrap();
        let e = cholesky(&a).unwrap_err().to_string();
        assert!(e.contains(NOT_POSITIVE_DEFINITE), "{e}");
        let nan = Tensor::from_vec(vec![1.0, f64::NAN, f64::NAN, 1.0], (2, 2), &dev).unwrap();
        let e = cholesky(&nan).unwrap_err().to_string();
        assert!(e.contains("entry (0, 1)"), "{e}");
    }
}
