//! Stochastic coordinate coding (Lin, Li, Sun, Lai, Davidson, Fan, Ye, arXiv:1407.8147;
//! docs/math.md §3) on plain matrices:
//! `min_{D,Z} Σ_i ½‖x_i − D z_i‖² + λ‖z_i‖₁` subject to `‖d_j‖₂ = 1`.
//!
//! Written here: no Rust crate implements SCC (linfa has no online sparse coding).

use crate::LearnError;
use faer::{Mat, MatRef};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How the learning rates `η_j = 1/A_j` accumulate `A_j += z_ij²`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hessian {
    /// Over all epochs (the paper; default).
    Cumulative,
    /// Each epoch starts `A` from the previous epoch's own sum of `z²` only (the reference
    /// C++ code's one-epoch window), then accumulates on it.
    Window,
}

/// The learning-rate denominators `A_j` of the dictionary step, per atom, under a
/// [`Hessian`] rule. Epoch `e` starts at `0` (first epoch), then at the cumulative sum
/// `A_1 + .. + A_{e−1}` ([`Hessian::Cumulative`]) or at `A_{e−1}` alone
/// ([`Hessian::Window`]), `A_e` being the sum of `z²` added during epoch `e`.
#[derive(Clone, Debug, PartialEq)]
pub struct Rates {
    rule: Hessian,
    /// The current denominators.
    acc: Vec<f64>,
    /// The sums added in the current epoch.
    epoch: Vec<f64>,
}

impl Rates {
    /// All zero, for `atoms` atoms.
    pub fn new(rule: Hessian, atoms: usize) -> Self {
        Rates {
            rule,
            acc: vec![0.0; atoms],
            epoch: vec![0.0; atoms],
        }
    }

    /// Call at the start of every epoch.
    pub fn start_epoch(&mut self) {
        if self.rule == Hessian::Window {
            self.acc.copy_from_slice(&self.epoch);
        }
        self.epoch.iter_mut().for_each(|x| *x = 0.0);
    }

    /// Adds `z²` for atom `a` and returns its learning rate `1/A_a`.
    pub fn add(&mut self, a: usize, z: f64) -> f64 {
        self.acc[a] += z * z;
        self.epoch[a] += z * z;
        1.0 / self.acc[a]
    }

    /// The current denominators `A_j`.
    pub fn denominators(&self) -> &[f64] {
        &self.acc
    }
}

/// SCC settings; defaults are the reference code's.
#[derive(Clone, Debug)]
pub struct SccParams {
    /// Sparsity weight λ (0.13).
    pub lambda: f64,
    /// Coordinate-descent passes per sample: one over all atoms, then `layers − 1` over
    /// the support (3).
    pub layers: usize,
    /// Passes over the samples (10).
    pub epochs: usize,
    /// Dictionary atoms `K`.
    pub atoms: usize,
    /// Seed of the initial atom choice and the coordinate permutations.
    pub seed: u64,
    /// Learning-rate accumulation.
    pub hessian: Hessian,
    /// Non-negative mode: no mean subtraction; codes and atoms clamped at 0.
    pub nonneg: bool,
    /// Centre and scale each sample to unit norm first (the reference code does).
    pub preprocess: bool,
}

impl Default for SccParams {
    fn default() -> Self {
        SccParams {
            lambda: 0.13,
            layers: 3,
            epochs: 10,
            atoms: 40,
            seed: 0,
            hessian: Hessian::Cumulative,
            nonneg: false,
            preprocess: true,
        }
    }
}

/// What SCC learned.
#[derive(Clone, Debug)]
pub struct SccResult {
    /// `p by K`, unit-norm columns.
    pub dictionary: Mat<f64>,
    /// `K by n` sparse codes (dense storage).
    pub codes: Mat<f64>,
    /// The objective after each epoch.
    pub objective: Vec<f64>,
    /// The samples as coded (`p by n`, after preprocessing).
    pub samples: Mat<f64>,
}

fn soft(a: f64, l: f64, nonneg: bool) -> f64 {
    let s = a.signum() * (a.abs() - l).max(0.0);
    if nonneg {
        s.max(0.0)
    } else {
        s
    }
}

/// The objective `Σ_i ½‖x_i − D z_i‖² + λ‖z_i‖₁`.
pub fn objective(x: MatRef<'_, f64>, d: MatRef<'_, f64>, z: MatRef<'_, f64>, lambda: f64) -> f64 {
    let r = d * z - x;
    let mut o = 0.0;
    for j in 0..r.ncols() {
        for i in 0..r.nrows() {
            o += 0.5 * r[(i, j)] * r[(i, j)];
        }
    }
    for j in 0..z.ncols() {
        for i in 0..z.nrows() {
            o += lambda * z[(i, j)].abs();
        }
    }
    o
}

/// The reference code's sample preprocessing: subtract the mean (not in non-negative mode),
/// then scale to unit ℓ₂ norm (a zero vector stays zero).
pub fn preprocess(x: &mut [f64], nonneg: bool) {
    let p = x.len() as f64;
    if !nonneg {
        let m = x.iter().sum::<f64>() / p;
        x.iter_mut().for_each(|v| *v -= m);
    }
    let l = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    if l > 0.0 {
        x.iter_mut().for_each(|v| *v /= l);
    }
}

const MAX_PASSES: usize = 1_000;
const KKT_TOL: f64 = 1e-8;

/// The sparse code of one sample `x` (length `p`, preprocessed as in training when
/// `params.preprocess`) under a fixed dictionary `d` (`p by K`, unit-norm columns): the lasso
/// `min_z ½‖x − D z‖² + λ‖z‖₁` (codes `>= 0` in non-negative mode) by cyclic coordinate descent
/// from `z = 0` in atom order, until the optimality conditions hold to `1e-8` (samples have
/// unit norm) or 1,000 passes: on very coherent dictionaries (smooth tHFS curves give them)
/// coordinate descent converges slowly and the lasso optimum is not unique, so the cap makes
/// the code a fixed, deterministic function of the sample and the dictionary. This codes
/// samples a dictionary has not seen (test folds) and, for the same features, the training
/// samples too.
pub fn encode(d: MatRef<'_, f64>, x: &[f64], params: &SccParams) -> Vec<f64> {
    let (p, k) = (d.nrows(), d.ncols());
    let mut x_pre: Vec<f64> = x.to_vec();
    if params.preprocess {
        preprocess(&mut x_pre, params.nonneg);
    }
    let mut r: Vec<f64> = x_pre.iter().map(|v| -v).collect(); // r = D z − x with z = 0
    let mut z = vec![0.0; k];
    for _ in 0..MAX_PASSES {
        for a in 0..k {
            let g: f64 = (0..p).map(|i| d[(i, a)] * r[i]).sum();
            let new = soft(z[a] - g, params.lambda, params.nonneg);
            let delta = new - z[a];
            if delta != 0.0 {
                for i in 0..p {
                    r[i] += delta * d[(i, a)];
                }
                z[a] = new;
            }
        }
        // Optimality: −d_aᵀr ∈ λ ∂|z_a| (and −d_aᵀr <= λ at z_a = 0 in non-negative mode).
        let violation = (0..k)
            .map(|a| {
                let c = -(0..p).map(|i| d[(i, a)] * r[i]).sum::<f64>();
                if z[a] != 0.0 {
                    (c - params.lambda * z[a].signum()).abs()
                } else if params.nonneg {
                    (c - params.lambda).max(0.0)
                } else {
                    (c.abs() - params.lambda).max(0.0)
                }
            })
            .fold(0.0f64, f64::max);
        if violation <= KKT_TOL {
            break;
        }
    }
    z
}

/// Learns a dictionary and codes for the columns of `x` (`p by n`).
///
/// # Errors
/// [`LearnError::Parameter`] for no samples, zero atoms or a negative λ.
pub fn scc(x: MatRef<'_, f64>, params: &SccParams) -> Result<SccResult, LearnError> {
    let (p, n) = (x.nrows(), x.ncols());
    let k = params.atoms;
    if n == 0 || p == 0 || k == 0 || !(params.lambda >= 0.0) || params.layers == 0 {
        return Err(LearnError::Parameter(format!(
            "SCC needs samples, atoms >= 1, layers >= 1 and lambda >= 0 (got {p} by {n}, {k} atoms, {} layers, lambda {})",
            params.layers, params.lambda
        )));
    }
    let mut xs = x.to_owned();
    if params.preprocess {
        for j in 0..n {
            let mut col: Vec<f64> = (0..p).map(|i| xs[(i, j)]).collect();
            preprocess(&mut col, params.nonneg);
            for (i, v) in col.into_iter().enumerate() {
                xs[(i, j)] = v;
            }
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let mut d = Mat::<f64>::zeros(p, k);
    for a in 0..k {
        let j = rng.random_range(0..n);
        for i in 0..p {
            d[(i, a)] = xs[(i, j)];
        }
    }
    let normalize = |d: &mut Mat<f64>, a: usize| {
        let l = (0..p).map(|i| d[(i, a)] * d[(i, a)]).sum::<f64>().sqrt();
        if l > 0.0 {
            for i in 0..p {
                d[(i, a)] /= l;
            }
        }
    };
    for a in 0..k {
        normalize(&mut d, a);
    }
    let mut z = Mat::<f64>::zeros(k, n);
    let mut rates = Rates::new(params.hessian, k);
    let mut order: Vec<usize> = (0..k).collect();
    let mut objective_per_epoch = Vec::with_capacity(params.epochs);
    let mut r = vec![0.0; p];
    for _ in 0..params.epochs {
        rates.start_epoch();
        for s in 0..n {
            // r = D z - x
            for i in 0..p {
                r[i] = -xs[(i, s)];
            }
            for a in 0..k {
                let za = z[(a, s)];
                if za != 0.0 {
                    for i in 0..p {
                        r[i] += za * d[(i, a)];
                    }
                }
            }
            let pass = |atoms: &[usize], z: &mut Mat<f64>, r: &mut [f64]| {
                for &a in atoms {
                    let g: f64 = (0..p).map(|i| d[(i, a)] * r[i]).sum();
                    let old = z[(a, s)];
                    let new = soft(old - g, params.lambda, params.nonneg);
                    if new != old {
                        for i in 0..p {
                            r[i] += (new - old) * d[(i, a)];
                        }
                        z[(a, s)] = new;
                    }
                }
            };
            order.shuffle(&mut rng);
            pass(&order, &mut z, &mut r);
            for _ in 1..params.layers {
                let mut support: Vec<usize> = (0..k).filter(|&a| z[(a, s)] != 0.0).collect();
                support.shuffle(&mut rng);
                pass(&support, &mut z, &mut r);
            }
            // Dictionary step on the support, learning rate 1/A_j.
            for a in 0..k {
                let za = z[(a, s)];
                if za == 0.0 {
                    continue;
                }
                let eta = rates.add(a, za);
                for i in 0..p {
                    d[(i, a)] -= eta * za * r[i];
                    if params.nonneg && d[(i, a)] < 0.0 {
                        d[(i, a)] = 0.0;
                    }
                }
                normalize(&mut d, a);
            }
        }
        objective_per_epoch.push(objective(
            xs.as_ref(),
            d.as_ref(),
            z.as_ref(),
            params.lambda,
        ));
    }
    Ok(SccResult {
        dictionary: d,
        codes: z,
        objective: objective_per_epoch,
        samples: xs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three epochs by hand: atom 0 gets z = 1, 2 in epoch 1 (A_1 = 5), z = 3 in epoch 2
    /// (A_2 = 9), z = 1 in epoch 3 (A_3 = 1).
    fn three_epochs(rule: Hessian) -> (Vec<f64>, Vec<f64>) {
        let mut r = Rates::new(rule, 1);
        let (mut starts, mut etas) = (Vec::new(), Vec::new());
        for zs in [&[1.0, 2.0][..], &[3.0], &[1.0]] {
            r.start_epoch();
            starts.push(r.denominators()[0]);
            for &z in zs {
                etas.push(r.add(0, z));
            }
        }
        (starts, etas)
    }

    #[test]
    fn window_starts_each_epoch_from_the_previous_epochs_sum_only() {
        let (starts, etas) = three_epochs(Hessian::Window);
        // Epoch starts: 0, A_1 = 5, A_2 = 9.
        assert_eq!(starts, [0.0, 5.0, 9.0]);
        // Rates: 1/1, 1/(1+4); 1/(5+9); 1/(9+1).
        assert_eq!(etas, [1.0, 1.0 / 5.0, 1.0 / 14.0, 1.0 / 10.0]);
        let (starts, etas) = three_epochs(Hessian::Cumulative);
        assert_eq!(starts, [0.0, 5.0, 14.0]);
        assert_eq!(etas, [1.0, 1.0 / 5.0, 1.0 / 14.0, 1.0 / 15.0]);
    }
}
