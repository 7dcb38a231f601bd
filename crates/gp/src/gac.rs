//! The GAC base function `T(ρ) = (1/4π) Σ_{n=1}^{10} e^{−k_n ρ} cos(k_n ρ + α_n)` (docs/math.md §14.2)
//! as one fused candle operation with its backward pass.
//!
//! Written by hand because the composed form materializes `rows × anchors × 10` tensors (and
//! as many in the backward pass), whose allocation alone cost more than the arithmetic. Here
//! one pass over the `rows × anchors` distances computes `T`, and one more computes
//!
//! ```text
//! ∂T/∂ρ   = (1/4π) Σ_n −k_n e^{−k_n ρ} (cos + sin)(k_n ρ + α_n)
//! ∂T/∂k_n = (1/4π) −ρ e^{−k_n ρ} (cos + sin)(k_n ρ + α_n)
//! ∂T/∂α_n = (1/4π) −e^{−k_n ρ} sin(k_n ρ + α_n)
//! ```
//!
//! summed against the incoming gradient. Work is split into fixed chunks whose partial sums
//! are added in order, so the result does not depend on the thread count's scheduling.

use candle_core::{CpuStorage, CustomOp3, Layout, Shape, Tensor};
use rayon::prelude::*;
use std::f64::consts::PI;

/// Number of terms.
pub const TERMS: usize = 10;
const CHUNK: usize = 4096;

fn slice<'a>(s: &'a CpuStorage, l: &Layout, what: &str) -> candle_core::Result<&'a [f64]> {
    crate::linalg::contiguous_f64(s, l, &format!("gac_base: {what}"))
}

struct GacBase;

impl CustomOp3 for GacBase {
    fn name(&self) -> &'static str {
        "gac_base"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
        s3: &CpuStorage,
        l3: &Layout,
    ) -> candle_core::Result<(CpuStorage, Shape)> {
        let rho = slice(s1, l1, "the distances")?;
        let k = slice(s2, l2, "the wave numbers")?;
        let a = slice(s3, l3, "the phases")?;
        if k.len() != TERMS || a.len() != TERMS {
            candle_core::bail!("gac_base: {TERMS} wave numbers and phases are needed");
        }
        let mut out = vec![0.0; rho.len()];
        out.par_chunks_mut(CHUNK)
            .zip(rho.par_chunks(CHUNK))
            .for_each(|(o, r)| {
                for (o, &r) in o.iter_mut().zip(r) {
                    let mut t = 0.0;
                    for n in 0..TERMS {
                        t += (-k[n] * r).exp() * (k[n] * r + a[n]).cos();
                    }
                    *o = t / (4.0 * PI);
                }
            });
        Ok((CpuStorage::F64(out), l1.shape().clone()))
    }

    fn bwd(
        &self,
        rho: &Tensor,
        k: &Tensor,
        a: &Tensor,
        _res: &Tensor,
        grad: &Tensor,
    ) -> candle_core::Result<(Option<Tensor>, Option<Tensor>, Option<Tensor>)> {
        let r = rho.flatten_all()?.to_vec1::<f64>()?;
        let g = grad.contiguous()?.flatten_all()?.to_vec1::<f64>()?;
        let kv = k.to_vec1::<f64>()?;
        let av = a.to_vec1::<f64>()?;
        let mut gr = vec![0.0; r.len()];
        let partial: Vec<[f64; 2 * TERMS]> = gr
            .par_chunks_mut(CHUNK)
            .zip(r.par_chunks(CHUNK).zip(g.par_chunks(CHUNK)))
            .map(|(gr, (r, g))| {
                let mut acc = [0.0; 2 * TERMS];
                for ((gr, &r), &g) in gr.iter_mut().zip(r).zip(g) {
                    let g = g / (4.0 * PI);
                    let mut d = 0.0;
                    for n in 0..TERMS {
                        let e = (-kv[n] * r).exp();
                        let (s, c) = (kv[n] * r + av[n]).sin_cos();
                        let ecs = e * (c + s);
                        d -= kv[n] * ecs;
                        acc[n] -= g * r * ecs;
                        acc[TERMS + n] -= g * e * s;
                    }
                    *gr = g * d;
                }
                acc
            })
            .collect();
        let mut gk = vec![0.0; TERMS];
        let mut ga = vec![0.0; TERMS];
        for p in &partial {
            for n in 0..TERMS {
                gk[n] += p[n];
                ga[n] += p[TERMS + n];
            }
        }
        let dev = rho.device();
        Ok((
            Some(Tensor::from_vec(gr, rho.shape(), dev)?),
            Some(Tensor::from_vec(gk, TERMS, dev)?),
            Some(Tensor::from_vec(ga, TERMS, dev)?),
        ))
    }
}

/// `T(ρ)` elementwise for distances `rho` (any shape), wave numbers `k` and phases `alpha`
/// (`[10]` each), differentiable in all three.
pub fn gac_base(rho: &Tensor, k: &Tensor, alpha: &Tensor) -> candle_core::Result<Tensor> {
    rho.contiguous()?
        .apply_op3(&k.contiguous()?, &alpha.contiguous()?, GacBase)
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};

    #[test]
    fn the_fused_base_function_equals_its_formula_and_passes_finite_differences() {
        let dev = Device::Cpu;
        let r: Vec<f64> = (0..9001).map(|i| 0.001 * i as f64 + 0.0003).collect();
        let k: Vec<f64> = (1..=10).map(|n| (0.2 * PI * n as f64).sqrt()).collect();
        let a: Vec<f64> = (0..10).map(|n| 0.1 + 0.12 * n as f64).collect();
        let rv = Var::from_vec(r.clone(), (9001,), &dev).unwrap();
        let kv = Var::from_vec(k.clone(), 10, &dev).unwrap();
        let av = Var::from_vec(a.clone(), 10, &dev).unwrap();
        let t = gac_base(rv.as_tensor(), kv.as_tensor(), av.as_tensor()).unwrap();
        let tv = t.to_vec1::<f64>().unwrap();
        for i in [0, 17, 9000] {
            let want: f64 = (0..10)
                .map(|n| (-k[n] * r[i]).exp() * (k[n] * r[i] + a[n]).cos())
                .sum::<f64>()
                / (4.0 * PI);
            assert!((tv[i] - want).abs() < 1e-15, "{} vs {want}", tv[i]);
        }
        let w: Vec<f64> = (0..9001)
            .map(|i| ((i * 7919) % 13) as f64 / 13.0 + 0.1)
            .collect();
        let wt = Tensor::from_vec(w, 9001, &dev).unwrap();
        let f = |r: &Tensor, k: &Tensor, a: &Tensor| {
            (gac_base(r, k, a).unwrap() * &wt)
                .unwrap()
                .sum_all()
                .unwrap()
                .to_scalar::<f64>()
                .unwrap()
        };
        let grads = (gac_base(rv.as_tensor(), kv.as_tensor(), av.as_tensor()).unwrap() * &wt)
            .unwrap()
            .sum_all()
            .unwrap()
            .backward()
            .unwrap();
        let h = 1e-6;
        for (which, var, base) in [(0, &rv, &r), (1, &kv, &k), (2, &av, &a)] {
            let g = grads
                .get(var.as_tensor())
                .unwrap()
                .to_vec1::<f64>()
                .unwrap();
            let dir: Vec<f64> = (0..base.len())
                .map(|i| ((i * 31) % 7) as f64 / 7.0 - 0.4)
                .collect();
            let at = |s: f64| {
                let v: Vec<f64> = base.iter().zip(&dir).map(|(x, d)| x + s * d).collect();
                let t = Tensor::from_vec(v, base.len(), &dev).unwrap();
                match which {
                    0 => f(&t, kv.as_tensor(), av.as_tensor()),
                    1 => f(rv.as_tensor(), &t, av.as_tensor()),
                    _ => f(rv.as_tensor(), kv.as_tensor(), &t),
                }
            };
            let fd = (at(h) - at(-h)) / (2.0 * h);
            let an: f64 = g.iter().zip(&dir).map(|(a, b)| a * b).sum();
            assert!(
                (fd - an).abs() <= 1e-6 * an.abs().max(1e-4),
                "input {which}: {fd} vs {an}"
            );
        }
    }
}
