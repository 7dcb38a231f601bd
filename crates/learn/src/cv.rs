//! Cross-validated evaluation (docs/math.md §11.1): a [`Recipe`] of fitted steps (grouped
//! tHFS dictionary, standardisation, PCA, classifier, hyperparameters by inner CV), every one
//! learned on the training folds only; stratified k-fold with a fixed seed, repeated; pooled
//! confusion matrices; ACC, SEN, SPE, both class recalls, AUC; one-vs-one over class pairs.
//!
//! Conventions: `true` labels are the positive class. SEN is the positive class's recall
//! `TP/(TP+FN)`, SPE the negative class's `TN/(TN+FP)`. MATLAB's `classperf` treats the first
//! (smallest) label as positive; with the patients labelled 1 its "sensitivity" is our SPE and
//! its "specificity" our SEN ([`Metrics::other_class_positive`]).
//!
//! Any [`Estimator`] is cross-validated the same way ([`cross_validate_classes`]); with more
//! than two classes the report has the class recalls and the macro one-vs-rest AUC.
use faer::{Mat, MatRef};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use crate::classify::{Classifier, Model, SvmKernel};
use crate::estimator::{binary_scores, classes_of, decision, predicted, Estimator, Predictor};
use crate::grouped::{GroupedModel, GroupedParams};
use crate::pca::{pca, Pca};
use crate::LearnError;

/// Hyperparameter search by an inner stratified k-fold CV on each training set.
#[derive(Clone, Debug, PartialEq)]
pub struct Tune {
    /// Inner folds (5).
    pub folds: usize,
}

impl Default for Tune {
    fn default() -> Self {
        Tune { folds: 5 }
    }
}

/// The last step of a [`Recipe`]: a classifier of this crate, or any [`Estimator`] (the
/// Gaussian-process classifiers of `spdeshape-gp`).
#[derive(Clone, Debug)]
pub enum Learner {
    /// SVM or AdaBoost (two classes).
    Classifier(Classifier),
    /// Another estimator (any number of classes it handles).
    Estimator(Arc<dyn Estimator>),
}

impl From<Classifier> for Learner {
    fn from(c: Classifier) -> Self {
        Learner::Classifier(c)
    }
}

impl Learner {
    /// One line for reports.
    pub fn describe(&self) -> String {
        match self {
            Learner::Classifier(c) => c.describe(),
            Learner::Estimator(e) => e.describe(),
        }
    }
}

/// The steps fitted on a training set, in the order they apply. A recipe is an
/// [`Estimator`]: every step is fitted on the training rows only.
#[derive(Clone, Debug)]
pub struct Recipe {
    /// The last `covariates` columns of the rows are covariates, not features (numeric;
    /// categorical ones one-hot encoded): the first step regresses every feature column on
    /// an intercept and them by least squares on the training rows (the minimum-norm
    /// solution when they are collinear), and replaces the features of all rows by their
    /// residuals under those training coefficients; the covariate columns are then dropped.
    pub covariates: usize,
    /// The grouped tHFS (rows are subject tHFS vectors): dictionary learned on the training
    /// rows, all rows coded under it.
    pub grouped: Option<GroupedParams>,
    /// z-score each column with the training mean and standard deviation (a constant column
    /// is centred only).
    pub standardize: bool,
    /// Keep the first `k` principal components of the training rows (`k` is capped at the
    /// training rows minus one).
    pub pca: Option<usize>,
    /// The classifier.
    pub classifier: Learner,
    /// Choose the classifier's hyperparameters by inner CV: SVM `C ∈ {0.01, 0.1, 1, 10, 100}`
    /// (and for RBF `γ ∈ γ₀·{0.1, 1, 10}` with `γ₀` the data-scaled default); AdaBoost
    /// rounds `∈ {25, 50, 100, 200}`. The best inner accuracy wins; ties go to the first.
    /// Only for [`Learner::Classifier`]; another estimator is fitted as it is.
    pub tune: Option<Tune>,
}

impl Recipe {
    /// A recipe of the classifier alone.
    pub fn new(classifier: impl Into<Learner>) -> Self {
        Recipe {
            covariates: 0,
            grouped: None,
            standardize: false,
            pca: None,
            classifier: classifier.into(),
            tune: None,
        }
    }

    /// One line for reports.
    pub fn describe(&self) -> String {
        let mut s = Vec::new();
        if self.covariates > 0 {
            s.push(format!(
                "residualize({} covariate columns)",
                self.covariates
            ));
        }
        if self.grouped.is_some() {
            s.push("grouped-thfs".to_string());
        }
        if self.standardize {
            s.push("standardize".into());
        }
        if let Some(k) = self.pca {
            s.push(format!("pca({k})"));
        }
        s.push(self.classifier.describe());
        if let (Some(t), Learner::Classifier(_)) = (&self.tune, &self.classifier) {
            s.push(format!("tuned by inner {}-fold CV", t.folds));
        }
        s.join(" + ")
    }

    /// Fits every step on `x` (`n by p`) with binary labels `y` (`true` positive).
    ///
    /// # Errors
    /// The steps' own errors ([`LearnError`]).
    pub fn fit(&self, x: MatRef<'_, f64>, y: &[bool], seed: u64) -> Result<Fitted, LearnError> {
        self.fit_classes(x, &classes_of(y), 2, seed)
    }

    /// Fits every step on `x` (`n by p`) with classes `y` (`0..classes`; with a
    /// [`Learner::Classifier`], two classes, class 0 positive).
    ///
    /// # Errors
    /// [`LearnError::Parameter`] for more than two classes with an SVM or AdaBoost; the
    /// steps' own errors.
    pub fn fit_classes(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
    ) -> Result<Fitted, LearnError> {
        self.fit_steps(x, y, classes, seed, None)
    }

    /// [`Recipe::fit_classes`], the validation rows (if any) passed through the fitted steps
    /// to an [`Estimator`]'s [`Estimator::fit_validated`].
    fn fit_steps(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
        validation: Option<(MatRef<'_, f64>, &[usize])>,
    ) -> Result<Fitted, LearnError> {
        if matches!(self.classifier, Learner::Classifier(_)) && classes != 2 {
            return Err(LearnError::Parameter(format!(
                "{} separates two classes, not {classes}; compare the classes pair by pair (one-vs-one)",
                self.classifier.describe()
            )));
        }
        let residual = if self.covariates > 0 {
            Some(Residualize::fit(x, self.covariates)?)
        } else {
            None
        };
        let x_own = residual.as_ref().map(|r| r.apply(x)).transpose()?;
        let x = x_own.as_ref().map_or(x, |m| m.as_ref());
        let grouped = match &self.grouped {
            Some(g) => Some(GroupedModel::fit(x, g)?),
            None => None,
        };
        let mut cur = match &grouped {
            Some(g) => g.transform(x)?,
            None => x.to_owned(),
        };
        let scale = if self.standardize {
            let s = Scale::fit(cur.as_ref());
            cur = s.apply(cur.as_ref());
            Some(s)
        } else {
            None
        };
        let pca_step = match self.pca {
            Some(k) => {
                let p = pca(cur.as_ref())?;
                let k = k
                    .min(cur.nrows().saturating_sub(1))
                    .min(p.axes.ncols())
                    .max(1);
                cur = p.transform(cur.as_ref(), k)?;
                Some((p, k))
            }
            None => None,
        };
        let (chosen, model) = match &self.classifier {
            Learner::Classifier(c) => {
                let yb: Vec<bool> = y.iter().map(|&c| c == 0).collect();
                let classifier = match &self.tune {
                    Some(t) => tune(cur.as_ref(), &yb, *c, t, seed)?,
                    None => *c,
                };
                (
                    classifier.describe(),
                    Last::Binary(classifier.fit(cur.as_ref(), &yb)?),
                )
            }
            Learner::Estimator(e) => {
                let p = match validation {
                    None => e.fit(cur.as_ref(), y, classes, seed)?,
                    Some((vx, vy)) => {
                        let vcur = apply_steps(&residual, &grouped, &scale, &pca_step, vx)?;
                        e.fit_validated(cur.as_ref(), y, classes, seed, vcur.as_ref(), vy)?
                    }
                };
                (p.describe(), Last::Other(p))
            }
        };
        Ok(Fitted {
            residual,
            grouped,
            scale,
            pca: pca_step,
            chosen,
            model,
        })
    }
}

/// The covariate regression of [`Recipe::covariates`]: `B = Z⁺ X` on the training rows,
/// `Z = [1, C]`.
#[derive(Clone, Debug)]
struct Residualize {
    /// Covariate columns at the end of the rows.
    c: usize,
    /// `(c + 1) by p` coefficients (intercept first).
    b: Mat<f64>,
}

impl Residualize {
    fn fit(x: MatRef<'_, f64>, c: usize) -> Result<Self, LearnError> {
        let (n, cols) = (x.nrows(), x.ncols());
        if c >= cols {
            return Err(LearnError::Parameter(format!(
                "{c} covariate columns leave no feature in rows of {cols} columns"
            )));
        }
        let p = cols - c;
        let z = Mat::<f64>::from_fn(
            n,
            c + 1,
            |i, j| if j == 0 { 1.0 } else { x[(i, p + j - 1)] },
        );
        let svd = z.thin_svd().map_err(|_| {
            LearnError::Numerical(format!(
                "the SVD of the {n} by {} covariate matrix did not converge",
                c + 1
            ))
        })?;
        let (u, sv, v) = (svd.U(), svd.S().column_vector(), svd.V());
        let r = sv.nrows();
        let smax = (0..r).map(|k| sv[k]).fold(0.0f64, f64::max);
        let tol = smax * (n.max(c + 1) as f64) * f64::EPSILON;
        // B = V Σ⁺ Uᵀ X over the features.
        let mut utx = Mat::<f64>::zeros(r, p);
        for k in 0..r {
            if sv[k] > tol {
                for j in 0..p {
                    let mut acc = 0.0;
                    for i in 0..n {
                        acc += u[(i, k)] * x[(i, j)];
                    }
                    utx[(k, j)] = acc / sv[k];
                }
            }
        }
        let b = Mat::<f64>::from_fn(c + 1, p, |a, j| {
            (0..r).map(|k| v[(a, k)] * utx[(k, j)]).sum()
        });
        Ok(Residualize { c, b })
    }

    fn apply(&self, x: MatRef<'_, f64>) -> Result<Mat<f64>, LearnError> {
        let p = self.b.ncols();
        if x.ncols() != p + self.c {
            return Err(LearnError::Parameter(format!(
                "the model was fitted on {} features and {} covariates, these rows have {} columns",
                p,
                self.c,
                x.ncols()
            )));
        }
        Ok(Mat::from_fn(x.nrows(), p, |i, j| {
            let fit = self.b[(0, j)]
                + (0..self.c)
                    .map(|k| self.b[(k + 1, j)] * x[(i, p + k)])
                    .sum::<f64>();
            x[(i, j)] - fit
        }))
    }
}

#[derive(Clone, Debug)]
struct Scale {
    mean: Vec<f64>,
    sd: Vec<f64>,
}

impl Scale {
    fn fit(x: MatRef<'_, f64>) -> Self {
        let (n, p) = (x.nrows(), x.ncols());
        let mean: Vec<f64> = (0..p)
            .map(|j| (0..n).map(|i| x[(i, j)]).sum::<f64>() / n as f64)
            .collect();
        let sd = (0..p)
            .map(|j| {
                let v = (0..n).map(|i| (x[(i, j)] - mean[j]).powi(2)).sum::<f64>()
                    / (n.max(2) - 1) as f64;
                if v > 0.0 {
                    v.sqrt()
                } else {
                    1.0
                }
            })
            .collect();
        Scale { mean, sd }
    }
    fn apply(&self, x: MatRef<'_, f64>) -> Mat<f64> {
        Mat::from_fn(x.nrows(), x.ncols(), |i, j| {
            (x[(i, j)] - self.mean[j]) / self.sd[j]
        })
    }
}

/// A recipe fitted on one training set.
#[derive(Debug)]
pub struct Fitted {
    residual: Option<Residualize>,
    grouped: Option<GroupedModel>,
    scale: Option<Scale>,
    pca: Option<(Pca, usize)>,
    /// The classifier with the hyperparameters used (the tuned ones when tuning).
    chosen: String,
    model: Last,
}

/// The fitted last step.
#[derive(Debug)]
enum Last {
    Binary(Model),
    Other(Box<dyn Predictor>),
}

impl Predictor for Fitted {
    fn scores(&self, x: MatRef<'_, f64>) -> Result<Mat<f64>, LearnError> {
        let cur = self.features(x)?;
        match &self.model {
            Last::Binary(m) => Ok(binary_scores(&m.scores(cur.as_ref()))),
            Last::Other(p) => p.scores(cur.as_ref()),
        }
    }

    fn describe(&self) -> String {
        self.chosen.clone()
    }
}

impl Estimator for Recipe {
    fn describe(&self) -> String {
        Recipe::describe(self)
    }

    fn fit(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
    ) -> Result<Box<dyn Predictor>, LearnError> {
        Ok(Box::new(self.fit_classes(x, y, classes, seed)?))
    }

    fn fit_validated(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
        vx: MatRef<'_, f64>,
        vy: &[usize],
    ) -> Result<Box<dyn Predictor>, LearnError> {
        Ok(Box::new(self.fit_steps(
            x,
            y,
            classes,
            seed,
            Some((vx, vy)),
        )?))
    }
}

impl Fitted {
    /// Binary decision values of the rows of `x` (`>= 0` predicts positive).
    ///
    /// # Errors
    /// [`LearnError::Parameter`] when `x` has another column count than the training data,
    /// or the recipe has more than two classes.
    pub fn scores(&self, x: MatRef<'_, f64>) -> Result<Vec<f64>, LearnError> {
        let s = Predictor::scores(self, x)?;
        if s.ncols() != 2 {
            return Err(LearnError::Parameter(format!(
                "binary scores of a model of {} classes; use its class scores",
                s.ncols()
            )));
        }
        Ok(decision(s.as_ref()))
    }

    /// The classifier with the hyperparameters used (the tuned ones when tuning).
    pub fn chosen(&self) -> &str {
        &self.chosen
    }

    /// The rows after every step before the classifier.
    fn features(&self, x: MatRef<'_, f64>) -> Result<Mat<f64>, LearnError> {
        apply_steps(&self.residual, &self.grouped, &self.scale, &self.pca, x)
    }
}

/// The rows of `x` after the fitted steps before the classifier.
fn apply_steps(
    residual: &Option<Residualize>,
    grouped: &Option<GroupedModel>,
    scale: &Option<Scale>,
    pca: &Option<(Pca, usize)>,
    x: MatRef<'_, f64>,
) -> Result<Mat<f64>, LearnError> {
    let x_own = residual.as_ref().map(|r| r.apply(x)).transpose()?;
    let x = x_own.as_ref().map_or(x, |m| m.as_ref());
    let mut cur = match grouped {
        Some(g) => g.transform(x)?,
        None => x.to_owned(),
    };
    if let Some(s) = scale {
        if s.mean.len() != cur.ncols() {
            return Err(LearnError::Parameter(format!(
                "the model was fitted on {} features, these rows have {}",
                s.mean.len(),
                cur.ncols()
            )));
        }
        cur = s.apply(cur.as_ref());
    }
    if let Some((p, k)) = pca {
        cur = p.transform(cur.as_ref(), *k)?;
    }
    Ok(cur)
}

fn tune(
    x: MatRef<'_, f64>,
    y: &[bool],
    base: Classifier,
    t: &Tune,
    seed: u64,
) -> Result<Classifier, LearnError> {
    let grid: Vec<Classifier> = match base {
        Classifier::Svm { kernel, .. } => {
            let cs = [0.01, 0.1, 1.0, 10.0, 100.0];
            match kernel {
                SvmKernel::Linear => cs.iter().map(|&c| Classifier::Svm { kernel, c }).collect(),
                SvmKernel::Rbf { gamma } => {
                    let g0 = gamma.unwrap_or_else(|| crate::classify::scale_gamma(x));
                    cs.iter()
                        .flat_map(|&c| {
                            [0.1, 1.0, 10.0].map(|f| Classifier::Svm {
                                kernel: SvmKernel::Rbf {
                                    gamma: Some(g0 * f),
                                },
                                c,
                            })
                        })
                        .collect()
                }
            }
        }
        Classifier::AdaBoost {
            learning_rate,
            split,
            ..
        } => [25, 50, 100, 200]
            .iter()
            .map(|&rounds| Classifier::AdaBoost {
                rounds,
                learning_rate,
                split,
            })
            .collect(),
    };
    let folds = stratified_folds(y, t.folds, true, seed ^ 0x5eed_7e57)?;
    // Each inner fold's rows are taken once and every candidate fits on them.
    let mut correct = vec![0usize; grid.len()];
    for f in 0..t.folds {
        let (tr, te) = split(&folds, f);
        let ytr = pick(y, &tr);
        if te.is_empty() || ytr.iter().all(|&b| b) || !ytr.iter().any(|&b| b) {
            // A class too small to appear in this inner training set: the fold's samples
            // count as wrong for every candidate alike.
            continue;
        }
        let (xtr, xte) = (rows(x, &tr), rows(x, &te));
        for (c, cand) in grid.iter().enumerate() {
            let s = cand.fit(xtr.as_ref(), &ytr)?.scores(xte.as_ref());
            correct[c] += te
                .iter()
                .zip(&s)
                .filter(|(&i, &s)| (s >= 0.0) == y[i])
                .count();
        }
    }
    // The best inner accuracy; ties go to the first candidate.
    let mut best = (0usize, base);
    for (c, cand) in grid.into_iter().enumerate() {
        if c == 0 || correct[c] > best.0 {
            best = (correct[c], cand);
        }
    }
    Ok(best.1)
}

/// Fold ids (`0..k`) for the labels `y`. Stratified: each class's samples, shuffled by a
/// ChaCha8 generator seeded with `seed`, are dealt to the folds in turn, the second class
/// continuing where the first stopped, so fold sizes differ by at most one and each class is
/// spread evenly. Not stratified: all samples shuffled and dealt.
///
/// # Errors
/// [`LearnError::Parameter`] for `k < 2` or more folds than samples.
pub fn stratified_folds(
    y: &[bool],
    k: usize,
    stratified: bool,
    seed: u64,
) -> Result<Vec<usize>, LearnError> {
    // Positives are class 0 so that they are dealt first.
    let classes: Vec<usize> = y.iter().map(|&t| usize::from(!t)).collect();
    stratified_folds_classes(&classes, k, stratified, seed)
}

/// Fold ids (`0..k`) for class labels `y` (any number of classes): as [`stratified_folds`],
/// the classes dealt in increasing order of their label, each continuing where the previous
/// stopped. For two classes, `y[i] = 0` for positives, this is [`stratified_folds`].
///
/// # Errors
/// [`LearnError::Parameter`] for `k < 2` or more folds than samples.
pub fn stratified_folds_classes(
    y: &[usize],
    k: usize,
    stratified: bool,
    seed: u64,
) -> Result<Vec<usize>, LearnError> {
    let n = y.len();
    if k < 2 || k > n {
        return Err(LearnError::Parameter(format!(
            "{k}-fold cross-validation needs 2 <= folds <= samples ({n})"
        )));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut fold = vec![0usize; n];
    let mut next = 0usize;
    let groups: Vec<Vec<usize>> = if stratified {
        let top = y.iter().copied().max().unwrap_or(0);
        (0..=top)
            .map(|c| (0..n).filter(|&i| y[i] == c).collect::<Vec<_>>())
            .filter(|g| !g.is_empty())
            .collect()
    } else {
        vec![(0..n).collect()]
    };
    for mut g in groups {
        g.shuffle(&mut rng);
        for i in g {
            fold[i] = next;
            next = (next + 1) % k;
        }
    }
    Ok(fold)
}

fn split(folds: &[usize], f: usize) -> (Vec<usize>, Vec<usize>) {
    let tr = (0..folds.len()).filter(|&i| folds[i] != f).collect();
    let te = (0..folds.len()).filter(|&i| folds[i] == f).collect();
    (tr, te)
}

/// Training, validation and test rows when fold `f` of `k` tests and the `v` folds after it
/// validate.
fn split_validated(
    folds: &[usize],
    f: usize,
    k: usize,
    v: usize,
) -> (Vec<usize>, Vec<usize>, Vec<usize>) {
    let is_val = |g: usize| (1..=v).any(|d| (f + d) % k == g);
    let (mut tr, mut va, mut te) = (Vec::new(), Vec::new(), Vec::new());
    for (i, &g) in folds.iter().enumerate() {
        if g == f {
            te.push(i);
        } else if is_val(g) {
            va.push(i);
        } else {
            tr.push(i);
        }
    }
    (tr, va, te)
}

fn rows(x: MatRef<'_, f64>, idx: &[usize]) -> Mat<f64> {
    Mat::from_fn(idx.len(), x.ncols(), |i, j| x[(idx[i], j)])
}

fn pick<T: Copy>(v: &[T], idx: &[usize]) -> Vec<T> {
    idx.iter().map(|&i| v[i]).collect()
}

/// Cross-validation settings.
#[derive(Clone, Debug, PartialEq)]
pub struct CvParams {
    /// Folds (10).
    pub folds: usize,
    /// Repetitions with different fold assignments (10): repetition `r` uses seed `seed + r`.
    pub repeats: usize,
    /// Seed (0).
    pub seed: u64,
    /// Stratified folds (true; MATLAB's `cvpartition` is not).
    pub stratified: bool,
    /// Validation folds (0): when testing fold `f`, folds `f+1, …, f+v` (mod `folds`) are the
    /// validation rows, left out of training and given to the estimator
    /// ([`Estimator::fit_validated`]) for early stopping; the rest train. The thesis's
    /// 90/5/5 split is `folds = 20, validation_folds = 1` ([`CvParams::split`]).
    pub validation_folds: usize,
}

impl CvParams {
    /// The train/validation/test protocol of percentages `train/validation/test` (summing
    /// to 100, `test` dividing 100 and `validation`): `100/test` folds, each the test set
    /// once per repetition, with `validation/test` of the following folds as its validation
    /// set (docs/shapes.md, "The split protocol").
    ///
    /// # Errors
    /// [`LearnError::Parameter`] for percentages that do not make such folds.
    pub fn split(
        train: usize,
        validation: usize,
        test: usize,
        repeats: usize,
        seed: u64,
    ) -> Result<Self, LearnError> {
        if train + validation + test != 100
            || test == 0
            || train == 0
            || 100 % test != 0
            || validation % test != 0
        {
            return Err(LearnError::Parameter(format!(
                "the split {train}/{validation}/{test} must be train/validation/test percentages summing to 100, with the test share dividing 100 and the validation share (e.g. 90/5/5 or 80/10/10)"
            )));
        }
        Ok(CvParams {
            folds: 100 / test,
            repeats,
            seed,
            stratified: true,
            validation_folds: validation / test,
        })
    }

    /// [`CvParams::split`] of the text `TRAIN/VALIDATION/TEST` (e.g. `90/5/5`), as the
    /// command line's `--split` and Python's `split=` take it.
    ///
    /// # Errors
    /// [`LearnError::Parameter`] for text that is not three whole percentages, or
    /// percentages that do not make such folds.
    pub fn parse_split(text: &str, repeats: usize, seed: u64) -> Result<Self, LearnError> {
        let bad = || {
            LearnError::Parameter(format!(
                "the split {text:?} must be three whole percentages TRAIN/VALIDATION/TEST (e.g. 90/5/5)"
            ))
        };
        let parts: Vec<usize> = text
            .split('/')
            .map(|p| p.trim().parse::<usize>())
            .collect::<Result<_, _>>()
            .map_err(|_| bad())?;
        let [train, validation, test] = parts[..] else {
            return Err(bad());
        };
        Self::split(train, validation, test, repeats, seed)
    }
}

impl Default for CvParams {
    fn default() -> Self {
        CvParams {
            folds: 10,
            repeats: 10,
            seed: 0,
            stratified: true,
            validation_folds: 0,
        }
    }
}

/// A binary confusion matrix (positive = `true`, class 0).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Confusion {
    /// Positives predicted positive.
    pub tp: usize,
    /// Positives predicted negative (`fn` in JSON; `fn` is a Rust keyword).
    #[serde(rename = "fn")]
    pub fn_: usize,
    /// Negatives predicted negative.
    pub tn: usize,
    /// Negatives predicted positive.
    pub fp: usize,
}

impl Confusion {
    /// From labels and scores (`>= 0` predicts positive).
    pub fn from_scores(y: &[bool], s: &[f64]) -> Self {
        let mut c = Confusion::default();
        for (&t, &v) in y.iter().zip(s) {
            match (t, v >= 0.0) {
                (true, true) => c.tp += 1,
                (true, false) => c.fn_ += 1,
                (false, false) => c.tn += 1,
                (false, true) => c.fp += 1,
            }
        }
        c
    }

    /// From a two-class matrix `m[true class][predicted class]`, class 0 positive.
    fn of_matrix(m: &[Vec<usize>]) -> Option<Self> {
        (m.len() == 2).then(|| Confusion {
            tp: m[0][0],
            fn_: m[0][1],
            fp: m[1][0],
            tn: m[1][1],
        })
    }
}

/// Rates of one evaluation, for any number of classes.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Metrics {
    /// Correct predictions over all samples.
    pub acc: f64,
    /// Two classes: the positive class's recall `TP / (TP + FN)` (NaN with no positives, or
    /// with more than two classes).
    pub sen: f64,
    /// Two classes: the negative class's recall `TN / (TN + FP)` (NaN with no negatives, or
    /// with more than two classes).
    pub spe: f64,
    /// Area under the ROC curve (ties count ½): of the decision value `s₀ − s₁` with two
    /// classes; with more, the mean over classes of each class's one-vs-rest AUC of its own
    /// score column (scikit-learn's `roc_auc_score(multi_class="ovr", average="macro")`).
    pub auc: f64,
    /// Each class's recall, in class order (with two classes, `[sen, spe]`).
    pub recall: Vec<f64>,
}

impl Metrics {
    /// From a binary confusion matrix and the AUC.
    pub fn new(c: &Confusion, auc: f64) -> Self {
        let n = (c.tp + c.fn_ + c.tn + c.fp) as f64;
        let sen = c.tp as f64 / (c.tp + c.fn_) as f64;
        let spe = c.tn as f64 / (c.tn + c.fp) as f64;
        Metrics {
            acc: (c.tp + c.tn) as f64 / n,
            sen,
            spe,
            auc,
            recall: vec![sen, spe],
        }
    }

    /// From a confusion matrix `m[true class][predicted class]` of any size and the AUC.
    pub fn of_matrix(m: &[Vec<usize>], auc: f64) -> Self {
        if let Some(c) = Confusion::of_matrix(m) {
            return Metrics::new(&c, auc);
        }
        let n: usize = m.iter().flatten().sum();
        let correct: usize = (0..m.len()).map(|k| m[k][k]).sum();
        Metrics {
            acc: correct as f64 / n as f64,
            sen: f64::NAN,
            spe: f64::NAN,
            auc,
            recall: (0..m.len())
                .map(|k| m[k][k] as f64 / m[k].iter().sum::<usize>() as f64)
                .collect(),
        }
    }

    /// `(SEN, SPE)` with the other class positive: what MATLAB's `classperf` reports by
    /// default (its first label positive) when the patients are labelled 1 and the controls
    /// 0, as in the thesis's tables. In this crate's convention that is `(SPE, SEN)`.
    pub fn other_class_positive(&self) -> (f64, f64) {
        (self.spe, self.sen)
    }

    /// Means and sample standard deviations (0 for one) of each rate over `all`.
    fn mean_std(all: &[Metrics]) -> (Metrics, Metrics) {
        let stat = |f: &dyn Fn(&Metrics) -> f64| {
            let v: Vec<f64> = all.iter().map(f).collect();
            let m = v.iter().sum::<f64>() / v.len() as f64;
            let s = if v.len() > 1 {
                (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
            } else {
                0.0
            };
            (m, s)
        };
        let k = all.first().map_or(0, |m| m.recall.len());
        let recall: Vec<(f64, f64)> = (0..k).map(|c| stat(&|m| m.recall[c])).collect();
        let (acc, sen, spe, au) = (
            stat(&|m| m.acc),
            stat(&|m| m.sen),
            stat(&|m| m.spe),
            stat(&|m| m.auc),
        );
        (
            Metrics {
                acc: acc.0,
                sen: sen.0,
                spe: spe.0,
                auc: au.0,
                recall: recall.iter().map(|r| r.0).collect(),
            },
            Metrics {
                acc: acc.1,
                sen: sen.1,
                spe: spe.1,
                auc: au.1,
                recall: recall.iter().map(|r| r.1).collect(),
            },
        )
    }
}

/// The area under the ROC curve: the Mann-Whitney probability that a positive scores above
/// a negative, ties counting ½ (NaN with one class only).
pub fn auc(y: &[bool], s: &[f64]) -> f64 {
    let mut idx: Vec<usize> = (0..y.len()).collect();
    idx.sort_by(|&a, &b| s[a].total_cmp(&s[b]));
    // Mid-ranks over ties.
    let mut rank = vec![0.0; y.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && s[idx[j + 1]] == s[idx[i]] {
            j += 1;
        }
        let r = (i + j) as f64 / 2.0 + 1.0;
        for k in i..=j {
            rank[idx[k]] = r;
        }
        i = j + 1;
    }
    let np = y.iter().filter(|&&b| b).count() as f64;
    let nn = y.len() as f64 - np;
    let rp: f64 = (0..y.len()).filter(|&i| y[i]).map(|i| rank[i]).sum();
    (rp - np * (np + 1.0) / 2.0) / (np * nn)
}

/// The AUC of class scores `s` (`n by classes`) for classes `y`: with two classes the AUC of
/// the decision value `s₀ − s₁` (class 0 positive); with more, the macro mean of each class's
/// one-vs-rest AUC of its column.
pub fn class_auc(y: &[usize], s: MatRef<'_, f64>) -> f64 {
    if s.ncols() == 2 {
        let yb: Vec<bool> = y.iter().map(|&c| c == 0).collect();
        return auc(&yb, &decision(s));
    }
    let k = s.ncols();
    (0..k)
        .map(|c| {
            let yb: Vec<bool> = y.iter().map(|&t| t == c).collect();
            let col: Vec<f64> = (0..s.nrows()).map(|i| s[(i, c)]).collect();
            auc(&yb, &col)
        })
        .sum::<f64>()
        / k as f64
}

/// The ROC curve: `(false positive rate, true positive rate)` from `(0, 0)` to `(1, 1)`, one
/// point per distinct score threshold, highest first.
pub fn roc(y: &[bool], s: &[f64]) -> Vec<(f64, f64)> {
    let mut idx: Vec<usize> = (0..y.len()).collect();
    idx.sort_by(|&a, &b| s[b].total_cmp(&s[a]));
    let np = y.iter().filter(|&&b| b).count().max(1) as f64;
    let nn = (y.len() - y.iter().filter(|&&b| b).count()).max(1) as f64;
    let (mut tp, mut fp) = (0.0, 0.0);
    let mut out = vec![(0.0, 0.0)];
    for (k, &i) in idx.iter().enumerate() {
        if y[i] {
            tp += 1.0;
        } else {
            fp += 1.0;
        }
        if idx.get(k + 1).is_none_or(|&j| s[j] != s[i]) {
            out.push((fp / nn, tp / np));
        }
    }
    out
}

/// One repetition of k-fold CV.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Repeat {
    /// Two classes: the confusion matrix pooled over the folds (`null` with more classes).
    pub confusion: Option<Confusion>,
    /// The confusion matrix pooled over the folds, `matrix[true class][predicted class]`.
    pub matrix: Vec<Vec<usize>>,
    /// Its rates.
    pub metrics: Metrics,
    /// Two classes: the out-of-fold decision value of every sample (`>= 0` positive);
    /// empty with more classes.
    pub scores: Vec<f64>,
    /// More than two classes: the out-of-fold class scores, `n by classes` row-major.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub class_scores: Vec<f64>,
    /// The classifier each fold used (the tuned one when tuning).
    pub chosen: Vec<String>,
}

/// Repeated k-fold CV of one estimator.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CvReport {
    /// The estimator, described.
    pub recipe: String,
    /// Samples.
    pub n: usize,
    /// Samples of class 0 (the positive class with two classes).
    pub positives: usize,
    /// Classes.
    pub classes: usize,
    /// Every repetition.
    pub repeats: Vec<Repeat>,
    /// Mean over repetitions.
    pub mean: Metrics,
    /// Sample standard deviation over repetitions (0 for one).
    pub std: Metrics,
    /// Two classes: the confusion matrices of all repetitions summed (`null` otherwise).
    pub pooled: Option<Confusion>,
    /// The confusion matrices of all repetitions summed, `[true class][predicted class]`.
    pub pooled_matrix: Vec<Vec<usize>>,
}

/// A fold's test rows, their class scores (`test rows by classes`) and the classifier used.
type FoldResult = Result<(Vec<usize>, Mat<f64>, String), LearnError>;

/// Repeated (stratified) k-fold CV of `estimator` on the rows of `x` (`n by p`) with binary
/// labels `y` (`true` positive): [`cross_validate_classes`] with `true` as class 0.
///
/// # Errors
/// As [`cross_validate_classes`].
pub fn cross_validate(
    x: MatRef<'_, f64>,
    y: &[bool],
    estimator: &dyn Estimator,
    cv: &CvParams,
) -> Result<CvReport, LearnError> {
    cross_validate_classes(x, &classes_of(y), 2, estimator, cv, &|_, _| {})
}

/// Repeated (stratified) k-fold CV of `estimator` on the rows of `x` (`n by p`) with classes
/// `y` (`0..classes`): each fold's estimator fitted on the other folds only, with the seed
/// `(cv.seed + r)·31 + f` for fold `f` of repetition `r`, whose folds come from
/// [`stratified_folds_classes`] with the seed `cv.seed + r`. Folds run in parallel, results in
/// fold order (deterministic for a seed). `progress(done, total)` after each fold.
///
/// # Errors
/// [`LearnError::Parameter`] for a class with fewer than 2 samples or bad settings; the
/// estimator's errors.
pub fn cross_validate_classes(
    x: MatRef<'_, f64>,
    y: &[usize],
    classes: usize,
    estimator: &dyn Estimator,
    cv: &CvParams,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<CvReport, LearnError> {
    let n = y.len();
    if x.nrows() != n {
        return Err(LearnError::Parameter(format!(
            "{} feature rows but {n} labels",
            x.nrows()
        )));
    }
    if classes < 2 || y.iter().any(|&c| c >= classes) {
        return Err(LearnError::Parameter(format!(
            "labels must be classes 0..{classes} of at least two classes"
        )));
    }
    let counts: Vec<usize> = (0..classes)
        .map(|c| y.iter().filter(|&&t| t == c).count())
        .collect();
    if counts.iter().any(|&c| c < 2) {
        return Err(LearnError::Parameter(if classes == 2 {
            format!(
                "cross-validation needs at least 2 samples of each class ({} positive, {} negative)",
                counts[0], counts[1]
            )
        } else {
            format!("cross-validation needs at least 2 samples of each class (counts {counts:?})")
        }));
    }
    if cv.repeats == 0 {
        return Err(LearnError::Parameter(
            "cross-validation needs at least 1 repetition".into(),
        ));
    }
    if cv.validation_folds > 0 && cv.validation_folds + 2 > cv.folds {
        return Err(LearnError::Parameter(format!(
            "{} validation folds of {} leave no training fold",
            cv.validation_folds, cv.folds
        )));
    }
    let total = cv.repeats * cv.folds;
    let done = AtomicUsize::new(0);
    let mut repeats = Vec::with_capacity(cv.repeats);
    for r in 0..cv.repeats {
        let seed = cv.seed.wrapping_add(r as u64);
        let folds = stratified_folds_classes(y, cv.folds, cv.stratified, seed)?;
        let per_fold: Vec<FoldResult> = (0..cv.folds)
            .into_par_iter()
            .map(|f| {
                let (tr, va, te) = split_validated(&folds, f, cv.folds, cv.validation_folds);
                if te.is_empty() {
                    return Ok((te, Mat::zeros(0, classes), String::new()));
                }
                let fold_seed = seed.wrapping_mul(31).wrapping_add(f as u64);
                let fit = if cv.validation_folds == 0 {
                    estimator.fit(rows(x, &tr).as_ref(), &pick(y, &tr), classes, fold_seed)?
                } else {
                    estimator.fit_validated(
                        rows(x, &tr).as_ref(),
                        &pick(y, &tr),
                        classes,
                        fold_seed,
                        rows(x, &va).as_ref(),
                        &pick(y, &va),
                    )?
                };
                let s = fit.scores(rows(x, &te).as_ref())?;
                if s.nrows() != te.len() || s.ncols() != classes {
                    return Err(LearnError::Parameter(format!(
                        "{} gave {} by {} scores for {} rows of {classes} classes",
                        estimator.describe(),
                        s.nrows(),
                        s.ncols(),
                        te.len()
                    )));
                }
                progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
                Ok((te, s, fit.describe()))
            })
            .collect();
        let mut all = Mat::<f64>::from_fn(n, classes, |_, _| f64::NAN);
        let mut chosen = Vec::with_capacity(cv.folds);
        for res in per_fold {
            let (te, s, c) = res?;
            for (k, i) in te.into_iter().enumerate() {
                for j in 0..classes {
                    all[(i, j)] = s[(k, j)];
                }
            }
            chosen.push(c);
        }
        let mut matrix = vec![vec![0usize; classes]; classes];
        for (i, p) in predicted(all.as_ref()).into_iter().enumerate() {
            matrix[y[i]][p] += 1;
        }
        let metrics = Metrics::of_matrix(&matrix, class_auc(y, all.as_ref()));
        let (scores, class_scores) = if classes == 2 {
            (decision(all.as_ref()), Vec::new())
        } else {
            (
                Vec::new(),
                (0..n)
                    .flat_map(|i| (0..classes).map(move |j| (i, j)))
                    .map(|(i, j)| all[(i, j)])
                    .collect(),
            )
        };
        repeats.push(Repeat {
            confusion: Confusion::of_matrix(&matrix),
            matrix,
            metrics,
            scores,
            class_scores,
            chosen,
        });
    }
    let (mean, std) = Metrics::mean_std(
        &repeats
            .iter()
            .map(|r| r.metrics.clone())
            .collect::<Vec<_>>(),
    );
    let mut pooled_matrix = vec![vec![0usize; classes]; classes];
    for r in &repeats {
        for (a, row) in r.matrix.iter().enumerate() {
            for (b, v) in row.iter().enumerate() {
                pooled_matrix[a][b] += v;
            }
        }
    }
    Ok(CvReport {
        recipe: estimator.describe(),
        n,
        positives: counts[0],
        classes,
        mean,
        std,
        repeats,
        pooled: Confusion::of_matrix(&pooled_matrix),
        pooled_matrix,
    })
}

/// One binary problem of [`one_vs_one`].
#[derive(Clone, Debug, serde::Serialize)]
pub struct PairReport {
    /// The positive class `p` (the smaller index).
    pub positive: usize,
    /// The negative class `q > p`.
    pub negative: usize,
    /// Its cross-validation.
    pub report: CvReport,
}

/// All `C(K, 2)` one-vs-one problems over the classes `0..K` of `labels` (docs/math.md §11.1,
/// the pose problems): for each pair `p < q`, the samples of those two classes with `p`
/// positive, cross-validated as [`cross_validate`]. Returns the pairs in order `(0,1), (0,2),
/// …` and their mean metrics.
///
/// # Errors
/// As [`cross_validate`], for any pair.
pub fn one_vs_one(
    x: MatRef<'_, f64>,
    labels: &[usize],
    estimator: &dyn Estimator,
    cv: &CvParams,
) -> Result<(Vec<PairReport>, Metrics), LearnError> {
    let k = labels.iter().copied().max().map_or(0, |m| m + 1);
    let mut out = Vec::new();
    for p in 0..k {
        for q in p + 1..k {
            let idx: Vec<usize> = (0..labels.len())
                .filter(|&i| labels[i] == p || labels[i] == q)
                .collect();
            let y: Vec<bool> = idx.iter().map(|&i| labels[i] == p).collect();
            let report = cross_validate(rows(x, &idx).as_ref(), &y, estimator, cv)?;
            out.push(PairReport {
                positive: p,
                negative: q,
                report,
            });
        }
    }
    let m = out.len().max(1) as f64;
    let mean = Metrics {
        acc: out.iter().map(|r| r.report.mean.acc).sum::<f64>() / m,
        sen: out.iter().map(|r| r.report.mean.sen).sum::<f64>() / m,
        spe: out.iter().map(|r| r.report.mean.spe).sum::<f64>() / m,
        auc: out.iter().map(|r| r.report.mean.auc).sum::<f64>() / m,
        recall: (0..2)
            .map(|c| out.iter().map(|r| r.report.mean.recall[c]).sum::<f64>() / m)
            .collect(),
    };
    Ok((out, mean))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn covariates_are_regressed_out_with_the_training_rows_coefficients() {
        // Features: 2 + 3 age − sex (exact) and a column with no covariate part; covariates
        // age and a one-hot sex, the second collinear with the intercept on a subset.
        let age = [60.0, 65.0, 70.0, 75.0, 80.0, 62.0, 71.0];
        let sex = [0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
        let x = Mat::<f64>::from_fn(7, 4, |i, j| match j {
            0 => 2.0 + 3.0 * age[i] - sex[i],
            1 => (i as f64).powi(2),
            2 => age[i],
            _ => sex[i],
        });
        let train = x.subrows(0, 5);
        let r = Residualize::fit(train, 2).unwrap();
        let out = r.apply(x.as_ref()).unwrap();
        assert_eq!(out.ncols(), 2);
        for i in 0..7 {
            // Test rows 5 and 6 too: the training fit applied to them.
            assert!(out[(i, 0)].abs() < 1e-9, "row {i}: {}", out[(i, 0)]);
        }
        // The second column's residuals are orthogonal to [1, age, sex] on the training rows.
        for k in 0..3 {
            let dot: f64 = (0..5).map(|i| out[(i, 1)] * [1.0, age[i], sex[i]][k]).sum();
            assert!(dot.abs() < 1e-8, "{k}: {dot}");
        }
        // A covariate constant on the training rows (all one sex) is harmless.
        let same = Mat::<f64>::from_fn(3, 3, |i, j| match j {
            0 => age[i],
            1 => age[i],
            _ => 1.0,
        });
        let r = Residualize::fit(same.as_ref(), 2).unwrap();
        let out = r.apply(same.as_ref()).unwrap();
        assert!((0..3).all(|i| out[(i, 0)].abs() < 1e-9));
        assert!(Residualize::fit(x.as_ref(), 4).is_err());
    }

    #[test]
    fn folds_are_stratified_balanced_and_seeded() {
        let y: Vec<bool> = (0..23).map(|i| i < 9).collect();
        let f = stratified_folds(&y, 5, true, 3).unwrap();
        for k in 0..5 {
            let size = f.iter().filter(|&&g| g == k).count();
            let pos = (0..23).filter(|&i| f[i] == k && y[i]).count();
            assert!((4..=5).contains(&size), "fold {k} has {size}");
            assert!((1..=2).contains(&pos), "fold {k} has {pos} positives");
        }
        assert_eq!(f, stratified_folds(&y, 5, true, 3).unwrap());
        assert_ne!(f, stratified_folds(&y, 5, true, 4).unwrap());
        assert!(stratified_folds(&y, 1, true, 0).is_err());
    }

    #[test]
    fn auc_is_the_mann_whitney_probability() {
        // Positives 3, 1; negatives 2, 0, 1: pairs (3>2,3>0,3>1) + (1>0, 1=1 half) = 4.5 of 6.
        let y = [true, true, false, false, false];
        let s = [3.0, 1.0, 2.0, 0.0, 1.0];
        assert!((auc(&y, &s) - 4.5 / 6.0).abs() < 1e-15);
        // The trapezoid area under the ROC curve agrees.
        let r = roc(&y, &s);
        let area: f64 = r
            .windows(2)
            .map(|w| (w[1].0 - w[0].0) * (w[1].1 + w[0].1) / 2.0)
            .sum();
        assert!((area - 4.5 / 6.0).abs() < 1e-15);
        assert_eq!(*r.last().unwrap(), (1.0, 1.0));
    }

    #[test]
    fn tuning_copes_with_a_class_too_small_for_the_inner_folds() {
        // 2 positives, 2 outer folds: each training set holds one positive, so one inner
        // fold's training part has none.
        let y: Vec<bool> = (0..12).map(|i| i < 2).collect();
        let x = Mat::from_fn(12, 2, |i, j| {
            if y[i] && j == 0 {
                3.0
            } else {
                (i * 7 % 5) as f64 * 0.1
            }
        });
        let recipe = Recipe {
            tune: Some(Tune::default()),
            ..Recipe::new(Classifier::LINEAR_SVM)
        };
        let cv = CvParams {
            folds: 2,
            repeats: 1,
            ..Default::default()
        };
        let r = cross_validate(x.as_ref(), &y, &recipe, &cv).unwrap();
        assert_eq!(r.repeats[0].chosen.len(), 2);
    }

    #[test]
    fn metrics_follow_the_stated_convention() {
        let c = Confusion {
            tp: 8,
            fn_: 2,
            tn: 6,
            fp: 4,
        };
        let m = Metrics::new(&c, 0.5);
        assert_eq!((m.acc, m.sen, m.spe), (0.7, 0.8, 0.6));
        assert_eq!(m.other_class_positive(), (0.6, 0.8));
    }
}
