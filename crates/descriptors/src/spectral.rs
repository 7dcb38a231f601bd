//! Heat and wave kernel signatures (docs/math.md §4), pure functions of a [`Spectrum`].
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use spdeshape_spectrum::Spectrum;

use crate::DescriptorError;

/// A per-vertex descriptor: `values` is `#V by T`, column `j` for `grid[j]` (a time, an
/// energy or a frequency index).
#[derive(Clone, Debug)]
pub struct Descriptor {
    /// `#V by T`.
    pub values: Mat<f64>,
    /// The sampling grid, `T` values.
    pub grid: Vec<f64>,
}

/// The non-null eigenpairs used by every descriptor: eigenvalues above
/// `1e-10 · λ_max` (the constant mode of each connected component is dropped, docs/math.md §4).
/// Returns `(λ, Φ²)` with `Φ²` the `#V by K` squared eigenvectors.
fn used(spec: &Spectrum) -> Result<(Vec<f64>, Mat<f64>), DescriptorError> {
    let lmax = spec.values.iter().copied().fold(0.0, f64::max);
    let keep: Vec<usize> = (0..spec.values.len())
        .filter(|&i| spec.values[i] > 1e-10 * lmax)
        .collect();
    if keep.len() < 2 {
        return Err(DescriptorError::TooFewEigenpairs(keep.len()));
    }
    let n = spec.vectors.nrows();
    let phi2 = Mat::<f64>::from_fn(n, keep.len(), |i, j| spec.vectors[(i, keep[j])].powi(2));
    Ok((keep.iter().map(|&i| spec.values[i]).collect(), phi2))
}

/// `n` points from `a` to `b` inclusive, spaced evenly in log scale.
fn logspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    let (la, lb) = (a.ln(), b.ln());
    (0..n)
        .map(|i| (la + (lb - la) * i as f64 / (n.max(2) - 1) as f64).exp())
        .collect()
}

/// `out = Φ² W` (`#V by K` times `K by T`).
fn apply(phi2: &Mat<f64>, w: &Mat<f64>) -> Mat<f64> {
    let mut out = Mat::<f64>::zeros(phi2.nrows(), w.ncols());
    matmul(
        out.as_mut(),
        Accum::Replace,
        phi2.as_ref(),
        w.as_ref(),
        1.0,
        Par::rayon(0),
    );
    out
}

/// Heat kernel signature `HKS(x, t) = Σ_k e^{−λ_k t} φ_k(x)²` (Sun, Ovsjanikov, Guibas 2009)
/// at `n_times` times spaced logarithmically in `[4 ln10 / λ_K, 4 ln10 / λ_1]` (docs/math.md §4).
///
/// # Errors
/// [`DescriptorError::TooFewEigenpairs`] with fewer than two non-null pairs;
/// [`DescriptorError::Parameter`] for no times.
pub fn hks(spec: &Spectrum, n_times: usize) -> Result<Descriptor, DescriptorError> {
    if n_times == 0 {
        return Err(DescriptorError::Parameter(
            "HKS needs at least one time".into(),
        ));
    }
    let (lam, phi2) = used(spec)?;
    let k = lam.len();
    let c = 4.0 * 10f64.ln();
    let times = logspace(c / lam[k - 1], c / lam[0], n_times);
    let w = Mat::<f64>::from_fn(k, times.len(), |i, j| (-lam[i] * times[j]).exp());
    Ok(Descriptor {
        values: apply(&phi2, &w),
        grid: times,
    })
}

/// Normalization of the HKS at each time (docs/math.md §4).
#[derive(Clone, Debug, PartialEq, Default)]
pub enum HksNorm {
    /// `HKS(x, t)` as it is (default).
    #[default]
    None,
    /// The paper's scaled HKS: divided by the heat trace `Σ_k e^{−λ_k t}` (non-null pairs).
    HeatTrace,
    /// Divided by `Σ_v m_v HKS(v, t)`, `m` the lumped vertex masses (`#V`), as in the
    /// authors' `ComputeHKS.m`.
    Mass(Vec<f64>),
}

/// The HKS normalizations by name ([`HksNorm`] without the masses).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum HksNormName {
    /// As it is.
    #[default]
    None,
    /// Divided by the heat trace (the paper's scaled HKS).
    Trace,
    /// Divided by the mass-weighted total (the authors' ComputeHKS.m).
    Mass,
}

spdeshape_names::named!(HksNormName, "HKS normalization" {
    HksNormName::None => "none": "As it is",
    HksNormName::Trace => "trace": "Divided by the heat trace (the paper's scaled HKS)",
    HksNormName::Mass => "mass": "Divided by the mass-weighted total (the authors' ComputeHKS.m)",
});

impl HksNorm {
    /// The normalization `name`, with the lumped vertex `masses` it needs for
    /// [`HksNormName::Mass`] (called only then).
    pub fn of(name: HksNormName, masses: impl FnOnce() -> Vec<f64>) -> Self {
        match name {
            HksNormName::None => HksNorm::None,
            HksNormName::Trace => HksNorm::HeatTrace,
            HksNormName::Mass => HksNorm::Mass(masses()),
        }
    }
}

/// [`hks`] normalized by `norm` at each time.
///
/// # Errors
/// As [`hks`]; [`DescriptorError::Parameter`] for masses of the wrong length.
pub fn hks_normalized(
    spec: &Spectrum,
    n_times: usize,
    norm: &HksNorm,
) -> Result<Descriptor, DescriptorError> {
    let mut d = hks(spec, n_times)?;
    let (n, t) = (d.values.nrows(), d.values.ncols());
    let scale: Vec<f64> = match norm {
        HksNorm::None => return Ok(d),
        HksNorm::HeatTrace => {
            let (lam, _) = used(spec)?;
            d.grid
                .iter()
                .map(|&time| lam.iter().map(|l| (-l * time).exp()).sum())
                .collect()
        }
        HksNorm::Mass(m) => {
            if m.len() != n {
                return Err(DescriptorError::Parameter(format!(
                    "{} vertex masses for {n} vertices",
                    m.len()
                )));
            }
            (0..t)
                .map(|j| (0..n).map(|v| m[v] * d.values[(v, j)]).sum())
                .collect()
        }
    };
    for j in 0..t {
        for v in 0..n {
            d.values[(v, j)] /= scale[j];
        }
    }
    Ok(d)
}

/// Parameters of the scale-invariant HKS (docs/math.md §4 decision).
#[derive(Clone, Debug, PartialEq)]
pub struct SihksParams {
    /// Time base: `t = α^τ`. Default 2.
    pub alpha: f64,
    /// Step in `τ`. Default 1/16.
    pub dtau: f64,
    /// Number of DFT magnitudes kept, from DC. Default 6.
    pub n_freq: usize,
    /// Extra `log_α` units added on each side of `[4 ln10/λ_K, 4 ln10/λ_1]`. Default 2.
    pub extend: f64,
}

impl Default for SihksParams {
    fn default() -> Self {
        SihksParams {
            alpha: 2.0,
            dtau: 1.0 / 16.0,
            n_freq: 6,
            extend: 2.0,
        }
    }
}

/// Most time samples [`sihks`] takes (each costs two `#V`-long columns): the default
/// `dtau = 1/16` needs `16 (log2(λ_K/λ_1) + 2·extend)`, a few hundred.
pub const SIHKS_MAX_SAMPLES: usize = 4096;

/// Scale-invariant HKS (Bronstein & Kokkinos 2010): the DFT magnitude over `τ` of the
/// analytic log-derivative `d log h / dτ = −ln α · Σ tλ e^{−λt} φ² / Σ e^{−λt} φ²`, sampled
/// on `t = α^τ` over a window defined by the spectrum (so a scaling shifts the samples
/// exactly). `grid` holds the frequency indices `0..n_freq`.
///
/// # Errors
/// [`DescriptorError::TooFewEigenpairs`]; [`DescriptorError::Parameter`] for a bad `α`,
/// step or frequency count.
pub fn sihks(spec: &Spectrum, p: &SihksParams) -> Result<Descriptor, DescriptorError> {
    if !(p.alpha > 1.0 && p.dtau > 0.0 && p.n_freq >= 1 && p.extend >= 0.0) {
        return Err(DescriptorError::Parameter(format!(
            "SIHKS needs alpha > 1, dtau > 0, n_freq >= 1, extend >= 0; got {p:?}"
        )));
    }
    let (lam, phi2) = used(spec)?;
    let k = lam.len();
    let c = 4.0 * 10f64.ln();
    let la = p.alpha.ln();
    let tau0 = (c / lam[k - 1]).ln() / la - p.extend;
    let tau1 = (c / lam[0]).ln() / la + p.extend;
    let span = ((tau1 - tau0) / p.dtau).floor();
    if !(span < SIHKS_MAX_SAMPLES as f64) {
        return Err(DescriptorError::Parameter(format!(
            "SIHKS with dtau = {} needs {span} time samples over the spectrum's window, more than {SIHKS_MAX_SAMPLES}; use a larger dtau (the default is 1/16)",
            p.dtau
        )));
    }
    let nt = span as usize + 1;
    if p.n_freq > nt {
        return Err(DescriptorError::Parameter(format!(
            "n_freq {} exceeds the {nt} time samples",
            p.n_freq
        )));
    }
    // Rescale by e^{λ_1 t} (cancels in the ratio) to avoid underflow at large t.
    let times: Vec<f64> = (0..nt)
        .map(|i| p.alpha.powf(tau0 + i as f64 * p.dtau))
        .collect();
    let w0 = Mat::<f64>::from_fn(k, nt, |i, j| (-(lam[i] - lam[0]) * times[j]).exp());
    let w1 = Mat::<f64>::from_fn(k, nt, |i, j| {
        lam[i] * times[j] * (-(lam[i] - lam[0]) * times[j]).exp()
    });
    let (h0, h1) = (apply(&phi2, &w0), apply(&phi2, &w1));
    let n = phi2.nrows();
    let mut out = Mat::<f64>::zeros(n, p.n_freq);
    let mut d = vec![0.0; nt];
    for v in 0..n {
        for j in 0..nt {
            d[j] = -la * h1[(v, j)] / h0[(v, j)].max(f64::MIN_POSITIVE);
        }
        for f in 0..p.n_freq {
            let (mut re, mut im) = (0.0, 0.0);
            for (j, x) in d.iter().enumerate() {
                let a = -2.0 * std::f64::consts::PI * (f * j) as f64 / nt as f64;
                re += x * a.cos();
                im += x * a.sin();
            }
            out[(v, f)] = (re * re + im * im).sqrt();
        }
    }
    Ok(Descriptor {
        values: out,
        grid: (0..p.n_freq).map(|f| f as f64).collect(),
    })
}

/// Normalization of the SIWKS (docs/math.md §4).
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub enum SiwksNorm {
    /// `λ_K^{−d/2}`: scale invariant on surfaces (d = 2) and volumes (d = 3). The default.
    #[default]
    LambdaPow,
    /// The total mass `|Ω| = 1ᵀM1` (scales as `β^d`), independent of a single eigenvalue.
    Volume,
    /// The thesis's `1/λ_K` (Eq. 4.16): invariant on surfaces only, `∝ β^{−1}` on tets.
    Thesis,
}

spdeshape_names::named!(SiwksNorm, "SIWKS normalization" {
    SiwksNorm::LambdaPow => "lambda": "`λ_K^(−d/2)`: scale invariant in any dimension (default)",
    SiwksNorm::Volume => "volume": "The measure `|Ω|`",
    SiwksNorm::Thesis => "thesis": "The thesis's `1/λ_K` (scale invariant on surfaces only)",
});

/// Wave-kernel parameters (docs/math.md §4 decision).
#[derive(Clone, Debug, PartialEq)]
pub struct WksParams {
    /// Number of energies `e = linspace(log λ_1, log λ_K, N_e)`. Default 100.
    pub n_energies: usize,
    /// `σ = variance · δ`, `δ` the energy step. Default 6 (the official code; the paper says 7).
    pub variance: f64,
}

impl Default for WksParams {
    fn default() -> Self {
        WksParams {
            n_energies: 100,
            variance: 6.0,
        }
    }
}

fn wks_weights(lam: &[f64], p: &WksParams) -> Result<(Vec<f64>, Mat<f64>), DescriptorError> {
    if p.n_energies < 2 || p.variance.is_nan() || p.variance <= 0.0 {
        return Err(DescriptorError::Parameter(format!(
            "WKS needs at least 2 energies and a positive variance; got {p:?}"
        )));
    }
    let k = lam.len();
    let (e0, e1) = (lam[0].ln(), lam[k - 1].ln());
    let ne = p.n_energies;
    let e: Vec<f64> = (0..ne)
        .map(|i| e0 + (e1 - e0) * i as f64 / (ne - 1) as f64)
        .collect();
    let sigma = p.variance * (e[1] - e[0]);
    let mut w = Mat::<f64>::from_fn(k, ne, |i, j| {
        (-(e[j] - lam[i].ln()).powi(2) / (2.0 * sigma * sigma)).exp()
    });
    for j in 0..ne {
        let s: f64 = (0..k).map(|i| w[(i, j)]).sum();
        for i in 0..k {
            w[(i, j)] /= s;
        }
    }
    Ok((e, w))
}

/// Wave kernel signature `WKS(x, e) = Σ_k φ_k(x)² g_k(e) / Σ_k g_k(e)`,
/// `g_k(e) = exp(−(e − log λ_k)² / (2σ²))` (Aubry, Schlickewei, Cremers 2011). `grid` holds
/// the log-energies.
///
/// # Errors
/// [`DescriptorError::TooFewEigenpairs`]; [`DescriptorError::Parameter`].
pub fn wks(spec: &Spectrum, p: &WksParams) -> Result<Descriptor, DescriptorError> {
    let (lam, phi2) = used(spec)?;
    let (e, w) = wks_weights(&lam, p)?;
    Ok(Descriptor {
        values: apply(&phi2, &w),
        grid: e,
    })
}

/// The thesis's scale-invariant WKS with the dimension-correct normalization by default:
/// `SIWKS_d(x, e) = N · WKS(x, e)`, `N = λ_K^{−d/2}` ([`SiwksNorm::LambdaPow`]), `|Ω|` or the
/// thesis's `1/λ_K`. `dim` is 2 for surfaces, 3 for tets; `total_mass` is `1ᵀM1` (used by
/// [`SiwksNorm::Volume`]).
///
/// # Errors
/// As [`wks`], and [`DescriptorError::Parameter`] for a dimension other than 2 or 3.
pub fn siwks(
    spec: &Spectrum,
    dim: usize,
    total_mass: f64,
    norm: SiwksNorm,
    p: &WksParams,
) -> Result<Descriptor, DescriptorError> {
    if dim != 2 && dim != 3 {
        return Err(DescriptorError::Parameter(format!(
            "dimension must be 2 or 3, got {dim}"
        )));
    }
    let (lam, phi2) = used(spec)?;
    let (e, w) = wks_weights(&lam, p)?;
    let lk = lam[lam.len() - 1];
    let factor = match norm {
        SiwksNorm::LambdaPow => lk.powf(-(dim as f64) / 2.0),
        SiwksNorm::Volume => total_mass,
        SiwksNorm::Thesis => 1.0 / lk,
    };
    let mut values = apply(&phi2, &w);
    for j in 0..values.ncols() {
        for i in 0..values.nrows() {
            values[(i, j)] *= factor;
        }
    }
    Ok(Descriptor { values, grid: e })
}
