//! NN + GP (docs/math.md §14.8, the thesis's Table 9 pattern): a small permutation-invariant point-set
//! network whose features feed GAC-GP layers, trained jointly on the ELBO (docs/math.md §14.8).
//!
//! The network is PointNet's core (Qi et al. 2017) without its input transforms: a shared
//! two-layer perceptron applied to every point, `h = relu(relu(p W₁ + b₁) W₂ + b₂)`, then the
//! maximum over the points of each shape, so the feature does not depend on the order of the
//! points. Clouds are `P` points in 3-D; each is centred, turned to its principal axes (each
//! signed by its third moment) and scaled to unit RMS radius first, so that rigid motion and
//! scale do not change the input.

use crate::likelihood::normal;
use crate::model::{
    Best, DeepGp, History, ModelSpec, Prediction, Targets, TrainOptions, Validation,
    VALIDATION_SAMPLES,
};
use crate::param::{restore, store, Adam, Named, StoredParam};
use crate::pointnet2::{Groups, PointNet2};
use crate::GpError;
use candle_core::{DType, Device, Tensor, Var};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The point network of NN + GP.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum NetworkKind {
    /// PointNet's core ([`PointNet`]): a shared two-layer perceptron on every point and the
    /// maximum over the points.
    #[default]
    PointNet,
    /// PointNet++ ([`PointNet2`]): two set-abstraction levels (farthest-point sampling, ball
    /// query, a perceptron on local coordinates and a maximum per group) and a global one.
    PointNet2,
}

spdeshape_names::named!(NetworkKind, "network" {
    NetworkKind::PointNet => "pointnet": "PointNet's core: a shared perceptron `3 → --hidden → --net-features` on every point, then the maximum over the points",
    NetworkKind::PointNet2 => "pointnet2": "PointNet++ (single-scale grouping, after Qi et al. 2017b, scaled down): two set-abstraction levels of P/2 and P/8 farthest-point centroids, ball queries of 16 points within 0.4 and 0.8 (units of the cloud's RMS radius), perceptrons [h/2, h] and [h, 2h] on local coordinates with a maximum per group, then a global perceptron [2h, F] (its last layer linear) and the maximum",
});

/// The shape of an NN + GP model's network: its kind, points per cloud and widths.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct NetworkSpec {
    /// PointNet or PointNet++ (model files without it hold a PointNet).
    #[serde(default)]
    pub kind: NetworkKind,
    /// Points per cloud (`P`); a cloud is `3P` values, `x, y, z` of each point in turn.
    pub points: usize,
    /// Width of the perceptron's first layer (PointNet), the base width `h` (PointNet++).
    pub hidden: usize,
    /// Features the GP layers see.
    pub features: usize,
}

/// A network in a model file: its shape and its parameters.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct NetworkFile {
    /// The shape.
    pub spec: NetworkSpec,
    /// PointNet: `w1` (`3 × hidden`), `b1`, `w2` (`hidden × features`), `b2`. PointNet++:
    /// [`PointNet2::shapes`].
    pub params: Vec<StoredParam>,
}

/// Checks that `file` stores each parameter of `shapes` (name and shape) with as many values
/// as its shape holds, before any of it is allocated.
fn check_stored(file: &NetworkFile, shapes: &[(String, Vec<usize>)]) -> Result<(), GpError> {
    let NetworkSpec {
        hidden, features, ..
    } = file.spec;
    for (name, shape) in shapes {
        let Some(p) = file.params.iter().find(|p| &p.name == name) else {
            return Err(GpError::Model(format!("the network has no `{name}`")));
        };
        if &p.shape != shape || p.values.len() != shape.iter().product::<usize>() {
            return Err(GpError::Model(format!(
                "the network's `{name}` has the shape {:?} and {} values, not {shape:?} for {hidden} hidden and {features} features",
                p.shape,
                p.values.len()
            )));
        }
    }
    Ok(())
}

/// A point network of either kind.
pub enum Network {
    /// PointNet's core.
    PointNet(PointNet),
    /// PointNet++.
    PointNet2(PointNet2),
}

impl Network {
    /// The network of `spec` with He-normal weights from `seed`.
    pub fn new(spec: &NetworkSpec, seed: u64, device: &Device) -> Result<Self, GpError> {
        Ok(match spec.kind {
            NetworkKind::PointNet => {
                Network::PointNet(PointNet::new(spec.hidden, spec.features, seed, device)?)
            }
            NetworkKind::PointNet2 => {
                Network::PointNet2(PointNet2::new(spec.hidden, spec.features, seed, device)?)
            }
        })
    }

    /// The network of a model file, each stored parameter's shape checked first.
    pub fn from_file(file: &NetworkFile) -> Result<Self, GpError> {
        match file.spec.kind {
            NetworkKind::PointNet => Ok(Network::PointNet(PointNet::from_file(file)?)),
            NetworkKind::PointNet2 => {
                let NetworkSpec {
                    points,
                    hidden,
                    features,
                    ..
                } = file.spec;
                if points == 0 || hidden == 0 || features == 0 || hidden > 1 << 16 {
                    return Err(GpError::Model(format!(
                        "the network has {points} points, {hidden} hidden and {features} feature widths; all must be positive (hidden at most 65536)"
                    )));
                }
                check_stored(file, &PointNet2::shapes(hidden, features))?;
                let net = PointNet2::new(hidden, features, 0, &Device::Cpu)?;
                let mut vars = Vec::new();
                net.named("", &mut vars);
                restore(&vars, &file.params).map_err(GpError::Model)?;
                Ok(Network::PointNet2(net))
            }
        }
    }

    /// The parameters for a model file.
    pub fn to_file(&self, spec: &NetworkSpec) -> Result<NetworkFile, GpError> {
        match self {
            Network::PointNet(n) => n.to_file(spec.points),
            Network::PointNet2(n) => {
                let mut vars = Vec::new();
                n.named("", &mut vars);
                Ok(NetworkFile {
                    spec: *spec,
                    params: store(&vars)?,
                })
            }
        }
    }

    /// What the forward pass needs besides the points: PointNet++'s groups of each of the
    /// normalized clouds (`n × P × 3`); nothing for PointNet.
    pub fn groups_of(&self, normalized: &[f64], points: usize) -> Vec<Groups> {
        match self {
            Network::PointNet(_) => Vec::new(),
            Network::PointNet2(_) => normalized
                .chunks(3 * points)
                .map(|c| {
                    let x: Vec<[f64; 3]> = c.chunks(3).map(|q| [q[0], q[1], q[2]]).collect();
                    Groups::of(&x)
                })
                .collect(),
        }
    }

    /// Features of `B` normalized clouds (`B × P × 3`, with their [`Network::groups_of`]):
    /// `B × features`.
    pub fn forward(&self, clouds: &Tensor, groups: &[&Groups]) -> Result<Tensor, GpError> {
        match self {
            Network::PointNet(n) => n.forward(clouds),
            Network::PointNet2(n) => n.forward(clouds, groups),
        }
    }

    /// Features of clouds (`n × P × 3` values, normalized here by [`normalize_clouds`]),
    /// `n × features`, row-major.
    pub fn features_of(&self, clouds: &[f64], points: usize) -> Result<Vec<f64>, GpError> {
        let c = normalize_clouds(clouds, points)?;
        let n = c.len() / (3 * points);
        let groups = self.groups_of(&c, points);
        let g: Vec<&Groups> = groups.iter().collect();
        let t = Tensor::from_vec(c, (n, points, 3), &Device::Cpu)?;
        Ok(self.forward(&t, &g)?.flatten_all()?.to_vec1::<f64>()?)
    }
}

impl Named for Network {
    fn named(&self, prefix: &str, out: &mut Vec<(String, Var)>) {
        match self {
            Network::PointNet(n) => n.named(prefix, out),
            Network::PointNet2(n) => n.named(prefix, out),
        }
    }
}

/// The shared perceptron and max pooling.
pub struct PointNet {
    w1: Var,
    b1: Var,
    w2: Var,
    b2: Var,
}

impl PointNet {
    /// Widths `hidden` and `features`; He-normal weights from `seed`, zero biases.
    pub fn new(
        hidden: usize,
        features: usize,
        seed: u64,
        device: &Device,
    ) -> Result<Self, GpError> {
        if hidden == 0 || features == 0 {
            return Err(GpError::Parameter(
                "the point network needs positive widths".into(),
            ));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let w1 = (normal(&[3, hidden], &mut rng, device)? * (2.0f64 / 3.0).sqrt())?;
        let w2 = (normal(&[hidden, features], &mut rng, device)? * (2.0 / hidden as f64).sqrt())?;
        Ok(Self {
            w1: Var::from_tensor(&w1)?,
            b1: Var::zeros(hidden, DType::F64, device)?,
            w2: Var::from_tensor(&w2)?,
            b2: Var::zeros(features, DType::F64, device)?,
        })
    }

    /// The parameters of a network of shape `spec`, checked against it (each stored shape
    /// and value count) before anything is allocated.
    pub fn from_file(file: &NetworkFile) -> Result<Self, GpError> {
        let NetworkSpec {
            points,
            hidden,
            features,
            ..
        } = file.spec;
        if points == 0 || hidden == 0 || features == 0 {
            return Err(GpError::Model(format!(
                "the network has {points} points, {hidden} hidden and {features} feature widths; all must be positive"
            )));
        }
        check_stored(
            file,
            &[
                ("w1".into(), vec![3, hidden]),
                ("b1".into(), vec![hidden]),
                ("w2".into(), vec![hidden, features]),
                ("b2".into(), vec![features]),
            ],
        )?;
        let net = Self::new(hidden, features, 0, &Device::Cpu)?;
        let mut vars = Vec::new();
        net.named("", &mut vars);
        restore(&vars, &file.params).map_err(GpError::Model)?;
        Ok(net)
    }

    /// The parameters for a model file.
    pub fn to_file(&self, points: usize) -> Result<NetworkFile, GpError> {
        let mut vars = Vec::new();
        self.named("", &mut vars);
        let dims = self.w2.as_tensor().dims();
        Ok(NetworkFile {
            spec: NetworkSpec {
                kind: NetworkKind::PointNet,
                points,
                hidden: dims[0],
                features: dims[1],
            },
            params: store(&vars)?,
        })
    }

    /// Features of normalized clouds (`n × P × 3` values, see [`normalize_clouds`]),
    /// `n × features`, row-major.
    pub fn features_of(&self, clouds: &[f64], points: usize) -> Result<Vec<f64>, GpError> {
        let c = normalize_clouds(clouds, points)?;
        let n = c.len() / (3 * points);
        let t = Tensor::from_vec(c, (n, points, 3), self.w1.as_tensor().device())?;
        Ok(self.forward(&t)?.flatten_all()?.to_vec1::<f64>()?)
    }

    /// Features of `B` clouds (`B × P × 3`): `B × features`.
    pub fn forward(&self, clouds: &Tensor) -> Result<Tensor, GpError> {
        let h = clouds
            .broadcast_matmul(self.w1.as_tensor())?
            .broadcast_add(self.b1.as_tensor())?
            .relu()?;
        let h = h
            .broadcast_matmul(self.w2.as_tensor())?
            .broadcast_add(self.b2.as_tensor())?
            .relu()?;
        Ok(h.max(1)?)
    }
}

impl Named for PointNet {
    fn named(&self, prefix: &str, out: &mut Vec<(String, Var)>) {
        for (n, v) in [
            ("w1", &self.w1),
            ("b1", &self.b1),
            ("w2", &self.w2),
            ("b2", &self.b2),
        ] {
            out.push((format!("{prefix}{n}"), v.clone()));
        }
    }
}

/// Centres each of the `n` clouds of `p` points (`n × p × 3`, row-major), expresses it in its
/// principal axes (largest variance first, each axis signed so the third moment is positive)
/// and scales it to unit RMS radius.
pub fn normalize_clouds(clouds: &[f64], p: usize) -> Result<Vec<f64>, GpError> {
    if p == 0 || clouds.len() % (3 * p) != 0 || clouds.is_empty() {
        return Err(GpError::Parameter(format!(
            "{} values are not clouds of {p} points in 3-D",
            clouds.len()
        )));
    }
    let mut out = clouds.to_vec();
    for (s, c) in out.chunks_mut(3 * p).enumerate() {
        if let Some(i) = c.iter().position(|v| !v.is_finite()) {
            return Err(GpError::Parameter(format!(
                "cloud {s}, point {}: coordinate {} is not finite",
                i / 3,
                c[i]
            )));
        }
        let mut m = [0.0; 3];
        for q in c.chunks(3) {
            for k in 0..3 {
                m[k] += q[k] / p as f64;
            }
        }
        let mut r2 = 0.0;
        for q in c.chunks_mut(3) {
            for k in 0..3 {
                q[k] -= m[k];
                r2 += q[k] * q[k] / p as f64;
            }
        }
        let r = r2.sqrt();
        if !(r > 0.0) {
            return Err(GpError::Parameter(format!(
                "cloud {s}: all its points coincide"
            )));
        }
        // Principal axes, largest variance first, each signed so that its third moment is
        // positive: the coordinates then do not depend on the cloud's orientation (for clouds
        // with distinct variances and skewed axes).
        let cov = faer::Mat::<f64>::from_fn(3, 3, |i, j| {
            c.chunks(3).map(|q| q[i] * q[j]).sum::<f64>() / p as f64
        });
        let eig = cov.self_adjoint_eigen(faer::Side::Lower).map_err(|_| {
            GpError::Numerical(format!(
                "cloud {s}: the eigenvalues of its covariance did not converge"
            ))
        })?;
        let u = eig.U();
        let mut axes = [[0.0; 3]; 3];
        for (a, axis) in axes.iter_mut().enumerate() {
            let col = 2 - a; // faer sorts ascending
            let third: f64 = c
                .chunks(3)
                .map(|q| (0..3).map(|k| q[k] * u[(k, col)]).sum::<f64>().powi(3))
                .sum();
            let sign = if third < 0.0 { -1.0 } else { 1.0 };
            for k in 0..3 {
                axis[k] = sign * u[(k, col)];
            }
        }
        for q in c.chunks_mut(3) {
            let x = [q[0], q[1], q[2]];
            for (a, axis) in axes.iter().enumerate() {
                q[a] = (axis[0] * x[0] + axis[1] * x[1] + axis[2] * x[2]) / r;
            }
        }
    }
    Ok(out)
}

/// A point-set network followed by GP layers.
pub struct NnGp {
    net: Network,
    spec: NetworkSpec,
    gp: DeepGp,
    device: Device,
}

impl NnGp {
    /// Builds the network of `net` (seed `spec.seed`) and the GP layers on the initial
    /// features of the `n × net.points × 3` training clouds.
    pub fn build(spec: ModelSpec, clouds: &[f64], net: NetworkSpec) -> Result<Self, GpError> {
        let device = Device::Cpu;
        let c = normalize_clouds(clouds, net.points)?;
        let n = c.len() / (3 * net.points);
        let network = Network::new(&net, spec.seed ^ 0x6e6e, &device)?;
        let groups = network.groups_of(&c, net.points);
        let g: Vec<&Groups> = groups.iter().collect();
        let f = network.forward(&Tensor::from_vec(c, (n, net.points, 3), &device)?, &g)?;
        let fv = f.flatten_all()?.to_vec1::<f64>()?;
        let gp = DeepGp::build(spec, &fv, net.features)?;
        Ok(Self {
            net: network,
            spec: net,
            gp,
            device,
        })
    }

    /// The GP layers.
    pub fn gp(&self) -> &DeepGp {
        &self.gp
    }

    /// The network, its shape and the GP layers.
    pub fn into_parts(self) -> (Network, NetworkSpec, DeepGp) {
        (self.net, self.spec, self.gp)
    }

    fn clouds(&self, clouds: &[f64]) -> Result<(Tensor, Vec<Groups>, usize), GpError> {
        let p = self.spec.points;
        let c = normalize_clouds(clouds, p)?;
        let n = c.len() / (3 * p);
        let groups = self.net.groups_of(&c, p);
        Ok((Tensor::from_vec(c, (n, p, 3), &self.device)?, groups, n))
    }

    /// Trains the network and the GP layers jointly (Adam on the negative ELBO);
    /// `progress(epoch, elbo per row)` after each epoch. Returns the ELBO per row per epoch.
    pub fn train(
        &mut self,
        clouds: &[f64],
        labels: &[usize],
        opts: &TrainOptions,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<Vec<f64>, GpError> {
        Ok(self.train_with(clouds, labels, opts, None, progress)?.elbo)
    }

    /// [`NnGp::train`], stopped early on the validation clouds when given, as
    /// [`DeepGp::train_with`] (the network's parameters kept with the GP's). The history's
    /// `seconds` are empty.
    pub fn train_with(
        &mut self,
        clouds: &[f64],
        labels: &[usize],
        opts: &TrainOptions,
        validation: Option<Validation<'_>>,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<History, GpError> {
        let (ct, groups, n) = self.clouds(clouds)?;
        if labels.len() != n {
            return Err(GpError::Parameter(format!(
                "{} labels for {n} clouds",
                labels.len()
            )));
        }
        let yt = self.gp.targets_tensor(&Targets::Classes(labels), n)?;
        let vars: Vec<Var> = self.gp.named_vars().into_iter().map(|(_, v)| v).collect();
        let mut net = Vec::new();
        self.net.named("", &mut net);
        let net: Vec<Var> = net.into_iter().map(|(_, v)| v).collect();
        let all: Vec<Var> = vars.iter().chain(&net).cloned().collect();
        let mut best = Best::new();
        let mut history = History::default();
        // The GP layers alone first (a quarter of the epochs, the network fixed), then both, the
        // network at a tenth of the learning rate: trained jointly from the start, the
        // network pulls every feature onto the inducing points (where the predictive
        // variance is least) before the GP has learnt anything, and the features collapse.
        let warmup = opts.epochs / 4;
        let mut adam = Adam::new(vars, opts.lr)?;
        let mut adam_net = Adam::new(net, 0.1 * opts.lr)?;
        let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
        let mut order: Vec<u32> = (0..n as u32).collect();
        let mut curve = Vec::new();
        for epoch in 0..opts.epochs {
            if let Some((at, lr)) = opts.lr_drop {
                if epoch >= at {
                    adam.lr = lr;
                    adam_net.lr = 0.1 * lr;
                }
            }
            order.shuffle(&mut rng);
            let (mut total, mut batches) = (0.0, 0);
            for chunk in order.chunks(opts.batch_size.clamp(1, n)) {
                let idx = Tensor::from_slice(chunk, chunk.len(), &self.device)?;
                let g: Vec<&Groups> = match groups.is_empty() {
                    true => Vec::new(),
                    false => chunk.iter().map(|&i| &groups[i as usize]).collect(),
                };
                let f = self.net.forward(&ct.index_select(&idx, 0)?, &g)?;
                let elbo = self.gp.elbo(
                    &f,
                    &yt.index_select(&idx, 0)?,
                    n,
                    opts.samples.max(1),
                    &mut rng,
                )?;
                let v = elbo.to_scalar::<f64>()?;
                if !v.is_finite() {
                    return Err(GpError::Numerical(format!(
                        "the ELBO became {v} in epoch {}; lower the learning rate",
                        epoch + 1
                    )));
                }
                let loss = elbo.neg()?;
                if epoch < warmup {
                    adam.minimize(&loss)?;
                } else {
                    let grads = loss.backward()?;
                    adam.step(&grads)?;
                    adam_net.step(&grads)?;
                }
                total += v / n as f64;
                batches += 1;
            }
            let e = total / batches as f64;
            curve.push(e);
            progress(epoch, e);
            if let Some(v) = validation {
                let score = self.validation_score(v, opts)?;
                history.validation.push(score);
                // Not during the warm-up, whose fixed network is not the model being fitted.
                if best.update(epoch, score, &all, opts.patience)? && epoch >= warmup {
                    break;
                }
            }
        }
        if validation.is_some() && !best.values.is_empty() {
            best.restore(&all)?;
            history.best_epoch = Some(best.epoch);
        }
        history.elbo = curve;
        Ok(history)
    }

    /// The validation score of clouds `v` that [`NnGp::train_with`] stops on, as
    /// [`DeepGp::validation_score`].
    pub fn validation_score(&self, v: Validation<'_>, opts: &TrainOptions) -> Result<f64, GpError> {
        v.score(&self.predict(v.x, VALIDATION_SAMPLES, 16, opts.seed ^ 0x7661_6c69)?)
    }

    /// Class predictions for `n × points × 3` clouds.
    pub fn predict(
        &self,
        clouds: &[f64],
        samples: usize,
        likelihood_samples: usize,
        seed: u64,
    ) -> Result<Prediction, GpError> {
        let (ct, groups, _) = self.clouds(clouds)?;
        let g: Vec<&Groups> = groups.iter().collect();
        let f = self.net.forward(&ct, &g)?.flatten_all()?.to_vec1::<f64>()?;
        self.gp.predict(&f, samples, likelihood_samples, seed)
    }
}
