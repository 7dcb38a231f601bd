//! Cross-validation: known answers (separable classes, no signal), no leakage, the
//! one-vs-one problems, determinism.
use faer::Mat;
use spdeshape_learn::{
    cross_validate, one_vs_one, Classifier, CvParams, GroupedParams, Recipe, SvmKernel, Tune,
};
use spdeshape_testkit::Rng;

/// `n` samples, `p` features, uniform noise in [−1, 1]; the first `informative` features of
/// the positives shifted by `shift`.
fn data(n: usize, p: usize, informative: usize, shift: f64, seed: u64) -> (Mat<f64>, Vec<bool>) {
    let mut r = spdeshape_testkit::rng(seed);
    let y: Vec<bool> = (0..n).map(|i| i % 3 == 0).collect();
    let x = Mat::from_fn(n, p, |i, j| {
        let v: f64 = r.random_range(-1.0..1.0);
        if y[i] && j < informative {
            v + shift
        } else {
            v
        }
    });
    (x, y)
}

fn quick() -> CvParams {
    CvParams {
        folds: 5,
        repeats: 3,
        ..Default::default()
    }
}

#[test]
fn a_strong_effect_is_found_by_every_classifier() {
    let (x, y) = data(60, 30, 5, 2.5, 1);
    for c in [
        Classifier::LINEAR_SVM,
        Classifier::Svm {
            kernel: SvmKernel::Rbf { gamma: None },
            c: 1.0,
        },
        Classifier::ADABOOST,
    ] {
        let r = cross_validate(x.as_ref(), &y, &Recipe::new(c), &quick()).unwrap();
        assert!(r.mean.acc >= 0.9, "{}: {:?}", c.describe(), r.mean);
        assert!(r.mean.auc >= 0.95, "{}: {:?}", c.describe(), r.mean);
        assert_eq!(r.positives, 20);
        // The pooled matrix counts every sample once per repetition.
        let p = r.pooled.unwrap();
        assert_eq!(p.tp + p.fn_ + p.tn + p.fp, 3 * 60);
        assert_eq!(p.tp + p.fn_, 3 * 20);
    }
}

#[test]
fn no_signal_gives_chance_even_with_every_fitted_step_and_tuning() {
    // Labels carry no information. If scaling, PCA or the hyperparameter search saw the test
    // folds, the best-of-grid accuracy would be biased upwards; fitted inside the training
    // folds, the out-of-fold accuracy of the 1/3 vs 2/3 problem stays at the majority-class
    // rate or below. The bound is 3 binomial standard deviations of one repetition.
    let n = 120;
    let (x, _) = data(n, 20, 0, 0.0, 2);
    let mut r = spdeshape_testkit::rng(3);
    let mut y: Vec<bool> = (0..n).map(|i| i < n / 3).collect();
    for i in (1..n).rev() {
        y.swap(i, r.random_range(0..=i));
    }
    let recipe = Recipe {
        standardize: true,
        pca: Some(5),
        tune: Some(Tune::default()),
        ..Recipe::new(Classifier::LINEAR_SVM)
    };
    let cv = CvParams {
        repeats: 2,
        ..quick()
    };
    let rep = cross_validate(x.as_ref(), &y, &recipe, &cv).unwrap();
    let bound = 3.0 * (0.25f64 / n as f64).sqrt();
    // AUC is the threshold-free view: 0.5 for no signal.
    assert!((rep.mean.auc - 0.5).abs() < bound, "{:?}", rep.mean);
    assert!(rep.mean.acc < 2.0 / 3.0 + bound, "{:?}", rep.mean);
    // The folds' chosen C values are recorded.
    assert!(rep.repeats[0]
        .chosen
        .iter()
        .all(|c| c.starts_with("svm(linear")));
}

#[test]
fn the_grouped_thfs_separates_decay_rates_with_the_dictionary_learned_per_fold() {
    // tHFS-like curves: e^{−a t} with a subject-specific rate, larger for the positives.
    let mut r = spdeshape_testkit::rng(4);
    let y: Vec<bool> = (0..40).map(|i| i % 2 == 0).collect();
    let x = Mat::from_fn(40, 50, |i, j| {
        let a = if y[i] { 3.0 } else { 1.0 };
        (-a * (j % 25) as f64 / 25.0).exp() * if j < 25 { 1.0 } else { 0.5 }
            + 0.01 * r.random_range(-1.0..1.0)
    });
    let recipe = Recipe {
        grouped: Some(GroupedParams::default()),
        ..Recipe::new(Classifier::ADABOOST)
    };
    let rep = cross_validate(
        x.as_ref(),
        &y,
        &recipe,
        &CvParams {
            folds: 5,
            repeats: 1,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(rep.mean.acc >= 0.9, "{:?}", rep.mean);
    assert!(rep.recipe.starts_with("grouped-thfs"));
}

#[test]
fn results_are_a_function_of_the_seed() {
    let (x, y) = data(40, 10, 2, 0.7, 5);
    let recipe = Recipe::new(Classifier::LINEAR_SVM);
    let a = cross_validate(x.as_ref(), &y, &recipe, &quick()).unwrap();
    let b = cross_validate(x.as_ref(), &y, &recipe, &quick()).unwrap();
    assert_eq!(a.repeats[0].scores, b.repeats[0].scores);
    assert_eq!(a.pooled, b.pooled);
    assert_eq!(a.pooled_matrix, b.pooled_matrix);
    let c = cross_validate(x.as_ref(), &y, &recipe, &CvParams { seed: 9, ..quick() }).unwrap();
    assert_ne!(a.repeats[0].scores, c.repeats[0].scores);
    // Repetitions use different folds: their scores differ.
    assert_ne!(a.repeats[0].scores, a.repeats[1].scores);
}

#[test]
fn one_vs_one_covers_every_pair_with_the_smaller_class_positive() {
    // Three classes, each shifted along its own feature.
    let mut r = spdeshape_testkit::rng(6);
    let labels: Vec<usize> = (0..45).map(|i| i % 3).collect();
    let x = Mat::from_fn(45, 6, |i, j| {
        r.random_range(-1.0..1.0) + if j == labels[i] { 3.0 } else { 0.0 }
    });
    let (pairs, mean) = one_vs_one(
        x.as_ref(),
        &labels,
        &Recipe::new(Classifier::LINEAR_SVM),
        &quick(),
    )
    .unwrap();
    let got: Vec<(usize, usize)> = pairs.iter().map(|p| (p.positive, p.negative)).collect();
    assert_eq!(got, [(0, 1), (0, 2), (1, 2)]);
    assert!(pairs
        .iter()
        .all(|p| p.report.n == 30 && p.report.positives == 15));
    assert!(mean.acc > 0.9, "{mean:?}");
}

#[test]
fn too_few_samples_of_a_class_is_a_clear_error() {
    let (x, mut y) = data(10, 3, 0, 0.0, 7);
    y.iter_mut().enumerate().for_each(|(i, v)| *v = i == 0);
    let e = cross_validate(
        x.as_ref(),
        &y,
        &Recipe::new(Classifier::LINEAR_SVM),
        &quick(),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("at least 2 samples of each class"),
        "{e}"
    );
}

/// A nearest-centroid classifier of any class count: an estimator from outside the crate.
#[derive(Debug)]
struct Centroids;

#[derive(Debug)]
struct FittedCentroids(Vec<Vec<f64>>);

impl spdeshape_learn::Estimator for Centroids {
    fn describe(&self) -> String {
        "nearest centroid".into()
    }
    fn fit(
        &self,
        x: faer::MatRef<'_, f64>,
        y: &[usize],
        classes: usize,
        _seed: u64,
    ) -> Result<Box<dyn spdeshape_learn::Predictor>, spdeshape_learn::LearnError> {
        let c = (0..classes)
            .map(|k| {
                let idx: Vec<usize> = (0..y.len()).filter(|&i| y[i] == k).collect();
                (0..x.ncols())
                    .map(|j| idx.iter().map(|&i| x[(i, j)]).sum::<f64>() / idx.len() as f64)
                    .collect()
            })
            .collect();
        Ok(Box::new(FittedCentroids(c)))
    }
}

impl spdeshape_learn::Predictor for FittedCentroids {
    fn scores(&self, x: faer::MatRef<'_, f64>) -> Result<Mat<f64>, spdeshape_learn::LearnError> {
        Ok(Mat::from_fn(x.nrows(), self.0.len(), |i, k| {
            -(0..x.ncols())
                .map(|j| (x[(i, j)] - self.0[k][j]).powi(2))
                .sum::<f64>()
        }))
    }
    fn describe(&self) -> String {
        "nearest centroid".into()
    }
}

#[test]
fn any_estimator_of_any_class_count_goes_through_the_same_cross_validation() {
    use spdeshape_learn::{cross_validate_classes, Learner};
    use std::sync::Arc;
    // Three classes, each shifted along its own feature, with overlap.
    let mut r = spdeshape_testkit::rng(5);
    let y: Vec<usize> = (0..45).map(|i| i % 3).collect();
    let x = Mat::from_fn(45, 4, |i, j| {
        r.random_range(-1.0..1.0) + if j == y[i] { 1.2 } else { 0.0 }
    });
    let recipe = Recipe {
        standardize: true,
        ..Recipe::new(Learner::Estimator(Arc::new(Centroids)))
    };
    assert_eq!(recipe.describe(), "standardize + nearest centroid");
    let cv = CvParams {
        folds: 5,
        repeats: 2,
        ..Default::default()
    };
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let rep = cross_validate_classes(x.as_ref(), &y, 3, &recipe, &cv, &|_, total| {
        assert_eq!(total, 10);
        calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    })
    .unwrap();
    assert_eq!(calls.into_inner(), 10);
    assert_eq!((rep.classes, rep.pooled, rep.positives), (3, None, 15));
    for rp in &rep.repeats {
        // Accuracy and recalls are the matrix's; the AUC is the mean over classes of the
        // Mann-Whitney probability that a sample of the class outscores one of another on
        // the class's own column, counted pair by pair.
        let m = &rp.matrix;
        assert_eq!(m.iter().flatten().sum::<usize>(), 45);
        let diag: usize = (0..3).map(|k| m[k][k]).sum();
        assert_eq!(rp.metrics.acc, diag as f64 / 45.0);
        for k in 0..3 {
            assert_eq!(rp.metrics.recall[k], m[k][k] as f64 / 15.0);
        }
        assert!(rp.metrics.sen.is_nan() && rp.scores.is_empty());
        let s = |i: usize, k: usize| rp.class_scores[i * 3 + k];
        let mut auc = 0.0;
        for k in 0..3 {
            let (mut wins, mut pairs) = (0.0, 0.0);
            for i in (0..45).filter(|&i| y[i] == k) {
                for j in (0..45).filter(|&j| y[j] != k) {
                    pairs += 1.0;
                    wins += if s(i, k) > s(j, k) {
                        1.0
                    } else if s(i, k) == s(j, k) {
                        0.5
                    } else {
                        0.0
                    };
                }
            }
            auc += wins / pairs / 3.0;
        }
        assert!(
            (rp.metrics.auc - auc).abs() < 1e-12,
            "{} {auc}",
            rp.metrics.auc
        );
        assert!(rp.metrics.acc > 0.6, "{}", rp.metrics.acc);
    }
    // Two classes through the same path: the binary metrics, positive = class 0, and the
    // decision value s₀ − s₁.
    let y2: Vec<bool> = y.iter().map(|&c| c == 0).collect();
    let rep2 = cross_validate(x.as_ref(), &y2, &recipe, &cv).unwrap();
    let p = rep2.pooled.unwrap();
    assert_eq!((p.tp + p.fn_, rep2.positives), (2 * 15, 15));
    assert_eq!(rep2.mean.recall, vec![rep2.mean.sen, rep2.mean.spe]);
    let first = &rep2.repeats[0];
    assert_eq!(
        spdeshape_learn::Confusion::from_scores(&y2, &first.scores),
        first.confusion.unwrap()
    );
    // An SVM separates two classes only, and says so.
    let e = cross_validate_classes(
        x.as_ref(),
        &y,
        3,
        &Recipe::new(Classifier::LINEAR_SVM),
        &cv,
        &|_, _| {},
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("two classes, not 3") && e.contains("one-vs-one"),
        "{e}"
    );
}

/// An estimator that records, per fit, the row ids (column 0) it trained and validated on,
/// and scores every row by nothing (a constant, the positive class).
#[derive(Debug, Default)]
struct Recorder {
    seen: std::sync::Mutex<Vec<(Vec<usize>, Vec<usize>)>>,
}

#[derive(Debug)]
struct Constant;

impl spdeshape_learn::Predictor for Constant {
    fn scores(&self, x: faer::MatRef<'_, f64>) -> Result<Mat<f64>, spdeshape_learn::LearnError> {
        Ok(Mat::from_fn(
            x.nrows(),
            2,
            |_, j| if j == 0 { 1.0 } else { 0.0 },
        ))
    }
    fn describe(&self) -> String {
        "constant".into()
    }
}

impl spdeshape_learn::Estimator for Recorder {
    fn describe(&self) -> String {
        "recorder".into()
    }
    fn fit(
        &self,
        x: faer::MatRef<'_, f64>,
        _y: &[usize],
        _classes: usize,
        _seed: u64,
    ) -> Result<Box<dyn spdeshape_learn::Predictor>, spdeshape_learn::LearnError> {
        let ids = (0..x.nrows()).map(|i| x[(i, 0)] as usize).collect();
        self.seen.lock().unwrap().push((ids, Vec::new()));
        Ok(Box::new(Constant))
    }
    fn fit_validated(
        &self,
        x: faer::MatRef<'_, f64>,
        _y: &[usize],
        _classes: usize,
        _seed: u64,
        vx: faer::MatRef<'_, f64>,
        _vy: &[usize],
    ) -> Result<Box<dyn spdeshape_learn::Predictor>, spdeshape_learn::LearnError> {
        let ids = |m: faer::MatRef<'_, f64>| (0..m.nrows()).map(|i| m[(i, 0)] as usize).collect();
        self.seen.lock().unwrap().push((ids(x), ids(vx)));
        Ok(Box::new(Constant))
    }
}

#[test]
fn the_split_protocol_tests_each_row_once_and_validates_on_held_out_rows() {
    // 40 rows (a quarter positive): 90/5/5 is 20 folds of 2 rows, one validation fold each.
    let n = 40;
    let x = Mat::from_fn(n, 2, |i, j| if j == 0 { i as f64 } else { 0.0 });
    let y: Vec<bool> = (0..n).map(|i| i % 4 == 0).collect();
    let cv = CvParams::split(90, 5, 5, 2, 7).unwrap();
    assert_eq!((cv.folds, cv.validation_folds), (20, 1));
    let rec = Recorder::default();
    let r = cross_validate(x.as_ref(), &y, &rec, &cv).unwrap();
    let seen = rec.seen.into_inner().unwrap();
    assert_eq!(seen.len(), 2 * 20);
    for (train, val) in &seen {
        // 36 train, 2 validate, 2 test: the three disjoint, together every row.
        assert_eq!((train.len(), val.len()), (36, 2));
        let mut all: Vec<usize> = train.iter().chain(val).copied().collect();
        all.sort();
        all.dedup();
        assert_eq!(all.len(), 38);
    }
    // Every row is tested once per repetition: the pooled confusion counts each row twice.
    let p = r.pooled.unwrap();
    assert_eq!(p.tp + p.fn_ + p.tn + p.fp, 2 * n);
    // Each fold's validation rows are the next fold's test rows: over one repetition every
    // row validates exactly once.
    let mut validated = vec![0; n];
    for (_, val) in &seen[..20] {
        for &i in val {
            validated[i] += 1;
        }
    }
    assert!(validated.iter().all(|&c| c == 1), "{validated:?}");
    // Shares that do not make folds are refused with the rule.
    for (a, b, c) in [(90, 5, 6), (85, 12, 3), (80, 12, 8), (100, 0, 0)] {
        let e = CvParams::split(a, b, c, 1, 0).unwrap_err().to_string();
        assert!(e.contains("summing to 100"), "{e}");
    }
    // The text form of the command line and Python.
    let t = CvParams::parse_split(" 80/10/10", 3, 4).unwrap();
    assert_eq!(
        (t.folds, t.validation_folds, t.repeats, t.seed),
        (10, 1, 3, 4)
    );
    for bad in ["90/5", "90/5/5/0", "a/b/c", "", "90/-5/15"] {
        let e = CvParams::parse_split(bad, 1, 0).unwrap_err().to_string();
        assert!(e.contains("three whole percentages"), "{bad}: {e}");
    }
    assert!(CvParams::parse_split("90/5/6", 1, 0)
        .unwrap_err()
        .to_string()
        .contains("summing to 100"));
    // k-fold CV is the split without validation folds.
    let rec = Recorder::default();
    cross_validate(
        x.as_ref(),
        &y,
        &rec,
        &CvParams {
            folds: 5,
            repeats: 1,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(rec
        .seen
        .into_inner()
        .unwrap()
        .iter()
        .all(|(t, v)| t.len() == 32 && v.is_empty()));
}
