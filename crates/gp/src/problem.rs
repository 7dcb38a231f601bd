//! A GP problem from a feature table and its labels: the task, the model family, the model
//! and training settings, checked against the table's shape (`spdeshape gp train|cv`).
use crate::{
    parse_layers, GpError, LayerSpec, ModelSpec, NetworkKind, NetworkSpec, Task, TrainOptions,
};

/// What the labels are.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TaskKind {
    /// Class names (any text), softmax likelihood.
    #[default]
    Classify,
    /// Real numbers, Gaussian likelihood.
    Regress,
}

spdeshape_names::named!(TaskKind, "task" {
    TaskKind::Classify => "classify": "Class names (any text), softmax likelihood",
    TaskKind::Regress => "regress": "Real numbers, Gaussian likelihood",
});

/// The model family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ModelKind {
    /// A deep GP of the given layers (one layer: the sparse variational GP).
    #[default]
    Dgp,
    /// NN + GP: rows are point clouds (x, y, z of each point in turn), a point network
    /// (shared perceptron `3 → hidden → features`, max pooling) feeds the GP layers, trained
    /// jointly. Classification only.
    NnGp,
}

spdeshape_names::named!(ModelKind, "model" {
    ModelKind::Dgp => "dgp": "A deep GP of `--layers` (one layer: the sparse variational GP)",
    ModelKind::NnGp => "nn-gp": "NN + GP: rows are point clouds (x, y, z of each point in turn, as `simulate shapes --points` writes), a point network (`--network`: PointNet's shared perceptron and maximum, or PointNet++) feeds the GP layers of `--layers`, trained jointly. Classification only",
});

/// Everything but the data: what [`ProblemSettings::problem`] checks and assembles.
#[derive(Clone, Debug, PartialEq)]
pub struct ProblemSettings {
    /// Classification or regression.
    pub task: TaskKind,
    /// Deep GP or NN + GP.
    pub model: ModelKind,
    /// Layers from input to output ([`parse_layers`]).
    pub layers: Vec<LayerSpec>,
    /// Inducing points per layer.
    pub inducing: usize,
    /// Training options; their seed also seeds k-means and the model's draws.
    pub training: TrainOptions,
    /// Monte-Carlo draws of the softmax likelihood per sample in training.
    pub likelihood_samples: usize,
    /// Initial noise variance (regression).
    pub noise: f64,
    /// NN + GP: the point network (PointNet's core by default, or PointNet++).
    pub network: NetworkKind,
    /// NN + GP: width of the point network's first layer.
    pub hidden: usize,
    /// NN + GP: features the point network gives the GP layers.
    pub net_features: usize,
}

impl Default for ProblemSettings {
    fn default() -> Self {
        ProblemSettings {
            task: TaskKind::Classify,
            model: ModelKind::Dgp,
            layers: parse_layers("gac").expect("a valid layer list"),
            inducing: 50,
            training: TrainOptions::default(),
            likelihood_samples: 10,
            noise: 0.01,
            network: NetworkKind::default(),
            hidden: 32,
            net_features: 16,
        }
    }
}

/// A checked problem: the model to build, the network for NN + GP, the training options,
/// and the targets (class names and each row's class, or the real values).
#[derive(Clone, Debug)]
pub struct Problem {
    /// The GP layers, the task and the seed.
    pub spec: ModelSpec,
    /// The point network (NN + GP only).
    pub network: Option<NetworkSpec>,
    /// Training options.
    pub training: TrainOptions,
    /// Class names, sorted ([`crate::class_indices`]); empty for regression.
    pub names: Vec<String>,
    /// Each row's class (classification).
    pub classes: Vec<usize>,
    /// Each row's value (regression).
    pub values: Vec<f64>,
}

impl ProblemSettings {
    /// The problem of a table of `n` rows of `d` features with one label per row
    /// (`(line, text)`, as `spdeshape_io::read_labels` gives them). `labels_file` and
    /// `features_file` name the inputs in errors.
    ///
    /// # Errors
    /// [`GpError::Parameter`] when the label count differs from `n`, a classification has
    /// fewer than two classes, a regression label is not a finite number (with its line),
    /// NN + GP is asked to regress, or rows are not clouds of x, y, z.
    pub fn problem(
        &self,
        labels: &[(usize, String)],
        n: usize,
        d: usize,
        labels_file: &str,
        features_file: &str,
    ) -> Result<Problem, GpError> {
        let bad = |m: String| Err(GpError::Parameter(m));
        if labels.len() != n {
            return bad(format!(
                "{labels_file} has {} labels but {features_file} has {n} rows; give one label per row",
                labels.len()
            ));
        }
        if self.model == ModelKind::NnGp && self.task == TaskKind::Regress {
            return bad("--model nn-gp classifies clouds; use --task classify".into());
        }
        let (task, names, classes, values) = match self.task {
            TaskKind::Classify => {
                let texts: Vec<String> = labels.iter().map(|l| l.1.clone()).collect();
                let (names, y) = crate::class_indices(&texts);
                if names.len() < 2 {
                    return bad(format!(
                        "{labels_file}: classification needs at least two classes"
                    ));
                }
                let task = Task::Classification {
                    classes: names.len(),
                    likelihood_samples: self.likelihood_samples,
                };
                (task, names, y, Vec::new())
            }
            TaskKind::Regress => {
                let mut v = Vec::with_capacity(n);
                for (line, l) in labels {
                    match l.parse::<f64>().ok().filter(|x| x.is_finite()) {
                        Some(x) => v.push(x),
                        None => {
                            return bad(format!(
                                "{labels_file} line {line}: `{l}` is not a finite number"
                            ))
                        }
                    }
                }
                let task = Task::Regression {
                    outputs: 1,
                    noise: self.noise,
                };
                (task, Vec::new(), Vec::new(), v)
            }
        };
        let network = match self.model {
            ModelKind::Dgp => None,
            ModelKind::NnGp => {
                if d % 3 != 0 {
                    return bad(format!(
                        "{features_file}: rows of {d} values are not point clouds (x, y, z of each point: a multiple of 3), as --model nn-gp needs"
                    ));
                }
                if self.hidden == 0 || self.net_features == 0 {
                    return bad("--hidden and --net-features must be positive".into());
                }
                Some(NetworkSpec {
                    kind: self.network,
                    points: d / 3,
                    hidden: self.hidden,
                    features: self.net_features,
                })
            }
        };
        Ok(Problem {
            network,
            spec: ModelSpec {
                layers: self.layers.clone(),
                inducing: self.inducing,
                task,
                seed: self.training.seed,
            },
            training: self.training.clone(),
            names,
            classes,
            values,
        })
    }
}

/// `EPOCH:LR`, the learning rate from that epoch on (e.g. `200:1e-4`).
///
/// # Errors
/// [`GpError::Parameter`] naming the part that is not a number.
pub fn parse_lr_drop(s: &str) -> Result<(usize, f64), GpError> {
    let bad = |m: &str| GpError::Parameter(format!("--lr-drop {s}: {m}"));
    let (e, l) = s
        .split_once(':')
        .ok_or_else(|| bad("takes EPOCH:LR, e.g. 200:1e-4"))?;
    Ok((
        e.trim()
            .parse()
            .map_err(|_| bad("the epoch is not a whole number"))?,
        l.trim()
            .parse()
            .map_err(|_| bad("the learning rate is not a number"))?,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(texts: &[&str]) -> Vec<(usize, String)> {
        texts
            .iter()
            .enumerate()
            .map(|(i, t)| (i + 1, t.to_string()))
            .collect()
    }

    #[test]
    fn classes_are_sorted_and_checked_against_the_rows() {
        let s = ProblemSettings::default();
        let p = s
            .problem(&labels(&["b", "a", "b"]), 3, 2, "l", "f")
            .unwrap();
        assert_eq!(p.names, ["a", "b"]);
        assert_eq!(p.classes, [1, 0, 1]);
        assert!(s.problem(&labels(&["a", "b"]), 3, 2, "l", "f").is_err());
        assert!(s.problem(&labels(&["a", "a"]), 2, 2, "l", "f").is_err());
    }

    #[test]
    fn regression_labels_must_be_finite_numbers_and_clouds_multiples_of_three() {
        let s = ProblemSettings {
            task: TaskKind::Regress,
            ..Default::default()
        };
        let p = s.problem(&labels(&["1.5", "2"]), 2, 1, "l", "f").unwrap();
        assert_eq!(p.values, [1.5, 2.0]);
        let e = s
            .problem(&labels(&["1", "nan"]), 2, 1, "l", "f")
            .unwrap_err();
        assert!(e.to_string().contains("l line 2"), "{e}");
        let nn = ProblemSettings {
            model: ModelKind::NnGp,
            ..Default::default()
        };
        assert!(nn.problem(&labels(&["a", "b"]), 2, 4, "l", "f").is_err());
        let p = nn.problem(&labels(&["a", "b"]), 2, 6, "l", "f").unwrap();
        assert_eq!(p.network.unwrap().points, 2);
        assert_eq!(parse_lr_drop("200:1e-4").unwrap(), (200, 1e-4));
        assert!(parse_lr_drop("200").is_err());
    }
}
