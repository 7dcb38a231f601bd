//! Binary classifiers (docs/math.md §11.1): SVM (linear or RBF, linfa-svm's SMO) and
//! AdaBoost with decision stumps (docs/math.md §11 defaults).
//!
//! Labels are `bool`: `true` is the positive class. Every fitted model gives a real score per
//! sample; a score `>= 0` predicts the positive class, and larger scores are more positive (the
//! ROC curve and the AUC use them).
use faer::{Mat, MatRef};
use linfa::prelude::*;
use linfa_svm::Svm;
use ndarray::{Array1, Array2};
use rayon::prelude::*;

use crate::LearnError;

/// The SVM kernel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SvmKernel {
    /// `k(x, y) = xᵀy` (the thesis's default, MATLAB `fitcsvm`'s).
    Linear,
    /// `k(x, y) = exp(−γ‖x − y‖²)`; `gamma: None` is `1 / (p · Var(X_train))` over all entries
    /// of the training features (scikit-learn's `"scale"`), a fitted value.
    Rbf {
        /// γ, or `None` for the data-scaled default.
        gamma: Option<f64>,
    },
}

/// A classifier and its settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Classifier {
    /// C-SVM: `min ½‖w‖² + C Σ ξ_i` (box constraint `C`, 1 by default; no standardisation
    /// unless the recipe asks for it).
    Svm {
        /// The kernel.
        kernel: SvmKernel,
        /// Box constraint `C` (> 0).
        c: f64,
    },
    /// Discrete AdaBoost (AdaBoost.M1, SAMME for two classes) with decision stumps:
    /// `F(x) = Σ_t α_t h_t(x)`, `α_t = ν ln((1 − ε_t)/ε_t)`, weights `w_i ← w_i e^{α_t}` on the
    /// misclassified samples; stops early when a stump has weighted error 0 or ≥ ½.
    AdaBoost {
        /// Boosting rounds (100).
        rounds: usize,
        /// Learning rate ν (1).
        learning_rate: f64,
        /// How each stump's split is chosen (Gini).
        split: Split,
    },
}

impl Classifier {
    /// The thesis's SVM: linear, `C = 1`.
    pub const LINEAR_SVM: Classifier = Classifier::Svm {
        kernel: SvmKernel::Linear,
        c: 1.0,
    };
    /// docs/math.md §11's AdaBoost: 100 stumps, learning rate 1.
    pub const ADABOOST: Classifier = Classifier::AdaBoost {
        rounds: 100,
        learning_rate: 1.0,
        split: Split::Gini,
    };

    /// A short description for reports, e.g. `svm(linear, C=1)`.
    pub fn describe(&self) -> String {
        match *self {
            Classifier::Svm {
                kernel: SvmKernel::Linear,
                c,
            } => format!("svm(linear, C={c})"),
            Classifier::Svm {
                kernel: SvmKernel::Rbf { gamma },
                c,
            } => match gamma {
                Some(g) => format!("svm(rbf, gamma={g}, C={c})"),
                None => format!("svm(rbf, gamma=scale, C={c})"),
            },
            Classifier::AdaBoost {
                rounds,
                learning_rate,
                split,
            } => {
                let sp = match split {
                    Split::Gini => "gini",
                    Split::Error => "error",
                };
                format!("adaboost(stumps by {sp}, rounds={rounds}, learning_rate={learning_rate})")
            }
        }
    }

    /// Fits to the rows of `x` (`n by p`) with labels `y` (length `n`, both classes present).
    ///
    /// # Errors
    /// [`LearnError::Parameter`] for mismatched lengths, one class only, a non-finite entry or
    /// a bad setting.
    pub fn fit(&self, x: MatRef<'_, f64>, y: &[bool]) -> Result<Model, LearnError> {
        let n = x.nrows();
        if y.len() != n {
            return Err(LearnError::Parameter(format!(
                "{n} samples but {} labels",
                y.len()
            )));
        }
        let pos = y.iter().filter(|&&b| b).count();
        if pos == 0 || pos == n {
            return Err(LearnError::Parameter(format!(
                "a classifier needs both classes in its training data ({pos} positive of {n})"
            )));
        }
        crate::pca::check_finite(x, "training features")?;
        match *self {
            Classifier::Svm { kernel, c } => {
                if !(c > 0.0) || !c.is_finite() {
                    return Err(LearnError::Parameter(format!(
                        "the SVM box constraint C must be positive (got {c})"
                    )));
                }
                let gamma = match kernel {
                    SvmKernel::Linear => None,
                    SvmKernel::Rbf { gamma: Some(g) } if g > 0.0 && g.is_finite() => Some(g),
                    SvmKernel::Rbf { gamma: Some(g) } => {
                        return Err(LearnError::Parameter(format!(
                            "the RBF gamma must be positive (got {g})"
                        )))
                    }
                    SvmKernel::Rbf { gamma: None } => Some(scale_gamma(x)),
                };
                fit_svm(x, y, c, gamma).map(|m| Model::Svm(Box::new(m)))
            }
            Classifier::AdaBoost {
                rounds,
                learning_rate,
                split,
            } => {
                if rounds == 0 || !(learning_rate > 0.0) || !learning_rate.is_finite() {
                    return Err(LearnError::Parameter(format!(
                        "AdaBoost needs rounds >= 1 and a positive learning rate (got {rounds}, {learning_rate})"
                    )));
                }
                Ok(Model::AdaBoost(fit_adaboost(
                    x,
                    y,
                    rounds,
                    learning_rate,
                    split,
                )))
            }
        }
    }
}

pub(crate) fn scale_gamma(x: MatRef<'_, f64>) -> f64 {
    let (n, p) = (x.nrows(), x.ncols());
    let count = (n * p) as f64;
    let mean = (0..p)
        .map(|j| (0..n).map(|i| x[(i, j)]).sum::<f64>())
        .sum::<f64>()
        / count;
    let var = (0..p)
        .map(|j| (0..n).map(|i| (x[(i, j)] - mean).powi(2)).sum::<f64>())
        .sum::<f64>()
        / count;
    if var > 0.0 {
        1.0 / (p as f64 * var)
    } else {
        1.0
    }
}

/// A fitted classifier.
#[derive(Clone, Debug)]
pub enum Model {
    /// A fitted SVM.
    Svm(Box<SvmModel>),
    /// A fitted AdaBoost ensemble.
    AdaBoost(AdaBoostModel),
}

impl Model {
    /// Scores of the rows of `x` (`m by p`, the training column count): `>= 0` predicts the
    /// positive class.
    pub fn scores(&self, x: MatRef<'_, f64>) -> Vec<f64> {
        match self {
            Model::Svm(m) => m.scores(x),
            Model::AdaBoost(m) => m.scores(x),
        }
    }
}

/// A fitted SVM. The SMO solver (linfa-svm) sees the training rows in the span of the
/// training data: with the Gram matrix `G = X Xᵀ = W Λ Wᵀ`, training row `i` is represented
/// by `z_i = (W Λ^{1/2})_i` (length `r = rank G ≤ n`) and a new row `x` by
/// `z = Λ^{−1/2} Wᵀ X x`, an isometry of the span. Inner products are unchanged, so the linear
/// SVM is exactly the SVM on `X`; for the RBF kernel the part of `x` outside the span,
/// `‖x_⊥‖² = ‖x‖² − ‖z‖²`, multiplies every kernel value by `e^{−γ‖x_⊥‖²}`, applied here. This
/// turns linfa's `n²·p` scalar kernel loop into one `n by p` Gram product (faer) and an `n by r`
/// problem: with thousands of features per subject, the difference is the whole cost.
#[derive(Clone, Debug)]
pub struct SvmModel {
    /// `(W Λ^{−1/2})ᵀ X` (`r by p`): a row `x` maps to `z = map · x`.
    map: Mat<f64>,
    gamma: Option<f64>,
    svm: Svm<f64, bool>,
}

const SMO_TOL: f64 = 1e-3;

fn fit_svm(
    x: MatRef<'_, f64>,
    y: &[bool],
    c: f64,
    gamma: Option<f64>,
) -> Result<SvmModel, LearnError> {
    let n = x.nrows();
    let g = x * x.transpose();
    let eig = g.self_adjoint_eigen(faer::Side::Lower).map_err(|_| {
        LearnError::Numerical(format!(
            "the eigendecomposition of the {n} by {n} Gram matrix did not converge"
        ))
    })?;
    let lam = eig.S().column_vector();
    let w = eig.U();
    let top = (0..n).map(|i| lam[i]).fold(0.0f64, f64::max);
    let keep: Vec<usize> = (0..n)
        .filter(|&i| lam[i] > top * 1e-12 && lam[i] > 0.0)
        .collect();
    let r = keep.len().max(1);
    let mut z = Array2::<f64>::zeros((n, r));
    let mut proj = Mat::<f64>::zeros(n, r);
    for (k, &e) in keep.iter().enumerate() {
        let s = lam[e].sqrt();
        for i in 0..n {
            z[(i, k)] = w[(i, e)] * s;
            proj[(i, k)] = w[(i, e)] / s;
        }
    }
    let data = Dataset::new(z, Array1::from(y.to_vec()));
    // Stopping tolerance 1e-3 on the maximal KKT violation: libsvm's default and MATLAB
    // `fitcsvm`'s gradient-difference tolerance (linfa's 1e-7 costs minutes at C = 100 on
    // overlapping classes and changes no prediction here).
    let params = Svm::<f64, bool>::params()
        .pos_neg_weights(c, c)
        .eps(SMO_TOL);
    let params = match gamma {
        None => params.linear_kernel(),
        Some(g) => params.gaussian_kernel(1.0 / g),
    };
    let svm = params
        .fit(&data)
        .map_err(|e| LearnError::Numerical(format!("the SVM solver failed: {e}")))?;
    Ok(SvmModel {
        map: proj.transpose() * x,
        gamma,
        svm,
    })
}

impl SvmModel {
    /// Decision values `f(x) = Σ_i α_i y_i k(x_i, x) − ρ`, one per row of `x`.
    pub fn scores(&self, x: MatRef<'_, f64>) -> Vec<f64> {
        let z = &self.map * x.transpose(); // r by m
        (0..x.nrows())
            .map(|j| {
                let zj = Array1::from_iter((0..z.nrows()).map(|k| z[(k, j)]));
                let sum = self.svm.weighted_sum(&zj);
                let factor = match self.gamma {
                    None => 1.0,
                    Some(g) => {
                        let xx: f64 = (0..x.ncols()).map(|c| x[(j, c)] * x[(j, c)]).sum();
                        let zz: f64 = zj.iter().map(|v| v * v).sum();
                        (-g * (xx - zz).max(0.0)).exp()
                    }
                };
                factor * sum - self.svm.rho
            })
            .collect()
    }
}

/// A decision stump: `h(x) = right` if `x_f > θ`, else `left` (each ±1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stump {
    /// Feature index.
    pub feature: usize,
    /// Threshold θ (a midpoint between two training values).
    pub threshold: f64,
    /// Prediction at or below θ (±1).
    pub left: f64,
    /// Prediction above θ (±1).
    pub right: f64,
}

impl Stump {
    fn predict(&self, v: f64) -> f64 {
        if v > self.threshold {
            self.right
        } else {
            self.left
        }
    }
}

/// How a stump's split is chosen each round.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    /// The split of least weighted Gini impurity, each side predicting its weighted majority:
    /// a depth-1 classification tree, MATLAB `fitcensemble`'s and scikit-learn's AdaBoost
    /// default (the default here).
    Gini,
    /// The split and sign of least weighted misclassification error (Freund and Schapire's
    /// textbook stump).
    Error,
}

/// A fitted AdaBoost ensemble.
///
/// Written here rather than taken from linfa-ensemble 0.8, whose AdaBoost fits each round on a
/// weighted bootstrap resample (a randomised stand-in for the weighted error AdaBoost
/// minimises), returns hard votes only (no score for a ROC curve) and breaks vote ties in
/// hash-map order.
#[derive(Clone, Debug)]
pub struct AdaBoostModel {
    /// The stumps and their weights `α_t`.
    pub stumps: Vec<(Stump, f64)>,
}

/// Above this the weighted error counts as 0 (α is then finite: ln(1e10) ν).
const MIN_ERROR: f64 = 1e-10;

fn fit_adaboost(
    x: MatRef<'_, f64>,
    y: &[bool],
    rounds: usize,
    lr: f64,
    split: Split,
) -> AdaBoostModel {
    let (n, p) = (x.nrows(), x.ncols());
    let t: Vec<f64> = y.iter().map(|&b| if b { 1.0 } else { -1.0 }).collect();
    // Each feature's samples sorted by value, once: (order, sorted values).
    let sorted: Vec<(Vec<u32>, Vec<f64>)> = (0..p)
        .into_par_iter()
        .map(|f| {
            let mut o: Vec<u32> = (0..n as u32).collect();
            o.sort_by(|&a, &b| {
                x[(a as usize, f)]
                    .total_cmp(&x[(b as usize, f)])
                    .then(a.cmp(&b))
            });
            let v = o.iter().map(|&i| x[(i as usize, f)]).collect();
            (o, v)
        })
        .collect();
    let mut w = vec![1.0 / n as f64; n];
    let mut stumps = Vec::with_capacity(rounds);
    for _ in 0..rounds {
        // (weight, weight if positive) per sample, gathered together in the scans.
        let ww: Vec<[f64; 2]> = t
            .iter()
            .zip(&w)
            .map(|(&ti, &wi)| [wi, if ti > 0.0 { wi } else { 0.0 }])
            .collect();
        let total: f64 = w.iter().sum();
        let pos: f64 = ww.iter().map(|v| v[1]).sum();
        // Best split by the criterion; ties go to the lowest feature, then the lowest threshold.
        let best = (0..p)
            .into_par_iter()
            .map(|f| best_split(split, &sorted[f].0, &sorted[f].1, &ww, pos, total))
            .enumerate()
            .map(|(f, (score, k, lp, l))| (score, f, k, lp, l))
            .reduce(
                || (f64::INFINITY, usize::MAX, 0, 0.0, 0.0),
                |a, b| {
                    if b.0 < a.0 || (b.0 == a.0 && b.1 < a.1) {
                        b
                    } else {
                        a
                    }
                },
            );
        let (_, f, k, lp, l) = best;
        if f == usize::MAX {
            break;
        }
        let vals = &sorted[f].1;
        let threshold = match k {
            usize::MAX => vals[0] - 1.0,
            k if k + 1 < n => 0.5 * (vals[k] + vals[k + 1]),
            k => vals[k] + 1.0,
        };
        let (r, rp) = (total - l, pos - lp);
        let (left, right) = match split {
            // Each side's weighted majority (ties: negative).
            Split::Gini => (
                if lp > l - lp { 1.0 } else { -1.0 },
                if rp > r - rp { 1.0 } else { -1.0 },
            ),
            // The sign of least error: +1 above θ when that errs less.
            Split::Error => {
                if (l - lp) + rp >= lp + (r - rp) {
                    (-1.0, 1.0)
                } else {
                    (1.0, -1.0)
                }
            }
        };
        let stump = Stump {
            feature: f,
            threshold,
            left,
            right,
        };
        let miss: Vec<bool> = (0..n).map(|i| stump.predict(x[(i, f)]) != t[i]).collect();
        let err: f64 = (0..n).filter(|&i| miss[i]).map(|i| w[i]).sum::<f64>() / total;
        if err >= 0.5 {
            break;
        }
        let e = err.max(MIN_ERROR);
        let alpha = lr * ((1.0 - e) / e).ln();
        stumps.push((stump, alpha));
        if err <= MIN_ERROR {
            break;
        }
        let mut sum = 0.0;
        for i in 0..n {
            if miss[i] {
                w[i] *= alpha.exp();
            }
            sum += w[i];
        }
        for wi in &mut w {
            *wi /= sum;
        }
    }
    AdaBoostModel { stumps }
}

/// The best split of one feature: one scan over its sorted values (`order`, `vals`) with
/// `ww[i] = [w_i, w_i·[y_i positive]]`, `pos` the positive weight and `total` all weight.
/// Returns the criterion's value, the last sorted position at or below the threshold
/// (`usize::MAX`: below every value, no split), and the positive and total weight there.
/// Gini: `Σ_sides W_s·2 p_s (1 − p_s)` (the weighted impurity, halved is the same argmin);
/// error: `min(e, total − e)` with `e` the weight misclassified by "+1 above θ".
fn best_split(
    split: Split,
    order: &[u32],
    vals: &[f64],
    ww: &[[f64; 2]],
    pos: f64,
    total: f64,
) -> (f64, usize, f64, f64) {
    let n = vals.len();
    let score = |l: f64, lp: f64| -> f64 {
        let (r, rp) = (total - l, pos - lp);
        match split {
            Split::Gini => {
                let side = |a: f64, ap: f64| if a > 0.0 { ap * (a - ap) / a } else { 0.0 };
                side(l, lp) + side(r, rp)
            }
            Split::Error => {
                // "+1 above θ" errs on the positives at or below it and the negatives above.
                let e = lp + (r - rp);
                e.min(total - e)
            }
        }
    };
    let (mut l, mut lp) = (0.0, 0.0);
    let mut best = (score(0.0, 0.0), usize::MAX, 0.0, 0.0);
    for k in 0..n {
        let v = ww[order[k] as usize];
        l += v[0];
        lp += v[1];
        // A threshold cannot separate equal values; the comparison is rarely true.
        let sc = score(l, lp);
        if sc < best.0 - 1e-15 && (k + 1 == n || vals[k + 1] != vals[k]) {
            best = (sc, k, lp, l);
        }
    }
    best
}

impl AdaBoostModel {
    /// `F(x) = Σ_t α_t h_t(x)` per row of `x`.
    pub fn scores(&self, x: MatRef<'_, f64>) -> Vec<f64> {
        (0..x.nrows())
            .map(|i| {
                self.stumps
                    .iter()
                    .map(|(s, a)| a * s.predict(x[(i, s.feature)]))
                    .sum()
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn blobs(n: usize, p: usize, shift: f64, seed: u64) -> (Mat<f64>, Vec<bool>) {
        let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let y: Vec<bool> = (0..n).map(|i| i % 2 == 0).collect();
        let x = Mat::from_fn(n, p, |i, j| {
            let base: f64 = r.random_range(-1.0..1.0);
            if j == 0 && y[i] {
                base + shift
            } else {
                base
            }
        });
        (x, y)
    }

    #[test]
    fn linear_svm_matches_the_hard_margin_solution_of_two_points() {
        // Two points ±(1, 1): the maximal-margin hyperplane is x₁ + x₂ = 0 with w = (½, ½)
        // (margin 1 at each point; C = 1 is not active since α = ¼ < 1): f(x) = (x₁ + x₂)/2.
        let x = Mat::from_fn(2, 2, |i, _| if i == 0 { 1.0 } else { -1.0 });
        let m = Classifier::LINEAR_SVM
            .fit(x.as_ref(), &[true, false])
            .unwrap();
        let q = Mat::from_fn(3, 2, |i, j| [[2.0, 0.0], [0.0, -3.0], [0.5, 0.5]][i][j]);
        let s = m.scores(q.as_ref());
        for (got, want) in s.iter().zip([1.0, -1.5, 0.5]) {
            assert!((got - want).abs() < 1e-6, "{s:?}");
        }
    }

    #[test]
    fn rbf_scores_do_not_depend_on_the_span_trick() {
        // Features far more numerous than samples: test rows leave the training span.
        let (x, y) = blobs(12, 40, 2.0, 7);
        let (q, _) = blobs(5, 40, 0.0, 8);
        let g = 0.05;
        let m = Classifier::Svm {
            kernel: SvmKernel::Rbf { gamma: Some(g) },
            c: 10.0,
        }
        .fit(x.as_ref(), &y)
        .unwrap();
        let Model::Svm(sm) = &m else { unreachable!() };
        // The same decision function from linfa's own kernel on the raw rows.
        let data = Dataset::new(
            Array2::from_shape_fn((12, 40), |(i, j)| x[(i, j)]),
            Array1::from(y.clone()),
        );
        let raw = Svm::<f64, bool>::params()
            .pos_neg_weights(10.0, 10.0)
            .eps(SMO_TOL)
            .gaussian_kernel(1.0 / g)
            .fit(&data)
            .unwrap();
        let got = sm.scores(q.as_ref());
        for (j, s) in got.iter().enumerate() {
            let row = Array1::from_iter((0..40).map(|c| q[(j, c)]));
            let want = raw.weighted_sum(&row) - raw.rho;
            assert!(
                (s - want).abs() < 1e-5 * want.abs().max(1.0),
                "{s} vs {want}"
            );
        }
    }

    #[test]
    fn adaboost_finds_the_informative_feature_and_a_threshold_between_the_classes() {
        let (x, y) = blobs(60, 5, 3.0, 3);
        let m = Classifier::ADABOOST.fit(x.as_ref(), &y).unwrap();
        let Model::AdaBoost(a) = &m else {
            unreachable!()
        };
        // Classes are separable on feature 0 (gap (1, 2)): one stump, zero error, then stop.
        assert_eq!(a.stumps.len(), 1);
        assert_eq!(a.stumps[0].0.feature, 0);
        assert!(a.stumps[0].0.threshold > 1.0 && a.stumps[0].0.threshold < 2.0);
        let s = m.scores(x.as_ref());
        assert!(s.iter().zip(&y).all(|(s, &b)| (*s >= 0.0) == b));
    }

    #[test]
    fn adaboost_weighted_error_of_the_first_stump_is_the_best_split() {
        // 1-D data where the best split misclassifies exactly one of 8 samples.
        let v = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0];
        let y = [false, false, false, true, false, true, true, true];
        let x = Mat::from_fn(8, 1, |i, _| v[i]);
        // Both criteria: splits at 2.5 and 4.5 tie (Gini 0.1 each, one error each); the lower
        // threshold wins; −1 below, +1 above; error 1/8 gives α = ln 7.
        for split in [Split::Gini, Split::Error] {
            let Model::AdaBoost(a) = Classifier::AdaBoost {
                rounds: 1,
                learning_rate: 1.0,
                split,
            }
            .fit(x.as_ref(), &y)
            .unwrap() else {
                unreachable!()
            };
            let (s, alpha) = a.stumps[0];
            assert_eq!(
                (s.threshold, s.left, s.right),
                (2.5, -1.0, 1.0),
                "{split:?}: {s:?}"
            );
            assert!((alpha - (7.0f64).ln()).abs() < 1e-12);
        }
        // Where they differ: 0..9 with positives {0, 1, 2, 4}. Splitting at 2.5 or at 4.5
        // errs once either way (error ties, the lower threshold wins); Gini is 1·6/7 at 2.5
        // and 4·1/5 = 0.8 at 4.5, so Gini takes 4.5.
        let y2 = [
            true, true, true, false, true, false, false, false, false, false,
        ];
        let x2 = Mat::from_fn(10, 1, |i, _| i as f64);
        let first = |split| {
            let c = Classifier::AdaBoost {
                rounds: 1,
                learning_rate: 1.0,
                split,
            };
            let Model::AdaBoost(m) = c.fit(x2.as_ref(), &y2).unwrap() else {
                unreachable!()
            };
            m.stumps[0].0
        };
        assert_eq!(first(Split::Gini).threshold, 4.5);
        assert_eq!(first(Split::Error).threshold, 2.5);
        assert_eq!(
            (first(Split::Gini).left, first(Split::Gini).right),
            (1.0, -1.0)
        );
    }

    #[test]
    fn constant_features_give_finite_scores_and_no_panic() {
        let x = Mat::<f64>::zeros(6, 3);
        let y = [true, false, true, false, true, false];
        for c in [
            Classifier::LINEAR_SVM,
            Classifier::Svm {
                kernel: SvmKernel::Rbf { gamma: None },
                c: 1.0,
            },
            Classifier::ADABOOST,
        ] {
            let s = c.fit(x.as_ref(), &y).unwrap().scores(x.as_ref());
            assert!(s.iter().all(|v| v.is_finite()), "{}: {s:?}", c.describe());
        }
    }

    #[test]
    fn one_class_is_refused() {
        let x = Mat::<f64>::zeros(4, 2);
        assert!(Classifier::LINEAR_SVM.fit(x.as_ref(), &[true; 4]).is_err());
    }
}
