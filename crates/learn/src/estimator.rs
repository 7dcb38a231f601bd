//! One interface for every classifier (docs/math.md §11.1), after linfa's `Fit`/`Predict`:
//! an [`Estimator`] is the settings of a method, fitted on rows and class labels into a
//! [`Predictor`], which scores new rows. [`crate::cross_validate`] and
//! [`crate::one_vs_one`] take any estimator: the recipes of this crate (SVM, AdaBoost and
//! their preprocessing, [`crate::Recipe`]) and the Gaussian-process classifiers of
//! `spdeshape-gp` (deep GPs, NN + GP) alike.
//!
//! Conventions: rows are samples (`n by p`); labels are class indices `0..classes`. With two
//! classes, **class 0 is the positive class** (the first group of a pair, `true` in the
//! `bool` APIs). Scores are `n by classes`, larger meaning more of that class; the predicted
//! class is the first of the largest scores of a row, so with two classes the decision value
//! `d = s₀ − s₁` predicts the positive class when `d >= 0`.
use std::fmt::Debug;

use faer::{Mat, MatRef};

use crate::LearnError;

/// A classification method with its settings, not yet fitted.
pub trait Estimator: Debug + Send + Sync {
    /// One line for reports, e.g. `standardize + svm(linear, C=1)`.
    fn describe(&self) -> String;

    /// Fits on the rows of `x` (`n by p`) with classes `y` (length `n`, values
    /// `0..classes`). `seed` fixes every random choice of the fit.
    ///
    /// # Errors
    /// [`LearnError::Parameter`] for a class count the method does not handle or data of the
    /// wrong shape; the method's own failures.
    fn fit(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
    ) -> Result<Box<dyn Predictor>, LearnError>;

    /// [`Estimator::fit`] with validation rows `vx` (`m by p`) and their classes `vy`, held
    /// out of training, for an estimator that stops its training early on them (the deep
    /// GPs, docs/shapes.md "The split protocol"). The default ignores them: a method
    /// without iterative training fits on the training rows alone, so that every method of
    /// one protocol sees the same training rows.
    ///
    /// # Errors
    /// As [`Estimator::fit`].
    fn fit_validated(
        &self,
        x: MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        seed: u64,
        vx: MatRef<'_, f64>,
        vy: &[usize],
    ) -> Result<Box<dyn Predictor>, LearnError> {
        let _ = (vx, vy);
        self.fit(x, y, classes, seed)
    }
}

/// A fitted estimator.
pub trait Predictor: Debug {
    /// Class scores of the rows of `x` (`n by classes`; larger is more of that class).
    ///
    /// # Errors
    /// [`LearnError::Parameter`] when `x` has another column count than the training rows.
    fn scores(&self, x: MatRef<'_, f64>) -> Result<Mat<f64>, LearnError>;

    /// The settings it was fitted with (e.g. hyperparameters chosen by tuning), for reports.
    fn describe(&self) -> String;
}

/// The predicted class of each row of `scores` (`n by classes`): the first of the largest
/// (with two classes: class 0 when `s₀ − s₁ >= 0`).
pub fn predicted(scores: MatRef<'_, f64>) -> Vec<usize> {
    if scores.ncols() == 2 {
        // `d >= 0`, exactly the binary rule (a NaN decision predicts the negative class).
        return decision(scores)
            .into_iter()
            .map(|d| usize::from(!(d >= 0.0)))
            .collect();
    }
    (0..scores.nrows())
        .map(|i| {
            let mut best = 0;
            for c in 1..scores.ncols() {
                if scores[(i, c)] > scores[(i, best)] {
                    best = c;
                }
            }
            best
        })
        .collect()
}

/// The binary decision value of each row of `scores` (`n by 2`): `s₀ − s₁`, `>= 0` for the
/// positive class 0.
pub fn decision(scores: MatRef<'_, f64>) -> Vec<f64> {
    (0..scores.nrows())
        .map(|i| scores[(i, 0)] - scores[(i, 1)])
        .collect()
}

/// Binary scores `s` (`>= 0` positive) as the `n by 2` class scores `[s, 0]`, whose decision
/// value is `s` itself.
pub fn binary_scores(s: &[f64]) -> Mat<f64> {
    Mat::from_fn(s.len(), 2, |i, j| if j == 0 { s[i] } else { 0.0 })
}

/// Class indices from binary labels: `true` (positive) is class 0.
pub fn classes_of(y: &[bool]) -> Vec<usize> {
    y.iter().map(|&t| usize::from(!t)).collect()
}
