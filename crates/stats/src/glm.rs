//! The GLM at every vertex (docs/math.md §15.1).
//!
//! `X` is `n by p`: the reduced part `Z` (the intercept and the covariates, `q` columns)
//! followed by the column of interest `g` (the group indicator); the contrast picks `g`.
//! With the thin QR `X = Q R`, `β = R⁻¹ Qᵀ y`, the contrast estimate is
//! `ĉ = cᵀβ = aᵀ (Qᵀ y)` with `a = R⁻ᵀ c`, its variance factor `cᵀ(XᵀX)⁻¹c = aᵀa`, the
//! residual sum of squares `‖y‖² − ‖Qᵀy‖²` and `t = ĉ / √(σ² aᵀa)`, `σ² = RSS / (n − p)`.
//! The two-sided p is `I_{ν/(ν+t²)}(ν/2, 1/2)` (the regularized incomplete beta, accurate
//! for small p), `ν = n − p`. Cohen's d is `t √(1/n₁ + 1/n₂)`, which is the standardized mean
//! difference with the pooled standard deviation when there are no covariates, and its
//! covariate-adjusted form otherwise.
use faer::{Mat, MatRef};

use crate::StatsError;

/// A design: `n by p`, the reduced columns first and the column of interest last.
#[derive(Clone, Debug)]
pub struct Design {
    /// `n by p`.
    pub x: Mat<f64>,
    /// Column names, for reports.
    pub names: Vec<String>,
    /// Subjects in the first group (the column of interest 1) and the second (0).
    pub group_sizes: (usize, usize),
    /// Thin QR factors: `Q` (`n by p`, orthonormal; its first `q` columns span the reduced
    /// part) and `a = R⁻ᵀ c`.
    q: Mat<f64>,
    a: Vec<f64>,
}

impl Design {
    /// The design of an intercept, the `covariates` (`n by k`, already numeric: one-hot
    /// columns for categorical ones) and the group indicator `first` (true: the first group).
    ///
    /// # Errors
    /// Fewer than `p + 1` subjects, a group without subjects, non-finite covariates, or a
    /// design of deficient rank (a covariate constant or collinear with the others or with
    /// the groups).
    pub fn new(
        first: &[bool],
        covariates: MatRef<'_, f64>,
        names: &[String],
    ) -> Result<Design, StatsError> {
        let n = first.len();
        let k = covariates.ncols();
        if covariates.nrows() != n {
            return Err(StatsError::Design(format!(
                "{} covariate rows for {n} subjects",
                covariates.nrows()
            )));
        }
        let p = k + 2;
        let n1 = first.iter().filter(|&&f| f).count();
        if n1 == 0 || n1 == n {
            return Err(StatsError::Design(
                "both groups need subjects for a group contrast".into(),
            ));
        }
        if n <= p {
            return Err(StatsError::Design(format!(
                "{n} subjects cannot fit {p} columns (intercept, {k} covariates, group) with residual degrees of freedom left; drop covariates or add subjects"
            )));
        }
        let x = Mat::<f64>::from_fn(n, p, |i, j| {
            if j == 0 {
                1.0
            } else if j <= k {
                covariates[(i, j - 1)]
            } else {
                f64::from(u8::from(first[i]))
            }
        });
        if (0..n).any(|i| (0..p).any(|j| !x[(i, j)].is_finite())) {
            return Err(StatsError::Design(
                "a covariate is not a finite number".into(),
            ));
        }
        let qr = x.as_ref().qr();
        let q = qr.compute_thin_Q();
        let r = qr.thin_R();
        // Rank: |R_jj| against the largest, as in numpy's matrix_rank tolerance.
        let rmax = (0..p).map(|j| r[(j, j)].abs()).fold(0.0f64, f64::max);
        let tol = rmax * (n.max(p) as f64) * f64::EPSILON * 10.0;
        if let Some(j) = (0..p).find(|&j| r[(j, j)].abs() <= tol) {
            let mut all = vec!["intercept".to_string()];
            all.extend(names.iter().cloned());
            all.push("group".into());
            return Err(StatsError::Design(format!(
                "the design is rank deficient at column {} ({}): a covariate is constant or a combination of the others and the groups; drop it",
                j,
                all.get(j).cloned().unwrap_or_default()
            )));
        }
        // a = R⁻ᵀ c with c = e_{p-1}: forward substitution on Rᵀ.
        let mut a = vec![0.0; p];
        for i in 0..p {
            let rhs = if i == p - 1 { 1.0 } else { 0.0 };
            let s: f64 = (0..i).map(|j| r[(j, i)] * a[j]).sum();
            a[i] = (rhs - s) / r[(i, i)];
        }
        let mut all = vec!["intercept".to_string()];
        all.extend(names.iter().cloned());
        all.push("group".into());
        Ok(Design {
            x,
            names: all,
            group_sizes: (n1, n - n1),
            q,
            a,
        })
    }

    /// Subjects.
    pub fn n(&self) -> usize {
        self.x.nrows()
    }

    /// Columns.
    pub fn p(&self) -> usize {
        self.x.ncols()
    }

    /// Residual degrees of freedom `n − p`.
    pub fn df(&self) -> usize {
        self.n() - self.p()
    }

    /// `Q` (`n by p`).
    pub(crate) fn q(&self) -> MatRef<'_, f64> {
        self.q.as_ref()
    }

    /// t at every column of `y` (`n by V`) from `qty = Qᵀ y` (`p by V`) and the column
    /// sums of squares `yy = ‖y_v‖²`.
    pub(crate) fn t_from(&self, qty: MatRef<'_, f64>, yy: &[f64], out: &mut [f64]) {
        let (p, df) = (self.p(), self.df() as f64);
        let aa: f64 = self.a.iter().map(|x| x * x).sum();
        for (v, o) in out.iter_mut().enumerate() {
            let mut c = 0.0;
            let mut fit = 0.0;
            for k in 0..p {
                let z = qty[(k, v)];
                c += self.a[k] * z;
                fit += z * z;
            }
            let rss = (yy[v] - fit).max(0.0);
            let se = (rss / df * aa).sqrt();
            *o = if se > 0.0 { c / se } else { f64::NAN };
        }
    }

    /// The maps of `y` (`n by V`; NaN columns give NaN).
    pub fn fit(&self, y: MatRef<'_, f64>) -> Result<GlmMaps, StatsError> {
        if y.nrows() != self.n() {
            return Err(StatsError::Design(format!(
                "{} rows of data for {} subjects",
                y.nrows(),
                self.n()
            )));
        }
        let qty = self.q.transpose() * y;
        let yy: Vec<f64> = (0..y.ncols())
            .map(|v| (0..y.nrows()).map(|i| y[(i, v)] * y[(i, v)]).sum())
            .collect();
        let mut t = vec![0.0; y.ncols()];
        self.t_from(qty.as_ref(), &yy, &mut t);
        let df = self.df() as f64;
        let p = t.iter().map(|&t| two_sided_p(t, df)).collect();
        let (n1, n2) = self.group_sizes;
        let f = (1.0 / n1 as f64 + 1.0 / n2 as f64).sqrt();
        let d = t.iter().map(|&t| t * f).collect();
        Ok(GlmMaps {
            t,
            p,
            d,
            df: self.df(),
        })
    }
}

/// The maps of [`Design::fit`], one value per column of the data.
#[derive(Clone, Debug, PartialEq)]
pub struct GlmMaps {
    /// t of the contrast (first group minus second).
    pub t: Vec<f64>,
    /// Its two-sided parametric p.
    pub p: Vec<f64>,
    /// Cohen's d (module docs).
    pub d: Vec<f64>,
    /// Residual degrees of freedom.
    pub df: usize,
}

/// Two-sided p of `t` under Student's t with `df` degrees of freedom:
/// `I_{df/(df+t²)}(df/2, 1/2)`; NaN for NaN.
pub fn two_sided_p(t: f64, df: f64) -> f64 {
    if !t.is_finite() {
        return if t.is_nan() { f64::NAN } else { 0.0 };
    }
    statrs::function::beta::beta_reg(df / 2.0, 0.5, df / (df + t * t))
}

/// The `t > 0` whose two-sided p is `p` at `df` degrees of freedom (bisection on
/// [`two_sided_p`], to 1e-12 relative).
pub fn t_for_two_sided_p(p: f64, df: f64) -> f64 {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    while two_sided_p(hi, df) > p {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if two_sided_p(mid, df) > p {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}
