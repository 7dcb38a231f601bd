//! Likelihoods of the last layer's outputs and their variational expectations (docs/math.md §14.5).
//!
//! * Gaussian, noise variance `σ²` (softplus):
//!   `E_{N(f|μ,v)}[log N(y | f, σ²)] = −½ log(2πσ²) − ((y − μ)² + v) / (2σ²)`, in closed form.
//! * Softmax over `C` classes of `W f` (`W` the `C × D_L` mixing weights, learnable; without
//!   mixing `D_L = C` and `W = I`): `E[log softmax(W f)_y]` by `T` Monte-Carlo draws of `f`.

use crate::param::{inverse_softplus, softplus, Named};
use crate::GpError;
use candle_core::{DType, Device, Tensor, Var};
use rand::Rng;
use rand_distr::StandardNormal;

/// The observation model.
pub enum Likelihood {
    /// Real targets with Gaussian noise.
    Gaussian {
        /// Raw (pre-softplus) noise variance, `[1]`.
        raw_noise: Var,
    },
    /// Class labels `0..classes`.
    Softmax {
        /// Number of classes `C`.
        classes: usize,
        /// `C × D_L` mixing weights, or `None` for the plain softmax (`D_L = C`).
        mixing: Option<Var>,
        /// Monte-Carlo draws per expectation in training (GPyTorch's `num_likelihood_samples`).
        samples: usize,
    },
}

/// Standard normal draws as an `f64` tensor of the given shape, from the caller's generator.
pub fn normal(shape: &[usize], rng: &mut impl Rng, device: &Device) -> candle_core::Result<Tensor> {
    let n: usize = shape.iter().product();
    let v: Vec<f64> = (0..n).map(|_| rng.sample(StandardNormal)).collect();
    Tensor::from_vec(v, shape, device)
}

impl Likelihood {
    /// A Gaussian likelihood with noise variance `noise`.
    pub fn gaussian(noise: f64, device: &Device) -> Result<Self, GpError> {
        if !(noise > 0.0 && noise.is_finite()) {
            return Err(GpError::Parameter(format!(
                "the noise variance must be positive and finite, got {noise}"
            )));
        }
        Ok(Self::Gaussian {
            raw_noise: Var::from_vec(vec![inverse_softplus(noise)], 1, device)?,
        })
    }

    /// The noise variance of a Gaussian likelihood (`None` for softmax).
    pub fn noise(&self) -> Result<Option<f64>, GpError> {
        match self {
            Self::Gaussian { raw_noise } => {
                Ok(Some(softplus(raw_noise.as_tensor())?.to_vec1::<f64>()?[0]))
            }
            Self::Softmax { .. } => Ok(None),
        }
    }

    /// `Σ_rows E_{N(f | mean, var)}[log p(y | f)]` for `R × D_L` means and variances, with
    /// `y` an `R × D_L` matrix of targets (Gaussian) or an `R × C` one-hot matrix (softmax).
    pub fn expected_log_lik(
        &self,
        mean: &Tensor,
        var: &Tensor,
        y: &Tensor,
        rng: &mut impl Rng,
    ) -> Result<Tensor, GpError> {
        match self {
            Self::Gaussian { raw_noise } => {
                let noise = softplus(raw_noise.as_tensor())?;
                let sq = ((y - mean)?.sqr()? + var)?;
                let per = sq.broadcast_div(&(noise.clone() * 2.0)?)?;
                let log_norm = ((noise * (2.0 * std::f64::consts::PI))?.log()? * 0.5)?;
                let count = mean.elem_count() as f64;
                Ok((per.sum_all()?.neg()? - (log_norm * count)?.sum_all()?)?)
            }
            Self::Softmax {
                samples, mixing, ..
            } => {
                let lp = log_probs(mixing.as_ref(), mean, var, *samples, rng)?; // T × R × C
                let picked = lp.broadcast_mul(&y.unsqueeze(0)?)?.sum_all()?;
                Ok((picked / *samples as f64)?)
            }
        }
    }

    /// Class probabilities averaged over `t` draws, `R × C` (softmax only).
    pub fn class_probs(
        &self,
        mean: &Tensor,
        var: &Tensor,
        t: usize,
        rng: &mut impl Rng,
    ) -> Result<Tensor, GpError> {
        let Self::Softmax { mixing, .. } = self else {
            return Err(GpError::Parameter(
                "a Gaussian likelihood has no class probabilities".into(),
            ));
        };
        Ok(log_probs(mixing.as_ref(), mean, var, t, rng)?
            .exp()?
            .mean(0)?)
    }
}

/// `log softmax(W f)` for `t` draws of `f ~ N(mean, var)` (`W = I` without mixing):
/// `t × R × C`.
fn log_probs(
    mixing: Option<&Var>,
    mean: &Tensor,
    var: &Tensor,
    t: usize,
    rng: &mut impl Rng,
) -> Result<Tensor, GpError> {
    let (r, d) = mean.dims2()?;
    let eps = normal(&[t, r, d], rng, mean.device())?;
    let f = eps
        .broadcast_mul(&var.sqrt()?.unsqueeze(0)?)?
        .broadcast_add(&mean.unsqueeze(0)?)?;
    let logits = match mixing {
        Some(w) => f.broadcast_matmul(&w.as_tensor().t()?.unsqueeze(0)?)?,
        None => f,
    };
    let mx = logits.max_keepdim(2)?.detach();
    let shifted = logits.broadcast_sub(&mx)?;
    let lse = shifted.exp()?.sum_keepdim(2)?.log()?;
    Ok(shifted.broadcast_sub(&lse)?)
}

impl Named for Likelihood {
    fn named(&self, prefix: &str, out: &mut Vec<(String, Var)>) {
        match self {
            Self::Gaussian { raw_noise } => out.push((format!("{prefix}noise"), raw_noise.clone())),
            Self::Softmax { mixing, .. } => {
                if let Some(w) = mixing {
                    out.push((format!("{prefix}mixing"), w.clone()));
                }
            }
        }
    }
}

/// One-hot rows for labels `0..classes`, `n × classes` `f64`.
pub fn one_hot(labels: &[usize], classes: usize, device: &Device) -> Result<Tensor, GpError> {
    let mut v = vec![0.0; labels.len() * classes];
    for (i, &c) in labels.iter().enumerate() {
        if c >= classes {
            return Err(GpError::Parameter(format!(
                "sample {i} has the class {c} but there are {classes} classes"
            )));
        }
        v[i * classes + c] = 1.0;
    }
    Ok(Tensor::from_vec(v, (labels.len(), classes), device)?.to_dtype(DType::F64)?)
}
