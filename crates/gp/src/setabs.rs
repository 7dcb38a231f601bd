//! A set-abstraction level's shared perceptron and group maximum as one fused candle
//! operation with its backward pass (docs/math.md §14.8).
//!
//! For `G` groups of `K` member rows `x_{g,k}` (`c₀` values each) and a two-layer perceptron,
//! the output of group `g` is, channel by channel,
//!
//! ```text
//! y_g = σ( max_k ( relu(x_{g,k} W₁ + b₁) W₂ + b₂ ) )      (σ = relu, or the identity)
//! ```
//!
//! (`relu` is monotone, so taking it after the maximum equals taking it before.) The
//! backward pass sends each channel's gradient to the member that attained its maximum (the
//! first such member), then through the perceptron:
//!
//! ```text
//! ∂z_{g,k*_j,j} = ∂y_{g,j} · σ'(max)     h = relu(x W₁ + b₁),  z = h W₂ + b₂
//! ∂W₂ = Σ hᵀ ∂z   ∂b₂ = Σ ∂z   ∂h = ∂z W₂ᵀ ⊙ [h > 0]   ∂W₁ = Σ xᵀ ∂h   ∂b₁ = Σ ∂h   ∂x = ∂h W₁ᵀ
//! ```
//!
//! Written by hand because the composed form (two matrix products, bias additions, ReLUs and
//! a maximum over `G·K` rows, and as many operations backward) runs candle's elementwise
//! kernels on one thread and allocates a `G·K × c` tensor at each step; PointNet++ spends
//! most of an epoch there (docs/benchmarks.md, "NN + GP"). Groups are split into fixed chunks
//! whose parameter-gradient partial sums are added in chunk order, so the result does not
//! depend on the threads' scheduling.
//!
//! The parameters travel as one packed vector `[W₁ (c₀ × c₁, row-major), b₁, W₂ (c₁ × c₂), b₂]`
//! ([`pack`]), so the operation has two inputs; `Tensor::cat` splits its gradient back.

use candle_core::{CpuStorage, CustomOp2, Layout, Shape, Tensor};
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use rayon::prelude::*;
use std::sync::Mutex;

/// Groups per parallel chunk.
const CHUNK: usize = 64;

/// The fused operation: `groups × members` rows of `widths[0]` values in, `groups ×
/// widths[2]` out.
#[derive(Debug, Default)]
pub struct GroupPerceptron {
    /// Groups `G`.
    pub groups: usize,
    /// Members per group `K`.
    pub members: usize,
    /// `[c₀, c₁, c₂]`.
    pub widths: [usize; 3],
    /// A ReLU after the maximum (the set-abstraction levels), or none (the global level's
    /// linear last layer).
    pub relu_last: bool,
    /// The forward pass's maxima and their members, kept for the backward pass (the same
    /// operation instance serves both).
    pub saved: Mutex<Option<(Vec<f64>, Vec<u32>)>>,
}

/// Offsets of `W₁`, `b₁`, `W₂`, `b₂` in the packed vector, and its length.
fn offsets(w: [usize; 3]) -> [usize; 5] {
    let a = 0;
    let b = a + w[0] * w[1];
    let c = b + w[1];
    let d = c + w[1] * w[2];
    [a, b, c, d, d + w[2]]
}

/// The packed parameter vector of `W₁ (c₀ × c₁)`, `b₁ (c₁)`, `W₂ (c₁ × c₂)`, `b₂ (c₂)`.
pub fn pack(w1: &Tensor, b1: &Tensor, w2: &Tensor, b2: &Tensor) -> candle_core::Result<Tensor> {
    Tensor::cat(
        &[
            &w1.flatten_all()?,
            &b1.flatten_all()?,
            &w2.flatten_all()?,
            &b2.flatten_all()?,
        ],
        0,
    )
}

fn slice<'a>(s: &'a CpuStorage, l: &Layout, what: &str) -> candle_core::Result<&'a [f64]> {
    crate::linalg::contiguous_f64(s, l, &format!("group_perceptron: {what}"))
}

/// `out = x W + b` (rows of `x` are `cin` wide, `W` is `cin × cout` row-major), then
/// `max(·, 0)` when `relu`: faer's matrix product on one thread (the chunks are the
/// parallel work).
fn affine(x: &[f64], w: &[f64], b: &[f64], cin: usize, cout: usize, relu: bool, out: &mut [f64]) {
    let r = x.len() / cin;
    matmul(
        MatMut::from_row_major_slice_mut(out, r, cout),
        Accum::Replace,
        MatRef::from_row_major_slice(x, r, cin),
        MatRef::from_row_major_slice(w, cin, cout),
        1.0,
        Par::Seq,
    );
    for row in out.chunks_mut(cout) {
        for (v, c) in row.iter_mut().zip(b) {
            *v += c;
            if relu {
                *v = v.max(0.0);
            }
        }
    }
}

impl GroupPerceptron {
    fn check(&self, x: usize, p: usize) -> candle_core::Result<()> {
        let [c0, _, _] = self.widths;
        if x != self.groups * self.members * c0 || p != offsets(self.widths)[4] {
            candle_core::bail!(
                "group_perceptron: {x} inputs and {p} parameters for {} groups of {} members and widths {:?}",
                self.groups,
                self.members,
                self.widths
            );
        }
        if self.members == 0 || self.widths.contains(&0) {
            candle_core::bail!(
                "group_perceptron: groups need at least one member and every width at least one channel"
            );
        }
        Ok(())
    }

    /// `H = relu(X W₁ + b₁)` of a chunk's `r` member rows `x` into `h` (`r × c₁`).
    fn hidden(&self, x: &[f64], p: &[f64], h: &mut [f64]) {
        let [c0, c1, _] = self.widths;
        let o = offsets(self.widths);
        affine(x, &p[o[0]..o[1]], &p[o[1]..o[2]], c0, c1, true, h);
    }

    /// `Z = H W₂ + b₂` into `z` (`r × c₂`).
    fn output(&self, h: &[f64], p: &[f64], z: &mut [f64]) {
        let [_, c1, c2] = self.widths;
        let o = offsets(self.widths);
        affine(h, &p[o[2]..o[3]], &p[o[3]..o[4]], c1, c2, false, z);
    }

    /// Each group's maximum per channel and the member attaining it (the first).
    fn maxima(&self, x: &[f64], p: &[f64]) -> (Vec<f64>, Vec<u32>) {
        let [c0, c1, c2] = self.widths;
        let k = self.members;
        let mut best = vec![0.0; self.groups * c2];
        let mut arg = vec![0u32; self.groups * c2];
        best.par_chunks_mut(CHUNK * c2)
            .zip(arg.par_chunks_mut(CHUNK * c2))
            .zip(x.par_chunks(CHUNK * k * c0))
            .for_each(|((best, arg), x)| {
                let r = x.len() / c0;
                let mut h = vec![0.0; r * c1];
                let mut z = vec![0.0; r * c2];
                self.hidden(x, p, &mut h);
                self.output(&h, p, &mut z);
                for ((b, a), zg) in best
                    .chunks_mut(c2)
                    .zip(arg.chunks_mut(c2))
                    .zip(z.chunks(k * c2))
                {
                    b.copy_from_slice(&zg[..c2]);
                    a.fill(0);
                    for (m, zm) in zg.chunks(c2).enumerate().skip(1) {
                        for j in 0..c2 {
                            if zm[j] > b[j] {
                                b[j] = zm[j];
                                a[j] = m as u32;
                            }
                        }
                    }
                }
            });
        (best, arg)
    }
}

impl CustomOp2 for GroupPerceptron {
    fn name(&self) -> &'static str {
        "group_perceptron"
    }

    fn cpu_fwd(
        &self,
        s1: &CpuStorage,
        l1: &Layout,
        s2: &CpuStorage,
        l2: &Layout,
    ) -> candle_core::Result<(CpuStorage, Shape)> {
        let x = slice(s1, l1, "the member rows")?;
        let p = slice(s2, l2, "the parameters")?;
        self.check(x.len(), p.len())?;
        let (mut y, arg) = self.maxima(x, p);
        if let Ok(mut saved) = self.saved.lock() {
            *saved = Some((y.clone(), arg));
        }
        if self.relu_last {
            y.iter_mut().for_each(|v| *v = v.max(0.0));
        }
        Ok((
            CpuStorage::F64(y),
            Shape::from((self.groups, self.widths[2])),
        ))
    }

    fn bwd(
        &self,
        x: &Tensor,
        p: &Tensor,
        _res: &Tensor,
        grad: &Tensor,
    ) -> candle_core::Result<(Option<Tensor>, Option<Tensor>)> {
        let [c0, c1, c2] = self.widths;
        let k = self.members;
        let o = offsets(self.widths);
        let xv = x.flatten_all()?.to_vec1::<f64>()?;
        let pv = p.flatten_all()?.to_vec1::<f64>()?;
        let gv = grad.contiguous()?.flatten_all()?.to_vec1::<f64>()?;
        self.check(xv.len(), pv.len())?;
        let kept = self.saved.lock().ok().and_then(|mut s| s.take());
        let (best, arg) = match kept {
            Some(v) if v.0.len() == self.groups * c2 => v,
            _ => self.maxima(&xv, &pv),
        };
        let w1 = MatRef::from_row_major_slice(&pv[o[0]..o[1]], c0, c1);
        let w2 = MatRef::from_row_major_slice(&pv[o[2]..o[3]], c1, c2);
        let mut gx = vec![0.0; xv.len()];
        let partial: Vec<Vec<f64>> = gx
            .par_chunks_mut(CHUNK * k * c0)
            .zip(xv.par_chunks(CHUNK * k * c0))
            .enumerate()
            .map(|(chunk, (gx, x))| {
                let r = x.len() / c0;
                let first = chunk * CHUNK;
                let mut h = vec![0.0; r * c1];
                self.hidden(x, &pv, &mut h);
                // ∂Z: each channel's gradient on the member of its maximum.
                let mut dz = vec![0.0; r * c2];
                for g in 0..r / k {
                    for j in 0..c2 {
                        let at = (first + g) * c2 + j;
                        if !self.relu_last || best[at] > 0.0 {
                            dz[(g * k + arg[at] as usize) * c2 + j] = gv[at];
                        }
                    }
                }
                let dzm = MatRef::from_row_major_slice(&dz, r, c2);
                let hm = MatRef::from_row_major_slice(&h, r, c1);
                let mut gp = vec![0.0; o[4]];
                // ∂W₂ = Hᵀ ∂Z, ∂b₂ = Σ ∂Z.
                matmul(
                    MatMut::from_row_major_slice_mut(&mut gp[o[2]..o[3]], c1, c2),
                    Accum::Replace,
                    hm.transpose(),
                    dzm,
                    1.0,
                    Par::Seq,
                );
                for row in dz.chunks(c2) {
                    for (a, v) in gp[o[3]..o[4]].iter_mut().zip(row) {
                        *a += v;
                    }
                }
                // ∂H = ∂Z W₂ᵀ ⊙ [H > 0].
                let mut dh = vec![0.0; r * c1];
                matmul(
                    MatMut::from_row_major_slice_mut(&mut dh, r, c1),
                    Accum::Replace,
                    dzm,
                    w2.transpose(),
                    1.0,
                    Par::Seq,
                );
                for (d, &hv) in dh.iter_mut().zip(&h) {
                    if hv <= 0.0 {
                        *d = 0.0;
                    }
                }
                let dhm = MatRef::from_row_major_slice(&dh, r, c1);
                // ∂W₁ = Xᵀ ∂H, ∂b₁ = Σ ∂H, ∂X = ∂H W₁ᵀ.
                matmul(
                    MatMut::from_row_major_slice_mut(&mut gp[o[0]..o[1]], c0, c1),
                    Accum::Replace,
                    MatRef::from_row_major_slice(x, r, c0).transpose(),
                    dhm,
                    1.0,
                    Par::Seq,
                );
                for row in dh.chunks(c1) {
                    for (a, v) in gp[o[1]..o[2]].iter_mut().zip(row) {
                        *a += v;
                    }
                }
                matmul(
                    MatMut::from_row_major_slice_mut(gx, r, c0),
                    Accum::Replace,
                    dhm,
                    w1.transpose(),
                    1.0,
                    Par::Seq,
                );
                gp
            })
            .collect();
        let mut gp = vec![0.0; o[4]];
        for part in &partial {
            for (a, b) in gp.iter_mut().zip(part) {
                *a += b;
            }
        }
        Ok((
            Some(Tensor::from_vec(gx, x.shape(), x.device())?),
            Some(Tensor::from_vec(gp, p.shape(), p.device())?),
        ))
    }
}

/// [`GroupPerceptron`] on `x` (`groups·members × c₀`) with the packed parameters `p`:
/// `groups × c₂`.
pub fn group_perceptron(
    x: &Tensor,
    p: &Tensor,
    op: GroupPerceptron,
) -> candle_core::Result<Tensor> {
    x.contiguous()?.apply_op2(&p.contiguous()?, op)
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{DType, Device, Var};
    use rand::{Rng, SeedableRng};

    /// The composed form: `relu(x W₁ + b₁) W₂ + b₂`, a ReLU or not, the maximum per group.
    fn composed(
        x: &Tensor,
        w: [&Var; 4],
        g: usize,
        k: usize,
        relu_last: bool,
    ) -> candle_core::Result<Tensor> {
        let h = x
            .matmul(w[0].as_tensor())?
            .broadcast_add(w[1].as_tensor())?
            .relu()?;
        let mut z = h
            .matmul(w[2].as_tensor())?
            .broadcast_add(w[3].as_tensor())?;
        if relu_last {
            z = z.relu()?;
        }
        z.reshape((g, k, ()))?.max(1)
    }

    #[test]
    fn the_fused_group_perceptron_equals_the_composed_one_and_its_gradients() {
        let dev = Device::Cpu;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        // 150 groups (three chunks, the last partial) of 5 members, widths 4 → 7 → 6.
        let (g, k, c) = (150, 5, [4, 7, 6]);
        let mut rand =
            |n: usize| -> Vec<f64> { (0..n).map(|_| rng.random::<f64>() - 0.5).collect() };
        let x = Var::from_vec(rand(g * k * c[0]), (g * k, c[0]), &dev).unwrap();
        let w: Vec<Var> = [vec![c[0], c[1]], vec![c[1]], vec![c[1], c[2]], vec![c[2]]]
            .iter()
            .map(|s| Var::from_vec(rand(s.iter().product()), s.as_slice(), &dev).unwrap())
            .collect();
        for relu_last in [true, false] {
            let op = GroupPerceptron {
                groups: g,
                members: k,
                widths: c,
                relu_last,
                ..Default::default()
            };
            let p = pack(
                w[0].as_tensor(),
                w[1].as_tensor(),
                w[2].as_tensor(),
                w[3].as_tensor(),
            )
            .unwrap();
            let fused = group_perceptron(x.as_tensor(), &p, op).unwrap();
            let plain =
                composed(x.as_tensor(), [&w[0], &w[1], &w[2], &w[3]], g, k, relu_last).unwrap();
            assert_eq!(fused.dims(), &[g, c[2]]);
            let (a, b) = (
                fused.flatten_all().unwrap().to_vec1::<f64>().unwrap(),
                plain.flatten_all().unwrap().to_vec1::<f64>().unwrap(),
            );
            for (u, v) in a.iter().zip(&b) {
                assert!((u - v).abs() < 1e-14, "{u} vs {v}");
            }
            // The gradients of a weighted sum, through the fused and the composed forms.
            let weights = Tensor::from_vec(rand(g * c[2]), (g, c[2]), &dev).unwrap();
            let gf = (fused * &weights)
                .unwrap()
                .sum_all()
                .unwrap()
                .backward()
                .unwrap();
            let gc = (plain * &weights)
                .unwrap()
                .sum_all()
                .unwrap()
                .backward()
                .unwrap();
            for v in std::iter::once(&x).chain(&w) {
                let (a, b) = (
                    gf.get(v)
                        .unwrap()
                        .flatten_all()
                        .unwrap()
                        .to_vec1::<f64>()
                        .unwrap(),
                    gc.get(v)
                        .unwrap()
                        .flatten_all()
                        .unwrap()
                        .to_vec1::<f64>()
                        .unwrap(),
                );
                let scale = b.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                for (u, v) in a.iter().zip(&b) {
                    assert!(
                        (u - v).abs() < 1e-12 * scale,
                        "relu_last {relu_last}: {u} vs {v}"
                    );
                }
            }
        }
        // Shapes that do not agree are refused.
        let op = GroupPerceptron {
            groups: g + 1,
            members: k,
            widths: c,
            relu_last: true,
            ..Default::default()
        };
        let p = Tensor::zeros(offsets(c)[4], DType::F64, &dev).unwrap();
        assert!(group_perceptron(x.as_tensor(), &p, op).is_err());
    }
}
