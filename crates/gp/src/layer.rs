//! One whitened sparse variational GP layer (docs/math.md §14.3).
//!
//! A layer maps inputs `f ∈ R^{d_in}` to `d_out` independent GPs that share one kernel `k` and
//! `M` inducing inputs `Z` (`M × d_in`). Whitened: `U = L_Z V` with `L_Z L_Zᵀ = K_ZZ + jitter·I`
//! and `q(v_j) = N(m_j, S_j S_jᵀ)` for output `j`, `m` stored as `M × d_out` and the lower
//! triangular `S` as `d_out × M × M`. With `A = L_Z⁻¹ K_Z(f)` (`M × B`), the marginals at a
//! batch of `B` inputs are
//!
//! ```text
//! μ(f)   = mean(f) + Aᵀ m                                   (B × d_out)
//! σ²_j(f) = k(f, f) − Σ_m A_m² + Σ_m (S_jᵀ A)_m²             (B × d_out)
//! ```
//!
//! and `KL[q(V) ‖ N(0, I)] = ½ Σ_j (‖S_j‖²_F + ‖m_j‖² − M − 2 Σ_m log |S_j,mm|)`.
//!
//! The plain GAC base kernel (an ablation, docs/math.md §14.2) is not PSD. Its layer clamps: when
//! `λ_min(K_ZZ) < 0` it adds `c = |λ_min|` to the diagonal before the jitter, which makes the
//! layer's prior `k + c δ` (a nugget, also added to `k(f, f)`); `c` is a constant of each
//! step (its dependence on the hyperparameters is not differentiated) and the last one is
//! reported by [`Layer::clamp`].

use crate::kernel::{Kernel, KernelName};
use crate::linalg::{cholesky, diagonal, solve_lower, NOT_POSITIVE_DEFINITE};
use crate::param::Named;
use crate::GpError;
use candle_core::{DType, Device, Tensor, Var};
use serde::{Deserialize, Serialize};

/// The jitter added to `K_ZZ`, relative to its mean diagonal (GPflow's 1e-6 for a unit
/// variance). Raised ten-fold, up to four times, while the Cholesky factorization fails.
pub const JITTER: f64 = 1e-6;

/// The prior mean function of a layer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Mean {
    /// `0` (the last layer).
    Zero,
    /// `f ↦ f` (inner layers with `d_in = d_out`).
    Identity,
    /// `f ↦ f P` with a fixed `d_in × d_out` matrix `P`, row-major: the top principal
    /// directions of the layer's training inputs (inner layers with `d_in ≠ d_out`).
    Linear {
        /// Input width.
        rows: usize,
        /// Output width.
        cols: usize,
        /// `P`, row-major.
        values: Vec<f64>,
    },
}

/// A whitened SVGP layer.
pub struct Layer {
    kernel: Kernel,
    z: Var,
    q_mu: Var,
    q_sqrt: Var,
    mean: Mean,
    mean_matrix: Option<Tensor>,
    d_out: usize,
    jitter: f64,
    /// The last eigenvalue clamp `c` (f64 bits; plain GAC only, otherwise 0).
    clamp: std::sync::atomic::AtomicU64,
    /// Fixed GAC anchors (`C × d_in`; `gac-kmeans`), else the inducing points are the anchors.
    anchors: Option<Tensor>,
}

/// The marginals of a layer at a batch of inputs.
pub struct Marginals {
    /// `B × d_out` means.
    pub mean: Tensor,
    /// `B × d_out` variances (clamped at 1e-12 below).
    pub var: Tensor,
}

impl Layer {
    /// A layer with inducing inputs `z` (`m × d_in`, row-major), `d_out` outputs, the
    /// variational mean at zero and `S_j = q_sqrt_scale · I` (1e-5 for inner layers, 1 for the
    /// last, docs/math.md §14.5).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        kernel: Kernel,
        z: Vec<f64>,
        m: usize,
        d_in: usize,
        d_out: usize,
        mean: Mean,
        q_sqrt_scale: f64,
        device: &Device,
    ) -> Result<Self, GpError> {
        if m == 0 || d_in == 0 || d_out == 0 {
            return Err(GpError::Parameter(format!(
                "a layer needs at least one inducing point, input and output (got {m}, {d_in}, {d_out})"
            )));
        }
        if z.len() != m * d_in {
            return Err(GpError::Parameter(format!(
                "{} inducing values for {m} points of dimension {d_in}",
                z.len()
            )));
        }
        let z = Var::from_vec(z, (m, d_in), device)?;
        let q_mu = Var::zeros((m, d_out), DType::F64, device)?;
        let eye = (Tensor::eye(m, DType::F64, device)? * q_sqrt_scale)?;
        let q_sqrt = Var::from_tensor(&eye.unsqueeze(0)?.repeat((d_out, 1, 1))?)?;
        let mean_matrix = match &mean {
            Mean::Linear { rows, cols, values } => {
                if *rows != d_in || *cols != d_out || values.len() != rows * cols {
                    return Err(GpError::Parameter(format!(
                        "the mean projection is {rows} × {cols} but the layer maps {d_in} to {d_out}"
                    )));
                }
                Some(Tensor::from_vec(values.clone(), (*rows, *cols), device)?)
            }
            Mean::Identity if d_in != d_out => {
                return Err(GpError::Parameter(format!(
                    "an identity mean needs as many outputs as inputs ({d_in} ≠ {d_out})"
                )))
            }
            _ => None,
        };
        Ok(Self {
            kernel,
            z,
            q_mu,
            q_sqrt,
            mean,
            mean_matrix,
            d_out,
            jitter: JITTER,
            clamp: std::sync::atomic::AtomicU64::new(0),
            anchors: None,
        })
    }

    /// Fixes the GAC anchors at `c` (`rows × d_in`, row-major) instead of the inducing points.
    pub fn set_anchors(&mut self, c: Vec<f64>) -> Result<(), GpError> {
        let d = self.d_in();
        if c.is_empty() || c.len() % d != 0 || c.iter().any(|v| !v.is_finite()) {
            return Err(GpError::Parameter(format!(
                "{} anchor values are not finite rows of {d} inputs",
                c.len()
            )));
        }
        let rows = c.len() / d;
        self.anchors = Some(Tensor::from_vec(c, (rows, d), self.z.as_tensor().device())?);
        Ok(())
    }

    /// The fixed GAC anchors (`C × d_in`), if any.
    pub fn anchors(&self) -> Option<&Tensor> {
        self.anchors.as_ref()
    }

    /// Sets the relative jitter added to `K_ZZ` (default [`JITTER`]).
    pub fn set_jitter(&mut self, jitter: f64) {
        self.jitter = jitter;
    }

    /// The relative jitter added to `K_ZZ`.
    pub fn jitter(&self) -> f64 {
        self.jitter
    }

    /// The layer's kernel.
    pub fn kernel(&self) -> &Kernel {
        &self.kernel
    }

    /// The layer's mean function.
    pub fn mean(&self) -> &Mean {
        &self.mean
    }

    /// Output width.
    pub fn d_out(&self) -> usize {
        self.d_out
    }

    /// Input width.
    pub fn d_in(&self) -> usize {
        self.z.as_tensor().dims()[1]
    }

    /// Number of inducing points.
    pub fn num_inducing(&self) -> usize {
        self.z.as_tensor().dims()[0]
    }

    /// The inducing inputs `Z` (`M × d_in`).
    pub fn inducing(&self) -> &Tensor {
        self.z.as_tensor()
    }

    /// Sets the whitened variational distribution: `m` (`M × d_out`) and `S` (`d_out × M × M`,
    /// lower triangular), row-major.
    pub fn set_variational(&self, m: Vec<f64>, s: Vec<f64>) -> Result<(), GpError> {
        let (mm, d) = (self.num_inducing(), self.d_out);
        let dev = self.z.as_tensor().device();
        self.q_mu.set(&Tensor::from_vec(m, (mm, d), dev)?)?;
        self.q_sqrt.set(&Tensor::from_vec(s, (d, mm, mm), dev)?)?;
        Ok(())
    }

    /// The eigenvalue clamp `c ≥ 0` added to `K_ZZ`'s diagonal at the last evaluation (the
    /// plain GAC ablation only; 0 for every PSD kernel).
    pub fn clamp(&self) -> f64 {
        f64::from_bits(self.clamp.load(std::sync::atomic::Ordering::Relaxed))
    }

    /// `L_Z` with `L_Z L_Zᵀ = K_ZZ + (c + jitter)·I` and the eigenvalue clamp `c` (see the
    /// module's documentation; 0 unless the kernel is the plain GAC base function).
    pub fn chol_kzz(&self) -> Result<(Tensor, f64), GpError> {
        let z = self.z.as_tensor();
        let kzz = self
            .kernel
            .cross(z, z, self.anchors.as_ref().unwrap_or(z))?;
        let m = self.num_inducing();
        let clamp = if self.kernel.name() == KernelName::GacPlain {
            let v = kzz.detach().to_vec2::<f64>()?;
            let a = faer::Mat::<f64>::from_fn(m, m, |i, j| 0.5 * (v[i][j] + v[j][i]));
            let eig = a.self_adjoint_eigen(faer::Side::Lower).map_err(|e| {
                GpError::NotPositiveDefinite(format!(
                    "the eigenvalues of the {m} × {m} plain GAC inducing covariance: {e:?}"
                ))
            })?;
            let s = eig.S().column_vector();
            let lo = (0..m).map(|i| s[i]).fold(f64::INFINITY, f64::min);
            if lo.is_finite() {
                (-lo).max(0.0)
            } else {
                return Err(GpError::NotPositiveDefinite(format!(
                    "the {m} × {m} plain GAC inducing covariance is not finite"
                )));
            }
        } else {
            0.0
        };
        self.clamp
            .store(clamp.to_bits(), std::sync::atomic::Ordering::Relaxed);
        // The jitter scales with the mean diagonal as a tensor, so that its dependence on the
        // hyperparameters is differentiated too.
        let scale = diagonal(&kzz)?.mean_all()?.abs()?.maximum(1e-300)?;
        let eye = Tensor::eye(m, DType::F64, z.device())?;
        let mut jitter = self.jitter;
        let mut attempt = 0;
        loop {
            let a = (&kzz + eye.broadcast_mul(&((&scale * jitter)? + clamp)?)?)?;
            match cholesky(&a) {
                Ok(l) => return Ok((l, clamp)),
                Err(e) if attempt < 4 && e.to_string().contains(NOT_POSITIVE_DEFINITE) => {
                    jitter *= 10.0;
                    attempt += 1;
                }
                Err(e) => {
                    return Err(GpError::NotPositiveDefinite(format!(
                        "the {m} × {m} inducing covariance of a {} layer stays singular with a jitter of {jitter:e} × its mean diagonal ({e}); \
                         the inducing points may coincide: use fewer or spread them",
                        self.kernel.name()
                    )))
                }
            }
        }
    }

    /// The prior mean at a `B × d_in` batch, `B × d_out`.
    pub fn prior_mean(&self, f: &Tensor) -> Result<Tensor, GpError> {
        Ok(match &self.mean {
            Mean::Zero => Tensor::zeros((f.dim(0)?, self.d_out), DType::F64, f.device())?,
            Mean::Identity => f.clone(),
            Mean::Linear { .. } => {
                let p = self.mean_matrix.as_ref().ok_or_else(|| {
                    GpError::Parameter("a linear mean without its projection".into())
                })?;
                f.matmul(p)?
            }
        })
    }

    /// The marginals `q(f(x))` at a `B × d_in` batch given `L_Z` and the clamp `c` from
    /// [`Layer::chol_kzz`].
    pub fn marginals_with(
        &self,
        f: &Tensor,
        lz: &Tensor,
        clamp: f64,
    ) -> Result<Marginals, GpError> {
        let z = self.z.as_tensor();
        let (kzx, kdiag) =
            self.kernel
                .cross_t_and_diag(z, f, self.anchors.as_ref().unwrap_or(z))?;
        let kdiag = if clamp > 0.0 { (kdiag + clamp)? } else { kdiag };
        let a = solve_lower(lz, &kzx)?;
        let mean = (self.prior_mean(f)? + a.t()?.matmul(self.q_mu.as_tensor())?)?;
        let m = self.num_inducing();
        let tril = Tensor::tril2(m, DType::F64, z.device())?;
        // Σ_m (S_jᵀ A)_m², one output at a time: M × B blocks rather than one
        // d_out × M × B tensor (whose allocation costs more than its arithmetic).
        let mut cols = Vec::with_capacity(self.d_out);
        for j in 0..self.d_out {
            let s = (self.q_sqrt.as_tensor().get(j)? * &tril)?;
            cols.push(s.t()?.matmul(&a)?.sqr()?.sum(0)?);
        }
        let explained = Tensor::stack(&cols, 1)?; // B × d_out
        let reduced = (kdiag - a.sqr()?.sum(0)?)?.unsqueeze(1)?;
        let var = explained.broadcast_add(&reduced)?.maximum(1e-12)?;
        Ok(Marginals { mean, var })
    }

    /// The marginals at a `B × d_in` batch.
    pub fn marginals(&self, f: &Tensor) -> Result<Marginals, GpError> {
        let (lz, clamp) = self.chol_kzz()?;
        self.marginals_with(f, &lz, clamp)
    }

    /// `KL[q(V) ‖ p(V)]` with the whitened prior `N(0, I)`, a scalar tensor.
    pub fn kl(&self) -> Result<Tensor, GpError> {
        let m = self.num_inducing();
        let dev = self.z.as_tensor().device();
        let tril = Tensor::tril2(m, DType::F64, dev)?.unsqueeze(0)?;
        let s = self.q_sqrt.as_tensor().broadcast_mul(&tril)?;
        let eye = Tensor::eye(m, DType::F64, dev)?.unsqueeze(0)?;
        let diag = s.broadcast_mul(&eye)?.sum(2)?; // d_out × M
        let logdet = diag.abs()?.maximum(1e-300)?.log()?.sum_all()?;
        let trace = s.sqr()?.sum_all()?;
        let mahal = self.q_mu.as_tensor().sqr()?.sum_all()?;
        let kl = (((trace + mahal)? - (m * self.d_out) as f64)? - (logdet * 2.0)?)?;
        Ok((kl * 0.5)?)
    }
}

impl Named for Layer {
    fn named(&self, prefix: &str, out: &mut Vec<(String, Var)>) {
        self.kernel.named(&format!("{prefix}kernel."), out);
        out.push((format!("{prefix}inducing"), self.z.clone()));
        out.push((format!("{prefix}q_mu"), self.q_mu.clone()));
        out.push((format!("{prefix}q_sqrt"), self.q_sqrt.clone()));
    }
}
