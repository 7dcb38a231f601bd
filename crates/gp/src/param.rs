//! Trainable parameters: the softplus transform of positive ones, and named collections that
//! the optimizer updates and a model file stores.

use candle_core::{Tensor, Var};
use serde::{Deserialize, Serialize};

/// `log(1 + eˣ)`, computed as `max(x, 0) + log(1 + e^{−|x|})` so it neither overflows nor
/// loses small values.
pub fn softplus(x: &Tensor) -> candle_core::Result<Tensor> {
    x.relu()? + (x.abs()?.neg()?.exp()? + 1.0)?.log()?
}

/// The raw value `r` with `softplus(r) = y`, for `y > 0`: `y + log(1 − e^{−y})`.
pub fn inverse_softplus(y: f64) -> f64 {
    if y > 30.0 {
        y
    } else {
        y + (-(-y).exp_m1()).ln()
    }
}

/// Something that owns trainable variables and can list them under stable names.
pub trait Named {
    /// Appends `(prefix + name, variable)` for every trainable variable.
    fn named(&self, prefix: &str, out: &mut Vec<(String, Var)>);
}

/// One stored parameter: its name, shape and values in row-major order.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StoredParam {
    /// The name given by [`Named::named`].
    pub name: String,
    /// The tensor's dimensions.
    pub shape: Vec<usize>,
    /// Row-major values (JSON keeps every bit: serde_json with `float_roundtrip`).
    pub values: Vec<f64>,
}

/// The values of named variables, for a model file.
pub fn store(vars: &[(String, Var)]) -> candle_core::Result<Vec<StoredParam>> {
    vars.iter()
        .map(|(name, v)| {
            Ok(StoredParam {
                name: name.clone(),
                shape: v.as_tensor().dims().to_vec(),
                values: v.as_tensor().flatten_all()?.to_vec1::<f64>()?,
            })
        })
        .collect()
}

/// Sets named variables from stored values; every variable must be present with its shape.
pub fn restore(vars: &[(String, Var)], stored: &[StoredParam]) -> Result<(), String> {
    for (name, v) in vars {
        let Some(s) = stored.iter().find(|s| &s.name == name) else {
            return Err(format!("the model file has no parameter `{name}`"));
        };
        if s.shape != v.as_tensor().dims() {
            return Err(format!(
                "the parameter `{name}` has the shape {:?} in the model file but {:?} in the model it describes",
                s.shape,
                v.as_tensor().dims()
            ));
        }
        if s.values.len() != s.shape.iter().product::<usize>() {
            return Err(format!(
                "the parameter `{name}` has {} values for the shape {:?}",
                s.values.len(),
                s.shape
            ));
        }
        if let Some(i) = s.values.iter().position(|x| !x.is_finite()) {
            return Err(format!(
                "the parameter `{name}` has the value {} at position {i}",
                s.values[i]
            ));
        }
        let t = Tensor::from_vec(s.values.clone(), s.shape.clone(), v.as_tensor().device())
            .map_err(|e| e.to_string())?;
        v.set(&t).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Adam (Kingma & Ba 2015) over a set of variables, with bias correction, in `f64`.
///
/// Written here rather than taken from candle-nn: its `AdamW` is the same dozen lines but
/// would add a crate (and its safetensors and half dependencies) for nothing else.
pub struct Adam {
    vars: Vec<Var>,
    m: Vec<Tensor>,
    v: Vec<Tensor>,
    t: i32,
    /// The learning rate (may be changed between steps, as the thesis's schedule does).
    pub lr: f64,
    beta1: f64,
    beta2: f64,
    eps: f64,
}

impl Adam {
    /// Adam with the usual `β₁ = 0.9`, `β₂ = 0.999`, `ε = 1e-8`.
    pub fn new(vars: Vec<Var>, lr: f64) -> candle_core::Result<Self> {
        let m = vars
            .iter()
            .map(|v| v.as_tensor().zeros_like())
            .collect::<candle_core::Result<Vec<_>>>()?;
        let v = m.clone();
        Ok(Self {
            vars,
            m,
            v,
            t: 0,
            lr,
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
        })
    }

    /// One step of gradient *descent* on `loss`.
    pub fn minimize(&mut self, loss: &Tensor) -> candle_core::Result<()> {
        self.step(&loss.backward()?)
    }

    /// One descent step with gradients already computed (several optimizers can share one
    /// backward pass).
    pub fn step(&mut self, grads: &candle_core::backprop::GradStore) -> candle_core::Result<()> {
        self.t += 1;
        let c1 = 1.0 - self.beta1.powi(self.t);
        let c2 = 1.0 - self.beta2.powi(self.t);
        for (i, var) in self.vars.iter().enumerate() {
            let Some(g) = grads.get(var.as_tensor()) else {
                continue;
            };
            // Detached: the moments built from the gradients would otherwise keep every
            // earlier step's graph alive (memory growing with each step).
            let g = g.detach();
            let g = &g;
            let m = ((&self.m[i] * self.beta1)? + (g * (1.0 - self.beta1))?)?;
            let v = ((&self.v[i] * self.beta2)? + (g.sqr()? * (1.0 - self.beta2))?)?;
            let denom = ((&v / c2)?.sqrt()? + self.eps)?;
            let update = ((&m / c1)? / denom)?;
            var.set(&(var.as_tensor() - (update * self.lr)?)?)?;
            self.m[i] = m.detach();
            self.v[i] = v.detach();
        }
        Ok(())
    }
}
