//! Covariance functions of feature vectors as differentiable candle functions of their
//! hyperparameters (docs/math.md §14.2).
//!
//! Inputs are row matrices: `x` is `n × d`, `z` is `m × d`, `f64`. [`Kernel::cross`] returns
//! the `n × m` matrix `k(xᵢ, zⱼ)`, [`Kernel::diag`] the `n` values `k(xᵢ, xᵢ)`. Positive
//! hyperparameters are stored through softplus (`θ = log(1 + eʳ)`, `r` the raw variable), as
//! GPyTorch does.
//!
//! * RBF (ARD): `σ² exp(−½ Σ_p (x_p − z_p)² / ℓ_p²)`.
//! * Matérn (ARD, ν ∈ {½, 3/2, 5/2}) of `r = ‖(x − z)/ℓ‖`: `σ² e^{−r}`,
//!   `σ² (1 + √3 r) e^{−√3 r}`, `σ² (1 + √5 r + 5r²/3) e^{−√5 r}` (docs/math.md §14.2).
//! * GAC (docs/math.md §14.2, our reconstruction of the thesis's GAC-GP layer): an anchor-based
//!   feature map `K(x, x') = s² Σ_m T(x, c_m) W_m T(c_m, x')`, with
//!   `T(x, c) = (1/4π) Σ_{n=1}^{10} e^{−k_n ρ} cos(k_n ρ + α_n)`, `ρ = ‖x − c‖/ℓ` and
//!   `W_m = Σ_{m'} |T(c_m, c_{m'})|`. PSD by construction, rank at most the number of anchors.
//!   Anchors are fixed k-means centres of the training inputs or the layer's inducing points.
//! * Plain GAC (`gac-plain`, ablations only, docs/math.md §14.2): the base function itself as a
//!   covariance, `K(x, x') = s² T(x, x')` with `ρ = ‖x − x'‖/ℓ`. It is not PSD; the layer clamps
//!   `K_ZZ` by adding `|λ_min|` to its diagonal (the clamp of docs/math.md §14.2) and reports it.
//! * Spectral mixture (`smQ`, Wilson & Adams 2013, their eq. 12) with `Q` components:
//!   `σ² Σ_q w_q exp(−½ Σ_p (x_p − z_p)²/ℓ_qp²) cos(2π (x − z)·μ_q)` with mixture weights
//!   `w = softmax(raw)` (so `k(x, x) = σ²`), lengthscales `ℓ_qp = 1/(2π √v_qp)` of the spectral
//!   Gaussians' variances `v_qp`, and frequencies `μ_q ∈ Rᵈ`. Component 0 starts at `μ = 0`
//!   (an RBF); component `q ≥ 1` starts at `μ_q ~ N(0, (q / (2π ℓ₀))² I)` from a fixed seed,
//!   so that `2π (x − z)·μ_q` has a spread of about `q` radians at the initial lengthscale
//!   `ℓ₀`. GPyTorch's `SpectralMixtureKernel` multiplies one mixture per input dimension
//!   instead, which costs `d` times more on feature vectors and is a different kernel.

use crate::param::{inverse_softplus, softplus, Named};
use crate::GpError;
use candle_core::{DType, Device, Shape, Tensor, Var};
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The number of terms of the GAC base function `T` (the thesis's "ten mixtures").
pub const GAC_TERMS: usize = 10;

/// The number of spectral mixture components of `sm` without a count.
pub const SM_COMPONENTS: usize = 4;

/// The most spectral mixture components a layer description may ask for.
pub const MAX_SM_COMPONENTS: usize = 64;

/// Which covariance function, as written in a layer description (`rbf`, `matern52`, `gac`,
/// `gac-plain`, `sm`, `sm8`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KernelName {
    /// Squared exponential with one lengthscale per input dimension.
    Rbf,
    /// Matérn ν = 1/2 (exponential), ARD.
    Matern12,
    /// Matérn ν = 3/2, ARD.
    Matern32,
    /// Matérn ν = 5/2, ARD.
    Matern52,
    /// The GAC kernel of docs/math.md §14.2 with its anchors at the layer's inducing points.
    Gac,
    /// The GAC kernel with fixed anchors: `C = 64` k-means centres of the layer's training
    /// inputs (docs/math.md §14.2's other choice; fewer when there are fewer rows).
    GacKmeans,
    /// The plain GAC base function `s² T(x, x')` (not PSD; ablations only, with the
    /// eigenvalue clamp of `K_ZZ`, docs/math.md §14.2).
    GacPlain,
    /// The spectral mixture kernel with this many components.
    SpectralMixture {
        /// Number of Gaussian components of the spectral density (1 to [`MAX_SM_COMPONENTS`]).
        components: usize,
    },
}

impl KernelName {
    /// Parses `rbf`, `matern12`, `matern32`, `matern52` (or `matern`), `gac`, `gac-kmeans`,
    /// `gac-plain`,
    /// `sm` ([`SM_COMPONENTS`] components) and `smQ` (`Q` components, 1 to
    /// [`MAX_SM_COMPONENTS`]).
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "rbf" => Self::Rbf,
            "matern12" => Self::Matern12,
            "matern32" => Self::Matern32,
            "matern52" | "matern" => Self::Matern52,
            "gac" => Self::Gac,
            "gac-kmeans" | "gac_kmeans" => Self::GacKmeans,
            "gac-plain" | "gac_plain" => Self::GacPlain,
            "sm" => Self::SpectralMixture {
                components: SM_COMPONENTS,
            },
            _ => {
                let q: usize = s.strip_prefix("sm")?.parse().ok()?;
                if !(1..=MAX_SM_COMPONENTS).contains(&q) {
                    return None;
                }
                Self::SpectralMixture { components: q }
            }
        })
    }

    /// Whether the covariance is built from the GAC base function (and has its wave numbers
    /// and phases).
    pub fn is_gac(self) -> bool {
        matches!(self, Self::Gac | Self::GacKmeans | Self::GacPlain)
    }
}

/// The name [`KernelName::parse`] reads (`sm4` for four components).
impl std::fmt::Display for KernelName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Rbf => f.write_str("rbf"),
            Self::Matern12 => f.write_str("matern12"),
            Self::Matern32 => f.write_str("matern32"),
            Self::Matern52 => f.write_str("matern52"),
            Self::Gac => f.write_str("gac"),
            Self::GacKmeans => f.write_str("gac-kmeans"),
            Self::GacPlain => f.write_str("gac-plain"),
            Self::SpectralMixture { components } => write!(f, "sm{components}"),
        }
    }
}

/// A covariance function with its trainable hyperparameters.
pub struct Kernel {
    name: KernelName,
    /// Raw (pre-softplus) signal variance, shape `[1]`.
    raw_variance: Var,
    /// Raw lengthscales: `[d]` for RBF and Matérn (ARD), `[1]` for GAC, `[Q, d]` for the
    /// spectral mixture.
    raw_lengthscale: Var,
    /// GAC only: raw wave numbers `k_n` (`[10]`, softplus) and phases `α_n` (`[10]`, clipped to
    /// `[0, π/2]` when used).
    gac: Option<(Var, Var)>,
    /// Spectral mixture only: raw mixture weights (`[Q]`, softmax) and frequencies `μ`
    /// (`[Q, d]`).
    sm: Option<(Var, Var)>,
}

impl Kernel {
    /// A kernel on `dim`-dimensional inputs with all lengthscales `lengthscale` and signal
    /// variance `variance`. GAC starts from `k_n = √(0.2 π n)` and `α_n` evenly spaced on
    /// `[0, π/2]` (docs/math.md §14.2).
    pub fn new(
        name: KernelName,
        dim: usize,
        lengthscale: f64,
        variance: f64,
        device: &Device,
    ) -> Result<Self, GpError> {
        if !(lengthscale > 0.0 && lengthscale.is_finite()) {
            return Err(GpError::Parameter(format!(
                "the initial lengthscale must be positive and finite, got {lengthscale}"
            )));
        }
        if !(variance > 0.0 && variance.is_finite()) {
            return Err(GpError::Parameter(format!(
                "the initial signal variance must be positive and finite, got {variance}"
            )));
        }
        let shape = match name {
            KernelName::Gac | KernelName::GacKmeans | KernelName::GacPlain => {
                Shape::from_dims(&[1])
            }
            KernelName::SpectralMixture { components } => {
                if !(1..=MAX_SM_COMPONENTS).contains(&components) {
                    return Err(GpError::Parameter(format!(
                        "a spectral mixture has 1 to {MAX_SM_COMPONENTS} components, not {components}"
                    )));
                }
                Shape::from_dims(&[components, dim])
            }
            _ => Shape::from_dims(&[dim]),
        };
        let raw_lengthscale = Var::from_vec(
            vec![inverse_softplus(lengthscale); shape.elem_count()],
            shape,
            device,
        )?;
        let raw_variance = Var::from_vec(vec![inverse_softplus(variance)], 1, device)?;
        let sm = if let KernelName::SpectralMixture { components } = name {
            // A fixed seed: the same kernel description always starts at the same frequencies.
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x5eed_5ec7);
            let mut mu = vec![0.0; components * dim];
            for q in 1..components {
                let spread = q as f64 / (2.0 * PI * lengthscale);
                for v in &mut mu[q * dim..(q + 1) * dim] {
                    *v = spread * rng.sample::<f64, _>(rand_distr::StandardNormal);
                }
            }
            Some((
                Var::from_vec(vec![0.0; components], components, device)?,
                Var::from_vec(mu, (components, dim), device)?,
            ))
        } else {
            None
        };
        let gac = if name.is_gac() {
            let k: Vec<f64> = (1..=GAC_TERMS)
                .map(|n| inverse_softplus((0.2 * PI * n as f64).sqrt()))
                .collect();
            let a: Vec<f64> = (0..GAC_TERMS)
                .map(|n| 0.5 * PI * n as f64 / (GAC_TERMS - 1) as f64)
                .collect();
            Some((
                Var::from_vec(k, GAC_TERMS, device)?,
                Var::from_vec(a, GAC_TERMS, device)?,
            ))
        } else {
            None
        };
        Ok(Self {
            name,
            raw_variance,
            raw_lengthscale,
            gac,
            sm,
        })
    }

    /// Sets the signal variance and every lengthscale.
    pub fn set(&self, lengthscale: f64, variance: f64) -> Result<(), GpError> {
        let shape = self.raw_lengthscale.as_tensor().shape().clone();
        let dev = self.raw_lengthscale.as_tensor().device().clone();
        self.raw_lengthscale.set(&Tensor::from_vec(
            vec![inverse_softplus(lengthscale); shape.elem_count()],
            shape,
            &dev,
        )?)?;
        self.raw_variance.set(&Tensor::from_vec(
            vec![inverse_softplus(variance)],
            1,
            &dev,
        )?)?;
        Ok(())
    }

    /// Spectral mixture only: sets the raw mixture weights (`Q`, before the softmax), the
    /// frequencies `μ` (`Q × d`, row-major) and the lengthscales `ℓ` (`Q × d`).
    pub fn set_sm(&self, raw_weights: &[f64], mu: &[f64], ell: &[f64]) -> Result<(), GpError> {
        let Some((rw, rm)) = &self.sm else {
            return Err(GpError::Parameter(
                "only the spectral mixture kernel has mixture weights".into(),
            ));
        };
        let dims = rm.as_tensor().dims().to_vec();
        if raw_weights.len() != dims[0] || mu.len() != dims[0] * dims[1] || ell.len() != mu.len() {
            return Err(GpError::Parameter(format!(
                "a spectral mixture of {} components on {} inputs needs {} weights and {} frequencies and lengthscales",
                dims[0],
                dims[1],
                dims[0],
                dims[0] * dims[1]
            )));
        }
        let dev = rm.as_tensor().device().clone();
        rw.set(&Tensor::from_vec(raw_weights.to_vec(), dims[0], &dev)?)?;
        rm.set(&Tensor::from_vec(mu.to_vec(), dims.clone(), &dev)?)?;
        let raw: Vec<f64> = ell.iter().map(|&v| inverse_softplus(v)).collect();
        self.raw_lengthscale
            .set(&Tensor::from_vec(raw, dims, &dev)?)?;
        Ok(())
    }

    /// GAC and plain GAC only: sets the wave numbers `k_n` and phases `α_n` (10 each).
    pub fn set_gac(&self, k: &[f64], alpha: &[f64]) -> Result<(), GpError> {
        let Some((rk, ra)) = &self.gac else {
            return Err(GpError::Parameter(
                "only the GAC kernel has wave numbers".into(),
            ));
        };
        if k.len() != GAC_TERMS || alpha.len() != GAC_TERMS {
            return Err(GpError::Parameter(format!(
                "the GAC kernel has {GAC_TERMS} terms"
            )));
        }
        let dev = rk.as_tensor().device().clone();
        let kr: Vec<f64> = k.iter().map(|&v| inverse_softplus(v)).collect();
        rk.set(&Tensor::from_vec(kr, GAC_TERMS, &dev)?)?;
        ra.set(&Tensor::from_vec(alpha.to_vec(), GAC_TERMS, &dev)?)?;
        Ok(())
    }

    /// Which covariance function this is.
    pub fn name(&self) -> KernelName {
        self.name
    }

    /// The signal variance `σ²` (GAC: `s²`).
    pub fn variance(&self) -> Result<Tensor, GpError> {
        Ok(softplus(self.raw_variance.as_tensor())?)
    }

    /// The lengthscales, `[d]` (ARD), `[1]` (GAC) or `[Q, d]` (spectral mixture).
    pub fn lengthscale(&self) -> Result<Tensor, GpError> {
        Ok(softplus(self.raw_lengthscale.as_tensor())?)
    }

    /// The `n × m` covariance between the rows of `x` and of `z`. `anchors` (`c × d`) are the
    /// GAC kernel's anchors and are ignored by the others.
    pub fn cross(&self, x: &Tensor, z: &Tensor, anchors: &Tensor) -> Result<Tensor, GpError> {
        let var = self.variance()?;
        Ok(match self.name {
            KernelName::Gac | KernelName::GacKmeans => {
                let (fx, w) = self.gac_features(x, anchors)?;
                let fz = if z.id() == x.id() {
                    fx.clone()
                } else {
                    self.gac_features_with(z, anchors, &w)?
                };
                fx.matmul(&fz.t()?)?.broadcast_mul(&var)?
            }
            KernelName::GacPlain => self.gac_base(x, z)?.broadcast_mul(&var)?,
            KernelName::SpectralMixture { .. } => self.sm_cross(x, z)?.broadcast_mul(&var)?,
            _ => {
                let ell = self.lengthscale()?.unsqueeze(0)?;
                let xs = x.broadcast_div(&ell)?;
                let d2 = if x.id() == z.id() {
                    sq_dist(&xs, &xs)?
                } else {
                    sq_dist(&xs, &z.broadcast_div(&ell)?)?
                };
                self.stationary(&d2)?.broadcast_mul(&var)?
            }
        })
    }

    /// `k(z, x)` (`m × n`) and `k(xᵢ, xᵢ)` (`n`) together: the GAC feature map of `x` is
    /// computed once for both.
    pub fn cross_t_and_diag(
        &self,
        z: &Tensor,
        x: &Tensor,
        anchors: &Tensor,
    ) -> Result<(Tensor, Tensor), GpError> {
        match self.name {
            KernelName::Gac | KernelName::GacKmeans => {
                let var = self.variance()?;
                let (fz, w) = self.gac_features(z, anchors)?;
                let fx = self.gac_features_with(x, anchors, &w)?;
                let kzx = fz.matmul(&fx.t()?)?.broadcast_mul(&var)?;
                let diag = fx.sqr()?.sum(1)?.broadcast_mul(&var)?;
                Ok((kzx, diag))
            }
            _ => Ok((self.cross(z, x, anchors)?, self.diag(x, anchors)?)),
        }
    }

    /// `k(xᵢ, xᵢ)` for the `n` rows of `x`.
    pub fn diag(&self, x: &Tensor, anchors: &Tensor) -> Result<Tensor, GpError> {
        let var = self.variance()?;
        Ok(match self.name {
            KernelName::Gac | KernelName::GacKmeans => {
                let (fx, _) = self.gac_features(x, anchors)?;
                fx.sqr()?.sum(1)?.broadcast_mul(&var)?
            }
            KernelName::GacPlain => {
                let (k, a) = self.gac_parameters()?;
                let zero = Tensor::zeros((1, 1), DType::F64, x.device())?;
                let t0 = crate::gac::gac_base(&zero, &k, &a)?.reshape(1)?;
                (t0 * var)?.broadcast_as(x.dim(0)?)?.contiguous()?
            }
            _ => var.broadcast_as(x.dim(0)?)?.contiguous()?,
        })
    }

    /// The stationary profile of RBF and Matérn as a function of the scaled squared distance.
    fn stationary(&self, d2: &Tensor) -> candle_core::Result<Tensor> {
        match self.name {
            KernelName::Rbf => (d2 * -0.5)?.exp(),
            KernelName::Matern12 => distance(d2)?.neg()?.exp(),
            KernelName::Matern32 => {
                let r = (distance(d2)? * 3f64.sqrt())?;
                (&r + 1.0)? * r.neg()?.exp()?
            }
            KernelName::Matern52 => {
                let r = (distance(d2)? * 5f64.sqrt())?;
                ((&r + 1.0)? + (r.sqr()? / 3.0)?)? * r.neg()?.exp()?
            }
            _ => Err(candle_core::Error::Msg(format!(
                "the {} kernel has no radial profile",
                self.name
            ))),
        }
    }

    /// `Σ_q w_q exp(−½ ‖(x − z)/ℓ_q‖²) cos(2π (x − z)·μ_q)`, `n × m`, one component at a time
    /// (each needs only `n × m` temporaries).
    fn sm_cross(&self, x: &Tensor, z: &Tensor) -> Result<Tensor, GpError> {
        let Some((raw_w, mu)) = self.sm.as_ref() else {
            return Err(GpError::Parameter(format!(
                "the {} kernel has no mixture weights",
                self.name
            )));
        };
        let raw = raw_w.as_tensor();
        let e = raw.broadcast_sub(&raw.max_keepdim(0)?.detach())?.exp()?;
        let w = e.broadcast_div(&e.sum_keepdim(0)?)?;
        let ell = self.lengthscale()?;
        let same = x.id() == z.id();
        let mut total: Option<Tensor> = None;
        for q in 0..raw.dim(0)? {
            let lq = ell.get(q)?.unsqueeze(0)?;
            let xs = x.broadcast_div(&lq)?;
            let d2 = if same {
                sq_dist(&xs, &xs)?
            } else {
                sq_dist(&xs, &z.broadcast_div(&lq)?)?
            };
            let mq = mu.as_tensor().get(q)?.unsqueeze(1)?;
            let px = x.matmul(&mq)?;
            let pz = if same { px.clone() } else { z.matmul(&mq)? };
            let phase = (px.broadcast_sub(&pz.t()?)? * (2.0 * PI))?;
            let term =
                ((d2 * -0.5)?.exp()? * phase.cos()?)?.broadcast_mul(&w.get(q)?.reshape((1, 1))?)?;
            total = Some(match total {
                None => term,
                Some(t) => (t + term)?,
            });
        }
        total.ok_or_else(|| GpError::Parameter("a spectral mixture without components".into()))
    }

    /// The wave numbers `k_n` (softplus) and phases `α_n` (clipped to `[0, π/2]`).
    fn gac_parameters(&self) -> Result<(Tensor, Tensor), GpError> {
        let Some((raw_k, raw_a)) = self.gac.as_ref() else {
            return Err(GpError::Parameter(format!(
                "the {} kernel has no GAC wave numbers",
                self.name
            )));
        };
        Ok((
            softplus(raw_k.as_tensor())?,
            raw_a.as_tensor().clamp(0.0, 0.5 * PI)?,
        ))
    }

    /// The GAC base function `T(x, c)` for the rows of `x` against the anchors, `n × c`.
    fn gac_base(&self, x: &Tensor, anchors: &Tensor) -> Result<Tensor, GpError> {
        let (k, a) = self.gac_parameters()?;
        let rho = distance(&sq_dist(x, anchors)?)?.broadcast_div(&self.lengthscale()?)?;
        Ok(crate::gac::gac_base(&rho, &k, &a)?)
    }

    /// The GAC feature map `T(x, C) ⊙ √W`, `n × c`, and `√W`.
    fn gac_features(&self, x: &Tensor, anchors: &Tensor) -> Result<(Tensor, Tensor), GpError> {
        let tcc = self.gac_base(anchors, anchors)?;
        let w = tcc.abs()?.sum(1)?.sqrt()?.unsqueeze(0)?;
        if x.id() == anchors.id() {
            // The features of the anchors themselves: T(C, C) is already at hand.
            return Ok((tcc.broadcast_mul(&w)?, w));
        }
        let f = self.gac_features_with(x, anchors, &w)?;
        Ok((f, w))
    }

    fn gac_features_with(
        &self,
        x: &Tensor,
        anchors: &Tensor,
        sqrt_w: &Tensor,
    ) -> Result<Tensor, GpError> {
        Ok(self.gac_base(x, anchors)?.broadcast_mul(sqrt_w)?)
    }
}

impl Named for Kernel {
    fn named(&self, prefix: &str, out: &mut Vec<(String, Var)>) {
        out.push((format!("{prefix}variance"), self.raw_variance.clone()));
        out.push((format!("{prefix}lengthscale"), self.raw_lengthscale.clone()));
        if let Some((k, a)) = &self.gac {
            out.push((format!("{prefix}gac_k"), k.clone()));
            out.push((format!("{prefix}gac_alpha"), a.clone()));
        }
        if let Some((w, mu)) = &self.sm {
            out.push((format!("{prefix}sm_weights"), w.clone()));
            out.push((format!("{prefix}sm_frequencies"), mu.clone()));
        }
    }
}

/// Squared Euclidean distances between the rows of `x` (`n × d`) and `z` (`m × d`), `n × m`,
/// clamped at zero (the expansion `‖x‖² + ‖z‖² − 2 x·z` can round below it). When `x` and `z`
/// are the same tensor the diagonal is exactly zero: the expansion leaves rounding noise of
/// order `ε‖x‖²` there, which `√` would turn into `√ε‖x‖` and into noisy gradients.
pub fn sq_dist(x: &Tensor, z: &Tensor) -> candle_core::Result<Tensor> {
    let nx = x.sqr()?.sum_keepdim(1)?;
    let nz = z.sqr()?.sum_keepdim(1)?.t()?;
    let xz = x.matmul(&z.t()?)?;
    let d2 = nx
        .broadcast_add(&nz)?
        .broadcast_sub(&(xz * 2.0)?)?
        .maximum(0.0)?;
    if x.id() == z.id() {
        let n = x.dim(0)?;
        let off = (Tensor::eye(n, d2.dtype(), d2.device())?.neg()? + 1.0)?;
        d2 * off
    } else {
        Ok(d2)
    }
}

/// `√d²` with `d²` clamped below at 1e-30 first, so that the gradient at coincident points is
/// zero instead of `0 · ∞` (GPyTorch does the same).
fn distance(d2: &Tensor) -> candle_core::Result<Tensor> {
    d2.maximum(1e-30)?.sqrt()
}

/// The median of the pairwise Euclidean distances between the rows of `x` (`n × d`, at most
/// the first 2,000 rows are used), the initial lengthscale of every kernel here. A set whose
/// points all coincide gives 1.
pub fn median_distance(x: &[f64], d: usize) -> f64 {
    let n = x.len().checked_div(d).unwrap_or(0).min(2000);
    if n < 2 {
        return 1.0;
    }
    // ‖xᵢ − xⱼ‖² = ‖xᵢ‖² + ‖xⱼ‖² − 2 xᵢ·xⱼ with the Gram matrix by faer's matrix product,
    // after centring (which leaves distances alone and keeps the expansion accurate).
    let mean: Vec<f64> = (0..d)
        .map(|p| (0..n).map(|i| x[i * d + p]).sum::<f64>() / n as f64)
        .collect();
    let m = faer::Mat::<f64>::from_fn(n, d, |i, p| x[i * d + p] - mean[p]);
    let g = &m * m.transpose();
    let mut all = Vec::with_capacity(n * (n - 1) / 2);
    for i in 0..n {
        for j in i + 1..n {
            all.push((g[(i, i)] + g[(j, j)] - 2.0 * g[(i, j)]).max(0.0).sqrt());
        }
    }
    let mid = all.len() / 2;
    let (_, m, _) = all.select_nth_unstable_by(mid, |a, b| a.total_cmp(b));
    if *m > 0.0 && m.is_finite() {
        *m
    } else {
        1.0
    }
}

/// Evaluates `k(x, z)` into a row-major vector (for the closed-form references and tests).
pub fn cross_values(
    kernel: &Kernel,
    x: &Tensor,
    z: &Tensor,
    anchors: &Tensor,
) -> Result<Vec<f64>, GpError> {
    Ok(kernel
        .cross(x, z, anchors)?
        .flatten_all()?
        .to_dtype(DType::F64)?
        .to_vec1::<f64>()?)
}
